source: {document: goldstein-solutions, chapter: 8, problem: "8.19", page: 119}
title: Pendulum whose point of suspension slides on the parabola z = a x^2
# Page: the OCR marks pages 106 and 133 only; counting the page breaks between them (the lines that
# open with a space) puts the start of Homework 9 on page 119.
note: >-
  Dimensions: a is the parabola's coefficient in z = a x^2, an inverse length. The generic 2x2 entries b11..b22 of
  inverse-2x2 stand for those of T = ((m(1 + 4a^2x^2), ml J), (ml J, ml^2)), the mass matrix inverted next.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  l: {positive: true, range: [0.5, 3], dimension: L}
  g: {positive: true, dimension: "L/T**2"}
  a: {real: true, range: [-2, 2], dimension: "1/L"}
  x: {real: true, range: [-2, 2], dimension: L}
  theta: {real: true, dimension: 1}
  p_x: {real: true, dimension: "M*L/T"}
  p_theta: {real: true, dimension: "M*L**2/T"}
  b11: {real: true, dimension: M}
  b12: {real: true, dimension: "M*L"}
  b21: {real: true, dimension: "M*L"}
  b22: {real: true, dimension: "M*L**2"}
coordinates: [x, theta]
canonical: {q: [x, theta], p: [p_x, p_theta]}
claims:
  - id: lagrangian
    kind: identity
    text: >-
      x' = x + l sin(theta), z' = a x^2 - l cos(theta), T = m(x'^2 + z'^2)/2, U = m g z';
      L = T - U = m(x^2 + 2 x l cos(theta) theta + 4a^2 x^2 x^2 + 4 a x x l theta sin(theta) + l^2 theta^2)/2 - m g (a x^2 - l cos(theta))
    note: >-
      First-principles check of T and U: the bob is at (x + l sin(theta), a x^2 - l cos(theta)). OCR lost the overdots;
      the velocity factors read x_dot and theta_dot (x_dot^2, 2 x_dot l cos(theta) theta_dot, 4a^2 x^2 x_dot^2,
      4 a x x_dot l theta_dot sin(theta), l^2 theta_dot^2).
    lhs: >-
      m*(x_dot**2 + 2*x_dot*l*cos(theta)*theta_dot + 4*a**2*x**2*x_dot**2 + 4*a*x*x_dot*l*theta_dot*sin(theta)
      + l**2*theta_dot**2)/2 - m*g*(a*x**2 - l*cos(theta))
    rhs: "m*(Dt(x + l*sin(theta))**2 + Dt(a*x**2 - l*cos(theta))**2)/2 - m*g*(a*x**2 - l*cos(theta))"
  - id: t-matrix
    kind: identity
    text: "q = (x, theta), T = ((m(1 + 4a^2x^2), ml(cos(theta) + 2ax sin(theta))), (ml(cos(theta) + 2ax sin(theta)), ml^2))"
    note: "T is the matrix of second derivatives of L with respect to the velocities x_dot, theta_dot."
    given: &L
      L: >-
        m*(x_dot**2 + 2*x_dot*l*cos(theta)*theta_dot + 4*a**2*x**2*x_dot**2 + 4*a*x*x_dot*l*theta_dot*sin(theta)
        + l**2*theta_dot**2)/2 - m*g*(a*x**2 - l*cos(theta))
    lhs: [["diff(L, x_dot, x_dot)", "diff(L, x_dot, theta_dot)"], ["diff(L, theta_dot, x_dot)", "diff(L, theta_dot, theta_dot)"]]
    rhs: [["m*(1 + 4*a**2*x**2)", "m*l*(cos(theta) + 2*a*x*sin(theta))"], ["m*l*(cos(theta) + 2*a*x*sin(theta))", "m*l**2"]]
  - id: l-split
    kind: identity
    text: "L = L0 + q~ T q/2 with L0 = -mg(ax^2 - l cos(theta))"
    note: "q in q~ T q/2 is the velocity column (x_dot, theta_dot); OCR lost the overdots."
    given: *L
    lhs: L
    rhs: >-
      -m*g*(a*x**2 - l*cos(theta)) + (m*(1 + 4*a**2*x**2)*x_dot**2
      + 2*m*l*(cos(theta) + 2*a*x*sin(theta))*x_dot*theta_dot + m*l**2*theta_dot**2)/2
  - id: inverse-2x2
    kind: identity
    text: "Inverting T by (a b; c d)^-1 = 1/(ad - bc) (d -b; -c a)"
    note: "The generic entries a, b, c, d are written b11, b12, b21, b22 (a is the parabola's coefficient here)."
    where: ["b11*b22 - b12*b21 != 0"]
    lhs: "inv(Matrix([[b11, b12], [b21, b22]]))"
    rhs: "1/(b11*b22 - b12*b21)*Matrix([[b22, -b12], [-b21, b11]])"
  - id: determinant
    kind: derivation
    text: >-
      1/(ad - bc) = 1/(m^2 l^2 (1 + 4ax^2) - m^2 l^2 (cos(theta) + 2ax sin(theta))^2)
      = 1/(m^2 l^2 (sin^2(theta) + 4ax^2 - 4ax cos(theta) sin(theta) - 4a^2x^2 sin^2(theta)))
      = 1/(m^2 l^2 (sin^2(theta) - 4ax sin(theta) cos(theta) + 4a^2x^2 cos^2(theta)))
      = 1/(m^2 l^2 (sin(theta) - 2ax cos(theta))^2) = 1/(m^2 l^2 Y)
    note: >-
      The OCR reads "1 + 4ax2" and "+ 4ax2" in the first two lines, where the T matrix above reads "1 + 4a2x2"; the OCR
      keeps superscripts as plain digits (a^2 is "a2" everywhere else), so the source prints 4 a x^2 here.
    steps:
      - "1/(m*(1 + 4*a**2*x**2)*m*l**2 - (m*l*(cos(theta) + 2*a*x*sin(theta)))**2)"
      - "1/(m**2*l**2*(1 + 4*a*x**2) - m**2*l**2*(cos(theta) + 2*a*x*sin(theta))**2)"
      - "1/(m**2*l**2*(sin(theta)**2 + 4*a*x**2 - 4*a*x*cos(theta)*sin(theta) - 4*a**2*x**2*sin(theta)**2))"
      - "1/(m**2*l**2*(sin(theta)**2 - 4*a*x*sin(theta)*cos(theta) + 4*a**2*x**2*cos(theta)**2))"
      - "1/(m**2*l**2*(sin(theta) - 2*a*x*cos(theta))**2)"
    expect: false
    consequence: step
    erratum: >-
      In the first two lines 4ax^2 should be 4a^2x^2 (the (1,1) entry of T is m(1 + 4a^2x^2)): ad - bc =
      m^2 l^2 (1 + 4a^2x^2) - m^2 l^2 (cos(theta) + 2ax sin(theta))^2 = m^2 l^2 (sin^2(theta) + 4a^2x^2 - 4ax cos(theta) sin(theta)
      - 4a^2x^2 sin^2(theta)). The third line and the result (sin(theta) - 2ax cos(theta))^2 are right.
  - id: determinant-corrected
    kind: derivation
    text: "(corrected) the same chain with 4a^2x^2 in place of 4ax^2 in the first two lines"
    corrects: determinant
    steps:
      - "1/(m*(1 + 4*a**2*x**2)*m*l**2 - (m*l*(cos(theta) + 2*a*x*sin(theta)))**2)"
      - "1/(m**2*l**2*(1 + 4*a**2*x**2) - m**2*l**2*(cos(theta) + 2*a*x*sin(theta))**2)"
      - "1/(m**2*l**2*(sin(theta)**2 + 4*a**2*x**2 - 4*a*x*cos(theta)*sin(theta) - 4*a**2*x**2*sin(theta)**2))"
      - "1/(m**2*l**2*(sin(theta)**2 - 4*a*x*sin(theta)*cos(theta) + 4*a**2*x**2*cos(theta)**2))"
      - "1/(m**2*l**2*(sin(theta) - 2*a*x*cos(theta))**2)"
  - id: t-inverse
    kind: derivation
    text: >-
      T^-1 = 1/(m^2 l^2 Y) ((ml^2, -ml(cos(theta) + 2ax sin(theta))), (-ml(cos(theta) + 2ax sin(theta)), m(1 + 4a^2x^2)))
      = 1/(mY) ((1, -(cos(theta) + 2ax sin(theta))/l), (-(cos(theta) + 2ax sin(theta))/l, (1 + 4a^2x^2)/l^2))
      = 1/(mY) ((1, -J/l), (-J/l, (1 + 4a^2x^2)/l^2)), J = cos(theta) + 2ax sin(theta), Y = (sin(theta) - 2ax cos(theta))^2
    given: &TJY
      Tm: "Matrix([[m*(1 + 4*a**2*x**2), m*l*(cos(theta) + 2*a*x*sin(theta))], [m*l*(cos(theta) + 2*a*x*sin(theta)), m*l**2]])"
      J: "cos(theta) + 2*a*x*sin(theta)"
      Y: "(sin(theta) - 2*a*x*cos(theta))**2"
    steps:
      - "inv(Tm)"
      - "1/(m**2*l**2*Y)*Matrix([[m*l**2, -m*l*(cos(theta) + 2*a*x*sin(theta))], [-m*l*(cos(theta) + 2*a*x*sin(theta)), m*(1 + 4*a**2*x**2)]])"
      - "1/(m*Y)*Matrix([[1, -(cos(theta) + 2*a*x*sin(theta))/l], [-(cos(theta) + 2*a*x*sin(theta))/l, (1 + 4*a**2*x**2)/l**2]])"
      - "1/(m*Y)*Matrix([[1, -J/l], [-J/l, (1 + 4*a**2*x**2)/l**2]])"
  - id: t-inverse-p
    kind: identity
    text: "T^-1 p = 1/(mY) (p_x - (J/l) p_theta, (-J/l) p_x + (1 + 4a^2x^2/l^2) p_theta)"
    note: >-
      Printed "(1 + 4a2x2/l2" in the matrix (no closing parenthesis) and "(1 + 4a2x2/l2)pθ" in the product, read as
      printed: (1 + 4a^2x^2/l^2) p_theta.
    given: *TJY
    lhs: "inv(Tm)*Matrix([[p_x], [p_theta]])"
    rhs: "1/(m*Y)*Matrix([[p_x - (J/l)*p_theta], [(-J/l)*p_x + (1 + 4*a**2*x**2/l**2)*p_theta]])"
    expect: false
    consequence: step
    erratum: >-
      Misplaced parenthesis: the second component is (-J/l) p_x + ((1 + 4a^2x^2)/l^2) p_theta, as in T^-1 just above and in
      p T^-1 p just below; 1 + 4a^2x^2/l^2 is not the (2,2) entry of m Y T^-1.
  - id: t-inverse-p-corrected
    kind: identity
    text: "(corrected) T^-1 p = 1/(mY) (p_x - (J/l) p_theta, (-J/l) p_x + ((1 + 4a^2x^2)/l^2) p_theta)"
    corrects: t-inverse-p
    given: *TJY
    lhs: "inv(Tm)*Matrix([[p_x], [p_theta]])"
    rhs: "1/(m*Y)*Matrix([[p_x - (J/l)*p_theta], [(-J/l)*p_x + (1 + 4*a**2*x**2)/l**2*p_theta]])"
  - id: p-t-inverse-p
    kind: identity
    text: "p T^-1 p = 1/(mY) (p_x^2 - (J/l) p_theta p_x - (J/l) p_theta p_x + (1 + 4a^2x^2)/l^2 p_theta^2)"
    given: *TJY
    lhs: "Matrix([[p_x, p_theta]])*inv(Tm)*Matrix([[p_x], [p_theta]])"
    rhs: [["1/(m*Y)*(p_x**2 - J/l*p_theta*p_x - J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2)"]]
  - id: hamiltonian-formula
    kind: identity
    text: "H = p T^-1 p/2 - L0 = 1/(2mY) (p_x^2 - 2(J/l) p_theta p_x + (1 + 4a^2x^2)/l^2 p_theta^2) + mg(ax^2 - l cos(theta))"
    given: *TJY
    lhs: [["1/(2*m*Y)*(p_x**2 - 2*J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2) + m*g*(a*x**2 - l*cos(theta))"]]
    rhs: "Matrix([[p_x, p_theta]])*inv(Tm)*Matrix([[p_x], [p_theta]])/2 + m*g*(a*x**2 - l*cos(theta))*Matrix([[1]])"
  - id: hamiltonian
    kind: hamiltonian
    text: "the full Hamiltonian is H = 1/(2mY) (p_x^2 - 2(J/l) p_theta p_x + (1 + 4a^2x^2)/l^2 p_theta^2) + mg(ax^2 - l cos(theta))"
    note: "Checked as the Legendre transform of the printed Lagrangian (itself checked from first principles above)."
    given:
      J: "cos(theta) + 2*a*x*sin(theta)"
      Y: "(sin(theta) - 2*a*x*cos(theta))**2"
    lagrangian: >-
      m*(x_dot**2 + 2*x_dot*l*cos(theta)*theta_dot + 4*a**2*x**2*x_dot**2 + 4*a*x*x_dot*l*theta_dot*sin(theta)
      + l**2*theta_dot**2)/2 - m*g*(a*x**2 - l*cos(theta))
    hamiltonian: "1/(2*m*Y)*(p_x**2 - 2*J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2) + m*g*(a*x**2 - l*cos(theta))"
  - id: hamiltonian-explicit
    kind: hamiltonian
    text: >-
      plugging in Y and J: H = 1/(2m(sin(theta) - 2ax cos(theta))^2) (p_x^2 - 2 (cos(theta) + 2ax sin(theta))/l p_theta p_x
      + (1 + 4a^2x^2)/l^2 p_theta^2) + mg(ax^2 - l cos(theta))
    lagrangian: >-
      m*(x_dot**2 + 2*x_dot*l*cos(theta)*theta_dot + 4*a**2*x**2*x_dot**2 + 4*a*x*x_dot*l*theta_dot*sin(theta)
      + l**2*theta_dot**2)/2 - m*g*(a*x**2 - l*cos(theta))
    hamiltonian: >-
      1/(2*m*(sin(theta) - 2*a*x*cos(theta))**2)*(p_x**2 - 2*(cos(theta) + 2*a*x*sin(theta))/l*p_theta*p_x
      + (1 + 4*a**2*x**2)/l**2*p_theta**2) + m*g*(a*x**2 - l*cos(theta))
  - id: x-dot
    kind: derivation
    text: "x' = dH/dp_x = 1/(mY) [p_x - (J/l) p_theta] = 1/(m(sin(theta) - 2ax cos(theta))^2) [p_x - (cos(theta) + 2ax sin(theta))/l p_theta]"
    given: &H
      J: "cos(theta) + 2*a*x*sin(theta)"
      D: "sin(theta) - 2*a*x*cos(theta)"
      Y: "D**2"
      H: "1/(2*m*Y)*(p_x**2 - 2*J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2) + m*g*(a*x**2 - l*cos(theta))"
    steps:
      - "diff(H, p_x)"
      - "1/(m*Y)*(p_x - J/l*p_theta)"
      - "1/(m*(sin(theta) - 2*a*x*cos(theta))**2)*(p_x - (cos(theta) + 2*a*x*sin(theta))/l*p_theta)"
  - id: x-dot-legendre
    kind: identity
    text: "x' = 1/(m(sin(theta) - 2ax cos(theta))^2) [p_x - (cos(theta) + 2ax sin(theta))/l p_theta], at p = dL/dq'"
    note: "Against the Lagrangian: with p_x = dL/dx_dot and p_theta = dL/dtheta_dot the printed x' must give back x_dot."
    given: &P
      L: >-
        m*(x_dot**2 + 2*x_dot*l*cos(theta)*theta_dot + 4*a**2*x**2*x_dot**2 + 4*a*x*x_dot*l*theta_dot*sin(theta)
        + l**2*theta_dot**2)/2 - m*g*(a*x**2 - l*cos(theta))
      p_x: "diff(L, x_dot)"
      p_theta: "diff(L, theta_dot)"
    lhs: "1/(m*(sin(theta) - 2*a*x*cos(theta))**2)*(p_x - (cos(theta) + 2*a*x*sin(theta))/l*p_theta)"
    rhs: x_dot
  - id: theta-dot
    kind: derivation
    text: >-
      theta' = dH/dp_theta = 1/(mYl) [-J p_x + (1 + 4a^2x^2)/l p_theta]
      = 1/(ml(sin(theta) - 2ax cos(theta))^2) [-(cos(theta) + 2ax sin(theta)) p_x + (1 + 4a^2x^2)/l p_theta]
    given: *H
    steps:
      - "diff(H, p_theta)"
      - "1/(m*Y*l)*(-J*p_x + (1 + 4*a**2*x**2)/l*p_theta)"
      - "1/(m*l*(sin(theta) - 2*a*x*cos(theta))**2)*(-(cos(theta) + 2*a*x*sin(theta))*p_x + (1 + 4*a**2*x**2)/l*p_theta)"
  - id: theta-dot-legendre
    kind: identity
    text: "theta' = 1/(ml(sin(theta) - 2ax cos(theta))^2) [-(cos(theta) + 2ax sin(theta)) p_x + (1 + 4a^2x^2)/l p_theta], at p = dL/dq'"
    note: "Against the Lagrangian: at p = dL/dq' the printed theta' must give back theta_dot."
    given: *P
    lhs: "1/(m*l*(sin(theta) - 2*a*x*cos(theta))**2)*(-(cos(theta) + 2*a*x*sin(theta))*p_x + (1 + 4*a**2*x**2)/l*p_theta)"
    rhs: theta_dot
  - id: dh-dx-raw
    kind: identity
    text: >-
      dH/dx = 1/(2m(sin(theta) - 2ax cos(theta))^2) [-4a sin(theta)/l p_theta p_x + 8a^2x/l^2 p_theta^2]
      - (-2(-2a cos(theta)))/(2m(sin(theta) - 2ax cos(theta))^3) [p_x^2 - 2 (cos(theta) + 2ax sin(theta))/l p_theta p_x
      + (1 + 4a^2x^2)/l^2 p_theta^2] + 2mgax
    note: "Read as printed: a minus sign at the start of the second line, before the fraction whose numerator is -2(-2a cos(theta))."
    given: *H
    lhs: "diff(H, x)"
    rhs: >-
      1/(2*m*D**2)*(-4*a*sin(theta)/l*p_theta*p_x + 8*a**2*x/l**2*p_theta**2)
      - (-2*(-2*a*cos(theta)))/(2*m*D**3)*(p_x**2 - 2*J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2) + 2*m*g*a*x
    expect: false
    consequence: step
    erratum: >-
      Sign slip: d/dx (sin(theta) - 2ax cos(theta))^-2 = -2(-2a cos(theta))(sin(theta) - 2ax cos(theta))^-3, so the second
      term enters with +(-2(-2a cos(theta)))/(2m(...)^3) = +4a cos(theta)/(2m(...)^3); the printed extra minus is dropped in
      the grouped terms that follow, which are right.
  - id: dh-dx-raw-corrected
    kind: identity
    text: "(corrected) dH/dx = ... + (-2(-2a cos(theta)))/(2m(sin(theta) - 2ax cos(theta))^3) [...] + 2mgax"
    corrects: dh-dx-raw
    given: *H
    lhs: "diff(H, x)"
    rhs: >-
      1/(2*m*D**2)*(-4*a*sin(theta)/l*p_theta*p_x + 8*a**2*x/l**2*p_theta**2)
      + (-2*(-2*a*cos(theta)))/(2*m*D**3)*(p_x**2 - 2*J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2) + 2*m*g*a*x
  - id: dh-dx-grouped
    kind: identity
    text: >-
      grouping the p terms of dH/dx: 4a(cos(theta) + 2ax sin(theta))/(2ml^2[sin(theta) - 2ax cos(theta)]^3) p_theta^2,
      4a cos(theta)/(2m[sin(theta) - 2ax cos(theta)]^3) p_x^2,
      2a/(lm[sin(theta) - 2ax cos(theta)]^3) [sin^2(theta) - 2 - 2ax cos(theta) sin(theta)] p_theta p_x (and 2mgax)
    given: *H
    lhs: "diff(H, x)"
    rhs: >-
      4*a*(cos(theta) + 2*a*x*sin(theta))/(2*m*l**2*D**3)*p_theta**2 + 4*a*cos(theta)/(2*m*D**3)*p_x**2
      + 2*a/(l*m*D**3)*(sin(theta)**2 - 2 - 2*a*x*cos(theta)*sin(theta))*p_theta*p_x + 2*m*g*a*x
  - id: p-x-dot
    kind: identity
    text: >-
      p_x' = -dH/dx = -2a/(m[sin(theta) - 2ax cos(theta)]^3) [cos(theta) p_x^2 + (cos(theta) + 2ax sin(theta))/l^2 p_theta^2
      - (2 - sin^2(theta) + 2ax sin(theta) cos(theta))/l p_x p_theta] - 2mgax
    note: "Printed twice (after the grouping and under 'Together in all their glory')."
    given: *H
    lhs: "-diff(H, x)"
    rhs: >-
      -2*a/(m*D**3)*(cos(theta)*p_x**2 + (cos(theta) + 2*a*x*sin(theta))/l**2*p_theta**2
      - (2 - sin(theta)**2 + 2*a*x*sin(theta)*cos(theta))/l*p_x*p_theta) - 2*m*g*a*x
  - id: p-x-dot-legendre
    kind: identity
    text: "p_x' = -dH/dx as printed equals dL/dx (Lagrange's equation p_x' = dL/dx) at p = dL/dq'"
    note: "Against the Lagrangian: -dH/dx at fixed p equals dL/dx at fixed velocities when p = dL/dq'."
    given: *P
    lhs: >-
      -2*a/(m*(sin(theta) - 2*a*x*cos(theta))**3)*(cos(theta)*p_x**2 + (cos(theta) + 2*a*x*sin(theta))/l**2*p_theta**2
      - (2 - sin(theta)**2 + 2*a*x*sin(theta)*cos(theta))/l*p_x*p_theta) - 2*m*g*a*x
    rhs: "diff(L, x)"
  - id: dh-dtheta-raw
    kind: identity
    text: >-
      dH/dtheta = 1/(2m[sin(theta) - 2ax cos(theta)]^2) [2 sin(theta)/l - 4ax cos(theta)/l] p_theta p_x
      + [p_x^2 - 2 (cos(theta) + 2ax sin(theta))/l p_theta p_x + (1 + 4a^2x^2)/l^2 p_theta^2] [-2(cos(theta) + 2ax sin(theta))/(2m[sin(theta) - 2ax cos(theta)]^3)]
      + mgl sin(theta)
    note: "The OCR lost the closing bracket after the fraction -2(cos(theta) + 2ax sin(theta))/(2m[...]^3); read as a factor of the bracket, then + mgl sin(theta)."
    given: *H
    lhs: "diff(H, theta)"
    rhs: >-
      1/(2*m*D**2)*(2*sin(theta)/l - 4*a*x*cos(theta)/l)*p_theta*p_x
      + (p_x**2 - 2*J/l*p_theta*p_x + (1 + 4*a**2*x**2)/l**2*p_theta**2)*(-2*J/(2*m*D**3)) + m*g*l*sin(theta)
  - id: dh-dtheta-separated
    kind: identity
    text: >-
      separating terms of dH/dtheta: -(cos(theta) + 2ax sin(theta))/(m[sin(theta) - 2ax cos(theta)]^3) p_x^2,
      (cos(theta) + 2ax sin(theta))/(m[sin(theta) - 2ax cos(theta)]^3) (1 + 4a^2x^2)/l^2 p_theta^2,
      [(sin(theta) - 2ax cos(theta))^2/(lm[...]^3) + 2(cos(theta) + 2ax sin(theta))^2/(lm[...]^3)] p_theta p_x
    note: "The separated terms are the momentum terms of dH/dtheta; the lhs subtracts the gravity term mgl sin(theta) of the line above."
    given: *H
    lhs: "diff(H, theta) - m*g*l*sin(theta)"
    rhs: >-
      -(cos(theta) + 2*a*x*sin(theta))/(m*D**3)*p_x**2 + (cos(theta) + 2*a*x*sin(theta))/(m*D**3)*(1 + 4*a**2*x**2)/l**2*p_theta**2
      + (D**2/(l*m*D**3) + 2*(cos(theta) + 2*a*x*sin(theta))**2/(l*m*D**3))*p_theta*p_x
    expect: false
    consequence: step
    erratum: >-
      The p_theta^2 term has the wrong sign: the bracket's (1 + 4a^2x^2)/l^2 p_theta^2 is multiplied by
      -2(cos(theta) + 2ax sin(theta))/(2m[...]^3), so the term is -(cos(theta) + 2ax sin(theta))(1 + 4a^2x^2)/(m l^2 [...]^3) p_theta^2,
      with the same sign as the p_x^2 term (the final -dH/dtheta has it right).
  - id: dh-dtheta-separated-corrected
    kind: identity
    text: "(corrected) the p_theta^2 term of dH/dtheta is -(cos(theta) + 2ax sin(theta))/(m[...]^3) (1 + 4a^2x^2)/l^2 p_theta^2"
    corrects: dh-dtheta-separated
    given: *H
    lhs: "diff(H, theta) - m*g*l*sin(theta)"
    rhs: >-
      -(cos(theta) + 2*a*x*sin(theta))/(m*D**3)*p_x**2 - (cos(theta) + 2*a*x*sin(theta))/(m*D**3)*(1 + 4*a**2*x**2)/l**2*p_theta**2
      + (D**2/(l*m*D**3) + 2*(cos(theta) + 2*a*x*sin(theta))**2/(l*m*D**3))*p_theta*p_x
  - id: p-theta-dot
    kind: identity
    text: >-
      p_theta' = -dH/dtheta = 1/(m[sin(theta) - 2ax cos(theta)]^3) [(cos(theta) + 2ax sin(theta))(p_x^2 + (1 + 4a^2x^2)/l^2 p_theta^2)
      - [(sin(theta) - 2ax cos(theta))^2 + 2(cos(theta) + 2ax sin(theta))^2]/l p_theta p_x]
    note: "Printed twice (after the separation and under 'Together in all their glory'), both times without a gravity term."
    given: *H
    lhs: "-diff(H, theta)"
    rhs: "1/(m*D**3)*(J*(p_x**2 + (1 + 4*a**2*x**2)/l**2*p_theta**2) - (D**2 + 2*J**2)/l*p_theta*p_x)"
    expect: false
    consequence: result
    erratum: >-
      The gravity term is missing: H contains -mgl cos(theta), whose derivative gives dH/dtheta its term mgl sin(theta)
      (present in the line 'Taking the derivative'), so p_theta' = -dH/dtheta has an extra -mgl sin(theta).
  - id: p-theta-dot-corrected
    kind: identity
    text: "(corrected) p_theta' = -dH/dtheta = 1/(m[...]^3) [J(p_x^2 + (1 + 4a^2x^2)/l^2 p_theta^2) - (Y + 2J^2)/l p_theta p_x] - mgl sin(theta)"
    corrects: p-theta-dot
    given: *H
    lhs: "-diff(H, theta)"
    rhs: "1/(m*D**3)*(J*(p_x**2 + (1 + 4*a**2*x**2)/l**2*p_theta**2) - (D**2 + 2*J**2)/l*p_theta*p_x) - m*g*l*sin(theta)"
  - id: p-theta-dot-legendre
    kind: identity
    text: "(corrected) p_theta' = -dH/dtheta equals dL/dtheta (Lagrange's equation p_theta' = dL/dtheta) at p = dL/dq'"
    corrects: p-theta-dot
    note: >-
      Against the Lagrangian, for the corrected equation (the printed one, without -mgl sin(theta), fails the same way).
      SymPy proves it by trigsimp in about 5 s when the machine is idle; under load the strategy can run out of time and the
      verdict stays numeric (100 samples agree).
    given: *P
    lhs: >-
      1/(m*(sin(theta) - 2*a*x*cos(theta))**3)*((cos(theta) + 2*a*x*sin(theta))*(p_x**2 + (1 + 4*a**2*x**2)/l**2*p_theta**2)
      - ((sin(theta) - 2*a*x*cos(theta))**2 + 2*(cos(theta) + 2*a*x*sin(theta))**2)/l*p_theta*p_x) - m*g*l*sin(theta)
    rhs: "diff(L, theta)"
unchecked:
  - text: "Hamilton's equations are x' = dH/dp_x, theta' = dH/dp_theta, p_x' = -dH/dx, p_theta' = -dH/dtheta"
    reason: "the general form of Hamilton's equations; each of the four is checked above against H and against the Lagrangian"
  - text: "I handled the partial with respect to x by taking the product rule ... Go slowly, and patiently."
    reason: advice in prose
