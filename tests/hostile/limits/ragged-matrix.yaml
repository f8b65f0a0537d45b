# error: claim 'r'
# error: field 'lhs'
# error: rows
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: r, kind: identity, text: a ragged matrix, lhs: [[1, 2], [3]], rhs: [[1, 2], [3, 4]]}
