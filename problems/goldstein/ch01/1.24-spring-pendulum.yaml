source: {document: goldstein-solutions, chapter: 1, problem: "1.24", page: 44}
title: The spring pendulum (a mass on a spring of rest length La swinging in a vertical plane)
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  k: {positive: true, dimension: "M/T**2"}
  La: {positive: true, dimension: L}
  A: {real: true, dimension: L}
  B: {real: true, dimension: 1}
  ph: {real: true, dimension: 1}
  php: {real: true, dimension: 1}
  x: {real: true, dimension: L}
  r: {positive: true, range: [0.5, 3], dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [r, theta]
claims:
  - id: kinetic-energy
    kind: identity
    text: "T = (1/2) m (r'^2 + (r theta')^2)"
    note: >-
      Page 44 estimated from the markers of pages 44 and 45. r is the whole length of the spring, theta the angle
      from the downward vertical; the problem's mass M is written m. First-principles check with the mass at
      (r sin theta, -r cos theta). OCR lost the overdots.
    lhs: "m*(r_dot**2 + (r*theta_dot)**2)/2"
    rhs: "m*(Dt(r*sin(theta))**2 + Dt(-r*cos(theta))**2)/2"
  - id: potential-energy
    kind: identity
    text: "V = -m g r cos theta + (1/2) k (r - La)^2"
    note: >-
      First-principles check: V is the potential of the forces on the mass at (r sin theta, -r cos theta): its
      weight (0, -m g) and the spring's pull -k (r - La) along the spring's direction (sin theta, -cos theta);
      -dV/dt is their power, F . r'.
    given: {V: "-m*g*r*cos(theta) + k*(r - La)**2/2"}
    lhs: "-Dt(V)"
    rhs: "dot([0, -m*g] - k*(r - La)*[sin(theta), -cos(theta)], Dt([r*sin(theta), -r*cos(theta)]))"
  - id: lagrangian
    kind: identity
    text: "L = T - V = (1/2) m (r'^2 + (r theta')^2) + m g r cos theta - (1/2) k (r - La)^2"
    note: "T from the position (r sin theta, -r cos theta), as in kinetic-energy; V as printed (potential-energy)."
    given: {T: "m*(Dt(r*sin(theta))**2 + Dt(-r*cos(theta))**2)/2", V: "-m*g*r*cos(theta) + k*(r - La)**2/2"}
    lhs: "m*(r_dot**2 + (r*theta_dot)**2)/2 + m*g*r*cos(theta) - k*(r - La)**2/2"
    rhs: "T - V"
  - id: partials
    kind: identity
    text: "dL/dr = m g cos theta + m r theta'^2 - k(r - La); d/dt dL/dr' = m r''; dL/dtheta = -m g r sin theta; d/dt dL/dtheta' = d/dt(m r^2 theta') = m r^2 theta'' + 2 m r r' theta'"
    given: {L: "m*(r_dot**2 + (r*theta_dot)**2)/2 + m*g*r*cos(theta) - k*(r - La)**2/2"}
    lhs: ["diff(L, r)", "Dt(diff(L, r_dot))", "diff(L, theta)", "Dt(diff(L, theta_dot))"]
    rhs: ["m*g*cos(theta) + m*r*theta_dot**2 - k*(r - La)", "m*r_ddot", "-m*g*r*sin(theta)", "m*r**2*theta_ddot + 2*m*r*r_dot*theta_dot"]
  - id: equations-of-motion
    kind: equations-of-motion
    text: "m r'' - m r theta'^2 + k(r - La) - m g cos theta = 0; m r^2 theta'' + 2 m r r' theta' + m g r sin theta = 0"
    lagrangian: "m*(r_dot**2 + (r*theta_dot)**2)/2 + m*g*r*cos(theta) - k*(r - La)**2/2"
    equations:
      - "m*r_ddot - m*r*theta_dot**2 + k*(r - La) - m*g*cos(theta) = 0"
      - "m*r**2*theta_ddot + 2*m*r*r_dot*theta_dot + m*g*r*sin(theta) = 0"
  - id: small-angle-r
    kind: identity
    text: "for small angles (cos theta -> 1): r'' - r theta'^2 + (k/m)(r - La) - g = 0"
    note: >-
      Checked as: the exact r equation divided by m differs from the printed one by g(1 - cos theta), which
      vanishes to first order in theta (the limit of the difference over theta at theta -> 0 is 0).
    lhs: "limit(((m*r_ddot - m*r*theta_dot**2 + k*(r - La) - m*g*cos(theta))/m - (r_ddot - r*theta_dot**2 + k/m*(r - La) - g))/theta, theta, 0)"
    rhs: 0
  - id: small-angle-theta
    kind: identity
    text: "for small angles (sin theta -> theta): theta'' + (2 r'/r) theta' + (g/r) theta = 0"
    note: "Checked as: the exact theta equation divided by m r^2 differs from the printed one by (g/r)(sin theta - theta), which is of third order in theta."
    lhs: "limit(((m*r**2*theta_ddot + 2*m*r*r_dot*theta_dot + m*g*r*sin(theta))/(m*r**2) - (theta_ddot + 2*r_dot/r*theta_dot + g/r*theta))/theta**2, theta, 0)"
    rhs: 0
  - id: equilibrium
    kind: identity
    text: "Solve the first equation for r (theta = theta' = 0, r' = r'' = 0): r = La + m g/k; the second gives theta = 0"
    note: >-
      The OCR's initial conditions are garbled ('r0 = 0'); read as the equilibrium at rest. Checked on the
      Euler-Lagrange equations of L: at theta = theta' = theta'' = 0 and r' = r'' = 0, the r equation vanishes at
      r = La + m g/k, and the theta equation at any r.
    given: {L: "m*(r_dot**2 + (r*theta_dot)**2)/2 + m*g*r*cos(theta) - k*(r - La)**2/2",
            Er: "EL(L, r)", Eth: "EL(L, theta)"}
    lhs: ["subs(subs(subs(subs(subs(Er, theta, 0), theta_dot, 0), r_dot, 0), r_ddot, 0), r, La + m*g/k)",
          "subs(subs(subs(subs(Eth, theta, 0), theta_dot, 0), r_dot, 0), theta_ddot, 0)"]
    rhs: [0, 0]
  - id: deviation-r
    kind: identity
    text: "x = r - (La + m g/k): to first order x'' = -(k/m) x"
    note: "The linear part of the r equation: with r = La + m g/k + x and theta = 0, (k/m)(r - La) - g = (k/m) x."
    given: {rr: "La + m*g/k + x"}
    lhs: "-(k/m*(rr - La) - g)"
    rhs: "-k/m*x"
  - id: deviation-theta
    kind: identity
    text: "theta'' = -g/(La + m g/k) theta"
    note: >-
      Checked as: the theta equation m r^2 theta'' + 2 m r r' theta' + m g r theta = 0 (sin theta -> theta) at the
      equilibrium length r = La + m g/k, with the second-order term r' theta' dropped (r' = 0), divided by m r^2.
    given: {rr: "La + m*g/k"}
    lhs: "(m*rr**2*theta_ddot + 2*m*rr*0*theta_dot + m*g*rr*theta)/(m*rr**2)"
    rhs: "theta_ddot + g/(La + m*g/k)*theta"
  - id: solution-r
    kind: identity
    text: "r = La + m g/k + A cos(sqrt(k/m) t + phi)"
    note: "Checked: x = A cos(sqrt(k/m) t + phi) satisfies x'' = -(k/m) x. ph is the phase phi."
    given: {xs: "A*cos(sqrt(k/m)*t + ph)"}
    lhs: "diff(xs, t, 2)"
    rhs: "-k/m*xs"
    survivors: >-
      sin-cos @ given.xs (A cos(sqrt(k/m) t + phi) -> A sin(sqrt(k/m) t + phi)): equivalent. A sin(w t + phi) = A
      cos(w t + phi - pi/2) is the printed solution with another phase, and the phase phi is arbitrary in the text and
      in the claim: every such function solves x'' = -(k/m) x. No check of the equation can tell cos from sin here;
      only initial conditions, which the text does not give, would fix the phase.
  - id: solution-theta
    kind: identity
    text: "theta = B cos(sqrt(k g/(k La + m g)) t + phi')"
    note: "Checked: it satisfies theta'' = -g/(La + m g/k) theta. php is the phase phi'."
    given: {ths: "B*cos(sqrt(k*g/(k*La + m*g))*t + php)"}
    lhs: "diff(ths, t, 2)"
    rhs: "-g/(La + m*g/k)*ths"
unchecked:
  - text: "This is the solution of the Lagrangian equations that make the generalized force identically zero."
    reason: remark in prose
  - text: "Resonance is very unlikely with this system. The spring pendulum is known for its nonlinearity and studies in chaos theory."
    reason: >-
      qualitative claim; not checked. (The two linear frequencies are sqrt(k/m) and sqrt(k g/(k La + m g)); the
      well-known 2:1 autoparametric resonance occurs at k La = 3 m g, which is not excluded by the problem's assumptions.)
  - text: "Parts 3-5 of the problem (next order, spring mass m << M, numerical plots)"
    reason: not answered in the text
