# error: claim 'a'
# error: field 'consequence'
# error: 'typo' is not one of ['result', 'step', 'rounding']
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - id: a
    kind: identity
    text: x = 2x
    expect: false
    erratum: the factor 2 is spurious
    consequence: typo
    lhs: x
    rhs: 2*x
