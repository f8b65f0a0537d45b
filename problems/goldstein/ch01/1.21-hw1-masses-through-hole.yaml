source: {document: goldstein-solutions, chapter: 1, problem: "1.21", page: 54}
title: "Homework 1 (Sept 3) version: two masses joined by a string through a hole in a smooth table"
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  R: {positive: true, dimension: L}
  l: {real: true, dimension: "M*L**2/T"}
  C: {real: true, dimension: "M*L**2/T**2"}
  r: {positive: true, range: [0.2, 5], dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [r, theta]
claims:
  - id: kinetic-energy-first-principles
    kind: identity
    text: "T = (1/2) m2 r'^2 + (1/2) m1 (r'^2 + r^2 theta'^2); the kinetic energy is just the addition of both masses"
    note: >-
      OCR lost the overdots and fractions: "T =12m2r 2 +12m1(r2 + r2θ2)" read as T = m2 r_dot^2/2
      + m1 (r_dot^2 + r^2 theta_dot^2)/2. First-principles check: m1 at (r cos theta, r sin theta, 0) on the table,
      m2 at (0, 0, -(R - r)) below the hole, R the length of the string.
      Page estimated: the Sept 3 homework starts before the "Page 55" marker, on a new page after problem 20 (pages 52-53).
    lhs: "m2*r_dot**2/2 + m1*(r_dot**2 + r**2*theta_dot**2)/2"
    rhs: "m1*(Dt(r*cos(theta))**2 + Dt(r*sin(theta))**2)/2 + m2*Dt(-(R - r))**2/2"
  - id: potential-first-principles
    kind: identity
    text: "V = -m2 g (R - r)"
    note: >-
      First-principles check: V is the potential of the weight (0, 0, -m2 g) on m2 at (0, 0, -(R - r)), the
      table at z = 0: -dV/dt is the weight's power, F . r2'.
    given: {V: "-m2*g*(R - r)"}
    lhs: "-Dt(V)"
    rhs: "dot([0, 0, -m2*g], Dt([0, 0, -(R - r)]))"
  - id: potential-at-r-0
    kind: identity
    text: "V is obtained so that V = -m g R when r = 0"
    note: "The m of the text is m2."
    given: {r: 0}
    lhs: "-m2*g*(R - r)"
    rhs: "-m2*g*R"
  - id: potential-at-r-equal-r
    kind: identity
    text: "and so that V = 0 when r = R"
    note: >-
      Checked against the other printed value and the work of gravity, not against the formula built to
      satisfy both: V(R) = V(0) - W, W the work of the weight (0, 0, -m2 g) on m2, at height -(R - s), as s goes
      from 0 to R; V(0) = -m2 g R as printed.
    lhs: 0
    rhs: "-m2*g*R - integrate(dot([0, 0, -m2*g], diff([0, 0, -(R - s)], s)), (s, 0, R))"
  - id: lagrangian
    kind: identity
    text: "L = T - V = (1/2)(m2 + m1) r'^2 + (1/2) m1 r^2 theta'^2 + m2 g (R - r)"
    given:
      T: "m2*r_dot**2/2 + m1*(r_dot**2 + r**2*theta_dot**2)/2"
      V: "-m2*g*(R - r)"
    lhs: "T - V"
    rhs: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"
  - id: dl-dtheta
    kind: identity
    text: "dL/dtheta = 0"
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"}
    lhs: "diff(L, theta)"
    rhs: 0
  - id: dl-dthetadot
    kind: identity
    text: "dL/dtheta' = m1 r^2 theta'"
    note: "Printed \"∂L/∂θ = m1r\": the dot, the square and the theta-dot are lost; read as m1 r^2 theta_dot, as in the next line."
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"}
    lhs: "diff(L, theta_dot)"
    rhs: "m1*r**2*theta_dot"
  - id: d-dt-dl-dthetadot
    kind: derivation
    text: "d/dt dL/dtheta' = d/dt(m1 r^2 theta') = m1 r^2 theta'' + 2 m1 r r' theta', thus m1 r (r theta'' + 2 theta' r') = 0"
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"}
    steps:
      - "Dt(diff(L, theta_dot))"
      - "Dt(m1*r**2*theta_dot)"
      - "m1*r**2*theta_ddot + 2*m1*r*r_dot*theta_dot"
      - "m1*r*(r*theta_ddot + 2*theta_dot*r_dot)"
  - id: dl-dr
    kind: identity
    text: "dL/dr = -m2 g + m1 r theta'^2"
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"}
    lhs: "diff(L, r)"
    rhs: "-m2*g + m1*r*theta_dot**2"
  - id: dl-drdot
    kind: identity
    text: "dL/dr' = (m2 + m1) r'"
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"}
    lhs: "diff(L, r_dot)"
    rhs: "(m2 + m1)*r_dot"
  - id: d-dt-dl-drdot
    kind: identity
    text: "d/dt dL/dr' = (m2 + m1) r''"
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"}
    lhs: "Dt(diff(L, r_dot))"
    rhs: "(m2 + m1)*r_ddot"
  - id: equations-of-motion
    kind: equations-of-motion
    text: "Therefore our equations of motion are: d/dt(m1 r^2 theta') = m1 r (r theta'' + 2 theta' r') = 0 and m2 g - m1 r theta'^2 + (m2 + m1) r'' = 0"
    lagrangian: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(R - r)"
    equations:
      r: "m2*g - m1*r*theta_dot**2 + (m2 + m1)*r_ddot = 0"
      theta: "m1*r*(r*theta_ddot + 2*theta_dot*r_dot) = 0"
    survivors: >-
      sign @ lagrangian (m2 g (R - r) -> m2 g (-R - r)): equivalent. R, the length of the string, is a constant, so
      the slip only adds the constant -2 m2 g R to L, which no Euler-Lagrange equation sees: the two printed equations
      are exactly those of the mutant. The quick check compares the Lagrangians, not their equations, and misses it.
  - id: angular-momentum
    kind: identity
    text: "m1 r^2 theta' is constant, because d/dt(m1 r^2 theta') = 0. It is angular momentum."
    note: >-
      Checked as: m1 r^2 theta' is the z component of m1 (r x r') for m1 at (r cos theta, r sin theta, 0) (the
      conservation itself is the theta equation of 'equations-of-motion', with dL/dtheta = 0 in 'dl-dtheta').
    given:
      X: "r*cos(theta)"
      Y: "r*sin(theta)"
    lhs: "m1*r**2*theta_dot"
    rhs: "m1*(X*Dt(Y) - Y*Dt(X))"
  - id: reduced-equation
    kind: identity
    text: "With theta' = l/(m1 r^2), m2 g - m1 r theta'^2 + (m2 + m1) r'' = 0 becomes (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0"
    note: "theta' = l/(m1 r^2) substituted by hand into the r equation."
    lhs: "m2*g - m1*r*(l/(m1*r**2))**2 + (m2 + m1)*r_ddot"
    rhs: "(m1 + m2)*r_ddot - l**2/(m1*r**3) + m2*g"
  - id: first-integral
    kind: identity
    text: >-
      If you take the first integral you get (1/2)(m1 + m2) r'^2 + l^2/(2 m1 r^2) + m2 g r + C = 0
    note: >-
      Checked as: the time derivative of the left side is r' times the left side of the reduced equation
      (m1 + m2) r'' - l^2/(m1 r^3) + m2 g, so it is constant on the motion (C a constant).
    lhs: "Dt((m1 + m2)*r_dot**2/2 + l**2/(2*m1*r**2) + m2*g*r + C)"
    rhs: "r_dot*((m1 + m2)*r_ddot - l**2/(m1*r**3) + m2*g)"
  - id: first-integral-check
    kind: derivation
    text: >-
      To see this, check by assuming that C = -m2 g R: d/dt((1/2)(m1 + m2) r'^2 + l^2/(2 m1 r^2) - m2 g (R - r))
      = (m1 + m2) r' r'' - l^2/(m1 r^3) r' + m2 g r' = 0, i.e. (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0
    note: "The last step divides by r' (written here as the factored form r' times the reduced equation)."
    given: {C: "-m2*g*R"}
    steps:
      - "Dt((m1 + m2)*r_dot**2/2 + l**2/(2*m1*r**2) + m2*g*r + C)"
      - "Dt((m1 + m2)*r_dot**2/2 + l**2/(2*m1*r**2) - m2*g*(R - r))"
      - "(m1 + m2)*r_dot*r_ddot - l**2/(m1*r**3)*r_dot + m2*g*r_dot"
      - "r_dot*((m1 + m2)*r_ddot - l**2/(m1*r**3) + m2*g)"
  - id: first-integral-is-energy
    kind: identity
    text: "Because this term is T plus V, this is the total energy"
    note: "T + V with theta' = l/(m1 r^2), T and V as printed above, against the printed first integral with C = -m2 g R."
    given:
      T: "m2*r_dot**2/2 + m1*(r_dot**2 + r**2*(l/(m1*r**2))**2)/2"
      V: "-m2*g*(R - r)"
    lhs: "T + V"
    rhs: "(m1 + m2)*r_dot**2/2 + l**2/(2*m1*r**2) - m2*g*(R - r)"
unchecked:
  - text: "The generalized coordinates for the system are theta, the angle m1 moves round on the table, and r the length of the string from the hole to m1."
    reason: choice of coordinates in prose (used in every claim)
  - text: "The problem has been reduced to a single non-linear second-order differential equation."
    reason: qualitative remark
  - text: "because its time derivative is constant, energy is conserved"
    reason: >-
      prose; it should read "because its time derivative is zero" (checked in 'first-integral-check': the
      derivative is r' times the reduced equation of motion, so zero on the motion)
