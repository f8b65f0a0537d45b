source: {document: goldstein-solutions, chapter: 3, problem: "3.20", page: 79}
title: "Planet in a dust cloud, extra force -mCr: circular period, radial oscillations and precession omega_prec = 3C/(2 omega_0)"
# The OCR heads the problem "20."; it opens on page 79. l = sqrt(m r0 k + m^2 C r0^4) is on page 79, T, omega_orb, T0 and
# beta^2 on page 80, T_osc and omega_prec on page 81, f_prec and the second method on page 82.
# From the line omega_orb = sqrt(k/(m r^3) + C) on, the text writes r for the radius r0 of the circular orbit.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: "M*L**3/T**2"}
  C: {positive: true, dimension: "1/T**2"}
  l: {positive: true, dimension: "M*L**2/T"}
  r: {positive: true, dimension: L}
  r0: {positive: true, dimension: L}
  theta: {real: true, dimension: 1}
coordinates: [theta]
claims:
  - id: period-angular-momentum
    kind: identity
    text: "T = 2 pi/theta'; for a circular orbit theta' = l/(m r^2); thus T = 2 pi m r^2/l"
    note: >-
      First-principles check: l is the angular momentum m (x y' - y x') of the planet on the circle
      (r cos theta, r sin theta); with it, the printed T is 2 pi/theta'.
    given: {l: "m*(r*cos(theta)*Dt(r*sin(theta)) - r*sin(theta)*Dt(r*cos(theta)))"}
    lhs: "2*pi/theta_dot"
    rhs: "2*pi*m*r**2/l"
  - id: circular-condition
    kind: identity
    text: "Goldstein: k/r0^2 = l^2/(m r0^3); in our case, with the added force due to the dust, m C r0 + k/r0^2 = l^2/(m r0^3)"
    note: >-
      First-principles check: the force -k/r^2 - m C r comes from V = -k/r + m C r^2/2; a circular orbit of radius r0
      sits where the effective potential V + l^2/(2 m r^2) is stationary. Its derivative at r0 equals
      m C r0 + k/r0^2 - l^2/(m r0^3), which vanishes exactly when the printed condition holds.
    lhs: "subs(diff(-k/r + m*C*r**2/2 + l**2/(2*m*r**2), r), r, r0)"
    rhs: "m*C*r0 + k/r0**2 - l**2/(m*r0**3)"
  - id: angular-momentum
    kind: identity
    text: "Solving for l yields l = sqrt(m r0 k + m^2 C r0^4)"
    note: "Checked by putting the printed l back into m C r0 + k/r0^2 = l^2/(m r0^3)."
    given: {l: "sqrt(m*r0*k + m**2*C*r0**4)"}
    lhs: "m*C*r0 + k/r0**2"
    rhs: "l**2/(m*r0**3)"
  - id: period
    kind: derivation
    text: "Plugging this in to our period, T = 2 pi m r^2/sqrt(m r0 k + m^2 C r0^4) -> T = 2 pi/sqrt(k/(m r0^3) + C)"
    note: "The r of T = 2 pi m r^2/l is the orbit's radius r0 (given r = r0)."
    given: {r: "r0"}
    steps:
      - "2*pi*m*r**2/sqrt(m*r0*k + m**2*C*r0**4)"
      - "2*pi/sqrt(k/(m*r0**3) + C)"
  - id: orbital-angular-velocity
    kind: identity
    text: "Here the orbital angular velocity is omega_orb = sqrt(k/(m r^3) + C)"
    note: >-
      omega_orb = 2 pi/T = theta', with r the radius r0 of the orbit. Checked from the angular momentum rather than
      from the printed T: theta' = l/(m r0^2) with l = sqrt(m r0 k + m^2 C r0^4) (angular-momentum).
    given: {r: "r0", l: "sqrt(m*r0*k + m**2*C*r0**4)"}
    lhs: "l/(m*r0**2)"
    rhs: "sqrt(k/(m*r**3) + C)"
  - id: free-orbit
    kind: identity
    text: >-
      if the dust was not there, we would have C = 0 and our period would be T0 = 2 pi/sqrt(k/(m r0^2)) -> omega0 = sqrt(k/(m r0^2)),
      which agrees with l = m r0^2 omega0 and l = sqrt(m r k)
    note: >-
      OCR: "T0 = 2pi / sqrt(kmr2 0)" and "omega0 = sqrt(k / mr2 0)", read as r0^2 (the OCR keeps exponents as digits: r0^3 is
      "r30" two lines above). Checked as: T and omega_orb at C = 0, and m r0^2 omega0 against l = sqrt(m r0 k + m^2 C r0^4)
      at C = 0, i.e. l = sqrt(m r k).
    lhs: ["2*pi/sqrt(k/(m*r0**3) + 0)", "sqrt(k/(m*r0**3) + 0)", "sqrt(m*r0*k + m**2*0*r0**4)"]
    rhs: ["2*pi/sqrt(k/(m*r0**2))", "sqrt(k/(m*r0**2))", "m*r0**2*sqrt(k/(m*r0**2))"]
    expect: false
    consequence: step
    erratum: >-
      The power of r0 is 3, not 2: with C = 0, T0 = 2 pi/sqrt(k/(m r0^3)) and omega0 = sqrt(k/(m r0^3)) (the text itself
      ends with omega0 = sqrt(k/(m r^3))). With the printed omega0, m r0^2 omega0 = r0 sqrt(mk), which does not agree
      with l = sqrt(m r0 k); with r0^3 it does.
  - id: free-orbit-corrected
    kind: identity
    text: "(corrected) T0 = 2 pi/sqrt(k/(m r0^3)), omega0 = sqrt(k/(m r0^3)), and l = m r0^2 omega0 = sqrt(m r0 k)"
    corrects: free-orbit
    lhs: ["2*pi/sqrt(k/(m*r0**3) + 0)", "sqrt(k/(m*r0**3) + 0)", "sqrt(m*r0*k + m**2*0*r0**4)"]
    rhs: ["2*pi/sqrt(k/(m*r0**3))", "sqrt(k/(m*r0**3))", "m*r0**2*sqrt(k/(m*r0**3))"]
  - id: force-derivative
    kind: identity
    text: "Solve this with f = m C r + k/r^2: df/dr = -2k/r^3 + m C"
    note: "f is the magnitude of the attractive force (the sign convention of Goldstein's 3.46)."
    lhs: "diff(m*C*r + k/r**2, r)"
    rhs: "-2*k/r**3 + m*C"
  - id: beta-squared
    kind: derivation
    text: >-
      beta^2 = 3 + (r/f) df/dr |_{r=r0}; beta^2 = 3 + r(-2k/r^3 + mC)/(k/r^2 + mCr); beta^2 = (k/r^2 + 4mCr)/(k/r^2 + mCr)
      -> beta^2 = (k/(m r^3) + 4C)/(k/(m r^3) + C)
    note: >-
      OCR flattened the fractions: "beta2 = kr2 + 4mCrkr2 + mCr" is read as (k/r^2 + 4mCr)/(k/r^2 + mCr), the only reading
      that follows from the line before and leads to the line after; "k mr3 + 4C k mr3 + C" as (k/(mr^3) + 4C)/(k/(mr^3) + C).
    given: {f: "m*C*r + k/r**2"}
    steps:
      - "3 + r/f*diff(f, r)"
      - "3 + r*(-2*k/r**3 + m*C)/(k/r**2 + m*C*r)"
      - "(k/r**2 + 4*m*C*r)/(k/r**2 + m*C*r)"
      - "(k/(m*r**3) + 4*C)/(k/(m*r**3) + C)"
  - id: beta
    kind: identity
    text: "beta = sqrt(k/(m r^3) + 4C)/sqrt(k/(m r^3) + C)"
    note: "The positive root of beta^2."
    lhs: "sqrt((k/(m*r**3) + 4*C)/(k/(m*r**3) + C))"
    rhs: "sqrt(k/(m*r**3) + 4*C)/sqrt(k/(m*r**3) + C)"
  - id: oscillation-period
    kind: derivation
    text: "T_osc = T/beta; therefore, our period of radial oscillations is T_osc = 2 pi/sqrt(k/(m r^3) + 4C)"
    note: "T = 2 pi/sqrt(k/(m r0^3) + C) with r for r0."
    steps:
      - "(2*pi/sqrt(k/(m*r**3) + C))/(sqrt(k/(m*r**3) + 4*C)/sqrt(k/(m*r**3) + C))"
      - "2*pi/sqrt(k/(m*r**3) + 4*C)"
  - id: radial-angular-velocity
    kind: identity
    text: "Here omega_r = sqrt(k/(m r^3) + 4C)"
    note: "omega_r = 2 pi/T_osc."
    lhs: "2*pi/(2*pi/sqrt(k/(m*r**3) + 4*C))"
    rhs: "sqrt(k/(m*r**3) + 4*C)"
  - id: precession-difference
    kind: derivation
    text: >-
      omega_prec = omega_r - omega_orb = sqrt(k/(m r^3) + 4C) - sqrt(k/(m r^3) + C);
      fixing this up so as to use the binomial expansion, omega_prec = sqrt(k/(m r^3)) (sqrt(1 + 4Cmr^3/k) - sqrt(1 + Cmr^3/k))
    steps:
      - "sqrt(k/(m*r**3) + 4*C) - sqrt(k/(m*r**3) + C)"
      - "sqrt(k/(m*r**3))*(sqrt(1 + 4*C*m*r**3/k) - sqrt(1 + C*m*r**3/k))"
  - id: binomial-expansion
    kind: identity
    text: "Using the binomial expansion, omega_prec = sqrt(k/(m r^3)) [1 + 2Cmr^3/k - (1 + Cmr^3/(2k))]"
    note: >-
      An expansion to first order in C (the dust force is very small). Checked as: the exact bracket minus the printed one
      is o(C), limit of (difference)/C as C -> 0 is 0.
    lhs: "limit((sqrt(1 + 4*C*m*r**3/k) - sqrt(1 + C*m*r**3/k) - (1 + 2*C*m*r**3/k - (1 + C*m*r**3/(2*k))))/C, C, 0)"
    rhs: "0"
  - id: precession-algebra
    kind: derivation
    text: >-
      = sqrt(k/(m r^3)) [2Cmr^3/k - Cmr^3/(2k)]; omega_prec = sqrt(k/(m r^3)) (4Cmr^3 - Cmr^3)/(2k) = (3Cmr^3/(2k)) sqrt(k/(m r^3))
      = (3C/2) sqrt(m r^3/k)
    steps:
      - "sqrt(k/(m*r**3))*(1 + 2*C*m*r**3/k - (1 + C*m*r**3/(2*k)))"
      - "sqrt(k/(m*r**3))*(2*C*m*r**3/k - C*m*r**3/(2*k))"
      - "sqrt(k/(m*r**3))*(4*C*m*r**3 - C*m*r**3)/(2*k)"
      - "3*C*m*r**3/(2*k)*sqrt(k/(m*r**3))"
      - "3*C/2*sqrt(m*r**3/k)"
  - id: precession-leading-order
    kind: identity
    text: "omega_prec = omega_r - omega_orb = (3C/2) sqrt(m r^3/k) to first order in C"
    note: "First-principles check of the expansion: omega_prec/C of the exact difference tends to (3/2) sqrt(m r^3/k) as C -> 0."
    lhs: "limit((sqrt(k/(m*r**3) + 4*C) - sqrt(k/(m*r**3) + C))/C, C, 0)"
    rhs: "3/2*sqrt(m*r**3/k)"
  - id: radial-faster-than-orbital
    kind: identity
    text: "the radial oscillations take on a higher angular velocity than the orbital angular velocity: omega_r > omega_orb"
    note: >-
      Checked as omega_r^2 - omega_orb^2 = 3C, with omega_r = sqrt(k/(m r^3) + 4C) (radial-angular-velocity) and
      omega_orb = sqrt(k/(m r^3) + C) (orbital-angular-velocity): both are positive, so omega_r > omega_orb exactly when
      C > 0, as it is (declared positive).
    given: {wr: "sqrt(k/(m*r**3) + 4*C)", worb: "sqrt(k/(m*r**3) + C)"}
    lhs: "wr**2 - worb**2"
    rhs: "3*C"
  - id: precession-frequency
    kind: identity
    text: "Therefore, omega_prec = 3C/(2 omega0) -> f_prec = 3C/(4 pi omega0), where omega0 = sqrt(k/(m r^3))"
    note: "omega0 as the text defines it at the end of the solution; f_prec = omega_prec/(2 pi)."
    given: {w0: "sqrt(k/(m*r**3))"}
    lhs: ["3*C/2*sqrt(m*r**3/k)", "3*C/2*sqrt(m*r**3/k)/(2*pi)"]
    rhs: ["3*C/(2*w0)", "3*C/(4*pi*w0)"]
  - id: precession-period-printed
    kind: identity
    text: >-
      Another way: Delta theta = 2 pi - 2 pi/beta; T_prec = (2 pi/Delta theta) T_osc. With some mean algebra, the period of
      precession is T_prec = 4 pi/(1 - (k/(m r^3) + C)/(k/(m r^3) + 4C)) 1/sqrt(k/(m r^3) + 4C)
    note: >-
      The lhs is (2 pi/Delta theta) T_osc with beta and T_osc as above. OCR: "4c" in the last root read as 4C.
    given:
      beta: "sqrt(k/(m*r**3) + 4*C)/sqrt(k/(m*r**3) + C)"
      Tosc: "2*pi/sqrt(k/(m*r**3) + 4*C)"
    lhs: "2*pi/(2*pi - 2*pi/beta)*Tosc"
    rhs: "4*pi/(1 - (k/(m*r**3) + C)/(k/(m*r**3) + 4*C))*1/sqrt(k/(m*r**3) + 4*C)"
    expect: false
    consequence: step
    erratum: >-
      Not an equality: (2 pi/Delta theta) T_osc = 2 pi/((1 - 1/beta) omega_r) exactly, while the printed
      4 pi/((1 - 1/beta^2) omega_r) replaces 1 - 1/beta by (1 - 1/beta^2)/2, which holds only as beta -> 1 (C -> 0); the
      two differ by the factor 2 beta/(beta + 1). The leading order in C, T_prec = (4 pi/3C) omega0, is right (see
      precession-period-leading-order).
  - id: precession-period-corrected
    kind: derivation
    text: >-
      (corrected) T_prec = (2 pi/Delta theta) T_osc = 2 pi/((1 - 1/beta) omega_r)
      = 2 pi/(1 - sqrt((k/(m r^3) + C)/(k/(m r^3) + 4C))) 1/sqrt(k/(m r^3) + 4C), exactly
    corrects: precession-period-printed
    given:
      beta: "sqrt(k/(m*r**3) + 4*C)/sqrt(k/(m*r**3) + C)"
      Tosc: "2*pi/sqrt(k/(m*r**3) + 4*C)"
    steps:
      - "2*pi/(2*pi - 2*pi/beta)*Tosc"
      - "2*pi/((1 - 1/beta)*sqrt(k/(m*r**3) + 4*C))"
      - "2*pi/(1 - sqrt((k/(m*r**3) + C)/(k/(m*r**3) + 4*C)))*1/sqrt(k/(m*r**3) + 4*C)"
  - id: precession-period-simplified
    kind: derivation
    text: >-
      T_prec = 4 pi sqrt(k/(m r^3) + 4C)/(k/(m r^3) + 4C - (k/(m r^3) + C)) = (4 pi/3C) sqrt(k/(m r^3) + 4C)
    note: "The algebra from the printed T_prec on (exact)."
    steps:
      - "4*pi/(1 - (k/(m*r**3) + C)/(k/(m*r**3) + 4*C))*1/sqrt(k/(m*r**3) + 4*C)"
      - "4*pi*sqrt(k/(m*r**3) + 4*C)/(k/(m*r**3) + 4*C - (k/(m*r**3) + C))"
      - "4*pi/(3*C)*sqrt(k/(m*r**3) + 4*C)"
  - id: precession-period-leading-order
    kind: identity
    text: >-
      Because C is very small compared to k, the approximation holds, T_prec ~ (4 pi/3C) sqrt(k/(m r^3)); therefore
      T_prec = (4 pi/3C) omega0
    note: >-
      Checked against the exact (2 pi/Delta theta) T_osc: its ratio to (4 pi/3C) sqrt(k/(m r^3)) tends to 1 as C -> 0;
      and the printed (4 pi/3C) sqrt(k/(m r^3) + 4C) has the same limit. OCR: "Tprec = 4pi / 3C omega0" read as
      (4 pi/(3C)) omega0, with omega0 = sqrt(k/(m r^3)), as the line before says.
    given:
      beta: "sqrt(k/(m*r**3) + 4*C)/sqrt(k/(m*r**3) + C)"
      Tosc: "2*pi/sqrt(k/(m*r**3) + 4*C)"
      w0: "sqrt(k/(m*r**3))"
    lhs:
      - "limit(2*pi/(2*pi - 2*pi/beta)*Tosc/(4*pi/(3*C)*sqrt(k/(m*r**3))), C, 0)"
      - "limit(4*pi/(3*C)*sqrt(k/(m*r**3) + 4*C)/(4*pi/(3*C)*sqrt(k/(m*r**3))), C, 0)"
      - "4*pi/(3*C)*sqrt(k/(m*r**3))"
    rhs: ["1", "1", "4*pi/(3*C)*w0"]
    survivors: >-
      drop-term @ given.Tosc (2 pi/sqrt(k/(m r^3) + 4C) -> 2 pi/sqrt(k/(m r^3))): weak by the text. The text asserts
      only the leading order in C, T_prec ~ (4 pi/3C) sqrt(k/(m r^3)). Dropping 4C changes T_osc by a factor 1 + O(C),
      so the exact (2 pi/Delta theta) T_osc changes by the same relative O(C), and its ratio to (4 pi/3C) sqrt(k/(m
      r^3)) still tends to 1 as C -> 0: the 1/C comes from 1 - 1/beta ~ 3 C m r^3/(2k), in the unmutated beta. A limit
      of the ratio cannot see a correction below the order the "~" states, in any transcription. T_osc with its 4C is
      checked where it is derived, in oscillation-period and radial-angular-velocity.
  - id: precession-from-period
    kind: identity
    text: "f_prec = 3C/(4 pi omega0) -> omega_prec = 3C/(2 omega0), where omega0 = sqrt(k/(m r^3))"
    note: "f_prec = 1/T_prec and omega_prec = 2 pi/T_prec, with T_prec = (4 pi/3C) omega0."
    given: {w0: "sqrt(k/(m*r**3))", Tp: "4*pi/(3*C)*w0"}
    lhs: ["1/Tp", "2*pi/Tp"]
    rhs: ["3*C/(4*pi*w0)", "3*C/(2*w0)"]
unchecked:
  - text: "Equation (3.45) in Goldstein: for small deviations from circularity u = 1/r = u0 + a cos(beta theta); substitution into the force law gives (3.46), beta^2 = 3 + (r/f) df/dr at r0"
    reason: "textbook formulas quoted; (3.46) is applied in beta-squared"
  - text: "beta is the number of cycles of oscillation in one complete orbit; dividing our orbital period by beta gives the period of the oscillations, T_osc = T/beta"
    reason: "a definition argued in prose; it is applied in oscillation-period"
  - text: "The equation for an elliptical orbit is r = a(1 - e^2)/(1 + e cos(theta - theta0)); with e << 1 a precessing ellipse hugs closely the circle made by e = 0"
    reason: "qualitative argument about nearly circular orbits"
  - text: "To find the precession frequency, I'm going to subtract the orbital angular velocity from the radial angular velocity, omega_prec = omega_r - omega_orb"
    reason: "the definition of the precession rate used; its evaluation is checked in precession-difference and precession-leading-order"
  - text: "the orbit is very nearly circular but the radial extrema comes a tiny bit more than once per period. This means that the orbit precesses opposite the direction of the orbital motion."
    reason: "the physical interpretation of omega_r > omega_orb, in prose; the inequality itself is radial-faster-than-orbital"
