# The fixture of tests/test_coverage.py: its source text is ../source.txt.
source: {document: fixture, chapter: 1, problem: "1.1", page: 1}
title: A falling stone
symbols:
  m: positive
  g: positive
  h: positive
claims:
  - id: energy
    kind: identity
    text: "Energy conservation gives m g h = (1/2) m v^2"
    given: {v: "sqrt(2*g*h)"}
    lhs: "m*g*h"
    rhs: "m*v**2/2"
  - id: speed
    kind: identity
    text: "v = sqrt(2 g h)"
    lhs: "sqrt(2*g*h)**2"
    rhs: "2*g*h"
  - id: not-printed
    kind: identity
    text: "(corrected) the kinetic energy at the bottom equals the loss of potential energy"
    given: {v: "sqrt(2*g*h)"}
    lhs: "m*v**2/2"
    rhs: "m*g*h"
unchecked:
  - text: "the time of the fall is left to the reader here, t = sqrt(2h/g)"
    reason: the text leaves it to the reader
