source: {document: goldstein-solutions, chapter: 2, problem: "2.12", page: 59}
title: "Generalized mechanics: L(q, q', q'', t) gives d2/dt2 dL/dq'' - d/dt dL/dq' + dL/dq = 0; L = -m q q''/2 - k q^2/2"
note: >-
  Dimensions: q is taken as a length throughout (the application L = -m q q''/2 - k q^2/2 is Hooke's law), the family
  parameter alpha is a pure number, so eta = dq/dalpha is a length; u and v of the parts rule are pure numbers.
# Page: the OCR marks pages 57 and 61 only; counting the page breaks (the lines that open with a space) after
# the marker of page 57 puts 2.12 at the top of page 59. The integrations by parts (from "The indexes are
# invisible") are on page 60; the application to L = -m q q''/2 - k q^2/2 is on page 61.
# The text drops the index i and the summation; the claims are checked for one coordinate q. eta(t) stands
# for dq/dalpha (so delta q = eta dalpha, and the common factor dalpha is left out), L for the Lagrangian
# evaluated along the path, a generic function of q, q', q'' and t. The OCR lost every overdot: which
# derivative is meant is read from the surrounding lines (dL/dq, dL/dq', dL/dq'' in this order of terms).
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: "M/T**2"}
  al: {real: true, dimension: 1}
  L: {function: [q, q_dot, q_ddot, t], dimension: "M*L**2/T**2"}
  eta: {function: [t], dimension: L}
  u: {function: [t], dimension: 1}
  v: {function: [t], dimension: 1}
  q: {real: true, dimension: L}
coordinates: [q]
claims:
  - id: variation-chain-rule
    kind: identity
    text: >-
      I = int_1^2 L(q_i, q_i', q_i'', t) dt and dI/dalpha dalpha = int_1^2 sum_i (dL/dq_i dq_i/dalpha dalpha
      + dL/dq_i' dq_i'/dalpha dalpha + dL/dq_i'' dq_i''/dalpha dalpha) dt; applying delta q = dq/dalpha dalpha,
      delta I = int_1^2 (dL/dq delta q + dL/dq' dq'/dalpha dalpha + dL/dq'' dq''/dalpha dalpha) dt
    note: >-
      First-principles check of the integrand, on the family of varied paths q(t, alpha) = q(t) + alpha eta(t)
      (Goldstein's), at alpha = 0: d/dalpha L(q + alpha eta, q' + alpha eta', q'' + alpha eta'', t).
    lhs: "subs(diff(L(q + al*eta, q_dot + al*Dt(eta), q_ddot + al*Dt(Dt(eta)), t), al), al, 0)"
    rhs: "diff(L, q)*eta + diff(L, q_dot)*Dt(eta) + diff(L, q_ddot)*Dt(Dt(eta))"
  - id: parts-first
    kind: identity
    text: >-
      Integration by parts on the middle term yields, in analogy to Goldstein page 44,
      int_1^2 dL/dq' d2q/(dalpha dt) dt = dL/dq' dq/dalpha |_1^2 - int_1^2 dq/dalpha d/dt(dL/dq') dt
    note: >-
      An equality of integrals over [t1, t2] with a boundary term [G]_1^2 holds for every path and every interval
      exactly when the integrands agree with the boundary term written as dG/dt; checked so, pointwise.
    lhs: "diff(L, q_dot)*Dt(eta)"
    rhs: "Dt(diff(L, q_dot)*eta) - eta*Dt(diff(L, q_dot))"
  - id: delta-i-first
    kind: identity
    text: >-
      Substituting back in, we have: delta I = int_1^2 (dL/dq delta q - d/dt dL/dq' delta q + dL/dq'' dq''/dalpha dalpha) dt
    note: >-
      Checked pointwise against the integrand of delta I before the integration by parts: they differ by the
      derivative of the boundary term dL/dq' dq/dalpha, which the text drops because dq/dalpha vanishes at the end points.
    lhs: "diff(L, q)*eta + diff(L, q_dot)*Dt(eta) + diff(L, q_ddot)*Dt(Dt(eta))"
    rhs: "diff(L, q)*eta - Dt(diff(L, q_dot))*eta + diff(L, q_ddot)*Dt(Dt(eta)) + Dt(diff(L, q_dot)*eta)"
  - id: parts-second-a
    kind: identity
    text: >-
      This requires integration by parts twice: int_1^2 dL/dq'' dq''/dalpha dt = dL/dq'' d2q/(dt dalpha) |_1^2
      - int_1^2 d2q/(dt dalpha) d/dt(dL/dq'') dt
    note: "OCR \"∂L/∂q ∂q/∂α\" on the left, read as dL/dq'' dq''/dalpha (the last term of delta I). Checked pointwise as parts-first."
    lhs: "diff(L, q_ddot)*Dt(Dt(eta))"
    rhs: "Dt(diff(L, q_ddot)*Dt(eta)) - Dt(eta)*Dt(diff(L, q_ddot))"
  - id: parts-rule
    kind: identity
    text: "Where we used int v du = uv - int v du as before"
    note: "Checked pointwise: v u' = (uv)' - v u', u and v generic functions of t."
    lhs: "v*Dt(u)"
    rhs: "Dt(u*v) - v*Dt(u)"
    expect: false
    consequence: step
    erratum: >-
      The rule is misprinted: integration by parts is int u dv = uv - int v du (the text has v du on both sides,
      which would make int v du = uv/2). The two integrations by parts are done with the right rule.
  - id: parts-rule-corrected
    kind: identity
    text: "(corrected) int u dv = uv - int v du"
    corrects: parts-rule
    lhs: "u*Dt(v)"
    rhs: "Dt(u*v) - v*Dt(u)"
  - id: parts-second-b
    kind: identity
    text: >-
      Turn the crank again. -int_1^2 d2q/(dt dalpha) d/dt(dL/dq'') dt = d/dt dL/dq'' dq/dalpha |_1^2
      - int_1^2 -dq/dalpha d2/dt2 dL/dq'' dt
    note: "Read as printed: a plus sign before the boundary term. Checked pointwise as parts-first."
    lhs: "-Dt(eta)*Dt(diff(L, q_ddot))"
    rhs: "Dt(Dt(diff(L, q_ddot))*eta) - (-eta*Dt(Dt(diff(L, q_ddot))))"
    expect: false
    consequence: step
    erratum: >-
      Sign of the boundary term: -int d2q/(dt dalpha) d/dt(dL/dq'') dt = -(d/dt dL/dq'') dq/dalpha |_1^2
      - int -dq/dalpha d2/dt2 dL/dq'' dt. Harmless, since the term vanishes at the end points (as the text says next),
      and the result int dL/dq'' dq''/dalpha dt = int dq/dalpha d2/dt2 dL/dq'' dt is right.
  - id: parts-second-b-corrected
    kind: identity
    text: "(corrected) -int_1^2 d2q/(dt dalpha) d/dt(dL/dq'') dt = -d/dt dL/dq'' dq/dalpha |_1^2 - int_1^2 -dq/dalpha d2/dt2 dL/dq'' dt"
    corrects: parts-second-b
    lhs: "-Dt(eta)*Dt(diff(L, q_ddot))"
    rhs: "-Dt(Dt(diff(L, q_ddot))*eta) - (-eta*Dt(Dt(diff(L, q_ddot))))"
  - id: parts-second-result
    kind: identity
    text: "First term vanishes for the third time, and we have int_1^2 dL/dq'' dq''/dalpha dt = int_1^2 dq/dalpha d2/dt2 dL/dq'' dt"
    note: >-
      Checked pointwise: the integrands differ by the derivative of the two boundary terms,
      dL/dq'' d2q/(dt dalpha) - (d/dt dL/dq'') dq/dalpha, which vanish at the end points.
    lhs: "diff(L, q_ddot)*Dt(Dt(eta))"
    rhs: "eta*Dt(Dt(diff(L, q_ddot))) + Dt(diff(L, q_ddot)*Dt(eta) - Dt(diff(L, q_ddot))*eta)"
  - id: delta-i-final
    kind: derivation
    text: >-
      Plugging back in finally: delta I = int_1^2 (dL/dq delta q - d/dt dL/dq' delta q + d2/dt2 dL/dq'' delta q) dt.
      Gathering delta q's ... delta I = int_1^2 sum_i (dL/dq_i - d/dt dL/dq_i' + d2/dt2 dL/dq_i'') delta q_i dt = 0
    note: >-
      Checked pointwise from the integrand of the first delta I (step 0): step 1 is the printed integrand plus the
      derivative of the boundary terms that the text drops, step 2 the gathered form.
    steps:
      - "diff(L, q)*eta + diff(L, q_dot)*Dt(eta) + diff(L, q_ddot)*Dt(Dt(eta))"
      - "diff(L, q)*eta - Dt(diff(L, q_dot))*eta + Dt(Dt(diff(L, q_ddot)))*eta + Dt(diff(L, q_dot)*eta + diff(L, q_ddot)*Dt(eta) - Dt(diff(L, q_ddot))*eta)"
      - "(diff(L, q) - Dt(diff(L, q_dot)) + Dt(Dt(diff(L, q_ddot))))*eta + Dt(diff(L, q_dot)*eta + diff(L, q_ddot)*Dt(eta) - Dt(diff(L, q_ddot))*eta)"
  - id: euler-lagrange-general
    kind: equations-of-motion
    text: >-
      the corresponding Euler-Lagrange equations are d2/dt2(dL/dq_i'') - d/dt(dL/dq_i') + dL/dq_i = 0, i = 1, 2, ..., n;
      (in the answer) dL/dq_i - d/dt dL/dq_i' + d2/dt2 dL/dq_i'' = 0, i = 1, 2, ...n
    note: >-
      For a generic L(q, q', q'', t), against the harness's generalized Euler-Lagrange equation; the derivation from
      delta I is checked pointwise in variation-chain-rule ... delta-i-final. One coordinate, as the text drops the index.
    lagrangian: "L"
    equations: ["Dt(Dt(diff(L, q_ddot))) - Dt(diff(L, q_dot)) + diff(L, q) = 0"]
    survivors: >-
      sign @ lagrangian (L -> -L): equivalent. The generalized Euler-Lagrange expression is linear in L, so -L gives
      the claimed equation times -1 (the harness reports factor 1 for the mutant, factor -1 for the claim, whose
      equation has the opposite overall sign to the harness's d/dt dL/dq' - dL/dq); an equation = 0 is the same
      equation times any nonzero constant, and L and -L have the same equations of motion. L is a generic function
      here, so nothing in the printed equation can tell L from -L.
  - id: dl-dq
    kind: identity
    text: "Applying this result to the Lagrangian, L = -(1/2) m q q'' - (k/2) q^2 yields dL/dq = -(1/2) m q'' - k q"
    given: &LJ {Lj: "-m*q*q_ddot/2 - k*q**2/2"}
    lhs: "diff(Lj, q)"
    rhs: "-m*q_ddot/2 - k*q"
  - id: dl-dq-dot
    kind: identity
    text: "-d/dt dL/dq' = 0"
    given: *LJ
    lhs: "-Dt(diff(Lj, q_dot))"
    rhs: 0
  - id: d2-dl-dq-ddot
    kind: derivation
    text: "d2/dt2 dL/dq'' = d/dt(d/dt(-(1/2) m q)) = d/dt(-(1/2) m q') = -(1/2) m q''"
    note: "The OCR lost the dots; read q, q', q'' from the chain (each d/dt adds one)."
    given: *LJ
    steps:
      - "Dt(Dt(diff(Lj, q_ddot)))"
      - "Dt(Dt(-m*q/2))"
      - "Dt(-m*q_dot/2)"
      - "-m*q_ddot/2"
  - id: adding-up
    kind: identity
    text: "Adding them up: -m q'' - k q = 0"
    note: "Checked as: the sum of the three printed terms is -m q'' - k q."
    lhs: "(-m*q_ddot/2 - k*q) + 0 + (-m*q_ddot/2)"
    rhs: "-m*q_ddot - k*q"
  - id: equation-of-motion
    kind: equations-of-motion
    text: "Adding them up: -m q'' - k q = 0"
    note: "From the printed Lagrangian with the generalized Euler-Lagrange equation."
    lagrangian: "-m*q*q_ddot/2 - k*q**2/2"
    equations: ["-m*q_ddot - k*q = 0"]
  - id: same-as-sho
    kind: equations-of-motion
    text: "this equation of motion is just Hooke's Law. This crazy looking Lagrangian yields the same equation for simple harmonic motion"
    note: "First-principles check: the ordinary Lagrangian of the oscillator, m q'^2/2 - k q^2/2, gives the same -m q'' - k q = 0."
    lagrangian: "m*q_dot**2/2 - k*q**2/2"
    equations: ["-m*q_ddot - k*q = 0"]
  - id: lagrangian-plus-total-derivative
    kind: derivation
    text: >-
      L = L_SHO + d/dt(-m q q'/2); L = m q'^2/2 - k q^2/2 + d/dt(-m q q'/2); L = m q'^2/2 - k q^2/2 - m q q''/2 - m q'^2/2;
      L = -m q q''/2 - k q^2/2
    note: "The OCR lost the dots (\"d/dt(−mqq/2)\"); read as -m q q'/2, the only reading whose derivative gives the next line."
    steps:
      - "m*q_dot**2/2 - k*q**2/2 + Dt(-m*q*q_dot/2)"
      - "m*q_dot**2/2 - k*q**2/2 - m*q*q_ddot/2 - m*q_dot**2/2"
      - "-m*q*q_ddot/2 - k*q**2/2"
unchecked:
  - text: "The term generalized mechanics has come to designate ... 'jerky' mechanics. Such equations of motion have interesting applications in chaos theory"
    reason: background in prose (problem statement)
  - text: "In analogy with the differential quantity, Goldstein Equation (2.12), we have delta q = dq/dalpha dalpha"
    reason: "a definition; used in every claim (delta q = eta dalpha)"
  - text: "This first term on the right is zero because ... all the varied curves pass through the fixed end points ... The first term vanishes once again ... First term vanishes for the third time"
    reason: "the hypothesis that dq/dalpha and d2q/(dt dalpha) vanish at the end points; the dropped boundary terms are carried as total derivatives in the pointwise checks"
  - text: "since q variables are independent, the variations delta q_i are independent and we can apply the calculus of variations lemma (Goldstein, Eq. 2.10) ... the coefficients of delta q_i separately vanish"
    reason: "the fundamental lemma of the calculus of variations, an argument about all variations; its result is checked in euler-lagrange-general"
  - text: "Do you recognize the equations of motion?"
    reason: a question of the problem statement; answered by equation-of-motion and same-as-sho
  - text: "This extra term, d/dt(-m q q'/2), probably represents constraint. The generalized force of constraint is the Lagrange multipliers term that is added to the original form of Lagrange's equations."
    reason: >-
      an interpretation in prose. A total time derivative adds nothing to the equations of motion (equation-of-motion and
      same-as-sho give the same equation), so no force of constraint arises from it; the text's guess is not supported.
