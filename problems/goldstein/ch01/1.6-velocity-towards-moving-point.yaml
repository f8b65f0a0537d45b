source: {document: goldstein-solutions, chapter: 1, problem: "1.6", page: 14}
title: Velocity always directed towards a moving point of the x axis
dimensions: true
symbols:
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  f: {function: [t], dimension: L}
  vx: {real: true, dimension: "L/T"}
  vy: {real: true, dimension: "L/T"}
claims:
  - id: direction
    kind: identity
    text: >-
      the ratio of the velocity vector components must be equal to the ratio of the components of the vector that
      connects the particle to the point on the x-axis: vy/vx = Vy/Vx with Vy = y(t), Vx = x(t) - f(t)
    note: >-
      Checked as the statement that the directions are the same: vy/vx - Vy/Vx is, up to the factor
      -1/(vx Vx), the z component of v x V, which vanishes exactly when the velocity lies along the vector V that
      joins the point (f(t), 0) to the particle (a velocity towards the point is along -V: the ratio is the same).
    given: {Vx: "x - f", Vy: y}
    lhs: "vy/vx - Vy/Vx"
    rhs: "-dot(cross([vx, vy, 0], [Vx, Vy, 0]), [0, 0, 1])/(vx*Vx)"
    where: ["vx != 0", "x - f != 0"]
  - id: separated
    kind: identity
    text: "dy/dx = y(t)/(x(t) - f(t)), i.e. dy/y(t) = dx/(x(t) - f(t))"
    note: >-
      Along the motion, the differentials divided by dt. Checked as the same constraint: in each form, the left
      side minus the right is, up to a factor, the z component cz of v x V (V = (x - f, y)), which vanishes
      exactly when the velocity lies along V.
    given: {Vx: "x - f", Vy: y, cz: "dot(cross([vx, vy, 0], [Vx, Vy, 0]), [0, 0, 1])"}
    lhs: ["vy/vx - y/(x - f)", "vy/y - vx/(x - f)"]
    rhs: ["-cz/(vx*Vx)", "-cz/(Vy*Vx)"]
    where: ["vx != 0", "x - f != 0", "y != 0"]
  - id: pfaffian-form
    kind: identity
    text: "the constraint can be written y dx + (f(t) - x) dy = 0"
    note: >-
      Checked along the motion (the differentials divided by dt): the form is the z component of v x V, V = (x - f, y),
      which vanishes exactly when the velocity lies along V.
    lhs: "y*vx + (f - x)*vy"
    rhs: "dot(cross([vx, vy, 0], [x - f, y, 0]), [0, 0, 1])"
  - id: separated-nonholonomic
    kind: holonomic
    text: "dy/y(t) = dx/(x(t) - f(t)): This cannot be integrated with f(t) being arbitrary. Thus the constraint is nonholonomic."
    note: "The form dy/y - dx/(x - f(t)) in the variables x, y, t (t joins because f depends on it)."
    integrable: false
    pfaffian: {x: "-1/(x - f)", y: "1/y"}
    where: ["x - f != 0", "y != 0"]
    survivors: >-
      sign @ pfaffian.x (-1/(x - f) -> -1/(-x - f)), swap-symbol y -> x @ pfaffian.y (1/y -> 1/x) and coefficient @
      pfaffian.y (1/y -> 2/y): weak by the text. For A(x, t) dx + B(x, y) dy the Frobenius test is w ^ dw = B (dA/dt)
      dy ^ dt ^ dx, nonzero as long as the dx coefficient depends on t through f and B is not zero: each mutant keeps
      f in A and a nonzero B, so it is nonholonomic as well, which is all the text asserts ('this cannot be integrated
      with f(t) being arbitrary'). The separated form itself is checked in separated.
  - id: nonholonomic
    kind: holonomic
    text: "y dx + (f(t) - x) dy = 0. There can be no integrating factor for this equation."
    note: "The Pfaffian form y dx + (f(t) - x) dy in the variables x, y, t (t joins because f depends on it)."
    integrable: false
    pfaffian: {x: y, y: "f - x"}
    survivors: >-
      swap-symbol x -> y @ pfaffian.y (f - x -> f - y), drop-term @ pfaffian.y (f - x -> f) and sign @ pfaffian.y (f -
      x -> f + x): weak by the text. For y dx + g(x, y, t) dy the Frobenius test is w ^ dw = y (dg/dt) dx ^ dt ^ dy,
      and dg/dt = f'(t) for the printed g = f - x and for all three mutants: a slip in the x or y part of the dy
      coefficient cannot change it. The form is nonholonomic because f depends on t, which is the text's own argument;
      the coefficients are checked against the geometry in pfaffian-form.
unchecked:
  - text: "The abscissa is the x-axis distance from the origin to the point on the x-axis that the velocity vector is aimed at. It has the distance f(t)."
    reason: definition in prose
  - text: "It's nice to write the constraint in this way because it's frequently the type of setup Goldstein has"
    reason: remark on presentation
