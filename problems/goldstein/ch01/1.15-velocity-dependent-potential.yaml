source: {document: goldstein-solutions, chapter: 1, problem: "1.15", page: 26}
title: "Generalized potential U = V(r) + sigma . L: forces in Cartesian and spherical coordinates, equations of motion"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  sx: {real: true, dimension: "1/T"}
  sy: {real: true, dimension: "1/T"}
  sz: {real: true, dimension: "1/T"}
  sig: {real: true, dimension: "1/T"}
  r: {positive: true, range: [0.5, 3], dimension: L}
  theta: {real: true, range: [0.2, 2.9], dimension: 1}
  V: {function: [r], dimension: "M*L**2/T**2"}
  s: {real: true, dimension: L}   # the bound variable of subs(diff(V(s), s), s, ...), V' at a point
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  z: {real: true, dimension: L}
  phi: {real: true, dimension: 1}
coordinates: [x, y, z, r, theta, phi]
claims:
  - id: sigma-dot-l
    kind: identity
    text: "m sx (y vz - z vy) + m sy (z vx - x vz) + m sz (x vy - vx y) = sigma . (r x p)"
    note: "Page 26 estimated from the page breaks after the marker of page 26. p = m v; OCR lost the overdots (v = r')."
    lhs: "m*sx*(y*z_dot - z*y_dot) + m*sy*(z*x_dot - x*z_dot) + m*sz*(x*y_dot - x_dot*y)"
    rhs: "dot([sx, sy, sz], cross([x, y, z], m*[x_dot, y_dot, z_dot]))"
  - id: qx
    kind: derivation
    text: >-
      Qx = d/dt (m sy z - m sz y) - d/dx [V(sqrt(x^2+y^2+z^2)) + m sx (y vz - z vy) + m sy (z vx - x vz) + m sz (x vy - vx y)]
      = m (sy vz - sz vy) - [V'(r) x/r - m sy vz + m sz vy] = 2 m (sy vz - sz vy) - V' x/r
    note: >-
      Q_j = d/dt dU/dq_j' - dU/dq_j, i.e. EL(U, q_j). The OCR shows V'(sqrt(x^2+y^2+z^2)) (x^2+y^2+z^2)^(-1/2) x,
      written as printed: V' at sqrt(x^2+y^2+z^2) is subs(diff(V(s), s), s, sqrt(x**2 + y**2 + z**2)), so the
      chain rule dV/dx = V'(r) x/r is checked, not assumed; the last line's V' x/r has r = rho.
    given:
      rho: "sqrt(x**2 + y**2 + z**2)"
      U: "V(rho) + m*sx*(y*z_dot - z*y_dot) + m*sy*(z*x_dot - x*z_dot) + m*sz*(x*y_dot - x_dot*y)"
    steps:
      - "EL(U, x)"
      - "Dt(m*sy*z - m*sz*y) - diff(U, x)"
      - "m*(sy*z_dot - sz*y_dot) - (subs(diff(V(s), s), s, sqrt(x**2 + y**2 + z**2))*(x**2 + y**2 + z**2)**(-1/2)*x - m*sy*z_dot + m*sz*y_dot)"
      - "2*m*(sy*z_dot - sz*y_dot) - subs(diff(V(s), s), s, rho)*x/rho"
  - id: qy-qz
    kind: identity
    text: "Qy = 2 m (sz vx - sx vz) - V' y/r, Qz = 2 m (sx vy - sy vx) - V' z/r"
    note: >-
      V' y/r and V' z/r as printed, V' at r = sqrt(x^2+y^2+z^2) written subs(diff(V(s), s), s, ...) (see qx), r written
      out on the right rather than taken from rho, so that the chain rule through U's V(rho) is checked.
    given:
      rho: "sqrt(x**2 + y**2 + z**2)"
      U: "V(rho) + m*sx*(y*z_dot - z*y_dot) + m*sy*(z*x_dot - x*z_dot) + m*sz*(x*y_dot - x_dot*y)"
    lhs: ["EL(U, y)", "EL(U, z)"]
    rhs:
      - "2*m*(sz*x_dot - sx*z_dot) - subs(diff(V(s), s), s, sqrt(x**2 + y**2 + z**2))*y/sqrt(x**2 + y**2 + z**2)"
      - "2*m*(sx*y_dot - sy*x_dot) - subs(diff(V(s), s), s, sqrt(x**2 + y**2 + z**2))*z/sqrt(x**2 + y**2 + z**2)"
  - id: force-vector
    kind: identity
    text: "the generalized force is F = 2 m (sigma x v) - V' r/r"
    note: "V' r/r (r/r the unit vector) written as the gradient of V(r) (see qx)."
    given:
      rho: "sqrt(x**2 + y**2 + z**2)"
      U: "V(rho) + m*sx*(y*z_dot - z*y_dot) + m*sy*(z*x_dot - x*z_dot) + m*sz*(x*y_dot - x_dot*y)"
    lhs: ["EL(U, x)", "EL(U, y)", "EL(U, z)"]
    rhs: "2*m*cross([sx, sy, sz], [x_dot, y_dot, z_dot]) - [diff(V(rho), x), diff(V(rho), y), diff(V(rho), z)]"
  - id: cartesian-velocity-spherical
    kind: identity
    text: "x' = r(-sin theta sin phi phi' + cos phi cos theta theta') + r' sin theta cos phi, y' = r(sin theta cos phi phi' + sin phi cos theta theta') + r' sin theta sin phi"
    lhs:
      - "r*(-sin(theta)*sin(phi)*phi_dot + cos(phi)*cos(theta)*theta_dot) + r_dot*sin(theta)*cos(phi)"
      - "r*(sin(theta)*cos(phi)*phi_dot + sin(phi)*cos(theta)*theta_dot) + r_dot*sin(theta)*sin(phi)"
    rhs: ["Dt(r*sin(theta)*cos(phi))", "Dt(r*sin(theta)*sin(phi))"]
  - id: angular-momentum-z
    kind: derivation
    text: >-
      x y' - y x' = r sin theta cos phi [r(sin theta cos phi phi' + sin phi cos theta theta') + r' sin theta sin phi]
      - r sin theta sin phi [r(-sin theta sin phi phi' + cos phi cos theta theta') + r' sin theta cos phi]
      = r^2 sin^2 theta cos^2 phi phi' + r^2 sin^2 theta sin^2 phi phi' = r^2 sin^2 theta phi', so U = V(r) + m sigma r^2 sin^2 theta phi'
    note: "sigma is taken along z, so U = V(r) + m sigma (x y' - y x')."
    given: {X: "r*sin(theta)*cos(phi)", Y: "r*sin(theta)*sin(phi)"}
    steps:
      - "X*Dt(Y) - Y*Dt(X)"
      - "r*sin(theta)*cos(phi)*(r*(sin(theta)*cos(phi)*phi_dot + sin(phi)*cos(theta)*theta_dot) + r_dot*sin(theta)*sin(phi)) - r*sin(theta)*sin(phi)*(r*(-sin(theta)*sin(phi)*phi_dot + cos(phi)*cos(theta)*theta_dot) + r_dot*sin(theta)*cos(phi))"
      - "r**2*sin(theta)**2*cos(phi)**2*phi_dot + r**2*sin(theta)**2*sin(phi)**2*phi_dot"
      - "r**2*sin(theta)**2*phi_dot"
  - id: q-r
    kind: derivation
    text: "Qr = -dU/dr + d/dt(dU/dr') = -dV/dr - 2 m sigma r sin^2 theta phi' + d/dt(0) = -dV/dr - 2 m sigma r sin^2 theta phi'"
    given: {Us: "V + m*sig*r**2*sin(theta)**2*phi_dot"}
    steps:
      - "EL(Us, r)"
      - "-diff(Us, r) + Dt(diff(Us, r_dot))"
      - "-diff(V, r) - 2*m*sig*r*sin(theta)**2*phi_dot + Dt(0)"
      - "-diff(V, r) - 2*m*sig*r*sin(theta)**2*phi_dot"
  - id: q-theta
    kind: identity
    text: "Q_theta = -2 m sigma r^2 sin theta phi' cos theta"
    given: {Us: "V + m*sig*r**2*sin(theta)**2*phi_dot"}
    lhs: "EL(Us, theta)"
    rhs: "-2*m*sig*r**2*sin(theta)*phi_dot*cos(theta)"
  - id: q-phi
    kind: derivation
    text: "Q_phi = d/dt(m sigma r^2 sin^2 theta) = m sigma (r^2 2 sin theta cos theta theta' + sin^2 theta 2 r r') = 2 m sigma r^2 sin theta cos theta theta' + 2 m sigma r r' sin^2 theta"
    given: {Us: "V + m*sig*r**2*sin(theta)**2*phi_dot"}
    steps:
      - "EL(Us, phi)"
      - "Dt(m*sig*r**2*sin(theta)**2)"
      - "m*sig*(r**2*2*sin(theta)*cos(theta)*theta_dot + sin(theta)**2*2*r*r_dot)"
      - "2*m*sig*r**2*sin(theta)*cos(theta)*theta_dot + 2*m*sig*r*r_dot*sin(theta)**2"
  - id: q-phi-from-cartesian
    kind: derivation
    text: >-
      Q_phi = F . dr/dphi = Qx(-r sin theta sin phi) + Qy(r sin theta cos phi) + Qz(0)
      = [2m(-sz vy) - V' x/r](-r sin theta sin phi) + [2m(sz vx) - V' y/r](r sin theta cos phi)
      = V'(x sin theta sin phi - y sin theta cos phi) - 2 m r sin theta sigma [vy sin phi + vx cos phi]
      = V'(r sin^2 theta cos phi sin phi - r sin^2 theta sin phi cos phi) - 2 m r sin theta sigma [vy sin phi + vx cos phi]
      = -2 m r sin theta sigma [vy sin phi + vx cos phi]
      = -2 m r sin theta sigma [sin phi (r sin theta cos phi phi' + r sin phi cos theta theta' + r' sin theta sin phi) + cos phi (-r sin theta sin phi phi' + r cos phi cos theta theta' + r' sin theta cos phi)]
      = 2 m sigma r sin theta [r sin^2 phi cos theta theta' + r' sin theta sin^2 phi + r cos^2 phi cos theta theta' + r' sin theta cos^2 phi]
      = 2 m sigma r sin theta [r cos theta theta' + r' sin theta], which checks with part a
    note: "sigma along z (sz = sigma, sx = sy = 0); V' = dV/dr; vx, vy the Cartesian velocity components in spherical coordinates."
    given:
      X: "r*sin(theta)*cos(phi)"
      Y: "r*sin(theta)*sin(phi)"
      vx: "Dt(r*sin(theta)*cos(phi))"
      vy: "Dt(r*sin(theta)*sin(phi))"
      Vp: "diff(V, r)"
      Qx: "2*m*(-sig*vy) - Vp*X/r"
      Qy: "2*m*(sig*vx) - Vp*Y/r"
      Us: "V + m*sig*r**2*sin(theta)**2*phi_dot"
    steps:
      - "Qx*diff(X, phi) + Qy*diff(Y, phi) + 0"
      - "Qx*(-r*sin(theta)*sin(phi)) + Qy*(r*sin(theta)*cos(phi))"
      - "(2*m*(-sig*vy) - Vp*X/r)*(-r*sin(theta)*sin(phi)) + (2*m*(sig*vx) - Vp*Y/r)*(r*sin(theta)*cos(phi))"
      - "Vp*(X*sin(theta)*sin(phi) - Y*sin(theta)*cos(phi)) - 2*m*r*sin(theta)*sig*(vy*sin(phi) + vx*cos(phi))"
      - "Vp*(r*sin(theta)**2*cos(phi)*sin(phi) - r*sin(theta)**2*sin(phi)*cos(phi)) - 2*m*r*sin(theta)*sig*(vy*sin(phi) + vx*cos(phi))"
      - "-2*m*r*sin(theta)*sig*(vy*sin(phi) + vx*cos(phi))"
      - "-2*m*r*sin(theta)*sig*(sin(phi)*(r*sin(theta)*cos(phi)*phi_dot + r*sin(phi)*cos(theta)*theta_dot + r_dot*sin(theta)*sin(phi)) + cos(phi)*(-r*sin(theta)*sin(phi)*phi_dot + r*cos(phi)*cos(theta)*theta_dot + r_dot*sin(theta)*cos(phi)))"
      - "2*m*sig*r*sin(theta)*(r*sin(phi)**2*cos(theta)*theta_dot + r_dot*sin(theta)*sin(phi)**2 + r*cos(phi)**2*cos(theta)*theta_dot + r_dot*sin(theta)*cos(phi)**2)"
      - "2*m*sig*r*sin(theta)*(r*cos(theta)*theta_dot + r_dot*sin(theta))"
      - "EL(Us, phi)"
    expect: false
    consequence: step
    erratum: >-
      Sign slip in the sigma term: (-2m sigma vy)(-r sin theta sin phi) + (2m sigma vx)(r sin theta cos phi)
      = +2 m r sin theta sigma (vy sin phi + vx cos phi), but the text writes -2 m r sin theta sigma [...] in three
      lines ('Pull out the V' terms' through 'Plug in vy and vx'); the sign comes back without comment in the next
      line, so the final Q_phi = 2 m sigma r sin theta (r cos theta theta' + r' sin theta) is right.
  - id: q-phi-from-cartesian-corrected
    kind: derivation
    text: "(corrected) the same chain with +2 m r sin theta sigma [vy sin phi + vx cos phi] in the three middle lines"
    corrects: q-phi-from-cartesian
    given:
      X: "r*sin(theta)*cos(phi)"
      Y: "r*sin(theta)*sin(phi)"
      vx: "Dt(r*sin(theta)*cos(phi))"
      vy: "Dt(r*sin(theta)*sin(phi))"
      Vp: "diff(V, r)"
      Qx: "2*m*(-sig*vy) - Vp*X/r"
      Qy: "2*m*(sig*vx) - Vp*Y/r"
      Us: "V + m*sig*r**2*sin(theta)**2*phi_dot"
    steps:
      - "Qx*diff(X, phi) + Qy*diff(Y, phi) + 0"
      - "Qx*(-r*sin(theta)*sin(phi)) + Qy*(r*sin(theta)*cos(phi))"
      - "(2*m*(-sig*vy) - Vp*X/r)*(-r*sin(theta)*sin(phi)) + (2*m*(sig*vx) - Vp*Y/r)*(r*sin(theta)*cos(phi))"
      - "Vp*(X*sin(theta)*sin(phi) - Y*sin(theta)*cos(phi)) + 2*m*r*sin(theta)*sig*(vy*sin(phi) + vx*cos(phi))"
      - "Vp*(r*sin(theta)**2*cos(phi)*sin(phi) - r*sin(theta)**2*sin(phi)*cos(phi)) + 2*m*r*sin(theta)*sig*(vy*sin(phi) + vx*cos(phi))"
      - "2*m*r*sin(theta)*sig*(vy*sin(phi) + vx*cos(phi))"
      - "2*m*r*sin(theta)*sig*(sin(phi)*(r*sin(theta)*cos(phi)*phi_dot + r*sin(phi)*cos(theta)*theta_dot + r_dot*sin(theta)*sin(phi)) + cos(phi)*(-r*sin(theta)*sin(phi)*phi_dot + r*cos(phi)*cos(theta)*theta_dot + r_dot*sin(theta)*cos(phi)))"
      - "2*m*sig*r*sin(theta)*(r*sin(phi)**2*cos(theta)*theta_dot + r_dot*sin(theta)*sin(phi)**2 + r*cos(phi)**2*cos(theta)*theta_dot + r_dot*sin(theta)*cos(phi)**2)"
      - "2*m*sig*r*sin(theta)*(r*cos(theta)*theta_dot + r_dot*sin(theta))"
      - "EL(Us, phi)"
  - id: kinetic-energy-spherical
    kind: identity
    text: "v = r' r^ + r theta' theta^ + r sin theta phi' phi^; T = (1/2) m v^2 = (1/2) m (r'^2 + r^2 theta'^2 + r^2 sin^2 theta phi'^2)"
    note: "First-principles check against the Cartesian position (r sin theta cos phi, r sin theta sin phi, r cos theta)."
    lhs: "m*(r_dot**2 + r**2*theta_dot**2 + r**2*sin(theta)**2*phi_dot**2)/2"
    rhs: "m*(Dt(r*sin(theta)*cos(phi))**2 + Dt(r*sin(theta)*sin(phi))**2 + Dt(r*cos(theta))**2)/2"
  - id: kinetic-terms
    kind: identity
    text: >-
      d/dt(dT/dr') - dT/dr = m r'' - m r theta'^2 - m r sin^2 theta phi'^2;
      d/dt(m r^2 theta') - m r^2 sin theta phi'^2 cos theta = m r^2 theta'' + 2 m r r' theta' - m r^2 sin theta phi'^2 cos theta;
      d/dt(m r^2 sin^2 theta phi') = m r^2 sin^2 theta phi'' + 2 m r^2 sin theta cos theta theta' phi' + 2 m r r' sin^2 theta phi'
    given: {T: "m*(r_dot**2 + r**2*theta_dot**2 + r**2*sin(theta)**2*phi_dot**2)/2"}
    lhs: ["EL(T, r)", "EL(T, theta)", "EL(T, phi)"]
    rhs:
      - "m*r_ddot - m*r*theta_dot**2 - m*r*sin(theta)**2*phi_dot**2"
      - "m*r**2*theta_ddot + 2*m*r*r_dot*theta_dot - m*r**2*sin(theta)*phi_dot**2*cos(theta)"
      - "m*r**2*sin(theta)**2*phi_ddot + 2*m*r**2*sin(theta)*cos(theta)*theta_dot*phi_dot + 2*m*r*r_dot*sin(theta)**2*phi_dot"
  - id: r-equation-algebra
    kind: derivation
    text: "m r'' - m r theta'^2 - m r sin^2 theta phi'^2 + V' + 2 m sigma r sin^2 theta phi' = m r'' - m r theta'^2 + m r sin^2 theta phi' (2 sigma - phi') + V'"
    steps:
      - "m*r_ddot - m*r*theta_dot**2 - m*r*sin(theta)**2*phi_dot**2 + diff(V, r) + 2*m*sig*r*sin(theta)**2*phi_dot"
      - "m*r_ddot - m*r*theta_dot**2 + m*r*sin(theta)**2*phi_dot*(2*sig - phi_dot) + diff(V, r)"
  - id: equations-of-motion
    kind: equations-of-motion
    text: >-
      m r'' - m r theta'^2 + m r sin^2 theta phi'(2 sigma - phi') + V' = 0;
      m r^2 theta'' + 2 m r r' theta' + m r^2 sin theta cos theta phi'(2 sigma - phi') = 0;
      m r^2 sin^2 theta phi'' + 2 m r^2 sin theta cos theta theta'(phi' - sigma) + 2 m r r' sin^2 theta (phi' - sigma) = 0
    note: "Checked as the Euler-Lagrange equations of L = T - U with U = V(r) + m sigma r^2 sin^2 theta phi'."
    lagrangian: "m*(r_dot**2 + r**2*theta_dot**2 + r**2*sin(theta)**2*phi_dot**2)/2 - V - m*sig*r**2*sin(theta)**2*phi_dot"
    equations:
      r: "m*r_ddot - m*r*theta_dot**2 + m*r*sin(theta)**2*phi_dot*(2*sig - phi_dot) + diff(V, r) = 0"
      theta: "m*r**2*theta_ddot + 2*m*r*r_dot*theta_dot + m*r**2*sin(theta)*cos(theta)*phi_dot*(2*sig - phi_dot) = 0"
      phi: "m*r**2*sin(theta)**2*phi_ddot + 2*m*r**2*sin(theta)*cos(theta)*theta_dot*(phi_dot - sig) + 2*m*r*r_dot*sin(theta)**2*(phi_dot - sig) = 0"
unchecked:
  - text: "The trick to this is setting up the coordinate system so that sigma is along the z axis."
    reason: choice of axes, in prose
  - text: "Any of the other components could be equally compared in the same procedure."
    reason: "only Q_phi is worked out in the text; the other components are not asserted"
