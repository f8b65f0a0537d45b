source: {document: goldstein-solutions, chapter: 10, problem: "Homework 12: particle bouncing in a cylinder", page: 147}
title: Frequencies of a particle bouncing on the inner edge of a cylinder, by action-angle variables
dimensions: true
symbols:
  z: {positive: true, range: [0.1, 3], dimension: L}
  th: {real: true, dimension: 1}
  p_z: {real: true, dimension: "M*L/T"}
  p_th: {real: true, dimension: "M*L**2/T"}
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: "L/T**2"}
  R: {positive: true, dimension: L}
  h: {positive: true, dimension: L}
  Ez: {positive: true, dimension: "M*L**2/T**2"}
  Jz: {positive: true, dimension: "M*L**2/T"}
  Jth: {positive: true, dimension: "M*L**2/T"}
coordinates: [z, th]
canonical: {q: [z, th], p: [p_z, p_th]}
claims:
  - id: hamiltonian
    kind: hamiltonian
    text: "H = E = m g z + p_z^2/2m + p_theta^2/(2 m R^2)"
    note: >-
      First principles: the Lagrangian is m|r'|^2/2 - m g z for the position (R cos theta, R sin theta, z) on the
      cylinder of radius R, and the printed H is checked as its Legendre transform (this also checks p_theta = m theta' R^2).
    lagrangian: "m*(Dt(R*cos(th))**2 + Dt(R*sin(th))**2 + z_dot**2)/2 - m*g*z"
    hamiltonian: "m*g*z + p_z**2/(2*m) + p_th**2/(2*m*R**2)"
  - id: fall-time
    kind: identity
    text: "h = g t^2/2, t = sqrt(2h/g)"
    given: {tf: "sqrt(2*h/g)"}
    lhs: "g*tf**2/2"
    rhs: h
  - id: nu-z-newton
    kind: identity
    text: "T = 2 sqrt(2h/g) -> nu_z = (1/2) sqrt(g/(2h))"
    lhs: "1/(2*sqrt(2*h/g))"
    rhs: "sqrt(g/(2*h))/2"
  - id: e-theta
    kind: identity
    text: "J_theta = 2 pi p_theta; E_theta = p_theta^2/(2 m R^2) = J_theta^2/(4 pi^2 2 m R^2)"
    given: {Jth: "2*pi*p_th"}
    lhs: "p_th**2/(2*m*R**2)"
    rhs: "Jth**2/(4*pi**2*2*m*R**2)"
  - id: nu-theta-derivative
    kind: identity
    text: "nu_theta = dE_theta/dJ_theta = J_theta/(4 pi^2 m R^2)"
    note: "OCR drops the numerator J_theta in the first printing of this line; it is there in the next line."
    lhs: "diff(Jth**2/(4*pi**2*2*m*R**2), Jth)"
    rhs: "Jth/(4*pi**2*m*R**2)"
  - id: nu-theta
    kind: derivation
    text: "nu_theta = J_theta/(4 pi^2 m R^2) = 2 pi p_theta/(4 pi^2 m R^2) = p_theta/(2 pi m R^2) = m theta' R^2/(2 pi m R^2) = theta'/(2 pi)"
    note: "With p_theta = m theta' R^2 and J_theta = 2 pi p_theta, as printed."
    given: {p_th: "m*th_dot*R**2", Jth: "2*pi*p_th"}
    steps:
      - "Jth/(4*pi**2*m*R**2)"
      - "2*pi*p_th/(4*pi**2*m*R**2)"
      - "p_th/(2*pi*m*R**2)"
      - "m*th_dot*R**2/(2*pi*m*R**2)"
      - "th_dot/(2*pi)"
  - id: action-z
    kind: derivation
    text: >-
      J_z = sqrt(2m) oint (E_z - m g z)^(1/2) dz = 2 sqrt(2m) (2/3)(E_z - m g z)^(3/2)(-1/(m g)) |_0^h
      = (4/3) sqrt(2m) (1/(m g)) E_z^(3/2), with E_z = m g h (released from rest at height h)
    note: >-
      The closed integral is twice the integral from 0 to h (up and down between bounces). The energy E_z = m g h is
      imposed by given h = E_z/(m g). The evaluated bracket is written out as (value at h) - (value at 0).
    given: {h: "Ez/(m*g)"}
    steps:
      - "2*integrate(sqrt(2*m*(Ez - m*g*x)), (x, 0, h))"
      - "2*sqrt(2*m)*(2/3)*((Ez - m*g*h)**(3/2) - Ez**(3/2))*(-1/(m*g))"
      - "4/3*sqrt(2*m)*1/(m*g)*Ez**(3/2)"
  - id: e-z-of-j
    kind: identity
    text: "Solved in terms of E_z: E_z = ((3/4) g sqrt(m/2) J_z)^(2/3)"
    given: {Jz: "4/3*sqrt(2*m)/(m*g)*Ez**(3/2)"}
    lhs: "(3/4*g*sqrt(m/2)*Jz)**(2/3)"
    rhs: Ez
  - id: nu-z-derivative
    kind: identity
    text: "nu_z = dE_z/dJ_z = ((2/3)((3/4) g sqrt(m/2))^(2/3)) 1/J_z^(1/3)"
    lhs: "diff((3/4*g*sqrt(m/2)*Jz)**(2/3), Jz)"
    rhs: "2/3*(3/4*g*sqrt(m/2))**(2/3)/Jz**(1/3)"
  - id: nu-z
    kind: derivation
    text: >-
      nu_z = ((2/3)((3/4) g sqrt(m/2))^(2/3)) 1/[(4/(3g)) sqrt(2/m) (m g h)^(3/2)]^(1/3)
      = [(2/3)(3/4)^(2/3)(1/2^(1/3))/((4/3)^(1/3) 2^(1/6))] g^(2/3) m^(1/3) g^(1/3) m^(1/6)/(m^(1/2) g^(1/2) h^(1/2))
      = (1/(2 sqrt 2)) sqrt(g/h) = (1/2) sqrt(g/(2h))
    note: >-
      First step: nu_z = dE_z/dJ_z at J_z = (4/3) sqrt(2m) E_z^(3/2)/(m g), E_z = m g h. OCR '43g√2m' is read as
      (4/(3g)) sqrt(2/m) (the OCR drops fraction bars, as in '√m2' for sqrt(m/2) on the same line): that equals
      (4/3) sqrt(2m)/(m g), and the next line's factors g^(1/3) m^(1/6) in the numerator come from exactly 1/g and
      sqrt(2/m). Read as sqrt(2m) the line would lack a factor 1/m.
    given: {Jzh: "4/3*sqrt(2*m)/(m*g)*(m*g*h)**(3/2)"}
    steps:
      - "2/3*(3/4*g*sqrt(m/2))**(2/3)/Jzh**(1/3)"
      - "2/3*(3/4*g*sqrt(m/2))**(2/3)/(4/(3*g)*sqrt(2/m)*(m*g*h)**(3/2))**(1/3)"
      - "(2/3*(3/4)**(2/3)*(1/2**(1/3))/((4/3)**(1/3)*2**(1/6)))*g**(2/3)*m**(1/3)*g**(1/3)*m**(1/6)/(m**(1/2)*g**(1/2)*h**(1/2))"
      - "1/(2*sqrt(2))*sqrt(g/h)"
      - "sqrt(g/(2*h))/2"
  - id: number-part
    kind: value
    text: "The number part simplifies down to 1/(2 sqrt 2)"
    expr: "2/3*(3/4)**(2/3)*(1/2**(1/3))/((4/3)**(1/3)*2**(1/6))"
    value: "1/(2*sqrt(2))"
unchecked:
  - text: "Trivially, the frequency around the cylinder is its angular speed divided by 2 pi: nu_theta = theta'/(2 pi)"
    reason: "a statement of the definition; the action-angle derivation of it is checked in nu-theta"
  - text: "p_theta is constant because theta does not appear in the Hamiltonian (it is cyclic)"
    reason: "qualitative; follows from the Hamiltonian claim"
  - text: "The condition for the same path to be retraced is that the ratio of the frequencies be a rational number (closed Lissajous figures)"
    reason: "a qualitative statement about commensurate frequencies"
