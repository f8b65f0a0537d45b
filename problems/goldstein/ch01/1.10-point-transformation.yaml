source: {document: goldstein-solutions, chapter: 1, problem: "1.10", page: 18}
title: Lagrange's equations are invariant under a point transformation q = q(s, t)
note: >-
  The text's coordinates q and s are generic; for the dimension check q = g(s, t) is taken to be a length and
  s a pure number (an angle), so that L (an energy) fixes the coefficients: P0 an energy, P1 a force, P2 a
  momentum, P3 a spring constant, P4 a mass per time, P5 a mass.
dimensions: true
symbols:
  g: {function: [s, t], dimension: L}
  P0: {function: [t], dimension: "M*L**2/T**2"}
  P1: {function: [t], dimension: "M*L/T**2"}
  P2: {function: [t], dimension: "M*L/T"}
  P3: {function: [t], dimension: "M/T**2"}
  P4: {function: [t], dimension: "M/T"}
  P5: {function: [t], dimension: M}
  s: {real: true, dimension: 1}
coordinates: [s]
claims:
  - id: ds-dot
    kind: identity
    text: "dL/ds._j = sum_i dL/dq._i dq._i/ds._j"
    note: >-
      OCR lost the overdots; a trailing dot marks d/dt. Checked for one degree of freedom (n = 1), q = g(s, t) with g
      generic, so q. = Dt(g). L(q, q., t) = P0 + P1 q + P2 q. + P3 q^2 + P4 q q. + P5 q.^2 with generic P_k(t): the
      general second-order jet of L, enough since the claims involve at most second derivatives of L. Lq and Lqd
      are dL/dq and dL/dq. evaluated at q = g, q. = Dt(g); Ls is L expressed in s, s., t.
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lqd: "P2 + P4*g + 2*P5*W"
    lhs: "diff(Ls, s_dot)"
    rhs: "Lqd*diff(W, s_dot)"
  - id: ds-printed
    kind: identity
    text: "dL/ds_j = sum_i dL/dq_i dq_i/ds_j"
    note: "Same L, q = g(s, t) as in ds-dot."
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lq: "P1 + 2*P3*g + P4*W"
    lhs: "diff(Ls, s)"
    rhs: "Lq*diff(g, s)"
    expect: false
    consequence: step
    erratum: >-
      L depends on s_j also through the velocities, since q._i = sum_k dq_i/ds_k s._k + dq_i/dt depends on s;
      the chain rule gives dL/ds_j = sum_i (dL/dq_i dq_i/ds_j + dL/dq._i dq._i/ds_j). The printed form drops the
      second sum.
  - id: ds-corrected
    kind: identity
    text: "(corrected) dL/ds_j = sum_i (dL/dq_i dq_i/ds_j + dL/dq._i dq._i/ds_j)"
    corrects: ds-printed
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lq: "P1 + 2*P3*g + P4*W"
      Lqd: "P2 + P4*g + 2*P5*W"
    lhs: "diff(Ls, s)"
    rhs: "Lq*diff(g, s) + Lqd*diff(W, s)"
  - id: velocity-cancellation
    kind: identity
    text: "We know: dq._i/ds._j = dq_i/ds_j"
    given:
      W: "Dt(g)"
    lhs: "diff(W, s_dot)"
    rhs: "diff(g, s)"
  - id: ds-dot-thus
    kind: identity
    text: "Thus, dL/ds._j = sum_i dL/dq._i dq_i/ds_j"
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lqd: "P2 + P4*g + 2*P5*W"
    lhs: "diff(Ls, s_dot)"
    rhs: "Lqd*diff(g, s)"
  - id: plug-in-printed
    kind: derivation
    text: >-
      Plug dL/ds._j and dL/ds_j into the Lagrangian equation: d/dt dL/ds._j - dL/ds_j = d/dt[sum_i dL/dq._i dq_i/ds_j]
      - [sum_i dL/dq_i dq_i/ds_j]; pulling out the summation to the right and dq_i/ds_j to the left, we are left with
      sum_i [d/dt dL/dq._i - dL/dq_i] dq_i/ds_j
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lq: "P1 + 2*P3*g + P4*W"
      Lqd: "P2 + P4*g + 2*P5*W"
    steps:
      - "Dt(diff(Ls, s_dot)) - diff(Ls, s)"
      - "Dt(Lqd*diff(g, s)) - Lq*diff(g, s)"
      - "(Dt(Lqd) - Lq)*diff(g, s)"
    expect: false
    consequence: step
    erratum: >-
      The first step uses the wrong dL/ds_j (see ds-printed): d/dt dL/ds._j - dL/ds_j = d/dt[sum_i dL/dq._i dq_i/ds_j]
      - sum_i dL/dq_i dq_i/ds_j - sum_i dL/dq._i dq._i/ds_j. The second step is also wrong (see pull-out-printed):
      dq_i/ds_j cannot be pulled out of d/dt. The two errors cancel, because d/dt(dq_i/ds_j) = dq._i/ds_j, so the
      final line is right.
  - id: pull-out-printed
    kind: identity
    text: >-
      Pulling out the summation to the right and dq_i/ds_j to the left: d/dt[sum_i dL/dq._i dq_i/ds_j] - [sum_i dL/dq_i dq_i/ds_j]
      = sum_i [d/dt dL/dq._i - dL/dq_i] dq_i/ds_j
    given:
      W: "Dt(g)"
      Lq: "P1 + 2*P3*g + P4*W"
      Lqd: "P2 + P4*g + 2*P5*W"
    lhs: "Dt(Lqd*diff(g, s)) - Lq*diff(g, s)"
    rhs: "(Dt(Lqd) - Lq)*diff(g, s)"
    expect: false
    consequence: step
    erratum: >-
      dq_i/ds_j depends on time (through s and t), so it cannot be taken out of d/dt: the product rule leaves the
      extra term sum_i dL/dq._i d/dt(dq_i/ds_j).
  - id: plug-in-corrected
    kind: derivation
    text: >-
      (corrected) d/dt dL/ds._j - dL/ds_j = d/dt[sum_i dL/dq._i dq_i/ds_j] - sum_i dL/dq_i dq_i/ds_j - sum_i dL/dq._i dq._i/ds_j
      = sum_i [d/dt dL/dq._i - dL/dq_i] dq_i/ds_j + sum_i dL/dq._i [d/dt(dq_i/ds_j) - dq._i/ds_j]
      = sum_i [d/dt dL/dq._i - dL/dq_i] dq_i/ds_j
    corrects: plug-in-printed
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lq: "P1 + 2*P3*g + P4*W"
      Lqd: "P2 + P4*g + 2*P5*W"
    steps:
      - "Dt(diff(Ls, s_dot)) - diff(Ls, s)"
      - "Dt(Lqd*diff(g, s)) - Lq*diff(g, s) - Lqd*diff(W, s)"
      - "(Dt(Lqd) - Lq)*diff(g, s) + Lqd*(Dt(diff(g, s)) - diff(W, s))"
      - "(Dt(Lqd) - Lq)*diff(g, s)"
  - id: invariance
    kind: identity
    text: >-
      sum_i [d/dt dL/dq._i - dL/dq_i] dq_i/ds_j = 0 (the final result): Lagrange's equations are invariant under a point
      transformation, d/dt dL/ds._j - dL/ds_j = 0 when d/dt dL/dq._i - dL/dq_i = 0
    note: "Checked as: d/dt dL/ds. - dL/ds equals [d/dt dL/dq. - dL/dq] dq/ds identically, so it vanishes when Lagrange's equations in q hold."
    given:
      W: "Dt(g)"
      Ls: "P0 + P1*g + P2*W + P3*g**2 + P4*g*W + P5*W**2"
      Lq: "P1 + 2*P3*g + P4*W"
      Lqd: "P2 + P4*g + 2*P5*W"
    lhs: "Dt(diff(Ls, s_dot)) - diff(Ls, s)"
    rhs: "(Dt(Lqd) - Lq)*diff(g, s)"
unchecked:
  - text: "If we put dL/ds._j and dL/ds_j in terms of the q coordinates, then they can be substituted back in and shown to still satisfy Lagrange's equations."
    reason: description of the method
