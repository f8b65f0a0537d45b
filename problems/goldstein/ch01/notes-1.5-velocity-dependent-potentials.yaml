source: {document: goldstein-solutions, chapter: 1, problem: "notes 1.5", page: 6}
title: "Chapter notes 1.5: velocity-dependent potentials and the dissipation function"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  q: {nonzero: true, dimension: Q}
  kx: {positive: true, dimension: "M/T"}
  ky: {positive: true, dimension: "M/T"}
  kz: {positive: true, dimension: "M/T"}
  Fx: {real: true, dimension: "M*L/T**2"}
  Fy: {real: true, dimension: "M*L/T**2"}
  phi: {function: [x, y, z, t], dimension: "M*L**2/(T**2*Q)"}
  Ax: {function: [x, y, z, t], dimension: "M*L/(T*Q)"}
  Ay: {function: [x, y, z, t], dimension: "M*L/(T*Q)"}
  Az: {function: [x, y, z, t], dimension: "M*L/(T*Q)"}
  V: {function: [x, y, z], dimension: "M*L**2/T**2"}
  W: {function: [r, theta], dimension: "M*L**2/T**2"}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  z: {real: true, dimension: L}
  r: {real: true, dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [x, y, z, r, theta]
claims:
  - id: lorentz-force-equation
    kind: equations-of-motion
    text: >-
      L = T - U where U is the generalized potential or velocity-dependent potential. For a charge moving in an electric
      and magnetic field, the Lorentz force dictates F = q[E + (v x B)]; the equation of motion for the x-direction,
      identical component wise: m x.. = q[Ex + (v x B)x]
    note: >-
      The notes do not print U; checked with Goldstein's U = q phi - q A . v (SI units, as the notes' F = q[E + v x B]),
      E = -grad(phi) - dA/dt, B = curl A. OCR lost the double overdot of x. All three components.
    given:
      v: "[x_dot, y_dot, z_dot]"
      A: "[Ax, Ay, Az]"
      E: "[-diff(phi, x) - diff(Ax, t), -diff(phi, y) - diff(Ay, t), -diff(phi, z) - diff(Az, t)]"
      B: "[diff(Az, y) - diff(Ay, z), diff(Ax, z) - diff(Az, x), diff(Ay, x) - diff(Ax, y)]"
      vxB: "cross(v, B)"
    lagrangian: "m*dot(v, v)/2 - (q*phi - q*dot(A, v))"
    equations:
      x: "m*x_ddot = q*(dot(E, [1, 0, 0]) + dot(vxB, [1, 0, 0]))"
      y: "m*y_ddot = q*(dot(E, [0, 1, 0]) + dot(vxB, [0, 1, 0]))"
      z: "m*z_ddot = q*(dot(E, [0, 0, 1]) + dot(vxB, [0, 0, 1]))"
  - id: friction-from-dissipation-function
    kind: identity
    text: >-
      Friction is commonly F_fx = -k_x v_x. Rayleigh's dissipation function: F_dis = (1/2) sum_i (k_x v_ix^2 + k_y v_iy^2 + k_z v_iz^2).
      The total frictional force is F_f = -grad_v F_dis
    note: "One particle; grad_v is the gradient with respect to the velocity components."
    given:
      Fdis: "(kx*x_dot**2 + ky*y_dot**2 + kz*z_dot**2)/2"
    lhs: "[-diff(Fdis, x_dot), -diff(Fdis, y_dot), -diff(Fdis, z_dot)]"
    rhs: "[-kx*x_dot, -ky*y_dot, -kz*z_dot]"
  - id: work-against-friction-printed
    kind: identity
    text: "Work done by system against friction: dW_f = -2 F_dis dt"
    note: "Checked per dt: the work done by the system against friction is -F_f . dr = -F_f . v dt."
    given:
      v: "[x_dot, y_dot, z_dot]"
      Fdis: "(kx*x_dot**2 + ky*y_dot**2 + kz*z_dot**2)/2"
      Ff: "[-kx*x_dot, -ky*y_dot, -kz*z_dot]"
    lhs: "-dot(Ff, v)"
    rhs: "-2*Fdis"
    expect: false
    consequence: step
    erratum: >-
      The sign is wrong: the work done by the system against friction is dW_f = -F_f . dr = -F_f . v dt
      = (k_x v_x^2 + k_y v_y^2 + k_z v_z^2) dt = +2 F_dis dt (Goldstein's eq. for dW_f), positive, as the next line of the
      notes ("the rate of energy dissipation due to friction is 2 F_dis") requires. -2 F_dis dt is the work done on the
      system by friction, F_f . dr.
  - id: work-against-friction-corrected
    kind: identity
    text: "(corrected) Work done by system against friction: dW_f = -F_f . dr = 2 F_dis dt"
    corrects: work-against-friction-printed
    given:
      v: "[x_dot, y_dot, z_dot]"
      Fdis: "(kx*x_dot**2 + ky*y_dot**2 + kz*z_dot**2)/2"
      Ff: "[-kx*x_dot, -ky*y_dot, -kz*z_dot]"
    lhs: "-dot(Ff, v)"
    rhs: "2*Fdis"
  - id: dissipation-rate
    kind: identity
    text: "The rate of energy dissipation due to friction is 2 F_dis"
    note: >-
      Checked for a particle with potential V(x, y, z) and friction: d(T + V)/dt = v . (m a + grad V - F_f) - 2 F_dis,
      where the bracket vanishes by the equation of motion m a = -grad V + F_f, so the energy decreases at the rate 2 F_dis.
    given:
      v: "[x_dot, y_dot, z_dot]"
      a: "[x_ddot, y_ddot, z_ddot]"
      gradV: "[diff(V, x), diff(V, y), diff(V, z)]"
      Fdis: "(kx*x_dot**2 + ky*y_dot**2 + kz*z_dot**2)/2"
      Ff: "[-kx*x_dot, -ky*y_dot, -kz*z_dot]"
    lhs: "Dt(m*dot(v, v)/2 + V)"
    rhs: "dot(v, m*a + gradV - Ff) - 2*Fdis"
  - id: generalized-friction-force
    kind: identity
    text: "the component of the generalized force resulting from the force of friction is Q_j = -dF_dis/dq._j"
    note: >-
      OCR lost the overdot (dF_dis/dq_j is read dF_dis/dq-dot_j). Checked from the definition Q_j = F_f . dr/dq_j for a particle
      in the plane in polar coordinates (r, theta), with different k_x, k_y; F_dis is written in the polar velocities
      through v = d/dt (r cos(theta), r sin(theta)).
    given:
      X: "[r*cos(theta), r*sin(theta)]"
      vx: "Dt(r*cos(theta))"
      vy: "Dt(r*sin(theta))"
      Ff: "[-kx*vx, -ky*vy]"
      Fdis: "(kx*vx**2 + ky*vy**2)/2"
    lhs: "[dot(Ff, diff(X, r)), dot(Ff, diff(X, theta))]"
    rhs: "[-diff(Fdis, r_dot), -diff(Fdis, theta_dot)]"
  - id: lagrange-with-dissipation
    kind: equations-of-motion
    text: "In use, both L and F_dis must be specified to obtain the equations of motion: d/dt(dL/dq._j) - dL/dq_j = -dF_dis/dq._j"
    note: "For a particle with L = m v^2/2 - V(x, y, z) this gives Newton's law with the friction force: m x.. = -dV/dx - k_x x., and so on."
    lagrangian: "m*(x_dot**2 + y_dot**2 + z_dot**2)/2 - V"
    dissipation: "(kx*x_dot**2 + ky*y_dot**2 + kz*z_dot**2)/2"
    equations:
      x: "m*x_ddot = -diff(V, x) - kx*x_dot"
      y: "m*y_ddot = -diff(V, y) - ky*y_dot"
      z: "m*z_ddot = -diff(V, z) - kz*z_dot"
  - id: lagrange-with-nonpotential-forces
    kind: equations-of-motion
    text: >-
      If not all the forces acting on the system are derivable from a potential, Lagrange's equations can always be written
      d/dt(dL/dq._j) - dL/dq_j = Q_j, where Q_j represents the forces not arising from a potential
    note: >-
      Checked for a particle in the plane in polar coordinates with L = m (r.^2 + r^2 theta.^2)/2 - W(r, theta) and a constant
      Cartesian force (Fx, Fy) not included in W: Q_r = F . dX/dr, Q_theta = F . dX/dtheta. The equations are Newton's law
      m a = -grad W + F projected on dX/dr and dX/dtheta.
    forces:
      r: "Fx*cos(theta) + Fy*sin(theta)"
      theta: "-Fx*r*sin(theta) + Fy*r*cos(theta)"
    lagrangian: "m*(r_dot**2 + r**2*theta_dot**2)/2 - W"
    equations:
      r: "m*(r_ddot - r*theta_dot**2) = -diff(W, r) + Fx*cos(theta) + Fy*sin(theta)"
      theta: "m*(r**2*theta_ddot + 2*r*r_dot*theta_dot) = -diff(W, theta) - Fx*r*sin(theta) + Fy*r*cos(theta)"
unchecked:
  - text: "The velocity dependent potential is important for the electromagnetic forces on moving charges, the electromagnetic field."
    reason: qualitative remark
