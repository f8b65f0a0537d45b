# error: claim 'm'
# error: field 'lhs'
# error: mixes matrices and scalar entries
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: m, kind: identity, text: a matrix as an entry, lhs: ["[1, 2]", x], rhs: [1, x]}
