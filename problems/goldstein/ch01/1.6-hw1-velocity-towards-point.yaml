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
    note: "Checked as: with the velocity parallel to (x - f, y), vy = vx y/(x - f), the two ratios agree."
    given: {vy: "vx*y/(x - f)"}
    lhs: "vy/vx"
    rhs: "y/(x - f)"
    where: ["vx != 0", "x - f != 0"]
  - id: separated-form
    kind: identity
    text: "dy/dx = y(t)/(x(t) - f(t)), i.e. dy/y(t) = dx/(x(t) - f(t))"
    note: "dy and dx taken along the motion as vy dt and vx dt; dt cancels."
    given: {vy: "vx*y/(x - f)"}
    lhs: "vy/y"
    rhs: "vx/(x - f)"
    where: ["y != 0", "x - f != 0"]
  - id: pfaffian-form
    kind: identity
    text: "our constraint equation is actually y dx + (f(t) - x) dy + (0) dt = 0"
    note: "Checked along the motion: with dy/dx = y/(x - f), y dx + (f - x) dy vanishes."
    given: {vy: "vx*y/(x - f)"}
    lhs: "y*vx + (f - x)*vy"
    rhs: 0
    where: ["x - f != 0"]
  - id: f-from-integrating-factor
    kind: identity
    text: "dF/dy = (f(t) - x) I gives f(t) = (dF/dy)(1/I(x, y)) + x"
    note: "Fy stands for dF/dy and Ifac for the integrating factor I(x, y); the third of the printed conditions dF/dt = 0, dF/dx = y I, dF/dy = (f - x) I, solved for f."
    given: {Fy: "(f - x)*Ifac"}
    lhs: "Fy/Ifac + x"
    rhs: f
  - id: nonholonomic
    kind: holonomic
    text: >-
      This cannot be integrated with f(t) being arbitrary. Thus the constraint is nonholonomic. There can be no
      integrating factor for the constraint equation and thus it means this constraint is nonholonomic.
    note: "The Pfaffian form y dx + (f(t) - x) dy + 0 dt in the variables x, y, t (t joins because f depends on it)."
    integrable: false
    pfaffian: {x: y, y: "f - x"}
unchecked:
  - text: "The abscissa is the x-axis distance from the origin to the point on the x-axis that the velocity vector is aimed at. It has the distance f(t)."
    reason: definition in prose
  - text: "If the constraint was holonomic then F(x, y, t) = 0 would be true ... dF/dx dx + dF/dy dy + dF/dt dt = 0 would hold"
    reason: the general form of a holonomic constraint, a definition rather than a result
  - text: "The first equation shows F = F(x, y) and the second equation that I = I(x, y). ... f(t) is only dependent on time, but the right side depends only on x and y."
    reason: >-
      a qualitative argument about which variables functions depend on; its conclusion (no integrating factor)
      is checked by the Frobenius claim 'nonholonomic'
