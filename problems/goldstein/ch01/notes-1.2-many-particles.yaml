source: {document: goldstein-solutions, chapter: 1, problem: "notes 1.2", page: 3}
title: "Chapter notes 1.2: mechanics of a system of particles"
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  F1x: {real: true, dimension: "M*L/T**2"}
  F1y: {real: true, dimension: "M*L/T**2"}
  F1z: {real: true, dimension: "M*L/T**2"}
  F2x: {real: true, dimension: "M*L/T**2"}
  F2y: {real: true, dimension: "M*L/T**2"}
  F2z: {real: true, dimension: "M*L/T**2"}
  a1: {real: true, dimension: "M*L/T**2"}
  a2: {real: true, dimension: "M*L/T**2"}
  a3: {real: true, dimension: "M*L/T**2"}
  c1: {real: true, dimension: L}
  c2: {real: true, dimension: L}
  c3: {real: true, dimension: L}
  lam: {real: true, dimension: "M/T**2"}
  rho: {positive: true, dimension: L}
  V1: {function: [x1, y1, z1], dimension: "M*L**2/T**2"}
  V2: {function: [x2, y2, z2], dimension: "M*L**2/T**2"}
  V12: {function: [rho], dimension: "M*L**2/T**2"}
  x1: {real: true, dimension: L}
  y1: {real: true, dimension: L}
  z1: {real: true, dimension: L}
  x2: {real: true, dimension: L}
  y2: {real: true, dimension: L}
  z2: {real: true, dimension: L}
coordinates: [x1, y1, z1, x2, y2, z2]
claims:
  - id: total-momentum
    kind: identity
    text: "Center of mass: R = sum m_i r_i / M. Total linear momentum: P = sum_i m_i dr_i/dt = M dR/dt"
    note: "Checked for two particles with explicit Cartesian components, here and below."
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
    lhs: "m1*Dt(r1) + m2*Dt(r2)"
    rhs: "M*Dt(R)"
    survivors: >-
      swap-symbol y1 -> y2 @ given.r1: weak by the text. P = sum m_i r_i' = M R' with R = sum m_i r_i/M holds for any
      positions (it is the definition of R, differentiated); (x1, y2, z1) is still a position, so the mutant is
      another true instance. No slip in a component of a position can make it fail.
  - id: center-of-mass-motion
    kind: identity
    text: >-
      Center of mass moves as if the total external force were acting on the entire mass of the system concentrated at the
      center of mass. Internal forces that obey Newton's third law have no effect on the motion of the center of mass:
      F(e) = M d^2R/dt^2 = sum_i F_i(e)
    note: >-
      Internal forces F21 = (a1, a2, a3) and F12 = -F21 (the weak law). Checked as: M R'' - (F1(e) + F2(e)) equals the sum
      of m_i r_i'' - F_i(e) - F_ji over the particles, each of which vanishes by the particle's equation of motion.
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
      F1e: "[F1x, F1y, F1z]"
      F2e: "[F2x, F2y, F2z]"
      F21: "[a1, a2, a3]"
      F12: "-F21"
    lhs: "M*Dt(Dt(R)) - (F1e + F2e)"
    rhs: "(m1*Dt(Dt(r1)) - F1e - F21) + (m2*Dt(Dt(r2)) - F2e - F12)"
  - id: angular-momentum-strong-law
    kind: identity
    text: >-
      The strong law of action and reaction is the condition that the internal forces between two particles, in addition to
      being equal and opposite, also lie along the line joining the particles. Then the time derivative of angular momentum
      is the total external torque: dL/dt = N(e)
    note: >-
      F21 = lam (r1 - r2), F12 = -F21. Checked as: dL/dt - N(e) equals the sum of r_i x (m_i r_i'' - F_i(e) - F_ji), each
      bracket vanishing by the particle's equation of motion.
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      F1e: "[F1x, F1y, F1z]"
      F2e: "[F2x, F2y, F2z]"
      F21: "lam*(r1 - r2)"
      F12: "-F21"
      L: "cross(r1, m1*Dt(r1)) + cross(r2, m2*Dt(r2))"
      Ne: "cross(r1, F1e) + cross(r2, F2e)"
    lhs: "Dt(L) - Ne"
    rhs: "cross(r1, m1*Dt(Dt(r1)) - F1e - F21) + cross(r2, m2*Dt(Dt(r2)) - F2e - F12)"
    survivors: >-
      sign @ given.r1 (r1 -> -r1): weak by the text. With F21 = lam (r1 - r2) along the line joining the particles,
      dL/dt - N(e) = sum r_i x (m_i r_i'' - F_i(e) - F_ji) holds for any two positions, because r1 x F21 + r2 x F12 =
      (r1 - r2) x F21 = 0. F21 is built from the given r1, so with -r1 it is lam (-r1 - r2), along the new line
      joining the particles, and the mutant is another true instance of the strong law.
  - id: angular-momentum-weak-law-only
    kind: identity
    text: "Angular Momentum Conservation requires strong law of action and reaction (the weak law alone leaves an internal torque)"
    note: >-
      With F12 = -F21 but F21 = (a1, a2, a3) not along r1 - r2, dL/dt - N(e) = (r1 - r2) x F21 (plus the vanishing
      equation-of-motion brackets), which is not zero in general.
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      F1e: "[F1x, F1y, F1z]"
      F2e: "[F2x, F2y, F2z]"
      F21: "[a1, a2, a3]"
      F12: "-F21"
      L: "cross(r1, m1*Dt(r1)) + cross(r2, m2*Dt(r2))"
      Ne: "cross(r1, F1e) + cross(r2, F2e)"
    lhs: "Dt(L) - Ne"
    rhs: "cross(r1 - r2, F21) + cross(r1, m1*Dt(Dt(r1)) - F1e - F21) + cross(r2, m2*Dt(Dt(r2)) - F2e - F12)"
  - id: angular-momentum-decomposition
    kind: identity
    text: "Total Angular Momentum: L = sum_i r_i x p_i = R x M v + sum_i r'_i x p'_i"
    note: "r'_i = r_i - R, v = dR/dt, p'_i = m_i dr'_i/dt; two particles with explicit components (a vector identity)."
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
      s1: "r1 - R"
      s2: "r2 - R"
    lhs: "cross(r1, m1*Dt(r1)) + cross(r2, m2*Dt(r2))"
    rhs: "cross(R, M*Dt(R)) + cross(s1, m1*Dt(s1)) + cross(s2, m2*Dt(s2))"
  - id: reference-point-independence
    kind: identity
    text: "If the center of mass is at rest wrt the origin then the angular momentum is independent of the point of reference."
    note: >-
      Checked as: about a fixed point with position c = (c1, c2, c3), sum (r_i - c) x p_i = L - c x M dR/dt, so the
      angular momentum about c equals L when dR/dt = 0.
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
      c: "[c1, c2, c3]"
    lhs: "cross(r1 - c, m1*Dt(r1)) + cross(r2 - c, m2*Dt(r2))"
    rhs: "cross(r1, m1*Dt(r1)) + cross(r2, m2*Dt(r2)) - cross(c, M*Dt(R))"
    survivors: >-
      swap-symbol z2 -> z1 @ given.r2: weak by the text. sum (r_i - c) x p_i = L - c x M R' holds for any positions
      and any point c; (x2, y2, z1) is still a position, so the mutant is another true instance. No slip in a
      component of a position can make it fail.
  - id: kinetic-energy-decomposition
    kind: identity
    text: "Total kinetic energy: T = (1/2) sum_i m_i v_i^2 = (1/2) M v^2 + (1/2) sum_i m_i v'_i^2"
    note: "v = dR/dt, v'_i = d(r_i - R)/dt; two particles with explicit components."
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
      u1: "Dt(r1 - R)"
      u2: "Dt(r2 - R)"
    lhs: "(m1*dot(Dt(r1), Dt(r1)) + m2*dot(Dt(r2), Dt(r2)))/2"
    rhs: "M*dot(Dt(R), Dt(R))/2 + (m1*dot(u1, u1) + m2*dot(u2, u2))/2"
    survivors: >-
      swap-symbol y2 -> y1 @ given.r2: weak by the text. T = (1/2) M v^2 + (1/2) sum m_i v'_i^2 (the kinetic energy
      about the centre of mass) holds for any positions, as the text asserts for any system; (x2, y1, z2) is still a
      position, so the mutant is another true instance.
  - id: total-work
    kind: identity
    text: "Total Work: W12 = T2 - T1 where T is the total kinetic energy of the system: T = (1/2) sum_i m_i v_i^2"
    note: "Checked on the integrand: dT/dt = sum_i F_i . v_i with F_i = m_i a_i the total force on particle i."
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
    lhs: "Dt((m1*dot(Dt(r1), Dt(r1)) + m2*dot(Dt(r2), Dt(r2)))/2)"
    rhs: "dot(m1*Dt(Dt(r1)), Dt(r1)) + dot(m2*Dt(Dt(r2)), Dt(r2))"
  - id: total-energy-conserved
    kind: identity
    text: >-
      Total potential energy: V = sum_i V_i + (1/2) sum_{i,j, i != j} V_ij. If the external and internal forces are both
      derivable from potentials it is possible to define a total potential energy such that the total energy T + V is conserved.
    note: >-
      Two particles: (1/2) sum_{i != j} V_ij = (1/2)(V_12 + V_21) = V_12, with V_12 = V12(|r1 - r2|) a generic function of the
      distance, V_1, V_2 generic. F_i = -grad_i V_i - grad_i V_12. Checked as: d(T + V)/dt = sum_i v_i . (m_i a_i - F_i),
      zero by the equations of motion.
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      V: "V1 + V2 + (V12(sqrt(dot(r1 - r2, r1 - r2))) + V12(sqrt(dot(r2 - r1, r2 - r1))))/2"
      T: "(m1*dot(Dt(r1), Dt(r1)) + m2*dot(Dt(r2), Dt(r2)))/2"
      F1: "[-diff(V, x1), -diff(V, y1), -diff(V, z1)]"
      F2: "[-diff(V, x2), -diff(V, y2), -diff(V, z2)]"
    lhs: "Dt(T + V)"
    rhs: "dot(Dt(r1), m1*Dt(Dt(r1)) - F1) + dot(Dt(r2), m2*Dt(Dt(r2)) - F2)"
    where: ["(x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2 > 0"]
unchecked:
  - text: "Newton's third law of motion, equal and opposite forces, does not hold for all forces. It is called the weak law of action and reaction."
    reason: statement of principle
  - text: "Motion of center of mass is unaffected. This is how rockets work in space."
    reason: qualitative remark
  - text: "Conservation Theorem for the Linear Momentum of a System of Particles: If the total external force is zero, the total linear momentum is conserved."
    reason: immediate from dP/dt = M R'' = F(e), checked in total-momentum and center-of-mass-motion
  - text: "Conservation Theorem for Total Angular Momentum: L is constant in time if the applied torque is zero."
    reason: immediate from dL/dt = N(e), checked in angular-momentum-strong-law
  - text: "For rigid bodies the internal potential energy will be constant. For a rigid body the internal forces do no work and the internal potential energy remains constant."
    reason: follows from V_ij depending only on the fixed distances r_ij; not an algebraic claim
