source: {document: goldstein-solutions, chapter: 2, problem: "2.13", page: 62}
title: "Heavy particle sliding off the top of a vertical hoop, by Lagrange multipliers: it leaves at cos theta0 = 2/3"
# Pages: the problem opens on page 62 (Lagrangian, the r equation); the theta equation and the constrained
# equations are on page 63; theta'^2, lambda(theta), theta0 and the heights on page 64.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  a: {positive: true, dimension: L}
  R: {positive: true, dimension: L}
  lam: {real: true, dimension: "M*L/T**2"}
  r: {real: true, dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [r, theta]
claims:
  - id: lagrangian
    kind: identity
    text: "The Lagrangian is L = T - V => L = (1/2) m (r'^2 + r^2 theta'^2) - m g r cos theta"
    note: >-
      OCR lost the overdots and flattened 1/2 ("12m(r2 + r2θ2)"); read as (1/2) m (r'^2 + r^2 theta'^2).
      First-principles check: theta measured from the upward vertical, the particle at (r sin theta, r cos theta)
      above the centre of the hoop, V = m g y.
    lhs: "m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta)"
    rhs: "m*(Dt(r*sin(theta))**2 + Dt(r*cos(theta))**2)/2 - m*g*(r*cos(theta))"
  - id: potential-values
    kind: identity
    text: "when theta = 0 (at the top of the hoop) potential energy is m g r, and when theta = 90 degrees (at half of the hoop) potential energy is zero"
    lhs: ["subs(m*g*r*cos(theta), theta, 0)", "subs(m*g*r*cos(theta), theta, pi/2)"]
    rhs: ["m*g*r", "0"]
  - id: r-pieces
    kind: identity
    text: "d/dt dL/dr' = m r''; dL/dr = m r theta'^2 - m g cos theta; lambda df/dr = lambda * 1 (constraint f = r = a)"
    note: "The constraint f = r = a is taken as f = r - a. OCR lost the dots; read r'' and theta'^2."
    given: {L: "m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta)"}
    lhs: ["Dt(diff(L, r_dot))", "diff(L, r)", "lam*diff(r - a, r)"]
    rhs: ["m*r_ddot", "m*r*theta_dot**2 - m*g*cos(theta)", "lam*1"]
  - id: theta-pieces
    kind: identity
    text: "d/dt dL/dtheta' = m r^2 theta'' + 2 m r r' theta'; dL/dtheta = m g r sin theta; lambda df/dtheta = lambda * 0"
    note: "OCR lost the dots; read m r^2 theta'' + 2 m r r' theta'."
    given: {L: "m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta)"}
    lhs: ["Dt(diff(L, theta_dot))", "diff(L, theta)", "lam*diff(r - a, theta)"]
    rhs: ["m*r**2*theta_ddot + 2*m*r*r_dot*theta_dot", "m*g*r*sin(theta)", "lam*0"]
  - id: equations-of-motion
    kind: equations-of-motion
    text: >-
      Using Lagrange's equations with undetermined multipliers, dL/dq_j - d/dt dL/dq_j' + sum_k lambda df_k/dq_j = 0,
      with f = r = a: the equations of motion together are -m r'' + m r theta'^2 - m g cos theta + lambda = 0,
      -m r^2 theta'' - 2 m r r' theta' + m g r sin theta = 0
    note: >-
      The multiplier is named lm here (the printed lambda; lam is declared for the other claims, and a claim's
      multipliers must be new names). The constraint f = r = a is written r - a = 0. The harness's form
      d/dt dL/dq' - dL/dq - lambda df/dq = 0 is the printed one times -1.
    lagrangian: "m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta)"
    constraints: ["r - a"]
    multipliers: [lm]
    equations:
      - "-m*r_ddot + m*r*theta_dot**2 - m*g*cos(theta) + lm = 0"
      - "-m*r**2*theta_ddot - 2*m*r*r_dot*theta_dot + m*g*r*sin(theta) = 0"
  - id: constrained-equations
    kind: identity
    text: "With the constraint, the equations of motion become m a theta'^2 - m g cos theta + lambda = 0, -m a^2 theta'' + m g a sin theta = 0"
    note: >-
      Checked from the Lagrangian: dL/dq - d/dt dL/dq' + lambda df/dq of each coordinate, with r = a, r' = r'' = 0
      substituted after the differentiation.
    given: {L: "m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta)"}
    lhs:
      - "subs(subs(subs(diff(L, r) - Dt(diff(L, r_dot)) + lam*diff(r - a, r), r_ddot, 0), r_dot, 0), r, a)"
      - "subs(subs(subs(diff(L, theta) - Dt(diff(L, theta_dot)) + lam*diff(r - a, theta), r_ddot, 0), r_dot, 0), r, a)"
    rhs: ["m*a*theta_dot**2 - m*g*cos(theta) + lam", "-m*a**2*theta_ddot + m*g*a*sin(theta)"]
  - id: theta-ddot
    kind: equations-of-motion
    text: "Solving for theta'', the m's cancel and 1 a cancels, we are left with (g/a) sin theta = theta''"
    note: >-
      Checked as the theta equation of the Lagrangian on the hoop, L(r = a, r' = 0) = (1/2) m a^2 theta'^2 - m g a cos theta
      (the constraint substituted into the text's L); the r equation is not claimed here.
    lagrangian: "subs(subs(m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta), r_dot, 0), r, a)"
    equations: {theta: "g/a*sin(theta) = theta_ddot"}
  - id: conservation-of-dots
    kind: identity
    text: "theta'' dtheta = theta' dtheta' (by the 'conservation of dots' law, or by theta'' = d theta'/dt = (d theta'/d theta)(d theta/dt) = theta' d theta'/d theta)"
    note: >-
      The OCR of the chain rule is garbled ("θ =d dt dt= dt= dt= θ dθ"); read as theta'' = (d theta'/d theta) theta'.
      Checked as its time form: both sides divided by dt, d/dt(theta'^2/2) = theta' theta'' = theta'' (d theta/dt).
    lhs: "Dt(theta_dot**2/2)"
    rhs: "theta_ddot*Dt(theta)"
  - id: first-integral
    kind: identity
    text: "int (g/a) sin theta dtheta = int theta' dtheta' -> -(g/a) cos theta = theta'^2/2 + constant"
    note: >-
      Checked by differentiating the printed antiderivatives: d/dtheta of -(g/a) cos theta is (g/a) sin theta, and
      d/dtheta' of theta'^2/2 is theta'.
    lhs: ["diff(-g/a*cos(theta), theta)", "diff(theta_dot**2/2, theta_dot)"]
    rhs: ["g/a*sin(theta)", "theta_dot"]
  - id: first-integral-conserved
    kind: identity
    text: "-(g/a) cos theta - theta'^2/2 is constant along the motion theta'' = (g/a) sin theta"
    note: "First-principles check of the first integral: its time derivative is -theta' (theta'' - (g/a) sin theta), zero on the equation of motion."
    lhs: "Dt(-g/a*cos(theta) - theta_dot**2/2)"
    rhs: "-theta_dot*(theta_ddot - g/a*sin(theta))"
  - id: theta-dot-squared
    kind: identity
    text: "The constant is easily found because at the top of the hoop, theta = 0 and theta' = 0 at t = 0 so, -(2g/a) cos theta + 2g/a = theta'^2"
    note: >-
      The constant is C = -g/a (from -(g/a) cos 0 = 0 + C); with it, theta'^2 = 2(-(g/a) cos theta - C). The OCR
      flattened 2g/a.
    given: {C: "subs(subs(-g/a*cos(theta) - theta_dot**2/2, theta, 0), theta_dot, 0)"}
    lhs: ["C", "2*(-g/a*cos(theta) - C)"]
    rhs: ["-g/a", "-2*g/a*cos(theta) + 2*g/a"]
  - id: theta-dot-squared-energy
    kind: identity
    text: "theta'^2 = -(2g/a) cos theta + 2g/a, against the conservation of energy from rest at the top"
    note: "First-principles check: (1/2) m a^2 theta'^2 + m g a cos theta = m g a (its value at theta = 0, theta' = 0)."
    given: {W: "-2*g/a*cos(theta) + 2*g/a"}
    lhs: "m*a**2*W/2 + m*g*a*cos(theta)"
    rhs: "m*g*a"
  - id: theta-dot-squared-motion
    kind: identity
    text: "theta'^2 = -(2g/a) cos theta + 2g/a is consistent with theta'' = (g/a) sin theta"
    note: "Check: d(theta'^2)/dt = 2 theta' theta'', so theta'' = (1/2) d(theta'^2)/d theta must give (g/a) sin theta."
    given: {W: "-2*g/a*cos(theta) + 2*g/a"}
    lhs: "diff(W, theta)/2"
    rhs: "g/a*sin(theta)"
  - id: lambda-of-theta
    kind: derivation
    text: >-
      Plug this into our first equation of motion to get an equation dependent only on theta and lambda:
      m a [-(2g/a) cos theta + 2g/a] - m g cos theta = -lambda; -3 m g cos theta + 2 m g = -lambda
    note: "The first step is m a theta'^2 - m g cos theta with theta'^2 = W of theta-dot-squared; both sides equal -lambda."
    given: {W: "-2*g/a*cos(theta) + 2*g/a"}
    steps:
      - "m*a*W - m*g*cos(theta)"
      - "m*a*(-2*g/a*cos(theta) + 2*g/a) - m*g*cos(theta)"
      - "-3*m*g*cos(theta) + 2*m*g"
  - id: lambda-from-lagrangian
    kind: identity
    text: "-lambda = -3 m g cos theta + 2 m g, i.e. lambda = 3 m g cos theta - 2 m g, from the r equation of the Lagrangian"
    note: >-
      First-principles check: the multiplier solved from the r equation, lambda = d/dt dL/dr' - dL/dr at r = a, r' = r'' = 0,
      with theta'^2 = 2g(1 - cos theta)/a from energy conservation.
    given:
      L: "m*(r_dot**2 + r**2*theta_dot**2)/2 - m*g*r*cos(theta)"
    lhs: "subs(subs(subs(subs(Dt(diff(L, r_dot)) - diff(L, r), r_ddot, 0), r_dot, 0), r, a), theta_dot, sqrt(2*g*(1 - cos(theta))/a))"
    rhs: "-(-3*m*g*cos(theta) + 2*m*g)"
  - id: fall-off-condition
    kind: identity
    text: "Setting lambda = 0 because this is at the point where the particle feels no force from the hoop, theta0 = cos^-1(2/3)"
    note: "Checked as: lambda = 3 m g cos theta - 2 m g vanishes at theta0 = cos^-1(2/3). OCR flattened 2/3 (\"cos−1(23)\")."
    given: {theta0: "acos(2/3)"}
    lhs: "-3*m*g*cos(theta0) + 2*m*g"
    rhs: "0"
  - id: fall-off-angle
    kind: value
    text: "theta0 = cos^-1(2/3) = 48.2 degrees"
    note: "In degrees."
    expr: "acos(2/3)*180/pi"
    value: 48.2
  - id: height-above-centre
    kind: identity
    text: "if our origin is at the center of the hoop, then the height that it stops touching the hoop is just R cos theta0, or h = R cos(cos^-1(2/3)) = (2/3) R"
    note: "The text now calls the hoop's radius R (a above). OCR flattened 2/3."
    lhs: "R*cos(acos(2/3))"
    rhs: "2*R/3"
  - id: height-above-bottom
    kind: identity
    text: "with the origin at the bottom of the hoop, we have just moved down by R and the new height is H = R + (2/3) R = (5/3) R"
    lhs: "R + R*cos(acos(2/3))"
    rhs: "5*R/3"
unchecked:
  - text: "The particle will eventually fall off but while its on the hoop, r will equal the radius of the hoop, a. This will be the constraint on the particle."
    reason: "physical setting in prose; the constraint r - a = 0 is used in the claims above"
  - text: "The force of constraint is lambda and lambda = 0 when the particle is no longer under the influence of the force of the hoop."
    reason: "physical interpretation of the multiplier (the normal reaction of the hoop); the condition lambda = 0 is checked in fall-off-condition"
