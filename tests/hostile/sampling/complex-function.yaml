# Issue 10 item 4: a generic function declared complex is sampled with complex values.
source: {document: tests, chapter: 0, problem: hostile-complex-function, page: 1}
symbols:
  x: real
  f: {function: [x], complex: true}
  g: {function: [x]}
claims:
  - id: sqrt-of-square-complex
    kind: identity
    text: "sqrt(f^2) = |f| for a complex f (false: f = i)"
    lhs: "sqrt(f**2)"
    rhs: "Abs(f)"
    test: {verdict: refuted, functions: true}
  - id: sqrt-of-square-real
    kind: identity
    text: "sqrt(g^2) = |g| for a real g"
    lhs: "sqrt(g**2)"
    rhs: "Abs(g)"
    test: {verdict: proved}
