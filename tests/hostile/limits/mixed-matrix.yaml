# error: claim 'm'
# error: field 'rhs'
# error: mixes
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: m, kind: identity, text: rows and entries mixed, lhs: [[1, 2], [3, 4]], rhs: [[1, 2], 3]}
