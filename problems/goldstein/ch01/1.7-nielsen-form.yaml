source: {document: goldstein-solutions, chapter: 1, problem: "1.7", page: 15}
title: Nielsen's form of the Lagrange equations
note: >-
  Dimensions: q is a generic generalized coordinate, taken as a length, so the generalized force Q is a force.
  In the stand-in K = sum_k G_k(q) P_k(t) q_dot^k for the kinetic energy T each term is an energy: the P_k are
  pure numbers and G_k carries the dimension M L^2/T^2 (T/L)^k.
dimensions: true
symbols:
  T: {function: [q, q_dot, t], dimension: "M*L**2/T**2"}
  G0: {function: [q], dimension: "M*L**2/T**2"}
  G1: {function: [q], dimension: "M*L/T"}
  G2: {function: [q], dimension: M}
  G3: {function: [q], dimension: "M*T/L"}
  P0: {function: [t], dimension: 1}
  P1: {function: [t], dimension: 1}
  P2: {function: [t], dimension: 1}
  P3: {function: [t], dimension: 1}
  Q: {real: true, dimension: "M*L/T**2"}
  q: {real: true, dimension: L}
coordinates: [q]
claims:
  - id: nielsen-equals-lagrange
    kind: identity
    text: >-
      The Lagrangian equations can be written in the form of Nielsen's equations, dT./dq. - 2 dT/dq = Q:
      Lagrangian form = Nielsen's form, d/dt(dT/dq.) - dT/dq = dT./dq. - 2 dT/dq
    note: >-
      OCR lost the overdots; a trailing dot marks d/dt (T. is the total time derivative of T, q. is q-dot), one
      degree of freedom. T(q, q., t) is represented as K = sum_k G_k(q) P_k(t) q.^k, k = 0..3, with generic G_k, P_k:
      the identities are linear in T and involve its derivatives up to second order, so proving them for every
      monomial q^i t^j q.^k proves them for every smooth T. (With T a generic function of (q, q., t) the harness
      goes wrong: see nielsen-equals-lagrange-generic-t.)
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    lhs: "Dt(diff(K, q_dot)) - diff(K, q)"
    rhs: "diff(Dt(K), q_dot) - 2*diff(K, q)"
    survivors: >-
      sign @ given.K (the G1 P1 q. term negated): weak by the text. The text asserts this for every kinetic energy
      T(q, q., t); K = sum_k G_k(q) P_k(t) q.^k only stands for such a T (see the note of nielsen-equals-lagrange),
      and the mutated K is still a smooth function of (q, q., t), so the mutant is another true instance of the same
      identity. No slip in the stand-in can make it fail; only a slip in the derivatives written in the claim can.
  - id: nielsen-equals-lagrange-generic-t
    kind: identity
    text: "Lagrangian form = Nielsen's form: d/dt(dT/dq.) - dT/dq = dT./dq. - 2 dT/dq, for T = T(q, q., t)"
    note: >-
      The same claim with T a generic function of (q, q_dot, t). A true identity that the harness refutes
      (harness gap): SymPy's total time derivative of Derivative(T(q(t), q'(t), t), q'(t)) carries a spurious
      dT/dq term, so both the symbolic backend and the sampler evaluate d/dt(dT/dq.) wrongly.
    lhs: "Dt(diff(T, q_dot)) - diff(T, q)"
    rhs: "diff(Dt(T), q_dot) - 2*diff(T, q)"
  - id: equation-5
    kind: identity
    text: "d/dt(dT/dq.) + dT/dq = dT./dq.   (5)"
    note: "T as K = sum_k G_k(q) P_k(t) q.^k (see nielsen-equals-lagrange)."
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    lhs: "Dt(diff(K, q_dot)) + diff(K, q)"
    rhs: "diff(Dt(K), q_dot)"
  - id: t-dot-chain-rule
    kind: identity
    text: "T. = d/dt T(q, q., t) = dT/dt + dT/dq q. + dT/dq. q.. (because d/dt is a full derivative, you must not forget the chain rule)"
    note: "T as K = sum_k G_k(q) P_k(t) q.^k (see nielsen-equals-lagrange); dT/dt is the explicit time derivative."
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    lhs: "Dt(K)"
    rhs: "diff(K, t) + diff(K, q)*q_dot + diff(K, q_dot)*q_ddot"
  - id: dtdot-dqdot
    kind: derivation
    text: >-
      Now lets solve for dT./dq., not forgetting the product rule: dT./dq. = d/dq.[dT/dt + dT/dq q. + dT/dq. q..]
      = d/dq. dT/dt + d/dq. dT/dq q. + dT/dq dq./dq. + d/dq. dT/dq. q..
      = d/dt dT/dq. + d/dq dT/dq. q. + dT/dq + d/dq.(dT/dq.) q..
    note: >-
      Dots restored from context: in the second line dq./dq. = 1; in the third the partial derivatives are
      exchanged. T as K = sum_k G_k(q) P_k(t) q.^k (see nielsen-equals-lagrange; for a generic T(q, q., t) SymPy
      cannot even build d/dq(dT/dq.)).
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    steps:
      - "diff(Dt(K), q_dot)"
      - "diff(diff(K, t) + diff(K, q)*q_dot + diff(K, q_dot)*q_ddot, q_dot)"
      - "diff(diff(K, t), q_dot) + diff(diff(K, q), q_dot)*q_dot + diff(K, q)*diff(q_dot, q_dot) + diff(diff(K, q_dot), q_dot)*q_ddot"
      - "diff(diff(K, q_dot), t) + diff(diff(K, q_dot), q)*q_dot + diff(K, q) + diff(diff(K, q_dot), q_dot)*q_ddot"
    survivors: >-
      drop-term @ given.K (the G3 P3 q.^3 term dropped) and drop-factor @ given.K (P0 dropped from G0 P0): weak by the
      text. The text asserts this for every kinetic energy T(q, q., t); K = sum_k G_k(q) P_k(t) q.^k only stands for
      such a T (see the note of nielsen-equals-lagrange), and the mutated K is still a smooth function of (q, q., t),
      so the mutant is another true instance of the same identity. No slip in the stand-in can make it fail; only a
      slip in the derivatives written in the claim can.
  - id: plugged-into-5
    kind: derivation
    text: >-
      plug this into equation (5): d/dt(dT/dq.) + dT/dq = d/dt dT/dq. + d/dq dT/dq. q. + dT/dq + d/dq.(dT/dq.) q..,
      so d/dt(dT/dq.) = d/dt dT/dq. + d/dq dT/dq. q. + d/dq.(dT/dq.) q..
    note: >-
      The first step is (5) with dT./dq. replaced; the second is the same equation with dT/dq moved out (it cancels
      from both sides), the remaining bracket being the claimed d/dt(dT/dq.). T as K (see nielsen-equals-lagrange).
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    steps:
      - "Dt(diff(K, q_dot)) + diff(K, q)"
      - "diff(diff(K, q_dot), t) + diff(diff(K, q_dot), q)*q_dot + diff(K, q) + diff(diff(K, q_dot), q_dot)*q_ddot"
      - "diff(K, q) + (diff(diff(K, q_dot), t) + diff(diff(K, q_dot), q)*q_dot + diff(diff(K, q_dot), q_dot)*q_ddot)"
    survivors: >-
      drop-factor @ given.K (P0 dropped from G0 P0) and sign @ given.K (the G2 P2 q.^2 term negated): weak by the
      text. The text asserts this for every kinetic energy T(q, q., t); K = sum_k G_k(q) P_k(t) q.^k only stands for
      such a T (see the note of nielsen-equals-lagrange), and the mutated K is still a smooth function of (q, q., t),
      so the mutant is another true instance of the same identity. No slip in the stand-in can make it fail; only a
      slip in the derivatives written in the claim can.
  - id: total-derivative-of-momentum
    kind: identity
    text: "Notice that this is indeed true: d/dt(dT/dq.) = d/dt(dT/dq.) + d/dq(dT/dq.) q. + d/dq.(dT/dq.) q.. because T = T(q, q., t)"
    note: "The first d/dt on the right is the explicit (partial) time derivative. T as K (see nielsen-equals-lagrange)."
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    lhs: "Dt(diff(K, q_dot))"
    rhs: "diff(diff(K, q_dot), t) + diff(diff(K, q_dot), q)*q_dot + diff(diff(K, q_dot), q_dot)*q_ddot"
    survivors: >-
      drop-term @ given.K (the G1 P1 q. term dropped): weak by the text. The text asserts this for every kinetic
      energy T(q, q., t); K = sum_k G_k(q) P_k(t) q.^k only stands for such a T (see the note of
      nielsen-equals-lagrange), and the mutated K is still a smooth function of (q, q., t), so the mutant is another
      true instance of the same identity. No slip in the stand-in can make it fail; only a slip in the derivatives
      written in the claim can.
  - id: nielsen-equation-of-motion
    kind: identity
    text: "dT./dq. - 2 dT/dq = Q is the Lagrange equation d/dt(dT/dq.) - dT/dq = Q"
    note: "Checked as: the two left sides minus Q differ by zero, so one equation holds exactly when the other does. T as K."
    given:
      K: "G0*P0 + G1*P1*q_dot + G2*P2*q_dot**2 + G3*P3*q_dot**3"
    lhs: "(diff(Dt(K), q_dot) - 2*diff(K, q) - Q) - (Dt(diff(K, q_dot)) - diff(K, q) - Q)"
    rhs: 0
unchecked:
  - text: "I'm going to set the two forms equal and see if they match. That will show that they can be written as displayed above."
    reason: description of the method
