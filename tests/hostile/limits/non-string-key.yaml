# error: non-string-key.yaml
# error: 1
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
1: x
claims:
  - {id: k, kind: identity, text: a number as a key, lhs: x, rhs: x}
