source: {document: goldstein-solutions, chapter: 1, problem: "1.19", page: 35}
title: Lagrange equations of the spherical pendulum
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  l: {positive: true, dimension: L}
  theta: {real: true, range: [0.2, 2.9], dimension: 1}
  phi: {real: true, dimension: 1}
coordinates: [theta, phi]
claims:
  - id: kinetic-energy
    kind: identity
    text: "T = (1/2) m l^2 (theta'^2 + sin^2 theta phi'^2)"
    note: >-
      Page 35 estimated: the problem starts just before the marker of page 36. First-principles check: the mass
      is at (l sin theta cos phi, l sin theta sin phi, l cos theta), theta measured from the positive z-axis.
    lhs: "m*l**2*(theta_dot**2 + sin(theta)**2*phi_dot**2)/2"
    rhs: "m*(Dt(l*sin(theta)*cos(phi))**2 + Dt(l*sin(theta)*sin(phi))**2 + Dt(l*cos(theta))**2)/2"
  - id: potential-energy
    kind: identity
    text: "V = m g l cos theta (the height of the mass times m g)"
    note: >-
      First-principles check: V is the potential of the weight (0, 0, -m g) on the mass at the position of
      kinetic-energy: -dV/dt is the weight's power, F . r'.
    given: {V: "m*g*l*cos(theta)"}
    lhs: "-Dt(V)"
    rhs: "dot([0, 0, -m*g], Dt([l*sin(theta)*cos(phi), l*sin(theta)*sin(phi), l*cos(theta)]))"
  - id: potential-limits
    kind: identity
    text: "If theta = 0 then V = mgl. If theta = 180 then V = -mgl."
    lhs: "[m*g*l*cos(0), m*g*l*cos(pi)]"
    rhs: "[m*g*l, -m*g*l]"
  - id: theta-pieces
    kind: identity
    text: "dL/dtheta = m l^2 sin theta phi'^2 cos theta + m g l sin theta; d/dt dL/dtheta' = m l^2 theta''"
    given: {L: "m*l**2*(theta_dot**2 + sin(theta)**2*phi_dot**2)/2 - m*g*l*cos(theta)"}
    lhs: ["diff(L, theta)", "Dt(diff(L, theta_dot))"]
    rhs: ["m*l**2*sin(theta)*phi_dot**2*cos(theta) + m*g*l*sin(theta)", "m*l**2*theta_ddot"]
  - id: phi-pieces
    kind: derivation
    text: "d/dt dL/dphi' = d/dt(m l^2 sin^2 theta phi') = m l^2 sin^2 theta phi'' + 2 phi' m l^2 sin theta cos theta"
    note: "OCR lost the overdots; the last term is read as 2 phi' m l^2 sin theta cos theta (no theta' is printed)."
    given: {L: "m*l**2*(theta_dot**2 + sin(theta)**2*phi_dot**2)/2 - m*g*l*cos(theta)"}
    steps:
      - "Dt(diff(L, phi_dot))"
      - "Dt(m*l**2*sin(theta)**2*phi_dot)"
      - "m*l**2*sin(theta)**2*phi_ddot + 2*phi_dot*m*l**2*sin(theta)*cos(theta)"
    expect: false
    consequence: result
    erratum: "d/dt(m l^2 sin^2 theta phi') = m l^2 sin^2 theta phi'' + 2 m l^2 sin theta cos theta theta' phi': the factor theta' is missing from the second term (here and in the final equation)."
  - id: phi-pieces-corrected
    kind: derivation
    text: "(corrected) d/dt(m l^2 sin^2 theta phi') = m l^2 sin^2 theta phi'' + 2 phi' theta' m l^2 sin theta cos theta"
    corrects: phi-pieces
    given: {L: "m*l**2*(theta_dot**2 + sin(theta)**2*phi_dot**2)/2 - m*g*l*cos(theta)"}
    steps:
      - "Dt(diff(L, phi_dot))"
      - "Dt(m*l**2*sin(theta)**2*phi_dot)"
      - "m*l**2*sin(theta)**2*phi_ddot + 2*phi_dot*theta_dot*m*l**2*sin(theta)*cos(theta)"
  - id: equations-of-motion
    kind: equations-of-motion
    text: "L = (1/2) m l^2 (theta'^2 + sin^2 theta phi'^2) - m g l cos theta; m l^2 sin theta phi'^2 cos theta + m g l sin theta - m l^2 theta'' = 0; m l^2 sin^2 theta phi'' + 2 phi' m l^2 sin theta cos theta = 0"
    lagrangian: "m*l**2*(theta_dot**2 + sin(theta)**2*phi_dot**2)/2 - m*g*l*cos(theta)"
    equations:
      - "m*l**2*sin(theta)*phi_dot**2*cos(theta) + m*g*l*sin(theta) - m*l**2*theta_ddot = 0"
      - "m*l**2*sin(theta)**2*phi_ddot + 2*phi_dot*m*l**2*sin(theta)*cos(theta) = 0"
    expect: false
    consequence: result
    erratum: "The phi equation lacks the factor theta' in its second term: m l^2 sin^2 theta phi'' + 2 m l^2 sin theta cos theta theta' phi' = 0. The theta equation is right."
  - id: equations-of-motion-corrected
    kind: equations-of-motion
    text: "(corrected) m l^2 sin theta phi'^2 cos theta + m g l sin theta - m l^2 theta'' = 0; m l^2 sin^2 theta phi'' + 2 m l^2 sin theta cos theta theta' phi' = 0"
    corrects: equations-of-motion
    lagrangian: "m*l**2*(theta_dot**2 + sin(theta)**2*phi_dot**2)/2 - m*g*l*cos(theta)"
    equations:
      - "m*l**2*sin(theta)*phi_dot**2*cos(theta) + m*g*l*sin(theta) - m*l**2*theta_ddot = 0"
      - "m*l**2*sin(theta)**2*phi_ddot + 2*phi_dot*theta_dot*m*l**2*sin(theta)*cos(theta) = 0"
unchecked:
  - text: "at theta = 90 the rod is aligned along the x-y plane, with zero potential ... we should expect a cos in the potential"
    reason: motivation of the potential in prose (the potential is checked)
