source: {document: synthetic, chapter: 1, problem: "S.1", page: 1}
title: A fixture of bench/synth.py, an oscillator with dimensions
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: "M/T**2"}
  A: {positive: true, dimension: L}
  x: {real: true, dimension: L}
coordinates: [x]
claims:
  - id: energy
    kind: identity
    text: "with omega^2 = k/m, m omega^2 A^2/2 = k A^2/2"
    given: {omega: "sqrt(k/m)"}
    lhs: "m*omega**2*A**2/2 + k*x**2 - k*x**2"
    rhs: "k*A**2/2"
  - id: energy-wrong
    kind: identity
    text: "m omega^2 A^2 = k A^2/2, as printed"
    given: {omega: "sqrt(k/m)"}
    lhs: "m*omega**2*A**2"
    rhs: "k*A**2/2"
    expect: false
    consequence: step
    erratum: "the factor 1/2 is lost on the left"
  - id: energy-chain
    kind: derivation
    text: "k A^2/2 + m A^2 k/(2m) = k A^2"
    steps:
      - "k*A**2/2 + m*A**2*k/(2*m)"
      - "k*A**2/2 + k*A**2/2"
      - "k*A**2"
  - id: motion
    kind: equations-of-motion
    text: "L = m x'^2/2 - k x^2/2 gives m x'' + k x = 0"
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: ["m*x_ddot + k*x = 0"]
  - id: small-amplitude
    kind: approximation
    text: "sqrt(A^2 + x^2) = A + x^2/(2A) for small x"
    where: ["A > 0"]
    lhs: "sqrt(A**2 + x**2)"
    rhs: "A + x**2/(2*A)"
    small: x
    order: 3
  - id: number
    kind: value
    text: "sqrt(k/m) with k = 4.0 N/m and m = 1.00 kg is 2.00 1/s"
    given: {k: 4.0, m: 1.00}
    expr: "sqrt(k/m)"
    value: "2.00"
