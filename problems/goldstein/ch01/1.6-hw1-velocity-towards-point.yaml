source: {document: goldstein-solutions, chapter: 1, problem: "1.6", page: 48}
title: "Homework 1 version: velocity always directed towards a moving point f(t) of the x axis is nonholonomic"
note: >-
  Dimensions: the integrating factor I (Ifac) is taken as a pure number, so F has L^2 and dF/dy (Fy) is a length.
dimensions: true
symbols:
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  f: {function: [t], dimension: L}
  vx: {real: true, dimension: "L/T"}
  vy: {real: true, dimension: "L/T"}
  Ifac: {nonzero: true, dimension: 1}
  Fy: {real: true, dimension: L}
claims:
  - id: direction-ratio
    kind: identity
    text: "vy/vx = Vy/Vx with vy = dy/dt, vx = dx/dt, Vy = y(t), Vx = x(t) - f(t)"
    note: >-
      Checked as the statement that the directions are the same: vy/vx - Vy/Vx is, up to the factor
      -1/(vx Vx), the z component of v x V, which vanishes exactly when the velocity lies along the vector V that
      joins the point (f(t), 0) to the particle. V is taken from the positions, the particle's (x, y) minus the
      point's (f(t), 0), so the printed components Vx = x(t) - f(t), Vy = y(t) are checked too.
    given: {Vx: "x - f", Vy: y}
    lhs: "vy/vx - Vy/Vx"
    rhs: "-dot(cross([vx, vy, 0], [x, y, 0] - [f, 0, 0]), [0, 0, 1])/(vx*Vx)"
    where: ["vx != 0", "x - f != 0"]
  - id: separated-form
    kind: identity
    text: "dy/dx = y(t)/(x(t) - f(t)), i.e. dy/y(t) = dx/(x(t) - f(t))"
    note: >-
      dy and dx taken along the motion as vy dt and vx dt; dt cancels. Checked as the same constraint: in each
      form, the left side minus the right is, up to a factor, the z component cz of v x V (V = (x - f, y)),
      which vanishes exactly when the velocity lies along V.
    given: {Vx: "x - f", Vy: y, cz: "dot(cross([vx, vy, 0], [Vx, Vy, 0]), [0, 0, 1])"}
    lhs: ["vy/vx - y/(x - f)", "vy/y - vx/(x - f)"]
    rhs: ["-cz/(vx*Vx)", "-cz/(Vy*Vx)"]
    where: ["vx != 0", "y != 0", "x - f != 0"]
  - id: pfaffian-form
    kind: identity
    text: "our constraint equation is actually y dx + (f(t) - x) dy + (0) dt = 0"
    note: >-
      Checked along the motion (the differentials divided by dt): the form is the z component of v x V, V = (x - f, y),
      which vanishes exactly when the velocity lies along V.
    lhs: "y*vx + (f - x)*vy"
    rhs: "dot(cross([vx, vy, 0], [x - f, y, 0]), [0, 0, 1])"
  - id: f-from-integrating-factor
    kind: identity
    text: "dF/dy = (f(t) - x) I gives f(t) = (dF/dy)(1/I(x, y)) + x"
    note: >-
      Fy stands for dF/dy and Ifac for the integrating factor I(x, y); the third of the printed conditions
      dF/dt = 0, dF/dx = y I, dF/dy = (f - x) I, solved for f. Checked as: the printed f(t) minus its right side
      is the condition dF/dy - (f - x) I divided by -I, so one holds exactly when the other does.
    lhs: "f - (Fy/Ifac + x)"
    rhs: "-(Fy - (f - x)*Ifac)/Ifac"
  - id: nonholonomic
    kind: holonomic
    text: >-
      This cannot be integrated with f(t) being arbitrary. Thus the constraint is nonholonomic. There can be no
      integrating factor for the constraint equation and thus it means this constraint is nonholonomic.
    note: "The Pfaffian form y dx + (f(t) - x) dy + 0 dt in the variables x, y, t (t joins because f depends on it)."
    integrable: false
    pfaffian: {x: y, y: "f - x"}
    survivors: >-
      swap-symbol x -> y @ pfaffian.y (f - x -> f - y) and sign @ pfaffian.y (f - x -> f + x): weak by the text. For y
      dx + g(x, y, t) dy the Frobenius test is w ^ dw = y (dg/dt) dx ^ dt ^ dy, and dg/dt = f'(t) for the printed g =
      f - x and for both mutants: a slip in the x or y part of the dy coefficient cannot change it. The form is
      nonholonomic because f depends on t, which is the text's own argument ('with f(t) being arbitrary'); the
      coefficients are checked against the geometry in pfaffian-form.
unchecked:
  - text: "The abscissa is the x-axis distance from the origin to the point on the x-axis that the velocity vector is aimed at. It has the distance f(t)."
    reason: definition in prose
  - text: "If the constraint was holonomic then F(x, y, t) = 0 would be true ... dF/dx dx + dF/dy dy + dF/dt dt = 0 would hold"
    reason: the general form of a holonomic constraint, a definition rather than a result
  - text: "The first equation shows F = F(x, y) and the second equation that I = I(x, y). ... f(t) is only dependent on time, but the right side depends only on x and y."
    reason: >-
      a qualitative argument about which variables functions depend on; its conclusion (no integrating factor)
      is checked by the Frobenius claim 'nonholonomic'
