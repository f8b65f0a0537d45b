source: {document: goldstein-solutions, chapter: 3, problem: "3.13", page: 74}
title: "Circular orbit through the centre of force: f = -8 l^2 R^2/(m r^5), E = 0, period 2 m pi R^2/l"
# Pages: the problem opens on page 74; V(r), f(r), T and E are on page 75, the period and x, y on page 76,
# theta' and x' = -(l/mR) tan(theta) on page 77.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  l: {positive: true, dimension: "M*L**2/T"}
  R: {positive: true, dimension: L}
  r: {positive: true, dimension: L}
  u: {positive: true, dimension: "1/L"}
  theta: {real: true, range: [-1.5, 1.5], dimension: 1}
coordinates: [theta]
claims:
  - id: circle-geometry
    kind: identity
    text: "with the origin at a point on the circle, a triangle drawn with r being the distance the mass is away from the origin will reveal r = 2R cos(theta)"
    note: >-
      First-principles check: the circle of radius R through the origin, centred at (R, 0); the point at distance
      r = 2R cos(theta) in the direction theta lies on it: (r cos(theta) - R)^2 + (r sin(theta))^2 = R^2.
    given: {r: "2*R*cos(theta)"}
    lhs: "(r*cos(theta) - R)**2 + (r*sin(theta))**2"
    rhs: "R**2"
  - id: du-dtheta
    kind: derivation
    text: "u = 1/(2R cos(theta)); d/dtheta u = (1/2R)[-cos^-2(theta)(-sin(theta))] = sin(theta)/(2R cos^2(theta))"
    steps:
      - "diff(1/(2*R*cos(theta)), theta)"
      - "1/(2*R)*(-cos(theta)**(-2)*(-sin(theta)))"
      - "sin(theta)/(2*R*cos(theta)**2)"
  - id: d2u-dtheta2
    kind: derivation
    text: >-
      d/dtheta [sin(theta)/(2R cos^2(theta))] = (1/2R)[sin(theta)(-2 cos^-3(theta))(-sin(theta)) + cos^-2(theta) cos(theta)];
      thus d^2u/dtheta^2 = (1/2R)[2 sin^2(theta)/cos^3(theta) + cos^2(theta)/cos^3(theta)] = (1 + sin^2(theta))/(2R cos^3(theta))
    steps:
      - "diff(sin(theta)/(2*R*cos(theta)**2), theta)"
      - "1/(2*R)*(sin(theta)*(-2*cos(theta)**(-3))*(-sin(theta)) + cos(theta)**(-2)*cos(theta))"
      - "1/(2*R)*(2*sin(theta)**2/cos(theta)**3 + cos(theta)**2/cos(theta)**3)"
      - "(1 + sin(theta)**2)/(2*R*cos(theta)**3)"
  - id: binet-lhs
    kind: derivation
    text: >-
      d^2u/dtheta^2 + u = (1 + sin^2(theta))/(2R cos^3(theta)) + cos^2(theta)/(2R cos^3(theta)) = 2/(2R cos^3(theta));
      that is 8R^2/(8R^3 cos^3(theta)) = 8R^2 u^3
    note: "The first step is computed from u = 1/(2R cos(theta)) directly; the last uses u = 1/(2R cos(theta)) again."
    given: {U: "1/(2*R*cos(theta))"}
    steps:
      - "diff(U, theta, 2) + U"
      - "(1 + sin(theta)**2)/(2*R*cos(theta)**3) + cos(theta)**2/(2*R*cos(theta)**3)"
      - "2/(2*R*cos(theta)**3)"
      - "8*R**2/(8*R**3*cos(theta)**3)"
      - "8*R**2*U**3"
  - id: potential-of-u
    kind: identity
    text: "Solving for V(1/u) by integrating yields V(1/u) = -(8R^2 l^2/4m) u^4, so that -(m/l^2) d/du V(1/u) = 8R^2 u^3"
    note: >-
      The orbit equation (Goldstein 3.34) is d^2u/dtheta^2 + u = -(m/l^2) d/du V(1/u). The OCR prints "-8R2l2 / 4mu4"; the
      u^4 follows the fraction on its denominator line (as elsewhere in the OCR), read as -(8R^2 l^2/(4m)) u^4, which the
      next line V(r) = -2 l^2 R^2/(m r^4) confirms. Checked by differentiating back.
    given: {V: "-8*R**2*l**2/(4*m)*u**4"}
    lhs: "-m/l**2*diff(V, u)"
    rhs: "8*R**2*u**3"
  - id: potential-of-r
    kind: identity
    text: "and we have V(r) = -2 l^2 R^2/(m r^4)"
    given: {u: "1/r"}
    lhs: "-8*R**2*l**2/(4*m)*u**4"
    rhs: "-2*l**2*R**2/(m*r**4)"
  - id: force
    kind: derivation
    text: "with force equal to f(r) = -d/dr V(r) = -8 l^2 R^2/(m r^5). This force is inversely proportional to r^5."
    steps:
      - "-diff(-2*l**2*R**2/(m*r**4), r)"
      - "-8*l**2*R**2/(m*r**5)"
  - id: r-dot
    kind: identity
    text: "r = 2R cos(theta) -> r' = -2R sin(theta) theta'; r^2 = 4R^2 cos^2(theta), r'^2 = 4R^2 sin^2(theta) theta'^2"
    note: "OCR lost the overdots: the line reads 'r2 = 4R2 cos2 theta r2 = 4R2 sin2 theta2', i.e. r^2 and r'^2 = 4R^2 sin^2(theta) theta'^2."
    lhs: ["Dt(2*R*cos(theta))", "(2*R*cos(theta))**2", "Dt(2*R*cos(theta))**2"]
    rhs: ["-2*R*sin(theta)*theta_dot", "4*R**2*cos(theta)**2", "4*R**2*sin(theta)**2*theta_dot**2"]
  - id: kinetic-energy
    kind: derivation
    text: >-
      T = (1/2) m (r'^2 + r^2 theta'^2); so, plugging these in, T = (1/2) m (4R^2 sin^2(theta) theta'^2 + 4R^2 cos^2(theta) theta'^2)
      = m 4R^2 theta'^2/2 = 2 m R^2 theta'^2
    note: >-
      First-principles check: the first step is T from the Cartesian position (r cos(theta), r sin(theta)) of the mass,
      with r = 2R cos(theta). OCR: "T = m4Rtheta2/2" lost the exponent of R (read 4R^2, as in the line before) and the dots.
    given: {X: "2*R*cos(theta)*cos(theta)", Y: "2*R*cos(theta)*sin(theta)"}
    steps:
      - "m*(Dt(X)**2 + Dt(Y)**2)/2"
      - "m*(Dt(2*R*cos(theta))**2 + (2*R*cos(theta))**2*theta_dot**2)/2"
      - "m*(4*R**2*sin(theta)**2*theta_dot**2 + 4*R**2*cos(theta)**2*theta_dot**2)/2"
      - "m*4*R**2*theta_dot**2/2"
      - "2*m*R**2*theta_dot**2"
  - id: kinetic-energy-of-r
    kind: identity
    text: "l = m r^2 theta', l^2 = m^2 r^4 theta'^2; T = 2 m R^2 theta'^2 -> T = 2 R^2 l^2/(m r^4)"
    note: "Checked with theta' = l/(m r^2) put into T = 2 m R^2 theta'^2, and l^2 = m^2 r^4 theta'^2 for that theta'."
    given: {w: "l/(m*r**2)"}
    lhs: ["2*m*R**2*w**2", "m**2*r**4*w**2"]
    rhs: ["2*R**2*l**2/(m*r**4)", "l**2"]
  - id: zero-energy
    kind: derivation
    text: "E = T + V = 2R^2 l^2/(m r^4) - 2R^2 l^2/(m r^4) = 0, the total energy is zero"
    note: "The first step is T + V from T = 2 m R^2 theta'^2 at theta' = l/(m r^2) and V(r) = -(8R^2 l^2/4m) u^4 at u = 1/r."
    given: {w: "l/(m*r**2)", u: "1/r"}
    steps:
      - "2*m*R**2*w**2 - 8*R**2*l**2/(4*m)*u**4"
      - "2*R**2*l**2/(m*r**4) - 2*R**2*l**2/(m*r**4)"
      - "0"
  - id: antiderivative
    kind: identity
    text: "the integral of cos^2(theta) is theta/2 + (1/4) sin(2 theta)"
    lhs: "diff(theta/2 + sin(2*theta)/4, theta)"
    rhs: "cos(theta)**2"
  - id: period
    kind: derivation
    text: >-
      P = int_{-pi/2}^{pi/2} (m r^2/l) dtheta = (m/l) int r^2 dtheta = (m/l) int 4R^2 cos^2(theta) dtheta
      = (4mR^2/l) int cos^2(theta) dtheta = (4mR^2/l)(theta/2 + (1/4) sin 2theta |_{-pi/2}^{pi/2}) = (4mR^2/l)(pi/4 + pi/4);
      and finally P = 2 m pi R^2/l
    note: >-
      The first step is P = int dt = int dtheta/theta' with theta' = l/(m r^2), r = 2R cos(theta), as r spans theta from
      -pi/2 to pi/2. The bar is written out as the antiderivative's values at the two limits. The integration variable
      is named th.
    steps:
      - "integrate(1/(l/(m*(2*R*cos(th))**2)), (th, -pi/2, pi/2))"
      - "integrate(m*(2*R*cos(th))**2/l, (th, -pi/2, pi/2))"
      - "m/l*integrate((2*R*cos(th))**2, (th, -pi/2, pi/2))"
      - "m/l*integrate(4*R**2*cos(th)**2, (th, -pi/2, pi/2))"
      - "4*m*R**2/l*integrate(cos(th)**2, (th, -pi/2, pi/2))"
      - "4*m*R**2/l*((pi/2/2 + sin(2*(pi/2))/4) - (-pi/2/2 + sin(2*(-pi/2))/4))"
      - "4*m*R**2/l*(pi/4 + pi/4)"
      - "2*m*pi*R**2/l"
  - id: x-and-y
    kind: identity
    text: "Remembering that r = 2R cos(theta): x = r cos(theta) = 2R cos^2(theta), y = r sin(theta) = 2R cos(theta) sin(theta) = R sin 2theta"
    given: {r: "2*R*cos(theta)"}
    lhs: ["r*cos(theta)", "r*sin(theta)", "2*R*cos(theta)*sin(theta)"]
    rhs: ["2*R*cos(theta)**2", "2*R*cos(theta)*sin(theta)", "R*sin(2*theta)"]
  - id: x-dot
    kind: derivation
    text: "Finding their derivatives, x' = -4R cos(theta) sin(theta) = -2R theta' sin 2theta"
    note: >-
      Read as printed: the OCR has "x = -4R cos theta sin theta = -2R theta sin 2theta", the first expression with no theta
      at all after sin(theta) (a lost overdot would leave the letter; here the letter is missing). The line on page 77,
      x' = -4Rl cos(theta) sin(theta)/(4mR^2 cos^2(theta)), is -4R cos(theta) sin(theta) theta' with theta' put in.
    steps:
      - "Dt(2*R*cos(theta)**2)"
      - "-4*R*cos(theta)*sin(theta)"
      - "-2*R*theta_dot*sin(2*theta)"
    expect: false
    consequence: step
    erratum: >-
      The middle expression lacks the factor theta': x' = d/dt(2R cos^2(theta)) = -4R cos(theta) sin(theta) theta'
      = -2R theta' sin 2theta. The end of the chain is right, and page 77 uses -4R cos(theta) sin(theta) theta'.
  - id: x-dot-corrected
    kind: derivation
    text: "(corrected) x' = -4R cos(theta) sin(theta) theta' = -2R theta' sin 2theta"
    corrects: x-dot
    steps:
      - "Dt(2*R*cos(theta)**2)"
      - "-4*R*cos(theta)*sin(theta)*theta_dot"
      - "-2*R*theta_dot*sin(2*theta)"
  - id: y-dot
    kind: identity
    text: "y' = 2R theta' cos 2theta"
    lhs: "Dt(R*sin(2*theta))"
    rhs: "2*R*theta_dot*cos(2*theta)"
  - id: speed
    kind: identity
    text: "v = sqrt(x'^2 + y'^2) = 2R theta'"
    note: >-
      theta' > 0: the text has theta' = l/(4mR^2 cos^2(theta)) with l > 0 (next claims). The velocities are computed
      from x = 2R cos^2(theta), y = R sin 2theta.
    where: ["theta_dot > 0"]
    lhs: "sqrt(Dt(2*R*cos(theta)**2)**2 + Dt(R*sin(2*theta))**2)"
    rhs: "2*R*theta_dot"
  - id: theta-dot
    kind: identity
    text: "l = m r^2 theta'; plugging in our r, and solving for theta': theta' = l/(4mR^2 cos^2(theta))"
    given: {r: "2*R*cos(theta)"}
    lhs: "l/(m*r**2)"
    rhs: "l/(4*m*R**2*cos(theta)**2)"
  - id: x-dot-tan
    kind: derivation
    text: "x' = -4Rl cos(theta) sin(theta)/(4mR^2 cos^2(theta)) = -(l/(mR)) tan(theta)"
    note: "The first step is x' = -4R cos(theta) sin(theta) theta' with theta' = l/(4mR^2 cos^2(theta))."
    given: {w: "l/(4*m*R**2*cos(theta)**2)"}
    steps:
      - "-4*R*cos(theta)*sin(theta)*w"
      - "-4*R*l*cos(theta)*sin(theta)/(4*m*R**2*cos(theta)**2)"
      - "-l/(m*R)*tan(theta)"
unchecked:
  - text: "the differential equation of the orbit, equation (3.34) in Goldstein, d^2u/dtheta^2 + u = -(m/l^2) d/du V(1/u), r = 1/u"
    reason: "textbook formula quoted; it is applied in binet-lhs and potential-of-u"
  - text: "P = int dt = int (dt/dtheta) dtheta = int dtheta/theta', because theta' = l/(m r^2)"
    reason: "the setting-up of the period integral (change of variable); its evaluation is checked in period"
  - text: "As we get closer to the origin, theta becomes close to +-pi/2, theta = +-(pi/2 - delta); as delta -> 0, theta -> +-pi/2 and theta' -> infinity"
    reason: "a limit argued in prose (theta' = l/(4mR^2 cos^2(theta)) is checked in theta-dot)"
  - text: "All x', y' and v are directly proportional to the theta' term ... tan(theta) -> infinity as theta -> +-pi/2, so all three are infinite at the centre of force"
    reason: "a qualitative conclusion about divergence; the expressions it rests on are checked in x-dot-tan, y-dot and speed"
