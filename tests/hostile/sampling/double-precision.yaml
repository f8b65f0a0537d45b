# Issue 11 item 3: the double-precision screen accepts a point only when its sides clearly agree. Claims
# that double precision gets wrong (an underflow to 0, a cancellation between huge terms, a difference below
# double's reach but above the tolerance) must still be refuted by mpmath; the true ones still proved.
source: {document: tests, chapter: 0, problem: hostile-double-precision, page: 1}
symbols:
  x: real
  y: real
  a: positive
claims:
  - id: off-by-a-millionth
    kind: identity
    text: "x (1 + 10^-6) = x (false, by a relative 1e-6: below double's screen margin, above the tolerance)"
    lhs: "x*(1 + 10**-6)"
    rhs: "x"
    test: {verdict: refuted}
  - id: underflow-to-zero
    kind: identity
    text: "2 e^(-800 - x^2) = e^(-800 - x^2) (false; both sides underflow to 0.0 in double precision)"
    lhs: "2*exp(-800 - x**2)"
    rhs: "exp(-800 - x**2)"
    test: {verdict: refuted}
  - id: huge-terms-cancel
    kind: identity
    text: "10^20 (1 + y)^2 - 10^20 (y^2 + 2 y + 1) + 2 x = x (false; double precision loses x in the huge terms)"
    lhs: "10**20*(1 + y)**2 - 10**20*(y**2 + 2*y + 1) + 2*x"
    rhs: "x"
    test: {verdict: refuted}
  - id: integral-true
    kind: identity
    text: "the integral of y e^(-y) from 0 to a is 1 - (1 + a) e^(-a)"
    lhs: "integrate(y*exp(-y), (y, 0, a))"
    rhs: "1 - (1 + a)*exp(-a)"
    test: {verdict: proved}
  - id: integral-off-by-a-millionth
    kind: identity
    text: "the same integral, times 1 + 10^-6 (false)"
    lhs: "integrate(y*exp(-y), (y, 0, a))"
    rhs: "(1 + 10**-6)*(1 - (1 + a)*exp(-a))"
    test: {verdict: refuted}
  - id: polynomial-true
    kind: identity
    text: "(x + y)^2 = x^2 + 2 x y + y^2 (both backends' quick pass proves it)"
    lhs: "(x + y)**2"
    rhs: "x**2 + 2*x*y + y**2"
    test: {verdict: proved}
