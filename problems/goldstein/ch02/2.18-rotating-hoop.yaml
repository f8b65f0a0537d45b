source: {document: goldstein-solutions, chapter: 2, problem: "2.18", page: 68}
title: Point mass on a hoop rotating about its vertical axis with constant angular speed omega
# Page: the OCR marks pages 67 and 69; Homework 4 opens at the page break between them (page 68).
# h simplified, V_eff, the stationary points and omega0 are printed on page 69.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  a: {positive: true, dimension: L}
  g: {positive: true, dimension: "L/T**2"}
  omega: {positive: true, dimension: "1/T"}
  theta: {real: true, dimension: 1}
  p_theta: {real: true, dimension: "M*L**2/T"}
coordinates: [theta]
canonical: {q: [theta], p: [p_theta]}
claims:
  - id: lagrangian
    kind: identity
    text: "L = (1/2) m a^2 (theta'^2 + omega^2 sin^2 theta) - m g a cos theta"
    note: >-
      OCR lost the overdot and the fraction: "12ma2(θ2 + ω2 sin2 θ)" read as (1/2) m a^2 (theta_dot^2 + omega^2 sin^2 theta).
      First-principles check: theta is measured from the upward z-axis, the hoop's plane turns by omega t, so the mass
      is at (a sin(theta) cos(omega t), a sin(theta) sin(omega t), a cos(theta)); V = m g z is zero at the height of the
      centre and negative at the bottom (theta = pi), as the text says.
    lhs: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"
    rhs: >-
      m*(Dt(a*sin(theta)*cos(omega*t))**2 + Dt(a*sin(theta)*sin(omega*t))**2 + Dt(a*cos(theta))**2)/2
      - m*g*(a*cos(theta))
  - id: equation-of-motion
    kind: equations-of-motion
    text: "d/dt dL/dtheta' - dL/dtheta = 0: m a^2 theta'' = m a^2 omega^2 sin theta cos theta + m g a sin theta"
    note: "OCR lost the dots: \"ma2θ = ma2ω2 sin θ cos θ + mga sin θ\" read with theta_ddot on the left."
    lagrangian: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"
    equations: ["m*a**2*theta_ddot = m*a**2*omega**2*sin(theta)*cos(theta) + m*g*a*sin(theta)"]
  - id: energy-function-expanded
    kind: identity
    text: "h = theta' dL/dtheta' - L; h = theta' m a^2 theta' - (1/2) m a^2 (theta'^2 + omega^2 sin^2 theta) - m g a cos theta"
    note: "OCR lost the dots; read as printed, with - m g a cos theta at the end (the Lagrangian substituted for -L without brackets)."
    given: {L: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"}
    lhs: "theta_dot*diff(L, theta_dot) - L"
    rhs: "theta_dot*m*a**2*theta_dot - m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"
    expect: false
    consequence: step
    erratum: >-
      Missing brackets around L: -L = -(1/2) m a^2 (theta'^2 + omega^2 sin^2 theta) + m g a cos theta, so the last term is
      + m g a cos theta, not - m g a cos theta. The next line ("This simplifies to") has the right sign.
  - id: energy-function-expanded-corrected
    kind: identity
    text: "(corrected) h = theta' m a^2 theta' - [(1/2) m a^2 (theta'^2 + omega^2 sin^2 theta) - m g a cos theta]"
    corrects: energy-function-expanded
    given: {L: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"}
    lhs: "theta_dot*diff(L, theta_dot) - L"
    rhs: "theta_dot*m*a**2*theta_dot - (m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta))"
  - id: energy-function
    kind: identity
    text: "This simplifies to: h = (1/2) m a^2 theta'^2 - ((1/2) m a^2 omega^2 sin^2 theta - m g a cos theta)"
    note: >-
      The OCR prints "12ma2θ" without an exponent on theta; read as (1/2) m a^2 theta_dot^2, as the line before
      (theta' m a^2 theta' - (1/2) m a^2 theta'^2) and the kinetic energy confirm.
    given: {L: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"}
    lhs: "theta_dot*diff(L, theta_dot) - L"
    rhs: "m*a**2*theta_dot**2/2 - (m*a**2*omega**2*sin(theta)**2/2 - m*g*a*cos(theta))"
  - id: hamiltonian
    kind: hamiltonian
    text: "the 'energy function' has an identical value to the Hamiltonian (first-principles check, not printed): H = p^2/(2 m a^2) - (1/2) m a^2 omega^2 sin^2 theta + m g a cos theta"
    note: >-
      The text prints only the words ("the 'energy function' has an identical value to the Hamiltonian"), not a formula
      for H: the formula is this check's, not the text's. First-principles check: the Legendre transform of L, with
      p_theta = m a^2 theta', is h written in the momentum.
    lagrangian: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"
    hamiltonian: "p_theta**2/(2*m*a**2) - (m*a**2*omega**2*sin(theta)**2/2 - m*g*a*cos(theta))"
  - id: energy-function-conserved
    kind: identity
    text: "the Lagrangian does not explicitly depend on time, therefore the energy function, h, is conserved"
    note: >-
      Checked as dh/dt = theta' (d/dt dL/dtheta' - dL/dtheta) - dL/dt with dL/dt = 0: dh/dt vanishes on every motion.
      The constant of motion is h (the problem asks for the constants of motion; the text names h only).
    given: {L: "m*a**2*(theta_dot**2 + omega**2*sin(theta)**2)/2 - m*g*a*cos(theta)"}
    lhs: ["Dt(theta_dot*diff(L, theta_dot) - L)", "diff(L, t)"]
    rhs: ["theta_dot*EL(L, theta)", "0"]
  - id: effective-potential
    kind: identity
    text: "the effective potential is the second term, V_eff = m g a cos theta - (1/2) m a^2 omega^2 sin^2 theta"
    note: "The second term of h is minus the bracket: h - (1/2) m a^2 theta'^2."
    lhs: "m*a**2*theta_dot**2/2 - (m*a**2*omega**2*sin(theta)**2/2 - m*g*a*cos(theta)) - m*a**2*theta_dot**2/2"
    rhs: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2"
  - id: veff-derivative
    kind: derivation
    text: "dV_eff/dtheta = m g a sin theta + m a^2 omega^2 sin theta cos theta = 0; m a sin theta (g + a omega^2 cos theta) = 0"
    note: "Read as printed: no minus signs in either line."
    given: {Veff: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2"}
    steps:
      - "diff(Veff, theta)"
      - "m*g*a*sin(theta) + m*a**2*omega**2*sin(theta)*cos(theta)"
      - "m*a*sin(theta)*(g + a*omega**2*cos(theta))"
    expect: false
    consequence: step
    erratum: >-
      Overall sign: dV_eff/dtheta = -m g a sin theta - m a^2 omega^2 sin theta cos theta = -m a sin theta (g + a omega^2 cos theta).
      Set equal to zero, the sign does not matter, so the stationary points that follow are right; the factorization
      (second step) is right.
  - id: veff-derivative-corrected
    kind: derivation
    text: "(corrected) dV_eff/dtheta = -m g a sin theta - m a^2 omega^2 sin theta cos theta = -m a sin theta (g + a omega^2 cos theta)"
    corrects: veff-derivative
    given: {Veff: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2"}
    steps:
      - "diff(Veff, theta)"
      - "-(m*g*a*sin(theta) + m*a**2*omega**2*sin(theta)*cos(theta))"
      - "-m*a*sin(theta)*(g + a*omega**2*cos(theta))"
  - id: stationary-points
    kind: identity
    text: "This yields three values for theta to obtain a stationary point, theta = 0, theta = pi, theta = arccos(-g/(a omega^2))"
    note: >-
      OCR flattened the fraction "arccos(− g aω2)"; read as arccos(-g/(a omega^2)). Checked: dV_eff/dtheta vanishes at the
      three points. The third is real only for omega >= omega0 (the text's condition for it), hence the where.
    given: {Veff: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2"}
    where: ["omega > sqrt(g/a)"]
    lhs:
      - "subs(diff(Veff, theta), theta, 0)"
      - "subs(diff(Veff, theta), theta, pi)"
      - "subs(diff(Veff, theta), theta, acos(-g/(a*omega**2)))"
    rhs: [0, 0, 0]
  - id: critical-omega
    kind: identity
    text: "some angle that suggests a critical value of omega: omega0 = sqrt(g/a)"
    note: >-
      Checked: at omega = omega0 the argument -g/(a omega^2) of the arccos reaches -1, so the third stationary point
      arccos(-1) = pi merges with the bottom; for omega < omega0 the argument is below -1 and no such real angle exists.
    given: {omega0: "sqrt(g/a)"}
    lhs: ["-g/(a*omega0**2)", "acos(-g/(a*omega0**2))", "1 - g/(a*omega**2)"]
    rhs: ["-1", "pi", "(omega**2 - omega0**2)/omega**2"]
  - id: angle-in-omega0
    kind: identity
    text: "If we speed up this hoop, omega > omega0, our angle theta = arccos(-omega0^2/omega^2)"
    note: "OCR \"arccos(−ω20 ω2)\" read as arccos(-omega0^2/omega^2), the angle arccos(-g/(a omega^2)) with g/a = omega0^2."
    given: {omega0: "sqrt(g/a)"}
    where: ["omega > omega0"]
    lhs: "acos(-omega0**2/omega**2)"
    rhs: "acos(-g/(a*omega**2))"
  - id: top-unstable
    kind: identity
    text: "The top of the hoop is unstable"
    note: >-
      First-principles check of the prose: the curvature of V_eff at the top, theta = 0, is -m a (g + a omega^2) < 0
      (a maximum) for every omega.
    given: {Veff: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2"}
    lhs: "subs(diff(Veff, theta, 2), theta, 0)"
    rhs: "-m*a*(g + a*omega**2)"
  - id: bottom-stability
    kind: identity
    text: "for omega < omega0, theta = pi is stable ... for omega > omega0 ... theta = pi becomes unstable"
    note: >-
      First-principles check of the prose: the curvature of V_eff at the bottom is m a^2 (omega0^2 - omega^2), positive
      (a minimum) for omega < omega0 and negative for omega > omega0.
    given: {Veff: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2", omega0: "sqrt(g/a)"}
    lhs: "subs(diff(Veff, theta, 2), theta, pi)"
    rhs: "m*a**2*(omega0**2 - omega**2)"
  - id: off-bottom-stable
    kind: identity
    text: "If we speed up this hoop, omega > omega0, our angle theta = arccos(-omega0^2/omega^2) is stable"
    note: >-
      First-principles check of the prose: the curvature of V_eff at cos theta = -omega0^2/omega^2 is
      m a^2 (omega^4 - omega0^4)/omega^2, positive (a minimum) for omega > omega0.
    given: {Veff: "m*g*a*cos(theta) - m*a**2*omega**2*sin(theta)**2/2", omega0: "sqrt(g/a)"}
    where: ["omega > omega0"]
    lhs: "subs(diff(Veff, theta, 2), theta, acos(-omega0**2/omega**2))"
    rhs: "m*a**2*(omega**4 - omega0**4)/omega**2"
unchecked:
  - text: "We only need one generalized coordinate, because the radius of the hoop is constant, and the point mass is constrained to this radius, while the angular velocity is constant as well."
    reason: the choice of coordinates, in prose; the Lagrangian it leads to is checked from the Cartesian position
  - text: "Because the 'energy function' has an identical value to the Hamiltonian, the effective potential is the second term"
    reason: the identification of V_eff as the part of h without theta' is a definition; its formula and the Legendre transform are checked
  - text: "If I set omega = omega0 and graph the potential, the only stable minimum is at theta = pi, the bottom."
    reason: "a graph; at omega = omega0 the curvature at the bottom vanishes (bottom-stability), so stability there is decided by higher orders, which the text does not compute"
  - text: "Therefore anything omega < omega0, theta = pi is stable, and is the only stationary point for the particle."
    reason: >-
      an inequality statement (for omega < omega0, g/(a omega^2) > 1 and arccos(-g/(a omega^2)) is not real; see critical-omega);
      read as "the only stable stationary point": the top theta = 0, found by the text itself, stays an (unstable) stationary point for every omega
  - text: "So the point mass moves up the hoop, to a nice place where it is swung around and maintains a stationary orbit."
    reason: physical interpretation in prose
