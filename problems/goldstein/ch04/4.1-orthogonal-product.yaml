source: {document: goldstein-solutions, chapter: 4, problem: "4.1", page: 91}
title: Matrix multiplication is associative; the product of two orthogonal matrices is orthogonal
# Pages: the problem opens on page 91 (estimated: the homework opens before the marker of page 92, and
# there is no page-91 marker); q = sigma_x sigma_z, its orthogonality and the general proof are on page 92.
symbols:
  a11: real
  a12: real
  a13: real
  a21: real
  a22: real
  a23: real
  a31: real
  a32: real
  a33: real
  b11: real
  b12: real
  b13: real
  b21: real
  b22: real
  b23: real
  b31: real
  b32: real
  b33: real
  c11: real
  c12: real
  c13: real
  c21: real
  c22: real
  c23: real
  c31: real
  c32: real
  c33: real
  alpha1: real
  alpha2: real
  alpha3: real
  beta1: real
  beta2: real
  beta3: real
claims:
  - id: associative-square
    kind: identity
    text: >-
      Matrix associativity means A(BC) = (AB)C. The elements for any row i and column j are
      A(BC) = sum_k A_ik (sum_m B_km C_mj), (AB)C = sum_m (sum_k A_ik B_km) C_mj. Both the elements are the same.
    note: "Checked entry by entry for three general 3x3 matrices of independent symbols."
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23], [a31, a32, a33]])"
      B: "Matrix([[b11, b12, b13], [b21, b22, b23], [b31, b32, b33]])"
      C: "Matrix([[c11, c12, c13], [c21, c22, c23], [c31, c32, c33]])"
    lhs: "A*(B*C)"
    rhs: "(A*B)*C"
    survivors: >-
      swap-symbol c33 -> c12 @ given.C and sign @ given.C (C -> -C): weak by the text. A(BC) = (AB)C holds for every
      three 3x3 matrices, and the text asserts it for any; C with c12 in the corner, or with every entry negated, is
      still a 3x3 matrix, so each mutant is another instance of the same theorem. The claim checks the identity entry
      by entry for independent symbolic entries; no slip in an entry of A, B or C can make it fail.
  - id: associative-rectangular
    kind: identity
    text: "As long as the products are defined, and there are finite dimensions, matrix multiplication is associative: A(BC) = (AB)C"
    note: "Checked for general matrices of different shapes whose products are defined: A 2x3, B 3x2, C 2x3."
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23]])"
      B: "Matrix([[b11, b12], [b21, b22], [b31, b32]])"
      C: "Matrix([[c11, c12, c13], [c21, c22, c23]])"
    lhs: "A*(B*C)"
    rhs: "(A*B)*C"
    survivors: >-
      swap-symbol a13 -> a11 @ given.A: weak by the text. Associativity holds for any A (2x3), B (3x2), C (2x3) whose
      products are defined, as the text says; A with a11 repeated in place of a13 is still a 2x3 matrix, so the mutant
      is another true instance. Only a slip in the shapes could break it, and the shapes are not mutated.
  - id: sigma-x-orthogonal
    kind: derivation
    text: "sigma_x~ sigma_x = (0 1; 1 0)(0 1; 1 0) = (1 0; 0 1) = I"
    note: "The OCR lost the tilde (transpose) of the first factor here and throughout; read as sigma_x~ sigma_x, the definition A~A = I just above."
    given: {sx: "Matrix([[0, 1], [1, 0]])"}
    steps:
      - "transpose(sx)*sx"
      - "Matrix([[0, 1], [1, 0]])*Matrix([[0, 1], [1, 0]])"
      - "Matrix([[1, 0], [0, 1]])"
      - "eye(2)"
  - id: sigma-z-orthogonal
    kind: derivation
    text: "sigma_z~ sigma_z = (1 0; 0 -1)(1 0; 0 -1) = (1 0; 0 1) = I"
    note: "Tilde lost by the OCR, as above."
    given: {sz: "Matrix([[1, 0], [0, -1]])"}
    steps:
      - "transpose(sz)*sz"
      - "Matrix([[1, 0], [0, -1]])*Matrix([[1, 0], [0, -1]])"
      - "Matrix([[1, 0], [0, 1]])"
      - "eye(2)"
  - id: product-q
    kind: derivation
    text: "The product of these two: sigma_x sigma_z = (0 1; 1 0)(1 0; 0 -1) = (0 -1; 1 0) = q"
    given: {sx: "Matrix([[0, 1], [1, 0]])", sz: "Matrix([[1, 0], [0, -1]])"}
    steps:
      - "sx*sz"
      - "Matrix([[0, 1], [1, 0]])*Matrix([[1, 0], [0, -1]])"
      - "Matrix([[0, -1], [1, 0]])"
  - id: q-orthogonal
    kind: derivation
    text: "is also orthogonal: q~ q = (0 1; -1 0)(0 -1; 1 0) = (1 0; 0 1) = I"
    note: "Tilde lost by the OCR; the first printed factor (0 1; -1 0) is the transpose of q."
    given: {q: "Matrix([[0, 1], [1, 0]])*Matrix([[1, 0], [0, -1]])"}
    steps:
      - "transpose(q)*q"
      - "Matrix([[0, 1], [-1, 0]])*Matrix([[0, -1], [1, 0]])"
      - "Matrix([[1, 0], [0, 1]])"
      - "eye(2)"
  - id: product-regrouped
    kind: identity
    text: >-
      (AB)~(AB) = sum_k (AB)~_ik (AB)_kj = sum_k (AB)_ki (AB)_kj = sum_{k,s,r} a_ks b_si a_kr b_rj
      = sum b_si a_ks a_kr b_rj = sum b_si (A~A)_sr b_rj
    note: >-
      The OCR lost the tildes: "ABAB" is (AB)~(AB) and "(AA)_sr" is (A~A)_sr. The chain regroups the entries
      of (AB)~(AB) as those of B~(A~A)B; it holds for any matrices (no orthogonality used yet), and is checked
      entry by entry for general 3x3 A and B.
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23], [a31, a32, a33]])"
      B: "Matrix([[b11, b12, b13], [b21, b22, b23], [b31, b32, b33]])"
    lhs: "transpose(A*B)*(A*B)"
    rhs: "transpose(B)*(transpose(A)*A)*B"
    survivors: >-
      swap-symbol a13 -> a32 @ given.A: weak by the text. The regrouping (AB)~(AB) = B~(A~A)B holds for any A and B
      (the text uses no orthogonality at this point, and the claim checks general 3x3 matrices); A with a32 repeated
      in place of a13 is still a 3x3 matrix, so the mutant is another true instance.
  - id: product-orthogonal
    kind: derivation
    text: >-
      if A~A = 1, B~B = 1: (AB)~(AB) = sum b_si (A~A)_sr b_rj = sum b_si delta_sr b_rj = (B~B)_ij = delta_ij.
      Therefore the whole matrix is I and the product (AB)~(AB) = I is orthogonal.
    note: >-
      Checked for two general rotation matrices A and B, each a product Rz Rx Rz of three rotations with
      independent angles (orthogonal matrices of determinant 1; reflections are not sampled).
    given:
      A: >-
        Matrix([[cos(alpha1), -sin(alpha1), 0], [sin(alpha1), cos(alpha1), 0], [0, 0, 1]])
        *Matrix([[1, 0, 0], [0, cos(alpha2), -sin(alpha2)], [0, sin(alpha2), cos(alpha2)]])
        *Matrix([[cos(alpha3), -sin(alpha3), 0], [sin(alpha3), cos(alpha3), 0], [0, 0, 1]])
      B: >-
        Matrix([[cos(beta1), -sin(beta1), 0], [sin(beta1), cos(beta1), 0], [0, 0, 1]])
        *Matrix([[1, 0, 0], [0, cos(beta2), -sin(beta2)], [0, sin(beta2), cos(beta2)]])
        *Matrix([[cos(beta3), -sin(beta3), 0], [sin(beta3), cos(beta3), 0], [0, 0, 1]])
    steps:
      - "transpose(A*B)*(A*B)"
      - "transpose(B)*(transpose(A)*A)*B"
      - "transpose(B)*eye(3)*B"
      - "transpose(B)*B"
      - "eye(3)"
    survivors: >-
      drop-factor @ given.A (the middle Rx(alpha2) dropped, A = Rz(alpha1) Rz(alpha3)): weak by the text. The text
      proves (AB)~(AB) = I for any orthogonal A and B; the mutated A is a rotation about z by alpha1 + alpha3, still
      orthogonal, so every step still holds. The claim checks the chain for general rotations A and B (three Euler
      angles each); a slip that keeps A orthogonal cannot be caught, while one that does not (transpose(A)*A no longer
      eye(3)) fails the step to transpose(B)*eye(3)*B.
unchecked:
  - text: "Orthogonality may be defined by A~A = I"
    reason: a definition; the claims below use it
  - text: "The Pauli spin matrices sigma_x and sigma_z are both orthogonal."
    reason: "a summary of the two products that follow, which are checked (sigma-x-orthogonal, sigma-z-orthogonal)"
  - text: "They only differ in the order of addition."
    reason: "prose justification of associativity; the equality of the elements is checked"
