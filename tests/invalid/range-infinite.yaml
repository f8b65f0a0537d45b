# error: range [-inf, inf] is not finite
# error: symbols.x
source: {document: tests, chapter: 0, problem: invalid, page: 1}
symbols:
  x: {real: true, range: [-.inf, .inf]}
claims:
  - id: c
    kind: identity
    text: x = x
    lhs: x
    rhs: "x + 0"
