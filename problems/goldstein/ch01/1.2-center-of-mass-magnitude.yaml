source: {document: goldstein-solutions, chapter: 1, problem: "1.2", page: 8}
title: Magnitude of the centre-of-mass position, M^2 R^2 = M sum m_i r_i^2 - (1/2) sum m_i m_j r_ij^2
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
  - id: center-of-mass-magnitude
    kind: derivation
    text: >-
      MR = sum m_i r_i; M^2 R^2 = sum_ij m_i m_j r_i . r_j; with r_i . r_j = (r_i^2 + r_j^2 - r_ij^2)/2,
      M^2 R^2 = (1/2) sum_ij m_i m_j r_i^2 + (1/2) sum_ij m_i m_j r_j^2 - (1/2) sum_ij m_i m_j r_ij^2
      = (1/2) M sum_i m_i r_i^2 + (1/2) M sum_j m_j r_j^2 - (1/2) sum_ij m_i m_j r_ij^2
      = M sum_i m_i r_i^2 - (1/2) sum_ij m_i m_j r_ij^2
    note: >-
      Checked for three particles with explicit Cartesian components (x_i, y_i, z_i), the double sums
      written out over i, j = 1..3 (the terms i = j have r_ii = 0). s_ij is r_ij^2 = |r_i - r_j|^2.
    given:
      M: "m1 + m2 + m3"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      r3: "[x3, y3, z3]"
      R: "(m1*r1 + m2*r2 + m3*r3)/M"
      s11: "dot(r1 - r1, r1 - r1)"
      s12: "dot(r1 - r2, r1 - r2)"
      s13: "dot(r1 - r3, r1 - r3)"
      s21: "dot(r2 - r1, r2 - r1)"
      s22: "dot(r2 - r2, r2 - r2)"
      s23: "dot(r2 - r3, r2 - r3)"
      s31: "dot(r3 - r1, r3 - r1)"
      s32: "dot(r3 - r2, r3 - r2)"
      s33: "dot(r3 - r3, r3 - r3)"
    steps:
      - "M**2*dot(R, R)"
      - "m1*m1*dot(r1, r1) + m1*m2*dot(r1, r2) + m1*m3*dot(r1, r3) + m2*m1*dot(r2, r1) + m2*m2*dot(r2, r2) + m2*m3*dot(r2, r3) + m3*m1*dot(r3, r1) + m3*m2*dot(r3, r2) + m3*m3*dot(r3, r3)"
      - "m1*m1*(dot(r1, r1) + dot(r1, r1) - s11)/2 + m1*m2*(dot(r1, r1) + dot(r2, r2) - s12)/2 + m1*m3*(dot(r1, r1) + dot(r3, r3) - s13)/2 + m2*m1*(dot(r2, r2) + dot(r1, r1) - s21)/2 + m2*m2*(dot(r2, r2) + dot(r2, r2) - s22)/2 + m2*m3*(dot(r2, r2) + dot(r3, r3) - s23)/2 + m3*m1*(dot(r3, r3) + dot(r1, r1) - s31)/2 + m3*m2*(dot(r3, r3) + dot(r2, r2) - s32)/2 + m3*m3*(dot(r3, r3) + dot(r3, r3) - s33)/2"
      - "(m1*m1*dot(r1, r1) + m1*m2*dot(r1, r1) + m1*m3*dot(r1, r1) + m2*m1*dot(r2, r2) + m2*m2*dot(r2, r2) + m2*m3*dot(r2, r2) + m3*m1*dot(r3, r3) + m3*m2*dot(r3, r3) + m3*m3*dot(r3, r3))/2 + (m1*m1*dot(r1, r1) + m1*m2*dot(r2, r2) + m1*m3*dot(r3, r3) + m2*m1*dot(r1, r1) + m2*m2*dot(r2, r2) + m2*m3*dot(r3, r3) + m3*m1*dot(r1, r1) + m3*m2*dot(r2, r2) + m3*m3*dot(r3, r3))/2 - (m1*m1*s11 + m1*m2*s12 + m1*m3*s13 + m2*m1*s21 + m2*m2*s22 + m2*m3*s23 + m3*m1*s31 + m3*m2*s32 + m3*m3*s33)/2"
      - "M*(m1*dot(r1, r1) + m2*dot(r2, r2) + m3*dot(r3, r3))/2 + M*(m1*dot(r1, r1) + m2*dot(r2, r2) + m3*dot(r3, r3))/2 - (m1*m1*s11 + m1*m2*s12 + m1*m3*s13 + m2*m1*s21 + m2*m2*s22 + m2*m3*s23 + m3*m1*s31 + m3*m2*s32 + m3*m3*s33)/2"
      - "M*(m1*dot(r1, r1) + m2*dot(r2, r2) + m3*dot(r3, r3)) - (m1*m1*s11 + m1*m2*s12 + m1*m3*s13 + m2*m1*s21 + m2*m2*s22 + m2*m3*s23 + m3*m1*s31 + m3*m2*s32 + m3*m3*s33)/2"
  - id: square-of-difference
    kind: identity
    text: "r_ij = r_i - r_j. Square r_i - r_j and you get r_ij^2 = r_i^2 - 2 r_i . r_j + r_j^2"
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
    lhs: "dot(r1 - r2, r1 - r2)"
    rhs: "dot(r1, r1) - 2*dot(r1, r2) + dot(r2, r2)"
    survivors: >-
      sign @ given.r2 (r2 -> -r2) and swap-symbol y2 -> y1 @ given.r2: weak by the text. r_ij^2 = r_i^2 - 2 r_i . r_j
      + r_j^2 holds for every pair of vectors, as the text asserts for any two particles; -r2 and (x2, y1, z2) are
      still vectors, so each mutant is another true instance. The claim checks the expansion for independent symbolic
      components: no slip in the components of r1 or r2 can make it fail, only a slip in the expansion (lhs, rhs).
  - id: dot-product-solved
    kind: identity
    text: "Plug in for r_i . r_j: r_i . r_j = (1/2)(r_i^2 + r_j^2 - r_ij^2)"
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
    lhs: "dot(r1, r2)"
    rhs: "(dot(r1, r1) + dot(r2, r2) - dot(r1 - r2, r1 - r2))/2"
    survivors: >-
      swap-symbol z2 -> z1 @ given.r2: weak by the text. r_i . r_j = (r_i^2 + r_j^2 - r_ij^2)/2 holds for every pair
      of vectors, as the text asserts for any two particles; (x2, y2, z1) is still a vector, so the mutant is another
      true instance. No slip in the components of r1 or r2 can make it fail, only a slip in the two sides.
