# error: field 'symbols.theta'
# error: theta has no dimension
source: {document: tests, chapter: 0, problem: x, page: 1}
dimensions: true
symbols:
  m: {positive: true, dimension: M}
coordinates: [theta]
claims:
  - {id: c, kind: identity, text: m = m, lhs: m, rhs: m}
