source: {document: goldstein-solutions, chapter: 5, problem: "5.4", page: 108}
title: Euler's equations of motion from the Lagrange equation for the Euler angle psi
# Page: the OCR marks pages 106 and 133 only; counting the page breaks between them (the lines that
# open with a space) puts the start of Homework 8 on page 108; the partials of the omegas and the
# final equations are on page 109.
dimensions: true
symbols:
  I1: {positive: true, dimension: "M*L**2"}
  I2: {positive: true, dimension: "M*L**2"}
  I3: {positive: true, dimension: "M*L**2"}
  N1: {real: true, dimension: "M*L**2/T**2"}
  N2: {real: true, dimension: "M*L**2/T**2"}
  N3: {real: true, dimension: "M*L**2/T**2"}
  N_psi: {real: true, dimension: "M*L**2/T**2"}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
  psi: {real: true, dimension: 1}
coordinates: [theta, phi, psi]
claims:
  - id: omega-components
    kind: identity
    text: >-
      The components of the angular velocity in terms of Euler angles for the body set of axes are
      omega1 = phi' sin theta sin psi + theta' cos psi, omega2 = phi' sin theta cos psi - theta' sin psi,
      omega3 = phi' cos theta + psi'
    note: >-
      OCR lost the overdots of phi, theta, psi (here and throughout). First-principles check: with Goldstein's
      rotation A = B C D (z, x', z'' convention: D about z by phi, C about the line of nodes by theta, B about the
      body z axis by psi), x_body = A x_space, the body components of omega are the entries of the antisymmetric
      matrix A dA^T/dt = ((0, -omega3, omega2), (omega3, 0, -omega1), (-omega2, omega1, 0)).
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      A: "B*C*D"
      w1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      w2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
      w3: "phi_dot*cos(theta) + psi_dot"
    lhs: "A*transpose(Dt(A))"
    rhs: "Matrix([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])"
  - id: lagrange-form
    kind: identity
    text: >-
      Solving for the equation of motion using the generalized coordinate psi: d/dt(dT/dpsi') - dT/dpsi = N_psi;
      sum_i I_i omega_i d omega_i/d psi - d/dt sum_i I_i omega_i d omega_i/d psi' = N_psi
    note: >-
      T = sum_i (1/2) I_i omega_i^2. The OCR lost the dots: in the second line the first sum is read with
      d omega_i/d psi and the second (under d/dt) with d omega_i/d psi', since d/dt acts on dT/dpsi' =
      sum_i I_i omega_i d omega_i/d psi'; the two lines below (the partials, and the pieces put in) confirm this reading.
      Checked as: the left side of the first line (EL) equals the left side of the second.
    given: &W
      w1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      w2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
      w3: "phi_dot*cos(theta) + psi_dot"
      T: "I1*w1**2/2 + I2*w2**2/2 + I3*w3**2/2"
    lhs: "EL(T, psi)"
    rhs: >-
      I1*w1*diff(w1, psi) + I2*w2*diff(w2, psi) + I3*w3*diff(w3, psi)
      - Dt(I1*w1*diff(w1, psi_dot) + I2*w2*diff(w2, psi_dot) + I3*w3*diff(w3, psi_dot))
    expect: false
    consequence: step
    erratum: >-
      Sign: d/dt(dT/dpsi') - dT/dpsi = d/dt sum_i I_i omega_i d omega_i/dpsi' - sum_i I_i omega_i d omega_i/dpsi; the
      printed second line is its negative, so it equals -N_psi, not N_psi. The slip is carried through the next two
      lines and undone by a second sign slip in the last line (see psi-chain), so the final equation is right.
  - id: lagrange-form-corrected
    kind: identity
    text: "(corrected) d/dt(dT/dpsi') - dT/dpsi = d/dt sum_i I_i omega_i d omega_i/dpsi' - sum_i I_i omega_i d omega_i/dpsi = N_psi"
    corrects: lagrange-form
    given: *W
    lhs: "EL(T, psi)"
    rhs: >-
      Dt(I1*w1*diff(w1, psi_dot) + I2*w2*diff(w2, psi_dot) + I3*w3*diff(w3, psi_dot))
      - (I1*w1*diff(w1, psi) + I2*w2*diff(w2, psi) + I3*w3*diff(w3, psi))
    survivors: >-
      sign @ given.w1 (sin(-psi) for sin(psi) in omega1): weak by what the text asserts. The line is the chain rule for
      T = sum_i I_i omega_i^2/2, d/dt(dT/dpsi') - dT/dpsi = d/dt sum_i I_i omega_i d omega_i/dpsi' - sum_i I_i omega_i
      d omega_i/dpsi, which holds whatever functions of the angles and their rates the omega_i are, so no slip in a
      given omega_i can show here. The omega_i are checked from the rotation matrices in omega-components, their
      partials in partials, and the equation they lead to in euler-psi.
  - id: partials
    kind: identity
    text: >-
      the partials of the angular velocities: d omega1/dpsi = -theta' sin psi + phi' sin theta cos psi,
      d omega2/dpsi = -theta' cos psi - phi' sin theta sin psi, d omega3/dpsi = 0, and
      d omega1/dpsi' = d omega2/dpsi' = 0, d omega3/dpsi' = 1
    note: "The second group is read with psi' (the OCR lost the dots; d omega3/dpsi = 0 is printed just before it)."
    given: *W
    lhs: ["diff(w1, psi)", "diff(w2, psi)", "diff(w3, psi)", "diff(w1, psi_dot)", "diff(w2, psi_dot)", "diff(w3, psi_dot)"]
    rhs: ["-theta_dot*sin(psi) + phi_dot*sin(theta)*cos(psi)", "-theta_dot*cos(psi) - phi_dot*sin(theta)*sin(psi)", 0, 0, 0, 1]
  - id: psi-chain
    kind: derivation
    text: >-
      sum_i I_i omega_i d omega_i/dpsi - d/dt sum_i I_i omega_i d omega_i/dpsi' = N_psi;
      I1 omega1(-theta' sin psi + phi' sin theta cos psi) + I2 omega2(-theta' cos psi - phi' sin theta sin psi) - d/dt I3 omega3 = N_psi.
      This is, pulling out the negative sign on the second term, I1 omega1 (omega2) - I2 omega2 (omega1) - I3 omega3' = N_psi;
      I3 omega3' - omega1 omega2 (I1 - I2) = N_psi
    note: "Each line is set equal to N_psi, so each left side is claimed equal to the next; omega3' is d omega3/dt."
    given: *W
    steps:
      - >-
        I1*w1*diff(w1, psi) + I2*w2*diff(w2, psi) + I3*w3*diff(w3, psi)
        - Dt(I1*w1*diff(w1, psi_dot) + I2*w2*diff(w2, psi_dot) + I3*w3*diff(w3, psi_dot))
      - "I1*w1*(-theta_dot*sin(psi) + phi_dot*sin(theta)*cos(psi)) + I2*w2*(-theta_dot*cos(psi) - phi_dot*sin(theta)*sin(psi)) - Dt(I3*w3)"
      - "I1*w1*w2 - I2*w2*w1 - I3*Dt(w3)"
      - "I3*Dt(w3) - w1*w2*(I1 - I2)"
    expect: false
    consequence: step
    erratum: >-
      The last line changes the sign of the left side but keeps N_psi: I1 omega1 omega2 - I2 omega2 omega1 - I3 omega3' =
      -(I3 omega3' - omega1 omega2 (I1 - I2)). The first three lines are equal to each other (and to -N_psi, see
      lagrange-form); the two sign slips cancel, so the final I3 omega3' - omega1 omega2 (I1 - I2) = N_psi is right.
  - id: psi-chain-corrected
    kind: derivation
    text: >-
      (corrected) d/dt(dT/dpsi') - dT/dpsi = -[I1 omega1(-theta' sin psi + phi' sin theta cos psi) + I2 omega2(-theta' cos psi
      - phi' sin theta sin psi)] + d/dt I3 omega3 = -I1 omega1 omega2 + I2 omega2 omega1 + I3 omega3' = I3 omega3' - omega1 omega2 (I1 - I2) = N_psi
    corrects: psi-chain
    given: *W
    steps:
      - "EL(T, psi)"
      - "-(I1*w1*(-theta_dot*sin(psi) + phi_dot*sin(theta)*cos(psi)) + I2*w2*(-theta_dot*cos(psi) - phi_dot*sin(theta)*sin(psi))) + Dt(I3*w3)"
      - "-I1*w1*w2 + I2*w2*w1 + I3*Dt(w3)"
      - "I3*Dt(w3) - w1*w2*(I1 - I2)"
  - id: euler-psi
    kind: equations-of-motion
    text: "I3 omega3' - omega1 omega2 (I1 - I2) = N_psi (the third of Euler's equations, Eq. (5.39'), with N_psi = N3)"
    note: >-
      Checked as the Lagrange equation for psi of L = T = sum_i (1/2) I_i omega_i^2 with the generalized force N_psi.
      omega3' = d/dt(phi' cos theta + psi') contains psi'' and phi''.
    given:
      w1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      w2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
      w3: "phi_dot*cos(theta) + psi_dot"
    lagrangian: "I1*w1**2/2 + I2*w2**2/2 + I3*w3**2/2"
    forces: {psi: N_psi}
    equations: {psi: "I3*Dt(w3) - w1*w2*(I1 - I2) = N_psi"}
  - id: cyclic-permutations
    kind: identity
    text: >-
      And through cyclic permutations I2 omega2' - omega3 omega1 (I3 - I1) = N2, I1 omega1' - omega2 omega3 (I2 - I3) = N1,
      we have the rest of Euler's equations of motion for a rigid body (stated at the start as
      I1 omega1' - omega2 omega3 (I2 - I3) = N1, I2 omega2' - omega3 omega1 (I3 - I1) = N2, I3 omega3' - omega1 omega2 (I1 - I2) = N3)
    note: >-
      First-principles check that the permuted equations are the other Lagrange equations: with E_i the left sides of
      the three Euler equations, the Lagrange expressions d/dt(dT/dq') - dT/dq for theta, phi, psi are
      sum_i E_i d omega_i/dq', i.e. E1 cos psi - E2 sin psi, E1 sin theta sin psi + E2 sin theta cos psi + E3 cos theta
      and E3, while the generalized forces are N.(d omega/dq'), the same combinations of N1, N2, N3. For sin theta != 0
      the combinations are invertible, so the three Lagrange equations hold exactly when E_i = N_i.
    given:
      w1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      w2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
      w3: "phi_dot*cos(theta) + psi_dot"
      T: "I1*w1**2/2 + I2*w2**2/2 + I3*w3**2/2"
      E1: "I1*Dt(w1) - w2*w3*(I2 - I3)"
      E2: "I2*Dt(w2) - w3*w1*(I3 - I1)"
      E3: "I3*Dt(w3) - w1*w2*(I1 - I2)"
    lhs: ["EL(T, theta)", "EL(T, phi)", "EL(T, psi)"]
    rhs:
      - "E1*diff(w1, theta_dot) + E2*diff(w2, theta_dot) + E3*diff(w3, theta_dot)"
      - "E1*sin(theta)*sin(psi) + E2*sin(theta)*cos(psi) + E3*cos(theta)"
      - "E3"
unchecked:
  - text: "The Lagrangian equation of motion is in the form d/dt(dT/dq_j') - dT/dq_j = Q_j (Goldstein Eq. (1.53))"
    reason: "the general form of Lagrange's equations, quoted; applied to psi in the claims above"
  - text: "The kinetic energy for rotational motion is T = sum_i (1/2) I_i omega_i^2"
    reason: "the kinetic energy in the principal axes, quoted; it is the Lagrangian of the claims above"
  - text: "Now we have all the pieces of the puzzle"
    reason: prose
