# error: claim 'a'
# error: field 'kind'
# error: unknown kind
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: a, kind: [identity], text: a list as the kind, lhs: x, rhs: x}
