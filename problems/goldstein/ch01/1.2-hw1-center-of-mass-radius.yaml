source: {document: goldstein-solutions, chapter: 1, problem: "1.2", page: 47}
title: "Homework 1 version: the distance R of the center of mass, M^2 R^2 = M sum m_i r_i^2 - (1/2) sum m_i m_j r_ij^2"
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  m3: {positive: true, dimension: M}
  x1: {real: true, dimension: L}
  y1: {real: true, dimension: L}
  z1: {real: true, dimension: L}
  x2: {real: true, dimension: L}
  y2: {real: true, dimension: L}
  z2: {real: true, dimension: L}
  x3: {real: true, dimension: L}
  y3: {real: true, dimension: L}
  z3: {real: true, dimension: L}
claims:
  - id: mr-squared
    kind: identity
    text: "MR = sum m_i r_i, so M^2 R^2 = sum_(i,j) m_i m_j r_i . r_j"
    note: >-
      Checked for three particles in space (the argument is the same for any number); R is the vector
      sum m_i r_i / M, M = m1 + m2 + m3. OCR lost the subscripts and squares: "M2R2" is M^2 R^2.
    given:
      M: "m1 + m2 + m3"
      Rx: "((m1*x1 + m2*x2 + m3*x3))/M"
      Ry: "((m1*y1 + m2*y2 + m3*y3))/M"
      Rz: "((m1*z1 + m2*z2 + m3*z3))/M"
    lhs: "M**2*(Rx**2 + Ry**2 + Rz**2)"
    rhs: "m1*m1*(x1*x1 + y1*y1 + z1*z1) + m1*m2*(x1*x2 + y1*y2 + z1*z2) + m1*m3*(x1*x3 + y1*y3 + z1*z3) + m2*m1*(x2*x1 + y2*y1 + z2*z1) + m2*m2*(x2*x2 + y2*y2 + z2*z2) + m2*m3*(x2*x3 + y2*y3 + z2*z3) + m3*m1*(x3*x1 + y3*y1 + z3*z1) + m3*m2*(x3*x2 + y3*y2 + z3*z2) + m3*m3*(x3*x3 + y3*y3 + z3*z3)"
  - id: rij-squared
    kind: identity
    text: "r_ij = r_i - r_j; square it: r_ij^2 = r_i^2 - 2 r_i . r_j + r_j^2"
    lhs: "((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2)"
    rhs: "(x1**2 + y1**2 + z1**2) - 2*(x1*x2 + y1*y2 + z1*z2) + (x2**2 + y2**2 + z2**2)"
  - id: ri-dot-rj
    kind: identity
    text: "r_i . r_j = (1/2)(r_i^2 + r_j^2 - r_ij^2)"
    lhs: "(x1*x2 + y1*y2 + z1*z2)"
    rhs: "((x1**2 + y1**2 + z1**2) + (x2**2 + y2**2 + z2**2) - ((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2))/2"
  - id: center-of-mass-radius
    kind: derivation
    text: >-
      M^2 R^2 = sum m_i m_j r_i . r_j = (1/2) sum_(i,j) m_i m_j r_i^2 + (1/2) sum_(i,j) m_i m_j r_j^2 - (1/2) sum_(i,j) m_i m_j r_ij^2
      = (1/2) M sum_i m_i r_i^2 + (1/2) M sum_j m_j r_j^2 - (1/2) sum_(i,j) m_i m_j r_ij^2
      = M sum_i m_i r_i^2 - (1/2) sum_(i,j) m_i m_j r_ij^2
    note: "Three particles in space, every sum written out (i, j = 1..3, the i = j terms included, where r_ii = 0)."
    given:
      M: "m1 + m2 + m3"
    steps:
      - "m1*m1*(x1*x1 + y1*y1 + z1*z1) + m1*m2*(x1*x2 + y1*y2 + z1*z2) + m1*m3*(x1*x3 + y1*y3 + z1*z3) + m2*m1*(x2*x1 + y2*y1 + z2*z1) + m2*m2*(x2*x2 + y2*y2 + z2*z2) + m2*m3*(x2*x3 + y2*y3 + z2*z3) + m3*m1*(x3*x1 + y3*y1 + z3*z1) + m3*m2*(x3*x2 + y3*y2 + z3*z2) + m3*m3*(x3*x3 + y3*y3 + z3*z3)"
      - "(m1*m1*(x1**2 + y1**2 + z1**2) + m1*m2*(x1**2 + y1**2 + z1**2) + m1*m3*(x1**2 + y1**2 + z1**2) + m2*m1*(x2**2 + y2**2 + z2**2) + m2*m2*(x2**2 + y2**2 + z2**2) + m2*m3*(x2**2 + y2**2 + z2**2) + m3*m1*(x3**2 + y3**2 + z3**2) + m3*m2*(x3**2 + y3**2 + z3**2) + m3*m3*(x3**2 + y3**2 + z3**2))/2 + (m1*m1*(x1**2 + y1**2 + z1**2) + m1*m2*(x2**2 + y2**2 + z2**2) + m1*m3*(x3**2 + y3**2 + z3**2) + m2*m1*(x1**2 + y1**2 + z1**2) + m2*m2*(x2**2 + y2**2 + z2**2) + m2*m3*(x3**2 + y3**2 + z3**2) + m3*m1*(x1**2 + y1**2 + z1**2) + m3*m2*(x2**2 + y2**2 + z2**2) + m3*m3*(x3**2 + y3**2 + z3**2))/2 - (m1*m1*((x1 - x1)**2 + (y1 - y1)**2 + (z1 - z1)**2) + m1*m2*((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2) + m1*m3*((x1 - x3)**2 + (y1 - y3)**2 + (z1 - z3)**2) + m2*m1*((x2 - x1)**2 + (y2 - y1)**2 + (z2 - z1)**2) + m2*m2*((x2 - x2)**2 + (y2 - y2)**2 + (z2 - z2)**2) + m2*m3*((x2 - x3)**2 + (y2 - y3)**2 + (z2 - z3)**2) + m3*m1*((x3 - x1)**2 + (y3 - y1)**2 + (z3 - z1)**2) + m3*m2*((x3 - x2)**2 + (y3 - y2)**2 + (z3 - z2)**2) + m3*m3*((x3 - x3)**2 + (y3 - y3)**2 + (z3 - z3)**2))/2"
      - "M*(m1*(x1**2 + y1**2 + z1**2) + m2*(x2**2 + y2**2 + z2**2) + m3*(x3**2 + y3**2 + z3**2))/2 + M*(m1*(x1**2 + y1**2 + z1**2) + m2*(x2**2 + y2**2 + z2**2) + m3*(x3**2 + y3**2 + z3**2))/2 - (m1*m1*((x1 - x1)**2 + (y1 - y1)**2 + (z1 - z1)**2) + m1*m2*((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2) + m1*m3*((x1 - x3)**2 + (y1 - y3)**2 + (z1 - z3)**2) + m2*m1*((x2 - x1)**2 + (y2 - y1)**2 + (z2 - z1)**2) + m2*m2*((x2 - x2)**2 + (y2 - y2)**2 + (z2 - z2)**2) + m2*m3*((x2 - x3)**2 + (y2 - y3)**2 + (z2 - z3)**2) + m3*m1*((x3 - x1)**2 + (y3 - y1)**2 + (z3 - z1)**2) + m3*m2*((x3 - x2)**2 + (y3 - y2)**2 + (z3 - z2)**2) + m3*m3*((x3 - x3)**2 + (y3 - y3)**2 + (z3 - z3)**2))/2"
      - "M*(m1*(x1**2 + y1**2 + z1**2) + m2*(x2**2 + y2**2 + z2**2) + m3*(x3**2 + y3**2 + z3**2)) - (m1*m1*((x1 - x1)**2 + (y1 - y1)**2 + (z1 - z1)**2) + m1*m2*((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2) + m1*m3*((x1 - x3)**2 + (y1 - y3)**2 + (z1 - z3)**2) + m2*m1*((x2 - x1)**2 + (y2 - y1)**2 + (z2 - z1)**2) + m2*m2*((x2 - x2)**2 + (y2 - y2)**2 + (z2 - z2)**2) + m2*m3*((x2 - x3)**2 + (y2 - y3)**2 + (z2 - z3)**2) + m3*m1*((x3 - x1)**2 + (y3 - y1)**2 + (z3 - z1)**2) + m3*m2*((x3 - x2)**2 + (y3 - y2)**2 + (z3 - z2)**2) + m3*m3*((x3 - x3)**2 + (y3 - y3)**2 + (z3 - z3)**2))/2"
  - id: result
    kind: identity
    text: "M^2 R^2 = M sum_i m_i r_i^2 - (1/2) sum_(i,j) m_i m_j r_ij^2"
    note: "The final result, checked directly from R = sum m_i r_i / M for three particles in space."
    given:
      M: "m1 + m2 + m3"
      Rx: "((m1*x1 + m2*x2 + m3*x3))/M"
      Ry: "((m1*y1 + m2*y2 + m3*y3))/M"
      Rz: "((m1*z1 + m2*z2 + m3*z3))/M"
    lhs: "M**2*(Rx**2 + Ry**2 + Rz**2)"
    rhs: "M*(m1*(x1**2 + y1**2 + z1**2) + m2*(x2**2 + y2**2 + z2**2) + m3*(x3**2 + y3**2 + z3**2)) - (m1*m1*((x1 - x1)**2 + (y1 - y1)**2 + (z1 - z1)**2) + m1*m2*((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2) + m1*m3*((x1 - x3)**2 + (y1 - y3)**2 + (z1 - z3)**2) + m2*m1*((x2 - x1)**2 + (y2 - y1)**2 + (z2 - z1)**2) + m2*m2*((x2 - x2)**2 + (y2 - y2)**2 + (z2 - z2)**2) + m2*m3*((x2 - x3)**2 + (y2 - y3)**2 + (z2 - z3)**2) + m3*m1*((x3 - x1)**2 + (y3 - y1)**2 + (z3 - z1)**2) + m3*m2*((x3 - x2)**2 + (y3 - y2)**2 + (z3 - z2)**2) + m3*m3*((x3 - x3)**2 + (y3 - y3)**2 + (z3 - z3)**2))/2"
