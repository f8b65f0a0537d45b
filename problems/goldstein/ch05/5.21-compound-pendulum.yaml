source: {document: goldstein-solutions, chapter: 5, problem: "5.21", page: 102}
title: "Compound pendulum: T = 2 pi sqrt((r_g^2 + l^2)/(l g)); equal periods at l1 != l2 mean l1 + l2 = L"
# Page: the problem opens after the marker of page 102; the two points of suspension are compared on page 103.
dimensions: true
symbols:
  M: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  l: {positive: true, dimension: L}
  rg: {positive: true, dimension: L}
  l1: {positive: true, dimension: L}
  l2: {positive: true, dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [theta]
claims:
  - id: moment-of-inertia
    kind: identity
    text: "the moment of inertia, using the parallel axis theorem is I = M rg^2 + M l^2"
    note: >-
      First-principles check: with the pivot at the origin and the centre of gravity at (l sin theta, -l cos theta), the
      kinetic energy of the lamina, (1/2) M v_cg^2 + (1/2) M rg^2 theta'^2 (rotation about the centre of gravity), equals
      (1/2) I theta'^2 with the printed I. OCR 'Mr2g +Ml2' read as M r_g^2 + M l^2.
    lhs: "M*(Dt(l*sin(theta))**2 + Dt(-l*cos(theta))**2)/2 + M*rg**2*theta_dot**2/2"
    rhs: "(M*rg**2 + M*l**2)*theta_dot**2/2"
  - id: torque
    kind: identity
    text: "lF = I theta''; the force is -Mg sin theta"
    note: >-
      Checked as: the torque l F about the pivot, with the printed F = -Mg sin theta, is the generalized force
      -dV/dtheta of gravity, V = -M g l cos theta (the centre of gravity l cos theta below the pivot).
    lhs: "l*(-M*g*sin(theta))"
    rhs: "-diff(-M*g*l*cos(theta), theta)"
  - id: equation-of-motion
    kind: equations-of-motion
    text: "The equation of motion becomes -lMg sin theta = (M rg^2 + M l^2) theta''"
    note: >-
      First-principles check: the Lagrangian is built from the position of the centre of gravity, as in
      moment-of-inertia and torque. OCR lost the double overdot.
    lagrangian: "M*(Dt(l*sin(theta))**2 + Dt(-l*cos(theta))**2)/2 + M*rg**2*theta_dot**2/2 + M*g*l*cos(theta)"
    equations: ["-l*M*g*sin(theta) = (M*rg**2 + M*l**2)*theta_ddot"]
  - id: small-angle
    kind: equations-of-motion
    text: "Using small oscillations, we can apply the small angle approximation sin theta ~ theta: -l g theta = (rg^2 + l^2) theta''"
    note: >-
      Checked against the small-oscillation Lagrangian, the potential M g l cos theta replaced by its quadratic
      approximation M g l (1 - theta^2/2), which is the same as sin theta ~ theta in the equation of motion.
    lagrangian: "(M*rg**2 + M*l**2)*theta_dot**2/2 + M*g*l*(1 - theta**2/2)"
    equations: ["-l*g*theta = (rg**2 + l**2)*theta_ddot"]
  - id: small-angle-normalized
    kind: equations-of-motion
    text: "lg/(rg^2 + l^2) theta + theta'' = 0"
    lagrangian: "(M*rg**2 + M*l**2)*theta_dot**2/2 + M*g*l*(1 - theta**2/2)"
    equations: ["l*g/(rg**2 + l**2)*theta + theta_ddot = 0"]
  - id: angular-frequency
    kind: identity
    text: "This is with angular frequency omega = sqrt(lg/(rg^2 + l^2))"
    note: "Checked as: theta = cos(omega t) solves lg/(rg^2 + l^2) theta + theta'' = 0 with the printed omega."
    given: {w: "sqrt(l*g/(rg**2 + l**2))"}
    lhs: "diff(cos(w*t), t, 2) + l*g/(rg**2 + l**2)*cos(w*t)"
    rhs: "0"
  - id: period
    kind: derivation
    text: "omega = sqrt(lg/(rg^2 + l^2)) -> T = 2 pi/omega = 2 pi sqrt((rg^2 + l^2)/(lg))"
    given: {w: "sqrt(l*g/(rg**2 + l**2))"}
    steps:
      - "2*pi/w"
      - "2*pi*sqrt((rg**2 + l**2)/(l*g))"
  - id: physical-pendulum
    kind: identity
    text: "This is the same as the period for a physical pendulum T = 2 pi sqrt(I/(Mgl)) = 2 pi sqrt((rg^2 + l^2)/(lg))"
    given: {I: "M*rg**2 + M*l**2"}
    lhs: "2*pi*sqrt(I/(M*g*l))"
    rhs: "2*pi*sqrt((rg**2 + l**2)/(l*g))"
  - id: equal-periods
    kind: identity
    text: "two points of suspension, l1 and l2, each having the same period T: 2 pi sqrt((rg^2 + l1^2)/(l1 g)) = 2 pi sqrt((rg^2 + l2^2)/(l2 g)). This is (rg^2 + l1^2)/l1 = (rg^2 + l2^2)/l2"
    note: >-
      The OCR lost the '2 pi' before the first root (it falls on the page break). Checked as: g T^2/(4 pi^2) for each
      point of suspension is the printed side, so (the periods being positive) the two periods are equal exactly when
      the printed equation holds.
    given:
      T1: "2*pi*sqrt((rg**2 + l1**2)/(l1*g))"
      T2: "2*pi*sqrt((rg**2 + l2**2)/(l2*g))"
    lhs: ["g*T1**2/(4*pi**2)", "g*T2**2/(4*pi**2)"]
    rhs: ["(rg**2 + l1**2)/l1", "(rg**2 + l2**2)/l2"]
  - id: add-l1
    kind: identity
    text: "add l1 to both sides: rg^2/l1 + l1 + l1 = rg^2/l2 + l2 + l1"
    note: "Checked as: lhs - rhs of the new equation equals lhs - rhs of (rg^2 + l1^2)/l1 = (rg^2 + l2^2)/l2."
    lhs: "(rg**2/l1 + l1 + l1) - (rg**2/l2 + l2 + l1)"
    rhs: "(rg**2 + l1**2)/l1 - (rg**2 + l2**2)/l2"
  - id: combined
    kind: identity
    text: "rg^2/(l1 l2) (l2 - l1) + 2 l1 = l2 + l1"
    note: "OCR 'r2gl1l2' read as rg^2/(l1 l2). Checked as: lhs - rhs equals lhs - rhs of the previous equation."
    lhs: "(rg**2/(l1*l2)*(l2 - l1) + 2*l1) - (l2 + l1)"
    rhs: "(rg**2/l1 + l1 + l1) - (rg**2/l2 + l2 + l1)"
  - id: only-if
    kind: identity
    text: "This is only true if rg^2 = l1 l2"
    note: >-
      Checked as: lhs - rhs of rg^2/(l1 l2)(l2 - l1) + 2 l1 = l2 + l1 factors as (l2 - l1)(rg^2 - l1 l2)/(l1 l2), so for
      unequal distances (l1 != l2, as the problem states) the equation holds only if rg^2 = l1 l2.
    lhs: "(rg**2/(l1*l2)*(l2 - l1) + 2*l1) - (l2 + l1)"
    rhs: "(l2 - l1)*(rg**2 - l1*l2)/(l1*l2)"
  - id: if
    kind: identity
    text: "rg^2 = l1 l2 satisfies rg^2/(l1 l2)(l2 - l1) + 2 l1 = l2 + l1 (and then both periods are equal)"
    given: {rg: "sqrt(l1*l2)"}
    lhs: ["rg**2/(l1*l2)*(l2 - l1) + 2*l1", "2*pi*sqrt((rg**2 + l1**2)/(l1*g))"]
    rhs: ["l2 + l1", "2*pi*sqrt((rg**2 + l2**2)/(l2*g))"]
  - id: period-equivalent
    kind: derivation
    text: >-
      Thus our period becomes T = 2 pi sqrt((rg^2 + l1^2)/(l1 g)) = 2 pi sqrt((l1 l2 + l1^2)/(l1 g)) = 2 pi sqrt((l2 + l1)/g)
      = 2 pi sqrt(L/g), where L is the length of a simple pendulum equivalent
    note: "With rg^2 = l1 l2 (given rg = sqrt(l1 l2)) and L = l1 + l2, the sum of the two distances."
    given: {rg: "sqrt(l1*l2)", L: "l1 + l2"}
    steps:
      - "2*pi*sqrt((rg**2 + l1**2)/(l1*g))"
      - "2*pi*sqrt((l1*l2 + l1**2)/(l1*g))"
      - "2*pi*sqrt((l2 + l1)/g)"
      - "2*pi*sqrt(L/g)"
  - id: simple-pendulum
    kind: identity
    text: "where L is the length of a simple pendulum equivalent (2 pi sqrt(L/g) is the period of a simple pendulum of length L)"
    note: "Checked as: the compound-pendulum period 2 pi sqrt((rg^2 + l^2)/(lg)) for a point mass (rg = 0) at distance l = L."
    given: {L: "l1 + l2", rg: "0", l: "L"}
    lhs: "2*pi*sqrt((rg**2 + l**2)/(l*g))"
    rhs: "2*pi*sqrt(L/g)"
unchecked:
  - text: "Looking for an equation of motion, we may equate the torque to the moment of inertia times the angular acceleration."
    reason: "the method, in prose; the resulting equation of motion is checked in equation-of-motion"
