# Issue 10 items 1 and 9: true claims with bound variables stay proved: a bound variable still reaches a
# given definition and a bare generic function of its name, and a two-sided limit that exists is taken.
source: {document: tests, chapter: 0, problem: hostile-bound-variables-true, page: 1}
symbols:
  x: positive
  a: real
  C: positive
  k: positive
  f: {function: [x]}
claims:
  - id: integral-over-positive-range
    kind: identity
    text: "the integral of |x| over [0, 1] is 1/2"
    lhs: "integrate(Abs(x), (x, 0, 1))"
    rhs: "1/2"
    test: {verdict: proved}
  - id: given-reaches-bound-variable
    kind: identity
    text: "a given in x, integrated over x in [-1, 1]"
    given: {V: "x**2 + a"}
    lhs: "integrate(V, (x, -1, 1))"
    rhs: "2/3 + 2*a"
    test: {verdict: proved}
  - id: generic-function-reaches-bound-variable
    kind: identity
    text: "the integral of f' over [0, 1] is f(1) - f(0)"
    lhs: "integrate(diff(f, x), (x, 0, 1))"
    rhs: "f(1) - f(0)"
    test: {verdict: proved}
  - id: two-sided-limit
    kind: identity
    text: "(sqrt(k + 4C) - sqrt(k + C))/C tends to 3/(2 sqrt(k)) as C -> 0 (from both sides)"
    given: {W: "sqrt(k + 4*C) - sqrt(k + C)"}
    lhs: "limit(W/C, C, 0)"
    rhs: "3/(2*sqrt(k))"
    test: {verdict: proved}
  - id: one-sided-limit
    kind: identity
    text: "|x|/x tends to -1 from below"
    lhs: 'limit(Abs(a)/a, a, 0, "-")'
    rhs: -1
    test: {verdict: proved}
  - id: sum-with-positive-range
    kind: identity
    text: "the sum of 1/2**n for n >= 1 is 1"
    lhs: "Sum(1/2**n, (n, 1, oo))"
    rhs: 1
    test: {verdict: proved}
