source: {document: goldstein-solutions, chapter: 10, problem: "10.26", page: 142}
title: The heavy symmetric top by the Hamilton-Jacobi method, reduced to quadrature
dimensions: true
symbols:
  theta: {real: true, range: [0.2, 2.9], dimension: 1}
  phi: {real: true, dimension: 1}
  psi: {real: true, dimension: 1}
  p_theta: {real: true, dimension: "M*L**2/T"}
  p_phi: {real: true, dimension: "M*L**2/T"}
  p_psi: {real: true, dimension: "M*L**2/T"}
  I1: {positive: true, dimension: "M*L**2"}
  I3: {positive: true, dimension: "M*L**2"}
  M: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  h: {positive: true, dimension: L}
  l: {positive: true, dimension: L}
  E: {real: true, dimension: "M*L**2/T**2"}
  alpha_phi: {real: true, dimension: "M*L**2/T"}
  alpha_psi: {real: true, dimension: "M*L**2/T"}
  a: {real: true, dimension: "1/T"}
  b: {real: true, dimension: "1/T"}
  alpha: {real: true, dimension: "1/T**2"}
  beta: {real: true, dimension: "1/T**2"}
  Wth: {function: [theta, E], dimension: "M*L**2/T"}
coordinates: [theta, phi, psi]
canonical: {q: [theta, phi, psi], p: [p_theta, p_phi, p_psi]}
claims:
  - id: top-kinetic-energy
    kind: identity
    text: "(model) T = I1 (omega_1^2 + omega_2^2)/2 + I3 omega_3^2/2 = I1 (theta'^2 + phi'^2 sin^2 theta)/2 + I3 (psi' + phi' cos theta)^2/2"
    note: >-
      Not printed in this problem ("like we did in the previous problem"): a first-principles check of the top's
      Lagrangian used for the Hamiltonian below, from the body-frame angular velocity in Euler angles,
      omega_1 = phi' sin theta sin psi + theta' cos psi, omega_2 = phi' sin theta cos psi - theta' sin psi,
      omega_3 = phi' cos theta + psi'. The potential is M g h cos theta, h the distance of the centre of mass from the fixed point.
    given:
      w1: "phi_dot*sin(theta)*sin(psi) + theta_dot*cos(psi)"
      w2: "phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi)"
      w3: "phi_dot*cos(theta) + psi_dot"
    lhs: "I1*(w1**2 + w2**2)/2 + I3*w3**2/2"
    rhs: "I1*(theta_dot**2 + phi_dot**2*sin(theta)**2)/2 + I3*(psi_dot + phi_dot*cos(theta))**2/2"
  - id: hamiltonian
    kind: hamiltonian
    text: "H = p_psi^2/(2 I3) + p_theta^2/(2 I1) + (p_phi - p_psi cos theta)^2/(2 I1 sin^2 theta) + M g h cos theta"
    lagrangian: "I1*(theta_dot**2 + phi_dot**2*sin(theta)**2)/2 + I3*(psi_dot + phi_dot*cos(theta))**2/2 - M*g*h*cos(theta)"
    hamiltonian: "p_psi**2/(2*I3) + p_theta**2/(2*I1) + (p_phi - p_psi*cos(theta))**2/(2*I1*sin(theta)**2) + M*g*h*cos(theta)"
  - id: hj-equation
    kind: identity
    text: >-
      With S = W_theta(theta, E) + psi alpha_psi + phi alpha_phi - E t the Hamilton-Jacobi equation is
      alpha_psi^2/(2 I3) + (1/(2 I1))(dW_theta/dtheta)^2 + (alpha_phi - alpha_psi cos theta)^2/(2 I1 sin^2 theta) + M g h cos theta = E
    note: "Checked as H(q, p = dS/dq) + dS/dt = (printed left side) - E."
    given:
      S: "Wth + psi*alpha_psi + phi*alpha_phi - E*t"
      p_theta: "diff(S, theta)"
      p_phi: "diff(S, phi)"
      p_psi: "diff(S, psi)"
    lhs: "p_psi**2/(2*I3) + p_theta**2/(2*I1) + (p_phi - p_psi*cos(theta))**2/(2*I1*sin(theta)**2) + M*g*h*cos(theta) + diff(S, t)"
    rhs: "alpha_psi**2/(2*I3) + diff(Wth, theta)**2/(2*I1) + (alpha_phi - alpha_psi*cos(theta))**2/(2*I1*sin(theta)**2) + M*g*h*cos(theta) - E"
  - id: dw-dtheta
    kind: identity
    text: >-
      Turning this inside out: dW_theta/dtheta = sqrt(2 I1 E - alpha_psi^2 I1/I3 - (alpha_phi - alpha_psi cos theta)^2/sin^2 theta - 2 I1 M g h cos theta)
    note: "Checked by putting the printed dW_theta/dtheta into the Hamilton-Jacobi equation."
    given:
      Wp: "sqrt(2*I1*E - alpha_psi**2*I1/I3 - (alpha_phi - alpha_psi*cos(theta))**2/sin(theta)**2 - 2*I1*M*g*h*cos(theta))"
    lhs: "alpha_psi**2/(2*I3) + Wp**2/(2*I1) + (alpha_phi - alpha_psi*cos(theta))**2/(2*I1*sin(theta)**2) + M*g*h*cos(theta)"
    rhs: E
  - id: beta-theta
    kind: identity
    text: "beta_theta = dS/dE = dW_theta/dE - t"
    given: {S: "Wth + psi*alpha_psi + phi*alpha_phi - E*t"}
    lhs: "diff(S, E)"
    rhs: "diff(Wth, E) - t"
  - id: dw-de-integrand
    kind: identity
    text: >-
      dW_theta/dE = beta_theta + t = integral of 2 I1 dtheta/(2 (2 I1 E - alpha_psi^2 I1/I3 - (alpha_phi - alpha_psi cos theta)^2/sin^2 theta - 2 I1 M g h cos theta)^(1/2)),
      W_theta being the integral of (2 I1 E - ...)^(1/2) dtheta
    note: "Checked on the integrands: d/dE of the integrand of W_theta is the printed integrand (differentiation under the integral sign)."
    lhs: "diff(sqrt(2*I1*E - alpha_psi**2*I1/I3 - (alpha_phi - alpha_psi*cos(theta))**2/sin(theta)**2 - 2*I1*M*g*h*cos(theta)), E)"
    rhs: "2*I1/(2*(2*I1*E - alpha_psi**2*I1/I3 - (alpha_phi - alpha_psi*cos(theta))**2/sin(theta)**2 - 2*I1*M*g*h*cos(theta))**(1/2))"
  - id: alpha-constant
    kind: identity
    text: "alpha = (2E - alpha_psi^2/I3)/I1 = 2E/I1 - alpha_psi^2/(I3 I1)"
    note: "OCR 'α =2E − α2ψI3I1' read as (2E - alpha_psi^2/I3)/I1, Goldstein's alpha = (2E - I3 omega_3^2)/I1 with I3 omega_3 = p_psi = alpha_psi."
    lhs: "(2*E - alpha_psi**2/I3)/I1"
    rhs: "2*E/I1 - alpha_psi**2/(I3*I1)"
  - id: integrand-goldstein-constants
    kind: derivation
    text: >-
      With alpha = (2E - alpha_psi^2/I3)/I1, beta = 2 M g l/I1, alpha_phi = I1 b, alpha_psi = I1 a:
      beta_theta + t = int I1 dtheta/(I1(2E - alpha_psi^2/I3) - I1^2 (b - a cos theta)^2/sin^2 theta - I1 2 M g h cos theta)^(1/2)
      = int dtheta/(alpha - (b - a cos theta)^2/sin^2 theta - beta cos theta)^(1/2)
    note: >-
      Checked on the integrands. The text writes beta = 2 M g l/I1 (Goldstein's l) and M g h elsewhere; both are the
      distance of the centre of mass from the fixed point, so l = h is fixed by given. The step where alpha_psi is
      still written (I1(2E - alpha_psi^2/I3)) is checked with alpha_psi = I1 a.
    given:
      l: h
      alpha_phi: "I1*b"
      alpha_psi: "I1*a"
      alpha: "(2*E - alpha_psi**2/I3)/I1"
      beta: "2*M*g*l/I1"
    steps:
      - "2*I1/(2*(2*I1*E - alpha_psi**2*I1/I3 - (alpha_phi - alpha_psi*cos(theta))**2/sin(theta)**2 - 2*I1*M*g*h*cos(theta))**(1/2))"
      - "I1/(I1*(2*E - alpha_psi**2/I3) - I1**2*(b - a*cos(theta))**2/sin(theta)**2 - I1*2*M*g*h*cos(theta))**(1/2)"
      - "1/(alpha - (b - a*cos(theta))**2/sin(theta)**2 - beta*cos(theta))**(1/2)"
  - id: u-substitution
    kind: identity
    text: >-
      Making the substitution u = cos theta we arrive home: t = int_{u(0)}^{u(t)} du/sqrt((1 - u^2)(alpha - beta u) - (b - a u)^2)
    note: >-
      Checked on the integrands: dtheta/sqrt(alpha - (b - a cos theta)^2/sin^2 theta - beta cos theta) =
      sin theta dtheta/sqrt((1 - u^2)(alpha - beta u) - (b - a u)^2) at u = cos theta, 0 < theta < pi. Since du = -sin theta dtheta,
      the printed form takes the root of the other sign (u' = +-sqrt(...)), as Goldstein's (5.63) does.
      SymPy does not pull sin theta out of sqrt(sin^2 theta X) for a radicand X of unknown sign
      (true for sin theta > 0 on the principal branch); Maxima does. u-radicand proves the radicands equal.
    given: {u: "cos(theta)"}
    where: ["sin(theta) > 0"]
    lhs: "1/sqrt(alpha - (b - a*cos(theta))**2/sin(theta)**2 - beta*cos(theta))"
    rhs: "sin(theta)/sqrt((1 - u**2)*(alpha - beta*u) - (b - a*u)**2)"
  - id: u-radicand
    kind: identity
    text: "(the same substitution on the radicands) sin^2 theta (alpha - (b - a cos theta)^2/sin^2 theta - beta cos theta) = (1 - u^2)(alpha - beta u) - (b - a u)^2, u = cos theta"
    note: "The polynomial part of the substitution: u'^2 = sin^2 theta theta'^2, Goldstein's (5.62)."
    given: {u: "cos(theta)"}
    lhs: "sin(theta)**2*(alpha - (b - a*cos(theta))**2/sin(theta)**2 - beta*cos(theta))"
    rhs: "(1 - u**2)*(alpha - beta*u) - (b - a*u)**2"
unchecked:
  - text: "The integrand is the exact expression as Goldstein's (5.62)."
    reason: "a comparison with the textbook; the theta and u forms are checked in integrand-goldstein-constants, u-substitution and u-radicand"
  - text: "Setting up the principal function, noting the cyclic coordinates (psi and phi)"
    reason: "a remark of method; the cyclic momenta alpha_psi, alpha_phi enter the hj-equation claim"
