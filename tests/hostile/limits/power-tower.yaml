# error: claim 'p'
# error: field 'lhs'
# error: too large
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: p, kind: identity, text: a power tower, lhs: "(((2**1000)**1000)**1000)**1000", rhs: "x"}
