source: {document: goldstein-solutions, chapter: 1, problem: "notes 1.4", page: 5}
title: "Chapter notes 1.4: D'Alembert's principle and Lagrange's equations"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  omega: {real: true, dimension: "1/T"}
  r: {positive: true, dimension: L}
  V: {function: [r, theta, phi], dimension: "M*L**2/T**2"}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
coordinates: [r, theta, phi]
claims:
  - id: dalembert-to-lagrange-spherical
    kind: identity
    text: >-
      Transform D'Alembert's principle into an expression involving virtual displacements of the generalized coordinates;
      the result is sum_j [d/dt(dT/dq._j) - dT/dq_j - Q_j] delta q_j = 0
    note: >-
      The step of the transformation that gives the result: sum_i p._i . dr_i/dq_j = d/dt(dT/dq._j) - dT/dq_j, and
      sum_i F_i . dr_i/dq_j = Q_j by definition. Checked for a particle in spherical coordinates (r, theta, phi), the
      position written from first principles and T = m |r.|^2/2 computed from it. A trailing dot marks d/dt.
    given:
      X: "[r*sin(theta)*cos(phi), r*sin(theta)*sin(phi), r*cos(theta)]"
      T: "m*dot(Dt(X), Dt(X))/2"
    lhs: "[EL(T, r), EL(T, theta), EL(T, phi)]"
    rhs: "[dot(m*Dt(Dt(X)), diff(X, r)), dot(m*Dt(Dt(X)), diff(X, theta)), dot(m*Dt(Dt(X)), diff(X, phi))]"
    survivors: >-
      sin-cos @ given.X (the y component r sin theta sin phi -> r cos theta sin phi): weak by the text. d/dt(dT/dq.) -
      dT/dq = m r'' . dr/dq with T = m |r'|^2/2 is the step D'Alembert's principle rests on, and the text asserts it
      for every transformation r(q, t); the mutated X is still a smooth function of (r, theta, phi), so the mutant is
      another true instance. Spherical coordinates are only the claim's example; a slip in them cannot be caught.
  - id: dalembert-to-lagrange-moving-constraint
    kind: identity
    text: "sum_j [d/dt(dT/dq._j) - dT/dq_j - Q_j] delta q_j = 0 also for a time-dependent (rheonomous) transformation r_i = r_i(q, t)"
    note: >-
      The same identity for the notes' example of a bead on a rotating wire: X = (r cos(omega t), r sin(omega t), 0),
      one generalized coordinate r; the constraint depends on time explicitly.
    given:
      X: "[r*cos(omega*t), r*sin(omega*t), 0]"
      T: "m*dot(Dt(X), Dt(X))/2"
    lhs: "EL(T, r)"
    rhs: "dot(m*Dt(Dt(X)), diff(X, r))"
    survivors: >-
      sin-cos @ given.X (r sin(omega t) -> r cos(omega t) in the y component): weak by the text. d/dt(dT/dq.) - dT/dq
      = m r'' . dr/dq holds for every time-dependent transformation r(q, t), which is what the text asserts; the
      mutated X = (r cos(omega t), r cos(omega t), 0) is still one, so the mutant is another true instance. The
      rotating wire is only the claim's example.
  - id: lagrange-equations-with-potential
    kind: identity
    text: "allow the forces derivable from a scalar potential function, and the result is d/dt(dL/dq._j) - dL/dq_j = 0 (L = T - V)"
    note: >-
      Checked as: with Q_j = -dV/dq_j and V = V(q) independent of the velocities, d/dt(dT/dq._j) - dT/dq_j - Q_j equals
      d/dt(dL/dq._j) - dL/dq_j for L = T - V. Spherical coordinates, T as in dalembert-to-lagrange-spherical, V generic.
    given:
      X: "[r*sin(theta)*cos(phi), r*sin(theta)*sin(phi), r*cos(theta)]"
      T: "m*dot(Dt(X), Dt(X))/2"
    lhs: "[EL(T, r) + diff(V, r), EL(T, theta) + diff(V, theta), EL(T, phi) + diff(V, phi)]"
    rhs: "[EL(T - V, r), EL(T - V, theta), EL(T - V, phi)]"
    survivors: >-
      coefficient @ given.T (m |X'|^2/2 -> m |X'|^2/3) and sin-cos @ given.X (z = r cos theta -> r sin theta): weak by
      the text. EL is linear and V depends on the coordinates only, so EL(T) + dV/dq = EL(T - V) for any T, which is
      all the text asserts here; T with 1/3, or built from a mutated X, is still a function of (q, q.), so each mutant
      is another true instance.
unchecked:
  - text: "D'Alembert's principle: sum_i (F_i(a) - dp_i/dt) . delta r_i = 0, valid for systems for which the virtual work of the forces of constraint vanishes"
    reason: a principle (an assumption of the theory), not a derivable identity
  - text: "The generalized coordinates are independent of each other for holonomic constraints. Once we have the expression in terms of generalized coordinates the coefficients of the delta q_i can be set separately equal to zero."
    reason: logical step in prose
