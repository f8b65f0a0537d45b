source: {document: goldstein-solutions, chapter: 4, problem: "4.2", page: 92}
title: "The transpose and the adjoint of a product: (AB)~ = B~A~, (AB)+ = B+A+"
# Pages: the problem opens on page 92; the last line, (AB)+ = B+A+, is on page 93.
symbols:
  a11: complex
  a12: complex
  a13: complex
  a21: complex
  a22: complex
  a23: complex
  a31: complex
  a32: complex
  a33: complex
  b11: complex
  b12: complex
  b13: complex
  b21: complex
  b22: complex
  b23: complex
  b31: complex
  b32: complex
  b33: complex
claims:
  - id: transpose-product
    kind: identity
    text: >-
      For transposed matrices (AB)~ = (AB)~_ij = (AB)_ji = sum a_js b_si = sum b_si a_js = sum B~_is A~_sj = (B~A~)_ij = B~A~
    note: >-
      The OCR lost every tilde (transpose): "AB = ABij = ABji = ... = (BA)ij = BA" is read as above. The chain
      compares the (i, j) entries of (AB)~ and B~A~; checked entry by entry for general 3x3 matrices with complex entries.
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23], [a31, a32, a33]])"
      B: "Matrix([[b11, b12, b13], [b21, b22, b23], [b31, b32, b33]])"
    lhs: "transpose(A*B)"
    rhs: "transpose(B)*transpose(A)"
    survivors: >-
      swap-symbol b13 -> b32 @ given.B: weak by the text. (AB)~ = B~A~ holds for any A and B, as the text asserts; B
      with b32 repeated in place of b13 is still a 3x3 matrix, so the mutant is another true instance. No slip in an
      entry can make the identity fail.
  - id: transpose-product-rectangular
    kind: identity
    text: "(AB)~ = B~A~"
    note: "The same property for matrices of different shapes whose product is defined: A 2x3, B 3x2."
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23]])"
      B: "Matrix([[b11, b12], [b21, b22], [b31, b32]])"
    lhs: "transpose(A*B)"
    rhs: "transpose(B)*transpose(A)"
    survivors: >-
      sign @ given.A (A -> -A) and swap-symbol b12 -> b21 @ given.B: weak by the text. (AB)~ = B~A~ holds for any A
      (2x3) and B (3x2); -A and B with b21 repeated are still such matrices (and the identity is linear in A), so both
      mutants are true instances.
  - id: adjoint-definition
    kind: identity
    text: "As for the complex conjugate, (AB)+ = (AB)~*"
    note: "The OCR lost the tilde: (AB)* is read as (AB)~*. The adjoint is the complex conjugate of the transpose."
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23], [a31, a32, a33]])"
      B: "Matrix([[b11, b12, b13], [b21, b22, b23], [b31, b32, b33]])"
    lhs: "transpose(conjugate(A*B))"
    rhs: "conjugate(transpose(A*B))"
    survivors: >-
      sign @ given.B (B -> -B) and swap-symbol a13 -> a33 @ given.A: weak by the text. The transpose of the conjugate
      is the conjugate of the transpose for any matrix, here AB; -B and A with a33 repeated still make a 3x3 product,
      so both mutants are true instances.
  - id: adjoint-product
    kind: derivation
    text: "From our above answer (AB)~ = B~A~, and so we have (AB)+ = (AB)~* = (B~A~)* = B~*A~* = B+A+"
    note: >-
      The OCR lost the tildes: "(AB)+ = (AB)* = (BA)* = B*A* = B+A+" is read as above. The first step writes the
      adjoint as transpose(conjugate(.)), the last one B+A+ likewise; checked for general 3x3 complex matrices.
    given:
      A: "Matrix([[a11, a12, a13], [a21, a22, a23], [a31, a32, a33]])"
      B: "Matrix([[b11, b12, b13], [b21, b22, b23], [b31, b32, b33]])"
    steps:
      - "transpose(conjugate(A*B))"
      - "conjugate(transpose(A*B))"
      - "conjugate(transpose(B)*transpose(A))"
      - "conjugate(transpose(B))*conjugate(transpose(A))"
      - "transpose(conjugate(B))*transpose(conjugate(A))"
    survivors: >-
      sign @ given.A (A -> -A) and swap-symbol a22 -> a23 @ given.A: weak by the text. (AB)+ = B+A+ and every step of
      the chain hold for any complex A and B; -A and A with a23 repeated are still 3x3 complex matrices, so both
      mutants are true instances.
