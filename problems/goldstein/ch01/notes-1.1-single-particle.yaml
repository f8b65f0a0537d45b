source: {document: goldstein-solutions, chapter: 1, problem: "notes 1.1", page: 1}
title: "Chapter notes 1.1: mechanics of a single particle"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  V: {function: [x, y, z], dimension: "M*L**2/T**2"}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  z: {real: true, dimension: L}
coordinates: [x, y, z]
claims:
  - id: force-constant-mass
    kind: derivation
    text: "In most cases, mass is constant and force is simplified: F = d/dt(m v) = m dv/dt = m a, with v = dr/dt and a = d^2 r/dt^2"
    note: "Cartesian components; r = (x, y, z)."
    given:
      r: "[x, y, z]"
      v: "Dt(r)"
    steps:
      - "Dt(m*v)"
      - "m*Dt(v)"
      - "m*Dt(Dt(r))"
    survivors: >-
      swap-symbol z -> y @ given.r (r = (x, y, y)): weak by the text. d/dt(m v) = m dv/dt = m d^2r/dt^2 with v = dr/dt
      holds for any path r(t) when m is constant, as the text asserts; (x, y, y) is still a path, so the mutant is
      another true instance. Only a slip in the steps (a missing derivative, m under d/dt treated as varying) can be
      caught.
  - id: torque-is-rate-of-angular-momentum
    kind: identity
    text: "Torque is the time derivative of angular momentum: T = r x F = dL/dt, with L = r x p"
    note: "Checked with p = m v and F = dp/dt = m a (constant mass), explicit components."
    given:
      r: "[x, y, z]"
      p: "m*Dt(r)"
      F: "Dt(p)"
    lhs: "Dt(cross(r, p))"
    rhs: "cross(r, F)"
    survivors: >-
      swap-symbol m -> z @ given.p (p = z r') and drop-factor @ given.p (p = r'): weak by the text. d/dt(r x p) = r x
      dp/dt + r' x p, and r' x p = 0 for any p along r', whatever its scalar factor; with F = dp/dt, as the text has
      it, r x F = dL/dt holds for p = c r' with any c, even a varying one such as z. The text's statement does not
      depend on the mass, so no slip in the factor of p can be caught; a p that is not along r' would be.
  - id: work-kinetic-energy
    kind: derivation
    text: "W12 = m int dv/dt . v dt = m int v . dv/dt dt = m int v . dv; W12 = (m/2)(v2^2 - v1^2) = T2 - T1, T = m v^2/2"
    note: >-
      Checked on the integrands (per dt): m dv/dt . v = m v . dv/dt = d/dt(m v^2/2); integrating d/dt(m v^2/2) from 1 to 2
      gives T2 - T1 (fundamental theorem of calculus, not machine-checked).
    given:
      v: "[x_dot, y_dot, z_dot]"
    steps:
      - "m*dot(Dt(v), v)"
      - "m*dot(v, Dt(v))"
      - "Dt(m*dot(v, v)/2)"
    survivors: >-
      swap-symbol z_dot -> x_dot @ given.v (v = (x., y., x.)): weak by the text. m dv/dt . v = m v . dv/dt = d/dt(m
      v^2/2) holds for any velocity v(t) with m constant, as the text asserts; (x., y., x.) is still a velocity, so
      the mutant is another true instance.
  - id: work-is-potential-drop
    kind: identity
    text: "Potential energy: F = -grad V(r). Work is now V1 - V2. The change is -V."
    note: >-
      Checked on the integrand: along any path F . dr/dt = -dV/dt, so W12 = int F . dr = V1 - V2 (path independent).
      V is a generic function of (x, y, z).
    given:
      F: "[-diff(V, x), -diff(V, y), -diff(V, z)]"
    lhs: "dot(F, [x_dot, y_dot, z_dot])"
    rhs: "-Dt(V)"
  - id: closed-circuit
    kind: identity
    text: "the work done around a closed circuit is zero: the closed-loop integral of F . dr = 0 (for F = -grad V)"
    note: "Checked through Stokes' theorem: the curl of F = -grad V vanishes, so the circulation round any closed circuit is zero."
    given:
      Fx: "-diff(V, x)"
      Fy: "-diff(V, y)"
      Fz: "-diff(V, z)"
    lhs: "[diff(Fz, y) - diff(Fy, z), diff(Fx, z) - diff(Fz, x), diff(Fy, x) - diff(Fx, y)]"
    rhs: "[0, 0, 0]"
  - id: energy-conservation
    kind: identity
    text: "Energy Conservation Theorem for a Particle: If forces acting on a particle are conservative, then the total energy of the particle, T + V, is conserved."
    note: >-
      Checked as d(T + V)/dt = v . (m a + grad V): the bracket is zero by Newton's law m a = F = -grad V, so T + V is constant.
    given:
      v: "[x_dot, y_dot, z_dot]"
      a: "[x_ddot, y_ddot, z_ddot]"
      gradV: "[diff(V, x), diff(V, y), diff(V, z)]"
    lhs: "Dt(m*dot(v, v)/2 + V)"
    rhs: "dot(v, m*a + gradV)"
unchecked:
  - text: "The Conservation Theorem for the Linear Momentum of a Particle states that linear momentum, p, is conserved if the total force F, is zero."
    reason: immediate from F = dp/dt (definition)
  - text: "The Conservation Theorem for the Angular Momentum of a Particle states that angular momentum, L, is conserved if the total torque T, is zero."
    reason: immediate from T = dL/dt, which is checked in torque-is-rate-of-angular-momentum
  - text: "Newton's second law of motion holds in a reference frame that is inertial or Galilean. If friction is present, a system is non-conservative."
    reason: statements of principle in prose
