source: {document: goldstein-solutions, chapter: 4, problem: "4.15", page: 96}
title: Components of the angular velocity along the space axes in terms of the Euler angles
# Pages: the problem opens on page 96; the components of theta', psi' and phi' are worked out on page 97,
# omega_y and the summary on page 98.
dimensions: true
coordinates: [phi, theta, psi]
symbols:
  theta: {real: true, range: [0, 3.1415], dimension: 1}
  phi: {real: true, dimension: 1}
  psi: {real: true, dimension: 1}
claims:
  - id: theta-components
    kind: identity
    text: >-
      theta' is along the line of nodes ... because the line of nodes is perpendicular to the z space axis
      theta'_z = 0; the angle between the line of nodes and the x axis is only phi: theta'_x = theta' cos phi; theta'_y = theta' sin phi
    note: >-
      OCR lost the overdots (theta for theta', etc.). First-principles check: the line of nodes, in space axes, is the
      x axis turned by phi about z, D~ (1, 0, 0) with Goldstein's D (rotation by phi about z, x-convention).
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
    lhs: "Matrix([[theta_dot*cos(phi)], [theta_dot*sin(phi)], [0]])"
    rhs: "theta_dot*transpose(D)*Matrix([[1], [0], [0]])"
  - id: psi-projection-xy
    kind: identity
    text: "psi' is along the z' body axis ... to get into the xy plane we can take psi'_xy = psi' sin theta"
    note: >-
      First-principles check: z' in space axes is A~ (0, 0, 1), the third row of Goldstein's A = BCD; the length of its
      projection on the xy plane, times psi', is psi' sin theta. theta is sampled in [0, pi], the range of the Euler angle.
      The verdict stays numeric (100 samples agree): both backends reduce the root to |sin theta| and cannot use
      0 <= theta <= pi (a sampling range, not an assumption; Maxima's residue is psi' |sin theta| - psi' sin theta),
      a limit of the harness, not of the text.
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      Cm: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      Bm: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      zp: "transpose(Bm*Cm*D)*Matrix([[0], [0], [1]])"
    lhs: "psi_dot*sqrt(dot(zp, [1, 0, 0])**2 + dot(zp, [0, 1, 0])**2)"
    rhs: "psi_dot*sin(theta)"
  - id: psi-components
    kind: identity
    text: >-
      psi' revolves around z' ... that component depends on the angle between z' and z, which is theta: psi'_z = psi' cos theta;
      after two projections, psi'_x = psi' sin theta sin phi; psi'_y = -psi' sin theta cos phi
    note: "First-principles check: psi' times the space components of the body axis z', A~ (0, 0, 1) with A = BCD (Goldstein's x-convention)."
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      Cm: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      Bm: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
    lhs: "Matrix([[psi_dot*sin(theta)*sin(phi)], [-psi_dot*sin(theta)*cos(phi)], [psi_dot*cos(theta)]])"
    rhs: "psi_dot*transpose(Bm*Cm*D)*Matrix([[0], [0], [1]])"
  - id: phi-components
    kind: identity
    text: "phi' just revolves around z in the first place: phi'_z = phi'; the z axis is perpendicular to the x axis: phi'_x = 0; phi'_y = 0"
    note: "First-principles check: the axis of the first rotation D is the space z axis, the vector that D leaves fixed."
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
    lhs: ["phi_dot*D*Matrix([[0], [0], [1]])", "Matrix([[0], [0], [phi_dot]])"]
    rhs: ["phi_dot*Matrix([[0], [0], [1]])", "phi_dot*Matrix([[0], [0], [1]])"]
  - id: omega-sum
    kind: derivation
    text: >-
      omega_x = theta'_x + psi'_x + phi'_x, omega_y = theta'_y + psi'_y + phi'_y, omega_z = theta'_z + psi'_z + phi'_z:
      omega_z = 0 + psi' cos theta + phi'; omega_x = theta' cos phi + psi' sin theta sin phi + 0;
      omega_y = theta' sin phi - psi' sin theta cos phi + 0
    note: >-
      The first step is the sum theta' n + psi' z' + phi' z of the three angular velocities, with the line of nodes n
      and the body axis z' in space axes from Goldstein's rotation matrices; the second lists the printed components.
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      Cm: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      Bm: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
    steps:
      - "theta_dot*transpose(D)*Matrix([[1], [0], [0]]) + psi_dot*transpose(Bm*Cm*D)*Matrix([[0], [0], [1]]) + phi_dot*Matrix([[0], [0], [1]])"
      - >-
        Matrix([[theta_dot*cos(phi) + psi_dot*sin(theta)*sin(phi) + 0], [theta_dot*sin(phi) - psi_dot*sin(theta)*cos(phi) + 0],
        [0 + psi_dot*cos(theta) + phi_dot]])
  - id: omega-space
    kind: identity
    text: >-
      Here is all the omega's together: omega_x = theta' cos phi + psi' sin theta sin phi,
      omega_y = theta' sin phi - psi' sin theta cos phi, omega_z = psi' cos theta + phi'
    note: >-
      Independent first-principles check, from the rotation alone: with A = BCD (Goldstein's x-convention) carrying space
      components into body components, the space-frame angular velocity matrix dA~/dt A = (0 -w_z w_y; w_z 0 -w_x; -w_y w_x 0)
      must have the printed components.
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      Cm: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      Bm: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      A: "Bm*Cm*D"
      wx: "theta_dot*cos(phi) + psi_dot*sin(theta)*sin(phi)"
      wy: "theta_dot*sin(phi) - psi_dot*sin(theta)*cos(phi)"
      wz: "psi_dot*cos(theta) + phi_dot"
    lhs: "Dt(transpose(A))*A"
    rhs: "Matrix([[0, -wz, wy], [wz, 0, -wx], [-wy, wx, 0]])"
unchecked:
  - text: "theta' -> L.O.N., psi' -> z', phi' -> z (the axes of rotation for theta, psi and phi)"
    reason: "labels of the rotation axes; they are built into the rotation matrices of the checks"
  - text: "If we look at the diagram carefully on page 152, we can see that theta is along the line of nodes"
    reason: a figure of Goldstein's book
  - text: "If phi = 0 we would have projected it right on top of the y-axis! So we can make sure that if phi = 0 we have a zero component for x by multiplying by sin phi"
    reason: "geometric reasoning in prose; its result psi'_x = psi' sin theta sin phi is checked in psi-components"
  - text: "we also have projected it in the opposite direction of the positive y direction, (throw in a negative)"
    reason: "geometric reasoning in prose; its result psi'_y = -psi' sin theta cos phi is checked in psi-components"
