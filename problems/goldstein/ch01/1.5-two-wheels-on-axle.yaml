source: {document: goldstein-solutions, chapter: 1, problem: "1.5", page: 12}
title: Two wheels on a common axle - two nonholonomic constraints and one holonomic constraint
dimensions: true
symbols:
  a: {positive: true, dimension: L}
  b: {positive: true, dimension: L}
  C: {real: true, dimension: 1}
  v: {real: true, dimension: "L/T"}
  dx: {real: true, dimension: L}
  dy: {real: true, dimension: L}
  dtheta: {real: true, dimension: 1}
  dphi: {real: true, dimension: 1}
  dphip: {real: true, dimension: 1}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  theta: {real: true, dimension: 1}
  phi: {real: true, dimension: 1}
  phip: {real: true, dimension: 1}
coordinates: [x, y, theta, phi, phip]
claims:
  - id: contact-point-x-rates
    kind: identity
    text: >-
      d/dt(x + (b/2) cos(theta)) = vx: x' - (b/2) sin(theta) theta'; for the next one x' + (b/2) sin(theta) theta'
      (the plus sign is there because of the derivative of cos multiplied with the negative for the primed wheel)
    note: >-
      OCR lost the overdots. The contact points are (x +- (b/2) cos(theta), y +- (b/2) sin(theta)); phip is the
      angle phi' of the primed wheel, at the minus sign.
    lhs: "[Dt(x + b/2*cos(theta)), Dt(x - b/2*cos(theta))]"
    rhs: "[x_dot - b/2*sin(theta)*theta_dot, x_dot + b/2*sin(theta)*theta_dot]"
  - id: contact-point-y-rates
    kind: identity
    text: "d/dt(y + (b/2) sin(theta)) = vy: y' + (b/2) cos(theta) theta'; for the next one y' - (b/2) cos(theta) theta'"
    lhs: "[Dt(y + b/2*sin(theta)), Dt(y - b/2*sin(theta))]"
    rhs: "[y_dot + b/2*cos(theta)*theta_dot, y_dot - b/2*cos(theta)*theta_dot]"
  - id: velocity-angle
    kind: derivation
    text: "v cos(180 - theta - 90) = v cos(90 - theta) = v cos(-90 + theta) = v sin(theta)"
    note: "The angles are printed in degrees; written in radians (180 -> pi, 90 -> pi/2)."
    steps:
      - "v*cos(pi - theta - pi/2)"
      - "v*cos(pi/2 - theta)"
      - "v*cos(-pi/2 + theta)"
      - "v*sin(theta)"
  - id: rolling-velocity-model
    kind: identity
    text: >-
      each wheel rolls without slipping with speed v = a phi' (v' = a phi'), its contact point moving with
      components (v sin(theta), -v cos(theta)): in the plane of the wheel, perpendicular to the axle along (cos(theta), sin(theta))
    note: >-
      First-principles check of the model behind equations (1)-(4): the printed velocity of each contact point
      has magnitude v and no component along the axle direction (cos(theta), sin(theta)) joining the contact points.
    given:
      w: "[v*sin(theta), -v*cos(theta)]"
    lhs: "[dot(w, w), dot(w, [cos(theta), sin(theta)])]"
    rhs: "[v**2, 0]"
  - id: differential-form
    kind: identity
    text: >-
      x. - (b/2) sin(theta) theta. = a phi. sin(theta), x. + (b/2) sin(theta) theta. = a phi'. sin(theta),
      y. + (b/2) cos(theta) theta. = -a phi. cos(theta), y. - (b/2) cos(theta) theta. = -a phi'. cos(theta);
      cancelling the dt's: (1) dx = sin(theta)[(b/2) dtheta + a dphi], (2) dx = sin(theta)[-(b/2) dtheta + a dphi'],
      (3) dy = -cos(theta)[(b/2) dtheta + a dphi], (4) dy = -cos(theta)[-(b/2) dtheta + a dphi']
    note: >-
      Here a trailing dot marks a time derivative (OCR lost the overdots; phi'. is the rate of the primed
      wheel's angle phi', written phip). Checked as: each velocity equation, moved
      to one side, equals its differential form (1)-(4) divided by dt, also moved to one side.
    lhs:
      - "x_dot - b/2*sin(theta)*theta_dot - a*phi_dot*sin(theta)"
      - "x_dot + b/2*sin(theta)*theta_dot - a*phip_dot*sin(theta)"
      - "y_dot + b/2*cos(theta)*theta_dot - (-a*phi_dot*cos(theta))"
      - "y_dot - b/2*cos(theta)*theta_dot - (-a*phip_dot*cos(theta))"
    rhs:
      - "x_dot - sin(theta)*(b/2*theta_dot + a*phi_dot)"
      - "x_dot - sin(theta)*(-b/2*theta_dot + a*phip_dot)"
      - "y_dot + cos(theta)*(b/2*theta_dot + a*phi_dot)"
      - "y_dot + cos(theta)*(-b/2*theta_dot + a*phip_dot)"
  - id: difference-1-2
    kind: identity
    text: "(1) - (2) = 0 = b dtheta + a(dphi - dphi')"
    note: >-
      (1) - (2) gives 0 = sin(theta)[b dtheta + a(dphi - dphi')]; the printed form has divided by sin(theta).
      Checked as: the difference of the right sides of (1) and (2) is sin(theta)[b dtheta + a(dphi - dphi')].
    lhs: "sin(theta)*(b/2*dtheta + a*dphi) - sin(theta)*(-b/2*dtheta + a*dphip)"
    rhs: "sin(theta)*(b*dtheta + a*(dphi - dphip))"
  - id: holonomic-constraint
    kind: holonomic
    text: "dtheta = -(a/b)(dphi - dphi'): one holonomic equation of constraint"
    pfaffian: {theta: b, phi: a, phip: "-a"}
    survivors: >-
      swap-symbol b -> a @ pfaffian.theta, sign @ pfaffian.theta (b -> -b) and swap-symbol a -> b @ pfaffian.phi: weak
      by the text. b dtheta + a dphi - a dphi' has constant coefficients, so it is exact (the differential of b theta
      + a phi - a phi'), and so is every form with constant coefficients: each mutant is holonomic too, and
      'holonomic' is all this claim asserts. The coefficients themselves are checked in difference-1-2 ((1) - (2) =
      sin theta [b dtheta + a (dphi - dphi')]) and in holonomic-integral (theta = C - (a/b)(phi - phi')).
  - id: holonomic-integral
    kind: identity
    text: "theta = -(a/b)(phi - phi') + C integrates dtheta = -(a/b)(dphi - dphi'); the problem states it as theta = C - (a/b)(phi - phi')"
    note: "Checked as: the time derivative of -(a/b)(phi - phi') + C is -(a/b)(phi. - phi'.) (rates, a dot for d/dt), and the two printed forms agree."
    lhs: "[Dt(-a/b*(phi - phip) + C), -a/b*(phi - phip) + C]"
    rhs: "[-a/b*(phi_dot - phip_dot), C - a/b*(phi - phip)]"
  - id: first-nonholonomic-equation
    kind: derivation
    text: "(1) cos(theta) + (3) sin(theta) = cos(theta) sin(theta)[(b/2) dtheta + a dphi] - sin(theta) cos(theta)[(b/2) dtheta + a dphi]: cos(theta) dx + sin(theta) dy = 0"
    given:
      dx: "sin(theta)*(b/2*dtheta + a*dphi)"
      dy: "-cos(theta)*(b/2*dtheta + a*dphi)"
    steps:
      - "cos(theta)*dx + sin(theta)*dy"
      - "cos(theta)*sin(theta)*(b/2*dtheta + a*dphi) - sin(theta)*cos(theta)*(b/2*dtheta + a*dphi)"
      - 0
  - id: sums-1-2-and-3-4
    kind: identity
    text: "(1) + (2) = 2 dx = sin(theta) a [dphi + dphi'], (3) + (4) = 2 dy = -cos(theta) a [dphi + dphi']"
    note: "Checked as: the sums of the right sides of (1), (2) and of (3), (4)."
    lhs:
      - "sin(theta)*(b/2*dtheta + a*dphi) + sin(theta)*(-b/2*dtheta + a*dphip)"
      - "-cos(theta)*(b/2*dtheta + a*dphi) - cos(theta)*(-b/2*dtheta + a*dphip)"
    rhs:
      - "sin(theta)*a*(dphi + dphip)"
      - "-cos(theta)*a*(dphi + dphip)"
  - id: multiplied
    kind: identity
    text: "multiply dy by -cos(theta) and dx by sin(theta): -cos(theta) dy = cos^2(theta) (a/2)[dphi + dphi'], sin(theta) dx = sin^2(theta) (a/2)[dphi + dphi']"
    given:
      dx: "sin(theta)*a*(dphi + dphip)/2"
      dy: "-cos(theta)*a*(dphi + dphip)/2"
    lhs: "[-cos(theta)*dy, sin(theta)*dx]"
    rhs: "[cos(theta)**2*a/2*(dphi + dphip), sin(theta)**2*a/2*(dphi + dphip)]"
  - id: second-nonholonomic-equation
    kind: identity
    text: "Add them together and presto! sin(theta) dx - cos(theta) dy = (a/2)[dphi + dphi']"
    given:
      dx: "sin(theta)*a*(dphi + dphip)/2"
      dy: "-cos(theta)*a*(dphi + dphip)/2"
    lhs: "sin(theta)*dx - cos(theta)*dy"
    rhs: "a/2*(dphi + dphip)"
  - id: first-constraint-nonholonomic
    kind: holonomic
    text: "cos(theta) dx + sin(theta) dy = 0 is a nonholonomic equation of constraint"
    integrable: false
    pfaffian: {x: "cos(theta)", y: "sin(theta)", theta: 0}
    survivors: >-
      sign @ pfaffian.y (sin theta -> sin(-theta)) and swap-symbol theta -> phip @ pfaffian.x (cos theta -> cos phi'):
      weak by the text. For cos theta dx + sin theta dy the Frobenius test w ^ dw is dx ^ dtheta ^ dy; with -sin theta
      it is -dx ^ dtheta ^ dy, and with cos phi' for cos theta it is cos phi' cos theta dx ^ dtheta ^ dy - sin theta
      sin phi' dx ^ dy ^ dphi', both nonzero, so both mutants are nonholonomic, which is all the text asserts here.
      The coefficients are derived and checked in first-nonholonomic-equation.
  - id: second-constraint-nonholonomic
    kind: holonomic
    text: "sin(theta) dx - cos(theta) dy = (1/2) a (dphi + dphi') is a nonholonomic equation of constraint"
    integrable: false
    pfaffian: {x: "sin(theta)", y: "-cos(theta)", phi: "-a/2", phip: "-a/2", theta: 0}
    survivors: >-
      drop-factor @ pfaffian.phip (-a/2 -> -a), swap-symbol a -> b @ pfaffian.phip and sin-cos @ pfaffian.y (-cos
      theta -> -sin theta): weak by the text. For sin theta dx - cos theta dy + p dphi + q dphi' with constant p, q,
      the dx ^ dtheta ^ dy part of w ^ dw is (sin^2 + cos^2) = 1 whatever p and q are, so no slip in the dphi, dphi'
      coefficients can make the form integrable; with -sin theta for -cos theta the terms dphi ^ dtheta ^ dx and dphi
      ^ dtheta ^ dy remain (cos theta times -a/2), so that mutant is nonholonomic too. 'Nonholonomic' is all the text
      asserts here; the coefficients are derived and checked in second-nonholonomic-equation.
  - id: constraints-nonholonomic-together
    kind: holonomic
    text: "there are two nonholonomic equations of constraint (with the holonomic one, the system is not integrable)"
    note: "The three Pfaffian forms together, in x, y, theta, phi, phi': Frobenius fails, so the system is nonholonomic."
    integrable: false
    pfaffian:
      - {x: "cos(theta)", y: "sin(theta)", theta: 0}
      - {x: "sin(theta)", y: "-cos(theta)", phi: "-a/2", phip: "-a/2", theta: 0}
      - {theta: b, phi: a, phip: "-a"}
    survivors: >-
      sin-cos @ pfaffian.1.y (cos theta dx + sin theta dy -> cos theta dx + cos theta dy): weak by the text. Three
      forms in five variables are non-integrable for almost any coefficients that depend on theta, and the mutated set
      fails the Frobenius test too (the harness finds dw_a ^ w_1 ^ w_2 ^ w_3 nonzero); 'not integrable' is all the
      text asserts. Each form's coefficients are checked where the text derives them (first-nonholonomic-equation,
      second-nonholonomic-equation, difference-1-2).
unchecked:
  - text: "It is negative because I decided to have axis in the first quadrent heading south-east. I also have the primed wheel south-west of the non-primed wheel."
    reason: description of a figure that is not printed; the resulting sign convention is checked in rolling-velocity-model
