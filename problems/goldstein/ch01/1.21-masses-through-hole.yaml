source: {document: goldstein-solutions, chapter: 1, problem: "1.21", page: 38}
title: Two masses joined by a string through a hole in a smooth table
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  l: {positive: true, dimension: L}
  lz: {real: true, dimension: "M*L**2/T"}
  rdd: {real: true, dimension: "L/T**2"}
  r: {positive: true, range: [0.5, 3], dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [r, theta]
claims:
  - id: kinetic-energy
    kind: identity
    text: "T = (1/2) m2 r'^2 + (1/2) m1 (r'^2 + r^2 theta'^2)"
    note: >-
      Page 38 estimated from the page breaks after the marker of page 36. First-principles check: m1 at
      (r cos theta, r sin theta, 0) on the table, m2 at (0, 0, -(l - r)) below the hole, l the string length.
      OCR lost the overdots.
    lhs: "m2*r_dot**2/2 + m1*(r_dot**2 + r**2*theta_dot**2)/2"
    rhs: "m1*(Dt(r*cos(theta))**2 + Dt(r*sin(theta))**2)/2 + m2*Dt(-(l - r))**2/2"
  - id: potential-energy
    kind: identity
    text: "V = -m2 g (l - r)"
    note: >-
      First-principles check: V is the potential of the weight (0, 0, -m2 g) on m2 at (0, 0, -(l - r)), as in
      kinetic-energy: -dV/dt is the weight's power, F . r2'.
    given: {V: "-m2*g*(l - r)"}
    lhs: "-Dt(V)"
    rhs: "dot([0, 0, -m2*g], Dt([0, 0, -(l - r)]))"
  - id: potential-limits
    kind: identity
    text: "V = -m g l when r = 0 and V = 0 when r = l"
    lhs: "[-m2*g*(l - 0), -m2*g*(l - l)]"
    rhs: "[-m2*g*l, 0]"
  - id: lagrangian
    kind: identity
    text: "L = T - V = (1/2)(m2 + m1) r'^2 + (1/2) m1 r^2 theta'^2 + m2 g (l - r)"
    lhs: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(l - r)"
    rhs: "m2*r_dot**2/2 + m1*(r_dot**2 + r**2*theta_dot**2)/2 - (-m2*g*(l - r))"
  - id: theta-pieces
    kind: derivation
    text: "dL/dtheta = 0, dL/dtheta' = m1 r^2 theta'; d/dt(m1 r^2 theta') = m1 r^2 theta'' + 2 m1 r r' theta' = m1 r (r theta'' + 2 theta' r')"
    note: "OCR shows dL/dtheta' = m1r (the superscript and theta' lost); read as m1 r^2 theta'."
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(l - r)"}
    steps:
      - "Dt(diff(L, theta_dot)) - diff(L, theta)"
      - "Dt(m1*r**2*theta_dot)"
      - "m1*r**2*theta_ddot + 2*m1*r*r_dot*theta_dot"
      - "m1*r*(r*theta_ddot + 2*theta_dot*r_dot)"
  - id: r-pieces
    kind: identity
    text: "dL/dr = -m2 g + m1 r theta'^2; dL/dr' = (m2 + m1) r'; d/dt dL/dr' = (m2 + m1) r''"
    given: {L: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(l - r)"}
    lhs: ["diff(L, r)", "diff(L, r_dot)", "Dt(diff(L, r_dot))"]
    rhs: ["-m2*g + m1*r*theta_dot**2", "(m2 + m1)*r_dot", "(m2 + m1)*r_ddot"]
  - id: equations-of-motion
    kind: equations-of-motion
    text: "d/dt(m1 r^2 theta') = m1 r (r theta'' + 2 theta' r') = 0; m2 g - m1 r theta'^2 + (m2 + m1) r'' = 0"
    lagrangian: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(l - r)"
    equations:
      - "m2*g - m1*r*theta_dot**2 + (m2 + m1)*r_ddot = 0"
      - "m1*r*(r*theta_ddot + 2*theta_dot*r_dot) = 0"
  - id: reduced-lagrangian
    kind: identity
    text: "m1 r^2 theta' is constant, the angular momentum l; theta' = l/(m1 r^2), and L = (1/2)(m1 + m2) r'^2 + l^2/(2 m1 r^2) - m2 g r"
    note: >-
      The text reuses l for the angular momentum; it is lz here. Checked as the substitution of theta' into L,
      which drops the constant m2 g l (l the string length). This substitution is not a Lagrangian for r (its
      Euler-Lagrange equation has the wrong sign of the centrifugal term); the text does not use it that way
      except in the first integral below.
    given: {theta_dot: "lz/(m1*r**2)"}
    lhs: "(m2 + m1)*r_dot**2/2 + m1*r**2*theta_dot**2/2 + m2*g*(l - r) - m2*g*l"
    rhs: "(m1 + m2)*r_dot**2/2 + lz**2/(2*m1*r**2) - m2*g*r"
  - id: reduced-equation
    kind: identity
    text: "the equation of motion m2 g - m1 r theta'^2 + (m2 + m1) r'' = 0 becomes (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0"
    given: {theta_dot: "lz/(m1*r**2)"}
    lhs: "m2*g - m1*r*theta_dot**2 + (m2 + m1)*r_ddot"
    rhs: "(m1 + m2)*r_ddot - lz**2/(m1*r**3) + m2*g"
  - id: reduced-equation-effective
    kind: equations-of-motion
    text: "(check) the single second-order equation (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0 is the equation of the effective Lagrangian"
    note: "Not printed: the effective (Routhian) Lagrangian (1/2)(m1 + m2) r'^2 - l^2/(2 m1 r^2) - m2 g r, against which the printed reduced equation is confirmed."
    lagrangian: "(m1 + m2)*r_dot**2/2 - lz**2/(2*m1*r**2) - m2*g*r"
    equations: {r: "(m1 + m2)*r_ddot - lz**2/(m1*r**3) + m2*g = 0"}
  - id: derivative-of-reduced-lagrangian
    kind: identity
    text: "d/dt((1/2)(m1 + m2) r'^2 + l^2/(2 m1 r^2) - m2 g r) = (m1 + m2) r' r'' - l^2 r'/(m1 r^3) - m2 g r'"
    lhs: "Dt((m1 + m2)*r_dot**2/2 + lz**2/(2*m1*r**2) - m2*g*r)"
    rhs: "(m1 + m2)*r_dot*r_ddot - lz**2/(m1*r**3)*r_dot - m2*g*r_dot"
  - id: first-integral
    kind: identity
    text: "d/dt(...) = (m1 + m2) r' r'' - l^2 r'/(m1 r^3) - m2 g r' = 0: the first integral of the equation is exactly the Lagrangian"
    note: "rdd is r'' taken from the reduced equation of motion (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0; the claim is that the derivative then vanishes."
    given: {rdd: "(lz**2/(m1*r**3) - m2*g)/(m1 + m2)"}
    lhs: "(m1 + m2)*r_dot*rdd - lz**2/(m1*r**3)*r_dot - m2*g*r_dot"
    rhs: 0
    where: ["r_dot != 0"]
    expect: false
    consequence: result
    erratum: >-
      The reduced Lagrangian is not conserved: along the motion its derivative is -2 m2 g r', not 0. The first
      integral is the energy E = (1/2)(m1 + m2) r'^2 + l^2/(2 m1 r^2) + m2 g r (plus sign on the gravity term),
      whose derivative is r' times the equation of motion.
  - id: first-integral-corrected
    kind: identity
    text: "(corrected) E = (1/2)(m1 + m2) r'^2 + l^2/(2 m1 r^2) + m2 g r has dE/dt = r' [(m1 + m2) r'' - l^2/(m1 r^3) + m2 g], zero along the motion"
    corrects: first-integral
    lhs: "Dt((m1 + m2)*r_dot**2/2 + lz**2/(2*m1*r**2) + m2*g*r)"
    rhs: "r_dot*((m1 + m2)*r_ddot - lz**2/(m1*r**3) + m2*g)"
  - id: equation-from-first-integral
    kind: identity
    text: "(m1 + m2) r'' - l^2/(m1 r^3) - m2 g = 0"
    note: "Checked along the motion, with rdd = r'' from the reduced equation (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0 derived just before."
    given: {rdd: "(lz**2/(m1*r**3) - m2*g)/(m1 + m2)"}
    lhs: "(m1 + m2)*rdd - lz**2/(m1*r**3) - m2*g"
    rhs: 0
    expect: false
    consequence: result
    erratum: "This contradicts the equation of motion derived just before, (m1 + m2) r'' - l^2/(m1 r^3) + m2 g = 0: the sign of m2 g is wrong, a consequence of differentiating the Lagrangian instead of the energy."
unchecked:
  - text: "The generalized coordinates for the system are theta, the angle m1 moves round on the table, and r the length of the string from the hole to m1."
    reason: choice of coordinates, in prose
  - text: "See that m1 r^2 theta' is constant. It is angular momentum."
    reason: follows from the theta equation, which is checked; interpretation in prose
  - text: "the Lagrangian is constant, the system is closed, the energy is conserved, the linear and angular momentum are conserved"
    reason: >-
      interpretation in prose. The Lagrangian is not constant (see first-integral); the linear momentum of m1 is
      not conserved either (the string pulls it towards the hole), only the angular momentum and the energy are
