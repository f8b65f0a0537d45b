# error: field 'symbols.v.dimension'
# error: 'L + T' is not a dimension
# error: hint: a dimension is a product of powers of M, L, T, Q, Theta, or 1
source: {document: tests, chapter: 0, problem: x, page: 1}
dimensions: true
symbols:
  v: {real: true, dimension: "L + T"}
claims:
  - {id: c, kind: identity, text: v = v, lhs: v, rhs: v}
