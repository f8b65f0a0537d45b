# error: claim 'a'
# error: 'expect' is required
# error: hint: only an erratum (expect: false, with its erratum) has a consequence
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - id: a
    kind: identity
    text: x = x
    consequence: step
    lhs: x
    rhs: x
