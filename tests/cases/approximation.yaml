# Test cases: each claim's `test` says what the harness must conclude (popped before loading).
source: {document: tests, chapter: 0, problem: approximation, page: 1}
symbols:
  x: real
  e: real
  a: real
  b: real
  g: positive
  l: positive
  theta: real
  me: positive
  mf: positive
  vp: positive
  r: positive
  r0: positive
  s: nonnegative
  h: positive
  n: {integer: true, range: [0, 6]}
  U: {function: [r]}
claims:
  - id: sine-order-2
    kind: approximation
    text: sin x ~ x through order 2 (the first term left out is -x^3/6)
    lhs: "sin(x)"
    rhs: x
    small: x
    order: 2
    test: {verdict: proved}
  - id: sine-order-3
    kind: approximation
    text: sin x ~ x through order 3 (false, the x^3 coefficient is -1/6)
    lhs: "sin(x)"
    rhs: x
    small: x
    order: 3
    test: {verdict: refuted}
  - id: cosine-order-3
    kind: approximation
    text: cos x ~ 1 - x^2/2 through order 3 (the cubic term of cos vanishes)
    lhs: "cos(x)"
    rhs: "1 - x**2/2"
    small: x
    order: 3
    test: {verdict: proved}
  - id: cosine-order-4
    kind: approximation
    text: cos x ~ 1 - x^2/2 through order 4 (false, x^4/24 is left out)
    lhs: "cos(x)"
    rhs: "1 - x**2/2"
    small: x
    order: 4
    test: {verdict: refuted}
  - id: root-order-1
    kind: approximation
    text: sqrt(1 + e) ~ 1 + e/2 through order 1
    lhs: "sqrt(1 + e)"
    rhs: "1 + e/2"
    small: e
    order: 1
    test: {verdict: proved}
  - id: root-order-2
    kind: approximation
    text: sqrt(1 + e) ~ 1 + e/2 through order 2 (false, -e^2/8 is left out)
    lhs: "sqrt(1 + e)"
    rhs: "1 + e/2"
    small: e
    order: 2
    test: {verdict: refuted}
  - id: root-order-0-wrong-constant
    kind: approximation
    text: sqrt(1 + e) ~ 2 to order 0 (false already at order 0)
    lhs: "sqrt(1 + e)"
    rhs: 2
    small: e
    order: 0
    test: {verdict: refuted}
  - id: pendulum-small-angle
    kind: approximation
    text: the pendulum's potential m g l (1 - cos theta) ~ g l theta^2/2 per unit mass, through order 3
    lhs: "g*l*(1 - cos(theta))"
    rhs: "g*l*theta**2/2"
    small: theta
    order: 3
    test: {verdict: proved}
  - id: pendulum-small-angle-wrong-factor
    kind: approximation
    text: g l (1 - cos theta) ~ g l theta^2 (false, the factor 1/2 is lost; the counterexample names g and l)
    lhs: "g*l*(1 - cos(theta))"
    rhs: "g*l*theta**2"
    small: theta
    order: 2
    test: {verdict: refuted, counterexample: [g, l]}
  - id: log-about-one
    kind: approximation
    text: log r ~ (r - 1) - (r - 1)^2/2 about r = 1, through order 2
    lhs: "log(r)"
    rhs: "(r - 1) - (r - 1)**2/2"
    small: r
    at: 1
    order: 2
    test: {verdict: proved}
  - id: log-about-one-order-3
    kind: approximation
    text: log r ~ (r - 1) - (r - 1)^2/2 about r = 1, through order 3 (false, (r - 1)^3/3 is left out)
    lhs: "log(r)"
    rhs: "(r - 1) - (r - 1)**2/2"
    small: r
    at: 1
    order: 3
    test: {verdict: refuted}
  - id: taylor-generic-function
    kind: approximation
    text: U(r) ~ U(r0) + (r - r0) U'(r0) + (r - r0)^2 U''(r0)/2 about r0, through order 2, for every U
    lhs: "U(r)"
    rhs: "U(r0) + (r - r0)*subs(diff(U(u), u), u, r0) + (r - r0)**2/2*subs(diff(U(u), u, 2), u, r0)"
    small: r
    at: r0
    order: 2
    test: {verdict: proved}
  - id: taylor-generic-function-wrong
    kind: approximation
    text: U(r) ~ U(r0) + (r - r0) U'(r0) + (r - r0)^2 U''(r0) (false, the 1/2 of the second order is lost)
    lhs: "U(r)"
    rhs: "U(r0) + (r - r0)*subs(diff(U(u), u), u, r0) + (r - r0)**2*subs(diff(U(u), u, 2), u, r0)"
    small: r
    at: r0
    order: 2
    test: {verdict: refuted, functions: true}
  - id: coefficient-vanishing-for-one-value
    kind: approximation
    text: exp(a x) ~ 1 + x through order 1 (false; the x coefficient a - 1 vanishes only at a = 1)
    lhs: "exp(a*x)"
    rhs: "1 + x"
    small: x
    order: 1
    test: {verdict: refuted, counterexample: [a]}
  - id: coefficient-vanishing-given
    kind: approximation
    text: exp(a x) ~ 1 + x through order 1, with a = 1 given (the value the false case lacks)
    lhs: "exp(a*x)"
    rhs: "1 + x"
    small: x
    order: 1
    given: {a: 1}
    test: {verdict: proved}
  - id: sides-singular-at-the-point
    kind: approximation
    text: >-
      v' ln((me + mf)/me) - 60 g mf/(me + mf) ~ v' ln(mf/me) - 60 g for me << mf, to order 0: each side is
      infinite at me = 0, their difference tends to 0
    lhs: "vp*log((me + mf)/me) - 60*g*mf/(me + mf)"
    rhs: "vp*log(mf/me) - 60*g"
    small: me
    order: 0
    test: {verdict: proved}
  - id: sides-singular-at-the-point-order-1
    kind: approximation
    text: the same to order 1 (false, the difference is (v' + 60 g) me/mf + O(me^2))
    lhs: "vp*log((me + mf)/me) - 60*g*mf/(me + mf)"
    rhs: "vp*log(mf/me) - 60*g"
    small: me
    order: 1
    test: {verdict: refuted, counterexample: [vp, g, mf]}
  - id: not-smooth-enough
    kind: approximation
    text: s^(3/2) ~ 0 through order 1 (false; its coefficients of orders 0 and 1 vanish, its second derivative is infinite at 0)
    lhs: "s**(3/2)"
    rhs: 0
    small: s
    order: 1
    test: {verdict: inconclusive}
  - id: log-factor-not-smooth
    kind: approximation
    text: h^2 ln h ~ 0 through order 1 (false; its coefficients of orders 0 and 1 are limits, 0, and h^2 ln h is not O(h^2))
    lhs: "h**2*log(h)"
    rhs: 0
    small: h
    order: 1
    test: {verdict: inconclusive}
  - id: abs-order-0
    kind: approximation
    text: "|x| = O(x): |x| ~ 0 to order 0"
    lhs: "Abs(x)"
    rhs: 0
    small: x
    order: 0
    test: {verdict: proved}
  - id: abs-order-1
    kind: approximation
    text: "|x| = O(x^2) (false; |x|'s first derivative sign(x) is 0 at x = 0 by substitution, and not continuous there)"
    lhs: "Abs(x)"
    rhs: 0
    small: x
    order: 1
    test: {verdict: inconclusive}
  - id: order-too-low-is-no-error
    kind: approximation
    text: sin x ~ x through order 0 (true; the claim says nothing of the terms after order 0)
    lhs: "sin(x)"
    rhs: x
    small: x
    order: 0
    test: {verdict: proved}
  - id: binomial-series-in-b
    kind: approximation
    text: (1 + b)^n ~ 1 + n b + n (n - 1) b^2/2 through order 2, for integer n
    lhs: "(1 + b)**n"
    rhs: "1 + n*b + n*(n - 1)*b**2/2"
    small: b
    order: 2
    test: {verdict: proved}
  - id: sinc-by-a-limit
    kind: approximation
    text: sin(x)/x ~ 1 - x^2/6 through order 3 (the left side is 0/0 at x = 0; its coefficients are limits)
    lhs: "sin(x)/x"
    rhs: "1 - x**2/6"
    small: x
    order: 3
    test: {verdict: proved}
  - id: sinc-by-a-limit-order-4
    kind: approximation
    text: sin(x)/x ~ 1 - x^2/6 through order 4 (false, x^4/120 is left out)
    lhs: "sin(x)/x"
    rhs: "1 - x**2/6"
    small: x
    order: 4
    test: {verdict: refuted}
  - id: sign-is-not-smooth
    kind: approximation
    text: "sign(x) ~ 0 to order 0 (false; sign(0) = 0, but sign jumps at 0: no Taylor coefficient decides it)"
    lhs: "sign(x)"
    rhs: 0
    small: x
    order: 0
    test: {verdict: inconclusive}
