# Issue 10 item 1: subs(f, x, value) replaces the problem's x, so f was built under x's assumptions;
# a value outside them is refused (with x: positive, Abs(x) is x, and subs(Abs(x), x, -1) was -1).
# error: field 'lhs'
# error: declared positive
source: {document: tests, chapter: 0, problem: hostile-subs, page: 1}
symbols:
  x: positive
claims:
  - id: abs-at-minus-one
    kind: identity
    text: "|x| at x = -1 is -1 (false: it is 1)"
    lhs: "subs(Abs(x), x, -1)"
    rhs: -1
