source: {document: tests, chapter: 0, problem: tensor-identity, page: 1}
claims:
  - id: eps-delta
    kind: tensor-identity
    text: eps_ijk eps_imn = delta_jm delta_kn - delta_jn delta_km
    indices: [i, j, k, m, n]
    lhs: "eps(i, j, k)*eps(i, m, n)"
    rhs: "delta(j, m)*delta(k, n) - delta(j, n)*delta(k, m)"
    test: {verdict: proved}
  - id: eps-delta-wrong-sign
    kind: tensor-identity
    text: eps_ijk eps_imn = delta_jn delta_km - delta_jm delta_kn (false)
    indices: [i, j, k, m, n]
    lhs: "eps(i, j, k)*eps(i, m, n)"
    rhs: "delta(j, n)*delta(k, m) - delta(j, m)*delta(k, n)"
    test: {verdict: refuted, counterexample: [j, k, m, n]}
  - id: double-contraction
    kind: tensor-identity
    text: eps_ijk eps_ijk = 6
    indices: [i, j, k]
    lhs: "eps(i, j, k)*eps(i, j, k)"
    rhs: 6
    test: {verdict: proved}
  - id: trace-2d
    kind: tensor-identity
    text: delta_ii = 2 in two dimensions
    indices: [i]
    dim: 2
    lhs: "delta(i, i)"
    rhs: 2
    test: {verdict: proved}
  - id: delta-squared-is-a-trace
    kind: tensor-identity
    text: "delta_ij delta_ij = 3 (SymPy wrote the product delta_ij, whose i and j then looked free: the claim was refused)"
    indices: [i, j]
    lhs: "delta(i, j)*delta(i, j)"
    rhs: "3"
    test: {verdict: proved}
  - id: delta-squared-wrong
    kind: tensor-identity
    text: "delta_ij delta_ij = 1 (false)"
    indices: [i, j]
    lhs: "delta(i, j)*delta(i, j)"
    rhs: "1"
    test: {verdict: refuted}
