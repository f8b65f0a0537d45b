source: {document: goldstein-solutions, chapter: 1, problem: "1.1", page: 47}
title: "Homework 1 version: rate of change of the kinetic energy, dT/dt = F.v and d(mT)/dt = F.p"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  mt: {positive: true, dimension: M}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  z: {real: true, dimension: L}
coordinates: [x, y, z, mt]
claims:
  - id: dt-dt-constant-mass
    kind: derivation
    text: "dT/dt = d((1/2) m v^2)/dt = m v . v' = m a . v = F . v"
    note: >-
      OCR lost the overdot and the fraction: "d( 1 2mv2) dt = mv · v" read as d(m v^2/2)/dt = m v . v_dot.
      Checked in Cartesian components with constant m; F = m a (the equation of motion) is written out as
      m (x'', y'', z'') in the last step.
    steps:
      - "Dt(m*(x_dot**2 + y_dot**2 + z_dot**2)/2)"
      - "m*dot([x_dot, y_dot, z_dot], [x_ddot, y_ddot, z_ddot])"
      - "dot(m*[x_ddot, y_ddot, z_ddot], [x_dot, y_dot, z_dot])"
      - "dot([m*x_ddot, m*y_ddot, m*z_ddot], [x_dot, y_dot, z_dot])"
  - id: mt-is-half-p-squared
    kind: identity
    text: "with time variable mass, mT = p^2/2 (the step d(mT)/dt = d/dt(p^2/2))"
    note: "The mass is a function of time here: m_t below, declared as a coordinate so that Dt differentiates it; p = m v."
    given: {p: "[mt*x_dot, mt*y_dot, mt*z_dot]"}
    lhs: "mt*(mt*(x_dot**2 + y_dot**2 + z_dot**2)/2)"
    rhs: "dot(p, p)/2"
  - id: dmt-dt-variable-mass
    kind: derivation
    text: "d(mT)/dt = d/dt(p^2/2) = p . p' = F . p"
    note: >-
      OCR lost the overdot: "p · p" read as p . p_dot. m = mt(t) is time dependent, p = m v, and the equation of
      motion F = dp/dt is written out as the components Dt(m x'), ... in the last step.
    given: {p: "[mt*x_dot, mt*y_dot, mt*z_dot]"}
    steps:
      - "Dt(mt*(mt*(x_dot**2 + y_dot**2 + z_dot**2)/2))"
      - "Dt(dot(p, p)/2)"
      - "dot(p, [Dt(mt*x_dot), Dt(mt*y_dot), Dt(mt*z_dot)])"
