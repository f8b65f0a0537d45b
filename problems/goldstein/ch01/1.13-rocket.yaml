source: {document: goldstein-solutions, chapter: 1, problem: "1.13", page: 22}
title: Vertical rocket in a uniform field, and the fuel ratio needed to reach escape velocity
symbols:
  g: positive
  vp: positive
  v: real
  a: real
  mdot: real
  h: real
  m0: positive
  me: positive
  mf: positive
  x: positive
coordinates: [m]
claims:
  - id: eom-momentum-balance
    kind: identity
    text: "the equation of motion of a rocket projected vertically upward is m dv/dt = -v' dm/dt - m g"
    note: >-
      Page 22 estimated from the page breaks between the markers of pages 19 and 23. First-principles check:
      in a time h the rocket (mass m, velocity v) becomes mass m + mdot h with velocity v + a h, and the gas
      -mdot h leaves with velocity v - v'. With a taken from the printed equation, the rate of change of the
      momentum of the whole system must be the weight -m g.
    given: {a: "(-vp*mdot - m*g)/m"}
    lhs: "limit(((m + mdot*h)*(v + a*h) + (-mdot*h)*(v - vp) - m*v)/h, h, 0)"
    rhs: "-m*g"
  - id: thrust-term
    kind: identity
    text: "m a = d/dt[-m v'] - m g, i.e. m dv/dt = -v' dm/dt - m g"
    note: "v' is constant; m(t) is the rocket mass, so d/dt(-m v') = -v' dm/dt."
    lhs: "Dt(-m*vp) - m*g"
    rhs: "-vp*m_dot - m*g"
  - id: dv-dm
    kind: derivation
    text: "m (dv/dm)(dm/dt) = -v' dm/dt - m g; dv/dm dm/dt = -(v'/m) dm/dt - g; dv/dm = -v'/m + 60 g/m0, with dm/dt = -m0/60"
    note: "OCR lost the prime of v' in the middle line and the fraction bar of 60g/m0; read as -(v'/m) dm/dt and 60 g/m0."
    given: {mdt: "-m0/60"}
    steps:
      - "(-vp*mdt - m*g)/(m*mdt)"
      - "(-vp/m*mdt - g)/mdt"
      - "-vp/m + 60*g/m0"
  - id: integrated
    kind: derivation
    text: >-
      integral dv = -v' integral_{m0}^{me} dm/m + integral_{m0}^{me} 60 g/m0 dm, v = -v' ln(me/m0) + (60 g/m0)(me - m0)
      = -v' ln(me/(me + mf)) + 60 g (me - me - mf)/(me + mf) = v' ln((me + mf)/me) - 60 g mf/(me + mf)
    note: "The rocket starts from rest, so v is the velocity at burn-out; m0 = me + mf is substituted from the third step on."
    steps:
      - "-vp*integrate(1/u, (u, m0, me)) + integrate(60*g/m0, (u, m0, me))"
      - "-vp*log(me/m0) + 60*g/m0*(me - m0)"
      - "-vp*log(me/(me + mf)) + 60*g*(me - me - mf)/(me + mf)"
      - "vp*log((me + mf)/me) - 60*g*mf/(me + mf)"
    given: {m0: "me + mf"}
  - id: empty-mass-neglected
    kind: approximation
    text: >-
      I can ignore the empty rocket mass as compared to the fuel mass. me << mf ...
      v = v' ln((me + mf)/me) - 60 g mf/(me + mf); v = v' ln(mf/me) - 60 g mf/mf
    note: >-
      Checked as an approximation in me to order 0, mf fixed: each side is infinite at me = 0, their difference
      (v' + 60 g) me/mf + O(me^2) tends to 0. It is of order 0 only: the neglected terms are of relative size me/mf
      (about 10 m/s of the 11.2 km/s for mf/me = 274).
    lhs: "vp*log((me + mf)/me) - 60*g*mf/(me + mf)"
    rhs: "vp*log(mf/me) - 60*g*mf/mf"
    small: me
    order: 0
  - id: rearranged
    kind: approximation
    text: "with me << mf: v = v' ln(mf/me) - 60 g mf/mf, so (v + 60 g)/v' = ln(mf/me) and exp[(v + 60 g)/v'] = mf/me"
    note: >-
      Checked from the exact burn-out velocity of integrated, v = v' ln((me + mf)/me) - 60 g mf/(me + mf), not from
      the approximated line itself: (v + 60 g)/v' approximates ln(mf/me) to order 0 in me (me << mf, mf fixed), as
      in empty-mass-neglected. The exponential form is ratio-exponential.
    given: {v: "vp*log((me + mf)/me) - 60*g*mf/(me + mf)"}
    lhs: "(v + 60*g)/vp"
    rhs: "log(mf/me)"
    small: me
    order: 0
  - id: ratio-exponential
    kind: identity
    text: "exp[(v + 60 g)/v'] = mf/me"
    given: {v: "vp*log(x) - 60*g"}
    lhs: "exp((v + 60*g)/vp)"
    rhs: x
  - id: ratio-274
    kind: value
    text: "Plug in 11,200 m/s for v, 9.8 for g, and 2100 m/s for v': mf/me = 274"
    given: {v: 11200, g: 9.8, vp: 2100}
    expr: "exp((v + 60*g)/vp)"
    value: 274
    rounded: true
    survivors: >-
      coefficient @ given.v (11200 -> 11201): weak by the text. mf/me = exp((v + 60 g)/v') is printed as 274, an
      integer rounded to units (it is 274.06), so it holds to +-0.5; the ratio moves by (mf/me)/v' = 0.13 per m/s of
      v, so v = 11201 m/s gives 274.19, and any v within about 3 m/s of 11,200 rounds to 274 as well. 11,200 is
      printed to three significant figures; a slip in its last significant figure (11,100 or 11,300 m/s: 261.3 or
      287.4) is caught.
  - id: feet-to-km
    kind: value
    text: "6800 ft/s ... 2.07 km/s which is a more accurate approximation"
    expr: "6800*0.3048/1000"
    value: 2.07
  - id: ratio-296
    kind: value
    text: "2.07 km/s ... yields a ratio of 296"
    given: {v: 11200, g: 9.8, vp: 2070}
    expr: "exp((v + 60*g)/vp)"
    value: 296
    rounded: true
    expect: false
    consequence: rounding
    erratum: >-
      With v' = 2.07 km/s the ratio is exp(11788/2070) = 297.3, so 297, not 296 (with the unrounded
      6800 ft/s = 2072.6 m/s it would be 295.1).
  - id: ratio-296-corrected
    kind: value
    text: "(corrected) with v' = 2.07 km/s the ratio is 297"
    corrects: ratio-296
    given: {v: 11200, g: 9.8, vp: 2070}
    expr: "exp((v + 60*g)/vp)"
    value: 297
    rounded: true
unchecked:
  - text: "The rate of lost mass is negative. The velocity is in the negative direction, so, with the two negative signs the term becomes positive."
    reason: sign discussion in prose
  - text: "if Goldstein hadn't just converted 6800 ft/s from his second edition to 2.1 km/s in his third edition without checking his answer"
    reason: remark on the editions of the book
