source: {document: synthetic, chapter: 1, problem: "M.1", page: 1}
title: Mutation analysis of a few claims
symbols:
  x: real
  y: real
  a: positive
  b: positive
claims:
  - id: pythagoras
    kind: identity
    text: "sin^2 x + cos^2 x = 1"
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: "1"
  - id: double-angle
    kind: identity
    text: "cos 2x = cos^2 x - sin^2 x"
    lhs: "cos(2*x)"
    rhs: "cos(x)**2 - sin(x)**2"
  - id: even
    kind: identity
    text: "cos x (a + b) = a cos x + b cos x: every sign of the argument of cos is the same claim"
    lhs: "cos(x)*(a + b)"
    rhs: "a*cos(x) + b*cos(x)"
  - id: weak-given
    kind: identity
    text: "with y given as the right side, the claim restates its given"
    given: {s: "a**2 + b**2"}
    lhs: "s"
    rhs: "a**2 + b**2"
  - id: rounded
    kind: value
    text: "sqrt(2) = 1.41, loosely"
    expr: "sqrt(2)"
    value: 1.41
    abs_tolerance: 0.5
    survivors: "its tolerance of 0.5 lets any slip of the last digit through"
  - id: printed-wrong
    kind: identity
    text: "an erratum: never mutated"
    lhs: "x + x"
    rhs: "3*x"
    expect: false
    consequence: result
    erratum: "x + x is 2x"
