# error: recursive-alias.yaml
# error: recursive alias
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: r, kind: identity, text: a recursive alias, lhs: &r [*r], rhs: x}
