# Issue 10 item 6: a disagreement counts only once its digits are stable as the precision rises.
source: {document: tests, chapter: 0, problem: hostile-precision, page: 1}
symbols:
  y: real
claims:
  - id: cosh-sinh-140
    kind: identity
    text: "cosh(140)^2 - sinh(140)^2 = 1"
    lhs: "cosh(140)**2 - sinh(140)**2"
    rhs: 1
    test: {verdict: proved}
  - id: cosh-sinh-140-wrong
    kind: identity
    text: "cosh(140)^2 - sinh(140)^2 = 2 (false)"
    lhs: "cosh(140)**2 - sinh(140)**2"
    rhs: 2
    test: {verdict: refuted}
  - id: huge-cancellation
    kind: identity
    text: "(y + 1e40)^2 - (y - 1e40)^2 = 4e40 y"
    lhs: "(y + 1e40)**2 - (y - 1e40)**2"
    rhs: "4e40*y"
    test: {verdict: proved}
  - id: huge-cancellation-wrong
    kind: identity
    text: "(y + 1e40)^2 - (y - 1e40)^2 = 3e40 y (false)"
    lhs: "(y + 1e40)**2 - (y - 1e40)**2"
    rhs: "3e40*y"
    test: {verdict: refuted}
  - id: nested-cancellation
    kind: identity
    text: "exp(y) (cosh(140)^2 - sinh(140)^2) = exp(y): the cancellation inside one term"
    lhs: "exp(y)*(cosh(140)**2 - sinh(140)**2)"
    rhs: "exp(y)"
    test: {verdict: proved}
