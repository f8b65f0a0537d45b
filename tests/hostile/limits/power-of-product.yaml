# error: claim 'p'
# error: field 'lhs'
# error: too large
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: p, kind: identity, text: a power of a product, lhs: "((3*sqrt(2)*x)**1000)**1000", rhs: "x"}
