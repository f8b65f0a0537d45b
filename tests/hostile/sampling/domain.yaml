# Issue 10 item 3: claims that fail only outside the default sampling ranges. `test` is the verdict.
source: {document: tests, chapter: 0, problem: hostile-domain, page: 1}
symbols:
  x: real
  w: {real: true, range: [-1, 1]}
  n: integer
  m: {integer: true, positive: true}
claims:
  - id: true-only-below-seven
    kind: identity
    text: "|x - 7| + x = 7, false for every x > 7"
    lhs: "Abs(x - 7) + x"
    rhs: 7
    test: {verdict: refuted, counterexample: [x]}
  - id: range-is-a-hard-bound
    kind: identity
    text: "|w - 7| + w = 7 holds on the declared range [-1, 1]"
    lhs: "Abs(w - 7) + w"
    rhs: 7
    test: {verdict: numeric}
  - id: product-of-eleven-consecutive
    kind: identity
    text: "n (n^2-1) ... (n^2-25) = 0 for every integer n (false for |n| > 5)"
    lhs: "n*(n**2 - 1)*(n**2 - 4)*(n**2 - 9)*(n**2 - 16)*(n**2 - 25)"
    rhs: 0
    test: {verdict: refuted, counterexample: [n]}
  - id: near-a-pole
    kind: identity
    text: "false only within 1e-6 of the pole x = 1/3"
    lhs: "Abs(1/(x - 1/3)) + Abs(Abs(1/(x - 1/3)) - 10**6)"
    rhs: "10**6"
    test: {verdict: refuted, counterexample: [x]}
  - id: positive-integer-is-positive
    kind: identity
    text: "sqrt(m^2) = m for a positive integer m (samples must respect the flag)"
    lhs: "sqrt(m**2)"
    rhs: m
    test: {verdict: proved}
