source: {document: goldstein-solutions, chapter: 5, problem: "5.6", page: 110}
title: "Torque-free symmetric top: precession of omega in the body, phi' = I3 omega3/(I1 cos theta), sin theta' = (Omega/phi') sin theta''"
# Page: counting the page breaks after the marker of page 106 (the lines that open with a space), 5.6 opens
# on page 110; phi' = I3 omega3/(I1 cos theta) is on page 112, sin theta' and the Earth estimate on pages 112-113,
# the cones on pages 113-114.
dimensions: true
symbols:
  I1: {positive: true, dimension: "M*L**2"}
  I2: {positive: true, dimension: "M*L**2"}
  I3: {positive: true, dimension: "M*L**2"}
  w1: {real: true, dimension: "1/T"}
  w2: {real: true, dimension: "1/T"}
  w3: {real: true, dimension: "1/T"}
  A: {real: true, dimension: "1/T"}
  Omega: {real: true, dimension: "1/T"}
  L: {positive: true, dimension: "M*L**2/T"}
  R: {positive: true, dimension: L}
  s: {positive: true, dimension: L}
  theta: {real: true, range: [0.1, 1.4], dimension: 1}
  phi: {real: true, dimension: 1}
  psi: {real: true, dimension: 1}
  theta_dot: {real: true, dimension: "1/T"}
  S2: {nonnegative: true, dimension: 1}
  ep: {positive: true, dimension: 1}
  c: {positive: true, dimension: 1}
  u: {positive: true, dimension: 1}
  v: {real: true, dimension: 1}
coordinates: [phi, psi]
claims:
  - id: euler-free-symmetric
    kind: identity
    text: >-
      Beginning with Euler's equation for force-free, symmetric, rigid body motion, we see that omega3 = constant. The other
      Euler equations are omega1' = -((I3 - I)/I omega3) omega2, omega2' = -((I3 - I)/I omega3) omega1
    note: >-
      The text's I (= I1 = I2) is named I1 here, because I is the imaginary unit. OCR lost the dots and flattened the
      fraction "(I3 - I)/I omega3". The left sides are Euler's equations (5.39') with N = 0 and I2 = I1, solved for the
      derivatives: omega_i' = omega_j omega_k (I_j - I_k)/I_i.
    given: {I2: I1}
    lhs: ["w2*w3*(I2 - I3)/I1", "w3*w1*(I3 - I1)/I2", "w1*w2*(I1 - I2)/I3"]
    rhs: ["-((I3 - I1)/I1*w3)*w2", "-((I3 - I1)/I1*w3)*w1", 0]
    expect: false
    consequence: step
    erratum: >-
      Sign of the second equation: I omega2' = omega3 omega1 (I3 - I) gives omega2' = +((I3 - I)/I omega3) omega1. With the
      printed minus, (omega1' + i omega2') - i Omega (omega1 + i omega2) would be -2 i Omega omega1, not 0; the next line
      (and its solution A e^(i Omega t)) follows from the correct sign.
  - id: euler-free-symmetric-corrected
    kind: identity
    text: "(corrected) omega1' = -((I3 - I)/I omega3) omega2, omega2' = +((I3 - I)/I omega3) omega1, omega3' = 0"
    corrects: euler-free-symmetric
    note: >-
      First-principles check: with no torque, L = (I1 omega1, I2 omega2, I3 omega3) is constant in space, so in the
      body frame I_i omega_i' = (L x omega)_i; at I2 = I1.
    given: {I2: I1, Lv: "[I1*w1, I2*w2, I3*w3]", Wv: "[w1, w2, w3]"}
    lhs: ["dot(cross(Lv, Wv), [1, 0, 0])/I1", "dot(cross(Lv, Wv), [0, 1, 0])/I2", "dot(cross(Lv, Wv), [0, 0, 1])/I3"]
    rhs: ["-((I3 - I1)/I1*w3)*w2", "((I3 - I1)/I1*w3)*w1", 0]
  - id: complex-equation
    kind: identity
    text: "Solving these, and by already making the substitution Omega = (I3 - I)/I omega3, we get (omega1' + i omega2') - i Omega (omega1 + i omega2) = 0"
    note: "omega1', omega2' from Euler's equations (with the sign of euler-free-symmetric-corrected)."
    given:
      Omega: "(I3 - I1)/I1*w3"
      w1dot: "w2*w3*(I1 - I3)/I1"
      w2dot: "w3*w1*(I3 - I1)/I1"
    lhs: "(w1dot + I*w2dot) - I*Omega*(w1 + I*w2)"
    rhs: 0
  - id: q-solution
    kind: identity
    text: "Let q = omega1 + i omega2. Now q' - i Omega q = 0 has solution q(t) = A e^(i Omega t)"
    lhs: "diff(A*exp(I*Omega*t), t) - I*Omega*A*exp(I*Omega*t)"
    rhs: 0
  - id: q-real-imaginary
    kind: identity
    text: "this is omega1 + i omega2 = A cos Omega t + i A sin Omega t, and we see omega1(t) = A cos Omega t, omega2(t) = A sin Omega t"
    note: "A (real) and Omega t real; the second and third entries are the real and imaginary parts."
    lhs: ["A*exp(I*Omega*t)", "re(A*exp(I*Omega*t))", "im(A*exp(I*Omega*t))"]
    rhs: ["A*cos(Omega*t) + I*A*sin(Omega*t)", "A*cos(Omega*t)", "A*sin(Omega*t)"]
  - id: precession-solves-euler
    kind: identity
    text: >-
      The x3 axis is the symmetry axis of the body, so the angular velocity vector precesses about the body x3 axis with a
      constant angular frequency Omega = (I3 - I)/I omega3
    note: >-
      First-principles check: omega1 = A cos Omega t, omega2 = A sin Omega t (omega3 constant) satisfy Euler's equations
      for N = 0, I1 = I2, I omega1' = (I - I3) omega2 omega3 and I omega2' = (I3 - I) omega3 omega1.
    given:
      Omega: "(I3 - I1)/I1*w3"
      W1: "A*cos(Omega*t)"
      W2: "A*sin(Omega*t)"
    lhs: ["I1*diff(W1, t)", "I1*diff(W2, t)"]
    rhs: ["(I1 - I3)*W2*w3", "(I3 - I1)*w3*W1"]
  - id: two-cone-components
    kind: identity
    text: >-
      L1 = 0, L2 = L sin theta, L3 = L cos theta; if alpha is the angle between omega and the vertical body axis,
      omega1 = 0, omega2 = omega sin alpha, omega3 = omega cos alpha; L1 = I1 omega1 = 0, L2 = I1 omega2 = I1 omega sin alpha,
      L3 = I3 omega3 = I3 omega cos alpha
    note: >-
      The body components at the instant where x2 lies in the plane of x3, omega and L. Checked: with L2 = I1 omega2 and
      L3 = I3 omega3, omega = |omega| and alpha = atan2(omega2, omega3) give omega2 = omega sin alpha, omega3 = omega cos alpha,
      and L^2 = L2^2 + L3^2.
    given:
      W2: "L*sin(theta)/I1"
      W3: "L*cos(theta)/I3"
      omega: "sqrt(W2**2 + W3**2)"
      alpha: "atan2(W2, W3)"
    lhs: ["I1*W2", "I3*W3", "W2", "W3", "(I1*W2)**2 + (I3*W3)**2"]
    rhs: ["I1*omega*sin(alpha)", "I3*omega*cos(alpha)", "omega*sin(alpha)", "omega*cos(alpha)", "L**2"]
  - id: omega2-at-psi0
    kind: identity
    text: "using the instant in time where x2 is in the plane of x3, omega, and L, where psi = 0: omega2 = phi' sin theta cos psi - theta' sin psi, omega2 = phi' sin theta"
    note: "theta is constant in the torque-free motion, so it is a symbol here, not a coordinate, and theta' a separate symbol; the theta' term vanishes at psi = 0."
    lhs: "subs(phi_dot*sin(theta)*cos(psi) - theta_dot*sin(psi), psi, 0)"
    rhs: "phi_dot*sin(theta)"
  - id: phi-dot-chain
    kind: derivation
    text: >-
      phi' = omega2/sin theta = omega sin alpha/sin theta = omega (L2/(I1 omega)) L/L2 = L/I1. Plugging in L3:
      phi' = L/I1 = L3/(I1 cos theta) = I3 omega3/(I1 cos theta)
    note: >-
      OCR: "phi = omega2/sin theta = omega sin alpha sin theta = omega(L2/I1 omega) L/L2 = L/I1", read with the fraction bars
      (sin alpha = L2/(I1 omega) and 1/sin theta = L/L2). Body components as in two-cone-components.
    given:
      L2: "L*sin(theta)"
      L3: "L*cos(theta)"
      W2: "L2/I1"
      W3: "L3/I3"
      omega: "sqrt(W2**2 + W3**2)"
      alpha: "atan2(W2, W3)"
    steps:
      - "W2/sin(theta)"
      - "omega*sin(alpha)/sin(theta)"
      - "omega*(L2/(I1*omega))*L/L2"
      - "L/I1"
      - "L3/(I1*cos(theta))"
      - "I3*W3/(I1*cos(theta))"
  - id: phi-dot-first-principles
    kind: identity
    text: "the symmetry axis rotates in space about the fixed direction of the angular momentum with angular frequency phi' = I3 omega3/(I1 cos theta)"
    note: >-
      First-principles check: with L along the space z axis, its body components are A (0, 0, L) = L (sin theta sin psi,
      sin theta cos psi, cos theta) (A = B C D, Goldstein's Euler-angle rotation). The motion theta' = 0,
      phi' = I3 omega3/(I1 cos theta) with omega3 = L cos theta/I3 (i.e. phi' = L/I1) and psi' = omega3 - phi' cos theta
      makes (I1 omega1, I1 omega2, I3 omega3), with the body components of omega in Euler angles, equal to them, at every phi, psi.
    given:
      W3: "L*cos(theta)/I3"
      thd: 0
      phid: "I3*W3/(I1*cos(theta))"
      psid: "W3 - phid*cos(theta)"
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
    lhs: "Matrix([[I1*(phid*sin(theta)*sin(psi) + thd*cos(psi))], [I1*(phid*sin(theta)*cos(psi) - thd*sin(psi))], [I3*(phid*cos(theta) + psid)]])"
    rhs: "B*C*D*Matrix([[0], [0], [L]])"
  - id: omega-cross-l
    kind: identity
    text: "|omega x L| = omega L sin theta' = L sqrt(omega_x^2 + omega_y^2)"
    note: "L along the space z axis; omega_x, omega_y, omega_z the space components of omega (named w1, w2, w3 here)."
    given:
      cr: "cross([w1, w2, w3], [0, 0, L])"
    lhs: "sqrt(dot(cr, cr))"
    rhs: "L*sqrt(w1**2 + w2**2)"
  - id: omega-cross-l-euler
    kind: identity
    text: >-
      Using the angular velocity components in terms of Euler angles in the space fixed frame, this is equal to
      omega L sin theta' = L phi' sin theta, with theta fixed, and theta' = 0
    note: >-
      First-principles check: the space components of omega are the entries of the antisymmetric matrix (dA^T/dt) A
      (A = B C D, x_body = A x_space); theta is constant (a symbol), phi and psi the coordinates. Checked as squares,
      (L^2 (omega_x^2 + omega_y^2) = (L phi' sin theta)^2), which is equivalent for the two magnitudes; with
      (dA^T/dt) A = ((0, -wz, wy), (wz, 0, -wx), (-wy, wx, 0)), its product with (0, 0, 1) is (wy, -wx, 0).
    given: &SPACE
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      A: "B*C*D"
      vs: "transpose(Dt(A))*A*Matrix([[0], [0], [1]])"
    lhs: "L**2*transpose(vs)*vs"
    rhs: "Matrix([[(L*phi_dot*sin(theta))**2]])"
    expect: false
    consequence: step
    erratum: >-
      phi' for psi': with theta' = 0 the space components are omega_x = psi' sin theta sin phi, omega_y = -psi' sin theta cos phi,
      so |omega x L| = L sqrt(omega_x^2 + omega_y^2) = L |psi'| sin theta, not L phi' sin theta (the body components give
      phi' sin theta, see omega-cross-x3). The ratio below needs psi' here to give psi'/phi'.
  - id: omega-cross-l-euler-corrected
    kind: identity
    text: "(corrected) omega L sin theta' = L sqrt(omega_x^2 + omega_y^2) = L |psi'| sin theta, with theta' = 0"
    corrects: omega-cross-l-euler
    given: *SPACE
    lhs: "L**2*transpose(vs)*vs"
    rhs: "Matrix([[(L*psi_dot*sin(theta))**2]])"
  - id: omega-cross-x3
    kind: identity
    text: >-
      For omega x x3 we have |omega x x3| = omega sin theta'' = sqrt(omega_x'^2 + omega_y'^2). Using the angular velocity
      components in terms of Euler angles in the body fixed frame, this is equal to omega sin theta'' = phi' sin theta
    note: >-
      omega_x', omega_y' are the body components omega1, omega2, with theta' = 0. Checked as squares (both sides are
      magnitudes): |omega x e3|^2 = omega1^2 + omega2^2 = (phi' sin theta)^2.
    given:
      b1: "phi_dot*sin(theta)*sin(psi)"
      b2: "phi_dot*sin(theta)*cos(psi)"
      b3: "phi_dot*cos(theta) + psi_dot"
      cr: "cross([b1, b2, b3], [0, 0, 1])"
    lhs: ["dot(cr, cr)", "b1**2 + b2**2"]
    rhs: ["b1**2 + b2**2", "(phi_dot*sin(theta))**2"]
  - id: ratio-printed
    kind: identity
    text: "Using these two expressions, we may find their ratio omega L sin theta'/(omega sin theta'') = L phi' sin theta/(phi' sin theta)"
    note: >-
      The left side from first principles, |omega x L|/|omega x e3|, with the space and body components of omega in Euler
      angles at theta' = 0 (as in omega-cross-l-euler and omega-cross-x3); the printed right side equals L. Checked as squares.
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      A: "B*C*D"
      vs: "transpose(Dt(A))*A*Matrix([[0], [0], [1]])"
      vb: "A*transpose(Dt(A))*Matrix([[0], [0], [1]])"
    lhs: "L**2*transpose(vs)*vs"
    rhs: "(L*phi_dot*sin(theta)/(phi_dot*sin(theta)))**2*transpose(vb)*vb"
    expect: false
    consequence: step
    erratum: >-
      Carries the slip of omega-cross-l-euler: the ratio is L |psi'| sin theta/(|phi'| sin theta) = L |psi'/phi'|, not
      L phi' sin theta/(phi' sin theta) = L. The printed conclusion sin theta'/sin theta'' = psi'/phi' on the next line
      does not follow from the printed ratio (which would give 1) but from the corrected one.
  - id: ratio-corrected
    kind: identity
    text: "(corrected) omega L sin theta'/(omega sin theta'') = L psi' sin theta/(phi' sin theta), so sin theta'/sin theta'' = psi'/phi'"
    corrects: ratio-printed
    note: "In magnitude: the squares of the two sides, (|omega x L|/L)^2 = (psi'/phi')^2 |omega x e3|^2."
    given:
      D: "Matrix([[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]])"
      C: "Matrix([[1, 0, 0], [0, cos(theta), sin(theta)], [0, -sin(theta), cos(theta)]])"
      B: "Matrix([[cos(psi), sin(psi), 0], [-sin(psi), cos(psi), 0], [0, 0, 1]])"
      A: "B*C*D"
      vs: "transpose(Dt(A))*A*Matrix([[0], [0], [1]])"
      vb: "A*transpose(Dt(A))*Matrix([[0], [0], [1]])"
    lhs: "transpose(vs)*vs"
    rhs: "(psi_dot/phi_dot)**2*transpose(vb)*vb"
    where: ["phi_dot != 0"]
  - id: psi-dot-omega
    kind: identity
    text: "Because psi' = Omega, sin theta' = (Omega/phi') sin theta''"
    note: >-
      OCR "sin θ′ =Ωφ sin θ′′" read as (Omega/phi') sin theta''. Checked from omega3 = phi' cos theta + psi' with
      phi' = I3 omega3/(I1 cos theta) (phi-dot-chain) and Omega = (I3 - I1)/I1 omega3.
    given:
      Omega: "(I3 - I1)/I1*w3"
      phid: "I3*w3/(I1*cos(theta))"
    lhs: "w3 - phid*cos(theta)"
    rhs: "Omega"
    expect: false
    consequence: rounding
    erratum: >-
      Sign: psi' = omega3 - phi' cos theta = omega3 - I3 omega3/I1 = -(I3 - I1)/I1 omega3 = -Omega (5.26 of the same
      manual finds psi' = -Omega). Since the sines are nonnegative, the relation reads sin theta' = |Omega/phi'| sin theta'',
      which is the printed one for the Earth (I3 > I1, theta small: Omega/phi' > 0).
  - id: psi-dot-omega-corrected
    kind: identity
    text: "(corrected) psi' = -Omega, so sin theta'/sin theta'' = |psi'/phi'| = |Omega/phi'|"
    corrects: psi-dot-omega
    given:
      Omega: "(I3 - I1)/I1*w3"
      phid: "I3*w3/(I1*cos(theta))"
    lhs: "w3 - phid*cos(theta)"
    rhs: "-Omega"
  - id: sin-theta-prime-earth
    kind: identity
    text: "Using sin theta' = (Omega/phi') sin theta'', phi' = I3 omega3/(I1 cos theta), Omega = (I3 - I1)/I1 omega3, we have sin theta' = (I3 - I1)/I1 omega3 (I1 cos theta/(I3 omega3)) sin theta''"
    note: >-
      sin theta'' is named S2. The printed Omega = (I3 - I1)/I1 omega3 is the flattened fraction (I3 - I1)/I1 times
      omega3. Checked from the motion rather than by putting the printed Omega and phi' into Omega/phi': Omega = -psi'
      (psi-dot-omega-corrected), with psi' = omega3 - phi' cos theta and phi' = L/I1, L = I3 omega3/cos theta (L3 = L cos
      theta, phi-dot-chain).
    where: ["w3 != 0"]
    given:
      Lm: "I3*w3/cos(theta)"
      phid: "Lm/I1"
      psid: "w3 - phid*cos(theta)"
    lhs: "-psid/phid*S2"
    rhs: "(I3 - I1)/I1*w3*(I1*cos(theta)/(I3*w3))*S2"
  - id: small-angle-step
    kind: approximation
    text: >-
      the following approximations may be made, sin theta' ~ theta', cos theta ~ 1, sin theta'' ~ theta'', and
      I1/I3 ~ 1 ... we have sin theta' = (I3 - I1)/I1 omega3 (I1 cos theta/(I3 omega3)) sin theta''. Applying the
      approximations theta' = (I3 - I1)/I1 theta''
    note: >-
      The four approximations treat theta, theta'' and (I3 - I1)/I1 (the Earth's 0.00327) as small together: they
      are written ep times fixed numbers, theta = ep v, theta'' = ep u, I3 = I1 (1 + ep c), and theta' is the angle
      whose sine the printed relation (sin-theta-prime-earth) gives. Both sides are of order ep^2; their difference
      is -c^2 u ep^3 + O(ep^4), so the printed theta' is right to leading order, with a relative error of order ep
      (the next order, I1/I3 = 1 - ep c, is what I1/I3 ~ 1 drops). w3 != 0, as in sin-theta-prime-earth.
    where: ["w3 != 0"]
    given:
      I3: "I1*(1 + ep*c)"
      theta: "ep*v"
      th2: "ep*u"
    lhs: "asin((I3 - I1)/I1*w3*(I1*cos(theta)/(I3*w3))*sin(th2))"
    rhs: "(I3 - I1)/I1*th2"
    small: ep
    order: 2
    survivors: >-
      swap-symbol I1 -> I3 @ lhs (I3 cos theta/(I3 omega3) for I1 cos theta/(I3 omega3)): weak by what the text
      asserts. The swap multiplies the argument of asin by I3/I1 = 1 + ep c, a relative change of order ep, so the
      mutant differs from the claim first at ep^3, past the leading order ep^2 that the text's theta' = (I3 - I1)/I1
      theta'' states. It is the text's own approximation I1/I3 ~ 1: a leading-order relation cannot tell I1 from I3
      in a ratio it sets to 1. The exact relation, with I1 and I3 apart, is checked in sin-theta-prime-earth.
  - id: separation-formula
    kind: approximation
    text: "theta' = d/R = (I3 - I1)/I1 s/R, where R is the radius of the Earth and s the average distance of separation; d = (I3 - I1)/I1 s"
    note: >-
      Checked from the exact relation of sin-theta-prime-earth rather than from its approximated form: d = R theta'
      and s = R theta'' (arcs on the Earth), theta' = asin((I3 - I1)/I1 omega3 (I1 cos theta/(I3 omega3)) sin theta''),
      with the small quantities of small-angle-step (theta = ep v, theta'' = s/R = ep u, I3 = I1 (1 + ep c)); d
      approximates (I3 - I1)/I1 s to leading order, ep^2.
    where: ["w3 != 0"]
    given:
      I3: "I1*(1 + ep*c)"
      theta: "ep*v"
      s: "R*ep*u"
    lhs: "R*asin((I3 - I1)/I1*w3*(I1*cos(theta)/(I3*w3))*sin(s/R))"
    rhs: "(I3 - I1)/I1*s"
    small: ep
    order: 2
  - id: separation-value
    kind: value
    text: "d = (I3 - I1)/I1 s = (.00327)(5) = 1.6 cm"
    note: >-
      (I3 - I1)/I1 = 0.00327 (the data of Goldstein's Section 5.6) and s = 5 m (half the 10 m amplitude, as the text
      assumes); the value 0.01635 m is in cm, 1.6 to the printed digit. That it is more than the 1.5 cm the text sets
      out to show is separation-bound.
    given: {k: "0.00327", sm: "5"}
    expr: "k*sm*100"
    value: 1.6
    survivors: >-
      coefficient 100 -> 99 @ expr (the m -> cm factor): weak by what the text asserts. The text prints d = 1.6 cm, two
      figures, held to +-0.05 cm; the slip gives 1.619 cm instead of 1.635 cm, a 1% change, which rounds to the same 1.6.
      No transcription of a two-figure result can see a 1% slip of a factor.
  - id: separation-bound
    kind: value
    text: >-
      To show that the Earth's rotation axis and axis of angular momentum are never more than 1.5cm apart on the Earth's
      surface ... d = (I3 - I1)/I1 s = (.00327)(5) = 1.6 cm
    note: >-
      The bound d <= 1.5 cm, checked as max(d, 1.5 cm) = 1.5 cm, with max(x, y) written (x + y + |x - y|)/2 and d in cm
      from the text's own data (as in separation-value). 1.5 is held to its printed digit: the bound passes for
      d <= 1.55 cm.
    given: {k: "0.00327", sm: "5"}
    expr: "(k*sm*100 + 1.5 + Abs(k*sm*100 - 1.5))/2"
    value: 1.5
    expect: false
    consequence: result
    erratum: >-
      The solution sets out to show that the axes are never more than 1.5 cm apart (the problem's claim), and its own
      numbers give d = 0.00327 x 5 m = 1.635 cm, which it prints as 1.6 cm: more than 1.5 cm, so the conclusion it
      announces does not follow from its result. With (I3 - I1)/I1 = 0.00327, d <= 1.5 cm needs s <= 4.6 m, not the
      assumed 5 m (half the 10 m amplitude); the text does not remark on the discrepancy.
  - id: separation-bound-corrected
    kind: value
    text: "(corrected) with the text's data the axes are never more than 1.6 cm apart: d = 1.635 cm"
    corrects: separation-bound
    note: "max(d, 1.6 cm) = 1.6 cm to the printed digit (d <= 1.65 cm), as in separation-bound."
    given: {k: "0.00327", sm: "5"}
    expr: "(k*sm*100 + 1.6 + Abs(k*sm*100 - 1.6))/2"
    value: 1.6
    survivors: >-
      coefficient 5 -> 4 @ given.sm (s = 4 m, d = 1.308 cm): weak by what the claim asserts. It is a bound, "never more
      than 1.6 cm apart", checked as max(d, 1.6) = 1.6, and a smaller s gives a smaller d, which still satisfies it; a
      bound cannot catch a slip that makes the bounded quantity smaller. The value of d itself is separation-value,
      where s = 4 m gives 1.308 cm and is refuted.
  - id: kinetic-energy-constant
    kind: identity
    text: "Force free motion means the angular momentum vector L is constant in time and stationary, as well as the rotational kinetic energy ... T = (1/2) omega . L is constant"
    note: >-
      Checked: T = (1/2) omega . L with L = (I1 omega1, I2 omega2, I3 omega3) is sum_i I_i omega_i^2/2, and its rate
      sum_i I_i omega_i omega_i' vanishes when the omega_i' are those of Euler's equations with N = 0
      (omega_i' = omega_j omega_k (I_j - I_k)/I_i), for any I1, I2, I3.
    given:
      wv: "[w1, w2, w3]"
      Lv: "[I1*w1, I2*w2, I3*w3]"
    lhs: ["dot(wv, Lv)/2", "I1*w1*(w2*w3*(I2 - I3)/I1) + I2*w2*(w3*w1*(I3 - I1)/I2) + I3*w3*(w1*w2*(I1 - I2)/I3)"]
    rhs: ["(I1*w1**2 + I2*w2**2 + I3*w3**2)/2", 0]
  - id: plane-condition
    kind: derivation
    text: "L . (omega x e3) = 0 because omega x e3 = omega2 e1 - omega1 e2; L . (omega x e3) = I1 omega1 omega2 - I2 omega1 omega2 = 0, because I1 = I2"
    note: "I2 kept general here; the vanishing for I1 = I2 is plane-condition-symmetric."
    steps:
      - "dot([I1*w1, I2*w2, I3*w3], cross([w1, w2, w3], [0, 0, 1]))"
      - "dot([I1*w1, I2*w2, I3*w3], [w2, -w1, 0])"
      - "I1*w1*w2 - I2*w1*w2"
  - id: plane-condition-symmetric
    kind: identity
    text: "L . (omega x e3) = I1 omega1 omega2 - I2 omega1 omega2 = 0 because I1 = I2"
    given: {I2: I1}
    lhs: "dot([I1*w1, I2*w2, I3*w3], cross([w1, w2, w3], [0, 0, 1]))"
    rhs: 0
unchecked:
  - text: "Show that the angular momentum of the torque-free symmetrical top rotates in the body coordinates about the symmetry axis with an angular frequency omega (problem statement)"
    reason: "problem statement; the solution shows the precession of omega about the body x3 axis with frequency Omega (checked above)"
  - text: "Marion shows ... more explicitly than Goldstein"
    reason: "a reference, prose"
  - text: "We may look at the two cone figure angular momentum components, where L is directed along the vertical space axis and theta is the angle between the space and body vertical axis"
    reason: "the geometry of a figure; the components it gives are checked in two-cone-components and phi-dot-first-principles"
  - text: "Earth is considered an oblate spheroid, I3 > I1 and the data says there is 10m for amplitude of separation of pole from rotation axis; s is half the amplitude, 5m"
    reason: "data and a modelling assumption; the numbers are used in separation-value"
  - text: "So because T = (1/2) omega . L is constant, omega precesses around with a constant angle. This tracing is called the space cone ... the body cone. So we have two cones, hugging each other with omega in the direction of the line of contact."
    reason: "geometric description in prose; the coplanarity it rests on is checked in plane-condition-symmetric"
  - text: "Show that the same description follows immediately from the Poinsot construction in terms of the inertia ellipsoid"
    reason: "problem statement; the text does not treat the Poinsot construction"
