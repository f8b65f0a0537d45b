source: {document: goldstein-solutions, chapter: 8, problem: "8.24", page: 123}
title: Particle sliding down a helical track on a freely rotating cylinder
# Page: the OCR marks pages 106 and 133 only; counting the page breaks between them (the lines that
# open with a space) puts the start of 8.24 on page 123.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  a: {positive: true, dimension: L}
  c: {nonzero: true, dimension: L}
  I: {positive: true, dimension: "M*L**2"}
  M: {positive: true, dimension: M}
  rho: {positive: true, dimension: "M/L**3"}
  hc: {positive: true, dimension: L}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
  p_theta: {real: true, dimension: "M*L**2/T"}
  p_phi: {real: true, dimension: "M*L**2/T"}
coordinates: [theta, phi]
canonical: {q: [theta, phi], p: [p_theta, p_phi]}
claims:
  - id: moment-of-inertia
    kind: derivation
    text: "The moment of inertia of a cylinder is I = M a^2/2 = rho pi h a^4/2"
    note: "h is the height of the cylinder (named hc here; h is also the particle's height below). Checked from first principles as the integral of rho r^2 dV over the cylinder, with M = rho pi a^2 h."
    given: {Mc: "rho*pi*a**2*hc"}
    steps:
      - "integrate(rho*hc*2*pi*r**3, (r, 0, a))"
      - "Mc*a**2/2"
      - "rho*pi*hc*a**4/2"
  - id: coil-spacing
    kind: identity
    text: "The relationship between height and angle of rotation for a helix is h = c theta, where c is the distance between the coils of the helix"
    note: "The distance between successive coils is the rise of h = c theta over one turn, theta -> theta + 2 pi."
    lhs: "c*(theta + 2*pi) - c*theta"
    rhs: c
    expect: false
    consequence: step
    erratum: "With h = c theta the coils are 2 pi c apart (one turn is theta -> theta + 2 pi); c is the pitch divided by 2 pi, not the distance between the coils. The Lagrangian and the results use h = c theta and are not affected."
  - id: coil-spacing-corrected
    kind: identity
    text: "(corrected) with h = c theta successive coils are 2 pi c apart"
    corrects: coil-spacing
    lhs: "c*(theta + 2*pi) - c*theta"
    rhs: "2*pi*c"
  - id: particle-rotation-only
    kind: identity
    text: "if the cylinder was not rotating then the rotational kinetic energy of the particle would merely be m a^2 theta'^2/2"
    note: "OCR 'm2 a2θ2' read as (m/2) a^2 theta_dot^2: the particle at radius a, angle theta, with the cylinder fixed (phi = 0)."
    lhs: "m*a**2*theta_dot**2/2"
    rhs: "m*(Dt(a*cos(theta))**2 + Dt(a*sin(theta))**2)/2"
  - id: lagrangian
    kind: identity
    text: "L = I phi'^2/2 + (m/2)[a^2 (theta' + phi')^2 + c^2 theta'^2] + m g c theta"
    note: >-
      First-principles check: the particle is at (a cos(theta + phi), a sin(theta + phi), z) on the track. The sign of
      +m g c theta in L means the height is z = -c theta (theta grows as the particle descends, the particle starting at
      theta = 0 at the top); the text writes h = c theta for the distance along the axis.
    lhs: "I*phi_dot**2/2 + m/2*(a**2*(theta_dot + phi_dot)**2 + c**2*theta_dot**2) + m*g*c*theta"
    rhs: "I*phi_dot**2/2 + m*(Dt(a*cos(theta + phi))**2 + Dt(a*sin(theta + phi))**2 + Dt(-c*theta)**2)/2 - m*g*(-c*theta)"
  - id: t-matrix
    kind: identity
    text: "L = L0 + q~ T q/2 with T = ((ma^2 + mc^2, ma^2), (ma^2, I + ma^2)), q = (theta, phi)"
    given: &L
      L: "I*phi_dot**2/2 + m/2*(a**2*(theta_dot + phi_dot)**2 + c**2*theta_dot**2) + m*g*c*theta"
    lhs: [["diff(L, theta_dot, theta_dot)", "diff(L, theta_dot, phi_dot)"], ["diff(L, phi_dot, theta_dot)", "diff(L, phi_dot, phi_dot)"]]
    rhs: [["m*a**2 + m*c**2", "m*a**2"], ["m*a**2", "I + m*a**2"]]
  - id: t-inverse
    kind: identity
    text: "T^-1 = 1/((ma^2 + mc^2)(I + ma^2) - m^2 a^4) ((I + ma^2, -ma^2), (-ma^2, m(a^2 + c^2)))"
    lhs: "inv(Matrix([[m*a**2 + m*c**2, m*a**2], [m*a**2, I + m*a**2]]))"
    rhs: "1/((m*a**2 + m*c**2)*(I + m*a**2) - m**2*a**4)*Matrix([[I + m*a**2, -m*a**2], [-m*a**2, m*(a**2 + c**2)]])"
  - id: hamiltonian
    kind: hamiltonian
    text: "H = [p_theta^2 (I + ma^2) - 2 m a^2 p_theta p_phi + p_phi^2 m(a^2 + c^2)] / (2[m(a^2 + c^2)(I + ma^2) - m^2 a^4]) - m g c theta"
    lagrangian: "I*phi_dot**2/2 + m/2*(a**2*(theta_dot + phi_dot)**2 + c**2*theta_dot**2) + m*g*c*theta"
    hamiltonian: "(p_theta**2*(I + m*a**2) - 2*m*a**2*p_theta*p_phi + p_phi**2*m*(a**2 + c**2))/(2*(m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4)) - m*g*c*theta"
  - id: hamilton-equations
    kind: identity
    text: >-
      -dH/dtheta = p_theta' = m g c; -dH/dphi = p_phi' = 0; dH/dp_theta = theta' = ((I + ma^2) p_theta - ma^2 p_phi)/(m(a^2 + c^2)(I + ma^2) - m^2 a^4);
      dH/dp_phi = phi' = (-ma^2 p_theta + p_phi m(a^2 + c^2))/(m(a^2 + c^2)(I + ma^2) - m^2 a^4)
    given: &H
      H: "(p_theta**2*(I + m*a**2) - 2*m*a**2*p_theta*p_phi + p_phi**2*m*(a**2 + c**2))/(2*(m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4)) - m*g*c*theta"
    lhs: ["-diff(H, theta)", "-diff(H, phi)", "diff(H, p_theta)", "diff(H, p_phi)"]
    rhs:
      - "m*g*c"
      - 0
      - "((I + m*a**2)*p_theta - m*a**2*p_phi)/(m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4)"
      - "(-m*a**2*p_theta + p_phi*m*(a**2 + c**2))/(m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4)"
  - id: hamilton-equations-legendre
    kind: identity
    text: "the same four equations against the Lagrangian: at p = dL/dq', theta' and phi' give back the velocities, and p_theta' = dL/dtheta = mgc, p_phi' = dL/dphi = 0"
    note: "Against the Lagrangian: Lagrange's equations read p' = dL/dq, and the velocity equations must invert p = dL/dq'."
    given:
      L: "I*phi_dot**2/2 + m/2*(a**2*(theta_dot + phi_dot)**2 + c**2*theta_dot**2) + m*g*c*theta"
      p_theta: "diff(L, theta_dot)"
      p_phi: "diff(L, phi_dot)"
    lhs:
      - "diff(L, theta)"
      - "diff(L, phi)"
      - "((I + m*a**2)*p_theta - m*a**2*p_phi)/(m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4)"
      - "(-m*a**2*p_theta + p_phi*m*(a**2 + c**2))/(m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4)"
    rhs: ["m*g*c", 0, theta_dot, phi_dot]
  - id: start-at-rest
    kind: identity
    text: "theta'(0) = phi'(0) = 0 leads to p_phi(0) = p_theta(0) = 0"
    note: >-
      OCR lost the overdots: the particle starts at rest, so the velocities (not the angles) vanish at t = 0. Checked as
      p = dL/dq' = T q' (the momenta are linear and homogeneous in the velocities), so q' = 0 gives p = 0.
    given: *L
    lhs: [["diff(L, theta_dot)"], ["diff(L, phi_dot)"]]
    rhs: "Matrix([[m*a**2 + m*c**2, m*a**2], [m*a**2, I + m*a**2]])*Matrix([[theta_dot], [phi_dot]])"
  - id: momenta
    kind: identity
    text: "p_theta = m g c t, p_phi = 0 (solving p_theta' = mgc, p_phi' = 0 with zero initial momenta)"
    note: "Checked as: m g c t has the derivative m g c (its value 0 at t = 0 is checked in motion-start); p_phi' = 0 with p_phi(0) = 0 gives p_phi = 0."
    lhs: "diff(m*g*c*t, t)"
    rhs: "m*g*c"
  - id: motion
    kind: identity
    text: >-
      phi = -m^2 a^2 g c t^2/(2[m(a^2 + c^2)(I + ma^2) - m^2 a^4]), theta = (I + ma^2) m g c t^2/(2[m(a^2 + c^2)(I + ma^2) - m^2 a^4])
    note: "Checked as: the derivatives of the printed phi(t), theta(t) equal phi', theta' of Hamilton's equations at p_theta = mgct, p_phi = 0 (the start at t = 0 is the next claim)."
    given: &motion
      p_theta: "m*g*c*t"
      p_phi: 0
      Delta: "m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4"
      phis: "-m**2*a**2*g*c*t**2/(2*Delta)"
      thetas: "(I + m*a**2)*m*g*c*t**2/(2*Delta)"
    lhs: ["diff(phis, t)", "diff(thetas, t)"]
    rhs:
      - "(-m*a**2*p_theta + p_phi*m*(a**2 + c**2))/Delta"
      - "((I + m*a**2)*p_theta - m*a**2*p_phi)/Delta"
  - id: motion-start
    kind: identity
    text: "the printed p_theta = mgct, phi(t) and theta(t) start from p_theta(0) = 0, phi(0) = theta(0) = 0"
    given:
      t: 0
      Delta: "m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4"
      phis: "-m**2*a**2*g*c*t**2/(2*Delta)"
      thetas: "(I + m*a**2)*m*g*c*t**2/(2*Delta)"
    lhs: ["m*g*c*t", phis, thetas]
    rhs: [0, 0, 0]
  - id: motion-with-mass
    kind: identity
    text: "with I = M a^2/2: phi = -m g c t^2/(2[mc^2 + M(a^2 + c^2)/2]), theta = (m + M/2) g c t^2/(2[mc^2 + M(a^2 + c^2)/2])"
    given:
      I: "M*a**2/2"
      Delta: "m*(a**2 + c**2)*(I + m*a**2) - m**2*a**4"
    lhs:
      - "-m**2*a**2*g*c*t**2/(2*Delta)"
      - "(I + m*a**2)*m*g*c*t**2/(2*Delta)"
    rhs:
      - "-m*g*c*t**2/(2*(m*c**2 + M*(a**2 + c**2)/2))"
      - "(m + M/2)*g*c*t**2/(2*(m*c**2 + M*(a**2 + c**2)/2))"
unchecked:
  - text: "There are three forms of kinetic energy in the Lagrangian ... The only potential energy of the system will be the potential energy due to the height of the particle."
    reason: "a description of the model in prose; the Lagrangian it leads to is checked from first principles above"
  - text: "MathWorld gives a treatment of this under helix."
    reason: a reference
