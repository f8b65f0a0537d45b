# error: claim 'f'
# error: field 'rhs'
# error: too large
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: f, kind: identity, text: a huge literal, lhs: "x", rhs: "1e100000000"}
