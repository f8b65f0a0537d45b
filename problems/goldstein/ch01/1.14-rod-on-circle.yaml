source: {document: goldstein-solutions, chapter: 1, problem: "1.14", page: 24}
title: Dumbbell whose centre moves on a circle of radius a
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  l: {positive: true, dimension: L}
  a: {positive: true, dimension: L}
  psi: {real: true, dimension: 1}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
coordinates: [psi, theta, phi]
claims:
  - id: kinetic-energy-first-principles
    kind: identity
    text: "T = T1 + T2 = m a^2 psi'^2 + (m l^2/4)(theta'^2 + sin^2 theta phi'^2)"
    note: >-
      First-principles check: the centre is (a cos psi, a sin psi, 0) and the two masses are at the centre
      plus or minus (l/2)(sin theta cos phi, sin theta sin phi, cos theta); T is the sum of m|r'|^2/2 over both.
      OCR lost the overdots throughout; psi', theta', phi' restored.
    given:
      X1: "a*cos(psi) + l/2*sin(theta)*cos(phi)"
      Y1: "a*sin(psi) + l/2*sin(theta)*sin(phi)"
      Z1: "l/2*cos(theta)"
      X2: "a*cos(psi) - l/2*sin(theta)*cos(phi)"
      Y2: "a*sin(psi) - l/2*sin(theta)*sin(phi)"
      Z2: "-l/2*cos(theta)"
    lhs: "m*a**2*psi_dot**2 + m*l**2/4*(theta_dot**2 + sin(theta)**2*phi_dot**2)"
    rhs: "m*(Dt(X1)**2 + Dt(Y1)**2 + Dt(Z1)**2)/2 + m*(Dt(X2)**2 + Dt(Y2)**2 + Dt(Z2)**2)/2"
  - id: t1
    kind: derivation
    text: "T1 = (1/2) M v_cm^2 = (1/2)(2m)(a psi')^2 = m a^2 psi'^2"
    note: "v_cm^2 computed from the centre (a cos psi, a sin psi)."
    steps:
      - "(2*m)*(Dt(a*cos(psi))**2 + Dt(a*sin(psi))**2)/2"
      - "(2*m)*(a*psi_dot)**2/2"
      - "m*a**2*psi_dot**2"
  - id: relative-velocity
    kind: identity
    text: >-
      x = (l/2) sin theta cos phi, y = (l/2) sin theta sin phi, z = (l/2) cos theta;
      x' = (l/2)(cos phi cos theta theta' - sin theta sin phi phi'), y' = (1/2)(sin phi cos theta theta' + sin theta cos phi phi'),
      z' = -(l/2) sin theta theta'
    note: >-
      Printed "y =12(sinφ cos θθ + sin θ cosφφ)": the prefactor of y' is 1/2, where x' and z' have l/2 (printed
      "l" over "2"). The homework version (page 50) prints the same 1/2.
    lhs:
      - "l/2*(cos(phi)*cos(theta)*theta_dot - sin(theta)*sin(phi)*phi_dot)"
      - "(sin(phi)*cos(theta)*theta_dot + sin(theta)*cos(phi)*phi_dot)/2"
      - "-l/2*sin(theta)*theta_dot"
    rhs:
      - "Dt(l/2*sin(theta)*cos(phi))"
      - "Dt(l/2*sin(theta)*sin(phi))"
      - "Dt(l/2*cos(theta))"
    expect: false
    consequence: step
    erratum: >-
      The factor l is missing from y' (it is not even a velocity): with y = (l/2) sin theta sin phi,
      y' = (l/2)(sin phi cos theta theta' + sin theta cos phi phi'). A typo only: the next line squares y' with
      the right factor l^2/4.
  - id: relative-velocity-corrected
    kind: identity
    text: >-
      (corrected) x' = (l/2)(cos phi cos theta theta' - sin theta sin phi phi'), y' = (l/2)(sin phi cos theta theta'
      + sin theta cos phi phi'), z' = -(l/2) sin theta theta'
    corrects: relative-velocity
    lhs:
      - "l/2*(cos(phi)*cos(theta)*theta_dot - sin(theta)*sin(phi)*phi_dot)"
      - "l/2*(sin(phi)*cos(theta)*theta_dot + sin(theta)*cos(phi)*phi_dot)"
      - "-l/2*sin(theta)*theta_dot"
    rhs:
      - "Dt(l/2*sin(theta)*cos(phi))"
      - "Dt(l/2*sin(theta)*sin(phi))"
      - "Dt(l/2*cos(theta))"
  - id: squares
    kind: identity
    text: >-
      x'^2 = l^2/4 cos^2 phi cos^2 theta theta'^2 - 2 (l/2) sin theta sin phi phi' (l/2) cos phi cos theta theta' + l^2/4 sin^2 theta sin^2 phi phi'^2,
      y'^2 = l^2/4 sin^2 phi cos^2 theta theta'^2 + 2 (l/2) sin theta cos phi phi' (l/2) sin phi cos theta theta' + l^2/4 sin^2 theta cos^2 phi phi'^2,
      z'^2 = l^2/4 sin^2 theta theta'^2
    lhs:
      - "l**2/4*cos(phi)**2*cos(theta)**2*theta_dot**2 - 2*(l/2)*sin(theta)*sin(phi)*phi_dot*(l/2)*cos(phi)*cos(theta)*theta_dot + l**2/4*sin(theta)**2*sin(phi)**2*phi_dot**2"
      - "l**2/4*sin(phi)**2*cos(theta)**2*theta_dot**2 + 2*(l/2)*sin(theta)*cos(phi)*phi_dot*(l/2)*sin(phi)*cos(theta)*theta_dot + l**2/4*sin(theta)**2*cos(phi)**2*phi_dot**2"
      - "l**2/4*sin(theta)**2*theta_dot**2"
    rhs:
      - "Dt(l/2*sin(theta)*cos(phi))**2"
      - "Dt(l/2*sin(theta)*sin(phi))**2"
      - "Dt(l/2*cos(theta))**2"
  - id: v-squared
    kind: derivation
    text: >-
      x'^2 + y'^2 + z'^2 = l^2/4 [cos^2 phi cos^2 theta theta'^2 + sin^2 theta sin^2 phi phi'^2 + sin^2 phi cos^2 theta theta'^2
      + sin^2 theta cos^2 phi phi'^2 + sin^2 theta theta'^2] = l^2/4 [cos^2 theta theta'^2 (cos^2 phi + sin^2 phi)
      + sin^2 theta phi'^2 (sin^2 phi + cos^2 phi) + sin^2 theta theta'^2] = l^2/4 (cos^2 theta theta'^2 + sin^2 theta theta'^2
      + sin^2 theta phi'^2) = l^2/4 (theta'^2 + sin^2 theta phi'^2)
    steps:
      - "Dt(l/2*sin(theta)*cos(phi))**2 + Dt(l/2*sin(theta)*sin(phi))**2 + Dt(l/2*cos(theta))**2"
      - "l**2/4*(cos(phi)**2*cos(theta)**2*theta_dot**2 + sin(theta)**2*sin(phi)**2*phi_dot**2 + sin(phi)**2*cos(theta)**2*theta_dot**2 + sin(theta)**2*cos(phi)**2*phi_dot**2 + sin(theta)**2*theta_dot**2)"
      - "l**2/4*(cos(theta)**2*theta_dot**2*(cos(phi)**2 + sin(phi)**2) + sin(theta)**2*phi_dot**2*(sin(phi)**2 + cos(phi)**2) + sin(theta)**2*theta_dot**2)"
      - "l**2/4*(cos(theta)**2*theta_dot**2 + sin(theta)**2*theta_dot**2 + sin(theta)**2*phi_dot**2)"
      - "l**2/4*(theta_dot**2 + sin(theta)**2*phi_dot**2)"
  - id: t2
    kind: identity
    text: "T2 = (1/2) M v^2 = m v^2, with v^2 = l^2/4 (theta'^2 + sin^2 theta phi'^2)"
    note: "M = 2m is the total mass; v is the speed of each mass about the centre of mass. Checked against the two masses' relative motion."
    given: {v2: "l**2/4*(theta_dot**2 + sin(theta)**2*phi_dot**2)"}
    lhs: "(2*m)*v2/2"
    rhs: "m*(Dt(l/2*sin(theta)*cos(phi))**2 + Dt(l/2*sin(theta)*sin(phi))**2 + Dt(l/2*cos(theta))**2)/2 + m*(Dt(-l/2*sin(theta)*cos(phi))**2 + Dt(-l/2*sin(theta)*sin(phi))**2 + Dt(-l/2*cos(theta))**2)/2"
unchecked:
  - text: "T1 is the kinetic energy of the total mass around the center of the circle while T2 is the kinetic energy of the masses about the center of mass"
    reason: explanation in prose (the split itself is checked by kinetic-energy-first-principles)
  - text: "If theta = 90 and phi = 0 then x = l/2 ... If theta = 0, then z = l/2"
    reason: motivation of the parametrization, whose velocities are checked
