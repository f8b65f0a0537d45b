# An indefinite integral is any antiderivative, not a value: a claim with one was an `error` verdict (no sample
# point gives it a value), and integrate(2*x, x) = x**2 + 5 is as true as = x**2.
# error: an indefinite integral is not a value
# error: claim 'antiderivative'
# error: field 'lhs'
# error: diff(F, x) = f
source: {document: tests, chapter: 0, problem: invalid, page: 1}
symbols:
  x: real
claims:
  - id: antiderivative
    kind: identity
    text: "the integral of 2x dx is x^2"
    lhs: "integrate(2*x, x)"
    rhs: "x**2"
