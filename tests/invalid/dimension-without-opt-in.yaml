# error: field 'symbols.m.dimension'
# error: m declares a dimension, and the file does not declare dimensions
# error: hint: add 'dimensions: true'
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols:
  m: {positive: true, dimension: M}
claims:
  - {id: c, kind: identity, text: m = m, lhs: m, rhs: m}
