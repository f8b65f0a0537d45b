# error: claim 'e'
# error: field 'lhs'
# error: empty
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: e, kind: identity, text: an empty matrix, lhs: "[]", rhs: "[]"}
