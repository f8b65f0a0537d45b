source: {document: goldstein-solutions, chapter: 8, problem: "8.25", page: 125}
title: Particle on the helical track of a cylinder turning uniformly, in the lab and in the cylinder's frame
# Page: the OCR marks pages 106 and 133 only; counting the page breaks between them (the lines that
# open with a space) puts the start of 8.25 on page 125.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  a: {positive: true, dimension: L}
  c: {nonzero: true, dimension: L}
  omega: {real: true, dimension: "1/T"}
  psi: {real: true, dimension: 1}
  theta: {real: true, dimension: 1}
  p_psi: {real: true, dimension: "M*L**2/T"}
  p_theta: {real: true, dimension: "M*L**2/T"}
coordinates: [psi, theta]
canonical: {q: [psi, theta], p: [p_psi, p_theta]}
claims:
  # --- laboratory system: psi = theta + phi, phi = omega t
  - id: lab-kinetic-energy
    kind: identity
    text: "with psi = theta + phi and phi = omega t, T = m a^2 (theta' + phi')^2/2 + m c^2 theta'^2/2 may be expressed T = m a^2 psi'^2/2 + m c^2 (psi' - omega)^2/2"
    note: >-
      First-principles check: in the lab the particle is at (a cos(psi), a sin(psi), -c(psi - omega t)) (height -c theta, as in
      8.24, with theta = psi - omega t its angle along the track). OCR lost the overdots.
    lhs: "m*a**2*psi_dot**2/2 + m*c**2*(psi_dot - omega)**2/2"
    rhs: "m*(Dt(a*cos(psi))**2 + Dt(a*sin(psi))**2 + Dt(-c*(psi - omega*t))**2)/2"
  - id: lab-lagrangian
    kind: identity
    text: "U = -m g c (psi - omega t), so L = m(a^2 psi'^2 + c^2 (psi' - omega)^2)/2 + m g c (psi - omega t)"
    note: "U = m g z with z = -c(psi - omega t)."
    lhs: "m*(a**2*psi_dot**2 + c**2*(psi_dot - omega)**2)/2 + m*g*c*(psi - omega*t)"
    rhs: "m*(Dt(a*cos(psi))**2 + Dt(a*sin(psi))**2 + Dt(-c*(psi - omega*t))**2)/2 - m*g*(-c*(psi - omega*t))"
  - id: lab-momentum
    kind: identity
    text: "dL/dq' = p = m a^2 psi' + m c^2 (psi' - omega)"
    given: &Llab
      L: "m*(a**2*psi_dot**2 + c**2*(psi_dot - omega)**2)/2 + m*g*c*(psi - omega*t)"
    lhs: "diff(L, psi_dot)"
    rhs: "m*a**2*psi_dot + m*c**2*(psi_dot - omega)"
  - id: lab-lagrangian-spread
    kind: identity
    text: "L = m a^2 psi'^2/2 + m c^2 psi'^2/2 - m c^2 omega psi' + m c^2 omega^2/2 + m g c (psi - omega t)"
    given: *Llab
    lhs: L
    rhs: "m*a**2*psi_dot**2/2 + m*c**2*psi_dot**2/2 - m*c**2*omega*psi_dot + m*c**2*omega**2/2 + m*g*c*(psi - omega*t)"
  - id: lab-split-printed
    kind: identity
    text: "we find T^-1 from L = q~ T^-1 q/2 + q a + L0, with L0 = m c^2 omega^2/2 + m g c (psi - omega t), T = [ma^2 + mc^2], T^-1 = 1/(m(a^2 + c^2))"
    note: >-
      Read as printed, with T^-1 in the quadratic term; q is the velocity psi' and a the coefficient of the term linear in
      it, -m c^2 omega, from the spread-out L (the text does not name a's value).
    given: *Llab
    lhs: L
    rhs: "psi_dot*(1/(m*(a**2 + c**2)))*psi_dot/2 + psi_dot*(-m*c**2*omega) + m*c**2*omega**2/2 + m*g*c*(psi - omega*t)"
    expect: false
    consequence: step
    erratum: "The quadratic term of L is q~ T q/2, not q~ T^-1 q/2 (the text then reads T = m(a^2 + c^2) off it, and writes L = q~ T q/2 + q a + L0 for the rotating frame)."
  - id: lab-split-corrected
    kind: identity
    text: "(corrected) L = q~ T q/2 + q a + L0 with T = m(a^2 + c^2), a = -m c^2 omega, L0 = m c^2 omega^2/2 + m g c (psi - omega t)"
    corrects: lab-split-printed
    given: *Llab
    lhs: L
    rhs: "psi_dot*(m*a**2 + m*c**2)*psi_dot/2 + psi_dot*(-m*c**2*omega) + m*c**2*omega**2/2 + m*g*c*(psi - omega*t)"
  - id: lab-hamiltonian
    kind: hamiltonian
    text: "H = (p - a) T^-1 (p - a)/2 - L0: H_lab = (p - m c^2 omega)^2/(2m(a^2 + c^2)) - m c^2 omega^2/2 - m g c (psi - omega t)"
    note: "The momentum p of the lab frame is named p_psi."
    lagrangian: "m*(a**2*psi_dot**2 + c**2*(psi_dot - omega)**2)/2 + m*g*c*(psi - omega*t)"
    hamiltonian: "(p_psi - m*c**2*omega)**2/(2*m*(a**2 + c**2)) - m*c**2*omega**2/2 - m*g*c*(psi - omega*t)"
    expect: false
    consequence: result
    erratum: >-
      Sign error: the term of L linear in psi' is -m c^2 omega psi', so a = -m c^2 omega and p - a = p + m c^2 omega
      (p = m(a^2 + c^2) psi' - m c^2 omega gives psi' = (p + m c^2 omega)/(m(a^2 + c^2))). H_lab = (p + m c^2 omega)^2/(2m(a^2 + c^2))
      - m c^2 omega^2/2 - m g c (psi - omega t).
  - id: lab-hamiltonian-corrected
    kind: hamiltonian
    text: "(corrected) H_lab = (p + m c^2 omega)^2/(2m(a^2 + c^2)) - m c^2 omega^2/2 - m g c (psi - omega t)"
    corrects: lab-hamiltonian
    lagrangian: "m*(a**2*psi_dot**2 + c**2*(psi_dot - omega)**2)/2 + m*g*c*(psi - omega*t)"
    hamiltonian: "(p_psi + m*c**2*omega)**2/(2*m*(a**2 + c**2)) - m*c**2*omega**2/2 - m*g*c*(psi - omega*t)"
  - id: lab-time-dependent
    kind: identity
    text: "This is dependent on time"
    note: "Checked as dH_lab/dt (explicit) = m g c omega, which is nonzero for omega != 0; the same for the printed and the corrected H_lab. So dH/dt = dH/dt (explicit) != 0 and H_lab is not conserved."
    given:
      H: "(p_psi - m*c**2*omega)**2/(2*m*(a**2 + c**2)) - m*c**2*omega**2/2 - m*g*c*(psi - omega*t)"
    lhs: "diff(H, t)"
    rhs: "m*g*c*omega"
  - id: lab-not-total-energy
    kind: identity
    text: "This is dependent on time, therefore it is not the total energy: H_lab - (T + U) = m c^2 omega (psi' - omega)"
    note: >-
      The text asserts only that H_lab is not the total energy; the difference is this check's, not printed. H_lab is
      the corrected one (lab-hamiltonian-corrected) at p = m a^2 psi' + m c^2 (psi' - omega) (lab-momentum), and T + U
      the lab's T = m a^2 psi'^2/2 + m c^2 (psi' - omega)^2/2 and U = -m g c (psi - omega t). The difference,
      m c^2 omega theta' (psi' - omega = theta'), vanishes only when the cylinder stands still or the particle does
      not move along the track. (Time dependence does not by itself rule out an energy; the conclusion is right here.)
    given:
      pl: "m*a**2*psi_dot + m*c**2*(psi_dot - omega)"
      H: "(pl + m*c**2*omega)**2/(2*m*(a**2 + c**2)) - m*c**2*omega**2/2 - m*g*c*(psi - omega*t)"
      T: "m*a**2*psi_dot**2/2 + m*c**2*(psi_dot - omega)**2/2"
      U: "-m*g*c*(psi - omega*t)"
    lhs: "H - (T + U)"
    rhs: "m*c**2*omega*(psi_dot - omega)"
  # --- rotating frame: theta, the angle with respect to the cylinder
  - id: rot-angle
    kind: identity
    text: "psi = theta + phi = theta + omega t, psi' = theta' + phi' = theta' + omega"
    lhs: "Dt(theta + omega*t)"
    rhs: "theta_dot + omega"
  - id: rot-lagrangian
    kind: identity
    text: "T = m a^2 (theta' + omega)^2/2 + m c^2 theta'^2/2, U = -m g c theta, L = m a^2 (theta' + omega)^2/2 + m c^2 theta'^2/2 + m g c theta"
    note: "First-principles check: the particle is at (a cos(theta + omega t), a sin(theta + omega t), -c theta)."
    lhs: "m*a**2*(theta_dot + omega)**2/2 + m*c**2*theta_dot**2/2 + m*g*c*theta"
    rhs: "m*(Dt(a*cos(theta + omega*t))**2 + Dt(a*sin(theta + omega*t))**2 + Dt(-c*theta)**2)/2 - m*g*(-c*theta)"
  - id: rot-lagrangian-spread
    kind: identity
    text: "L = [ma^2 + mc^2] theta'^2/2 + m a^2 theta' omega + m a^2 omega^2/2 + m g c theta"
    given: &Lrot
      L: "m*a**2*(theta_dot + omega)**2/2 + m*c**2*theta_dot**2/2 + m*g*c*theta"
    lhs: L
    rhs: "(m*a**2 + m*c**2)*theta_dot**2/2 + m*a**2*theta_dot*omega + m*a**2*omega**2/2 + m*g*c*theta"
  - id: rot-split
    kind: identity
    text: "L = q~ T q/2 + q a + L0 with T = [ma^2 + mc^2], T^-1 = 1/(ma^2 + mc^2), L0 = m a^2 omega/2 + m g c theta"
    note: "OCR '12ma2ω' read as m a^2 omega/2 (the OCR keeps squares as '2', as in 'ma2' and 'mc2ω2' above); a = m a^2 omega from the spread-out L."
    given: *Lrot
    lhs: L
    rhs: "theta_dot*(m*a**2 + m*c**2)*theta_dot/2 + theta_dot*(m*a**2*omega) + m*a**2*omega/2 + m*g*c*theta"
    expect: false
    consequence: result
    erratum: "L0 = m a^2 omega^2/2 + m g c theta: the constant term of the spread-out L, two lines above, is m a^2 omega^2/2; the square on omega is missing."
  - id: rot-split-corrected
    kind: identity
    text: "(corrected) L0 = m a^2 omega^2/2 + m g c theta"
    corrects: rot-split
    given: *Lrot
    lhs: L
    rhs: "theta_dot*(m*a**2 + m*c**2)*theta_dot/2 + theta_dot*(m*a**2*omega) + m*a**2*omega**2/2 + m*g*c*theta"
  - id: rot-t-inverse
    kind: identity
    text: "T^-1 = 1/(ma^2 + mc^2)"
    lhs: "inv(Matrix([[m*a**2 + m*c**2]]))"
    rhs: [["1/(m*a**2 + m*c**2)"]]
  - id: rot-hamiltonian
    kind: hamiltonian
    text: "H = (p - m a^2 omega)^2/(2m(a^2 + c^2)) - m a^2 omega/2 - m g c theta"
    note: "The momentum p of the rotating frame is named p_theta. OCR '12ma2ω' read as m a^2 omega/2, as in L0."
    lagrangian: "m*a**2*(theta_dot + omega)**2/2 + m*c**2*theta_dot**2/2 + m*g*c*theta"
    hamiltonian: "(p_theta - m*a**2*omega)**2/(2*m*(a**2 + c**2)) - m*a**2*omega/2 - m*g*c*theta"
    expect: false
    consequence: result
    erratum: "The constant term is -m a^2 omega^2/2 (from L0 = m a^2 omega^2/2 + m g c theta), not -m a^2 omega/2, which does not even have the dimension of an energy."
  - id: rot-hamiltonian-corrected
    kind: hamiltonian
    text: "(corrected) H = (p - m a^2 omega)^2/(2m(a^2 + c^2)) - m a^2 omega^2/2 - m g c theta"
    corrects: rot-hamiltonian
    lagrangian: "m*a**2*(theta_dot + omega)**2/2 + m*c**2*theta_dot**2/2 + m*g*c*theta"
    hamiltonian: "(p_theta - m*a**2*omega)**2/(2*m*(a**2 + c**2)) - m*a**2*omega**2/2 - m*g*c*theta"
  - id: rot-conserved
    kind: constant-of-motion
    text: "This is not explicitly dependent on time, it is time-independent, thus conserved."
    note: "Checked for the corrected H (the constant-term slip does not affect conservation)."
    quantity: "(p_theta - m*a**2*omega)**2/(2*m*(a**2 + c**2)) - m*a**2*omega**2/2 - m*g*c*theta"
    hamiltonian: "(p_theta - m*a**2*omega)**2/(2*m*(a**2 + c**2)) - m*a**2*omega**2/2 - m*g*c*theta"
    survivors: >-
      coefficient 2 -> 3 @ hamiltonian (-m a^2 omega^2/3 for -m a^2 omega^2/2): equivalent. The term is a constant
      (omega is the cylinder's fixed rate), so the slip adds the constant m a^2 omega^2/6 to H, which changes no
      Poisson bracket: [quantity, H] and the dynamics are the same. The constant term itself is checked in
      rot-hamiltonian-corrected (the Legendre transform), where the same slip is refuted.
unchecked:
  - text: "Identify the physical nature of the Hamiltonian in each case (the rotating-frame H is conserved)"
    reason: "the text gives no identification beyond 'conserved'; nothing further to check"
