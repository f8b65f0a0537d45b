# The fixture of tests/test_coverage.py: its source text is ../source.txt.
source: {document: fixture, chapter: 1, problem: "1.2", page: 2}
title: A small pendulum
symbols:
  g: positive
  l: positive
  T: real
  V: real
claims:
  - id: energy-sum
    kind: identity
    text: "E = T + V"
    lhs: "(T + V)**2"
    rhs: "T**2 + 2*T*V + V**2"
  - id: equation
    kind: identity
    text: "The small-angle equation of motion is theta'' + (g/l) theta = 0"
    lhs: "(g/l)*l"
    rhs: "g"
  - id: period
    kind: identity
    text: "the period of small swings is two pi times the root of l over g"
    line: 39
    lhs: "2*pi*sqrt(l/g)"
    rhs: "2*pi*sqrt(l)/sqrt(g)"
