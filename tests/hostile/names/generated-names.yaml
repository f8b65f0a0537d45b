# Issue 10 item 8: every generated name is fresh. Each claim is false.
# `test` is what the harness must conclude (popped before loading).
source: {document: tests, chapter: 0, problem: hostile-generated-names, page: 1}
symbols:
  x: real
  y: real
  x_where: positive
  z: complex
claims:
  - id: bound-variable-named-e
    kind: identity
    text: "an integral with E and a variable named e equals the same with e for E (false)"
    lhs: "integrate(E*exp(-e**4)*cos(e**3), (e, 0, 1))"
    rhs: "integrate(e*exp(-e**4)*cos(e**3), (e, 0, 1))"
    test: {verdict: refuted}
  - id: declared-x-where
    kind: identity
    text: "with x + y > 0, x = x_where - y (false: x_where is a symbol of its own)"
    where: ["x + y > 0"]
    lhs: "x"
    rhs: "x_where - y"
    test: {verdict: refuted}
  - id: nonzero-complex-stays-complex
    kind: identity
    text: "with z != 0, im(z) = 0 (false: z is complex)"
    where: ["z != 0"]
    lhs: "im(z)"
    rhs: 0
    test: {verdict: refuted}
