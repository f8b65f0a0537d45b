source: {document: goldstein-solutions, chapter: 3, problem: "3.14", page: 77}
title: "Circular and parabolic Kepler orbits of the same l: r_p = r_c/2, v_p = sqrt(2) v_c"
# The OCR heads the problem "2.14" (Homework 4 lists 3.14). It opens on page 77; r_p = r_c/2 and the speeds are on
# page 78, the last line v_p = sqrt(2) v_c on page 79.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: "M*L**3/T**2"}
  l: {positive: true, dimension: "M*L**2/T"}
  r: {positive: true, dimension: L}
  rc: {positive: true, dimension: L}
  rp: {positive: true, dimension: L}
  theta: {real: true, range: [-3, 3], dimension: 1}
  theta0: {real: true, dimension: 1}
  eps: {nonnegative: true, range: [0, 1], dimension: 1}
coordinates: [theta]
claims:
  - id: circle-radius
    kind: identity
    text: "for the circle, eps = 0: 1/r_c = mk/l^2 -> r_c = l^2/(mk)"
    note: "The orbit equation 1/r = (mk/l^2)[1 + eps cos(theta - theta')] (Goldstein 3.55) with eps = 0; theta' is written theta0."
    given: {rc: "l**2/(m*k)"}
    lhs: "1/rc"
    rhs: "m*k/l**2*(1 + 0*cos(theta - theta0))"
  - id: parabola-perihelion
    kind: identity
    text: "For the parabola, eps = 1: 1/r_p = (mk/l^2)(1 + 1) -> r_p = l^2/(2mk)"
    note: "r_p is the perihelion distance, where cos(theta - theta') = 1."
    given: {rp: "l**2/(2*m*k)"}
    lhs: "1/rp"
    rhs: "m*k/l**2*(1 + 1)"
  - id: half-radius
    kind: identity
    text: "So r_p = r_c/2"
    note: >-
      Checked from the orbit equation r = l^2/(mk(1 + eps cos(theta - theta'))) itself, not from the two radii as
      printed: the parabola (eps = 1) at its perihelion theta = theta', against half the circle (eps = 0).
    given: {orbit: "l**2/(m*k*(1 + eps*cos(theta - theta0)))"}
    lhs: "subs(subs(orbit, eps, 1), theta, theta0)"
    rhs: "subs(orbit, eps, 0)/2"
    survivors: >-
      swap-symbol k -> m @ given.orbit (l^2/(m m (1 + eps cos(theta - theta0)))): weak by the text. r_p = r_c/2 is a
      ratio: the parabola's perihelion over the circle's radius is (1 + 0)/(1 + 1) = 1/2 whatever constant multiplies
      1/(1 + eps cos(theta - theta0)), so a slip in the prefactor l^2/(mk) of the quoted orbit equation (Goldstein
      3.55, listed unchecked) leaves the printed statement true. The mutant's orbit has the wrong dimension (l^2/m^2
      is L^4/T^2, not L), but both sides carry it alike, and the dimension check compares terms and sides, so it has
      nothing to flag. What the claim checks is the eps- and theta-dependence of the orbit (eps = 1 at theta = theta0
      against eps = 0); the prefactor's algebra is checked in circle-radius and parabola-perihelion.
  - id: circle-speed
    kind: derivation
    text: "The speed of a particle in a circular orbit is v_c^2 = r^2 theta'^2 -> v_c^2 = r^2 (l^2/(m^2 r^4)) -> v_c = l/(mr)"
    note: "theta' = l/(m r^2); the last step is written as the square of the printed v_c = l/(mr) (l, m, r > 0)."
    given: {w: "l/(m*r**2)"}
    steps:
      - "r**2*w**2"
      - "r**2*(l**2/(m**2*r**4))"
      - "(l/(m*r))**2"
  - id: circle-speed-k
    kind: derivation
    text: "In terms of k, this is equal to l/(mr) = sqrt(mrk)/(mr) = sqrt(k/(mr))"
    note: "On the circle of radius r, l^2 = m k r (r = r_c = l^2/(mk) above), i.e. l = sqrt(mrk)."
    given: {l: "sqrt(m*r*k)"}
    steps:
      - "l/(m*r)"
      - "sqrt(m*r*k)/(m*r)"
      - "sqrt(k/(m*r))"
  - id: r-dot
    kind: identity
    text: "r' = d/dt (l^2/(mk(1 + cos(theta)))) = l^2 theta' sin(theta)/(mk(1 + cos(theta))^2)"
    note: "OCR lost the overdots (r' printed as r, theta' as theta)."
    lhs: "Dt(l**2/(m*k*(1 + cos(theta))))"
    rhs: "l**2*theta_dot*sin(theta)/(m*k*(1 + cos(theta))**2)"
  - id: parabola-speed-theta
    kind: derivation
    text: >-
      v_p^2 = r'^2 + r^2 theta'^2 = r^2 theta'^2 (sin^2(theta)/(1 + cos(theta))^2 + 1) = r^2 theta'^2 ((2 + 2 cos(theta))/(1 + cos(theta))^2)
      = 2 r^2 theta'^2/(1 + cos(theta))
    note: >-
      Checked on the parabola r = l^2/(mk(1 + cos(theta))), with r' computed from it. OCR: "sin2theta" read as
      sin^2(theta) (the next line's 2 + 2cos(theta) needs it).
    given: {rr: "l**2/(m*k*(1 + cos(theta)))"}
    steps:
      - "Dt(rr)**2 + rr**2*theta_dot**2"
      - "rr**2*theta_dot**2*(sin(theta)**2/(1 + cos(theta))**2 + 1)"
      - "rr**2*theta_dot**2*((2 + 2*cos(theta))/(1 + cos(theta))**2)"
      - "2*rr**2*theta_dot**2/(1 + cos(theta))"
    survivors: >-
      exponent 2 -> 3 @ given.rr (l^3/(mk(1 + cos theta))): weak by the text. Every printed step is homogeneous of
      degree 2 in r (r'^2 + r^2 theta'^2, then r^2 theta'^2 times a function of theta), with r' computed from rr, so
      the chain holds for r = K/(1 + cos theta) with any constant K: it uses only the parabola's theta-dependence, and
      a slip in the prefactor l^2/(mk) scales every step by the same K^2. The mutant's r is not a length, but it has
      the same dimension in every term of every step. The prefactor is used in parabola-speed-r, where 1/(1 + cos
      theta) = mkr/l^2 ties it to v_p^2 = 2k/(mr).
  - id: parabola-speed-r
    kind: derivation
    text: >-
      Using r for a parabola, r = l^2/(mk(1 + cos(theta))), and theta'^2 = l^2/(m^2 r^4), we have
      v_p^2 = 2 r^2 l^2 mkr/(m^2 r^4 l^2) -> v_p^2 = 2k/(mr)
    note: >-
      The first step is 2 r^2 theta'^2/(1 + cos(theta)) with theta'^2 = l^2/(m^2 r^4) and r the parabola's r(theta); the
      printed middle expression uses 1/(1 + cos(theta)) = mkr/l^2 from r(theta). OCR: the fraction "2r2l2mkr / m2r4l2" is
      read as 2 r^2 l^2 mkr/(m^2 r^4 l^2).
    given: {r: "l**2/(m*k*(1 + cos(theta)))"}
    steps:
      - "2*r**2*(l**2/(m**2*r**4))/(1 + cos(theta))"
      - "2*r**2*l**2*m*k*r/(m**2*r**4*l**2)"
      - "2*k/(m*r)"
  - id: speed-ratio
    kind: derivation
    text: "For the speed of the parabola, we then have v_p = sqrt(2) sqrt(k/(mr)); thus v_p = sqrt(2) v_c"
    note: "v_p = sqrt(v_p^2) = sqrt(2k/(mr)); v_c = sqrt(k/(mr)) is the speed on the circle through the same point (radius r)."
    steps:
      - "sqrt(2*k/(m*r))"
      - "sqrt(2)*sqrt(k/(m*r))"
  - id: speed-ratio-first-principles
    kind: identity
    text: "the speed at any point of the parabolic orbit is sqrt(2) times the speed in a circular orbit through the same point"
    note: >-
      First-principles check: on the parabola r = l^2/(mk(1 + cos(theta))) with theta' = l/(m r^2) (l conserved), the
      speed sqrt(r'^2 + r^2 theta'^2) equals sqrt(2) sqrt(k/(mr)), sqrt(k/(mr)) being the speed of the circular orbit of
      radius r (from mv^2/r = k/r^2). r' = (dr/dtheta) theta'. SymPy proves it (trigsimp); Maxima does not (unknown).
    given: {rr: "l**2/(m*k*(1 + cos(theta)))", w: "l/(m*rr**2)"}
    lhs: "sqrt((diff(rr, theta)*w)**2 + rr**2*w**2)"
    rhs: "sqrt(2)*sqrt(k/(m*rr))"
unchecked:
  - text: "the equation of orbit, Goldstein equation 3.55, 1/r = (mk/l^2)[1 + eps cos(theta - theta')]"
    reason: "textbook formula quoted; it is applied in circle-radius, parabola-perihelion and the parabola claims"
  - text: "not forgetting that k = l^2/mr"
    reason: >-
      a remark in prose; k = l^2/(mr) is the relation of the circular orbit of radius r, not of the parabola; the
      substitution the next line actually makes, 1/(1 + cos(theta)) = mkr/l^2 from the parabola's r(theta), is checked
      in parabola-speed-r
