# Issue 10 item 6, checked by sampling alone (no backend): a cancellation inside one term is invisible to the
# noise estimate of its side. A difference that shrinks as fast as the precision rises is a rounding residue, not
# a counterexample; an exact zero that mpmath computes as 0 at every precision it tries is no counterexample
# either (SymPy's evalf, which raises its precision until its digits are right, cannot certify it).
source: {document: tests, chapter: 0, problem: hostile-residue, page: 1}
symbols:
  y: real
claims:
  - id: residue-inside-a-term
    kind: identity
    text: "the limit of t + exp(y) (1 - sin(y)^2 - cos(y)^2) at t = 0 is 0: a rounding residue inside one term (10.17)"
    lhs: "limit(t + exp(y)*(1 - sin(y)**2 - cos(y)**2), t, 0)"
    rhs: 0
    test: {verdict: numeric}
  - id: zero-lost-inside-a-term
    kind: identity
    text: "y (cosh(1000 y)^2 - sinh(1000 y)^2) = y: the bracket is 1, computed as 0 below 870 digits where y > 2"
    lhs: "y*(cosh(1000*y)**2 - sinh(1000*y)**2)"
    rhs: y
    test: {verdict: [inconclusive, numeric]}
