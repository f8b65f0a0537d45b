source: {document: synthetic, chapter: 1, problem: "M.2", page: 2}
title: Steps of a derivation, equations of a set, LaTeX
symbols:
  m: positive
  k: positive
  a: real
coordinates: [x]
claims:
  - id: chain
    kind: derivation
    text: "(a + 1)^2 = (a + 1)(a + 1) = a^2 + 2a + 1"
    steps: ["(a + 1)**2", "(a + 1)*(a + 1)", "a**2 + 2*a + 1"]
  - id: oscillator
    kind: equations-of-motion
    text: "L = m x'^2/2 - k x^2/2 gives m x'' = -k x"
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: {x: "m*x_ddot = -k*x"}
  - id: tex
    kind: identity
    text: "cos^2 a + sin^2 a = 1, in LaTeX"
    lhs: {tex: '\cos^2 a + \sin^2 a'}
    rhs: "1"
