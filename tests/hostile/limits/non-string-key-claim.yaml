# error: claim 'k'
# error: 3
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: k, kind: identity, text: a number as a key, lhs: x, rhs: x, 3: x}
