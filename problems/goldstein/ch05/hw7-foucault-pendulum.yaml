source: {document: goldstein-solutions, chapter: 5, problem: "Homework 7: Foucault pendulum", page: 105}
title: "Foucault pendulum: the plane of swing turns at omega sin(lambda); T_Foucault = T_Earth/cos(theta), 41 hours at 36 degrees"
# Page: the problem opens on page 105 (after the unmarked page break that follows the marker of page 104, before the
# marker of page 106); the equations of motion and the solution are on page 106, the period after the page break at
# "q = A e^(i sqrt(g/l) t) + ..." (page 107).
dimensions: true
symbols:
  w: {positive: true, dimension: "1/T"}
  theta: {real: true, range: [0, 1.5], dimension: 1}
  lam: {real: true, range: [-1.5, 1.5], dimension: 1}
  g: {positive: true, dimension: "L/T**2"}
  l: {positive: true, dimension: L}
  m: {positive: true, dimension: M}
  A: {complex: true, dimension: L}
  B: {complex: true, dimension: L}
  X: {real: true, dimension: L}
  Y: {real: true, dimension: L}
  TE: {positive: true, dimension: T}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  qf: {function: [t], complex: true, dimension: L}
coordinates: [x, y]
claims:
  - id: omega-components
    kind: identity
    text: "In my system, I have x facing east, y facing north, and z facing to the sky. This yields omega_x = 0, omega_y = omega sin theta, omega_z = omega cos theta"
    note: >-
      First-principles check: in Earth's frame (axis along Z) the site at co-latitude theta has east = (0, 1, 0),
      north = (-cos theta, 0, sin theta) and up = (sin theta, 0, cos theta); the components of omega = (0, 0, omega)
      along them.
    given:
      Om: "[0, 0, w]"
      E: "[0, 1, 0]"
      N: "[-cos(theta), 0, sin(theta)]"
      U: "[sin(theta), 0, cos(theta)]"
    lhs: "[dot(Om, E), dot(Om, N), dot(Om, U)]"
    rhs: "[0, w*sin(theta), w*cos(theta)]"
  - id: omega-latitude
    kind: identity
    text: "omega_y = omega sin theta = omega cos lambda, omega_z = omega cos theta = omega sin lambda"
    note: "lambda = pi/2 - theta is the latitude, theta the co-latitude (as the text says at the end)."
    given: {lam: "pi/2 - theta"}
    lhs: "[w*sin(theta), w*cos(theta)]"
    rhs: "[w*cos(lam), w*sin(lam)]"
  - id: coriolis-printed
    kind: identity
    text: "The Coriolis acceleration is quickly derived: ac = y' omega sin lambda x^ - x' omega sin lambda y^ + x' omega cos lambda z^"
    note: >-
      OCR lost the dots and hats; read as the velocity components x', y' and the unit vectors x^, y^, z^. Checked
      against the Coriolis term -2 omega x v_r of the text's a_r = g + T/m - 2 omega x v_r, with
      omega = (0, omega cos lambda, omega sin lambda) and v_r = (x', y', 0) (the change in height is neglected).
    given:
      Om: "[0, w*cos(lam), w*sin(lam)]"
      V: "[x_dot, y_dot, 0]"
    lhs: "-2*cross(Om, V)"
    rhs: "[y_dot*w*sin(lam), -x_dot*w*sin(lam), x_dot*w*cos(lam)]"
    expect: false
    consequence: step
    erratum: >-
      The factor 2 is missing: -2 omega x v_r = 2 y' omega sin lambda x^ - 2 x' omega sin lambda y^ + 2 x' omega cos lambda z^.
      The equations of motion that follow have the 2 (x'' = -(g/l) x + 2 y' omega sin lambda).
  - id: coriolis-corrected
    kind: identity
    text: "(corrected) ac = 2 y' omega sin lambda x^ - 2 x' omega sin lambda y^ + 2 x' omega cos lambda z^"
    corrects: coriolis-printed
    given:
      Om: "[0, w*cos(lam), w*sin(lam)]"
      V: "[x_dot, y_dot, 0]"
    lhs: "-2*cross(Om, V)"
    rhs: "[2*y_dot*w*sin(lam), -2*x_dot*w*sin(lam), 2*x_dot*w*cos(lam)]"
  - id: tension
    kind: identity
    text: "The g/l terms were found using approximations for the tension components, that is, Tx = -T x/l -> Tx/(ml) = g/l and the same for y"
    note: >-
      Read as: T_x = -T x/l with T ~ m g (small swings), so T_x/m = -(g/l) x (the OCR's 'Tx/ml = g/l' is the
      coefficient of -x). First-principles check: the tension, of magnitude T = m g, pulls the bob at
      (x, y, -sqrt(l^2 - x^2 - y^2)) along the string towards the pivot; its horizontal components, over m.
    given:
      Tv: "m*g*[-x, -y, sqrt(l**2 - x**2 - y**2)]/l"
    lhs: ["dot(Tv, [1, 0, 0])/m", "dot(Tv, [0, 1, 0])/m"]
    rhs: ["-g/l*x", "-g/l*y"]
  - id: lagrangian
    kind: identity
    text: "Hint: neglect centrifugal force, neglect change in height"
    note: >-
      First-principles check of the Lagrangian used below: in the rotating frame, the kinetic energy is
      (1/2) m |v + omega x r|^2 with r = (x, y, 0) (no change in height) and omega = (0, omega cos lambda, omega sin lambda);
      dropping the centrifugal term (1/2) m |omega x r|^2 leaves (1/2) m (x'^2 + y'^2) + m omega sin lambda (x y' - y x').
    given:
      Om: "[0, w*cos(lam), w*sin(lam)]"
      R: "[x, y, 0]"
      V: "[x_dot, y_dot, 0]"
    lhs: "m*dot(V + cross(Om, R), V + cross(Om, R))/2 - m*dot(cross(Om, R), cross(Om, R))/2"
    rhs: "m*(x_dot**2 + y_dot**2)/2 + m*w*sin(lam)*(x*y_dot - y*x_dot)"
  - id: equations-of-motion
    kind: equations-of-motion
    text: "Our overall acceleration equations become x'' = -(g/l) x + 2 y' omega sin lambda, y'' = -(g/l) y - 2 x' omega sin lambda"
    note: >-
      From the Lagrangian of the claim lagrangian plus the small-swing potential (1/2) m (g/l)(x^2 + y^2) of the
      tension (claim tension). OCR lost the dots.
    lagrangian: "m*(x_dot**2 + y_dot**2)/2 + m*w*sin(lam)*(x*y_dot - y*x_dot) - m*g/l*(x**2 + y**2)/2"
    equations:
      - "x_ddot = -g/l*x + 2*y_dot*w*sin(lam)"
      - "y_ddot = -g/l*y - 2*x_dot*w*sin(lam)"
  - id: xi-combination
    kind: derivation
    text: >-
      Introducing xi = x + iy and adding the two equations after multiplying the second one by i:
      xi'' + (g/l) xi = -2 omega sin lambda(-y' + i x'); xi'' + (g/l) xi = -2i omega sin lambda xi'
    note: "xi'' = x'' + i y'' is written with the two equations of motion; the chain is then the right-hand sides."
    steps:
      - "(-g/l*x + 2*y_dot*w*sin(lam)) + I*(-g/l*y - 2*x_dot*w*sin(lam)) + g/l*(x + I*y)"
      - "-2*w*sin(lam)*(-y_dot + I*x_dot)"
      - "-2*I*w*sin(lam)*(x_dot + I*y_dot)"
  - id: xi-equation
    kind: identity
    text: "xi'' + (g/l) xi + 2i omega sin lambda xi' = 0"
    note: >-
      Checked as: (Euler-Lagrange of x + i times that of y)/m, for the Lagrangian of equations-of-motion, is the
      printed left-hand side with xi = x + iy.
    given:
      L: "m*(x_dot**2 + y_dot**2)/2 + m*w*sin(lam)*(x*y_dot - y*x_dot) - m*g/l*(x**2 + y**2)/2"
    lhs: "(EL(L, x) + I*EL(L, y))/m"
    rhs: "(x_ddot + I*y_ddot) + g/l*(x + I*y) + 2*I*w*sin(lam)*(x_dot + I*y_dot)"
  - id: xi-solution
    kind: identity
    text: "Its solution is, using g/l >> omega sin lambda, xi = e^(-i omega sin lambda t)(A e^(i sqrt(g/l) t) + B e^(-i sqrt(g/l) t))"
    note: >-
      The printed xi is a solution to first order in omega sin lambda: put into xi'' + (g/l) xi + 2i omega sin lambda xi',
      it leaves (omega sin lambda)^2 xi, of second order and negligible beside (g/l) xi when g/l >> omega sin lambda
      (the same order as the neglected centrifugal force). Checked as that residual; the exact solution is in
      xi-exact-solution.
    given:
      xi: "exp(-I*w*sin(lam)*t)*(A*exp(I*sqrt(g/l)*t) + B*exp(-I*sqrt(g/l)*t))"
    lhs: "diff(xi, t, 2) + g/l*xi + 2*I*w*sin(lam)*diff(xi, t)"
    rhs: "(w*sin(lam))**2*xi"
  - id: xi-exact-solution
    kind: identity
    text: "(the approximation of xi-solution) the exact solution has sqrt(g/l + omega^2 sin^2 lambda) in place of sqrt(g/l)"
    note: "Not printed: a first-principles check that the printed solution is the g/l >> omega sin lambda limit of the exact one."
    given:
      xi: "exp(-I*w*sin(lam)*t)*(A*exp(I*sqrt(g/l + (w*sin(lam))**2)*t) + B*exp(-I*sqrt(g/l + (w*sin(lam))**2)*t))"
    lhs: "diff(xi, t, 2) + g/l*xi + 2*I*w*sin(lam)*diff(xi, t)"
    rhs: "0"
  - id: pendulum-solution
    kind: identity
    text: "The equation for oscillation of a pendulum is q'' + (g/l) q = 0. It has solution q = A e^(i sqrt(g/l) t) + B e^(-i sqrt(g/l) t)"
    given: {q: "A*exp(I*sqrt(g/l)*t) + B*exp(-I*sqrt(g/l)*t)"}
    lhs: "diff(q, t, 2) + g/l*q"
    rhs: "0"
  - id: xi-from-q
    kind: identity
    text: "We can simplify our expression then, using q: xi = q e^(-i omega sin lambda t)"
    note: >-
      Checked as why q simplifies it: for any q(t), xi = q e^(-i omega sin lambda t) put into
      xi'' + (g/l) xi + 2i omega sin lambda xi' leaves e^(-i omega sin lambda t) (q'' + (g/l) q) plus the second-order
      (omega sin lambda)^2 xi of xi-solution; so xi solves the equation (to first order) when q solves the pendulum's
      q'' + (g/l) q = 0, whose solution pendulum-solution checks.
    given: {xi: "qf*exp(-I*w*sin(lam)*t)"}
    lhs: "diff(xi, t, 2) + g/l*xi + 2*I*w*sin(lam)*diff(xi, t)"
    rhs: "exp(-I*w*sin(lam)*t)*(diff(qf, t, 2) + g/l*qf) + (w*sin(lam))**2*xi"
  - id: plane-rotation
    kind: identity
    text: "the angular frequency of the plane's rotation is omega sin lambda (xi = q e^(-i omega sin lambda t))"
    note: >-
      Checked as: multiplying q = X + iY by e^(-i omega sin lambda t) turns the point (X, Y) by the angle
      -omega sin lambda t, i.e. the swing of q turns clockwise (seen from above) at the rate omega sin lambda.
    given:
      xi: "(X + I*Y)*exp(-I*w*sin(lam)*t)"
      c: "cos(w*sin(lam)*t)"
      s: "sin(w*sin(lam)*t)"
    lhs: "[re(xi), im(xi)]"
    rhs: "[c*X + s*Y, -s*X + c*Y]"
  - id: rate-colatitude
    kind: identity
    text: "Where the angular frequency of the plane's rotation is omega cos theta, or omega sin lambda where lambda is the latitude, and theta is the co-latitude"
    given: {lam: "pi/2 - theta"}
    lhs: "w*cos(theta)"
    rhs: "w*sin(lam)"
  - id: foucault-period
    kind: identity
    text: "The period can be found using omega = 2 pi/T: (2 pi/T_earth) cos theta = 2 pi/T_Foucault -> T_Foucault = T_Earth/cos theta"
    note: >-
      Checked from the rotation of the plane of swing (plane-rotation): at the rate omega sin lambda, a full turn
      takes 2 pi/(omega sin lambda), with omega = 2 pi/T_Earth and the latitude lambda = pi/2 - theta (latitude);
      theta < pi/2.
    given: {w: "2*pi/TE", lam: "pi/2 - theta"}
    lhs: "2*pi/(w*sin(lam))"
    rhs: "TE/cos(theta)"
  - id: poles-and-equator
    kind: identity
    text: "the pendulum rotates completely in 1 day at the North pole where theta = 0 and has no rotation at the equator where theta = 90 degrees"
    lhs: ["subs(TE/cos(theta), theta, 0)", "subs(w*cos(theta), theta, pi/2)"]
    rhs: ["TE", "0"]
  - id: chapel-hill
    kind: value
    text: "Chapel Hill has a latitude of 36 degrees, a Foucault pendulum takes T_Foucault = 24 hours/sin 36 degrees ~ 41 hours to make a full revolution"
    note: >-
      The text's inputs: T_Earth = 24 hours (the solar day, not the sidereal day of 23.93 hours) and sin lambda = sin 36
      degrees (= cos theta). 24/sin 36 degrees = 40.83. The text calls it approximate ("~"): two significant figures,
      those of its data, ±0.5 hours.
    expr: "24/sin(36*pi/180)"
    value: 41
    inputs: ["24 hours", "36 degrees"]
unchecked:
  - text: "The Foucault pendulum is a swinging weight supported by a long wire ... The plane of the pendulum gradually rotates, demonstrating the Earth's rotation."
    reason: "description in prose"
  - text: "The equation of motion for acceleration takes into account the vertical acceleration due to gravity, the acceleration from the tension and the Coriolis acceleration: a_r = g + T/m - 2 omega x v_r"
    reason: "the equation of motion in the rotating frame, quoted; its Coriolis term is checked in coriolis-corrected, its horizontal components in equations-of-motion"
  - text: "Looking for the period of rotation, we are concerned only with the x and y accelerations."
    reason: "a modelling choice in prose (the vertical Coriolis component is dropped with the change in height)"
  - text: "This is the damped oscillation expression. It's solution is ... the over damped case"
    reason: >-
      terminology in prose, and a misnomer: the coefficient 2i omega sin lambda of xi' is imaginary, the characteristic
      roots -i omega sin lambda +- i sqrt(g/l + omega^2 sin^2 lambda) are purely imaginary, and nothing is damped
      (xi-exact-solution); the solution itself is checked in xi-solution
