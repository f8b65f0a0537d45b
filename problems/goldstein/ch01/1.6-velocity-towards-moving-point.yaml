source: {document: goldstein-solutions, chapter: 1, problem: "1.6", page: 14}
title: Velocity always directed towards a moving point of the x axis
dimensions: true
symbols:
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  k: {nonzero: true, dimension: "1/T"}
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
      Checked from the constraint itself: a velocity directed towards the point (f(t), 0) is v = k (f - x, -y) for
      some k != 0; then vy/vx equals the printed Vy/Vx (which joins the point to the particle; the ratio is the same).
    given:
      vx: "k*(f - x)"
      vy: "-k*y"
      Vx: "x - f"
      Vy: "y"
    lhs: "vy/vx"
    rhs: "Vy/Vx"
    where: ["x - f != 0"]
  - id: separated
    kind: identity
    text: "dy/dx = y(t)/(x(t) - f(t)), i.e. dy/y(t) = dx/(x(t) - f(t))"
    note: "Checked along the motion, the differentials divided by dt: vy/y = vx/(x - f) for v = k (f - x, -y)."
    given:
      vx: "k*(f - x)"
      vy: "-k*y"
    lhs: "[vy/vx, vy/y]"
    rhs: "[y/(x - f), vx/(x - f)]"
    where: ["x - f != 0", "y != 0"]
  - id: pfaffian-form
    kind: identity
    text: "the constraint can be written y dx + (f(t) - x) dy = 0"
    note: "Checked along the motion (differentials divided by dt) for v = k (f - x, -y): y vx + (f - x) vy = 0."
    given:
      vx: "k*(f - x)"
      vy: "-k*y"
    lhs: "y*vx + (f - x)*vy"
    rhs: 0
  - id: separated-nonholonomic
    kind: holonomic
    text: "dy/y(t) = dx/(x(t) - f(t)): This cannot be integrated with f(t) being arbitrary. Thus the constraint is nonholonomic."
    note: "The form dy/y - dx/(x - f(t)) in the variables x, y, t (t joins because f depends on it)."
    integrable: false
    pfaffian: {x: "-1/(x - f)", y: "1/y"}
    where: ["x - f != 0", "y != 0"]
  - id: nonholonomic
    kind: holonomic
    text: "y dx + (f(t) - x) dy = 0. There can be no integrating factor for this equation."
    note: "The Pfaffian form y dx + (f(t) - x) dy in the variables x, y, t (t joins because f depends on it)."
    integrable: false
    pfaffian: {x: y, y: "f - x"}
unchecked:
  - text: "The abscissa is the x-axis distance from the origin to the point on the x-axis that the velocity vector is aimed at. It has the distance f(t)."
    reason: definition in prose
  - text: "It's nice to write the constraint in this way because it's frequently the type of setup Goldstein has"
    reason: remark on presentation
