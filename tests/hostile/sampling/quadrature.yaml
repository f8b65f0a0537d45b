# Issue 10 item 7: a quadrature that misses a narrow peak is no counterexample (over an infinite interval its
# error estimate is as large as its value); over a finite interval the adaptive pieces can look converged, and
# then the symbolic ladder still runs: a symbolic 0 against such a sample is a conflict, never a refutation.
# Such a quadrature's value also changes from 50 to 100 digits, so that its points do not settle at all: no
# valid sample, and the claim may end inconclusive (an honest verdict) when the ladder cannot prove it in time.
source: {document: tests, chapter: 0, problem: hostile-quadrature, page: 1}
symbols:
  x: real
  c: {real: true, range: [-1, 1]}
claims:
  - id: narrow-gaussian
    kind: identity
    text: "a normal density of width 1e-8 integrates to 1"
    given: {s: "1e-8"}
    lhs: "integrate(exp(-(x - c)**2/(2*s**2))/(sqrt(2*pi)*s), (x, -oo, oo))"
    rhs: 1
    test: {verdict: [proved, numeric]}
  - id: narrow-gaussian-finite
    kind: identity
    text: "a normal density of width 1e-8 integrated over [-2, 2]"
    given: {s: "1e-8"}
    lhs: "integrate(exp(-(x - c)**2/(2*s**2))/(sqrt(2*pi)*s), (x, -2, 2))"
    rhs: "(erf((2 - c)/(sqrt(2)*s)) + erf((2 + c)/(sqrt(2)*s)))/2"
    test: {verdict: [proved, numeric, conflict, inconclusive]}
  - id: gaussian-wrong
    kind: identity
    text: "a normal density of width 1 integrates to 2 (false)"
    lhs: "integrate(exp(-(x - c)**2/2)/sqrt(2*pi), (x, -oo, oo))"
    rhs: 2
    test: {verdict: refuted}
