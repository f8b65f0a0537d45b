# Test cases: each claim's `test` says what the harness must conclude (popped before loading).
source: {document: tests, chapter: 0, problem: identity, page: 1}
symbols:
  x: real
  y: real
  a: real
  b: real
  r: positive
  n: {integer: true, range: [0, 6]}
  f: {function: [x]}
  g: {function: [x]}
  h: {function: [x, y]}
  F: {function: [q, t]}
  T: {function: [q, q_dot, t]}
coordinates: [q]
claims:
  - id: pythagoras
    kind: identity
    text: sin^2 + cos^2 = 1
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: 1
    test: {verdict: proved}
  - id: binomial-wrong
    kind: identity
    text: (a+b)^2 = a^2 + b^2
    lhs: "(a + b)**2"
    rhs: "a**2 + b**2"
    test: {verdict: refuted, counterexample: [a, b]}
  - id: product-rule
    kind: identity
    text: (fg)' = f'g + fg' for every f, g
    lhs: "diff(f(x)*g(x), x)"
    rhs: "diff(f, x)*g + f*diff(g, x)"
    test: {verdict: proved}
  - id: square-rule-wrong
    kind: identity
    text: (f^2)' = 2 f' for every f (false)
    lhs: "diff(f**2, x)"
    rhs: "2*diff(f, x)"
    test: {verdict: refuted, functions: true}
  - id: mixed-partials
    kind: identity
    text: mixed partial derivatives commute
    lhs: "diff(diff(h, x), y)"
    rhs: "diff(diff(h, y), x)"
    test: {verdict: proved}
  - id: sqrt-of-square-positive
    kind: identity
    text: sqrt(r^2) = r for r > 0
    lhs: "sqrt(r**2)"
    rhs: r
    test: {verdict: proved}
  - id: sqrt-of-square-real
    kind: identity
    text: sqrt(x^2) = x for every real x (false for x < 0)
    lhs: "sqrt(x**2)"
    rhs: x
    test: {verdict: refuted}
  - id: sqrt-of-square-where
    kind: identity
    text: sqrt(x^2) = x where x > 0
    lhs: "sqrt(x**2)"
    rhs: x
    where: ["x > 0"]
    test: {verdict: proved}
  - id: rotation-matrix
    kind: identity
    text: R(a) R(b) = R(a + b)
    lhs: "Matrix([[cos(a), -sin(a)], [sin(a), cos(a)]]) * Matrix([[cos(b), -sin(b)], [sin(b), cos(b)]])"
    rhs: [["cos(a + b)", "-sin(a + b)"], ["sin(a + b)", "cos(a + b)"]]
    test: {verdict: proved}
  - id: rotation-matrix-wrong
    kind: identity
    text: R(a) R(b) = R(a - b) (false)
    lhs: "Matrix([[cos(a), -sin(a)], [sin(a), cos(a)]]) * Matrix([[cos(b), -sin(b)], [sin(b), cos(b)]])"
    rhs: [["cos(a - b)", "-sin(a - b)"], ["sin(a - b)", "cos(a - b)"]]
    test: {verdict: refuted}
  - id: cross-product
    kind: identity
    text: a x (b x c) = b(a.c) - c(a.b) for a sample of vectors
    lhs: "cross([x, y, 1], cross([a, b, 2], [1, x, y]))"
    rhs: "[a, b, 2]*dot([x, y, 1], [1, x, y]) - [1, x, y]*dot([x, y, 1], [a, b, 2])"
    test: {verdict: proved}
  - id: integral-by-parts
    kind: identity
    text: integral of x e^x from 0 to a
    lhs: "integrate(x*exp(x), (x, 0, a))"
    rhs: "(a - 1)*exp(a) + 1"
    test: {verdict: proved}
  - id: gaussian-given
    kind: identity
    text: with omega = sqrt(k/m), omega^2 m = k
    given: {omega: "sqrt(b/r)"}
    lhs: "omega**2 * r"
    rhs: b
    test: {verdict: proved}
  - id: explicit-time-derivative
    kind: identity
    text: "d/dt (dF/dq) = d2F/dt dq + d2F/dq2 q' for F(q, t): diff(., t) is explicit, Dt total"
    lhs: "Dt(diff(F, q))"
    rhs: "diff(diff(F, q), t) + diff(F, q, 2)*q_dot"
    test: {verdict: proved}
  - id: explicit-is-not-total
    kind: identity
    text: "diff(F, t) = Dt(F) for F(q, t) (false: the q' term is missing)"
    lhs: "diff(F, t)"
    rhs: "Dt(F)"
    test: {verdict: refuted, functions: true}
  - id: where-on-a-sum
    kind: identity
    text: "sqrt((t + b)^2) = -(t + b) where t + b < 0: a condition on a sum becomes an assumption"
    where: ["t + b < 0"]
    lhs: "sqrt((t + b)**2)"
    rhs: "-(t + b)"
    test: {verdict: proved}
  - id: kinked-integral
    kind: identity
    text: "the integral of sqrt(1 - |x|) over [-a, a] needs the quadrature split at the kink"
    where: ["a > 0", "a < 1"]
    lhs: "integrate(sqrt(1 - Abs(x)), (x, -a, a))"
    rhs: "4*(1 - (1 - a)**(3/2))/3"
    test: {verdict: proved}
  - id: kink-off-the-bisection-points
    kind: identity
    text: "the integral of |x - a/3| over [0, a] is 5a^2/18: the kink never falls on a midpoint"
    where: ["a > 0"]
    lhs: "integrate(Abs(x - a/3), (x, 0, a))"
    rhs: "5*a**2/18"
    test: {verdict: proved}
  - id: triangle-integral
    kind: identity
    text: "an iterated integral whose inner bound depends on the outer variable: the triangle below y = a - x"
    lhs: "integrate(integrate(x*y, (y, 0, a - x)), (x, 0, a))"
    rhs: "a**4/24"
    test: {verdict: proved}
  - id: triangle-integral-wrong
    kind: identity
    text: "the same integral, with the value of the square"
    lhs: "integrate(integrate(x*y, (y, 0, a - x)), (x, 0, a))"
    rhs: "a**4/4"
    test: {verdict: refuted, counterexample: [a]}
  - id: binomial-theorem
    kind: identity
    text: "the binomial theorem for every n: a sum up to an integer symbol is sampled at every n, not only at 0"
    lhs: "Sum(factorial(n)/(factorial(j)*factorial(n - j))*a**j*b**(n - j), (j, 0, n))"
    rhs: "(a + b)**n"
    test: {verdict: numeric}
  - id: binomial-theorem-wrong
    kind: identity
    text: "the same with factorial(j + 1) for factorial(j): equal at n = 0 only"
    lhs: "Sum(factorial(n)/(factorial(j + 1)*factorial(n - j))*a**j*b**(n - j), (j, 0, n))"
    rhs: "(a + b)**n"
    test: {verdict: refuted, counterexample: [n]}
  - id: matrix-exponential
    kind: identity
    text: "exp of the generator of rotations is the rotation by a"
    lhs: "exp(Matrix([[0, -a], [a, 0]]))"
    rhs: "Matrix([[cos(a), -sin(a)], [sin(a), cos(a)]])"
    test: {verdict: proved}
  - id: matrix-exponential-wrong
    kind: identity
    text: "the same, with the rotation the other way"
    lhs: "exp(Matrix([[0, -a], [a, 0]]))"
    rhs: "Matrix([[cos(a), sin(a)], [-sin(a), cos(a)]])"
    test: {verdict: refuted, counterexample: [a]}
  - id: derivative-at-a-point
    kind: identity
    text: "d/dx f(r) = (x/r) f'(r), r = sqrt(x^2 + y^2), with f' written subs(diff(f(s), s), s, r)"
    given: {r: "sqrt(x**2 + y**2)"}
    lhs: "diff(f(r), x)"
    rhs: "x/r*subs(diff(f(s), s), s, r)"
    test: {verdict: proved}
  - id: derivative-at-a-point-wrong
    kind: identity
    text: "d/dx f(r) = f'(r) (false: the chain-rule factor x/r is missing)"
    given: {r: "sqrt(x**2 + y**2)"}
    lhs: "diff(f(r), x)"
    rhs: "subs(diff(f(s), s), s, r)"
    test: {verdict: refuted, functions: true}
  - id: nielsen-form
    kind: identity
    text: "Nielsen's form: dT'/dq' - 2 dT/dq = d/dt dT/dq' - dT/dq for any T(q, q', t)"
    lhs: "diff(Dt(T), q_dot) - 2*diff(T, q)"
    rhs: "EL(T, q)"
    test: {verdict: proved}
  - id: nielsen-form-wrong
    kind: identity
    text: "dT'/dq' - dT/dq = d/dt dT/dq' - dT/dq (false: the factor 2 is missing)"
    lhs: "diff(Dt(T), q_dot) - diff(T, q)"
    rhs: "EL(T, q)"
    test: {verdict: refuted, functions: true}
  - id: limit-variable-also-free
    kind: identity
    text: "t is free in the first entry and the variable of the limit in the second"
    lhs: ["diff(a*t**2, t)", "limit(a*t**2 + a, t, 0)"]
    rhs: ["2*a*t", "a"]
    test: {verdict: proved}
