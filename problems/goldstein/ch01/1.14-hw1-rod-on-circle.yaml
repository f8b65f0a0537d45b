source: {document: goldstein-solutions, chapter: 1, problem: "1.14", page: 50}
title: "Homework 1 version: kinetic energy of a dumbbell whose center moves on a circle"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  l: {positive: true, dimension: L}
  a: {positive: true, dimension: L}
  M: {positive: true, dimension: M}
  psi: {real: true, dimension: 1}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
coordinates: [psi, theta, phi]
claims:
  - id: t1-center-of-mass
    kind: derivation
    text: "T1 = (1/2) M v_cm^2 = (1/2)(2m)(a psi')^2 = m a^2 psi'^2"
    note: >-
      OCR lost the overdots and the fraction: "T1 =12Mv2 cm =12(2m)(aψ)2 = ma2ψ2" read as T1 = (1/2) M v_cm^2
      = (1/2)(2m)(a psi_dot)^2 = m a^2 psi_dot^2. psi is the angle of the center on the circle (not named in the
      text, which only writes psi_dot). The first step is checked from first principles: the center at
      (a cos psi, a sin psi, 0), M = 2m.
      Page estimated: the problem starts just before the "Page 51" marker, after page 49; no page-50 marker.
    steps:
      - "(2*m)*(Dt(a*cos(psi))**2 + Dt(a*sin(psi))**2)/2"
      - "(2*m)*(a*psi_dot)**2/2"
      - "m*a**2*psi_dot**2"
  - id: t2-about-center
    kind: derivation
    text: "T2 = (1/2) M v^2 = m v^2"
    note: >-
      M = 2m, the total mass; v is the speed of each mass relative to the center of mass. The first step is
      checked from the positions of the two masses relative to the center, +-(l/2)(sin theta cos phi,
      sin theta sin phi, cos theta) (the x, y, z below): their kinetic energies about the center add up to
      (1/2) M v^2, v^2 the squared speed of either.
    given:
      R: "[l/2*sin(theta)*cos(phi), l/2*sin(theta)*sin(phi), l/2*cos(theta)]"
      v2: "dot(Dt(R), Dt(R))"
      M: "2*m"
    steps:
      - "m*dot(Dt(R), Dt(R))/2 + m*dot(Dt(-R), Dt(-R))/2"
      - "M*v2/2"
      - "m*v2"
    survivors: >-
      drop-factor @ given.R (sin theta dropped from the x component of R): weak by the text. At this line the text
      asserts only T2 = (1/2) M v^2 = m v^2, v the speed of either mass about the centre; the claim checks that the
      two masses at +R and -R have kinetic energies adding up to (1/2)(2m)|R'|^2, which holds for every R(theta, phi),
      since |d(-R)/dt| = |dR/dt|. The mutated R is still a position, so the mutant is another true instance. What v^2
      is for the printed R comes later in the text and is checked from the positions in v-squared, kinetic-energy and
      kinetic-energy-first-principles, where a slip in R is caught.
  - id: x-at-theta-90-phi-0
    kind: identity
    text: "If theta = 90 deg and phi = 0 deg then x = l/2, so x = (l/2) sin(theta) cos(phi)"
    given: {theta: "pi/2", phi: 0}
    lhs: "l/2*sin(theta)*cos(phi)"
    rhs: "l/2"
  - id: y-at-theta-90-phi-90
    kind: identity
    text: "If theta = 90 deg and phi = 90 deg then y = l/2, so y = (l/2) sin(theta) sin(phi)"
    given: {theta: "pi/2", phi: "pi/2"}
    lhs: "l/2*sin(theta)*sin(phi)"
    rhs: "l/2"
  - id: z-at-theta-0
    kind: identity
    text: "If theta = 0 deg, then z = l/2, so z = (l/2) cos(theta)"
    given: {theta: 0}
    lhs: "l/2*cos(theta)"
    rhs: "l/2"
  - id: x-dot
    kind: identity
    text: "x' = (l/2)(cos(phi) cos(theta) theta' - sin(theta) sin(phi) phi')"
    lhs: "Dt(l/2*sin(theta)*cos(phi))"
    rhs: "l/2*(cos(phi)*cos(theta)*theta_dot - sin(theta)*sin(phi)*phi_dot)"
  - id: y-dot-printed
    kind: identity
    text: "y' = (1/2)(sin(phi) cos(theta) theta' + sin(theta) cos(phi) phi')"
    note: >-
      Printed "y =12(sinφ cos θθ + sin θ cosφφ)": the prefactor is 1/2, where x' and z' have l/2 (printed
      "l" over "2"). The first version of 1.14 (page 25) prints the same 1/2.
    lhs: "Dt(l/2*sin(theta)*sin(phi))"
    rhs: "(sin(phi)*cos(theta)*theta_dot + sin(theta)*cos(phi)*phi_dot)/2"
    expect: false
    consequence: step
    erratum: >-
      The factor l is missing: with y = (l/2) sin(theta) sin(phi), y' = (l/2)(sin(phi) cos(theta) theta'
      + sin(theta) cos(phi) phi'). A typo only: the next line squares y' with the right factor l^2/4.
  - id: y-dot-corrected
    kind: identity
    text: "(corrected) y' = (l/2)(sin(phi) cos(theta) theta' + sin(theta) cos(phi) phi')"
    corrects: y-dot-printed
    lhs: "Dt(l/2*sin(theta)*sin(phi))"
    rhs: "l/2*(sin(phi)*cos(theta)*theta_dot + sin(theta)*cos(phi)*phi_dot)"
  - id: z-dot
    kind: identity
    text: "z' = -(l/2) sin(theta) theta'"
    lhs: "Dt(l/2*cos(theta))"
    rhs: "-l/2*sin(theta)*theta_dot"
  - id: x-dot-squared
    kind: identity
    text: >-
      x'^2 = (l^2/4) cos^2(phi) cos^2(theta) theta'^2 - 2 (l/2) sin(theta) sin(phi) phi' (l/2) cos(phi) cos(theta) theta'
      + (l^2/4) sin^2(theta) sin^2(phi) phi'^2
    lhs: "(l/2*(cos(phi)*cos(theta)*theta_dot - sin(theta)*sin(phi)*phi_dot))**2"
    rhs: >-
      l**2/4*cos(phi)**2*cos(theta)**2*theta_dot**2 - 2*(l/2)*sin(theta)*sin(phi)*phi_dot*(l/2)*cos(phi)*cos(theta)*theta_dot
      + l**2/4*sin(theta)**2*sin(phi)**2*phi_dot**2
  - id: y-dot-squared
    kind: identity
    text: >-
      y'^2 = (l^2/4) sin^2(phi) cos^2(theta) theta'^2 + 2 (l/2) sin(theta) cos(phi) phi' (l/2) sin(phi) cos(theta) theta'
      + (l^2/4) sin^2(theta) cos^2(phi) phi'^2
    note: "Checked as the square of y' computed from y = (l/2) sin(theta) sin(phi)."
    lhs: "Dt(l/2*sin(theta)*sin(phi))**2"
    rhs: >-
      l**2/4*sin(phi)**2*cos(theta)**2*theta_dot**2 + 2*(l/2)*sin(theta)*cos(phi)*phi_dot*(l/2)*sin(phi)*cos(theta)*theta_dot
      + l**2/4*sin(theta)**2*cos(phi)**2*phi_dot**2
  - id: z-dot-squared
    kind: identity
    text: "z'^2 = (l^2/4) sin^2(theta) theta'^2"
    lhs: "Dt(l/2*cos(theta))**2"
    rhs: "l**2/4*sin(theta)**2*theta_dot**2"
  - id: v-squared
    kind: derivation
    text: >-
      x'^2 + y'^2 + z'^2 = (l^2/4)[cos^2 phi cos^2 theta theta'^2 + sin^2 theta sin^2 phi phi'^2 + sin^2 phi cos^2 theta theta'^2
      + sin^2 theta cos^2 phi phi'^2 + sin^2 theta theta'^2]; v^2 = (l^2/4)[cos^2 theta theta'^2 (cos^2 phi + sin^2 phi)
      + sin^2 theta phi'^2 (sin^2 phi + cos^2 phi) + sin^2 theta theta'^2] = (l^2/4)(cos^2 theta theta'^2
      + sin^2 theta theta'^2 + sin^2 theta phi'^2) = (l^2/4)(theta'^2 + sin^2 theta phi'^2)
    note: "The first step is the sum of the squared velocity components of a mass relative to the center, from its position."
    steps:
      - "Dt(l/2*sin(theta)*cos(phi))**2 + Dt(l/2*sin(theta)*sin(phi))**2 + Dt(l/2*cos(theta))**2"
      - >-
        l**2/4*(cos(phi)**2*cos(theta)**2*theta_dot**2 + sin(theta)**2*sin(phi)**2*phi_dot**2
        + sin(phi)**2*cos(theta)**2*theta_dot**2 + sin(theta)**2*cos(phi)**2*phi_dot**2 + sin(theta)**2*theta_dot**2)
      - >-
        l**2/4*(cos(theta)**2*theta_dot**2*(cos(phi)**2 + sin(phi)**2)
        + sin(theta)**2*phi_dot**2*(sin(phi)**2 + cos(phi)**2) + sin(theta)**2*theta_dot**2)
      - "l**2/4*(cos(theta)**2*theta_dot**2 + sin(theta)**2*theta_dot**2 + sin(theta)**2*phi_dot**2)"
      - "l**2/4*(theta_dot**2 + sin(theta)**2*phi_dot**2)"
  - id: kinetic-energy
    kind: identity
    text: "T = T1 + T2 = m a^2 psi'^2 + (m l^2/4)(theta'^2 + sin^2(theta) phi'^2)"
    note: >-
      T1 + T2 as the text splits T: T1 the kinetic energy of the total mass 2m at the center (a cos psi,
      a sin psi, 0), T2 that of the two masses about the center, at +-R = +-(l/2)(sin theta cos phi,
      sin theta sin phi, cos theta); each from its position.
    given:
      C: "[a*cos(psi), a*sin(psi), 0]"
      R: "[l/2*sin(theta)*cos(phi), l/2*sin(theta)*sin(phi), l/2*cos(theta)]"
      T1: "(2*m)*dot(Dt(C), Dt(C))/2"
      T2: "m*dot(Dt(R), Dt(R))/2 + m*dot(Dt(-R), Dt(-R))/2"
    lhs: "T1 + T2"
    rhs: "m*a**2*psi_dot**2 + m*l**2/4*(theta_dot**2 + sin(theta)**2*phi_dot**2)"
  - id: kinetic-energy-first-principles
    kind: identity
    text: "T = m a^2 psi'^2 + (m l^2/4)(theta'^2 + sin^2(theta) phi'^2), from the positions of the two masses"
    note: >-
      First-principles check: the circle of radius a in the xy plane, the center of the rod at
      (a cos psi, a sin psi, 0), the masses at the center +- (l/2)(sin theta cos phi, sin theta sin phi, cos theta);
      T = sum m |r'|^2 / 2 over both masses.
    given:
      X1: "a*cos(psi) + l/2*sin(theta)*cos(phi)"
      Y1: "a*sin(psi) + l/2*sin(theta)*sin(phi)"
      Z1: "l/2*cos(theta)"
      X2: "a*cos(psi) - l/2*sin(theta)*cos(phi)"
      Y2: "a*sin(psi) - l/2*sin(theta)*sin(phi)"
      Z2: "-l/2*cos(theta)"
    lhs: "m*a**2*psi_dot**2 + m*l**2/4*(theta_dot**2 + sin(theta)**2*phi_dot**2)"
    rhs: "m*(Dt(X1)**2 + Dt(Y1)**2 + Dt(Z1)**2)/2 + m*(Dt(X2)**2 + Dt(Y2)**2 + Dt(Z2)**2)/2"
unchecked:
  - text: "Solve for T2, realizing that the rigid rod is probably not restricted to just the X-Y plane. The Z-axis adds more complexity to the problem."
    reason: modelling remark in prose
  - text: "T1 is the kinetic energy of the total mass around the center of the circle while T2 is the kinetic energy of the masses about the center of mass."
    reason: interpretation in prose (the split is checked by 'kinetic-energy-first-principles')
