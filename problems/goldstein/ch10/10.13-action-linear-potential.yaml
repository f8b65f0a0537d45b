source: {document: goldstein-solutions, chapter: 10, problem: "10.13", page: 144}
title: Action variable and period of the motion in the potential V = F|x|
dimensions: true
symbols:
  q: {real: true, dimension: L}
  p: {real: true, dimension: "M*L/T"}
  m: {positive: true, dimension: M}
  F: {positive: true, dimension: "M*L/T**2"}
  E: {positive: true, dimension: "M*L**2/T**2"}
coordinates: [q]
canonical: {q: [q], p: [p]}
claims:
  - id: hamiltonian
    kind: hamiltonian
    text: "H = E = p^2/2m + F|q|"
    note: "Checked as the Legendre transform of L = m q'^2/2 - F|q|, which the text presumes."
    lagrangian: "m*q_dot**2/2 - F*Abs(q)"
    hamiltonian: "p**2/(2*m) + F*Abs(q)"
  - id: closed-loop
    kind: identity
    text: >-
      J = oint p dq = oint sqrt(2m(E - F q)) dq; for F > 0 the first quadrant runs from q = 0 to q = E/F (where p = 0);
      multiplied by 4 for all of phase space, J = 4 int_0^{E/F} sqrt(2m) sqrt(E - F q) dq
    note: >-
      The closed orbit: p = +-sqrt(2m(E - F|q|)) between the turning points -E/F and E/F, so oint p dq is twice the
      integral of sqrt(2m(E - F|q|)) over [-E/F, E/F] (the text drops the absolute value, working in the first quadrant).
    lhs: "2*integrate(sqrt(2*m*(E - F*Abs(x))), (x, -E/F, E/F))"
    rhs: "4*integrate(sqrt(2*m)*sqrt(E - F*x), (x, 0, E/F))"
  - id: action
    kind: derivation
    text: >-
      J = 4 int_0^{E/F} sqrt(2m) sqrt(E - F q) dq; with u = E - F q, du = -F dq: J = 4 int_E^0 sqrt(2m) u^(1/2) (1/(-F)) du
      = (4 sqrt(2m)/F) int_0^E u^(1/2) du = 8 sqrt(2m) E^(3/2)/(3F)
    steps:
      - "4*integrate(sqrt(2*m)*sqrt(E - F*x), (x, 0, E/F))"
      - "4*integrate(sqrt(2*m)*u**(1/2)*(1/(-F)), (u, E, 0))"
      - "4*sqrt(2*m)/F*integrate(u**(1/2), (u, 0, E))"
      - "8*sqrt(2*m)/(3*F)*E**(3/2)"
  - id: period
    kind: derivation
    text: "tau = dJ/dE = d/dE [8 sqrt(2m) E^(3/2)/(3F)] = 4 sqrt(2 m E)/F"
    steps:
      - "diff(8*sqrt(2*m)/(3*F)*E**(3/2), E)"
      - "4*sqrt(2*m*E)/F"
  - id: period-newton
    kind: identity
    text: "(independent check) the period 4 sqrt(2 m E)/F is four times the time from q = 0 to the turning point q = E/F"
    note: "Not printed: the time integral tau = 4 int_0^{E/F} dq/v with v = sqrt(2(E - F q)/m), a check of the action-angle result."
    lhs: "4*integrate(1/sqrt(2*(E - F*x)/m), (x, 0, E/F))"
    rhs: "4*sqrt(2*m*E)/F"
unchecked:
  - text: "Goldstein's (10.95): dH/dJ = nu, and because E = H and tau = 1/nu, tau = dJ/dE"
    reason: "a general relation of the action-angle method, applied in the period claim"
