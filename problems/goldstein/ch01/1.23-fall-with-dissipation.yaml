source: {document: goldstein-solutions, chapter: 1, problem: "1.23", page: 42}
title: Vertical fall with a dissipation function kv^2/2
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  k: {positive: true, dimension: "M/T"}
  C: {real: true, dimension: "L/T"}
  z: {real: true, dimension: L}
coordinates: [z]
claims:
  - id: eom-printed
    kind: equations-of-motion
    text: "L = (1/2) m z'^2 - m g z, F = (1/2) k z'^2; plug and chug and get: m z'' - m g + k z' = 0"
    note: "OCR lost the overdots; read as L = m z_dot^2/2 - m g z, F = k z_dot^2/2, m z_ddot - m g + k z_dot = 0."
    lagrangian: "m*z_dot**2/2 - m*g*z"
    dissipation: "k*z_dot**2/2"
    equations: ["m*z_ddot - m*g + k*z_dot = 0"]
    expect: false
    consequence: rounding
    erratum: >-
      With L = m z'^2/2 - m g z (z measured upward) the Euler-Lagrange equation is m z'' + m g + k z' = 0;
      the printed equation, and the terminal velocity +mg/k that follows, hold only for z measured downward,
      where L = m z'^2/2 + m g z. The text works on with the printed equation: the claims from
      terminal-velocity-balance on are checked against it, that is for z downward (each says so in its note); with
      z upward the same steps give z' = -(mg/k)(1 - e^(-kt/m)), of the same magnitude.
  - id: eom-corrected
    kind: equations-of-motion
    text: "(corrected) with z upward, m z'' + m g + k z' = 0"
    corrects: eom-printed
    lagrangian: "m*z_dot**2/2 - m*g*z"
    dissipation: "k*z_dot**2/2"
    equations: ["m*z_ddot + m*g + k*z_dot = 0"]
  - id: eom-z-downward
    kind: equations-of-motion
    text: "(corrected) with z downward, L = m z'^2/2 + m g z gives the printed m z'' - m g + k z' = 0"
    corrects: eom-printed
    lagrangian: "m*z_dot**2/2 + m*g*z"
    dissipation: "k*z_dot**2/2"
    equations: ["m*z_ddot - m*g + k*z_dot = 0"]
  - id: terminal-velocity-balance
    kind: identity
    text: "at terminal velocity m z'' = 0, so m g = k z' and z' = m g / k"
    note: >-
      Checked on the equation of motion itself, from L and F: at z'' = 0 and z' = mg/k, d/dt dL/dz' - dL/dz
      + dF/dz' vanishes. L = m z'^2/2 + m g z, z downward, the Lagrangian of the printed equation (eom-z-downward):
      the claim holds for the printed, z-downward equation; with the printed L (z upward, see the erratum of
      eom-printed, whose L gives m z'' + m g + k z' = 0) the terminal velocity is -mg/k.
    given: {L: "m*z_dot**2/2 + m*g*z", F: "k*z_dot**2/2"}
    lhs: "subs(subs(EL(L, z) + diff(F, z_dot), z_ddot, 0), z_dot, m*g/k)"
    rhs: 0
  - id: substitution
    kind: identity
    text: "let f = z' - mg/k: m z''/k - mg/k + z' = 0 becomes m f'/k + f = 0"
    note: >-
      m z''/k - mg/k + z' = 0 is the printed equation divided by k: this holds for the printed, z-downward equation
      (eom-z-downward), not for m z'' + m g + k z' = 0, which the printed z-up Lagrangian gives (eom-printed's erratum;
      there f = z' + mg/k).
    lhs: "m*z_ddot/k - m*g/k + z_dot"
    rhs: "m*Dt(z_dot - m*g/k)/k + (z_dot - m*g/k)"
  - id: f-prime
    kind: identity
    text: "Note that f' = z''"
    lhs: "Dt(z_dot - m*g/k)"
    rhs: z_ddot
  - id: exponential-solution
    kind: derivation
    text: "m f'/k + f = 0, f'/f = -k/m, ln f = -(k/m) t + C, f = C e^(-k t/m)"
    note: >-
      Checked on the solution: with f = C e^(-k t/m), f'/f is the derivative of ln f and equals -k/m. The equation
      m f'/k + f = 0 comes from the printed, z-downward equation (substitution); its solution does not depend on
      the direction of z.
    given: {f: "C*exp(-k*t/m)"}
    steps:
      - "diff(f, t)/f"
      - "diff(log(f), t)"
      - "-k/m"
    where: ["C != 0"]
  - id: exponential-solves
    kind: identity
    text: "f = C e^(-k t/m) solves m f'/k + f = 0"
    note: "m f'/k + f = 0 as obtained from the printed, z-downward equation (substitution); it does not depend on the direction of z."
    given: {f: "C*exp(-k*t/m)"}
    lhs: "m*diff(f, t)/k + f"
    rhs: 0
  - id: velocity-solves-eom
    kind: identity
    text: "z' - mg/k = -(mg/k) e^(-k t/m) solves m z'' - m g + k z' = 0"
    note: >-
      Holds for the printed, z-downward equation (eom-z-downward); the printed z-up Lagrangian gives
      m z'' + m g + k z' = 0 (eom-printed's erratum), solved by z' = -(mg/k)(1 - e^(-k t/m)).
    given: {v: "m*g/k - m*g/k*exp(-k*t/m)"}
    lhs: "m*diff(v, t) - m*g + k*v"
    rhs: 0
  - id: velocity-from-rest
    kind: identity
    text: "the boundary condition z' = 0 at t = 0 gives C = -mg/k"
    note: >-
      OCR "at t = 0, z = 0" read as z' = 0 (a fall from rest; the dots are lost). f = z' - mg/k of the printed,
      z-downward equation; with z upward (eom-printed's erratum) f = z' + mg/k and C = +mg/k.
    given: {t: 0, v: "m*g/k + (-m*g/k)*exp(-k*t/m)"}
    lhs: v
    rhs: 0
  - id: maximum-velocity
    kind: identity
    text: "the maximum possible velocity for a fall from rest is v = mg/k"
    note: >-
      The limit of the velocity of velocity-solves-eom: +mg/k for the printed, z-downward equation; with z upward
      (eom-printed's erratum) the velocity tends to -mg/k, a fall at the same speed mg/k.
    lhs: "limit(m*g/k*(1 - exp(-k*t/m)), t, oo)"
    rhs: "m*g/k"
unchecked:
  - text: "Note that at terminal velocity there is no total force acting on you, gravity matches force due to friction"
    reason: physical interpretation in prose
