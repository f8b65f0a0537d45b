# Sums as written: Sum(f, (k, a, b)) runs over the integers a <= k <= b, the empty sum at b = a - 1. A point
# where a range runs backwards (b < a - 1) is outside the claim's domain, as a pole is: SymPy's Karr convention
# gives such a sum a value of its own (Sum(1, (k, 1, -3)) = -3), and so did the numeric evaluation.
source: {document: tests, chapter: 0, problem: sum, page: 1}
symbols:
  n: integer
  m: {integer: true, positive: true}
  x: real
claims:
  - id: count
    kind: identity
    text: "the sum of 1 from 1 to n is n, for every n where the sum is defined (n >= 0)"
    lhs: "Sum(1, (k, 1, n))"
    rhs: "n"
    test: {verdict: proved}
  - id: count-as-absolute-value
    kind: identity
    text: "the sum of 1 from 1 to n is |n| where it is defined; Karr's convention made it -3 at n = -3, a false counterexample"
    lhs: "Sum(1, (k, 1, n))"
    rhs: "Abs(n)"
    test: {verdict: numeric}
  - id: empty-sum-is-zero
    kind: identity
    text: "the sum of k from 0 to n is not n^2: at n = -1 the sum is empty (0)"
    lhs: "Sum(k, (k, 0, n))"
    rhs: "n**2"
    test: {verdict: refuted, counterexample: [n]}
  - id: squares-up-to-m-minus-one
    kind: identity
    text: "the sum of k^2 from 0 to m - 1 (m >= 1) is (m - 1) m (2m - 1)/6"
    lhs: "Sum(k**2, (k, 0, m - 1))"
    rhs: "(m - 1)*m*(2*m - 1)/6"
    test: {verdict: proved}
  - id: triangle
    kind: identity
    text: "a double sum whose inner bound is the outer variable: (m + 1)(m + 2)/2 pairs 0 <= j <= k <= m"
    lhs: "Sum(Sum(1, (j, 0, k)), (k, 0, m))"
    rhs: "(m + 1)*(m + 2)/2"
    test: {verdict: proved}
  - id: triangle-wrong
    kind: identity
    text: "the same, claimed (m + 1)^2"
    lhs: "Sum(Sum(x, (j, 0, k)), (k, 0, m))"
    rhs: "x*(m + 1)**2"
    test: {verdict: refuted, counterexample: [m]}
  - id: geometric
    kind: identity
    text: "the finite geometric series; at x = 1 the right side is 0/0, where evalf(subs=...) made a number of no digits
      of it (1048576), a confirmed counterexample that Maxima's proof then met as a conflict"
    lhs: "Sum(x**k, (k, 0, m - 1))"
    rhs: "(1 - x**m)/(1 - x)"
    test: {verdict: proved}
