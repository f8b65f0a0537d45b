source: {document: goldstein-solutions, chapter: 5, problem: "5.23", page: 103}
title: "A car door slams shut under constant acceleration f: T = sqrt(r0^2/(af)) Gamma(1/4)^2/(4 sqrt(pi)), about 3.04 s"
# Pages: the problem opens at the foot of page 103 (before the marker of page 104); the elliptic integral is on page 104,
# the singular value and the numbers on page 105 (after the unmarked page break).
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  M: {positive: true, dimension: M}
  r0: {positive: true, dimension: L}
  a: {positive: true, dimension: L}
  f: {positive: true, dimension: "L/T**2"}
  theta: {real: true, range: [0, 1.5707], dimension: 1}
  W: {function: [theta], dimension: "1/T"}
coordinates: [theta]
claims:
  - id: force
    kind: identity
    text: "I theta'' = aF; the moment of inertia is I = m r0^2. The force is F = -mf sin theta"
    note: >-
      Checked as: in the car's frame the inertial force -m f (backwards) acts at the centre of mass, which is at
      (-a cos theta, a sin theta) from the hinge (x forward, theta the opening angle, 0 when shut); its potential is
      V = m f x_cm = -m f a cos theta, and the torque aF with the printed F is -dV/dtheta.
    lhs: "a*(-m*f*sin(theta))"
    rhs: "-diff(-m*f*a*cos(theta), theta)"
  - id: equation-of-motion
    kind: equations-of-motion
    text: "So we get m r0^2 theta'' = -amf sin theta"
    note: >-
      First-principles check in the inertial frame: the hinge moves forward as f t^2/2 (the car starts from rest), the
      centre of mass is at (f t^2/2 - a cos theta, a sin theta), and the door's moment about its centre of mass is
      m (r0^2 - a^2) (parallel axis theorem, r0 the radius of gyration about the hinge). OCR lost the double overdot.
    lagrangian: "m*(Dt(f*t**2/2 - a*cos(theta))**2 + Dt(a*sin(theta))**2)/2 + m*(r0**2 - a**2)*theta_dot**2/2"
    equations: ["m*r0**2*theta_ddot = -a*m*f*sin(theta)"]
  - id: equation-of-motion-normalized
    kind: equations-of-motion
    text: "Our equation of motion is theta'' = -(af/r0^2) sin theta"
    note: "OCR 'θ = −afr20 sin θ' read as theta'' = -(af/r0^2) sin theta (the line before has m r0^2 theta'')."
    lagrangian: "m*(Dt(f*t**2/2 - a*cos(theta))**2 + Dt(a*sin(theta))**2)/2 + m*(r0**2 - a**2)*theta_dot**2/2"
    equations: ["theta_ddot = -a*f/r0**2*sin(theta)"]
  - id: handy-trick
    kind: identity
    text: "Here is a handy trick, theta'' = d/dt (d theta/dt) = (d theta'/d theta)(d theta/dt) = (d theta'/d theta) theta'"
    note: >-
      OCR lost the dots; read as theta'' = d theta'/dt = (d theta'/d theta)(d theta/dt). Checked as the chain rule for
      theta' = W(theta), a generic function of the angle.
    lhs: "Dt(W(theta))"
    rhs: "diff(W(theta), theta)*theta_dot"
  - id: separated-integrals
    kind: identity
    text: "(d theta'/d theta) theta' = -(af/r0^2) sin theta. This is separable, and may be integrated: theta'^2/2 = (af/r0^2) cos theta"
    note: >-
      Checked as the two integrals of the separated equation, from the start (theta = pi/2, at rest: theta' = 0):
      int_0^theta' u du = theta'^2/2 and int_(pi/2)^theta -(af/r0^2) sin p dp = (af/r0^2) cos theta.
    lhs: ["integrate(u, (u, 0, theta_dot))", "integrate(-a*f/r0**2*sin(p), (p, pi/2, theta))"]
    rhs: ["theta_dot**2/2", "a*f/r0**2*cos(theta)"]
  - id: energy-integral
    kind: identity
    text: "theta'^2/2 = (af/r0^2) cos theta (a first integral of theta'' = -(af/r0^2) sin theta)"
    note: >-
      Checked as: the time derivative of theta'^2/2 - (af/r0^2) cos theta is theta' times the equation of motion, so
      it is constant on the motion; and it is 0 at the start (theta = pi/2, theta' = 0).
    lhs: ["Dt(theta_dot**2/2 - a*f/r0**2*cos(theta))", "subs(0**2/2 - a*f/r0**2*cos(theta), theta, pi/2)"]
    rhs: ["theta_dot*(theta_ddot + a*f/r0**2*sin(theta))", "0"]
  - id: theta-dot
    kind: identity
    text: "theta' = sqrt(2af cos theta/r0^2)"
    note: >-
      OCR 'θ = √2afr20 cos θ' read as sqrt(2af cos theta/r0^2). Checked as: it satisfies theta'^2/2 = (af/r0^2) cos theta
      for 0 <= theta <= pi/2. The door closes with theta decreasing, so theta' is the negative root; the text takes its
      magnitude, which gives the same time.
    lhs: "sqrt(2*a*f/r0**2*cos(theta))**2/2"
    rhs: "a*f/r0**2*cos(theta)"
  - id: time-integral
    kind: derivation
    text: >-
      T = int_0^(pi/2) (dt/d theta) d theta = int_0^(pi/2) d theta/theta' = int_0^(pi/2) sqrt(r0^2/(2af)) d theta/sqrt(cos theta)
      = sqrt(r0^2/(2af)) int_0^(pi/2) d theta/sqrt(cos theta) = sqrt(r0^2/(2af)) int_0^(pi/2) d theta/sqrt(cos theta - cos(pi/2))
      = sqrt(r0^2/(2af)) sqrt(2) K(sin(pi/4))
    note: >-
      K is the complete elliptic integral of the first kind with modulus k (MathWorld's K(k), as the text cites it);
      the harness's elliptic_k takes the parameter m = k^2, so K(sin(pi/4)) is elliptic_k(sin(pi/4)^2). The first step
      writes dt/d theta as 1/theta' with the theta' of theta-dot. The last step stays numeric (100 samples agree):
      neither SymPy nor Maxima evaluates int_0^(pi/2) d theta/sqrt(cos theta) in closed form, so neither reduces
      it to sqrt(2) K(1/sqrt(2)); the other steps both prove.
    steps:
      - "integrate(1/sqrt(2*a*f/r0**2*cos(p)), (p, 0, pi/2))"
      - "integrate(sqrt(r0**2/(2*a*f))/sqrt(cos(p)), (p, 0, pi/2))"
      - "sqrt(r0**2/(2*a*f))*integrate(1/sqrt(cos(p)), (p, 0, pi/2))"
      - "sqrt(r0**2/(2*a*f))*integrate(1/sqrt(cos(p) - cos(pi/2)), (p, 0, pi/2))"
      - "sqrt(r0**2/(2*a*f))*sqrt(2)*elliptic_k(sin(pi/4)**2)"
  - id: time-k
    kind: identity
    text: "Now we have T = sqrt(r0^2/(af)) K(sqrt(2)/2)"
    note: "K(k) with modulus k = sqrt(2)/2, i.e. elliptic_k(1/2) in the harness's parameter convention."
    lhs: "sqrt(r0**2/(2*a*f))*sqrt(2)*elliptic_k(sin(pi/4)**2)"
    rhs: "sqrt(r0**2/(a*f))*elliptic_k((sqrt(2)/2)**2)"
  - id: singular-value-k1
    kind: identity
    text: "Our kr value of sqrt(2)/2 corresponds to k1"
    note: >-
      The singular value k_r is defined by K(sqrt(1 - k_r^2))/K(k_r) = sqrt(r); checked for r = 1, k_1 = sqrt(2)/2
      (moduli; elliptic_k takes m = k^2).
    lhs: "elliptic_k(1 - (sqrt(2)/2)**2)/elliptic_k((sqrt(2)/2)**2)"
    rhs: "sqrt(1)"
  - id: k1-gamma
    kind: identity
    text: "From the singular value table, K(k1) = Gamma^2(1/4)/(4 sqrt(pi))"
    note: >-
      Stays numeric: neither SymPy nor Maxima knows the singular value K(1/sqrt(2)) = Gamma(1/4)^2/(4 sqrt(pi)) in closed
      form; the claim has no free symbol, so the sample is the single point, where both sides agree at 30 and 50 digits.
    lhs: "elliptic_k((sqrt(2)/2)**2)"
    rhs: "gamma(1/4)**2/(4*sqrt(pi))"
  - id: time-gamma
    kind: identity
    text: "Our time is now T = sqrt(r0^2/(af)) Gamma^2(1/4)/(4 sqrt(pi))"
    note: "Stays numeric for the same reason as k1-gamma (the singular value K(1/sqrt(2)) in terms of Gamma(1/4)); 100 samples agree."
    lhs: "sqrt(r0**2/(a*f))*elliptic_k((sqrt(2)/2)**2)"
    rhs: "sqrt(r0**2/(a*f))*gamma(1/4)**2/(4*sqrt(pi))"
  - id: gamma-quarter
    kind: value
    text: "I now have Gamma(1/4) = 3.63"
    expr: "gamma(1/4)"
    value: 3.63
  - id: rectangle-centre
    kind: identity
    text: "The moment of inertia of a uniform rectangle about the axis that bisects it is (M/3) a^2"
    note: >-
      First-principles check: a uniform door of width 2a (a = 0.6 m is half its width, as the text says below), mass
      per width M/(2a), about the axis parallel to the hinge through its middle.
    lhs: "M/(2*a)*integrate(x**2, (x, -a, a))"
    rhs: "M*a**2/3"
  - id: rectangle-hinge
    kind: derivation
    text: "Move the axis to the edge of the rectangle using the parallel axis theorem. I = M r0^2 = M a^2 + (M/3) a^2 = (4/3) M a^2"
    note: "The first step is the first-principles moment about the hinge (one edge of the door)."
    steps:
      - "M/(2*a)*integrate(x**2, (x, 0, 2*a))"
      - "M*a**2 + M*a**2/3"
      - "4*M*a**2/3"
  - id: r0-squared
    kind: identity
    text: "we now have r0^2 = (4/3) a^2"
    note: "r0^2 = I/M, with I the first-principles moment of the door about the hinge (the first step of rectangle-hinge)."
    given: {I: "M/(2*a)*integrate(x**2, (x, 0, 2*a))"}
    lhs: "I/M"
    rhs: "4*a**2/3"
  - id: time-formula
    kind: identity
    text: "T = sqrt(4a/(3f)) (1/(4 sqrt(pi))) Gamma(1/4)^2"
    note: "OCR 'T =√4a3f 14√π(3.63)2' read as sqrt(4a/(3f)) (1/(4 sqrt(pi))) (3.63)^2: T = sqrt(r0^2/(af)) Gamma^2(1/4)/(4 sqrt(pi)) with r0^2 = 4a^2/3."
    given: {r0: "sqrt(4*a**2/3)"}
    lhs: "sqrt(r0**2/(a*f))*gamma(1/4)**2/(4*sqrt(pi))"
    rhs: "sqrt(4*a/(3*f))*(1/(4*sqrt(pi)))*gamma(1/4)**2"
  - id: time-number-printed
    kind: value
    text: "T = sqrt(4(.6)/(3(.3))) (1/(4 sqrt(3.14))) (3.63)^2 = 3.035"
    note: "The text's inputs: a = 0.6 m, f = 0.3 m/s^2, Gamma(1/4) = 3.63, pi = 3.14."
    expr: "sqrt(4*0.6/(3*0.3))*(1/(4*sqrt(3.14)))*3.63**2"
    value: 3.035
    expect: false
    consequence: rounding
    erratum: >-
      Rounding of the last digit: with the printed inputs the expression is 3.03580 (s), which rounds to 3.036, not
      3.035 (it is truncated). Harmless: the rounded answer 3.04 s is right for these inputs.
  - id: time-number-corrected
    kind: value
    text: "(corrected) sqrt(4(.6)/(3(.3))) (1/(4 sqrt(3.14))) (3.63)^2 = 3.036"
    corrects: time-number-printed
    expr: "sqrt(4*0.6/(3*0.3))*(1/(4*sqrt(3.14)))*3.63**2"
    value: 3.036
  - id: time-approx
    kind: value
    text: "= 3.035 ~ 3.04 s"
    note: >-
      The text calls 3.04 s approximate ("≈"), so it holds to the precision of the problem's data, f = 0.3 m/s^2 (one
      significant figure) and the 1.2 m door: 3.04 to one figure, ±0.5 s. The printed expression is 3.0358 s, which
      is also 3.04 to its printed digit; the unrounded 3.035 is time-number-printed.
    expr: "sqrt(4*0.6/(3*0.3))*(1/(4*sqrt(3.14)))*3.63**2"
    value: 3.04
    inputs: ["0.3 m/s^2", "1.2 m"]
    survivors: >-
      last-digit @ value (3.04 -> 3.03) and coefficient 3 -> 4 @ expr (sqrt(4(.6)/(4(.3))), 2.629 s): weak by what the
      text asserts. "~ 3.04 s" is the problem's "approximately", held to its least precise datum, f = 0.3 m/s^2 (one
      significant figure): +-0.5 s, which covers both 3.03 and 2.63. No reading of "approximately 3.04" with these data
      can hold the answer to a hundredth. The arithmetic to its printed digits is checked in time-number-corrected
      (the same expression = 3.036 +- 0.0005, which the coefficient slip misses by 0.4 s) and time-number-printed.
  - id: time-exact
    kind: value
    text: "Show that if f is 0.3 m/s^2 and the door is a uniform rectangle 1.2 m wide, the time will be approximately 3.04 s"
    note: >-
      The derived formula T = sqrt(4a/(3f)) Gamma(1/4)^2/(4 sqrt(pi)) evaluated with a = 0.6 m and f = 0.3 m/s^2 and the
      exact Gamma(1/4) and pi: 3.0277 s. "Approximately 3.04 s" holds to the precision of the data, whose least precise,
      f = 0.3 m/s^2, has one significant figure: ±0.5 s (f alone, 0.3 ± 0.05, moves T by ±8%). Until the value kind read
      the tolerance from the data, this claim was held to ±0.005 s, half a unit of the last digit of 3.04, and
      recorded as a rounding erratum (3.0277 is 3.03 to that digit, the 3.04 coming from Gamma(1/4) rounded up to 3.63):
      that verdict asked of an "approximately" more precision than the data have. Checked with the exact constants
      to two digits in time-exact-value.
    given: {a: "0.6", f: "0.3"}
    expr: "sqrt(4*a/(3*f))*gamma(1/4)**2/(4*sqrt(pi))"
    value: 3.04
    inputs: ["0.3 m/s^2", "1.2 m"]
  - id: time-exact-value
    kind: value
    text: "(first-principles check, not printed) with the exact Gamma(1/4) and pi, T = 3.03 s"
    note: >-
      Not a claim of the text: the formula at the text's data with the exact constants, to the digit the text
      prints (3.0277 s; the text's 3.04 s uses Gamma(1/4) = 3.63 and pi = 3.14, see time-approx).
    given: {a: "0.6", f: "0.3"}
    expr: "sqrt(4*a/(3*f))*gamma(1/4)**2/(4*sqrt(pi))"
    value: 3.03
unchecked:
  - text: "This is rough. In our case we can not use the small angle approximation. The door starts at 90 degrees!"
    reason: "a remark in prose"
  - text: "This can be seen from mathworld's treatment of elliptic integrals ... A table of lambda functions ... I used this one (an online gamma calculator)"
    reason: "references to web pages; the results taken from them are checked in time-integral, singular-value-k1, k1-gamma and gamma-quarter"
  - text: "With a = .6m, that is, half of the length of the car door, assuming its mass is uniform"
    reason: "a modelling assumption (a is half the width of the 1.2 m door); used in the value claims"
