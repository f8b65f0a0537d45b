# error: claim 'a'
# error: 'consequence' is required
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - id: a
    kind: identity
    text: x = 2x
    expect: false
    erratum: the factor 2 is spurious
    lhs: x
    rhs: 2*x
