source: {document: goldstein-solutions, chapter: 1, problem: "1.9", page: 18}
title: A gauge transformation of the potentials adds a total time derivative to the Lagrangian
note: >-
  Dimensions: Gaussian units, as the text's (q/c) A . v: phi and A are both an energy per charge, and psi,
  with A -> A + grad(psi), an energy per charge times a length.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  q: {nonzero: true, dimension: Q}
  c: {positive: true, dimension: "L/T"}
  phi: {function: [x, y, z, t], dimension: "M*L**2/(T**2*Q)"}
  Ax: {function: [x, y, z, t], dimension: "M*L**2/(T**2*Q)"}
  Ay: {function: [x, y, z, t], dimension: "M*L**2/(T**2*Q)"}
  Az: {function: [x, y, z, t], dimension: "M*L**2/(T**2*Q)"}
  psi: {function: [x, y, z, t], dimension: "M*L**3/(T**2*Q)"}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  z: {real: true, dimension: L}
coordinates: [x, y, z]
claims:
  - id: lagrangian-gives-lorentz-force
    kind: equations-of-motion
    text: "L = (1/2) m v^2 - q phi + (q/c) A . v (the Lagrangian of a particle moving in the electromagnetic field)"
    note: >-
      First-principles check of the printed Lagrangian (Gaussian units): its Euler-Lagrange equations are the
      Lorentz force law m r'' = q (E + v x B/c), with E = -grad(phi) - (1/c) dA/dt and B = curl A.
    given:
      v: "[x_dot, y_dot, z_dot]"
      A: "[Ax, Ay, Az]"
      E: "[-diff(phi, x) - diff(Ax, t)/c, -diff(phi, y) - diff(Ay, t)/c, -diff(phi, z) - diff(Az, t)/c]"
      B: "[diff(Az, y) - diff(Ay, z), diff(Ax, z) - diff(Az, x), diff(Ay, x) - diff(Ax, y)]"
      vxB: "cross(v, B)"
    lagrangian: "m*dot(v, v)/2 - q*phi + q/c*dot(A, v)"
    equations:
      - "m*x_ddot = q*(dot(E, [1, 0, 0]) + dot(vxB, [1, 0, 0])/c)"
      - "m*y_ddot = q*(dot(E, [0, 1, 0]) + dot(vxB, [0, 1, 0])/c)"
      - "m*z_ddot = q*(dot(E, [0, 0, 1]) + dot(vxB, [0, 0, 1])/c)"
  - id: fields-invariant
    kind: identity
    text: "The electromagnetic field is invariant under a gauge transformation A -> A + grad(psi(r, t)), phi -> phi - (1/c) dpsi/dt"
    note: "Checked as: E and B computed from the transformed potentials equal E and B from the old ones (six components)."
    given:
      Axp: "Ax + diff(psi, x)"
      Ayp: "Ay + diff(psi, y)"
      Azp: "Az + diff(psi, z)"
      phip: "phi - diff(psi, t)/c"
    lhs:
      - "-diff(phip, x) - diff(Axp, t)/c"
      - "-diff(phip, y) - diff(Ayp, t)/c"
      - "-diff(phip, z) - diff(Azp, t)/c"
      - "diff(Azp, y) - diff(Ayp, z)"
      - "diff(Axp, z) - diff(Azp, x)"
      - "diff(Ayp, x) - diff(Axp, y)"
    rhs:
      - "-diff(phi, x) - diff(Ax, t)/c"
      - "-diff(phi, y) - diff(Ay, t)/c"
      - "-diff(phi, z) - diff(Az, t)/c"
      - "diff(Az, y) - diff(Ay, z)"
      - "diff(Ax, z) - diff(Az, x)"
      - "diff(Ay, x) - diff(Ax, y)"
  - id: transformed-lagrangian
    kind: derivation
    text: >-
      Upon the gauge transformation: L' = (1/2) m v^2 - q[phi - (1/c) dpsi/dt] + (q/c)[A + grad(psi(r, t))] . v
      = (1/2) m v^2 - q phi + (q/c) A . v + (q/c) dpsi/dt + (q/c) grad(psi(r, t)) . v
      = L + (q/c)[dpsi/dt + grad(psi(r, t)) . v] = L + (q/c) psi.
    note: "OCR lost the overdot of the last line: L' = L + (q/c) dpsi/dt, the total time derivative (Dt)."
    given:
      v: "[x_dot, y_dot, z_dot]"
      A: "[Ax, Ay, Az]"
      gradpsi: "[diff(psi, x), diff(psi, y), diff(psi, z)]"
      L: "m*dot(v, v)/2 - q*phi + q/c*dot(A, v)"
    steps:
      - "m*dot(v, v)/2 - q*(phi - diff(psi, t)/c) + q/c*dot(A + gradpsi, v)"
      - "m*dot(v, v)/2 - q*phi + q/c*dot(A, v) + q/c*diff(psi, t) + q/c*dot(gradpsi, v)"
      - "L + q/c*(diff(psi, t) + dot(gradpsi, v))"
      - "L + q/c*Dt(psi)"
  - id: motion-unaffected
    kind: equations-of-motion
    text: "the Lagrangian is changed but the motion is not: L' gives the same equations of motion"
    note: "The Euler-Lagrange equations of L' = L + (q/c) dpsi/dt are the same Lorentz force equations as those of L."
    given:
      v: "[x_dot, y_dot, z_dot]"
      A: "[Ax, Ay, Az]"
      E: "[-diff(phi, x) - diff(Ax, t)/c, -diff(phi, y) - diff(Ay, t)/c, -diff(phi, z) - diff(Az, t)/c]"
      B: "[diff(Az, y) - diff(Ay, z), diff(Ax, z) - diff(Az, x), diff(Ay, x) - diff(Ax, y)]"
      vxB: "cross(v, B)"
      gradpsi: "[diff(psi, x), diff(psi, y), diff(psi, z)]"
    lagrangian: "m*dot(v, v)/2 - q*(phi - diff(psi, t)/c) + q/c*dot(A + gradpsi, v)"
    equations:
      - "m*x_ddot = q*(dot(E, [1, 0, 0]) + dot(vxB, [1, 0, 0])/c)"
      - "m*y_ddot = q*(dot(E, [0, 1, 0]) + dot(vxB, [0, 1, 0])/c)"
      - "m*z_ddot = q*(dot(E, [0, 0, 1]) + dot(vxB, [0, 0, 1])/c)"
  - id: previous-problem-relation
    kind: identity
    text: "In the previous problem it was shown that d/dt dpsi./dq. = dpsi./dq for psi differentiable but arbitrary"
    note: "OCR lost the overdots (printed d/dt dpsi/dq = dpsi/dq); read with psi. = dpsi/dt total, for q = x, y, z."
    lhs:
      - "Dt(diff(Dt(psi), x_dot)) - diff(Dt(psi), x)"
      - "Dt(diff(Dt(psi), y_dot)) - diff(Dt(psi), y)"
      - "Dt(diff(Dt(psi), z_dot)) - diff(Dt(psi), z)"
    rhs: [0, 0, 0]
unchecked:
  - text: "there are many Lagrangians that may describe the motion of a system, there is no unique Lagrangian"
    reason: conclusion in prose
