# Issue 10 item 1: a bound variable is a fresh symbol; its assumptions come from its range only.
# Each claim is false; `test` is what the harness must conclude (popped before loading).
source: {document: tests, chapter: 0, problem: hostile-bound-variables, page: 1}
symbols:
  x: positive
  n: {integer: true, positive: true}
  y: real
  C: positive
  f: {function: [x]}
claims:
  - id: integral-of-abs
    kind: identity
    text: "the integral of |x| over [-1, 1] is 0 (false: it is 1)"
    lhs: "integrate(Abs(x), (x, -1, 1))"
    rhs: 0
    test: {verdict: refuted}
  - id: integral-of-sign-through-given
    kind: identity
    text: "a given that uses x, integrated over x in [-1, 1] (false: the integral of sign is 0)"
    given: {V: "sign(x)"}
    lhs: "integrate(V, (x, -1, 1))"
    rhs: 2
    test: {verdict: refuted}
  - id: sum-over-negative-n
    kind: identity
    text: "the sum of |n| for n from -2 to 2 is 0 (false: it is 6)"
    lhs: "Sum(Abs(n), (n, -2, 2))"
    rhs: 0
    test: {verdict: refuted}
  - id: limit-from-below
    kind: identity
    text: "sqrt(x**2)/x tends to 1 at 0 (false: the limit does not exist)"
    lhs: "limit(sqrt(x**2)/x, x, 0)"
    rhs: 1
    test: {verdict: not-proved}
  - id: where-condition-leaks
    kind: identity
    text: "with y > 0, the integral of |y| over [-1, 1] is 0 (false: it is 1)"
    where: ["y > 0"]
    lhs: "integrate(Abs(y), (y, -1, 1))"
    rhs: 0
    test: {verdict: refuted}
