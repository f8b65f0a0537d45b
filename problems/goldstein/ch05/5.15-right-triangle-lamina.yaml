source: {document: goldstein-solutions, chapter: 5, problem: "5.15", page: 100}
title: "Principal moments of a uniform 45-degree right-triangle lamina about its centre of mass: Ma^2/18, Ma^2/6, 2Ma^2/9"
# Page: the problem opens at the foot of page 100 (before the marker of page 101); Ix, Iy, Iz and the centre of
# mass are on page 101, IX and IY at the foot of page 101, IZ on page 102.
# Geometry (from the text): the long side (hypotenuse) on the x axis, the y axis through the middle, so the
# vertices are (-a, 0), (a, 0), (0, a); area A = a^2, density sigma = M/A.
dimensions: true
symbols:
  M: {positive: true, dimension: M}
  a: {positive: true, dimension: L}
claims:
  - id: area
    kind: identity
    text: "the triangle with its long side on the x-axis while the y-axis cuts through the middle (vertices (-a, 0), (a, 0), (0, a)): A = a^2"
    note: >-
      The text writes the density as M/A and in the next line as M/a^2 (OCR '2Ma2' for 2M/a^2), i.e. A = a^2, the area of
      the triangle with legs a sqrt(2); checked by integrating over the triangle (0 <= y <= a, -(a - y) <= x <= a - y).
    lhs: "integrate(integrate(1, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "a**2"
  - id: off-diagonal
    kind: identity
    text: "The off-diagonal elements of the inertia tensor vanish."
    note: >-
      First-principles check: I_xy = -int sigma x y dA over the triangle is 0 (the lamina is symmetric under x -> -x);
      I_xz and I_yz vanish because z = 0 on the lamina. sigma = M/a^2; the triangle is 0 <= y <= a, -(a - y) <= x <= a - y.
    lhs: "-M/a**2*integrate(integrate(x*y, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "0"
    survivors: >-
      exponent 2 -> 3 @ lhs (sigma = M/a^3): equivalent. The claim is that a product of inertia vanishes, and the
      integral of x y over the triangle is 0 by the symmetry x -> -x, so any nonzero prefactor in place of the density
      M/a^2 gives the same statement, int x y dA = 0. The density's value is checked where it matters, in the nonzero
      moments (ix-first-principles, iy-cm, iz-cm-first-principles).
  - id: ix-integral
    kind: derivation
    text: "Ix = int sigma y^2 dx dy = 2 int_0^a int_0^(a-x) (M/A) y^2 dy dx = (2M/a^2) int_0^a (a - x)^3/3 dx"
    note: >-
      OCR '2Ma2' read as 2M/a^2 (A = a^2). The first equality (the integral over the whole triangle)
      is checked in ix-first-principles.
    steps:
      - "2*integrate(integrate(M/a**2*y**2, (y, 0, a - x)), (x, 0, a))"
      - "2*M/a**2*integrate((a - x)**3/3, (x, 0, a))"
  - id: ix-first-principles
    kind: identity
    text: "Ix = int sigma y^2 dx dy = Ma^2/6"
    note: >-
      First-principles check: the integral of sigma y^2 dx dy over the whole triangle (0 <= y <= a, -(a - y) <= x <= a - y).
    lhs: "M/a**2*integrate(integrate(y**2, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "M*a**2/6"
  - id: ix-algebra
    kind: derivation
    text: "Ix = (2M/(3a^2)) int_0^a (-x^3 + 3ax^2 - 3a^2x + a^3) dx = (2Ma^2/3)[8/4 - 1/4 - 6/4] = Ma^2/6"
    note: >-
      OCR '2M3a2' read as 2M/(3a^2) and '2Ma2 3[84− 1 4− 6 4]' as (2Ma^2/3)[8/4 - 1/4 - 6/4]: the bracket is the integral
      divided by a^4, (1 + 1) - 1/4 - 3/2.
    steps:
      - "2*M/a**2*integrate((a - x)**3/3, (x, 0, a))"
      - "2*M/(3*a**2)*integrate(-x**3 + 3*a*x**2 - 3*a**2*x + a**3, (x, 0, a))"
      - "2*M*a**2/3*(8/4 - 1/4 - 6/4)"
      - "M*a**2/6"
  - id: iy
    kind: derivation
    text: "Iy = int sigma x^2 dx dy = 2 int_0^a int_0^(a-y) (M/A) x^2 dx dy = Ma^2/6"
    note: >-
      The first equality (the integral of sigma x^2 over the whole triangle) is checked in iy-cm, which has the same
      integral.
    steps:
      - "2*integrate(integrate(M/a**2*x**2, (x, 0, a - y)), (y, 0, a))"
      - "M*a**2/6"
  - id: iz
    kind: derivation
    text: "Iz = int sigma (x^2 + y^2) dx dy = Ix + Iy = (1/6 + 1/6) Ma^2 = Ma^2/3"
    note: "Ix + Iy is written with the values of Ix and Iy checked above. The integral is over the whole triangle (0 <= y <= a, -(a - y) <= x <= a - y)."
    steps:
      - "M/a**2*integrate(integrate(x**2 + y**2, (x, -(a - y), a - y)), (y, 0, a))"
      - "M*a**2/6 + M*a**2/6"
      - "(1/6 + 1/6)*M*a**2"
      - "M*a**2/3"
  - id: ycm
    kind: derivation
    text: >-
      ycm = (2 sigma/M) int_0^a int_0^(a-x) y dx dy = (2/a^2) int_0^a (a - x)^2/2 dx
      = (1/a^2) int_0^a (a^2 - 2xa + x^2) dx = [a^2 x - a x^2 + x^3/3]_0^a (1/a^2) = a/3
    note: >-
      sigma = M/a^2, so 2 sigma/M = 2/a^2 (OCR '2a2'). The printed differentials 'ydxdy' are read as y dy dx: the inner
      bound a - x and the next step's (a - x)^2/2 show that the inner integration is over y (0 <= y <= a - x) and the
      outer over x (0 <= x <= a), the half triangle x >= 0. The first-principles centre of mass over the whole triangle is
      checked in ycm-first-principles.
    steps:
      - "2*(M/a**2)/M*integrate(integrate(y, (y, 0, a - x)), (x, 0, a))"
      - "2/a**2*integrate((a - x)**2/2, (x, 0, a))"
      - "1/a**2*integrate(a**2 - 2*x*a + x**2, (x, 0, a))"
      - "(a**2*a - a*a**2 + a**3/3)/a**2"
      - "a/3"
  - id: ycm-first-principles
    kind: identity
    text: "ycm = a/3"
    note: >-
      First-principles check: (1/M) int sigma y dA over the whole triangle (0 <= y <= a, -(a - y) <= x <= a - y).
    lhs: "1/M*M/a**2*integrate(integrate(y, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "a/3"
  - id: xcm
    kind: identity
    text: "From symmetry we can tell that the center of mass is (0, a/3, 0)"
    note: "The x coordinate checked from first principles: (1/M) int sigma x dA = 0 over the triangle (0 <= y <= a, -(a - y) <= x <= a - y)."
    lhs: "1/a**2*integrate(integrate(x, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "0"
    survivors: >-
      exponent 2 -> 1 @ lhs (1/a for 1/a^2) and drop-factor @ lhs (the divisor a^2 dropped): equivalent. The claim is
      x_cm = 0, and the integral of x over the triangle is 0 by the symmetry x -> -x, so any nonzero prefactor in place
      of 1/M times sigma = 1/a^2 says the same, int x dA = 0. The normalisation is checked where the moment is not zero,
      in ycm-first-principles (y_cm = a/3).
  - id: ix-cm
    kind: derivation
    text: "Using the parallel axis theorem, with r0 = a/3: IX = Ix - M r0^2 = (1/6 - 1/9) Ma^2 = (3/18 - 2/18) Ma^2 = Ma^2/18"
    given: {r0: "a/3"}
    steps:
      - "M*a**2/6 - M*r0**2"
      - "(1/6 - 1/9)*M*a**2"
      - "(3/18 - 2/18)*M*a**2"
      - "M*a**2/18"
  - id: ix-cm-first-principles
    kind: identity
    text: "IX = Ma^2/18"
    note: "First-principles check: the moment about the x axis through the centre of mass, int sigma (y - a/3)^2 dA over the triangle (0 <= y <= a, -(a - y) <= x <= a - y)."
    lhs: "M/a**2*integrate(integrate((y - a/3)**2, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "M*a**2/18"
  - id: iy-cm
    kind: identity
    text: "IY = Iy = Ma^2/6"
    note: >-
      First-principles check: the y axis passes through the centre of mass (0, a/3, 0), so the moment about the axis
      through the centre of mass is int sigma x^2 dA over the triangle (0 <= y <= a, -(a - y) <= x <= a - y).
    lhs: "M/a**2*integrate(integrate(x**2, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "M*a**2/6"
  - id: iz-cm
    kind: derivation
    text: "IZ = Iz - M r0^2 = (1/3 - 1/9) Ma^2 = (2/9) Ma^2"
    given: {r0: "a/3"}
    steps:
      - "M*a**2/3 - M*r0**2"
      - "(1/3 - 1/9)*M*a**2"
      - "2*M*a**2/9"
  - id: iz-cm-first-principles
    kind: identity
    text: "IZ = (2/9) Ma^2"
    note: "First-principles check: int sigma (x^2 + (y - a/3)^2) dA, the moment about the z axis through the centre of mass, over the triangle (0 <= y <= a, -(a - y) <= x <= a - y)."
    lhs: "M/a**2*integrate(integrate(x**2 + (y - a/3)**2, (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "2*M*a**2/9"
  - id: principal-axes
    kind: identity
    text: "What are the principal axes? (answered implicitly: the off-diagonal elements vanish, and the principal moments are IX, IY, IZ about the centre of mass)"
    note: >-
      The text answers the second question only implicitly, by computing the diagonal moments about the centre of mass
      after noting that the off-diagonal elements vanish. First-principles check: the product of inertia about the centre
      of mass, -int sigma x (y - a/3) dA, vanishes (the others vanish because z = 0 on the lamina), so the axes through
      the centre of mass parallel to x, y, z are principal; their moments are checked in ix-cm-first-principles, iy-cm
      and iz-cm-first-principles. The integral is over the triangle (0 <= y <= a, -(a - y) <= x <= a - y).
    lhs: "-M/a**2*integrate(integrate(x*(y - a/3), (x, -(a - y), a - y)), (y, 0, a))"
    rhs: "0"
    survivors: >-
      drop-term @ lhs (x y for x (y - a/3), the product of inertia about the origin instead of the centre of mass):
      weak by what the text asserts. The lamina is symmetric under x -> -x, so int x (y - y0) dA = 0 for every y0
      (the dropped term is -y0 int x dA = 0): the vanishing of the product of inertia, which is all the text asserts of
      the principal axes, holds about every point of the y axis and cannot tell the centre of mass from the origin.
      The mutant is the off-diagonal claim. The shift a/3 itself is checked where it changes a value, in
      ycm-first-principles, ix-cm-first-principles and iz-cm-first-principles.
unchecked:
  - text: "Using the moment of inertia formula for a lamina, which is a flat closed surface, (as explained on wolfram research)"
    reason: "a reference to an outside source; the formula is applied (and checked) in the claims above"
  - text: "This has the exact same form, so if you're clever, you won't do the integral over again."
    reason: "advice in prose; the result Iy = Ma^2/6 is checked in iy"
