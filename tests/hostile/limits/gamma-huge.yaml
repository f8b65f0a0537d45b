# error: claim 'g'
# error: field 'lhs'
# error: gamma()
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: g, kind: identity, text: a huge gamma, lhs: "gamma(10**8)", rhs: "1"}
