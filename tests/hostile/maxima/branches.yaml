# Issue 10 items 2 and 4 (the Maxima half): claims false under the principal branches that Maxima's
# reader or its real-valued strategies used to prove. Run with the Maxima backend alone
# (tests/test_soundness_maxima.py); `test:` says what must come out.
source: {document: tests, chapter: 0, problem: maxima-branches, page: 1}
symbols:
  x: real
  s: positive
  z: complex
  f: {function: [x], complex: true}
  g: {function: [x]}
claims:
  - id: cube-root-of-square
    kind: identity
    text: ((x + 6)^2)^(1/3) = (x + 6)^(2/3) for every real x (false for x < -6)
    lhs: "((x + 6)**2)**(1/3)"
    rhs: "(x + 6)**(2/3)"
    test: {proved: false}
  - id: log-of-reciprocal
    kind: identity
    text: log(1/(x + 6)) = -log(x + 6) for every real x (false for x < -6)
    lhs: "log(1/(x + 6))"
    rhs: "-log(x + 6)"
    test: {proved: false}
  - id: cube-root-of-square-positive
    kind: identity
    text: ((s + 6)^2)^(1/3) = (s + 6)^(2/3) for s > 0
    lhs: "((s + 6)**2)**(1/3)"
    rhs: "(s + 6)**(2/3)"
    test: {proved: true}
  - id: log-of-reciprocal-where
    kind: identity
    text: log(1/(x + 6)) = -log(x + 6) where x > -6
    lhs: "log(1/(x + 6))"
    rhs: "-log(x + 6)"
    where: ["x > -6"]
    test: {proved: true}
  - id: complex-function-root
    kind: identity
    text: sqrt(f^2) = |f| for a complex-valued f (false for f = i)
    lhs: "sqrt(f**2)"
    rhs: "Abs(f)"
    test: {proved: false}
  - id: real-function-root
    kind: identity
    text: sqrt(g^2 + 2 g + 1) = |g + 1| for a real-valued g
    lhs: "sqrt(g**2 + 2*g + 1)"
    rhs: "Abs(g + 1)"
    test: {proved: true}
