# error: field 'symbols.k'
# error: k has no dimension, and the file declares dimensions
source: {document: tests, chapter: 0, problem: x, page: 1}
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: positive
claims:
  - {id: c, kind: identity, text: k = k, lhs: k, rhs: k}
