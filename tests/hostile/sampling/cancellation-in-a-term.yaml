# Issue 10 item 6: a cancellation inside one term (a denominator) loses every digit of that side, while the
# other side's size makes the difference look stable: each side must keep its own digits before it counts.
source: {document: tests, chapter: 0, problem: hostile-cancellation-in-a-term, page: 1}
symbols:
  a: real
  b: real
  c: real
  d: real
claims:
  - id: matrix-exponential-inverse
    kind: identity
    text: "A^-1 = e^-B for A = e^B, B a general 2x2 matrix (Goldstein 4.10; refuted at d = -1000 before)"
    given:
      B: "Matrix([[a, b], [c, d]])"
    lhs: "inv(exp(B))"
    rhs: "exp(-B)"
    test: {verdict: [numeric, proved]}
  - id: matrix-exponential-inverse-wrong
    kind: identity
    text: "A^-1 = e^B (false)"
    given:
      B: "Matrix([[a, b], [c, d]])"
    lhs: "inv(exp(B))"
    rhs: "exp(B)"
    test: {verdict: refuted}
