source: {document: goldstein-solutions, chapter: 1, problem: "1.3", page: 9}
title: Two particles obeying M R'' = F(e) and dL/dt = N(e) satisfy the weak and strong laws of action and reaction
note: >-
  Dimensions: (a1, a2, a3) are the components of the internal force F21 and, in cross-product-magnitude,
  of the generic vector A; (b1, b2, b3), those of B, are taken as lengths (the product in question is r12 x F21).
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  F1x: {real: true, dimension: "M*L/T**2"}
  F1y: {real: true, dimension: "M*L/T**2"}
  F1z: {real: true, dimension: "M*L/T**2"}
  F2x: {real: true, dimension: "M*L/T**2"}
  F2y: {real: true, dimension: "M*L/T**2"}
  F2z: {real: true, dimension: "M*L/T**2"}
  a1: {real: true, dimension: "M*L/T**2"}
  a2: {real: true, dimension: "M*L/T**2"}
  a3: {real: true, dimension: "M*L/T**2"}
  b1: {real: true, dimension: L}
  b2: {real: true, dimension: L}
  b3: {real: true, dimension: L}
  lam: {real: true, dimension: "M/T**2"}
  x1: {real: true, dimension: L}
  y1: {real: true, dimension: L}
  z1: {real: true, dimension: L}
  x2: {real: true, dimension: L}
  y2: {real: true, dimension: L}
  z2: {real: true, dimension: L}
coordinates: [x1, y1, z1, x2, y2, z2]
claims:
  - id: internal-forces-cancel
    kind: identity
    text: >-
      The equations governing the individual particles are p1' = F1(e) + F21, p2' = F2(e) + F12. Assuming the
      equation of motion M R'' = F(e) to be true, p1' + p2' = F1(e) + F21 + F2(e) + F12 must give F12 + F21 = 0
    note: >-
      OCR lost the overdots (p1 is p1-dot). Checked for explicit components: the internal forces are defined by
      the individual equations of motion, F21 = m1 r1'' - F1(e), F12 = m2 r2'' - F2(e), with R the centre of
      mass; then F12 + F21 = M R'' - F(e) identically, so M R'' = F(e) holds exactly when F12 + F21 = 0.
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
      F1e: "[F1x, F1y, F1z]"
      F2e: "[F2x, F2y, F2z]"
      F21: "m1*Dt(Dt(r1)) - F1e"
      F12: "m2*Dt(Dt(r2)) - F2e"
    lhs: "F12 + F21"
    rhs: "M*Dt(Dt(R)) - (F1e + F2e)"
    survivors: >-
      swap-symbol z2 -> z1 @ given.r2: weak by the text. With F21 and F12 defined by the individual equations of
      motion, F12 + F21 = M R'' - F(e) holds identically for any two trajectories r1(t), r2(t), as the text argues for
      any two particles; (x2, y2, z1) is still a trajectory (the second particle at the first one's height), so the
      mutant is another true instance. No slip in a component of a position can make the identity fail.
  - id: momentum-sum
    kind: identity
    text: "p1' + p2' = M R'': the total momentum changes as the centre of mass accelerates"
    note: "The step the argument uses implicitly: with p_i = m_i r_i' and R = (m1 r1 + m2 r2)/M, p1' + p2' = M R''."
    given:
      M: "m1 + m2"
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      R: "(m1*r1 + m2*r2)/M"
    lhs: "Dt(m1*Dt(r1)) + Dt(m2*Dt(r2))"
    rhs: "M*Dt(Dt(R))"
  - id: internal-torque-remains
    kind: identity
    text: >-
      If the particles obey dL/dt = N(e) then the time rate of change of the total angular momentum is only equal
      to the total external torque; that is, the internal torque contribution is null
    note: >-
      Checked as: with F21 = m1 r1'' - F1(e), F12 = m2 r2'' - F2(e) (the individual equations of motion),
      dL/dt - N(e) = r1 x F21 + r2 x F12 identically, so dL/dt = N(e) exactly when the internal torque vanishes.
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      F1e: "[F1x, F1y, F1z]"
      F2e: "[F2x, F2y, F2z]"
      F21: "m1*Dt(Dt(r1)) - F1e"
      F12: "m2*Dt(Dt(r2)) - F2e"
      L: "cross(r1, m1*Dt(r1)) + cross(r2, m2*Dt(r2))"
      Ne: "cross(r1, F1e) + cross(r2, F2e)"
    lhs: "Dt(L) - Ne"
    rhs: "cross(r1, F21) + cross(r2, F12)"
    survivors: >-
      swap-symbol y2 -> y1 @ given.r2: weak by the text. With F21 and F12 defined by the individual equations of
      motion, dL/dt - N(e) = r1 x F21 + r2 x F12 holds identically for any two trajectories, which is what the text
      uses; (x2, y1, z2) is still a trajectory, so the mutant is another true instance. No slip in a component of a
      position can make the identity fail.
  - id: internal-torque
    kind: derivation
    text: "For two particles, the internal torque contribution is r1 x F21 + r2 x F12 = r1 x F21 + r2 x (-F21) = (r1 - r2) x F21 = r12 x F21 = 0"
    note: "F21 = (a1, a2, a3) is a generic vector and F12 = -F21 (the weak law found above); the final '= 0' is the condition imposed, checked in strong-law-torque."
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      F21: "[a1, a2, a3]"
      F12: "-F21"
    steps:
      - "cross(r1, F21) + cross(r2, F12)"
      - "cross(r1, F21) + cross(r2, -F21)"
      - "cross(r1 - r2, F21)"
    survivors: >-
      swap-symbol x2 -> x1 @ given.r2: weak by the text. r1 x F21 + r2 x (-F21) = (r1 - r2) x F21 is the
      distributivity of the cross product, true for every r1, r2 and F21, as the text asserts for any two particles;
      (x1, y2, z2) is still a vector, so the mutant is another true instance. Only a slip in the steps themselves (a
      sign of F12, the order of a cross product) can make the derivation fail.
  - id: strong-law-torque
    kind: identity
    text: "r12 x F21 = 0 when r12 and F21 both lie on the line joining the two particles"
    given:
      r1: "[x1, y1, z1]"
      r2: "[x2, y2, z2]"
      F21: "lam*(r1 - r2)"
    lhs: "cross(r1 - r2, F21)"
    rhs: "[0, 0, 0]"
  - id: cross-product-magnitude
    kind: identity
    text: "|A x B| = A B sin(theta), so the cross product vanishes only when the angle between them is zero"
    note: "Checked squared, with cos(theta) = A . B/(A B): |A x B|^2 = A^2 B^2 (1 - cos^2 theta) = A^2 B^2 sin^2 theta."
    given:
      A: "[a1, a2, a3]"
      B: "[b1, b2, b3]"
      costheta: "dot(A, B)/sqrt(dot(A, A)*dot(B, B))"
    lhs: "dot(cross(A, B), cross(A, B))"
    rhs: "dot(A, A)*dot(B, B)*(1 - costheta**2)"
    where: ["dot(A, A) > 0", "dot(B, B) > 0"]
    survivors: >-
      swap-symbol b3 -> b2 @ given.B: weak by the text. |A x B|^2 = A^2 B^2 (1 - cos^2 theta) with cos theta = A .
      B/(A B) is Lagrange's identity, true for every pair of nonzero vectors, as the text asserts; B = (b1, b2, b2) is
      still such a vector, so the mutant is another true instance.
unchecked:
  - text: "if the particles satisfy the strong law of action and reaction then they will automatically satisfy the weak law"
    reason: a logical remark on the definitions of the two laws
  - text: "The argument may be generalized to a system with arbitrary number of particles"
    reason: remark of the problem statement; the check is for two particles
