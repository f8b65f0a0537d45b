# Issue 10 item 5: the comparison is relative to the size of the terms, with no absolute floor.
source: {document: tests, chapter: 0, problem: hostile-scale, page: 1}
symbols:
  omega: positive
  hb: {positive: true, range: [1.0e-35, 1.0e-33]}
  m: positive
  k: positive
coordinates: [x]
claims:
  - id: hbar-omega-doubled
    kind: identity
    text: "hbar omega = 2 hbar omega (false), hbar given as 1.05e-34"
    given: {hbar: "1.05e-34"}
    lhs: "hbar*omega"
    rhs: "2*hbar*omega"
    test: {verdict: refuted}
  - id: hbar-omega-doubled-range
    kind: identity
    text: "hb omega = 2 hb omega (false), hb declared in a tiny range"
    lhs: "hb*omega"
    rhs: "2*hb*omega"
    test: {verdict: refuted}
  - id: oscillator-times-hbar
    kind: equations-of-motion
    text: "hbar (m x'' + k x) = 0: the oscillator's equation times hbar"
    given: {hbar: "1.05e-34"}
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: ["hbar*(m*x_ddot + k*x) = 0"]
    test: {verdict: proved}
  - id: oscillator-times-hbar-range
    kind: equations-of-motion
    text: "hb (m x'' + k x) = 0 with hb in a tiny declared range"
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: ["hb*(m*x_ddot + k*x) = 0"]
    test: {verdict: proved}
