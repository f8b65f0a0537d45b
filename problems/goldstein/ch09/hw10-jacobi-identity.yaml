source: {document: goldstein-solutions, chapter: 9, problem: "Homework 10: Jacobi's identity", page: 135}
title: Jacobi's identity and the product rule of the Poisson bracket
symbols:
  q1: real
  q2: real
  p1: real
  p2: real
  u: {function: [q1, q2, p1, p2]}
  v: {function: [q1, q2, p1, p2]}
  w: {function: [q1, q2, p1, p2]}
  f: {function: [q1, q2, p1, p2]}
  g: {function: [q1, q2, p1, p2]}
  h: {function: [q1, q2, p1, p2]}
canonical: {q: [q1, q2], p: [p1, p2]}
claims:
  - id: jacobi
    kind: jacobi-identity
    text: "[u, [v, w]] + [v, [w, u]] + [w, [u, v]] = 0"
    note: >-
      The OCR marks only odd pages; this follows 9.31, after the marker of page 135 and before the next page break (the
      lines that open with a space), so it starts on page 135 and runs onto 136.
      Checked for two degrees of freedom with u, v, w arbitrary functions of (q1, q2, p1, p2).
    functions: [u, v, w]
    survivors: >-
      sign @ functions.1, functions.2 and functions.3 (-u, -v or -w for u, v or w): equivalent. The Jacobi sum
      [u, [v, w]] + [v, [w, u]] + [w, [u, v]] is linear in each of u, v, w, so negating one of them negates the whole
      sum, and -0 = 0: each mutant is the same identity for another arbitrary function (-u is as arbitrary as u).
  - id: bracket-index-form
    kind: identity
    text: "With u_i = du/d eta_i, the Poisson bracket becomes [u, v] = u_i J_ij v_j"
    note: "Written out for two degrees of freedom, eta = (q1, q2, p1, p2), J = ((0, 1), (-1, 0)) in 2x2 blocks; gu is the row of u_i."
    given: &grads
      J4: {tex: '\begin{pmatrix} 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \\ -1 & 0 & 0 & 0 \\ 0 & -1 & 0 & 0 \end{pmatrix}'}
      gu: {tex: '\begin{pmatrix} \frac{\partial u}{\partial q_1} & \frac{\partial u}{\partial q_2} & \frac{\partial u}{\partial p_1} & \frac{\partial u}{\partial p_2} \end{pmatrix}'}
      gv: {tex: '\begin{pmatrix} \frac{\partial v}{\partial q_1} & \frac{\partial v}{\partial q_2} & \frac{\partial v}{\partial p_1} & \frac{\partial v}{\partial p_2} \end{pmatrix}'}
      gw: {tex: '\begin{pmatrix} \frac{\partial w}{\partial q_1} & \frac{\partial w}{\partial q_2} & \frac{\partial w}{\partial p_1} & \frac{\partial w}{\partial p_2} \end{pmatrix}'}
      Hv: {tex: '\begin{pmatrix} \frac{\partial^2 v}{\partial q_1^2} & \frac{\partial^2 v}{\partial q_1 \partial q_2} & \frac{\partial^2 v}{\partial q_1 \partial p_1} & \frac{\partial^2 v}{\partial q_1 \partial p_2} \\ \frac{\partial^2 v}{\partial q_2 \partial q_1} & \frac{\partial^2 v}{\partial q_2^2} & \frac{\partial^2 v}{\partial q_2 \partial p_1} & \frac{\partial^2 v}{\partial q_2 \partial p_2} \\ \frac{\partial^2 v}{\partial p_1 \partial q_1} & \frac{\partial^2 v}{\partial p_1 \partial q_2} & \frac{\partial^2 v}{\partial p_1^2} & \frac{\partial^2 v}{\partial p_1 \partial p_2} \\ \frac{\partial^2 v}{\partial p_2 \partial q_1} & \frac{\partial^2 v}{\partial p_2 \partial q_2} & \frac{\partial^2 v}{\partial p_2 \partial p_1} & \frac{\partial^2 v}{\partial p_2^2} \end{pmatrix}'}
      Hw: {tex: '\begin{pmatrix} \frac{\partial^2 w}{\partial q_1^2} & \frac{\partial^2 w}{\partial q_1 \partial q_2} & \frac{\partial^2 w}{\partial q_1 \partial p_1} & \frac{\partial^2 w}{\partial q_1 \partial p_2} \\ \frac{\partial^2 w}{\partial q_2 \partial q_1} & \frac{\partial^2 w}{\partial q_2^2} & \frac{\partial^2 w}{\partial q_2 \partial p_1} & \frac{\partial^2 w}{\partial q_2 \partial p_2} \\ \frac{\partial^2 w}{\partial p_1 \partial q_1} & \frac{\partial^2 w}{\partial p_1 \partial q_2} & \frac{\partial^2 w}{\partial p_1^2} & \frac{\partial^2 w}{\partial p_1 \partial p_2} \\ \frac{\partial^2 w}{\partial p_2 \partial q_1} & \frac{\partial^2 w}{\partial p_2 \partial q_2} & \frac{\partial^2 w}{\partial p_2 \partial p_1} & \frac{\partial^2 w}{\partial p_2^2} \end{pmatrix}'}
    lhs: [[{tex: '\{u, v\}'}]]
    rhs: {tex: '\mathrm{gu}\, J_4 \operatorname{transpose}(\mathrm{gv})'}
  - id: double-bracket
    kind: identity
    text: "[u, [v, w]] = u_i J_ij [v, w]_j = u_i J_ij (v_k J_kl w_l)_j = u_i J_ij (v_kj J_kl w_l + v_k J_kl w_lj)"
    note: "v_kj = d^2 v/d eta_k d eta_j (the Hessian Hv); in matrices, u_i J_ij v_kj J_kl w_l = gu J Hv J gw~ and u_i J_ij v_k J_kl w_lj = gu J Hw J~ gv~."
    given: *grads
    lhs: [[{tex: '\{u, \{v, w\}\}'}]]
    rhs: {tex: '\mathrm{gu}\, J_4 \left(\mathrm{Hv}\, J_4 \operatorname{transpose}(\mathrm{gw}) + \mathrm{Hw} \operatorname{transpose}(J_4) \operatorname{transpose}(\mathrm{gv})\right)'}
  - id: second-partials-of-w
    kind: derivation
    text: >-
      the only two terms with second partials of w are J_ij J_kl u_i v_k w_lj (from [u, [v, w]]) and J_ji J_kl u_i v_k w_jl (from [v, [w, u]]);
      adding them, the order of partials being immaterial and J antisymmetric: (J_ij + J_ji) J_kl u_i v_k w_lj = 0
    note: >-
      In matrices: the w'' term of [v, [w, u]] is v_i J_ij w_kj J_kl u_l = gv J Hw J gu~, which relabelled is
      J_ji J_kl u_i v_k w_jl = gu J~ Hw J~ gv~; the first is gu J Hw J~ gv~.
    given: *grads
    steps:
      - {tex: '\mathrm{gu}\, J_4 \mathrm{Hw} \operatorname{transpose}(J_4) \operatorname{transpose}(\mathrm{gv}) + \mathrm{gv}\, J_4 \mathrm{Hw}\, J_4 \operatorname{transpose}(\mathrm{gu})'}
      - {tex: '\mathrm{gu}\, J_4 \mathrm{Hw} \operatorname{transpose}(J_4) \operatorname{transpose}(\mathrm{gv}) + \mathrm{gu} \operatorname{transpose}(J_4) \mathrm{Hw} \operatorname{transpose}(J_4) \operatorname{transpose}(\mathrm{gv})'}
      - {tex: '\mathrm{gu} \left(J_4 + \operatorname{transpose}(J_4)\right) \mathrm{Hw} \operatorname{transpose}(J_4) \operatorname{transpose}(\mathrm{gv})'}
      - {tex: '\begin{pmatrix} 0 \end{pmatrix}'}
  - id: jacobi-index-form
    kind: jacobi-identity
    text: "Therefore [u, [v, w]] + [v, [w, u]] + [w, [u, v]] = 0, for the bracket [u, v] = u_i J_ij v_j"
    note: "The same identity with the bracket given by its structure matrix J over eta = (q1, q2, p1, p2)."
    functions: [u, v, w]
    structure: [[0, 0, 1, 0], [0, 0, 0, 1], [-1, 0, 0, 0], [0, -1, 0, 0]]
    variables: [q1, q2, p1, p2]
  - id: product-rule
    kind: identity
    text: "[f, gh] = g[f, h] + [f, g]h"
    lhs: {tex: '\{f, gh\}'}
    rhs: {tex: 'g\{f, h\} + \{f, g\} h'}
  - id: product-rule-long-way
    kind: derivation
    text: >-
      [f, gh] = df/dqi d(gh)/dpi - df/dpi d(gh)/dqi = df/dqi (dg/dpi h + g dh/dpi) - df/dpi (g dh/dqi + dg/dqi h)
      = df/dqi dg/dpi h - df/dpi dg/dqi h + g df/dqi dh/dpi - g df/dpi dh/dqi = [f, g]h + g[f, h]
    note: >-
      The sums over i are written out for i = 1, 2. Can stay numeric at the default --timeout 60 on a busy machine: sampling
      the generic functions of the first steps uses up the claim's symbolic budget (half the timeout, shared by all steps)
      before the last two steps are tried; every step is proved by expand when there is time (a harness gap, reported).
    steps:
      - {tex: '\{f, gh\}'}
      - {tex: '\frac{\partial f}{\partial q_1}\frac{\partial (gh)}{\partial p_1} - \frac{\partial f}{\partial p_1}\frac{\partial (gh)}{\partial q_1} + \frac{\partial f}{\partial q_2}\frac{\partial (gh)}{\partial p_2} - \frac{\partial f}{\partial p_2}\frac{\partial (gh)}{\partial q_2}'}
      - tex: >-
          \frac{\partial f}{\partial q_1}\left(\frac{\partial g}{\partial p_1} h + g\frac{\partial h}{\partial p_1}\right) - \frac{\partial f}{\partial p_1}\left(g\frac{\partial h}{\partial q_1} + \frac{\partial g}{\partial q_1} h\right)
          + \frac{\partial f}{\partial q_2}\left(\frac{\partial g}{\partial p_2} h + g\frac{\partial h}{\partial p_2}\right) - \frac{\partial f}{\partial p_2}\left(g\frac{\partial h}{\partial q_2} + \frac{\partial g}{\partial q_2} h\right)
      - tex: >-
          \frac{\partial f}{\partial q_1}\frac{\partial g}{\partial p_1} h - \frac{\partial f}{\partial p_1}\frac{\partial g}{\partial q_1} h + g\frac{\partial f}{\partial q_1}\frac{\partial h}{\partial p_1} - g\frac{\partial f}{\partial p_1}\frac{\partial h}{\partial q_1}
          + \frac{\partial f}{\partial q_2}\frac{\partial g}{\partial p_2} h - \frac{\partial f}{\partial p_2}\frac{\partial g}{\partial q_2} h + g\frac{\partial f}{\partial q_2}\frac{\partial h}{\partial p_2} - g\frac{\partial f}{\partial p_2}\frac{\partial h}{\partial q_2}
      - {tex: '\{f, g\} h + g\{f, h\}'}
unchecked:
  - text: "doing this for the other two double Poisson brackets, we get 4 more terms, for a total of 6 ... All the other terms are made of second partials of u or v and disappear in the same manner."
    reason: "the count of terms is prose; the cancellation is checked for the w terms (second-partials-of-w) and the whole identity twice (jacobi, jacobi-index-form)"
