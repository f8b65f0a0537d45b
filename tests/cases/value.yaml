source: {document: tests, chapter: 0, problem: value, page: 1}
symbols:
  g: positive
  h: positive
  a: positive
  f: positive
claims:
  - id: gaussian-integral
    kind: value
    text: the Gaussian integral is sqrt(pi)
    expr: "integrate(exp(-x**2), (x, -oo, oo))"
    value: "sqrt(pi)"
    test: {verdict: proved}
  - id: fall-time
    kind: value
    text: a stone falls 20 m in 2.02 s (g = 9.8); 2.0203 is 2.02 to the printed digit
    given: {g: 9.8, h: 20}
    expr: "sqrt(2*h/g)"
    value: 2.02
    test: {verdict: proved}
  - id: fall-time-wrong
    kind: value
    text: a stone falls 20 m in 1.8 s (false)
    given: {g: 9.8, h: 20}
    expr: "sqrt(2*h/g)"
    value: 1.8
    test: {verdict: refuted}
  - id: dottie-number
    kind: value
    text: the root of cos x = x is 0.739085 (0.7390851, within half a unit of the sixth decimal)
    expr: "nsolve(cos(x) == x, x, 1)"
    value: 0.739085
    test: {verdict: proved}
  - id: basel
    kind: value
    text: sum of 1/n^2 is pi^2/6
    expr: "Sum(1/n**2, (n, 1, oo))"
    value: "pi**2/6"
    test: {verdict: proved}
  - id: basel-wrong
    kind: value
    text: sum of 1/n^2 is 1.64 (to 1e-4, false)
    note: "The explicit tolerance is the claim's reason: 1.64 asserted to 1e-4, tighter than its printed digit (±0.005, which 1.6449 meets)."
    expr: "Sum(1/n**2, (n, 1, oo))"
    value: 1.64
    abs_tolerance: 1.0e-4
    test: {verdict: refuted}
  # the printed-digit rule: a decimal holds to half a unit of its last digit
  - id: printed-digit
    kind: value
    text: sqrt(2) = 1.414 (1.41421, within 0.0005)
    expr: "sqrt(2)"
    value: 1.414
    test: {verdict: proved}
  - id: printed-digit-wrong
    kind: value
    text: sqrt(2) = 1.415 (false to its last digit, 1.41421 is 1.414)
    expr: "sqrt(2)"
    value: 1.415
    test: {verdict: refuted}
  - id: printed-digit-exponent
    kind: value
    text: 1/7 = 1.43e-1, written with an exponent (0.142857, within 0.005e-1)
    expr: "1/7"
    value: "1.43e-1"
    test: {verdict: proved}
  - id: printed-digit-exponent-wrong
    kind: value
    text: 1/7 = 1.42e-1 (false to its last digit)
    expr: "1/7"
    value: "1.42e-1"
    test: {verdict: refuted}
  - id: printed-trailing-zero
    kind: value
    text: cos(0.2) = 0.980, quoted so that its last digit, a 0, is kept (0.98007, within 0.0005)
    expr: "cos(0.2)"
    value: "0.980"
    test: {verdict: proved}
  - id: printed-trailing-zero-wrong
    kind: value
    text: sqrt(0.9) = 0.950 (0.94868, false to the third decimal; unquoted, YAML's 0.95 would hold to 0.005)
    expr: "sqrt(0.9)"
    value: "0.950"
    test: {verdict: refuted}
  # an integer is exact, unless the text gives it rounded
  - id: integer-rounded
    kind: value
    text: a rocket's mass ratio is exp(11788/2100) = 274, rounded to units (274.06)
    expr: "exp(11788/2100)"
    value: 274
    rounded: true
    test: {verdict: proved}
  - id: integer-exact-wrong
    kind: value
    text: exp(11788/2100) = 274 exactly (false, it is 274.06)
    expr: "exp(11788/2100)"
    value: 274
    test: {verdict: refuted}
  # an approximate value: the significant figures of its least precise input
  - id: approximate-from-data
    kind: value
    text: >-
      a door closes in approximately 3.04 s, f = 0.3 m/s^2 and a 1.2 m door (3.0277 s: 3.04 to one figure, that of 0.3)
    given: {a: "0.6", f: "0.3"}
    expr: "sqrt(4*a/(3*f))*gamma(1/4)**2/(4*sqrt(pi))"
    value: 3.04
    inputs: ["0.3 m/s^2", "1.2 m"]
    test: {verdict: proved}
  - id: approximate-without-inputs-wrong
    kind: value
    text: the same door closes in 3.04 s, to the printed digit (false, 3.0277 is 3.03)
    given: {a: "0.6", f: "0.3"}
    expr: "sqrt(4*a/(3*f))*gamma(1/4)**2/(4*sqrt(pi))"
    value: 3.04
    test: {verdict: refuted}
  - id: approximate-integer
    kind: value
    text: a stone falls approximately 20 m in 2.0 s (g = 9.8; 19.6 m, two figures, ±0.5 m)
    given: {g: 9.8, t: 2.0}
    expr: "g*t**2/2"
    value: 20
    inputs: ["9.8 m/s^2", "2.0 s"]
    test: {verdict: proved}
  - id: approximate-precise-data-wrong
    kind: value
    text: a stone falls approximately 20 m in 2.00 s (g = 9.80; false, the data have three figures, ±0.05 m)
    given: {g: 9.8, t: 2.0}
    expr: "g*t**2/2"
    value: 20
    inputs: ["9.80 m/s^2", "2.00 s"]
    test: {verdict: refuted}
  - id: approximate-too-far-wrong
    kind: value
    text: a stone falls approximately 22 m in 2.0 s (g = 9.8; false, 19.6 m)
    given: {g: 9.8, t: 2.0}
    expr: "g*t**2/2"
    value: 22
    inputs: ["9.8 m/s^2", "2.0 s"]
    test: {verdict: refuted}
