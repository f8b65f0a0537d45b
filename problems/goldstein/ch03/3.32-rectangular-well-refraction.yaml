source: {document: goldstein-solutions, chapter: 3, problem: "3.32", page: 86}
title: "Scattering by the rectangular well as refraction by a sphere: sigma(Theta) and sigma_T = pi a^2"
note: >-
  Dimensions: s and a are lengths, n (the relative index) and the angles are pure numbers, and so are the integration
  variables x = cos(Theta/2) and q = 1 - 2n x + n^2; sigma has the dimension of an area.
# Pages: the problem opens on page 86; sin(Theta/2) is on page 87, cos(Theta/2) to s^2 on page 88, the rest on 89-90.
dimensions: true
symbols:
  s: {positive: true, range: [0.1, 5], dimension: L}
  a: {positive: true, range: [0.2, 5], dimension: L}
  n: {positive: true, range: [1.05, 4], dimension: 1}
  Th: {positive: true, range: [0.05, 3], dimension: 1}
  x: {real: true, dimension: 1}
  q: {real: true, dimension: 1}
  sf: {function: [Th], dimension: L}
claims:
  - id: sin-half-angle
    kind: derivation
    text: >-
      Theta = 2(arcsin(s/a) - arcsin(s/na)); sin Theta/2 = sin(arcsin(s/a) - arcsin(s/na)) = sin arcsin(s/a) cos arcsin(s/na)
      - cos arcsin(s/a) sin arcsin(s/na) = (s/a) cos(arccos sqrt(1 - s^2/(n^2 a^2))) - cos(arccos(sqrt(1 - s^2/a^2))) s/(na)
      = s/(n a^2) (sqrt(n^2 a^2 - s^2) - sqrt(a^2 - s^2))
    note: >-
      where: s < a ("If s > a, its as if the incoming particle misses the sphere") and n > 1 (n = sqrt((E + V0)/E) of
      the problem statement, V0 > 0 the depth of the well; also cos(Theta_max/2) = 1/n needs it).
    where: ["s < a", "n > 1"]
    given: {Th: "2*(asin(s/a) - asin(s/(n*a)))"}
    steps:
      - "sin(Th/2)"
      - "sin(asin(s/a) - asin(s/(n*a)))"
      - "sin(asin(s/a))*cos(asin(s/(n*a))) - cos(asin(s/a))*sin(asin(s/(n*a)))"
      - "s/a*cos(acos(sqrt(1 - s**2/(n**2*a**2)))) - cos(acos(sqrt(1 - s**2/a**2)))*s/(n*a)"
      - "s/(n*a**2)*(sqrt(n**2*a**2 - s**2) - sqrt(a**2 - s**2))"
  - id: arcsin-as-arccos
    kind: identity
    text: "Using arcsin x = arccos sqrt(1 - x^2)"
    note: "For the two arguments used, s/a and s/na, in (0, 1). Neither backend proves it symbolically (it stays numeric)."
    where: ["s < a", "n > 1"]
    lhs: ["asin(s/a)", "asin(s/(n*a))"]
    rhs: ["acos(sqrt(1 - s**2/a**2))", "acos(sqrt(1 - s**2/(n**2*a**2)))"]
  - id: cos-half-angle
    kind: identity
    text: "Doing the same thing for cos Theta/2 yields cos Theta/2 = 1/(n a^2) (sqrt(a^2 - s^2) sqrt(n^2 a^2 - s^2) + s^2), using cos(a - b) = cos a cos b + sin a sin b"
    note: >-
      where as in sin-half-angle. SymPy proves it (simplify). Maxima does not (unknown): it leaves
      cos(asin(s/(an)) - asin(s/a)) unexpanded in the residue, and without the intermediate steps printed for
      sin Theta/2 it does not get there.
    where: ["s < a", "n > 1"]
    given: {Th: "2*(asin(s/a) - asin(s/(n*a)))"}
    lhs: "cos(Th/2)"
    rhs: "1/(n*a**2)*(sqrt(a**2 - s**2)*sqrt(n**2*a**2 - s**2) + s**2)"
  - id: sin2-half-angle
    kind: derivation
    text: >-
      sin^2 Theta/2 = s^2/(n^2 a^4)(n^2 a^2 - s^2 - 2 sqrt(n^2 a^2 - s^2) sqrt(a^2 - s^2) + a^2 - s^2)
      = s^2 (n^2 + 1)/(n^2 a^2) - 2 s^4/(n^2 a^4) - 2 s^2/(n^2 a^4) sqrt(n^2 a^2 - s^2) sqrt(a^2 - s^2)
    note: "OCR drops 'Θ/2 =' after the second 'sin2'; read as the same sin^2 Theta/2."
    where: ["s < a", "n > 1"]
    steps:
      - "(s/(n*a**2)*(sqrt(n**2*a**2 - s**2) - sqrt(a**2 - s**2)))**2"
      - "s**2/(n**2*a**4)*(n**2*a**2 - s**2 - 2*sqrt(n**2*a**2 - s**2)*sqrt(a**2 - s**2) + a**2 - s**2)"
      - "s**2/(n**2*a**2)*(n**2 + 1) - 2*s**4/(n**2*a**4) - 2*s**2/(n**2*a**4)*sqrt(n**2*a**2 - s**2)*sqrt(a**2 - s**2)"
  - id: root-product
    kind: identity
    text: "Note that sqrt(n^2 a^2 - s^2) sqrt(a^2 - s^2) = n a^2 cos Theta/2 - s^2"
    note: >-
      where as in sin-half-angle. SymPy proves it (simplify); Maxima does not (unknown), for the same reason as in
      cos-half-angle (cos of the difference of the arcsines is left unexpanded).
    where: ["s < a", "n > 1"]
    given: {Th: "2*(asin(s/a) - asin(s/(n*a)))"}
    lhs: "sqrt(n**2*a**2 - s**2)*sqrt(a**2 - s**2)"
    rhs: "n*a**2*cos(Th/2) - s**2"
  - id: sin2-collected
    kind: derivation
    text: >-
      So we have sin^2 Theta/2 = s^2 (n^2 + 1)/(n^2 a^2) - 2 s^4/(n^2 a^4) - 2 s^2/(n^2 a^4) sqrt(n^2 a^2 - s^2) sqrt(a^2 - s^2)
      = s^2/(n^2 a^2)(n^2 + 1 - 2 s^2/a^2 - 2n cos Theta/2 + 2 s^2/a^2) = s^2/(n^2 a^2)(1 + n^2 - 2n cos Theta/2)
    note: >-
      where as in sin-half-angle. SymPy proves every step (simplify, then as written); Maxima proves the last step but
      not the first (unknown: the substitution of root-product, with cos(Theta/2) left unexpanded).
    where: ["s < a", "n > 1"]
    given: {Th: "2*(asin(s/a) - asin(s/(n*a)))"}
    steps:
      - "s**2/(n**2*a**2)*(n**2 + 1) - 2*s**4/(n**2*a**4) - 2*s**2/(n**2*a**4)*sqrt(n**2*a**2 - s**2)*sqrt(a**2 - s**2)"
      - "s**2/(n**2*a**2)*(n**2 + 1 - 2*s**2/a**2 - 2*n*cos(Th/2) + 2*s**2/a**2)"
      - "s**2/(n**2*a**2)*(1 + n**2 - 2*n*cos(Th/2))"
  - id: s-squared
    kind: identity
    text: "Solving for s^2: s^2 = n^2 a^2 sin^2(Theta/2)/(1 + n^2 - 2n cos Theta/2)"
    where: ["s < a", "n > 1"]
    given: {Th: "2*(asin(s/a) - asin(s/(n*a)))"}
    lhs: "s**2"
    rhs: "n**2*a**2*sin(Th/2)**2/(1 + n**2 - 2*n*cos(Th/2))"
  - id: plan
    kind: derivation
    text: "sigma = s ds/(sin Theta dTheta) = (1/(2 sin Theta)) ds^2/dTheta = (1/(4 sin Theta/2 cos Theta/2)) ds^2/dTheta"
    note: "s(Theta) a generic function; the last step is the half-angle formula sin Theta = 2 sin Theta/2 cos Theta/2."
    steps:
      - "sf*diff(sf, Th)/sin(Th)"
      - "1/(2*sin(Th))*diff(sf**2, Th)"
      - "1/(4*sin(Th/2)*cos(Th/2))*diff(sf**2, Th)"
  - id: ds2-dtheta
    kind: derivation
    text: >-
      With Q = Theta/2 and q^2 the denominator squared: ds^2/dTheta = (a^2 sin Q n^2/q^2)[cos Q (1 - 2n cos Q + n^2) - n sin^2 Q]
      = (n^2 a^2/q^2) sin Q [cos Q - 2n cos^2 Q + n^2 cos Q - n(1 - cos^2 Q)] = (n^2 a^2/q^2) sin Q [-n cos^2 Q + cos Q + n^2 cos Q - n]
      = (n^2 a^2/q^2) sin Q (n cos Q - 1)(n - cos Q)
    given: {Q: "Th/2", q2: "(1 + n**2 - 2*n*cos(Th/2))**2"}
    steps:
      - "diff(n**2*a**2*sin(Th/2)**2/(1 + n**2 - 2*n*cos(Th/2)), Th)"
      - "a**2*sin(Q)*n**2/q2*(cos(Q)*(1 - 2*n*cos(Q) + n**2) - n*sin(Q)**2)"
      - "n**2*a**2/q2*sin(Q)*(cos(Q) - 2*n*cos(Q)**2 + n**2*cos(Q) - n*(1 - cos(Q)**2))"
      - "n**2*a**2/q2*sin(Q)*(-n*cos(Q)**2 + cos(Q) + n**2*cos(Q) - n)"
      - "n**2*a**2/q2*sin(Q)*(n*cos(Q) - 1)*(n - cos(Q))"
  - id: sigma
    kind: derivation
    text: >-
      sigma = (1/(4 sin Theta/2 cos Theta/2)) n^2 a^2 sin Theta/2 (n cos Theta/2 - 1)(n - cos Theta/2)/(1 - 2n cos Theta/2 + n^2)^2
      = (1/(4 cos Theta/2)) n^2 a^2 (n cos Theta/2 - 1)(n - cos Theta/2)/(1 - 2n cos Theta/2 + n^2)^2
    steps:
      - "1/(4*sin(Th/2)*cos(Th/2))*n**2*a**2*sin(Th/2)*(n*cos(Th/2) - 1)*(n - cos(Th/2))/(1 - 2*n*cos(Th/2) + n**2)**2"
      - "1/(4*cos(Th/2))*n**2*a**2*(n*cos(Th/2) - 1)*(n - cos(Th/2))/(1 - 2*n*cos(Th/2) + n**2)**2"
  - id: theta-max
    kind: identity
    text: "At s = a we have maximum Theta. So using Theta_max = 2 arccos(1/n)"
    note: "Checked as Theta(s = a) = 2(arcsin 1 - arcsin(1/n)) = 2 arccos(1/n). Neither backend proves it (asin(1/n) + acos(1/n) = pi/2 is not used); numeric."
    where: ["n > 1"]
    lhs: "2*(asin(a/a) - asin(a/(n*a)))"
    rhs: "2*acos(1/n)"
  - id: sigma-total-x
    kind: identity
    text: "sigma_T = 2 pi int_0^Theta_max sigma(Theta) sin Theta dTheta = pi int_{1/n}^1 a^2 n^2 (n x - 1)(n - x)/(1 - 2n x + n^2)^2 2 dx, x = cos Theta/2"
    note: "The substitution checked on the values of the two integrals (both are pi a^2); the Theta integral stays numeric, n > 1 as above."
    where: ["n > 1"]
    lhs: "2*pi*integrate(n**2*a**2*(n*cos(Th/2) - 1)*(n - cos(Th/2))/(4*cos(Th/2)*(1 - 2*n*cos(Th/2) + n**2)**2)*sin(Th), (Th, 0, 2*acos(1/n)))"
    rhs: "pi*integrate(a**2*n**2*(n*x - 1)*(n - x)/(1 - 2*n*x + n**2)**2*2, (x, 1/n, 1))"
  - id: q-substitution
    kind: identity
    text: "q = 1 - 2n x + n^2, dq = -2n dx: sigma_T = int_{n^2-1}^{(n-1)^2} 2 pi a^2 n^2 (n x - 1)(n - x)/q^2 dq/(-2n)"
    note: "x = (1 + n^2 - q)/(2n) in the q integrand; n > 1 as above."
    where: ["n > 1"]
    lhs: "pi*integrate(a**2*n**2*(n*x - 1)*(n - x)/(1 - 2*n*x + n**2)**2*2, (x, 1/n, 1))"
    rhs: "integrate(2*pi*a**2*n**2*(n*(1 + n**2 - q)/(2*n) - 1)*(n - (1 + n**2 - q)/(2*n))/q**2/(-2*n), (q, n**2 - 1, (n - 1)**2))"
  - id: numerator
    kind: identity
    text: "q^2 = n^4 + 1 + 2n^2 - 4n^3 x - 4n x + 4n^2 x^2; -n(n x - 1)(n - x) = -n^3 x - n x + n^2 x^2 + n^2 = (q^2 - (n^2 - 1)^2)/4"
    given: {q: "1 - 2*n*x + n**2"}
    lhs: ["q**2", "-n*(n*x - 1)*(n - x)", "-n*(n*x - 1)*(n - x)"]
    rhs: ["n**4 + 1 + 2*n**2 - 4*n**3*x - 4*n*x + 4*n**2*x**2", "-n**3*x - n*x + n**2*x**2 + n**2", "(q**2 - (n**2 - 1)**2)/4"]
  - id: sigma-total
    kind: derivation
    text: >-
      sigma_T = pi a^2 int_{n^2-1}^{(n-1)^2} (q^2 - (n^2 - 1)^2)/(4 q^2) dq = (pi a^2/4)(z + (n^2 - 1)^2/z) |_{n^2-1}^{(n-1)^2} = pi a^2
    note: "The bracket written out as (value at (n - 1)^2) - (value at n^2 - 1); n > 1 as above."
    where: ["n > 1"]
    steps:
      - "pi*a**2*integrate((q**2 - (n**2 - 1)**2)/(4*q**2), (q, n**2 - 1, (n - 1)**2))"
      - "pi*a**2/4*(((n - 1)**2 + (n**2 - 1)**2/(n - 1)**2) - ((n**2 - 1) + (n**2 - 1)**2/(n**2 - 1)))"
      - "pi*a**2"
unchecked:
  - text: "Theta = 2(theta1 - theta2): the light is refracted from its horizontal direction twice"
    reason: "a geometric argument; the resulting Theta(s) is the given of the claims"
  - text: "The equivalence with refraction of light by a sphere of relative index n = sqrt((E + V0)/E)"
    reason: "the first part of the problem, which the text skips ('Ignoring the first part of the problem')"
  - text: "If s > a, its as if the incoming particle misses the sphere"
    reason: "qualitative"
