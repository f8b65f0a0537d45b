source: {document: goldstein-solutions, chapter: 1, problem: "1.1", page: 8}
title: Rate of change of the kinetic energy, for constant and for time-dependent mass
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  mu: {function: [t], dimension: M}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  z: {real: true, dimension: L}
coordinates: [x, y, z]
claims:
  - id: constant-mass
    kind: derivation
    text: "dT/dt = d(m v^2/2)/dt = m v . v' = m a . v = F . v"
    note: >-
      OCR lost the overdot: "mv · v" is m v . v-dot. Checked in Cartesian components with v = (x', y', z');
      the last step uses Newton's law F = m a, so F . v is written m a . v.
    given:
      v: "[x_dot, y_dot, z_dot]"
      a: "[x_ddot, y_ddot, z_ddot]"
      F: "m*a"
    steps:
      - "Dt(m*dot(v, v)/2)"
      - "m*dot(v, Dt(v))"
      - "m*dot(a, v)"
      - "dot(F, v)"
  - id: variable-mass
    kind: derivation
    text: "with time variable mass, d(mT)/dt = d/dt (p^2/2) = p . p' = F . p"
    note: >-
      OCR lost the overdot: "p · p" is p . p-dot. The mass is a generic function mu(t); T = mu v^2/2,
      p = mu v and F = dp/dt (Newton's law with variable mass).
    given:
      v: "[x_dot, y_dot, z_dot]"
      T: "mu*dot(v, v)/2"
      p: "mu*v"
      F: "Dt(p)"
    steps:
      - "Dt(mu*T)"
      - "Dt(dot(p, p)/2)"
      - "dot(p, Dt(p))"
      - "dot(F, p)"
