source: {document: goldstein-solutions, chapter: 1, problem: "1.12", page: 22}
title: Escape velocity of the Earth
dimensions: true
symbols:
  G: {positive: true, dimension: "L**3/(M*T**2)"}
  M: {positive: true, dimension: M}
  r: {positive: true, dimension: L}
  m: {positive: true, dimension: M}
  v: {positive: true, dimension: "L/T"}
claims:
  - id: energy-balance
    kind: identity
    text: "G M m / r = (1/2) m v^2, so G M / r = (1/2) v^2"
    note: >-
      Page 22 estimated from the page breaks between the markers of pages 19 and 23 (the problem starts just
      after the break that opens page 22). The two printed lines are the same equation divided by m; checked
      with v solved from the first.
    given: {v: "sqrt(2*G*M/r)"}
    lhs: "G*M*m/r"
    rhs: "m*v**2/2"
  - id: plugged-in
    kind: value
    text: "(6.67e-11)(6e24)/(6e6) = v^2/2 gives v = 1.118e4 m/s"
    given: {G: 6.67e-11, M: 6e24, r: 6e6}
    expr: "sqrt(2*G*M/r)"
    value: 1.118e4
    note: >-
      The OCR keeps the decimals of 6.67e-11 on the same line, so the radius is read as printed, 6e6 m (not 6.4e6).
    expect: false
    consequence: rounding
    erratum: >-
      With the printed inputs G = 6.67e-11, M = 6e24 kg, r = 6e6 m, v = sqrt(2GM/r) = 1.155e4 m/s (11.5 km/s),
      not 1.118e4; 1.118e4 m/s needs r = 6.4e6 m, close to the Earth's radius 6.37e6 m.
  - id: plugged-in-corrected
    kind: value
    text: "(corrected) with the printed inputs, v = 1.155e4 m/s"
    corrects: plugged-in
    given: {G: 6.67e-11, M: 6e24, r: 6e6}
    expr: "sqrt(2*G*M/r)"
    value: 1.155e4
  - id: km-per-second
    kind: value
    text: "v = 1.118e4 m/s which is 11.2 km/s"
    expr: "1.118e4/1000"
    value: 11.2
    survivors: >-
      last-digit @ expr (1.118e4 -> 1.117e4) and coefficient @ expr (1000 -> 999): weak by the text. The claim checks
      the printed conversion 1.118e4 m/s = 11.2 km/s, and 11.2 is printed to three figures, so it holds to +-0.05 by
      the printed-digit rule: 1.117e4/1000 = 11.17 and 1.118e4/999 = 11.19 both round to 11.2. A slip in the fourth
      figure of the speed, or of a tenth of a per cent in the divisor, moves the result by 0.01 or 0.02 km/s, below
      the precision the text prints; a slip in the third figure (1.128e4 gives 11.28) or a wrong power of ten is
      caught.
  - id: earth-escape-velocity
    kind: value
    text: "the escape velocity for Earth is 11.2 km/s"
    note: "Checked with G = 6.674e-11, M = 5.972e24 kg and the mean radius 6.371e6 m."
    given: {G: 6.674e-11, M: 5.972e24, r: 6.371e6}
    expr: "sqrt(2*G*M/r)/1000"
    value: 11.2
