source: {document: goldstein-solutions, chapter: 5, problem: "5.7", page: 114}
title: Stability of free rotation about the principal axes of an asymmetric body, from linearized Euler equations
# Page: counting the page breaks after the marker of page 106 (the lines that open with a space), 5.7 opens
# on page 114; the linearized equations and the frequencies are on page 115.
dimensions: true
symbols:
  I1: {positive: true, dimension: "M*L**2"}
  I2: {positive: true, dimension: "M*L**2"}
  I3: {positive: true, dimension: "M*L**2"}
  w1: {real: true, dimension: "1/T"}
  w2: {real: true, dimension: "1/T"}
  w3: {real: true, dimension: "1/T"}
  w1_dot: {real: true, dimension: "1/T**2"}
  A: {real: true, dimension: "1/T"}
  B: {real: true, dimension: "1/T"}
  d12: {positive: true, dimension: "M*L**2"}
  d23: {positive: true, dimension: "M*L**2"}
  k: {real: true, dimension: "1/T"}
  p: {real: true, dimension: "1/T"}
coordinates: [k, p]
claims:
  - id: perturbed-euler
    kind: identity
    text: >-
      omega = omega1 e1 + k e2 + p e3; the Euler equations I1 omega1' - omega2 omega3 (I2 - I3) = 0,
      I2 omega2' - omega3 omega1 (I3 - I1) = 0, I3 omega3' - omega1 omega2 (I1 - I2) = 0 become
      I1 omega1' - kp (I2 - I3) = 0, I2 k' - p omega1 (I3 - I1) = 0, I3 p' - omega1 k (I1 - I2) = 0
    note: >-
      OCR lost the dots. The left sides are Euler's equations (5.39') with N = 0 at omega2 = k, omega3 = p (k, p the
      coordinates, so d omega2/dt = k'); omega1' is the symbol w1_dot.
    given:
      W2: k
      W3: p
    lhs:
      - "I1*w1_dot - W2*W3*(I2 - I3)"
      - "I2*Dt(W2) - W3*w1*(I3 - I1)"
      - "I3*Dt(W3) - w1*W2*(I1 - I2)"
    rhs:
      - "I1*w1_dot - k*p*(I2 - I3)"
      - "I2*k_dot - p*w1*(I3 - I1)"
      - "I3*p_dot - w1*k*(I1 - I2)"
  - id: linearized
    kind: identity
    text: "Neglecting the product pk ~ 0, we see omega1 is constant from the first equation. Solving the other two yields k' = ((I3 - I1)/I2 omega1) p, p' = ((I1 - I2)/I3 omega1) k"
    note: >-
      The flattened fractions read (I3 - I1)/I2 and (I1 - I2)/I3. First-principles check against the torque-free Euler
      equations I omega' = L x omega (L = (I1 omega1, I2 k, I3 p) the body components of the angular momentum): the
      printed rates times I2 and I3 are its second and third components, and its first is the neglected product
      (I2 - I3) k p.
    given:
      kdot: "(I3 - I1)/I2*w1*p"
      pdot: "(I1 - I2)/I3*w1*k"
      Lv: "[I1*w1, I2*k, I3*p]"
      Wv: "[w1, k, p]"
    lhs: ["I2*kdot", "I3*pdot", "dot(cross(Lv, Wv), [1, 0, 0])"]
    rhs: ["dot(cross(Lv, Wv), [0, 1, 0])", "dot(cross(Lv, Wv), [0, 0, 1])", "(I2 - I3)*k*p"]
  - id: k-second-order
    kind: identity
    text: "To solve we may differentiate the first equation, and plug into the second: k' = ((I3 - I1)/I2 omega1) p -> k'' + ((I1 - I3)(I1 - I2)/(I2 I3) omega1^2) k = 0"
    note: "k'' = d/dt of ((I3 - I1)/I2 omega1) p with omega1 constant, then p' = ((I1 - I2)/I3 omega1) k."
    lhs: "subs(Dt((I3 - I1)/I2*w1*p), p_dot, (I1 - I2)/I3*w1*k) + (I1 - I3)*(I1 - I2)/(I2*I3)*w1**2*k"
    rhs: 0
  - id: k-solution
    kind: identity
    text: "Solve for k(t): k(t) = A e^(i Omega_1k t) + B e^(-i Omega_1k t) with Omega_1k = omega1 sqrt((I1 - I3)(I1 - I2)/(I2 I3))"
    note: "Checked: the printed k(t) satisfies k'' + ((I1 - I3)(I1 - I2)/(I2 I3) omega1^2) k = 0 (for either sign of the radicand)."
    given:
      Om: "w1*sqrt((I1 - I3)*(I1 - I2)/(I2*I3))"
      K: "A*exp(I*Om*t) + B*exp(-I*Om*t)"
    lhs: "diff(K, t, 2) + (I1 - I3)*(I1 - I2)/(I2*I3)*w1**2*K"
    rhs: 0
  - id: p-same-frequency
    kind: identity
    text: "Do this for p(t) and you get Omega_1k = Omega_1p = Omega_1"
    note: "Checked: differentiating p' = ((I1 - I2)/I3 omega1) k and putting in k' gives p'' + ((I1 - I3)(I1 - I2)/(I2 I3) omega1^2) p = 0, the equation of k."
    lhs: "subs(Dt((I1 - I2)/I3*w1*k), k_dot, (I3 - I1)/I2*w1*p) + (I1 - I3)*(I1 - I2)/(I2*I3)*w1**2*p"
    rhs: 0
  - id: cyclic-frequencies
    kind: identity
    text: >-
      Cyclic permutation for the other axes yields Omega_1 = omega1 sqrt((I1 - I3)(I1 - I2)/(I2 I3)),
      Omega_2 = omega2 sqrt((I2 - I1)(I2 - I3)/(I3 I1)), Omega_3 = omega3 sqrt((I3 - I2)(I3 - I1)/(I1 I2))
    note: >-
      First-principles check for each axis: for rotation about x_i perturbed by k and p along the other two axes
      (omega = omega1 e1 + k e2 + p e3, k e1 + omega2 e2 + p e3, k e1 + p e2 + omega3 e3), Euler's equations with N = 0
      and the product kp dropped give k' and p'; then k'' = -Omega_i^2 k with the printed Omega_i.
    given:
      O1: "w1*sqrt((I1 - I3)*(I1 - I2)/(I2*I3))"
      O2: "w2*sqrt((I2 - I1)*(I2 - I3)/(I3*I1))"
      O3: "w3*sqrt((I3 - I2)*(I3 - I1)/(I1*I2))"
    lhs:
      - "subs(Dt(p*w1*(I3 - I1)/I2), p_dot, w1*k*(I1 - I2)/I3) + O1**2*k"
      - "subs(Dt(w2*p*(I2 - I3)/I1), p_dot, k*w2*(I1 - I2)/I3) + O2**2*k"
      - "subs(Dt(p*w3*(I2 - I3)/I1), p_dot, w3*k*(I3 - I1)/I2) + O3**2*k"
    rhs: [0, 0, 0]
  - id: stability-signs
    kind: identity
    text: >-
      Note that the only unstable motion is about the x2 axis, because I2 < I3 and we obtain a negative sign under the
      square root, Omega_2 is imaginary ... only the largest and smallest moment of inertia rotations are stable
    note: >-
      With I1 < I2 < I3 (the text's ordering, written I2 = I1 + d12, I3 = I2 + d23 with d12, d23 > 0), the radicands of
      Omega_1 and Omega_3 are positive and that of Omega_2 negative.
    given:
      I2: "I1 + d12"
      I3: "I1 + d12 + d23"
    lhs:
      - "sign((I1 - I3)*(I1 - I2)/(I2*I3))"
      - "sign((I2 - I1)*(I2 - I3)/(I3*I1))"
      - "sign((I3 - I2)*(I3 - I1)/(I1*I2))"
    rhs: [1, -1, 1]
unchecked:
  - text: "Marion and Thornton give a clear analysis of the stability of a general rigid body. First lets define our object to have distinct principal moments of inertia, I1 < I2 < I3"
    reason: "a reference and the set-up; the ordering is used in stability-signs"
  - text: "we are told to neglect the product of components perpendicular to the axis of rotation. This is because k and p are so small; neglecting pk ~ 0, omega1 is constant from the first equation"
    reason: "the linearization, an approximation; the linearized equations are checked in linearized and k-second-order"
  - text: "Omega_2 is imaginary and the perturbation increases forever with time. Around the x2 axis we have unbounded motion. ... the intermediate principal axis of rotation is unstable"
    reason: "qualitative conclusion on boundedness, in prose; the signs it rests on are checked in stability-signs"
