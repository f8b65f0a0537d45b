source: {document: goldstein-solutions, chapter: 10, problem: "10.7", page: 137}
title: Hamilton-Jacobi equation in ellipsoidal coordinates; the two fixed gravitating centres
dimensions: true
symbols:
  u: {real: true, range: [0.2, 2.9], dimension: 1}
  v: {positive: true, range: [0.2, 2.0], dimension: 1}
  phi: {real: true, dimension: 1}
  p_u: {real: true, dimension: "M*L**2/T"}
  p_v: {real: true, dimension: "M*L**2/T"}
  p_phi: {real: true, dimension: "M*L**2/T"}
  m: {positive: true, dimension: M}
  a: {positive: true, dimension: L}
  G: {positive: true, dimension: "L**3/(M*T**2)"}
  M1: {positive: true, dimension: M}
  M2: {positive: true, dimension: M}
  E: {real: true, dimension: "M*L**2/T**2"}
  A: {real: true, dimension: "M*L**2/T**2"}
  alpha_phi: {real: true, dimension: "M*L**2/T"}
  V: {function: [u, v, phi], dimension: "M*L**2/T**2"}
  Wu: {function: [u], dimension: "M*L**2/T"}
  Wv: {function: [v], dimension: "M*L**2/T"}
coordinates: [u, v, phi]
canonical: {q: [u, v, phi], p: [p_u, p_v, p_phi]}
claims:
  - id: kinetic-energy-cylindrical
    kind: identity
    text: "T = m r'^2/2 + m z'^2/2 + m r^2 phi'^2/2, with r = a sinh v sin u, z = a cosh v cos u"
    note: "First-principles check: the printed cylindrical T against m|r'|^2/2 of the Cartesian position (r cos phi, r sin phi, z)."
    given: {rr: "a*sinh(v)*sin(u)", zz: "a*cosh(v)*cos(u)"}
    lhs: "m*Dt(rr)**2/2 + m*Dt(zz)**2/2 + m*rr**2*phi_dot**2/2"
    rhs: "m*(Dt(rr*cos(phi))**2 + Dt(rr*sin(phi))**2 + Dt(zz)**2)/2"
  - id: r-dot
    kind: identity
    text: "r' = a cosh v sin u v' + a sinh v cos u u'"
    lhs: "Dt(a*sinh(v)*sin(u))"
    rhs: "a*cosh(v)*sin(u)*v_dot + a*sinh(v)*cos(u)*u_dot"
  - id: z-dot
    kind: identity
    text: "z' = a sinh v cos u v' - a cosh v sin u u'"
    lhs: "Dt(a*cosh(v)*cos(u))"
    rhs: "a*sinh(v)*cos(u)*v_dot - a*cosh(v)*sin(u)*u_dot"
  - id: r-dot-z-dot-squared
    kind: derivation
    text: "r'^2 + z'^2 = a^2 (cosh^2 v sin^2 u + sinh^2 v cos^2 u)(v'^2 + u'^2) = a^2 (sin^2 u + sinh^2 v)(v'^2 + u'^2)"
    note: "OCR reads 'r2+z2' for r'^2 + z'^2 (overdots lost)."
    steps:
      - "Dt(a*sinh(v)*sin(u))**2 + Dt(a*cosh(v)*cos(u))**2"
      - "a**2*(cosh(v)**2*sin(u)**2 + sinh(v)**2*cos(u)**2)*(v_dot**2 + u_dot**2)"
      - "a**2*(sin(u)**2 + sinh(v)**2)*(v_dot**2 + u_dot**2)"
  - id: momenta
    kind: identity
    text: "p_v = dL/dv' = m a^2 (sin^2 u + sinh^2 v) v', p_u = dL/du' = m a^2 (sin^2 u + sinh^2 v) u', p_phi = m r^2 phi' = alpha_phi"
    note: "L = T - V with T from the lines above; p_phi is checked as m r^2 phi' with r = a sinh v sin u."
    given:
      L: "m*a**2*(sin(u)**2 + sinh(v)**2)*(u_dot**2 + v_dot**2)/2 + m*a**2*sinh(v)**2*sin(u)**2*phi_dot**2/2 - V"
    lhs: "[diff(L, v_dot), diff(L, u_dot), diff(L, phi_dot)]"
    rhs: "[m*a**2*(sin(u)**2 + sinh(v)**2)*v_dot, m*a**2*(sin(u)**2 + sinh(v)**2)*u_dot, m*(a*sinh(v)*sin(u))**2*phi_dot]"
  - id: hamiltonian
    kind: hamiltonian
    text: "H = (p_v^2 + p_u^2)/(2 m a^2 (sin^2 u + sinh^2 v)) + p_phi^2/(2 m a^2 sinh^2 v sin^2 u) + V"
    lagrangian: "m*a**2*(sin(u)**2 + sinh(v)**2)*(u_dot**2 + v_dot**2)/2 + m*a**2*sinh(v)**2*sin(u)**2*phi_dot**2/2 - V"
    hamiltonian: "(p_v**2 + p_u**2)/(2*m*a**2*(sin(u)**2 + sinh(v)**2)) + p_phi**2/(2*m*a**2*sinh(v)**2*sin(u)**2) + V"
  - id: hj-equation
    kind: identity
    text: >-
      With S = W_u + W_v + alpha_phi phi - E t the Hamilton-Jacobi equation is
      1/(2 m a^2 (sin^2 u + sinh^2 v)) [(dW_u/du)^2 + (dW_v/dv)^2] + 1/(2 m a^2 sinh^2 v sin^2 u) (dW_phi/dphi)^2 + V(u, v, phi) = E
    note: "Checked as H(q, p = dS/dq) + dS/dt = (printed left side) - E, with dW_phi/dphi = alpha_phi."
    given:
      S: "Wu + Wv + alpha_phi*phi - E*t"
      p_u: "diff(S, u)"
      p_v: "diff(S, v)"
      p_phi: "diff(S, phi)"
    lhs: "(p_v**2 + p_u**2)/(2*m*a**2*(sin(u)**2 + sinh(v)**2)) + p_phi**2/(2*m*a**2*sinh(v)**2*sin(u)**2) + V + diff(S, t)"
    rhs: "1/(2*m*a**2*(sin(u)**2 + sinh(v)**2))*(diff(Wu, u)**2 + diff(Wv, v)**2) + 1/(2*m*a**2*sinh(v)**2*sin(u)**2)*alpha_phi**2 + V - E"
  - id: hj-multiplied
    kind: identity
    text: >-
      This is 1/(2 m a^2) [(dW_u/du)^2 + (dW_v/dv)^2] + 1/(2 m a^2) (1/sinh^2 v + 1/sin^2 u) alpha_phi^2
      + (sin^2 u + sinh^2 v) V = (sin^2 u + sinh^2 v) E
    note: "Checked as (first form, left minus right) times (sin^2 u + sinh^2 v) = (this form, left minus right)."
    lhs: "(1/(2*m*a**2*(sin(u)**2 + sinh(v)**2))*(diff(Wu, u)**2 + diff(Wv, v)**2) + 1/(2*m*a**2*sinh(v)**2*sin(u)**2)*alpha_phi**2 + V - E)*(sin(u)**2 + sinh(v)**2)"
    rhs: "1/(2*m*a**2)*(diff(Wu, u)**2 + diff(Wv, v)**2) + 1/(2*m*a**2)*(1/sinh(v)**2 + 1/sin(u)**2)*alpha_phi**2 + (sin(u)**2 + sinh(v)**2)*V - (sin(u)**2 + sinh(v)**2)*E"
  - id: distance-minus
    kind: derivation
    text: >-
      |r - a z^|^2 = (z - a)^2 + r^2 = a^2 (cosh v cos u - 1)^2 + a^2 sinh^2 v sin^2 u
      = a^2 (cosh^2 v cos^2 u - 2 cosh v cos u + 1 + sinh^2 v sin^2 u)
      = a^2 (sinh^2 v sin^2 u + cosh^2 v cos^2 u + 1 - 2 cosh v cos u)
      = a^2 (sinh^2 v + cos^2 u + 1 - 2 cosh v cos u) = a^2 (cosh^2 v + cos^2 u - 2 cosh v cos u) = (a (cosh v - cos u))^2
    note: "The printed chain carries both signs (-/+); this is the upper sign. First step: r, z in terms of u, v."
    given: {rr: "a*sinh(v)*sin(u)", zz: "a*cosh(v)*cos(u)"}
    steps:
      - "(zz - a)**2 + rr**2"
      - "a**2*(cosh(v)*cos(u) - 1)**2 + a**2*sinh(v)**2*sin(u)**2"
      - "a**2*(cosh(v)**2*cos(u)**2 - 2*cosh(v)*cos(u) + 1 + sinh(v)**2*sin(u)**2)"
      - "a**2*(sinh(v)**2*sin(u)**2 + cosh(v)**2*cos(u)**2 + 1 - 2*cosh(v)*cos(u))"
      - "a**2*(sinh(v)**2 + cos(u)**2 + 1 - 2*cosh(v)*cos(u))"
      - "a**2*(cosh(v)**2 + cos(u)**2 - 2*cosh(v)*cos(u))"
      - "(a*(cosh(v) - cos(u)))**2"
  - id: distance-plus
    kind: derivation
    text: "The same chain with the lower sign: |r + a z^|^2 = (z + a)^2 + r^2 = ... = (a (cosh v + cos u))^2"
    given: {rr: "a*sinh(v)*sin(u)", zz: "a*cosh(v)*cos(u)"}
    steps:
      - "(zz + a)**2 + rr**2"
      - "a**2*(cosh(v)*cos(u) + 1)**2 + a**2*sinh(v)**2*sin(u)**2"
      - "a**2*(cosh(v)**2*cos(u)**2 + 2*cosh(v)*cos(u) + 1 + sinh(v)**2*sin(u)**2)"
      - "a**2*(sinh(v)**2*sin(u)**2 + cosh(v)**2*cos(u)**2 + 1 + 2*cosh(v)*cos(u))"
      - "a**2*(sinh(v)**2 + cos(u)**2 + 1 + 2*cosh(v)*cos(u))"
      - "a**2*(cosh(v)**2 + cos(u)**2 + 2*cosh(v)*cos(u))"
      - "(a*(cosh(v) + cos(u)))**2"
  - id: potential
    kind: identity
    text: "V = -G m M1/|r - a z^| - G m M2/|r + a z^| = -G m M1/(a (cosh v - cos u)) - G m M2/(a (cosh v + cos u))"
    note: >-
      From first principles: masses M1 at z = +a and M2 at z = -a on the axis, distances in cylindrical r, z.
      The chain goes on in potential-combined (split so that this step's symbolic attempt does not use up the time of the
      others). Stays numeric: SymPy does not reduce sqrt((a cosh v cos u - a)^2 + a^2 sinh^2 v sin^2 u) to
      a (cosh v - cos u), the square root of a perfect square in trigonometric and hyperbolic functions.
    given: {rr: "a*sinh(v)*sin(u)", zz: "a*cosh(v)*cos(u)"}
    lhs: "-G*m*M1/sqrt((zz - a)**2 + rr**2) - G*m*M2/sqrt((zz + a)**2 + rr**2)"
    rhs: "-G*m*M1/(a*(cosh(v) - cos(u))) - G*m*M2/(a*(cosh(v) + cos(u)))"
  - id: potential-combined
    kind: derivation
    text: >-
      V = -G m M1/(a (cosh v - cos u)) - G m M2/(a (cosh v + cos u))
      = -(1/a) [G m M1 (cosh v + cos u) + G m M2 (cosh v - cos u)]/(cosh^2 v - cos^2 u)
      = -(1/a) [G m M1 (cosh v + cos u) + G m M2 (cosh v - cos u)]/(sin^2 u + sinh^2 v)
    steps:
      - "-G*m*M1/(a*(cosh(v) - cos(u))) - G*m*M2/(a*(cosh(v) + cos(u)))"
      - "-1/a*(G*m*M1*(cosh(v) + cos(u)) + G*m*M2*(cosh(v) - cos(u)))/(cosh(v)**2 - cos(u)**2)"
      - "-1/a*(G*m*M1*(cosh(v) + cos(u)) + G*m*M2*(cosh(v) - cos(u)))/(sin(u)**2 + sinh(v)**2)"
  - id: cosh-cos-identity
    kind: identity
    text: "cosh^2 v - cos^2 u = sin^2 u + sinh^2 v"
    lhs: "cosh(v)**2 - cos(u)**2"
    rhs: "sin(u)**2 + sinh(v)**2"
  - id: separated-printed
    kind: identity
    text: >-
      1/(2 m a^2) (dW_u/du)^2 + 1/(2 m a^2) alpha_phi^2/sin^2 u - (1/a) G m (M1 - M2) cos u - E sin^2 u = A,
      1/(2 m a^2) (dW_v/dv)^2 + 1/(2 m a^2) alpha_phi^2/sinh^2 v - (1/a) G m (M1 - M2) cosh v - E sinh^2 v = -A
    note: >-
      Checked as: (u equation, left minus right) + (v equation, left minus right) = the multiplied Hamilton-Jacobi
      equation (left minus right) with the two-centre V. Each equation depends on its own variable only, so the two
      equations are the separation of that sum.
    given:
      Vp: "-1/a*(G*m*M1*(cosh(v) + cos(u)) + G*m*M2*(cosh(v) - cos(u)))/(sin(u)**2 + sinh(v)**2)"
    lhs: >-
      (diff(Wu, u)**2/(2*m*a**2) + alpha_phi**2/(2*m*a**2*sin(u)**2) - G*m*(M1 - M2)*cos(u)/a - E*sin(u)**2 - A)
      + (diff(Wv, v)**2/(2*m*a**2) + alpha_phi**2/(2*m*a**2*sinh(v)**2) - G*m*(M1 - M2)*cosh(v)/a - E*sinh(v)**2 + A)
    rhs: "1/(2*m*a**2)*(diff(Wu, u)**2 + diff(Wv, v)**2) + 1/(2*m*a**2)*(1/sinh(v)**2 + 1/sin(u)**2)*alpha_phi**2 + (sin(u)**2 + sinh(v)**2)*Vp - (sin(u)**2 + sinh(v)**2)*E"
    expect: false
    consequence: result
    erratum: >-
      In the v equation the potential term must be -(1/a) G m (M1 + M2) cosh v, not (M1 - M2): (sin^2 u + sinh^2 v) V
      = -(G m/a)[(M1 + M2) cosh v + (M1 - M2) cos u]. Only the u equation carries M1 - M2.
  - id: separated-corrected
    kind: identity
    text: "(corrected) the v equation with -(1/a) G m (M1 + M2) cosh v; the u equation as printed"
    corrects: separated-printed
    given:
      Vp: "-1/a*(G*m*M1*(cosh(v) + cos(u)) + G*m*M2*(cosh(v) - cos(u)))/(sin(u)**2 + sinh(v)**2)"
    lhs: >-
      (diff(Wu, u)**2/(2*m*a**2) + alpha_phi**2/(2*m*a**2*sin(u)**2) - G*m*(M1 - M2)*cos(u)/a - E*sin(u)**2 - A)
      + (diff(Wv, v)**2/(2*m*a**2) + alpha_phi**2/(2*m*a**2*sinh(v)**2) - G*m*(M1 + M2)*cosh(v)/a - E*sinh(v)**2 + A)
    rhs: "1/(2*m*a**2)*(diff(Wu, u)**2 + diff(Wv, v)**2) + 1/(2*m*a**2)*(1/sinh(v)**2 + 1/sin(u)**2)*alpha_phi**2 + (sin(u)**2 + sinh(v)**2)*Vp - (sin(u)**2 + sinh(v)**2)*E"
unchecked:
  - text: "For what forms of V(u, v, phi) is the equation separable?"
    reason: >-
      The manual does not answer this part in general (it goes straight to the two-centre potential); the implied answer,
      (sin^2 u + sinh^2 v) V = f(u) + g(v) (with no phi dependence), is not stated.
  - text: "The problem has been reduced to quadratures."
    reason: "qualitative conclusion: W_u and W_v follow from the separated equations by one integration each"
  - text: "because the potential does not depend on v' or u'"
    reason: "an assumption of the model (velocity-independent V), not a checkable result"
