source: {document: goldstein-solutions, chapter: 1, problem: "1.22", page: 40}
title: Lagrangian and equations of motion of the plane double pendulum
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  l1: {positive: true, dimension: L}
  l2: {positive: true, dimension: L}
  g: {positive: true, dimension: "L/T**2"}
  theta1: {real: true, dimension: 1}
  theta2: {real: true, dimension: 1}
coordinates: [theta1, theta2]
claims:
  - id: t1
    kind: identity
    text: "T1 = (1/2) m l1^2 theta1'^2"
    note: >-
      Page 40 estimated: the problem opens the page before the marker of page 41. The text writes m for m1 in
      T1 and L1 and for m2 in V2; read as m1 and m2. y is measured downward from the support. First-principles
      check with the first mass at (l1 sin theta1, l1 cos theta1). OCR lost the overdots.
    lhs: "m1*l1**2*theta1_dot**2/2"
    rhs: "m1*(Dt(l1*sin(theta1))**2 + Dt(l1*cos(theta1))**2)/2"
  - id: v1
    kind: identity
    text: "V1 = -m1 g l1 cos theta1"
    note: >-
      First-principles check: V1 is the potential of the weight (0, m1 g) (y downward) on the first mass at
      (l1 sin theta1, l1 cos theta1), as in t1: -dV1/dt is the weight's power, F . r1'.
    given: {V1: "-m1*g*l1*cos(theta1)"}
    lhs: "-Dt(V1)"
    rhs: "dot([0, m1*g], Dt([l1*sin(theta1), l1*cos(theta1)]))"
  - id: l1
    kind: identity
    text: "L1 = T1 - V1 = (1/2) m l1 theta1'^2 + m g l1 cos theta1"
    note: "The OCR shows l1 without the square that T1 has one line earlier (written l21 there); read as printed."
    lhs: "m1*l1*theta1_dot**2/2 + m1*g*l1*cos(theta1)"
    rhs: "m1*l1**2*theta1_dot**2/2 - (-m1*g*l1*cos(theta1))"
    expect: false
    consequence: step
    erratum: "T1 - V1 = (1/2) m1 l1^2 theta1'^2 + m1 g l1 cos theta1: the length l1 is not squared in L1 (the slip recurs in the sum L1 + L2 and is corrected silently in the simplified L)."
  - id: l1-corrected
    kind: identity
    text: "(corrected) L1 = (1/2) m1 l1^2 theta1'^2 + m1 g l1 cos theta1"
    corrects: l1
    lhs: "m1*l1**2*theta1_dot**2/2 + m1*g*l1*cos(theta1)"
    rhs: "m1*(Dt(l1*sin(theta1))**2 + Dt(l1*cos(theta1))**2)/2 + m1*g*l1*cos(theta1)"
  - id: t2
    kind: derivation
    text: >-
      x2 = l1 sin theta1 + l2 sin theta2, y2 = l1 cos theta1 + l2 cos theta2, T2 = (1/2) m2 (x2'^2 + y2'^2)
      = (1/2) m2 (l1^2 sin^2 theta1 theta1'^2 + 2 l1 l2 sin theta1 sin theta2 theta1' theta2' + l2^2 sin^2 theta2 theta2'^2
      + l1^2 cos^2 theta1 theta1'^2 + 2 l1 l2 cos theta1 cos theta2 theta1' theta2' + l2^2 cos^2 theta2 theta2'^2)
      = (1/2) m2 (l1^2 theta1'^2 + l2^2 theta2'^2 + 2 l1 l2 cos(theta1 - theta2) theta1' theta2')
    given: {X2: "l1*sin(theta1) + l2*sin(theta2)", Y2: "l1*cos(theta1) + l2*cos(theta2)"}
    steps:
      - "m2*(Dt(X2)**2 + Dt(Y2)**2)/2"
      - "m2/2*(l1**2*sin(theta1)**2*theta1_dot**2 + 2*l1*l2*sin(theta1)*sin(theta2)*theta1_dot*theta2_dot + l2**2*sin(theta2)**2*theta2_dot**2 + l1**2*cos(theta1)**2*theta1_dot**2 + 2*l1*l2*cos(theta1)*cos(theta2)*theta1_dot*theta2_dot + l2**2*cos(theta2)**2*theta2_dot**2)"
      - "m2/2*(l1**2*theta1_dot**2 + l2**2*theta2_dot**2 + 2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot)"
  - id: v2
    kind: identity
    text: "V2 = -m2 g y2 = -m g (l1 cos theta1 + l2 cos theta2)"
    note: >-
      First-principles check: V2 is the potential of the weight (0, m2 g) (y downward) on the second mass at
      (x2, y2), the position of t2: -dV2/dt is the weight's power, F . r2'.
    given: {X2: "l1*sin(theta1) + l2*sin(theta2)", Y2: "l1*cos(theta1) + l2*cos(theta2)",
            V2: "-m2*g*(l1*cos(theta1) + l2*cos(theta2))"}
    lhs: "-Dt(V2)"
    rhs: "dot([0, m2*g], Dt([X2, Y2]))"
  - id: lagrangian-sum
    kind: derivation
    text: >-
      L = L1 + L2 = (1/2) m2 (l1^2 theta1'^2 + l2^2 theta2'^2 + 2 l1 l2 cos(theta1 - theta2) theta1' theta2') + m2 g (l1 cos theta1 + l2 cos theta2)
      + (1/2) m l1 theta1'^2 + m1 g l1 cos theta1
      = (1/2)(m1 + m2) l1^2 theta1'^2 + m2 l1 l2 cos(theta1 - theta2) theta1' theta2' + (1/2) m2 l2^2 theta2'^2 + (m1 + m2) g l1 cos theta1 + m2 g l2 cos theta2
    note: "The first step is T1 + T2 - V1 - V2 from the positions of the two masses."
    given: {X2: "l1*sin(theta1) + l2*sin(theta2)", Y2: "l1*cos(theta1) + l2*cos(theta2)"}
    steps:
      - "m1*(Dt(l1*sin(theta1))**2 + Dt(l1*cos(theta1))**2)/2 + m2*(Dt(X2)**2 + Dt(Y2)**2)/2 + m1*g*l1*cos(theta1) + m2*g*Y2"
      - "m2/2*(l1**2*theta1_dot**2 + l2**2*theta2_dot**2 + 2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot) + m2*g*(l1*cos(theta1) + l2*cos(theta2)) + m1*l1*theta1_dot**2/2 + m1*g*l1*cos(theta1)"
      - "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"
    expect: false
    consequence: step
    erratum: "The unsimplified sum carries the slip of L1 (l1 instead of l1^2 in (1/2) m1 l1^2 theta1'^2); the simplified Lagrangian after it is right."
  - id: lagrangian-sum-corrected
    kind: derivation
    text: "(corrected) the same chain with (1/2) m1 l1^2 theta1'^2 in the sum"
    corrects: lagrangian-sum
    given: {X2: "l1*sin(theta1) + l2*sin(theta2)", Y2: "l1*cos(theta1) + l2*cos(theta2)"}
    steps:
      - "m1*(Dt(l1*sin(theta1))**2 + Dt(l1*cos(theta1))**2)/2 + m2*(Dt(X2)**2 + Dt(Y2)**2)/2 + m1*g*l1*cos(theta1) + m2*g*Y2"
      - "m2/2*(l1**2*theta1_dot**2 + l2**2*theta2_dot**2 + 2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot) + m2*g*(l1*cos(theta1) + l2*cos(theta2)) + m1*l1**2*theta1_dot**2/2 + m1*g*l1*cos(theta1)"
      - "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"
  - id: theta1-partials
    kind: identity
    text: "dL/dtheta1 = -m2 l1 l2 sin(theta1 - theta2) theta1' theta2' - (m1 + m2) g l1 sin theta1; dL/dtheta1' = (m1 + m2) l2^2 theta1' + m2 l1 l2 cos(theta1 - theta2) theta2'"
    note: "The OCR shows (m1 + m2) l22 theta1', i.e. l2^2, in dL/dtheta1'."
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: ["diff(L, theta1)", "diff(L, theta1_dot)"]
    rhs: ["-m2*l1*l2*sin(theta1 - theta2)*theta1_dot*theta2_dot - (m1 + m2)*g*l1*sin(theta1)", "(m1 + m2)*l2**2*theta1_dot + m2*l1*l2*cos(theta1 - theta2)*theta2_dot"]
    expect: false
    consequence: step
    erratum: "dL/dtheta1' = (m1 + m2) l1^2 theta1' + m2 l1 l2 cos(theta1 - theta2) theta2': l1^2, not l2^2 (the next line has l1^2 again). dL/dtheta1 is right."
  - id: theta1-partials-corrected
    kind: identity
    text: "(corrected) dL/dtheta1' = (m1 + m2) l1^2 theta1' + m2 l1 l2 cos(theta1 - theta2) theta2'"
    corrects: theta1-partials
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: ["diff(L, theta1)", "diff(L, theta1_dot)"]
    rhs: ["-m2*l1*l2*sin(theta1 - theta2)*theta1_dot*theta2_dot - (m1 + m2)*g*l1*sin(theta1)", "(m1 + m2)*l1**2*theta1_dot + m2*l1*l2*cos(theta1 - theta2)*theta2_dot"]
  - id: theta1-time-derivative
    kind: identity
    text: "d/dt[dL/dtheta1'] = (m1 + m2) l1^2 theta1'' + m2 l1 l2 cos(theta1 - theta2) theta2'' + theta2' d/dt[m2 l1 l2 cos(theta1 - theta2)]"
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: "Dt(diff(L, theta1_dot))"
    rhs: "(m1 + m2)*l1**2*theta1_ddot + m2*l1*l2*cos(theta1 - theta2)*theta2_ddot + theta2_dot*Dt(m2*l1*l2*cos(theta1 - theta2))"
  - id: annoying-derivative
    kind: derivation
    text: >-
      theta2' d/dt[m2 l1 l2 cos(theta1 - theta2)] = theta2' m2 l2 l1 d/dt[cos theta1 cos theta2 + sin theta1 sin theta2]
      = theta2' m2 l2 l1 [-cos theta1 sin theta2 theta2' - cos theta2 sin theta1 theta1' + sin theta1 cos theta2 theta2' + sin theta2 cos theta1 theta1']
      = theta2' m2 l2 l1 [theta2' sin(theta1 - theta2) - theta1' sin(theta1 - theta2)]
      = theta2'^2 m2 l2 l1 sin(theta1 - theta2) - m2 l2 l1 sin(theta1 - theta2) theta1' theta2'
    steps:
      - "theta2_dot*Dt(m2*l1*l2*cos(theta1 - theta2))"
      - "theta2_dot*m2*l2*l1*Dt(cos(theta1)*cos(theta2) + sin(theta1)*sin(theta2))"
      - "theta2_dot*m2*l2*l1*(-cos(theta1)*sin(theta2)*theta2_dot - cos(theta2)*sin(theta1)*theta1_dot + sin(theta1)*cos(theta2)*theta2_dot + sin(theta2)*cos(theta1)*theta1_dot)"
      - "theta2_dot*m2*l2*l1*(theta2_dot*sin(theta1 - theta2) - theta1_dot*sin(theta1 - theta2))"
      - "theta2_dot**2*m2*l2*l1*sin(theta1 - theta2) - m2*l2*l1*sin(theta1 - theta2)*theta1_dot*theta2_dot"
  - id: theta1-euler-lagrange
    kind: identity
    text: "-dL/dtheta1 + d/dt[dL/dtheta1'] = (m1 + m2) g l1 sin theta1 + (m1 + m2) l2^2 theta1'' + m2 l1 l2 cos(theta1 - theta2) theta2'' + theta2'^2 m2 l2 l1 sin(theta1 - theta2)"
    note: "The OCR shows (m1 + m2) l22 theta1'' again, i.e. l2^2."
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: "EL(L, theta1)"
    rhs: "(m1 + m2)*g*l1*sin(theta1) + (m1 + m2)*l2**2*theta1_ddot + m2*l1*l2*cos(theta1 - theta2)*theta2_ddot + theta2_dot**2*m2*l2*l1*sin(theta1 - theta2)"
    expect: false
    consequence: step
    erratum: "The coefficient of theta1'' is (m1 + m2) l1^2, not (m1 + m2) l2^2; the final equation, after dividing by l1, has the right (m1 + m2) l1 theta1''."
  - id: theta1-euler-lagrange-corrected
    kind: identity
    text: "(corrected) -dL/dtheta1 + d/dt[dL/dtheta1'] = (m1 + m2) g l1 sin theta1 + (m1 + m2) l1^2 theta1'' + m2 l1 l2 cos(theta1 - theta2) theta2'' + theta2'^2 m2 l2 l1 sin(theta1 - theta2)"
    corrects: theta1-euler-lagrange
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: "EL(L, theta1)"
    rhs: "(m1 + m2)*g*l1*sin(theta1) + (m1 + m2)*l1**2*theta1_ddot + m2*l1*l2*cos(theta1 - theta2)*theta2_ddot + theta2_dot**2*m2*l2*l1*sin(theta1 - theta2)"
  - id: theta2-pieces
    kind: identity
    text: >-
      dL/dtheta2 = m2 l1 l2 sin(theta1 - theta2) theta1' theta2' - m2 g l2 sin theta2; dL/dtheta2' = m2 l1 l2 cos(theta1 - theta2) theta1' + m2 l2^2 theta2';
      d/dt dL/dtheta2' = m2 l2^2 theta2'' + theta1'' m2 l2 l1 cos(theta1 - theta2) + m2 l1 l2 theta1' [theta2' sin(theta1 - theta2) - theta1' sin(theta1 - theta2)]
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: ["diff(L, theta2)", "diff(L, theta2_dot)", "Dt(diff(L, theta2_dot))"]
    rhs:
      - "m2*l1*l2*sin(theta1 - theta2)*theta1_dot*theta2_dot - m2*g*l2*sin(theta2)"
      - "m2*l1*l2*cos(theta1 - theta2)*theta1_dot + m2*l2**2*theta2_dot"
      - "m2*l2**2*theta2_ddot + theta1_ddot*m2*l2*l1*cos(theta1 - theta2) + m2*l1*l2*theta1_dot*(theta2_dot*sin(theta1 - theta2) - theta1_dot*sin(theta1 - theta2))"
  - id: theta2-euler-lagrange
    kind: identity
    text: "-dL/dtheta2 + d/dt dL/dtheta2' = m2 g l2 sin theta2 + m2 l2^2 theta2'' + theta1'' m2 l1 l2 cos(theta1 - theta2) - theta1'^2 m2 l1 l2 sin(theta1 - theta2)"
    given: {L: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"}
    lhs: "EL(L, theta2)"
    rhs: "m2*g*l2*sin(theta2) + m2*l2**2*theta2_ddot + theta1_ddot*m2*l1*l2*cos(theta1 - theta2) - theta1_dot**2*m2*l1*l2*sin(theta1 - theta2)"
  - id: equations-of-motion
    kind: equations-of-motion
    text: >-
      (m1 + m2) g sin theta1 + (m1 + m2) l1 theta1'' + m2 l2 cos(theta1 - theta2) theta2'' + theta2'^2 m2 l2 sin(theta1 - theta2) = 0;
      m2 g sin theta2 + m2 l2 theta2'' + theta1'' m2 l1 cos(theta1 - theta2) - theta1'^2 m2 l1 sin(theta1 - theta2) = 0
    lagrangian: "(m1 + m2)*l1**2*theta1_dot**2/2 + m2*l1*l2*cos(theta1 - theta2)*theta1_dot*theta2_dot + m2*l2**2*theta2_dot**2/2 + (m1 + m2)*g*l1*cos(theta1) + m2*g*l2*cos(theta2)"
    equations:
      - "(m1 + m2)*g*sin(theta1) + (m1 + m2)*l1*theta1_ddot + m2*l2*cos(theta1 - theta2)*theta2_ddot + theta2_dot**2*m2*l2*sin(theta1 - theta2) = 0"
      - "m2*g*sin(theta2) + m2*l2*theta2_ddot + theta1_ddot*m2*l1*cos(theta1 - theta2) - theta1_dot**2*m2*l1*sin(theta1 - theta2) = 0"
unchecked:
  - text: "Plugging this term back into our Euler-Lagrangian formula, the second term of this cancels its positive counterpart"
    reason: a step described in prose; its result is checked in theta1-euler-lagrange
