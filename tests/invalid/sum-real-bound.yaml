# A sum to a real bound has no meaning as written; SymPy's Karr convention gives it one (Sum(1, (k, 1, r)) = r),
# under which both backends and the numeric evaluation proved this claim, false at r = 2.5 (the sum is 2).
# error: the bounds of a sum are integers, and r is not known to be one
# error: claim 'count-to-real'
# error: field 'lhs'
# error: declare the symbols of its bounds integer
source: {document: tests, chapter: 0, problem: invalid, page: 1}
symbols:
  r: positive
claims:
  - id: count-to-real
    kind: identity
    text: "the sum of 1 from k = 1 to r is r"
    lhs: "Sum(1, (k, 1, r))"
    rhs: r
