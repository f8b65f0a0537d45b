source: {document: goldstein-solutions, chapter: 4, problem: "4.10", page: 93}
title: "Properties of the matrix exponential A = e^B"
# Pages: the problem opens on page 93 (statement, second-order terms, the k-th order term of e^B e^C);
# the binomial expansion, A^-1 = e^-B and e^(CBC^-1) = CAC^-1 are on page 94, the orthogonality of A on
# page 94 or 95 (there is no page-95 marker).
symbols:
  a: real
  b: real
  c: real
  d: real
  f: real
  g: real
  h: real
  p: real
  q: real
  r: real
  s: real
  w: real
  u1: real
  u2: real
  u3: real
  k: {integer: true, range: [0, 8]}
claims:
  - id: second-order-product
    kind: identity
    text: "(1 + B + B^2/2 + O(B^3))(1 + C + C^2/2 + O(C^3)) = 1 + C + C^2/2 + B + BC + B^2/2 + O(3)"
    note: >-
      O(3) (the text: "higher order terms with products of 3 or more matrices") is written out for the truncated
      series: BC^2/2 + B^2C/2 + B^2C^2/4. This step needs no commutation; checked for general 2x2 B and C.
    given:
      B: "Matrix([[a, b], [c, d]])"
      C: "Matrix([[f, g], [h, p]])"
    lhs: "(eye(2) + B + B**2/2)*(eye(2) + C + C**2/2)"
    rhs: "eye(2) + C + C**2/2 + B + B*C + B**2/2 + (B*C**2/2 + B**2*C/2 + B**2*C**2/4)"
  - id: second-order-regrouped
    kind: derivation
    text: >-
      This is 1 + (B + C) + (1/2)(C^2 + 2BC + B^2) + O(3) = 1 + (B + C) + (B + C)^2/2 + O(3),
      because BC = CB
    note: >-
      The terms through second order, with O(3) dropped on every side. Checked for a commuting pair:
      B = a + b sigma_x and C = c + d sigma_x (general 2x2 matrices of the form (x y; y x)). The last step needs BC = CB.
    given:
      B: "Matrix([[a, b], [b, a]])"
      C: "Matrix([[c, d], [d, c]])"
    steps:
      - "eye(2) + C + C**2/2 + B + B*C + B**2/2"
      - "eye(2) + (B + C) + (C**2 + 2*B*C + B**2)/2"
      - "eye(2) + (B + C) + (B + C)**2/2"
    survivors: >-
      sign @ given.C (C -> -C = (-c -d; -d -c)): equivalent. -C is of the same form (x y; y x) at x = -c, y = -d, with
      c and d free reals, so the mutant is the claim at other values of its own symbols: B and -C still commute, which
      is all the regrouping needs.
  - id: kth-order-binomial
    kind: derivation
    text: >-
      the k-th order term of e^B e^C is sum_0^k B^(k-j) C^j/((k - j)! j!); using the binomial expansion on the right
      hand side: (B + C)^k/k! = (1/k!) sum_0^k k!/((k - j)! j!) B^(k-j) C^j = sum_0^k B^(k-j) C^j/((k - j)! j!)
    note: >-
      Checked with commuting scalars b, c in place of the commuting matrices B, C (the binomial expansion uses only
      BC = CB), for integer k from 0 to 8. The steps run from (B + C)^k/k! to the k-th order term of e^B e^C.
      The first step (the binomial theorem for a symbolic k) stays numeric: neither backend evaluates the sum in
      closed form (Maxima leaves 'sum(...) - (b + c)^k); its 100 samples take k from 0 to 8 (the numeric fallback
      substitutes the exact integer k, so that the Sum's upper limit and factorial(k - j) are evaluated as written).
      kth-order-binomial-k2 and kth-order-binomial-k5 check the same chain at fixed k, where both backends prove it.
      The second step both backends prove for symbolic k.
    steps:
      - "(b + c)**k/factorial(k)"
      - "1/factorial(k)*Sum(factorial(k)/(factorial(k - j)*factorial(j))*b**(k - j)*c**j, (j, 0, k))"
      - "Sum(b**(k - j)*c**j/(factorial(k - j)*factorial(j)), (j, 0, k))"
    where: ["k >= 0"]
  - id: kth-order-binomial-k2
    kind: derivation
    text: "(B + C)^k/k! = (1/k!) sum_0^k k!/((k - j)! j!) B^(k-j) C^j = sum_0^k B^(k-j) C^j/((k - j)! j!), at k = 2"
    note: "The chain of kth-order-binomial at the fixed order k = 2, with commuting scalars b, c."
    given: {k: "2"}
    steps:
      - "(b + c)**k/factorial(k)"
      - "1/factorial(k)*Sum(factorial(k)/(factorial(k - j)*factorial(j))*b**(k - j)*c**j, (j, 0, k))"
      - "Sum(b**(k - j)*c**j/(factorial(k - j)*factorial(j)), (j, 0, k))"
    survivors: >-
      coefficient 2 -> 3 @ given.k and sign @ given.k (k = -2): weak by the text. The printed chain is the binomial
      theorem at every order k; at k = 3 it is another true instance (the third-order term). k = -2 is no order at
      all: SymPy's 1/factorial(-2) is 0 (1/Gamma at a pole) and it evaluates the sum over j from 0 to -2 to 0, so
      every step is 0 and the chain reads 0 = 0 = 0. A slip in the fixed order gives either another instance of the
      theorem or this degenerate one; what the claim checks is the chain's algebra (the binomial coefficients and the
      cancelled k!) at the order it fixes.
  - id: kth-order-binomial-k5
    kind: derivation
    text: "(B + C)^k/k! = (1/k!) sum_0^k k!/((k - j)! j!) B^(k-j) C^j = sum_0^k B^(k-j) C^j/((k - j)! j!), at k = 5"
    note: "The chain of kth-order-binomial at the fixed order k = 5, with commuting scalars b, c."
    given: {k: "5"}
    steps:
      - "(b + c)**k/factorial(k)"
      - "1/factorial(k)*Sum(factorial(k)/(factorial(k - j)*factorial(j))*b**(k - j)*c**j, (j, 0, k))"
      - "Sum(b**(k - j)*c**j/(factorial(k - j)*factorial(j)), (j, 0, k))"
    survivors: >-
      sign @ given.k (k = -5) and coefficient 5 -> 6 @ given.k: weak by the text. The printed chain is the binomial
      theorem at every order k; at k = 6 it is another true instance. At k = -5 SymPy's 1/factorial(-5) is 0 (1/Gamma
      at a pole) and the sum over j from 0 to -5 evaluates to 0, so every step is 0 and the chain reads 0 = 0 = 0. A
      slip in the fixed order gives another instance of the theorem or this degenerate one; the claim checks the
      chain's algebra at the order it fixes.
  - id: kth-order-matrices
    kind: identity
    text: "sum_0^k B^(k-j) C^j/((k - j)! j!) = (B + C)^k/k!, for commuting B and C"
    note: "The same equality for the commuting pair B = (a b; b a), C = (c d; d c), at k = 3, the sum written out."
    given:
      B: "Matrix([[a, b], [b, a]])"
      C: "Matrix([[c, d], [d, c]])"
    lhs: "B**3/6 + B**2*C/2 + B*C**2/2 + C**3/6"
    rhs: "(B + C)**3/factorial(3)"
  - id: exp-sum
    kind: identity
    text: "e^B e^C = e^(B+C), providing B and C commute"
    note: "Checked for the commuting pair B = (a b; b a), C = (c d; d c)."
    given:
      B: "Matrix([[a, b], [b, a]])"
      C: "Matrix([[c, d], [d, c]])"
    lhs: "exp(B)*exp(C)"
    rhs: "exp(B + C)"
  - id: exp-sum-rotations
    kind: identity
    text: "e^B e^C = e^(B+C), providing B and C commute"
    note: "Checked for a commuting pair of 3x3 matrices: B = a K + b, C = c K + d, with K the generator of rotations about z."
    given:
      K: "Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 0]])"
      B: "a*K + b*eye(3)"
      C: "c*K + d*eye(3)"
    lhs: "exp(B)*exp(C)"
    rhs: "exp(B + C)"
    survivors: >-
      drop-term @ given.B (B = b eye(3)) and swap-symbol c -> d @ given.C (C = d K + d eye(3)): weak by the text. The
      text asserts e^B e^C = e^(B+C) for any commuting B and C; any two matrices x K + y eye(3) commute, and a
      multiple of the identity commutes with everything, so both mutants are still commuting pairs and true instances.
      The claim checks one commuting family; a slip that keeps the pair commuting cannot be caught by any choice of
      it.
  - id: inverse-steps
    kind: derivation
    text: >-
      A^-1 A e^-B = 1 e^-B, A^-1 e^B e^-B = e^-B, and from our above proof we know e^B e^C = e^(B+C), so
      A^-1 e^(B-B) = e^-B. Presto, A^-1 = e^-B
    note: >-
      The chain multiplies A^-1 by e^B e^-B = e^(B-B) = 1 (B and -B commute). Checked for a general upper
      triangular 2x2 B (a general 2x2 B is checked in inverse).
    given:
      B: "Matrix([[a, b], [0, d]])"
      A: "exp(B)"
    steps:
      - "inv(A)*A*exp(-B)"
      - "inv(A)*exp(B)*exp(-B)"
      - "inv(A)*exp(B - B)"
      - "exp(-B)"
    survivors: >-
      swap-symbol a -> b @ given.B ((b b; 0 d)) and coefficient 0 -> 1 @ given.B ((a b; 1 d)): weak by the text. Every
      step holds for any square B (B and -B always commute, so e^B e^-B = e^(B-B) = 1), so each mutated B is another
      true instance: the first still upper triangular, the second a general 2x2 matrix, the case of inverse, numeric
      for the reason given there.
  - id: inverse
    kind: identity
    text: "A^-1 = e^-B"
    note: >-
      Checked for a general 2x2 B. The verdict stays numeric (100 samples agree): the exponential of a general 2x2
      matrix carries the root of (a - d)^2 + 4bc, which neither backend simplifies away within the time limit
      (a limit of the harness, not of the text). inverse-steps proves it for an upper triangular B.
    given:
      B: "Matrix([[a, b], [c, d]])"
    lhs: "inv(exp(B))"
    rhs: "exp(-B)"
    survivors: >-
      swap-symbol c -> b @ given.B ((a b; b d)) and swap-symbol d -> b @ given.B ((a b; c b)): weak by the text. e^-B
      is the inverse of e^B for every B, as the text asserts; both mutated B are still 2x2 matrices, so both mutants
      are true instances, numeric for the same reason as the claim (the root of the discriminant in the exponential).
  - id: similarity-series-square
    kind: derivation
    text: "sum_0^inf (1/n!)(CBC^-1)^n = 1 + CBC^-1 + CBC^-1CBC^-1/2 + ...: the middle C^-1C terms cancel out"
    note: "The second-order term: (CBC^-1)^2 = CBC^-1CBC^-1 = CB^2C^-1, for general 2x2 B and invertible C."
    given:
      B: "Matrix([[a, b], [c, d]])"
      C: "Matrix([[p, q], [r, s]])"
    where: ["p*s - q*r != 0"]
    steps:
      - "(C*B*inv(C))**2"
      - "C*B*inv(C)*C*B*inv(C)"
      - "C*B**2*inv(C)"
    survivors: >-
      swap-symbol a -> p @ given.B (B = (p b; c d)): weak by the text. (CBC^-1)^2 = CB^2C^-1 holds for every B and
      every invertible C; B sharing the entry p with C is still a 2x2 matrix, so the mutant is another true instance.
  - id: similarity-series-cube
    kind: derivation
    text: "... + CBC^-1CBC^-1CBC^-1.../n! + ...: how they cancel each out n times, leaving C and C^-1 on the outside of the B's"
    note: "The third-order term: (CBC^-1)^3 = CBC^-1CBC^-1CBC^-1 = CB^3C^-1, for general 2x2 B and invertible C."
    given:
      B: "Matrix([[a, b], [c, d]])"
      C: "Matrix([[p, q], [r, s]])"
    where: ["p*s - q*r != 0"]
    steps:
      - "(C*B*inv(C))**3"
      - "C*B*inv(C)*C*B*inv(C)*C*B*inv(C)"
      - "C*B**3*inv(C)"
    survivors: >-
      swap-symbol p -> d @ given.C (C = (d q; r s)) and sign @ given.B (B -> -B): weak by the text. (CBC^-1)^3 =
      CB^3C^-1 holds for every B and every invertible C; C sharing d with B is still invertible at generic points, and
      -B is still a 2x2 matrix (both sides are odd in B), so both mutants are true instances of the cancellation the
      text shows.
  - id: similarity
    kind: identity
    text: "sum_0^inf (1/n!)(CBC^-1)^n = sum_0^inf (1/n!) C B^n C^-1 = C e^B C^-1; A = e^B and we therefore have e^(CBC^-1) = CAC^-1"
    note: "Checked for B = (a b; b a) and a general invertible 2x2 C."
    given:
      B: "Matrix([[a, b], [b, a]])"
      C: "Matrix([[p, q], [r, s]])"
      A: "exp(B)"
    where: ["p*s - q*r != 0"]
    lhs: "exp(C*B*inv(C))"
    rhs: "C*A*inv(C)"
    survivors: >-
      swap-symbol b -> r @ given.B (B = (a r; b a)): weak by the text. e^(CBC^-1) = C e^B C^-1 holds for every B and
      every invertible C; the mutated B is no longer of the claim's form (a b; b a) but is still a 2x2 matrix, so the
      mutant is a true instance (numeric only, since the exponential of that B carries the root of r b, which the
      backends do not simplify).
  - id: orthogonal-steps
    kind: derivation
    text: >-
      if B is antisymmetric, B~ = -B: A~ = (sum_0^inf B^n/n!)~ = sum_0^inf B~^n/n! = sum_0^inf (-B)^n/n! = e^-B.
      But from our second proof, we know that e^-B = A^-1, so A~ = A^-1
    note: >-
      The OCR lost the tildes ("-B = B" is B~ = -B, "A = A^-1" is A~ = A^-1). Checked for the general antisymmetric
      2x2 B = (0 -w; w 0).
    given:
      B: "Matrix([[0, -w], [w, 0]])"
      A: "exp(B)"
    steps:
      - "transpose(A)"
      - "exp(transpose(B))"
      - "exp(-B)"
      - "inv(A)"
  - id: orthogonal-3x3
    kind: identity
    text: "A is orthogonal if B is antisymmetric: A~ = A^-1, i.e. A~A = 1"
    note: >-
      Checked for the general antisymmetric 3x3 B. The verdict stays numeric (100 samples agree): the exponential
      carries sin and cos of sqrt(u1^2 + u2^2 + u3^2), which neither backend reduces within the time limit (a limit
      of the harness). orthogonal-steps proves the 2x2 case.
    given:
      B: "Matrix([[0, -u3, u2], [u3, 0, -u1], [-u2, u1, 0]])"
      A: "exp(B)"
    lhs: "transpose(A)*A"
    rhs: "eye(3)"
unchecked:
  - text: "A = e^B = 1 + B + B^2/2 + ... + B^n/n! + ..."
    reason: "the definition of the matrix exponential (the harness's exp of a matrix)"
  - text: "1 + (B + C) + (B + C)^2/2 + O(3) = e^(B+C)"
    reason: "a truncated series, equal to e^(B+C) only up to third-order terms; the full identity is checked in exp-sum"
  - text: "Looking at the kth order terms ... we get the same term. QED. (a proof of the binomial expansion is given in Riley, Hobson, Bence)"
    reason: "the structure of the proof and a reference; the k-th order equality itself is checked in kth-order-binomial"
  - text: "We remember that A^-1 A = 1 and throw e^-B on the right"
    reason: "the definition of the inverse and a description of the next step (checked in inverse-steps)"
  - text: "Do you see how the middle C^-1C terms cancel out? And how they cancel each out n times?"
    reason: "prose; the cancellation is checked for n = 2 and n = 3 (similarity-series-square, similarity-series-cube)"
