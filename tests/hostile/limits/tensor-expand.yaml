# error: claim 't'
# error: field 'lhs'
# error: terms
source: {document: tests, chapter: 0, problem: x, page: 1}
claims:
  - id: t
    kind: tensor-identity
    text: an expansion too large
    indices: [i, j, k]
    lhs: "eps(i, j, k) * (i + j + k + 1)**400"
    rhs: "eps(i, j, k)"
