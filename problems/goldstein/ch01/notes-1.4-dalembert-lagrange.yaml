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
unchecked:
  - text: "D'Alembert's principle: sum_i (F_i(a) - dp_i/dt) . delta r_i = 0, valid for systems for which the virtual work of the forces of constraint vanishes"
    reason: a principle (an assumption of the theory), not a derivable identity
  - text: "The generalized coordinates are independent of each other for holonomic constraints. Once we have the expression in terms of generalized coordinates the coefficients of the delta q_i can be set separately equal to zero."
    reason: logical step in prose
