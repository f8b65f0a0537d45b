# Claims whose counterexamples depend on the sampler: two runs with one seed must agree.
source: {document: tests, chapter: 0, problem: seeded, page: 1}
symbols:
  x: real
  y: {real: true, range: [-2, 2]}
  n: integer
  f: {function: [x, y]}
claims:
  - id: product-rule-wrong
    kind: identity
    text: d(f^2)/dx = 2 df/dx (false)
    expect: false
    consequence: step
    erratum: the factor f is missing
    lhs: "diff(f**2, x)"
    rhs: "2*diff(f, x)"
  - id: trig-wrong
    kind: derivation
    text: sin(x + y) = sin x cos y + cos x sin y = sin x + sin y (false at the second step)
    expect: false
    consequence: step
    erratum: the second step drops the cosines
    steps: ["sin(x + y)", "sin(x)*cos(y) + cos(x)*sin(y)", "sin(x) + sin(y)"]
  - id: integer-wrong
    kind: identity
    text: n^2 >= n means n^2 = n (false)
    expect: false
    consequence: step
    erratum: only for n = 0 and n = 1
    lhs: "n**2"
    rhs: n
  - id: mixed-true
    kind: identity
    text: mixed partials of f commute
    lhs: "diff(f, x, y)"
    rhs: "diff(diff(f, y), x)"
