source: {document: goldstein-solutions, chapter: 10, problem: "10.17", page: 139}
title: The projectile in a vertical plane by the Hamilton-Jacobi method
dimensions: true
symbols:
  x: {real: true, dimension: L}
  y: {real: true, range: [-1, 1], dimension: L}
  p_x: {real: true, dimension: "M*L/T"}
  p_y: {real: true, dimension: "M*L/T"}
  m: {positive: true, range: [0.5, 2], dimension: M}
  g: {positive: true, range: [0.5, 2], dimension: "L/T**2"}
  alpha: {positive: true, range: [2, 10], dimension: "M*L**2/T**2"}
  alpha_x: {real: true, range: [-1, 1], dimension: "M*L/T"}
  beta: {real: true, dimension: T}
  beta_x: {real: true, dimension: L}
  v0: {positive: true, dimension: "L/T"}
  th: {real: true, range: [0.1, 1.5], dimension: 1}
coordinates: [x, y]
canonical: {q: [x, y], p: [p_x, p_y]}
claims:
  - id: hamiltonian
    kind: hamiltonian
    text: "H = p_x^2/2m + p_y^2/2m + m g y"
    note: "Checked as the Legendre transform of L = m(x'^2 + y'^2)/2 - m g y (y upward), which the text presumes."
    lagrangian: "m*(x_dot**2 + y_dot**2)/2 - m*g*y"
    hamiltonian: "p_x**2/(2*m) + p_y**2/(2*m) + m*g*y"
  - id: principal-function
    kind: identity
    text: >-
      S(x, alpha_x, y, alpha, t) = x alpha_x - 1/(3 m^2 g) (2 m alpha - alpha_x^2 - 2 m^2 g y)^(3/2) - alpha t
      satisfies (1/2m)(dS/dx)^2 + (1/2m)(dS/dy)^2 + m g y + dS/dt = 0
    note: "The printed S substituted into H(q, p = dS/dq) + dS/dt; the radicand is positive where the motion is real."
    where: ["2*m*alpha - alpha_x**2 - 2*m**2*g*y > 0"]
    given:
      S: "x*alpha_x - 1/(3*m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(3/2) - alpha*t"
      p_x: "diff(S, x)"
      p_y: "diff(S, y)"
    lhs: "p_x**2/(2*m) + p_y**2/(2*m) + m*g*y + diff(S, t)"
    rhs: 0
  - id: reduced-equation
    kind: identity
    text: "alpha_x^2/2m + (1/2m)(dW_y/dy)^2 + m g y = alpha, that is dW_y/dy = sqrt(2 m alpha - alpha_x^2 - 2 m^2 g y)"
    where: ["2*m*alpha - alpha_x**2 - 2*m**2*g*y > 0"]
    given: {Wyp: "sqrt(2*m*alpha - alpha_x**2 - 2*m**2*g*y)"}
    lhs: "alpha_x**2/(2*m) + Wyp**2/(2*m) + m*g*y"
    rhs: alpha
  - id: wy-integrated
    kind: identity
    text: "Integrated, W_y(y, alpha) = -1/(3 m^2 g) (2 m alpha - alpha_x^2 - 2 m^2 g y)^(3/2)"
    where: ["2*m*alpha - alpha_x**2 - 2*m**2*g*y > 0"]
    lhs: "diff(-1/(3*m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(3/2), y)"
    rhs: "sqrt(2*m*alpha - alpha_x**2 - 2*m**2*g*y)"
  - id: beta
    kind: identity
    text: "beta = dS/dalpha = -1/(m g) (2 m alpha - alpha_x^2 - 2 m^2 g y)^(1/2) - t"
    where: ["2*m*alpha - alpha_x**2 - 2*m**2*g*y > 0"]
    given: {S: "x*alpha_x - 1/(3*m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(3/2) - alpha*t"}
    lhs: "diff(S, alpha)"
    rhs: "-1/(m*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(1/2) - t"
  - id: beta-x
    kind: identity
    text: "beta_x = dS/dalpha_x = x + alpha_x/(m^2 g) (2 m alpha - alpha_x^2 - 2 m^2 g y)^(1/2)"
    where: ["2*m*alpha - alpha_x**2 - 2*m**2*g*y > 0"]
    given: {S: "x*alpha_x - 1/(3*m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(3/2) - alpha*t"}
    lhs: "diff(S, alpha_x)"
    rhs: "x + alpha_x/(m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(1/2)"
  - id: y-of-t
    kind: identity
    text: "Solving, y(t) = -(g/2)(t + beta)^2 + alpha/(m g) - alpha_x^2/(2 m^2 g)"
    note: >-
      Checked by putting y(t) back into the beta relation: -1/(m g) sqrt(2 m alpha - alpha_x^2 - 2 m^2 g y(t)) - t = beta.
      That relation itself says t + beta = -sqrt(...)/(m g) <= 0, so the check is on t + beta < 0 (the branch of the
      square root the printed relation is on; the text does not discuss the other branch, after the apex).
    where: ["t + beta < 0"]
    given: {yt: "-g/2*(t + beta)**2 + alpha/(m*g) - alpha_x**2/(2*m**2*g)"}
    lhs: "-1/(m*g)*sqrt(2*m*alpha - alpha_x**2 - 2*m**2*g*yt) - t"
    rhs: beta
  - id: x-from-beta-x
    kind: identity
    text: "x(t) = beta_x + (alpha_x/m)(-1/(m g) (2 m alpha - alpha_x^2 - 2 m^2 g y)^(1/2))"
    note: "Checked as: this x satisfies the beta_x relation x + alpha_x/(m^2 g) sqrt(...) = beta_x."
    given: {xt: "beta_x + alpha_x/m*(-1/(m*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(1/2))"}
    lhs: "xt + alpha_x/(m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*y)**(1/2)"
    rhs: beta_x
  - id: x-of-t
    kind: identity
    text: "Our x(t) is x(t) = beta_x + (alpha_x/m)(beta + t)"
    note: >-
      Checked with y = y(t) in the beta_x relation, on the branch t + beta < 0 of the beta relation (see y-of-t).
    where: ["t + beta < 0"]
    given:
      yt: "-g/2*(t + beta)**2 + alpha/(m*g) - alpha_x**2/(2*m**2*g)"
      xt: "beta_x + alpha_x/m*(beta + t)"
    lhs: "xt + alpha_x/(m**2*g)*(2*m*alpha - alpha_x**2 - 2*m**2*g*yt)**(1/2)"
    rhs: beta_x
  - id: initial-conditions
    kind: identity
    text: >-
      x(0) = 0 -> beta_x = -(alpha_x/m) beta; y(0) = 0 -> -(g/2) beta^2 + alpha/(m g) - alpha_x^2/(2 m^2 g) = 0;
      x'(0) = v0 cos theta = alpha_x/m; y'(0) = v0 sin theta = -g beta; with the constants
      beta = v0 sin theta/(-g), beta_x = (v0^2/g) cos theta sin theta, alpha = m v0^2/2, alpha_x = m v0 cos theta
    note: "The four conditions checked on x(t), y(t) with the four printed constants (t -> 0 by limit). OCR prints x(0) = v0 cos theta and y(0) = v0 sin theta with the overdots lost; read as the velocities x'(0), y'(0)."
    given:
      beta: "v0*sin(th)/(-g)"
      beta_x: "v0**2/g*cos(th)*sin(th)"
      alpha: "m*v0**2/2"
      alpha_x: "m*v0*cos(th)"
      yt: "-g/2*(t + beta)**2 + alpha/(m*g) - alpha_x**2/(2*m**2*g)"
      xt: "beta_x + alpha_x/m*(beta + t)"
      vx: "diff(xt, t)"
      vy: "diff(yt, t)"
    lhs: "[limit(xt, t, 0), limit(yt, t, 0), limit(vx, t, 0), limit(vy, t, 0)]"
    rhs: "[0, 0, v0*cos(th), v0*sin(th)]"
  - id: beta-x-constant
    kind: identity
    text: "beta_x = -(alpha_x/m) beta = (v0^2/g) cos theta sin theta"
    given: {beta: "v0*sin(th)/(-g)", alpha_x: "m*v0*cos(th)"}
    lhs: "-alpha_x/m*beta"
    rhs: "v0**2/g*cos(th)*sin(th)"
  - id: alpha-constant
    kind: derivation
    text: "alpha = (m g/2g)(v0^2 sin^2 theta + v0^2 cos^2 theta) = m v0^2/2"
    note: "First step: alpha solved from the y(0) = 0 condition, alpha = m g (g beta^2/2 + alpha_x^2/(2 m^2 g)), with the printed beta and alpha_x."
    given: {beta: "v0*sin(th)/(-g)", alpha_x: "m*v0*cos(th)"}
    steps:
      - "m*g*(g*beta**2/2 + alpha_x**2/(2*m**2*g))"
      - "m*g/(2*g)*(v0**2*sin(th)**2 + v0**2*cos(th)**2)"
      - "m*v0**2/2"
  - id: y-of-t-printed
    kind: derivation
    text: >-
      Now our y(t) is y(t) = -(g/2)(t + v0 sin theta/g)^2 + v0^2/g - v0^2 cos^2 theta/(2g)
      = -(g/2) t^2 + v0 sin theta t - (g/2) v0^2 sin^2 theta/g^2 + v0^2/g - v0^2 cos^2 theta/(2g) = -(g/2) t^2 + v0 sin theta t
    note: >-
      First step: y(t) = -(g/2)(t + beta)^2 + alpha/(m g) - alpha_x^2/(2 m^2 g) with the printed constants. OCR 'v20g' read
      as v0^2/g (a 2 in the denominator would show as '2g', as in the 'v20 cos2 θ2g' next to it).
    given:
      beta: "v0*sin(th)/(-g)"
      alpha: "m*v0**2/2"
      alpha_x: "m*v0*cos(th)"
    steps:
      - "-g/2*(t + beta)**2 + alpha/(m*g) - alpha_x**2/(2*m**2*g)"
      - "-g/2*(t + v0*sin(th)/g)**2 + v0**2/g - v0**2*cos(th)**2/(2*g)"
      - "-g/2*t**2 + v0*sin(th)*t - g/2*v0**2*sin(th)**2/g**2 + v0**2/g - v0**2*cos(th)**2/(2*g)"
      - "-g/2*t**2 + v0*sin(th)*t"
    expect: false
    consequence: step
    erratum: >-
      With beta = -v0 sin(theta)/g and alpha/(m g) = v0^2/(2g), the first line should read
      y(t) = -(g/2)(t - v0 sin theta/g)^2 + v0^2/(2g) - v0^2 cos^2 theta/(2g): the printed '+' inside the square and the
      constant v0^2/g are wrong. The second line (whose cross term +v0 sin theta t follows from the '-' sign) also has
      v0^2/g for v0^2/(2g); with v0^2/g it leaves v0^2/(2g) over, so it does not reduce to the final y(t), which is right.
  - id: y-of-t-corrected
    kind: derivation
    text: >-
      (corrected) y(t) = -(g/2)(t - v0 sin theta/g)^2 + v0^2/(2g) - v0^2 cos^2 theta/(2g)
      = -(g/2) t^2 + v0 sin theta t - (g/2) v0^2 sin^2 theta/g^2 + v0^2/(2g) - v0^2 cos^2 theta/(2g) = -(g/2) t^2 + v0 sin theta t
    corrects: y-of-t-printed
    given:
      beta: "v0*sin(th)/(-g)"
      alpha: "m*v0**2/2"
      alpha_x: "m*v0*cos(th)"
    steps:
      - "-g/2*(t + beta)**2 + alpha/(m*g) - alpha_x**2/(2*m**2*g)"
      - "-g/2*(t - v0*sin(th)/g)**2 + v0**2/(2*g) - v0**2*cos(th)**2/(2*g)"
      - "-g/2*t**2 + v0*sin(th)*t - g/2*v0**2*sin(th)**2/g**2 + v0**2/(2*g) - v0**2*cos(th)**2/(2*g)"
      - "-g/2*t**2 + v0*sin(th)*t"
  - id: x-of-t-final
    kind: derivation
    text: "x(t) = (v0^2/g) cos theta sin theta + v0 cos theta (v0 sin theta/(-g)) + v0 cos theta t = v0 cos theta t"
    given:
      beta: "v0*sin(th)/(-g)"
      beta_x: "v0**2/g*cos(th)*sin(th)"
      alpha_x: "m*v0*cos(th)"
    steps:
      - "beta_x + alpha_x/m*(beta + t)"
      - "v0**2/g*cos(th)*sin(th) + v0*cos(th)*(v0*sin(th)/(-g)) + v0*cos(th)*t"
      - "v0*cos(th)*t"
  - id: motion-check
    kind: identity
    text: "Together: y(t) = -(g/2) t^2 + v0 sin theta t, x(t) = v0 cos theta t"
    note: >-
      Independent check that the final x(t), y(t) solve the equations of motion of L = m(x'^2 + y'^2)/2 - m g y,
      m x'' = 0 and m y'' + m g = 0 (the starting values are checked in initial-conditions).
    given: {xt: "v0*cos(th)*t", yt: "-g/2*t**2 + v0*sin(th)*t"}
    lhs: "[m*diff(xt, t, 2), m*diff(yt, t, 2) + m*g]"
    rhs: "[0, 0]"
unchecked:
  - text: "Find the equation of the trajectory"
    reason: "the manual gives only x(t) and y(t); the trajectory y(x) is not stated"
  - text: "Because x is not in the Hamiltonian, it is cyclic, and a cyclic coordinate has the characteristic component W_q = q alpha"
    reason: "a general statement of the method, used in the principal-function claim"
