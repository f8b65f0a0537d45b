source: {document: goldstein-solutions, chapter: 1, problem: "1.18", page: 34}
title: "L' = (m/2)(a x'^2 + 2b x'y' + c y'^2) - (K/2)(a x^2 + 2b xy + c y^2), with b^2 - ac != 0"
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  K: {positive: true, dimension: "M/T**2"}
  a: {real: true, dimension: 1}
  b: {real: true, dimension: 1}
  c: {real: true, dimension: 1}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
coordinates: [x, y]
claims:
  - id: x-pieces
    kind: identity
    text: "-dL'/dx = -(-K a x - K b y) = K(ax + by); dL'/dx' = m(a x' + b y'); d/dt dL'/dx' = m(a x'' + b y'')"
    note: "Page 34 estimated (the problem opens the page after the marker of page 32 and two page breaks). OCR lost the overdots."
    given:
      L: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    lhs: ["-diff(L, x)", "diff(L, x_dot)", "Dt(diff(L, x_dot))"]
    rhs: ["K*(a*x + b*y)", "m*(a*x_dot + b*y_dot)", "m*(a*x_ddot + b*y_ddot)"]
  - id: y-potential-partial
    kind: derivation
    text: "-dL'/dy = -(-K b y - K c y) = K(bx + cy)"
    given:
      L: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    steps:
      - "-diff(L, y)"
      - "-(-K*b*y - K*c*y)"
      - "K*(b*x + c*y)"
    expect: false
    consequence: step
    erratum: "dL'/dy = -K b x - K c y: the middle expression has -K b y where -K b x belongs; the result K(bx + cy) is right."
  - id: y-potential-partial-corrected
    kind: derivation
    text: "(corrected) -dL'/dy = -(-K b x - K c y) = K(bx + cy)"
    corrects: y-potential-partial
    given:
      L: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    steps:
      - "-diff(L, y)"
      - "-(-K*b*x - K*c*y)"
      - "K*(b*x + c*y)"
  - id: y-velocity-partial
    kind: identity
    text: "(for y) dL'/dx' = m(b x' + c y'), d/dt dL'/dx' = m(b x'' + c y'')"
    note: "The OCR shows the derivative with respect to x (the overdot lost) in the y part, twice; read as printed, dL'/dx'."
    given:
      L: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    lhs: ["diff(L, x_dot)", "Dt(diff(L, x_dot))"]
    rhs: ["m*(b*x_dot + c*y_dot)", "m*(b*x_ddot + c*y_ddot)"]
    expect: false
    consequence: step
    erratum: "In the y part the derivatives are with respect to y', not x': dL'/dy' = m(b x' + c y'); dL'/dx' = m(a x' + b y')."
  - id: y-velocity-partial-corrected
    kind: identity
    text: "(corrected) dL'/dy' = m(b x' + c y'), d/dt dL'/dy' = m(b x'' + c y'')"
    corrects: y-velocity-partial
    given:
      L: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    lhs: ["diff(L, y_dot)", "Dt(diff(L, y_dot))"]
    rhs: ["m*(b*x_dot + c*y_dot)", "m*(b*x_ddot + c*y_ddot)"]
  - id: equations-of-motion
    kind: equations-of-motion
    text: "the equations of motion are -K(ax + by) = m(a x'' + b y''), -K(bx + cy) = m(b x'' + c y'')"
    where: ["b**2 - a*c != 0"]
    lagrangian: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    equations:
      - "-K*(a*x + b*y) = m*(a*x_ddot + b*y_ddot)"
      - "-K*(b*x + c*y) = m*(b*x_ddot + c*y_ddot)"
  - id: case-a-c-zero
    kind: equations-of-motion
    text: "If a = 0 = c then: -K x = m x'', -K y = -m y''"
    note: "With a = c = 0 the x equation governs y and the y equation governs x; the printed pair is matched accordingly."
    given: {a: 0, c: 0}
    where: ["b != 0"]
    lagrangian: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    equations:
      y: "-K*x = m*x_ddot"
      x: "-K*y = -m*y_ddot"
    expect: false
    consequence: result
    erratum: "With a = 0 = c the equations are -K x = m x'' and -K y = m y'' (from -K b y = m b y''); the printed -K y = -m y'' has the wrong sign (it would be an unstable motion)."
  - id: case-a-c-zero-corrected
    kind: equations-of-motion
    text: "(corrected) a = 0 = c: -K x = m x'', -K y = m y''"
    corrects: case-a-c-zero
    given: {a: 0, c: 0}
    where: ["b != 0"]
    lagrangian: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    equations:
      y: "-K*x = m*x_ddot"
      x: "-K*y = m*y_ddot"
  - id: case-b-zero
    kind: equations-of-motion
    text: "If b = 0, c = -a then: -K x = m x'', -K y = -m y''"
    given: {b: 0, c: "-a"}
    where: ["a != 0"]
    lagrangian: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    equations:
      x: "-K*x = m*x_ddot"
      y: "-K*y = -m*y_ddot"
    expect: false
    consequence: result
    erratum: "With b = 0, c = -a the y equation is -K(-a y) = m(-a y''), i.e. -K y = m y''; the printed -K y = -m y'' has the wrong sign."
  - id: case-b-zero-corrected
    kind: equations-of-motion
    text: "(corrected) b = 0, c = -a: -K x = m x'', -K y = m y''"
    corrects: case-b-zero
    given: {b: 0, c: "-a"}
    where: ["a != 0"]
    lagrangian: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    equations:
      x: "-K*x = m*x_ddot"
      y: "-K*y = m*y_ddot"
  - id: normal-coordinates
    kind: identity
    text: "u = ax + by, v = bx + cy; then -K u = m u'', -K v = m v'' (the equations of motion, rewritten)"
    note: "Checked as: -K u - m u'' and -K v - m v'' are the two equations of motion (lhs minus rhs), term by term."
    given: {u: "a*x + b*y", v: "b*x + c*y"}
    lhs: ["-K*u - m*Dt(Dt(u))", "-K*v - m*Dt(Dt(v))"]
    rhs: ["-K*(a*x + b*y) - m*(a*x_ddot + b*y_ddot)", "-K*(b*x + c*y) - m*(b*x_ddot + c*y_ddot)"]
  - id: degenerate-lagrangian
    kind: identity
    text: "When b^2 - ac != 0 is violated, b = sqrt(ac), and L' = (m/2)(sqrt(a) x' + sqrt(c) y')^2 - (K/2)(sqrt(a) x + sqrt(c) y)^2"
    note: "The square roots of a and c in the printed form presume a, c > 0."
    given: {b: "sqrt(a*c)"}
    where: ["a > 0", "c > 0"]
    lhs: "m/2*(a*x_dot**2 + 2*b*x_dot*y_dot + c*y_dot**2) - K/2*(a*x**2 + 2*b*x*y + c*y**2)"
    rhs: "m/2*(sqrt(a)*x_dot + sqrt(c)*y_dot)**2 - K/2*(sqrt(a)*x + sqrt(c)*y)**2"
  - id: transformation-matrix
    kind: identity
    text: "(u, v) = ((a, b), (b, c)) (x, y)"
    lhs: "[a*x + b*y, b*x + c*y]"
    rhs: "Matrix([[a, b], [b, c]])*Matrix([[x], [y]])"
  - id: matrix-singular
    kind: identity
    text: "the transformation matrix ((a, b), (b, c)) is singular because b^2 - ac != 0"
    note: "Singular read as det = 0, under the printed condition b^2 - ac != 0."
    where: ["b**2 - a*c != 0"]
    lhs: "det(Matrix([[a, b], [b, c]]))"
    rhs: 0
    expect: false
    consequence: result
    erratum: >-
      Reversed: det((a, b), (b, c)) = ac - b^2, so the matrix is nonsingular exactly because b^2 - ac != 0 (and
      singular when b^2 = ac). The condition is what makes (x, y) -> (u, v) an invertible point transformation.
  - id: matrix-determinant-corrected
    kind: identity
    text: "(corrected) det((a, b), (b, c)) = ac - b^2, which is nonzero when b^2 - ac != 0"
    corrects: matrix-singular
    lhs: "det(Matrix([[a, b], [b, c]]))"
    rhs: "a*c - b**2"
  - id: matrix-singular-when-violated
    kind: identity
    text: "(corrected) with b = sqrt(ac) the matrix is singular, and L' is one-dimensional"
    corrects: matrix-singular
    given: {b: "sqrt(a*c)"}
    where: ["a > 0", "c > 0"]
    lhs: "det(Matrix([[a, b], [b, c]]))"
    rhs: 0
unchecked:
  - text: "The physical system is harmonic oscillation of a particle of mass m in two dimensions ... two independent but identical simple harmonic oscillators, after a point transformation was made."
    reason: physical interpretation in prose (the decoupled equations are checked in normal-coordinates)
  - text: "Show that the usual Lagrangian for this system ... is related to L' by a point transformation ... So if this condition holds then we can reduce the Lagrangian by a point transformation."
    reason: the text gives no transformation or Lagrangian to check
  - text: "Note that this is now a one dimensional problem. So the condition keeps the Lagrangian in two dimensions"
    reason: qualitative remark (the degenerate form is checked in degenerate-lagrangian)
