source: {document: goldstein-solutions, chapter: 1, problem: "1.8", page: 17}
title: L' = L + dF(q, t)/dt satisfies Lagrange's equations
note: >-
  Dimensions: q1, q2 are generic generalized coordinates, taken as lengths; L is an energy, so F, whose time
  derivative is added to L, is an energy times a time. In the stand-in L = G0 P0 + G1 P1 q1_dot + G2 P2 q2_dot^2
  + G3 P3 q1_dot q2_dot the P_k are pure numbers and each G_k makes its term an energy.
dimensions: true
symbols:
  F: {function: [q1, q2, t], dimension: "M*L**2/T"}
  G0: {function: [q1, q2], dimension: "M*L**2/T**2"}
  G1: {function: [q1, q2], dimension: "M*L/T"}
  G2: {function: [q1, q2], dimension: M}
  G3: {function: [q1, q2], dimension: M}
  P0: {function: [t], dimension: 1}
  P1: {function: [t], dimension: 1}
  P2: {function: [t], dimension: 1}
  P3: {function: [t], dimension: 1}
  q1: {real: true, dimension: L}
  q2: {real: true, dimension: L}
coordinates: [q1, q2]
claims:
  - id: same-equations
    kind: identity
    text: >-
      If L is a Lagrangian for a system of n degrees of freedom satisfying Lagrange's equations, L' = L + dF(q1, ..., qn, t)/dt
      also satisfies Lagrange's equations, where F is any arbitrary, but differentiable, function of its arguments
    note: >-
      Page estimated: the problem's number "8." was lost by the OCR; its text follows the page-17 marker. Checked
      for n = 2: F(q1, q2, t) is a generic function, and L = G0 P0 + G1 P1 q1. + G2 P2 q2.^2 + G3 P3 q1. q2.
      (G_k generic functions of q1, q2, P_k of t) stands for an arbitrary L, which cancels from both sides. A
      trailing dot marks d/dt. The Euler-Lagrange expressions of L' and L agree identically, so L' satisfies
      Lagrange's equations whenever L does.
    given:
      L: "G0*P0 + G1*P1*q1_dot + G2*P2*q2_dot**2 + G3*P3*q1_dot*q2_dot"
    lhs: "[EL(L + Dt(F), q1), EL(L + Dt(F), q2)]"
    rhs: "[EL(L, q1), EL(L, q2)]"
  - id: direct-substitution
    kind: derivation
    text: >-
      d/dt dL'/dq. - dL'/dq = d/dt d/dq.(L + dF/dt) - d/dq(L + dF/dt)
      = d/dt[dL/dq. + d/dq. dF/dt] - dL/dq - d/dq dF/dt
      = d/dt dL/dq. - dL/dq + d/dt d/dq. dF/dt - d/dq dF/dt
    note: "Checked for the coordinate q1 (the text suppresses the index), with F and L as in same-equations."
    given:
      L: "G0*P0 + G1*P1*q1_dot + G2*P2*q2_dot**2 + G3*P3*q1_dot*q2_dot"
    steps:
      - "EL(L + Dt(F), q1)"
      - "Dt(diff(L + Dt(F), q1_dot)) - diff(L + Dt(F), q1)"
      - "Dt(diff(L, q1_dot) + diff(Dt(F), q1_dot)) - diff(L, q1) - diff(Dt(F), q1)"
      - "Dt(diff(L, q1_dot)) - diff(L, q1) + Dt(diff(Dt(F), q1_dot)) - diff(Dt(F), q1)"
    survivors: >-
      drop-factor @ given.L (P2 dropped from G2 P2 q2.^2) and sign @ given.L (the G3 P3 q1. q2. term negated): weak by
      the text. Each step is the linearity of d/dq1., d/dq1 and d/dt applied to L + dF/dt, true for any L, which the
      text leaves arbitrary; the stand-in L of the file is only a representative, and each mutant is another smooth
      function of (q, q., t), so another true instance. Only a slip in the steps themselves can make the derivation
      fail.
  - id: f-terms-vanish
    kind: identity
    text: "Now to show the terms with F vanish: d/dt d/dq. dF/dt - d/dq dF/dt = 0, i.e. d/dt dF./dq. = dF./dq"
    note: "OCR lost the overdots (dF/dq in the printed second line is dF./dq). For both coordinates."
    lhs: "[Dt(diff(Dt(F), q1_dot)) - diff(Dt(F), q1), Dt(diff(Dt(F), q2_dot)) - diff(Dt(F), q2)]"
    rhs: "[0, 0]"
  - id: velocity-partial
    kind: identity
    text: "This is shown to be true because dF./dq. = dF/dq"
    lhs: "[diff(Dt(F), q1_dot), diff(Dt(F), q2_dot)]"
    rhs: "[diff(F, q1), diff(F, q2)]"
  - id: chain
    kind: derivation
    text: >-
      We have d/dt dF./dq. = d/dt dF/dq = d/dt dF/dq + d/dq dF/dq q. = d/dq[dF/dt + dF/dq q.] = dF./dq
    note: >-
      Dots restored from context: d/dt dF./dq. = d/dt dF/dq = (explicit d/dt) dF/dq + d/dq(dF/dq) q. = d/dq[dF/dt + dF/dq q.] = dF./dq.
      For n = 2 the term dF/dq q. is the sum over both coordinates; checked for q1.
    steps:
      - "Dt(diff(Dt(F), q1_dot))"
      - "Dt(diff(F, q1))"
      - "diff(diff(F, q1), t) + diff(diff(F, q1), q1)*q1_dot + diff(diff(F, q1), q2)*q2_dot"
      - "diff(diff(F, t) + diff(F, q1)*q1_dot + diff(F, q2)*q2_dot, q1)"
      - "diff(Dt(F), q1)"
unchecked:
  - text: "Thus as Goldstein reminded us, L = T - V is a suitable Lagrangian, but it is not the only Lagrangian for a given system."
    reason: conclusion in prose, the content of same-equations
