# error: field 'symbols.v.dimension'
# error: 'K/T' is not a dimension: undeclared name 'K'
# error: hint: a dimension is a product of powers of M, L, T, Q, Theta
source: {document: tests, chapter: 0, problem: x, page: 1}
dimensions: true
symbols:
  v: {real: true, dimension: "K/T"}
claims:
  - {id: c, kind: identity, text: v = v, lhs: v, rhs: v}
