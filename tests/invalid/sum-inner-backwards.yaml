# An inner range from k to 2 runs backwards for k > 3, where Karr's convention gives the inner sum a negative
# value instead of the empty 0.
# error: the sum over j from k to 2 runs backwards for some values of k
# error: claim 'inner'
source: {document: tests, chapter: 0, problem: invalid, page: 1}
symbols:
  n: {integer: true, positive: true}
claims:
  - id: inner
    kind: identity
    text: "a double sum whose inner range may run backwards"
    lhs: "Sum(Sum(1, (j, k, 2)), (k, 0, n))"
    rhs: "3"
