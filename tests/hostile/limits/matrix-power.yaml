# error: claim 'm'
# error: field 'lhs'
# error: matrix power
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {a: real, b: real, c: real, d: real}
claims:
  - {id: m, kind: identity, text: a matrix power, lhs: "[[a, b], [c, d]]**1000", rhs: "[[a, b], [c, d]]"}
