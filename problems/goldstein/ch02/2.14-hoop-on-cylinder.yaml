source: {document: goldstein-solutions, chapter: 2, problem: "2.14", page: 64}
title: "Hoop rolling off a fixed cylinder, by Lagrange multipliers: it leaves at cos theta0 = 1/2"
# Pages: the problem opens on page 64; the constraints f1, f2, the Lagrangian and equations (1)-(3) are on page 65;
# the constraints applied, (4)-(6), theta'' and the trial theta'^2 = A + B cos theta on page 66; A, theta'^2,
# lambda1, theta0 and the heights on page 67.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  r: {positive: true, dimension: L}
  R: {positive: true, dimension: L}
  rho: {positive: true, dimension: L}
  lam1: {real: true, dimension: "M*L/T**2"}
  lam2: {real: true, dimension: "M*L/T**2"}
  A: {real: true, dimension: "1/T**2"}
  B: {real: true, dimension: "1/T**2"}
  alpha: {real: true, dimension: 1}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
coordinates: [rho, theta, phi]
claims:
  - id: rolling-constraint
    kind: identity
    text: "r phi = s -> s = (R + r) theta; r phi - r theta = R theta; r (phi - theta) = R theta; f2 = R theta - r phi + r theta = 0"
    note: "Checked as: each printed form is the same constraint r phi - (R + r) theta = 0 (f2 with the opposite sign)."
    lhs: ["r*phi - r*theta - R*theta", "r*(phi - theta) - R*theta", "-(R*theta - r*phi + r*theta)"]
    rhs: ["r*phi - (R + r)*theta", "r*phi - (R + r)*theta", "r*phi - (R + r)*theta"]
  - id: no-slip
    kind: identity
    text: "The second one comes from no slipping: r phi = (R + r) theta"
    note: >-
      First-principles check: a point of the hoop at angle phi + alpha from the vertical (alpha fixed, phi the angle a
      radius of the hoop makes with the vertical, in the sense of theta) is at rho (sin theta, cos theta) + r (sin(phi + alpha),
      cos(phi + alpha)) from the centre of the cylinder. At the contact, phi + alpha = theta + pi. Its velocity there
      vanishes when rho = R + r, rho' = 0 and phi' = (R + r) theta'/r, the time derivative of the printed constraint.
    lhs:
      - "subs(subs(subs(subs(Dt(rho*sin(theta) + r*sin(phi + alpha)), alpha, theta + pi - phi), rho_dot, 0), rho, R + r), phi_dot, (R + r)*theta_dot/r)"
      - "subs(subs(subs(subs(Dt(rho*cos(theta) + r*cos(phi + alpha)), alpha, theta + pi - phi), rho_dot, 0), rho, R + r), phi_dot, (R + r)*theta_dot/r)"
    rhs: ["0", "0"]
  - id: lagrangian
    kind: identity
    text: "L = (m/2)(rho'^2 + rho^2 theta'^2 + r^2 phi'^2) - m g rho cos theta"
    note: >-
      OCR lost the overdots. First-principles check: the centre of the hoop at (rho sin theta, rho cos theta) from the
      centre of the cylinder, the hoop's moment of inertia about its centre m r^2, and V = m g times the height of the centre.
    lhs: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
    rhs: "m/2*(Dt(rho*sin(theta))**2 + Dt(rho*cos(theta))**2) + (m*r**2)*phi_dot**2/2 - m*g*(rho*cos(theta))"
  - id: constraint-terms
    kind: identity
    text: >-
      sum_k lambda_k df_k/dq with f1 = rho - r - R, f2 = R theta - r phi + r theta: for rho, lambda1 df1/drho + lambda2 df2/drho = lambda1;
      for theta, lambda1(0) + lambda2(R + r); for phi, lambda1 df1/dphi + lambda2 df2/dphi = -lambda2 r
    given: {f1: "rho - r - R", f2: "R*theta - r*phi + r*theta"}
    lhs:
      - "lam1*diff(f1, rho) + lam2*diff(f2, rho)"
      - "lam1*diff(f1, theta) + lam2*diff(f2, theta)"
      - "lam1*diff(f1, phi) + lam2*diff(f2, phi)"
    rhs: ["lam1", "lam1*0 + lam2*(R + r)", "-lam2*r"]
  - id: rho-equation
    kind: derivation
    text: "d/dt dL/drho' - dL/drho = m rho'' - m rho theta'^2 + m g cos theta (= lambda1, equation (1))"
    note: "The first step is the left side of Lagrange's equation computed from the text's L."
    given: {L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"}
    steps:
      - "EL(L, rho)"
      - "m*rho_ddot - m*rho*theta_dot**2 + m*g*cos(theta)"
  - id: theta-equation
    kind: derivation
    text: >-
      d/dt dL/dtheta' - dL/dtheta = d/dt(m rho^2 theta') - (-m g rho sin theta) = m rho^2 theta'' + theta' 2 m rho rho' + m g rho sin theta
      = m rho^2 theta'' + 2 m rho rho' theta' + m g rho sin theta (= lambda2 (R + r), equation (2))
    note: >-
      The first step is the left side of Lagrange's equation computed from the text's L. OCR: "θ2mρρ" read as
      theta' 2 m rho rho' (the next line has 2 m rho rho' theta').
    given: {L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"}
    steps:
      - "EL(L, theta)"
      - "Dt(m*rho**2*theta_dot) - (-m*g*rho*sin(theta))"
      - "m*rho**2*theta_ddot + theta_dot*2*m*rho*rho_dot + m*g*rho*sin(theta)"
      - "m*rho**2*theta_ddot + 2*m*rho*rho_dot*theta_dot + m*g*rho*sin(theta)"
    expect: false
    consequence: step
    erratum: >-
      Sign slip in dL/dtheta: L contains -m g rho cos theta, so dL/dtheta = +m g rho sin theta and
      d/dt dL/dtheta' - dL/dtheta = m rho^2 theta'' + 2 m rho rho' theta' - m g rho sin theta; the text subtracts
      -m g rho sin theta. The later steps of the chain are right given the first, and equation (2) carries the slip.
  - id: theta-equation-corrected
    kind: derivation
    text: "(corrected) d/dt(m rho^2 theta') - (m g rho sin theta) = m rho^2 theta'' + 2 m rho rho' theta' - m g rho sin theta"
    corrects: theta-equation
    given: {L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"}
    steps:
      - "EL(L, theta)"
      - "Dt(m*rho**2*theta_dot) - (m*g*rho*sin(theta))"
      - "m*rho**2*theta_ddot + theta_dot*2*m*rho*rho_dot - m*g*rho*sin(theta)"
      - "m*rho**2*theta_ddot + 2*m*rho*rho_dot*theta_dot - m*g*rho*sin(theta)"
  - id: phi-equation
    kind: derivation
    text: "d/dt dL/dphi' - dL/dphi = d/dt(m r^2 phi') - 0 = m r^2 phi'' (= -lambda2 r, equation (3))"
    given: {L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"}
    steps:
      - "EL(L, phi)"
      - "Dt(m*r**2*phi_dot) - 0"
      - "m*r**2*phi_ddot"
  - id: equations-1-2-3
    kind: equations-of-motion
    text: >-
      d/dt dL/dq' - dL/dq = sum_k lambda_k df_k/dq: m rho'' - m rho theta'^2 + m g cos theta = lambda1 (1);
      m rho^2 theta'' + 2 m rho rho' theta' + m g rho sin theta = lambda2 (R + r) (2); m r^2 phi'' = -lambda2 r (3)
    note: >-
      The multipliers are named mu1, mu2 here (the printed lambda1, lambda2; lam1, lam2 are declared for the other
      claims, and a claim's multipliers must be new names).
    lagrangian: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
    constraints: ["rho - r - R", "R*theta - r*phi + r*theta"]
    multipliers: [mu1, mu2]
    equations:
      - "m*rho_ddot - m*rho*theta_dot**2 + m*g*cos(theta) = mu1"
      - "m*rho**2*theta_ddot + 2*m*rho*rho_dot*theta_dot + m*g*rho*sin(theta) = mu2*(R + r)"
      - "m*r**2*phi_ddot = -mu2*r"
    expect: false
    consequence: step
    erratum: >-
      Equation (2) has the wrong sign of the gravity term (see theta-equation): it is
      m rho^2 theta'' + 2 m rho rho' theta' - m g rho sin theta = lambda2 (R + r). Equations (1) and (3) are right.
  - id: equations-1-2-3-corrected
    kind: equations-of-motion
    text: "(corrected) (2): m rho^2 theta'' + 2 m rho rho' theta' - m g rho sin theta = lambda2 (R + r); (1) and (3) as printed"
    corrects: equations-1-2-3
    lagrangian: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
    constraints: ["rho - r - R", "R*theta - r*phi + r*theta"]
    multipliers: [mu1, mu2]
    equations:
      - "m*rho_ddot - m*rho*theta_dot**2 + m*g*cos(theta) = mu1"
      - "m*rho**2*theta_ddot + 2*m*rho*rho_dot*theta_dot - m*g*rho*sin(theta) = mu2*(R + r)"
      - "m*r**2*phi_ddot = -mu2*r"
  - id: constraints-applied
    kind: identity
    text: "The constraints tell me: rho = r + R -> rho' = rho'' = 0; phi = (R + r) theta/r -> phi' = (R + r) theta'/r -> phi'' = (R + r) theta''/r"
    note: "OCR lost the dots. The first entry checks that phi = (R + r) theta/r solves f2 = 0."
    lhs:
      - "subs(R*theta - r*phi + r*theta, phi, (R + r)*theta/r)"
      - "Dt(r + R)"
      - "Dt(Dt(r + R))"
      - "Dt((R + r)*theta/r)"
      - "Dt(Dt((R + r)*theta/r))"
    rhs: ["0", "0", "0", "(R + r)/r*theta_dot", "(R + r)/r*theta_ddot"]
  - id: equation-4
    kind: identity
    text: "Solving (3) using the constraints, m r^2 phi'' = -lambda2 r -> theta'' = -lambda2/(m(R + r)) (4)"
    note: "Checked as: theta'' of (4), with phi'' = (R + r) theta''/r, satisfies m r^2 phi'' = -lambda2 r."
    given: {thdd: "-lam2/(m*(R + r))"}
    lhs: "m*r**2*((R + r)/r*thdd)"
    rhs: "-lam2*r"
  - id: equation-2-reduced
    kind: identity
    text: "Solving (2) using the constraints, m(R + r) theta'' + m g sin theta = lambda2"
    note: >-
      Checked from the Lagrangian: (d/dt dL/dtheta' - dL/dtheta - lambda2 (R + r))/(R + r) at rho = R + r,
      rho' = rho'' = 0, against the printed equation written as lhs - rhs.
    given: {L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"}
    lhs: "m*(R + r)*theta_ddot + m*g*sin(theta) - lam2"
    rhs: "subs(subs(subs(EL(L, theta) - lam2*(R + r), rho_ddot, 0), rho_dot, 0), rho, R + r)/(R + r)"
    expect: false
    consequence: step
    erratum: >-
      Carries the sign slip of (2): with rho = R + r the theta equation is m(R + r) theta'' - m g sin theta = lambda2.
      (The reduction of the printed (2) is right.)
  - id: equation-2-reduced-corrected
    kind: identity
    text: "(corrected) m(R + r) theta'' - m g sin theta = lambda2"
    corrects: equation-2-reduced
    given: {L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"}
    lhs: "m*(R + r)*theta_ddot - m*g*sin(theta) - lam2"
    rhs: "subs(subs(subs(EL(L, theta) - lam2*(R + r), rho_ddot, 0), rho_dot, 0), rho, R + r)/(R + r)"
  - id: equation-5
    kind: identity
    text: "theta'' = (lambda2 - m g sin theta)/(m(R + r)) (5)"
    note: "Checked from the Lagrangian: the theta equation at rho = R + r, rho' = rho'' = 0 is satisfied by this theta''."
    given:
      L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
      thdd: "(lam2 - m*g*sin(theta))/(m*(R + r))"
    lhs: "subs(subs(subs(subs(EL(L, theta) - lam2*(R + r), rho_ddot, 0), rho_dot, 0), rho, R + r), theta_ddot, thdd)"
    rhs: "0"
    expect: false
    consequence: step
    erratum: >-
      Carries the sign slip of (2): theta'' = (lambda2 + m g sin theta)/(m(R + r)). (The printed (5) solves the
      printed reduced (2) correctly.)
  - id: equation-5-corrected
    kind: identity
    text: "(corrected) theta'' = (lambda2 + m g sin theta)/(m(R + r))"
    corrects: equation-5
    given:
      L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
      thdd: "(lam2 + m*g*sin(theta))/(m*(R + r))"
    lhs: "subs(subs(subs(subs(EL(L, theta) - lam2*(R + r), rho_ddot, 0), rho_dot, 0), rho, R + r), theta_ddot, thdd)"
    rhs: "0"
  - id: equation-6
    kind: identity
    text: "Setting (4) = (5): -lambda2 = lambda2 - m g sin theta, lambda2 = (m g/2) sin theta (6)"
    note: >-
      Checked from the Lagrangian: with lambda2 of (6), theta'' of (4) (itself checked in equation-4 against the phi
      equation) must satisfy the theta equation at rho = R + r, rho' = rho'' = 0.
    given:
      L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
      lam2: "m*g/2*sin(theta)"
      thdd: "-lam2/(m*(R + r))"
    lhs: "subs(subs(subs(subs(EL(L, theta) - lam2*(R + r), rho_ddot, 0), rho_dot, 0), rho, R + r), theta_ddot, thdd)"
    rhs: "0"
    expect: false
    consequence: step
    erratum: >-
      Carries the sign slip of (2): (4) = (5) reads -lambda2 = lambda2 + m g sin theta, so lambda2 = -(m g/2) sin theta.
      (The algebra from the printed (4) and (5) is right.)
  - id: equation-6-corrected
    kind: identity
    text: "(corrected) -lambda2 = lambda2 + m g sin theta, lambda2 = -(m g/2) sin theta"
    corrects: equation-6
    given:
      L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
      lam2: "-m*g/2*sin(theta)"
      thdd: "-lam2/(m*(R + r))"
    lhs: "subs(subs(subs(subs(EL(L, theta) - lam2*(R + r), rho_ddot, 0), rho_dot, 0), rho, R + r), theta_ddot, thdd)"
    rhs: "0"
  - id: theta-ddot
    kind: equations-of-motion
    text: "Plugging (6) into (4) yields a differential equation for theta: theta'' = -g/(2(R + r)) sin theta"
    note: >-
      Checked as the theta equation of the text's L with both constraints substituted (rho = R + r, rho' = 0,
      phi' = (R + r) theta'/r), which eliminates the multipliers.
    lagrangian: "subs(subs(subs(m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta), rho_dot, 0), rho, R + r), phi_dot, (R + r)*theta_dot/r)"
    equations: {theta: "theta_ddot = -g/(2*(R + r))*sin(theta)"}
    expect: false
    consequence: step
    erratum: >-
      Carries the sign slip of (2): the hoop accelerates away from the top, theta'' = +g sin theta/(2(R + r)).
      (It follows correctly from the printed (4) and (6).)
  - id: theta-ddot-corrected
    kind: equations-of-motion
    text: "(corrected) theta'' = g/(2(R + r)) sin theta"
    corrects: theta-ddot
    lagrangian: "subs(subs(subs(m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta), rho_dot, 0), rho, R + r), phi_dot, (R + r)*theta_dot/r)"
    equations: {theta: "theta_ddot = g/(2*(R + r))*sin(theta)"}
    survivors: >-
      sign @ lagrangian (the constrained L negated as a whole): equivalent. Negating a Lagrangian negates its Euler-
      Lagrange expression, and the theta equation is accepted up to a constant factor (1/(2 m (R + r)^2) for the
      claim, -1/(2 m (R + r)^2) for the mutant): -L and L have the same equation of motion, so the mutant says what
      the claim says. A slip that changes the relative sign of the terms of L (the potential against the kinetic
      terms) does change the sign of theta'', which is what theta-ddot's erratum is about.
  - id: trial-solution
    kind: identity
    text: "trying theta'^2 = A + B cos theta; taking the derivative, 2 theta' theta'' = -B sin theta theta'; theta'' = -(B/2) sin theta"
    lhs: ["Dt(theta_dot**2)", "Dt(A + B*cos(theta))", "-B*sin(theta)*theta_dot/(2*theta_dot)"]
    rhs: ["2*theta_dot*theta_ddot", "-B*sin(theta)*theta_dot", "-B/2*sin(theta)"]
  - id: b-from-printed
    kind: identity
    text: "Thus B = -g/(R + r) (from theta'' = -(B/2) sin theta and theta'' = -g/(2(R + r)) sin theta)"
    note: "The OCR reads q for g (\"B = − q/(R + r)\"). Checked as: with this B, -(B/2) sin theta equals the printed theta''."
    given: {B: "-g/(R + r)"}
    lhs: "-B/2*sin(theta)"
    rhs: "-g/(2*(R + r))*sin(theta)"
    expect: false
    consequence: step
    erratum: >-
      B does not follow from the printed theta'' = -g sin theta/(2(R + r)), which gives B = +g/(R + r). The printed
      B = -g/(R + r) is the right value for the correct theta'' = +g sin theta/(2(R + r)) (see theta-ddot), so this
      second sign slip cancels the first and the rest of the solution is right.
  - id: b-corrected
    kind: equations-of-motion
    text: "(corrected) B = -g/(R + r) follows from the correct equation of motion theta'' = g sin theta/(2(R + r)) = -(B/2) sin theta"
    corrects: b-from-printed
    note: "Checked as the theta equation of the constrained Lagrangian of theta-ddot, written theta'' = -(B/2) sin theta with the printed B."
    given: {B: "-g/(R + r)"}
    lagrangian: "subs(subs(subs(m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta), rho_dot, 0), rho, R + r), phi_dot, (R + r)*theta_dot/r)"
    equations: {theta: "theta_ddot = -B/2*sin(theta)"}
  - id: constant-a
    kind: identity
    text: "From initial conditions, theta = 0, theta' = 0 at t = 0 we have A: A = -B -> A = g/(R + r)"
    note: "Checked as: with the printed A and B, theta'^2 = A + B cos theta vanishes at theta = 0, and A = -B. OCR: q read as g."
    given: {B: "-g/(R + r)", A: "g/(R + r)"}
    lhs: ["A + B*cos(0)", "A"]
    rhs: ["0", "-B"]
  - id: theta-dot-squared
    kind: identity
    text: "Therefore theta'^2 = g/(R + r) - g/(R + r) cos theta"
    note: >-
      OCR: q read as g. Checked as a first integral of the equation of motion theta'' = g sin theta/(2(R + r))
      (theta-ddot-corrected; the printed A and B give it): along the motion, d/dt of the printed theta'^2 is
      2 theta' theta'', and it vanishes at theta = 0, where the hoop starts at rest.
    given: {W: "g/(R + r) - g/(R + r)*cos(theta)"}
    lhs: ["Dt(W)", "subs(W, theta, 0)"]
    rhs: ["2*theta_dot*g/(2*(R + r))*sin(theta)", 0]
  - id: theta-dot-squared-energy
    kind: identity
    text: "theta'^2 = g/(R + r) - g/(R + r) cos theta, against the conservation of energy from rest at the top"
    note: >-
      First-principles check: the energy T + V of the text's L, with rho = R + r, rho' = 0, phi' = (R + r) theta'/r and
      theta'^2 as printed, equals its value m g (R + r) at theta = 0, theta' = 0.
    given: {W: "g/(R + r) - g/(R + r)*cos(theta)"}
    lhs: "subs(subs(subs(subs(m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) + m*g*rho*cos(theta), rho_dot, 0), rho, R + r), phi_dot, (R + r)*theta_dot/r), theta_dot, sqrt(W))"
    rhs: "m*g*(R + r)"
  - id: lambda1
    kind: derivation
    text: >-
      plug this into equation of motion (1): -m(R + r)(g/(R + r) - g/(R + r) cos theta) + m g cos theta = lambda1;
      -m g + 2 m g cos theta = lambda1; m g (2 cos theta - 1) = lambda1
    note: >-
      The first step is lambda1 from the Lagrangian: d/dt dL/drho' - dL/drho (df1/drho = 1, df2/drho = 0) at
      rho = R + r, rho' = rho'' = 0, with theta'^2 as printed. OCR: q read as g.
    given:
      L: "m/2*(rho_dot**2 + rho**2*theta_dot**2 + r**2*phi_dot**2) - m*g*rho*cos(theta)"
      W: "g/(R + r) - g/(R + r)*cos(theta)"
    steps:
      - "subs(subs(subs(subs(EL(L, rho), rho_ddot, 0), rho_dot, 0), rho, R + r), theta_dot, sqrt(W))"
      - "-m*(R + r)*(g/(R + r) - g/(R + r)*cos(theta)) + m*g*cos(theta)"
      - "-m*g + 2*m*g*cos(theta)"
      - "m*g*(2*cos(theta) - 1)"
  - id: fall-off-condition
    kind: identity
    text: "Setting the force of constraint equal to zero: 2 cos theta0 - 1 = 0, cos theta0 = 1/2 -> theta0 = 60 degrees"
    note: "OCR flattened 1/2 (\"cos θ0 =12\")."
    lhs: ["2*cos(acos(1/2)) - 1", "acos(1/2)"]
    rhs: ["0", "60*pi/180"]
  - id: fall-off-angle
    kind: value
    text: "theta0 = 60 degrees"
    note: "In degrees; arccos(1/2) is 60 degrees exactly, so the value is checked exactly."
    expr: "acos(1/2)*180/pi"
    value: 60
  - id: height-centre-of-mass
    kind: identity
    text: "With our origin at the center of the cylinder, the height that the center of mass of the hoop falls off is h_cm = rho cos(60 degrees) = (1/2) rho"
    lhs: "rho*cos(60*pi/180)"
    rhs: "rho/2"
  - id: height-contact
    kind: identity
    text: "Or if you prefer the height that the hoop's surface stops contact with cylinder: h = (1/2) R"
    note: >-
      First-principles check: the contact point is a distance r from the centre of the hoop towards the centre of the
      cylinder, at height (rho - r) cos theta0 with rho = R + r and theta0 = 60 degrees.
    lhs: "subs(rho - r, rho, R + r)*cos(60*pi/180)"
    rhs: "R/2"
unchecked:
  - text: "The first equation comes from the fact that as long as the hoop is touching the cylinder the center of mass of the hoop is exactly r + R away from the center of the cylinder (f1 = rho - r - R = 0)."
    reason: "geometry of contact in prose; f1 is used in the constraint terms and the equations of motion above"
  - text: "Where theta is the angle rho makes with the vertical and phi is the angle r makes with the vertical."
    reason: "definition of the coordinates (with the figure); used in no-slip and lagrangian"
  - text: "The Lagrangian is T - V where T is the kinetic energy of the hoop about the cylinder and the kinetic energy of the hoop about its center of mass. The potential energy is the height above the center of the cylinder."
    reason: "description in prose; the resulting L is checked from first principles in lagrangian"
  - text: "set lambda1 equal to zero because that will be when the force of the cylinder on the hoop is zero"
    reason: "physical interpretation of the multiplier (the normal force); the condition is checked in fall-off-condition"
