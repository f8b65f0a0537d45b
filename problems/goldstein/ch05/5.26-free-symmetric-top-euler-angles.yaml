source: {document: goldstein-solutions, chapter: 5, problem: "5.26", page: 116}
title: "Euler angles of the torque-free symmetric top precessing uniformly: theta = theta0, psi = -Omega t + psi0, phi = I3 omega3 t/(I1 cos theta) + phi0"
# Page: counting the page breaks after the marker of page 106 (the lines that open with a space), 5.26 opens
# on page 116; theta' = A sin(...) onwards is on page 117, the values of A and phi on pages 117-118.
dimensions: true
symbols:
  I1: {positive: true, dimension: "M*L**2"}
  I3: {positive: true, dimension: "M*L**2"}
  w1: {real: true, dimension: "1/T"}
  w2: {real: true, dimension: "1/T"}
  w3: {real: true, dimension: "1/T"}
  A: {real: true, dimension: "1/T"}
  Omega: {real: true, dimension: "1/T"}
  delta: {real: true, dimension: 1}
  psi0: {real: true, dimension: 1}
  phi0: {real: true, dimension: 1}
  theta: {real: true, range: [0.1, 3.0], dimension: 1}
  phi: {real: true, dimension: 1}
  psi: {real: true, dimension: 1}
coordinates: [theta, phi, psi]
claims:
  - id: euler-symmetric
    kind: identity
    text: >-
      For an axially symmetric body, symmetry axis Lz, we have I1 = I2, and Euler's equations are
      I1 omega1' = (I1 - I3) omega2 omega3, I2 omega2' = (I3 - I1) omega1 omega3, I3 omega3' = 0
    note: >-
      OCR lost the dots. First-principles check: with no torque, L = (I1 omega1, I2 omega2, I3 omega3) is constant
      in space, so in the body frame dL/dt + omega x L = 0, i.e. I_i omega_i' are the components of L x omega;
      at I2 = I1.
    given: {I2: I1}
    lhs: "cross([I1*w1, I2*w2, I3*w3], [w1, w2, w3])"
    rhs: ["(I1 - I3)*w2*w3", "(I3 - I1)*w1*w3", 0]
  - id: goldstein-solution
    kind: identity
    text: "Following Goldstein, omega1 = A cos Omega t, omega2 = A sin Omega t, where Omega = (I3 - I1)/I1 omega3"
    note: "Checked: they solve the two equations of euler-symmetric (omega3 constant)."
    given:
      Omega: "(I3 - I1)/I1*w3"
      W1: "A*cos(Omega*t)"
      W2: "A*sin(Omega*t)"
    lhs: ["I1*diff(W1, t)", "I1*diff(W2, t)"]
    rhs: ["(I1 - I3)*W2*w3", "(I3 - I1)*W1*w3"]
  - id: omega-components
    kind: identity
    text: >-
      Using the Euler angles in the body fixed frame, omega1 = phi' sin theta sin psi + theta' cos psi,
      omega2 = phi' sin theta cos psi - theta' sin psi, omega3 = phi' cos theta + psi'
    note: >-
      First-principles check, as in 5.4: with Goldstein's rotation A = B C D (x_body = A x_space), the body components
      are the entries of the antisymmetric matrix A dA^T/dt = ((0, -omega3, omega2), (omega3, 0, -omega1), (-omega2, omega1, 0)).
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      E1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      E2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
      E3: "phi_dot*cos(theta) + psi_dot"
    lhs: "B*C*D*transpose(Dt(B*C*D))"
    rhs: "Matrix([[0, -E3, E2], [E3, 0, -E1], [-E2, E1, 0]])"
  - id: phase-form
    kind: identity
    text: >-
      we have omega1 = phi' sin theta sin psi + theta' cos psi = A sin(Omega t + delta) (1),
      omega2 = phi' sin theta cos psi - theta' sin psi = A cos(Omega t + delta) (2), omega3 = phi' cos theta + psi' = constant (3)
    note: >-
      Checked as: the printed omega1(t), omega2(t) solve Euler's equations I1 omega1' = (I1 - I3) omega2 omega3,
      I1 omega2' = (I3 - I1) omega1 omega3 with Omega = (I3 - I1)/I1 omega3, as the solution A cos Omega t, A sin Omega t
      just above does.
    given:
      Omega: "(I3 - I1)/I1*w3"
      W1: "A*sin(Omega*t + delta)"
      W2: "A*cos(Omega*t + delta)"
    lhs: ["I1*diff(W1, t)", "I1*diff(W2, t)"]
    rhs: ["(I1 - I3)*W2*w3", "(I3 - I1)*W1*w3"]
    expect: false
    consequence: step
    erratum: >-
      (1) and (2) are not a form of the solution omega1 = A cos Omega t, omega2 = A sin Omega t: they give
      omega1' = +Omega omega2 and omega2' = -Omega omega1, the equations with Omega -> -Omega. A phase of the solution
      above is omega1 = -A sin(Omega t + delta), omega2 = A cos(Omega t + delta) (delta = pi/2 + the phase). With it the two
      lines that follow give theta' = -A sin(Omega t + delta + psi) and phi' sin theta = A cos(Omega t + delta + psi), so
      the printed conclusions stand; the printed (1) is compensated by two more slips there (theta-dot-printed, phi-dot-printed).
  - id: phase-form-corrected
    kind: identity
    text: "(corrected) omega1 = -A sin(Omega t + delta), omega2 = A cos(Omega t + delta) solve Euler's equations"
    corrects: phase-form
    given:
      Omega: "(I3 - I1)/I1*w3"
      W1: "-A*sin(Omega*t + delta)"
      W2: "A*cos(Omega*t + delta)"
    lhs: ["I1*diff(W1, t)", "I1*diff(W2, t)"]
    rhs: ["(I1 - I3)*W2*w3", "(I3 - I1)*W1*w3"]
  - id: theta-dot-elimination
    kind: derivation
    text: >-
      Multiplying the left hand side of (1) by cos psi and the left hand side of (2) by sin psi, and subtracting them yields
      [phi' sin theta sin psi cos psi + theta' cos^2 psi] - [phi' sin theta cos psi sin psi - theta' sin^2 psi] = theta'
    given: &E
      E1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      E2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
    steps:
      - "E1*cos(psi) - E2*sin(psi)"
      - "(phi_dot*sin(theta)*sin(psi)*cos(psi) + theta_dot*cos(psi)**2) - (phi_dot*sin(theta)*cos(psi)*sin(psi) - theta_dot*sin(psi)**2)"
      - "theta_dot"
  - id: theta-dot-printed
    kind: derivation
    text: "Thus we have theta' = A sin(Omega t + delta) cos psi + A cos(Omega t + delta) sin psi, theta' = A sin(Omega t + delta + psi)"
    note: "The first step is the right-hand sides of (1) and (2) multiplied and subtracted as the text says, (1) cos psi - (2) sin psi."
    given: &PRINTED
      W1: "A*sin(Omega*t + delta)"
      W2: "A*cos(Omega*t + delta)"
    steps:
      - "W1*cos(psi) - W2*sin(psi)"
      - "A*sin(Omega*t + delta)*cos(psi) + A*cos(Omega*t + delta)*sin(psi)"
      - "A*sin(Omega*t + delta + psi)"
    expect: false
    consequence: step
    erratum: >-
      Subtracting (2) sin psi from (1) cos psi gives A sin(Omega t + delta) cos psi - A cos(Omega t + delta) sin psi =
      A sin(Omega t + delta - psi), not the printed sum. With the correct solution omega1 = -A sin(Omega t + delta)
      (phase-form-corrected) it is -A sin(Omega t + delta) cos psi - A cos(Omega t + delta) sin psi = -A sin(Omega t + delta + psi),
      which vanishes where the printed A sin(Omega t + delta + psi) does, so the next steps are unaffected.
  - id: theta-dot-corrected
    kind: derivation
    text: "(corrected) theta' = -A sin(Omega t + delta) cos psi - A cos(Omega t + delta) sin psi = -A sin(Omega t + delta + psi)"
    corrects: theta-dot-printed
    given: &CORRECT
      W1: "-A*sin(Omega*t + delta)"
      W2: "A*cos(Omega*t + delta)"
    steps:
      - "W1*cos(psi) - W2*sin(psi)"
      - "-A*sin(Omega*t + delta)*cos(psi) - A*cos(Omega*t + delta)*sin(psi)"
      - "-A*sin(Omega*t + delta + psi)"
  - id: uniform-precession-psi
    kind: identity
    text: >-
      I assume uniform precession means theta' = 0, no nutation or bobbing up and down. Thus Omega t + delta + psi = n pi
      with n = 0, +-1, +-2..., if n = 0 psi = -Omega t + psi0, where psi0 is the initial angle from the x-axis.
      From this, psi' = -Omega.
    note: "For n = 0, psi0 = -delta. Checked: psi(t) = -Omega t + psi0 makes sin(Omega t + delta + psi) vanish at all t, and psi' = -Omega."
    given:
      psi0: "-delta"
      ps: "-Omega*t + psi0"
    lhs: ["A*sin(Omega*t + delta + ps)", "diff(ps, t)"]
    rhs: [0, "-Omega"]
  - id: phi-dot-elimination
    kind: derivation
    text: >-
      If we multiply the left hand side of (1) by sin psi and the left hand side of (2) by cos psi, and add them:
      [phi' sin theta sin^2 psi + theta' cos psi sin psi] + [phi' sin theta cos^2 psi - theta' sin psi cos psi] = phi' sin theta
    given: *E
    steps:
      - "E1*sin(psi) + E2*cos(psi)"
      - "(phi_dot*sin(theta)*sin(psi)**2 + theta_dot*cos(psi)*sin(psi)) + (phi_dot*sin(theta)*cos(psi)**2 - theta_dot*sin(psi)*cos(psi))"
      - "phi_dot*sin(theta)"
  - id: phi-dot-printed
    kind: derivation
    text: "Thus we have phi' sin theta = A sin(Omega t + delta) sin psi + A cos(Omega t + delta) cos psi, phi' sin theta = A cos(Omega t + delta + psi)"
    note: "The first step is the right-hand sides of (1) and (2) combined as the text says, (1) sin psi + (2) cos psi."
    given: *PRINTED
    steps:
      - "W1*sin(psi) + W2*cos(psi)"
      - "A*sin(Omega*t + delta)*sin(psi) + A*cos(Omega*t + delta)*cos(psi)"
      - "A*cos(Omega*t + delta + psi)"
    expect: false
    consequence: step
    erratum: >-
      Trigonometry: A sin(Omega t + delta) sin psi + A cos(Omega t + delta) cos psi = A cos(Omega t + delta - psi), not
      A cos(Omega t + delta + psi). With the correct solution omega1 = -A sin(Omega t + delta) (phase-form-corrected) the sum is
      -A sin(Omega t + delta) sin psi + A cos(Omega t + delta) cos psi = A cos(Omega t + delta + psi), the printed result.
  - id: phi-dot-corrected
    kind: derivation
    text: "(corrected) phi' sin theta = -A sin(Omega t + delta) sin psi + A cos(Omega t + delta) cos psi = A cos(Omega t + delta + psi)"
    corrects: phi-dot-printed
    given: *CORRECT
    steps:
      - "W1*sin(psi) + W2*cos(psi)"
      - "-A*sin(Omega*t + delta)*sin(psi) + A*cos(Omega*t + delta)*cos(psi)"
      - "A*cos(Omega*t + delta + psi)"
  - id: omega3-plugged
    kind: identity
    text: "Plugging this result into (3): omega3 = A cos theta/sin theta cos(Omega t + psi + delta) + psi'"
    note: >-
      First-principles check: omega3 from the rotation itself, the (2, 1) entry of A dA^T/dt as in omega-components
      (its first column, second component), with the result phi' = A cos(Omega t + delta + psi)/sin theta put in.
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      w3k: "dot(B*C*D*transpose(Dt(B*C*D))*[1, 0, 0], [0, 1, 0])"
    lhs: "subs(w3k, phi_dot, A*cos(Omega*t + delta + psi)/sin(theta))"
    rhs: "A*cos(theta)/sin(theta)*cos(Omega*t + psi + delta) + psi_dot"
  - id: omega3-on-locus
    kind: identity
    text: "Using psi' = -Omega and Omega t + delta + psi = 0, omega3 = A cos theta/sin theta cos(0) - Omega"
    lhs: "subs(subs(A*cos(theta)/sin(theta)*cos(Omega*t + psi + delta) + psi_dot, psi_dot, -Omega), psi, -Omega*t - delta)"
    rhs: "A*cos(theta)/sin(theta)*cos(0) - Omega"
  - id: amplitude
    kind: identity
    text: "omega3 = A cos theta/sin theta cos(0) - Omega: A = (omega3 + Omega) tan theta"
    note: "Checked: the printed A puts back omega3 in the line before."
    given:
      A: "(w3 + Omega)*tan(theta)"
    lhs: "A*cos(theta)/sin(theta)*cos(0) - Omega"
    rhs: w3
  - id: amplitude-value
    kind: derivation
    text: "and since Omega = (I3 - I1)/I1 omega3, A = (omega3 + (I3 - I1)/I1 omega3) tan theta = (I3/I1) omega3 tan theta"
    given:
      Omega: "(I3 - I1)/I1*w3"
    steps:
      - "(w3 + Omega)*tan(theta)"
      - "(w3 + (I3 - I1)/I1*w3)*tan(theta)"
      - "I3/I1*w3*tan(theta)"
  - id: phi-dot-final
    kind: derivation
    text: "With this we can solve for the last Euler angle, phi: phi' = A cos(Omega t + psi + delta)/sin theta = (I3/I1) omega3 tan theta cos(0)/sin theta = I3 omega3/(I1 cos theta)"
    note: "On the locus psi = -Omega t - delta (n = 0) of uniform-precession-psi, with A of amplitude-value."
    given:
      A: "I3/I1*w3*tan(theta)"
      ps: "-Omega*t - delta"
    steps:
      - "A*cos(Omega*t + ps + delta)/sin(theta)"
      - "I3/I1*w3*tan(theta)*cos(0)/sin(theta)"
      - "I3*w3/(I1*cos(theta))"
  - id: phi-integrated
    kind: identity
    text: "phi = I3 omega3/(I1 cos theta) t + phi0"
    lhs: "diff(I3*w3/(I1*cos(theta))*t + phi0, t)"
    rhs: "I3*w3/(I1*cos(theta))"
  - id: solution-first-principles
    kind: identity
    text: "So all together theta = theta0, psi(t) = -Omega t + psi0, phi(t) = I3 omega3/(I1 cos theta) t + phi0"
    note: >-
      First-principles check of the final solution (theta0 is the symbol theta): with these Euler angles as functions of
      t, the body components omega_i = (phi' sin theta sin psi + theta' cos psi, phi' sin theta cos psi - theta' sin psi,
      phi' cos theta + psi') satisfy the torque-free Euler equations with I1 = I2, I1 omega1' = (I1 - I3) omega2 omega3,
      I1 omega2' = (I3 - I1) omega1 omega3, have omega3 equal to the constant omega3, and omega1^2 + omega2^2 = A^2 with
      A = (I3/I1) omega3 tan theta.
    given:
      Omega: "(I3 - I1)/I1*w3"
      th: theta
      ps: "-Omega*t + psi0"
      ph: "I3*w3/(I1*cos(theta))*t + phi0"
      O1: "diff(ph, t)*sin(th)*sin(ps) + diff(th, t)*cos(ps)"
      O2: "diff(ph, t)*sin(th)*cos(ps) - diff(th, t)*sin(ps)"
      O3: "diff(ph, t)*cos(th) + diff(ps, t)"
    lhs: ["I1*diff(O1, t) - (I1 - I3)*O2*O3", "I1*diff(O2, t) - (I3 - I1)*O1*O3", "O3", "O1**2 + O2**2"]
    rhs: [0, 0, w3, "(I3/I1*w3*tan(theta))**2"]
unchecked:
  - text: "This is equation (5.47) of Goldstein, only without the typos."
    reason: "a remark on the textbook"
  - text: "I assume uniform precession means theta' = 0, no nutation or bobbing up and down; with n = 0, +-1, +-2..., take n = 0"
    reason: "the assumption and the choice of branch; their consequences are checked in uniform-precession-psi"
  - text: "psi0 is the initial angle from the x-axis"
    reason: "interpretation of the constant"
