source: {document: goldstein-solutions, chapter: 1, problem: "1.8", page: 49}
title: "Homework 1 version: L' = L + dF(q, t)/dt satisfies Lagrange's equations"
note: >-
  Dimensions: q1, q2 are generic generalized coordinates, taken as lengths; L is an energy, so F, whose time
  derivative is added to L, is an energy times a time.
dimensions: true
symbols:
  L: {function: [q1, q2, q1_dot, q2_dot, t], dimension: "M*L**2/T**2"}
  F: {function: [q1, q2, t], dimension: "M*L**2/T"}
  q1: {real: true, dimension: L}
  q2: {real: true, dimension: L}
coordinates: [q1, q2]
claims:
  - id: l-prime-same-equations
    kind: equations-of-motion
    text: "L' = L + dF(q1, ..., qn, t)/dt also satisfies Lagrange's equations"
    note: >-
      Checked for n = 2 with L(q, q', t) and F(q, t) generic functions: the Euler-Lagrange equations of L' are
      those of L, EL(L, q_k) = 0.
      Page estimated: the problem follows the "Page 49" marker and precedes "Page 51"; no page-50 marker.
    lagrangian: "L + Dt(F)"
    equations: ["EL(L, q1) = 0", "EL(L, q2) = 0"]
    survivors: >-
      drop-term @ lagrangian (L' = L) and sign @ lagrangian (L' = L + d(-F)/dt): equivalent. Both mutants are L plus
      the total time derivative of a function of (q1, q2, t), 0 and -F, and the claim is precisely that such a term
      changes no Euler-Lagrange equation: their equations are EL(L, q_k) = 0, as the claim's. F is generic, so -F is
      the same claim with F renamed, and L' = L is its case F = 0; the equations of motion cannot see a total
      derivative in L any more than a constant.
  - id: direct-substitution
    kind: derivation
    text: >-
      d/dt dL'/dq' - dL'/dq = d/dt d/dq'(L + dF/dt) - d/dq(L + dF/dt) = d/dt[dL/dq' + d/dq' dF/dt] - dL/dq - d/dq dF/dt
      = d/dt dL/dq' - dL/dq + d/dt d/dq' dF/dt - d/dq dF/dt
    note: >-
      OCR lost the overdots: in "d/dt ∂L′/∂q − ∂L′/∂q" the first q is q-dot. Written for the coordinate q1 of a
      system with n = 2; L and F generic.
    steps:
      - "EL(L + Dt(F), q1)"
      - "Dt(diff(L + Dt(F), q1_dot)) - diff(L + Dt(F), q1)"
      - "Dt(diff(L, q1_dot) + diff(Dt(F), q1_dot)) - diff(L, q1) - diff(Dt(F), q1)"
      - "Dt(diff(L, q1_dot)) - diff(L, q1) + Dt(diff(Dt(F), q1_dot)) - diff(Dt(F), q1)"
  - id: f-terms-vanish
    kind: identity
    text: "Now to show the terms with F vanish: d/dt d/dq' dF/dt - d/dq dF/dt = 0"
    lhs: "Dt(diff(Dt(F), q1_dot)) - diff(Dt(F), q1)"
    rhs: 0
  - id: f-terms-vanish-q2
    kind: identity
    text: "(the same for the other coordinate) d/dt d/dq2' dF/dt - d/dq2 dF/dt = 0"
    note: "The text writes one generic q; this is its statement for the second coordinate of the n = 2 check."
    lhs: "Dt(diff(Dt(F), q2_dot)) - diff(Dt(F), q2)"
    rhs: 0
  - id: dfdot-dqdot
    kind: identity
    text: "d/dq' (dF/dt) = dF/dq"
    note: "OCR lost the dots: the printed \"∂F/∂q = ∂F/∂q\" read as dF_dot/dq_dot = dF/dq."
    lhs: "diff(Dt(F), q1_dot)"
    rhs: "diff(F, q1)"
  - id: chain-rule
    kind: derivation
    text: >-
      d/dt d(dF/dt)/dq' = d/dt dF/dq = d/dt(dF/dq) + d/dq(dF/dq) q' = d/dq[dF/dt + dF/dq q'] = d(dF/dt)/dq
    note: >-
      OCR lost the dots; read as d/dt (dF_dot/dq_dot) = d/dt (dF/dq) = d2F/dt dq + d2F/dq2 q_dot
      = d/dq [dF/dt + dF/dq q_dot] = dF_dot/dq, with partial derivatives d/dt at fixed q. For n = 2 the sums over
      the coordinates (implicit in the text) are written out.
      Harness gap: step 2 is refuted although it is true, because diff(G, t) of a generic function of the
      coordinates and t comes back as the total time derivative (see the report); the claim is kept as printed.
    steps:
      - "Dt(diff(Dt(F), q1_dot))"
      - "Dt(diff(F, q1))"
      - "diff(diff(F, q1), t) + diff(diff(F, q1), q1)*q1_dot + diff(diff(F, q1), q2)*q2_dot"
      - "diff(diff(F, t) + diff(F, q1)*q1_dot + diff(F, q2)*q2_dot, q1)"
      - "diff(Dt(F), q1)"
unchecked:
  - text: "Thus as Goldstein reminded us, L = T - V is a suitable Lagrangian, but it is not the only Lagrangian for a given system."
    reason: remark in prose
