# A claim that takes far longer than any timeout, and a quick one after it.
source: {document: tests, chapter: 0, problem: hang, page: 1}
symbols: {x: real}
claims:
  - id: slow
    kind: identity
    text: an oscillatory integral and its two halves, whose every sample costs seconds
    note: >-
      The halves keep a backend from proving it at once (two integrals that differ only in their variable's
      name were proved by the quick pass, and a claim could then end within its timeout with few samples).
    lhs: "integrate(sin(x*u**3)*exp(-u)/(1 + u**2), (u, 0, 2000))"
    rhs: "integrate(sin(x*v**3)*exp(-v)/(1 + v**2), (v, 0, 1000)) + integrate(sin(x*v**3)*exp(-v)/(1 + v**2), (v, 1000, 2000))"
  - id: quick
    kind: identity
    text: x = x
    lhs: x
    rhs: x
