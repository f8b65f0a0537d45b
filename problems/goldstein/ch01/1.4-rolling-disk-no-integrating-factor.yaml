source: {document: goldstein-solutions, chapter: 1, problem: "1.4", page: 10}
title: No integrating factor exists for either rolling-disk constraint
note: >-
  Dimensions: the trial integrating factors f(x, phi) and h(y, phi) are taken as pure numbers.
dimensions: true
symbols:
  a: {positive: true, dimension: L}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
  f: {function: [x, phi], dimension: 1}
  h: {function: [y, phi], dimension: 1}
claims:
  - id: first-equation-nonholonomic
    kind: holonomic
    text: "no such integrating factor can be found for the equation of constraint dx - a sin(theta) dphi = 0"
    note: >-
      The problem statement prints the rotation angle as psi, the answer as phi; read as one angle phi. The form
      dx - a sin(theta) dphi in the variables x, phi, theta, on its own.
    integrable: false
    pfaffian: {x: 1, phi: "-a*sin(theta)", theta: 0}
    survivors: >-
      sign @ pfaffian.phi (dx - a sin theta dphi -> dx + a sin theta dphi): weak by the text. The text asserts only
      that no integrating factor exists, and for a form dx + c(theta) dphi the Frobenius test is w ^ dw = c'(theta) dx
      ^ dtheta ^ dphi, nonzero for every non-constant c: the mutant, with c' = a cos theta, is as nonholonomic as the
      printed form. 'Not integrable' cannot tell the two apart; the coefficient is the problem's given rolling
      condition, not a result of the text.
  - id: second-equation-nonholonomic
    kind: holonomic
    text: "no such integrating factor can be found for the equation of constraint dy + a cos(theta) dphi = 0"
    note: "The form dy + a cos(theta) dphi in the variables y, phi, theta, on its own."
    integrable: false
    pfaffian: {y: 1, phi: "a*cos(theta)", theta: 0}
  - id: both-equations-nonholonomic
    kind: holonomic
    text: "the equations of constraint for the rolling disk, dx - a sin(theta) dpsi = 0, dy + a cos(theta) dpsi = 0, are not integrable (together)"
    integrable: false
    pfaffian:
      - {x: 1, phi: "-a*sin(theta)", theta: 0}
      - {y: 1, phi: "a*cos(theta)", theta: 0}
    survivors: >-
      sin-cos @ pfaffian.1.phi (-a sin theta -> -a cos theta): weak by the text. For the pair dx + c1(theta) dphi, dy
      + c2(theta) dphi, dw1 ^ w1 ^ w2 = c1'(theta) dtheta ^ dphi ^ dx ^ dy, nonzero whenever c1 is not constant: with
      -a cos theta for -a sin theta the system is still not integrable, which is all the text asserts. The
      coefficients are the problem's given rolling conditions, not results of the text.
  - id: first-third-condition
    kind: identity
    text: >-
      d(-f a sin(theta))/dtheta = 0; because of df/dtheta = 0, f = f(x, phi); simplifying yields f cos(theta) = 0
    note: >-
      P = 1, Q = -a sin(theta), W = 0. Checked as: for f = f(x, phi) (independent of theta, from the second
      condition), d(f Q)/dtheta = -a f cos(theta), so the third condition is f cos(theta) = 0.
    lhs: "diff(-f*a*sin(theta), theta)"
    rhs: "-a*f*cos(theta)"
  - id: first-first-condition
    kind: identity
    text: "d(fP)/dphi = d(fQ)/dx is explicitly df/dphi = d(-f a sin(theta))/dx"
    note: "Checked as: d(-f a sin(theta))/dx = -a sin(theta) df/dx for f = f(x, phi)."
    lhs: "diff(-f*a*sin(theta), x)"
    rhs: "-a*sin(theta)*diff(f, x)"
  - id: second-first-condition
    kind: derivation
    text: "Performing the same procedure on the second equation: d(f a cos(theta))/dy = df/dphi, a cos(theta) df/dy = df/dphi"
    note: "h = h(y, phi) is the integrating factor of the second equation (independent of theta, as found)."
    steps:
      - "diff(h*a*cos(theta), y)"
      - "a*cos(theta)*diff(h, y)"
  - id: second-third-condition
    kind: identity
    text: "and f sin(theta) = 0, df/dtheta = 0, leading to f = f(y, phi)"
    note: "Checked as: for h = h(y, phi), d(h a cos(theta))/dtheta = -a h sin(theta), so d(fQ)/dtheta = d(fW)/dphi = 0 is h sin(theta) = 0."
    lhs: "diff(h*a*cos(theta), theta)"
    rhs: "-a*h*sin(theta)"
unchecked:
  - text: "The only way for f to satisfy this equation is if f is constant and thus apparently there is no integrating function to make these equations exact"
    reason: >-
      a logical conclusion; f cos(theta) = 0 for all theta in fact forces f = 0, the trivial factor (a constant,
      as said, but only the constant zero), so no integrating factor exists
  - text: "Mary Boas says it is 'not usually worth while to spend much time searching for an integrating factor'"
    reason: quotation
