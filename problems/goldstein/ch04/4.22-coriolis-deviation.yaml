source: {document: goldstein-solutions, chapter: 4, problem: "4.22", page: 99}
title: "Coriolis deviation of a horizontally fired projectile: psi = omega cos(theta) t"
# Page: Homework 7 opens after the page break that follows the marker of page 98, i.e. on page 99; the
# Coriolis force and the answer are printed on page 100 (after its marker).
dimensions: true
symbols:
  w: {positive: true, dimension: "1/T"}
  theta: {real: true, range: [0, 3.14], dimension: 1}
  v: {positive: true, dimension: "L/T"}
  vx: {real: true, dimension: "L/T"}
  vy: {real: true, dimension: "L/T"}
  vz: {real: true, dimension: "L/T"}
  wx: {real: true, dimension: "1/T"}
  wy: {real: true, dimension: "1/T"}
  wz: {real: true, dimension: "1/T"}
  m: {positive: true, dimension: M}
claims:
  - id: omega-components
    kind: identity
    text: >-
      y' points horizontally north, x' east, z' to the sky; omega lies between y' and z', the angle between z' and
      omega is the co-latitude theta, there is no component of omega in the x' direction, and omega_z' = omega cos theta
    note: >-
      First-principles check: in Earth's frame (axis along Z) the site at co-latitude theta and longitude 0 has
      up = (sin theta, 0, cos theta), east = (0, 1, 0) and north = up x east = (-cos theta, 0, sin theta); the
      components of omega = (0, 0, omega) along east, north and up are compared with (0, omega sin theta, omega cos theta).
    given:
      Om: "[0, 0, w]"
      E: "[0, 1, 0]"
      N: "[-cos(theta), 0, sin(theta)]"
      U: "[sin(theta), 0, cos(theta)]"
    lhs: "[dot(Om, E), dot(Om, N), dot(Om, U)]"
    rhs: "[0, w*sin(theta), w*cos(theta)]"
  - id: latitude
    kind: identity
    text: "The latitude lambda is the angle from the equator: lambda = pi/2 - theta, so omega_z' = omega cos theta = omega sin lambda"
    given: {lam: "pi/2 - theta"}
    lhs: "w*cos(theta)"
    rhs: "w*sin(lam)"
  - id: coriolis-acceleration
    kind: identity
    text: "Fc = -2m(omega x v); our acceleration due to the Coriolis force is ac = -2(omega x v) = 2(v x omega)"
    note: "Checked for a general omega and v: the acceleration Fc/m equals 2(v x omega)."
    given: {Om: "[wx, wy, wz]", V: "[vx, vy, vz]"}
    lhs: "-2*m*cross(Om, V)/m"
    rhs: "2*cross(V, Om)"
  - id: omega-y-vertical
    kind: identity
    text: >-
      If we took into account the component in the y' direction we would have an effect causing the particle to move
      into the vertical direction: omega_y x v adds a contribution in the z direction, because the projectile is fired
      only along x' and y'
    note: "Checked as: omega_y y' x v, with v = (vx, vy, 0) horizontal, is vertical (its x' and y' components vanish)."
    given: {V: "[vx, vy, 0]"}
    lhs: "cross([0, w*sin(theta), 0], V)"
    rhs: "[0, 0, -vx*w*sin(theta)]"
  - id: ac-magnitude
    kind: identity
    text: "The component of omega in the z' direction is omega cos theta. Thus the magnitude of the acceleration is ac = 2 v omega cos theta"
    note: >-
      First-principles check: the horizontal part of ac = 2(v x omega) for a horizontal v = (vx, vy, 0), with the full
      omega = (0, omega sin theta, omega cos theta), has the magnitude 2 v omega cos theta, v = sqrt(vx^2 + vy^2).
      The where (cos theta > 0) is the northern hemisphere the text treats; in the southern one the magnitude is
      2 v omega |cos theta|.
    where: ["cos(theta) > 0"]
    given:
      V: "[vx, vy, 0]"
      Om: "[0, w*sin(theta), w*cos(theta)]"
      A: "2*cross(V, Om)"
      v: "sqrt(vx**2 + vy**2)"
    lhs: "sqrt(dot(A, [1, 0, 0])**2 + dot(A, [0, 1, 0])**2)"
    rhs: "2*v*w*cos(theta)"
  - id: deviation-to-the-right
    kind: identity
    text: "the direction of deviation being to the right in the northern hemisphere"
    note: >-
      Checked as: the component of ac = 2(v x omega) along v x z', the horizontal direction to the right of a horizontal
      v = (vx, vy, 0), is 2 omega cos theta v^2, positive for cos theta > 0 (northern hemisphere).
    given:
      V: "[vx, vy, 0]"
      Om: "[0, w*sin(theta), w*cos(theta)]"
    lhs: "dot(2*cross(V, Om), cross(V, [0, 0, 1]))"
    rhs: "2*w*cos(theta)*(vx**2 + vy**2)"
  - id: distance
    kind: derivation
    text: "The distance affected by this acceleration can be found through the equation of motion, d = (1/2) ac t^2 = v omega cos theta t^2"
    note: >-
      OCR: 'd =12act 2 = vω cos θt2' read as d = (1/2) a_c t^2 = v omega cos(theta) t^2. The first step is d from
      the equation of motion d'' = ac, from rest: the constant acceleration integrated twice over time.
    given: {ac: "2*v*w*cos(theta)"}
    steps:
      - "integrate(integrate(ac, (s, 0, u)), (u, 0, t))"
      - "ac*t**2/2"
      - "v*w*cos(theta)*t**2"
  - id: distance-first-principles
    kind: identity
    text: "d = v omega cos theta t^2 solves the equation of motion of the sideways displacement"
    note: >-
      First-principles check (to first order in omega): fired east with speed v, x' = v t; the horizontal Coriolis
      equation y'' = -2 omega cos theta x' is solved by y = -v omega cos theta t^2 (y' = 0 at t = 0), a displacement
      d = v omega cos theta t^2 to the south, i.e. to the right.
    lhs: "diff(-v*w*cos(theta)*t**2, t, 2)"
    rhs: "-2*w*cos(theta)*diff(v*t, t)"
  - id: psi
    kind: derivation
    text: "the distance traveled by the projectile is just x = vt; x psi = d -> psi = d/x = v omega cos theta t^2/(vt) = omega cos theta t"
    where: ["t > 0"]
    given: {d: "v*w*cos(theta)*t**2", x: "v*t"}
    steps:
      - "d/x"
      - "v*w*cos(theta)*t**2/(v*t)"
      - "w*cos(theta)*t"
  - id: psi-rate
    kind: identity
    text: "Therefore the angular deviation varies linearly on time with a rate of omega cos theta"
    lhs: "diff(w*cos(theta)*t, t)"
    rhs: "w*cos(theta)"
  - id: equator
    kind: identity
    text: "there is no Coriolis effect at the equator when theta = pi/2, therefore no angular deviation"
    lhs: "subs(w*cos(theta)*t, theta, pi/2)"
    rhs: "0"
unchecked:
  - text: "omega is directed north along the axis of rotation ... Parallel transport it to the surface; at the north pole it is aligned with z', at the equator with y'"
    reason: "geometric description in prose; the components it leads to are checked in omega-components"
  - text: "we can take a hint from Goldstein's Figure 4.13, that deflection of the horizontal trajectory in the northern hemisphere will depend on only the z' component of omega"
    reason: "refers to a figure of the textbook; the consequence is checked in omega-y-vertical and ac-magnitude"
  - text: "using a small angle of deviation, for psi we can draw a triangle"
    reason: "a figure and a small-angle argument in prose; the resulting psi = d/x is checked in psi"
