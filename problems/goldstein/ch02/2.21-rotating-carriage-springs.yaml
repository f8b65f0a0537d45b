source: {document: goldstein-solutions, chapter: 2, problem: "2.21", page: 70}
title: Carriage on a rotating beam with two springs; energy and Jacobi integrals in the lab and rotating frames
# Page: the OCR marks pages 69 and 71; the problem opens at the page break between them (page 70).
# r(x, y), l(x, y), E(x, y) and the velocities are printed on page 71, T(r, l), E(r, l), L(x, y) and h(x, y)
# on page 72, L(r, l) and h(r, l) on page 73.
# OCR lost every overdot; a dotted letter is written x_dot, r_dot, ... where the product or the line confirms it.
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: "M/T**2"}
  r0: {positive: true, dimension: L}
  omega: {positive: true, dimension: "1/T"}
  x: {real: true, dimension: L}
  y: {real: true, dimension: L}
  r: {real: true, dimension: L}
  l: {real: true, dimension: L}
coordinates: [x, y, r, l]
claims:
  - id: inverse-transformation
    kind: identity
    text: >-
      x = (r0 + r) cos(omega t) - l sin(omega t), y = (r0 + r) sin(omega t) + l cos(omega t);
      r = x cos(omega t) + y sin(omega t) - r0, l = -x sin(omega t) + y cos(omega t)
    note: "Checked: the printed r(x, y) and l(x, y), evaluated at the printed x(r, l, t) and y(r, l, t), give back r and l."
    given: &XY
      X: "(r0 + r)*cos(omega*t) - l*sin(omega*t)"
      Y: "(r0 + r)*sin(omega*t) + l*cos(omega*t)"
    lhs: ["X*cos(omega*t) + Y*sin(omega*t) - r0", "-X*sin(omega*t) + Y*cos(omega*t)"]
    rhs: [r, l]
  - id: energy-lab-time-dependent
    kind: identity
    text: >-
      E(x, y) = (1/2) m (x'^2 + y'^2) + (1/2) k ((x cos(omega t) + y sin(omega t) - r0)^2 + (-x sin(omega t) + y cos(omega t))^2).
      This energy is explicitly dependent on time.
    note: >-
      Checked: the explicit time derivative of the printed E(x, y) is -k omega r0 (-x sin(omega t) + y cos(omega t)) = -k omega r0 l,
      not identically zero.
    lhs: >-
      diff(m*(x_dot**2 + y_dot**2)/2 + k*((x*cos(omega*t) + y*sin(omega*t) - r0)**2
      + (-x*sin(omega*t) + y*cos(omega*t))**2)/2, t)
    rhs: "-k*omega*r0*(-x*sin(omega*t) + y*cos(omega*t))"
  - id: kinetic-lab-restated
    kind: identity
    text: "Where in the laboratory frame, T(x, y) = (1/2)(x'^2 + y'^2)"
    note: "Read as printed: \"T (x, y) = 12 (x2 + y2)\", with no m (the first statement of T on page 70 has it); the OCR leaves a space after the 1/2, so a lost m cannot be fully excluded. Checked against the kinetic energy of the mass m."
    lhs: "(x_dot**2 + y_dot**2)/2"
    rhs: "m*(Dt(x)**2 + Dt(y)**2)/2"
    expect: false
    consequence: step
    erratum: "The mass is dropped: T(x, y) = (1/2) m (x'^2 + y'^2), as the text writes on page 70 and uses in T(r, l) below."
  - id: kinetic-lab-restated-corrected
    kind: identity
    text: "(corrected) T(x, y) = (1/2) m (x'^2 + y'^2)"
    corrects: kinetic-lab-restated
    lhs: "m*(x_dot**2 + y_dot**2)/2"
    rhs: "m*(Dt(x)**2 + Dt(y)**2)/2"
  - id: x-velocity
    kind: identity
    text: "x' = -omega (r0 + r) sin(omega t) + r' cos(omega t) - l omega cos(omega t) - l' sin(omega t)"
    note: "OCR lost the dots: \"r cos ωt\" and \"l sinωt\" read as r_dot cos(omega t) and l_dot sin(omega t) (the l omega term is the other one)."
    given: *XY
    lhs: "Dt(X)"
    rhs: "-omega*(r0 + r)*sin(omega*t) + r_dot*cos(omega*t) - l*omega*cos(omega*t) - l_dot*sin(omega*t)"
  - id: y-velocity
    kind: identity
    text: "y' = omega (r0 + r) cos(omega t) + r' sin(omega t) - l omega sin(omega t) - l' cos(omega t)"
    note: "OCR lost the dots: \"r sinωt\" and \"l cos ωt\" read as r_dot sin(omega t) and l_dot cos(omega t); the sign of the last term read as printed."
    given: *XY
    lhs: "Dt(Y)"
    rhs: "omega*(r0 + r)*cos(omega*t) + r_dot*sin(omega*t) - l*omega*sin(omega*t) - l_dot*cos(omega*t)"
    expect: false
    consequence: step
    erratum: >-
      Sign of the last term: d/dt [l cos(omega t)] = l' cos(omega t) - l omega sin(omega t), so y' ends with + l' cos(omega t).
      The squares and cross terms that follow (x'^2 + y'^2, C.T.) are those of the right y'.
  - id: y-velocity-corrected
    kind: identity
    text: "(corrected) y' = omega (r0 + r) cos(omega t) + r' sin(omega t) - l omega sin(omega t) + l' cos(omega t)"
    corrects: y-velocity
    given: *XY
    lhs: "Dt(Y)"
    rhs: "omega*(r0 + r)*cos(omega*t) + r_dot*sin(omega*t) - l*omega*sin(omega*t) + l_dot*cos(omega*t)"
  - id: velocity-squared
    kind: identity
    text: >-
      Squaring both and adding them yields x'^2 + y'^2 = omega^2 (r0 + r)^2 + r'^2 + l^2 omega^2 + l'^2 + C.T.,
      where cross terms, C.T. are C.T. = 2 omega (r0 + r) l' - 2 r' l omega
    note: >-
      The OCR prints "ω2(r0 + r)2r2 + l2ω2 + l2" with no operator between (r0 + r)^2 and r'^2 (here and in T(r, l));
      read as a sum, omega^2 (r0 + r)^2 + r_dot^2 + l^2 omega^2 + l_dot^2, which the collected form of T (below) confirms.
      Checked from the time derivatives of the printed x(r, l, t), y(r, l, t).
    given:
      X: "(r0 + r)*cos(omega*t) - l*sin(omega*t)"
      Y: "(r0 + r)*sin(omega*t) + l*cos(omega*t)"
      CT: "2*omega*(r0 + r)*l_dot - 2*r_dot*l*omega"
    lhs: "Dt(X)**2 + Dt(Y)**2"
    rhs: "omega**2*(r0 + r)**2 + r_dot**2 + l**2*omega**2 + l_dot**2 + CT"
  - id: kinetic-rotating
    kind: derivation
    text: >-
      T(r, l) = (1/2) m (omega^2 (r0 + r)^2 + r'^2 + l^2 omega^2 + l'^2 + 2 omega (r0 + r) l' - 2 r' l omega);
      collecting terms, T(r, l) = (1/2) m (omega^2 (r0 + r + l'/omega)^2 + (r' - l omega)^2)
    note: >-
      Fraction flattened in the OCR ("r0 + r + l ω"): read as r0 + r + l_dot/omega. The first step is the kinetic energy
      of the mass at the printed x(r, l, t), y(r, l, t); "+" between (r0 + r)^2 and r'^2 read as in velocity-squared.
    given: *XY
    steps:
      - "m*(Dt(X)**2 + Dt(Y)**2)/2"
      - "m*(omega**2*(r0 + r)**2 + r_dot**2 + l**2*omega**2 + l_dot**2 + 2*omega*(r0 + r)*l_dot - 2*r_dot*l*omega)/2"
      - "m*(omega**2*(r0 + r + l_dot/omega)**2 + (r_dot - l*omega)**2)/2"
  - id: energies-agree
    kind: identity
    text: >-
      E(r, l) = T(r, l) + (1/2) k (l^2 + r^2) = (1/2) m (omega^2 (r0 + r + l'/omega)^2 + (r' - l omega)^2) + (1/2) k (l^2 + r^2)
    note: >-
      First-principles check: the printed E(x, y), evaluated at x = x(r, l, t), y = y(r, l, t) and their time derivatives,
      is the printed E(r, l): the two are one function on the state, written in two sets of coordinates.
    given: *XY
    lhs: >-
      m*(Dt(X)**2 + Dt(Y)**2)/2 + k*((X*cos(omega*t) + Y*sin(omega*t) - r0)**2 + (-X*sin(omega*t) + Y*cos(omega*t))**2)/2
    rhs: "m*(omega**2*(r0 + r + l_dot/omega)**2 + (r_dot - l*omega)**2)/2 + k*(l**2 + r**2)/2"
  - id: energy-rotating-no-explicit-time
    kind: identity
    text: "E(r, l) has no explicit time dependence"
    lhs: "diff(m*(omega**2*(r0 + r + l_dot/omega)**2 + (r_dot - l*omega)**2)/2 + k*(l**2 + r**2)/2, t)"
    rhs: 0
  - id: energy-rotating-conserved
    kind: identity
    text: "This has no explicit time dependence, therefore energy in the rotating frame is conserved. E(r, l) is conserved."
    note: >-
      Checked with the text's L(r, l) = T(r, l) - (1/2) k (r^2 + l^2) (page 73): dE/dt is linear in r'' and l'', and the
      Euler-Lagrange expressions are m r'' + ... and m l'' + ..., so E is conserved on every motion exactly when
      dE/dt = (dE/dr'/m) EL_r + (dE/dl'/m) EL_l identically.
    given: &RL
      T: "m*(omega**2*(r0 + r + l_dot/omega)**2 + (r_dot - l*omega)**2)/2"
      L: "T - k*(r**2 + l**2)/2"
      En: "T + k*(l**2 + r**2)/2"
    lhs: "Dt(En)"
    rhs: "diff(En, r_dot)/m*EL(L, r) + diff(En, l_dot)/m*EL(L, l)"
    expect: false
    consequence: result
    erratum: >-
      E(r, l) is not conserved: it is the same function as E(x, y) (see energies-agree), which the text rightly finds not
      conserved; no explicit t in one set of coordinates does not make it a constant. On the motion
      dE/dt = -k omega r0 l (the work of the drive that keeps omega constant); the conserved quantity of the rotating
      frame is the Jacobi integral h(r, l) = E - omega J_z (J_z the angular momentum about the axis), as the text finds later.
  - id: energy-rotating-conserved-corrected
    kind: identity
    text: "(corrected) dE(r, l)/dt = (dE/dr'/m) EL_r + (dE/dl'/m) EL_l - k omega r0 l, so on the motion dE/dt = -k omega r0 l, not 0"
    corrects: energy-rotating-conserved
    given: *RL
    lhs: "Dt(En)"
    rhs: "diff(En, r_dot)/m*EL(L, r) + diff(En, l_dot)/m*EL(L, l) - k*omega*r0*l"
  - id: potential-no-velocity
    kind: identity
    text: "Notice that V(x, y) does not have any dependence on x' or y'."
    given: &V
      V: "k*((x*cos(omega*t) + y*sin(omega*t) - r0)**2 + (-x*sin(omega*t) + y*cos(omega*t))**2)/2"
    lhs: ["diff(V, x_dot)", "diff(V, y_dot)"]
    rhs: [0, 0]
  - id: jacobi-lab
    kind: derivation
    text: >-
      h = x' dL/dx' + y' dL/dy' - L(x, y); h = x' m x' + y' m y' - (1/2) m (x'^2 + y'^2) + V(x, y);
      h = (1/2) m (x'^2 + y'^2) + (1/2) k ((x cos(omega t) + y sin(omega t) - r0)^2 + (-x sin(omega t) + y cos(omega t))^2).
      This is equal to the energy, h(x, y) = E(x, y)
    note: "L(x, y) = (1/2) m (x'^2 + y'^2) - V(x, y) as printed; the last step is the printed E(x, y)."
    given: &LXY
      V: "k*((x*cos(omega*t) + y*sin(omega*t) - r0)**2 + (-x*sin(omega*t) + y*cos(omega*t))**2)/2"
      L: "m*(x_dot**2 + y_dot**2)/2 - V"
    steps:
      - "x_dot*diff(L, x_dot) + y_dot*diff(L, y_dot) - L"
      - "x_dot*m*x_dot + y_dot*m*y_dot - m*(x_dot**2 + y_dot**2)/2 + V"
      - "m*(x_dot**2 + y_dot**2)/2 + k*((x*cos(omega*t) + y*sin(omega*t) - r0)**2 + (-x*sin(omega*t) + y*cos(omega*t))**2)/2"
      - "m*(x_dot**2 + y_dot**2)/2 + k*((x*cos(omega*t) + y*sin(omega*t) - r0)**2 + (-x*sin(omega*t) + y*cos(omega*t))**2)/2"
  - id: jacobi-lab-not-conserved
    kind: derivation
    text: "Because it is dependent on time, dh/dt = -dL/dt != 0, we know h(x, y) is not conserved in the lab frame."
    note: >-
      Checked: dh/dt - x' EL_x - y' EL_y = -dL/dt (explicit) = -k omega r0 (-x sin(omega t) + y cos(omega t)), so on the
      motion (EL = 0) dh/dt = -k omega r0 l, not identically 0.
    given: *LXY
    steps:
      - "Dt(x_dot*diff(L, x_dot) + y_dot*diff(L, y_dot) - L) - x_dot*EL(L, x) - y_dot*EL(L, y)"
      - "-diff(L, t)"
      - "-k*omega*r0*(-x*sin(omega*t) + y*cos(omega*t))"
  - id: lagrangian-rotating
    kind: identity
    text: "For the rotating frame, the Lagrangian is L(r, l) = T(r, l) - (1/2) k (r^2 + l^2), T(r, l) = (1/2) m (omega^2 (r0 + r + l'/omega)^2 + (r' - l omega)^2)"
    note: "First-principles check: the printed L(x, y) at x = x(r, l, t), y = y(r, l, t) is the printed L(r, l)."
    given: *XY
    lhs: >-
      m*(Dt(X)**2 + Dt(Y)**2)/2 - k*((X*cos(omega*t) + Y*sin(omega*t) - r0)**2 + (-X*sin(omega*t) + Y*cos(omega*t))**2)/2
    rhs: "m*(omega**2*(r0 + r + l_dot/omega)**2 + (r_dot - l*omega)**2)/2 - k*(r**2 + l**2)/2"
  - id: jacobi-rotating
    kind: derivation
    text: >-
      h(r, l) = r' dL/dr' + l' dL/dl' - L(r, l) = r' m (r' - l omega) + l' m omega (r0 + r + l'/omega) - L(r, l);
      h = (r' - l omega)(m r' - (1/2) m (r' - l omega)) + (r0 + r + l'/omega)(m omega l' - (1/2) m omega^2 (r0 + r + l'/omega)) + (1/2) k (l^2 + r^2);
      h = (r' - l omega)(m r'/2 + (1/2) m l omega) + (r0 + r + l'/omega)((1/2) m omega l' - (1/2) m omega^2 (r0 + r)) + (1/2) k (l^2 + r^2);
      h = (1/2) m (r'^2 + l'^2) + (1/2) k (l^2 + r^2) + (1/2)[r' m l omega - l omega m r' - m l^2 omega^2 + (r0 + r) m omega l' - m omega^2 (r0 + r)^2 - m omega l' (r0 + r)];
      h(r, l) = (1/2) m (r'^2 + l'^2) + (1/2) k (l^2 + r^2) - (1/2) m omega^2 (l^2 + (r0 + r)^2)
    note: >-
      OCR lost the dots and flattened the fractions ("mr 2" is m r'/2, "l ω" in the brackets is l'/omega); each dotted letter
      read where the factor of L it comes from confirms it (dL/dr' = m(r' - l omega), dL/dl' = m omega (r0 + r + l'/omega)).
    given: *RL
    steps:
      - "r_dot*diff(L, r_dot) + l_dot*diff(L, l_dot) - L"
      - "r_dot*m*(r_dot - l*omega) + l_dot*m*omega*(r0 + r + l_dot/omega) - L"
      - >-
        (r_dot - l*omega)*(m*r_dot - m*(r_dot - l*omega)/2)
        + (r0 + r + l_dot/omega)*(m*omega*l_dot - m*omega**2*(r0 + r + l_dot/omega)/2) + k*(l**2 + r**2)/2
      - >-
        (r_dot - l*omega)*(m*r_dot/2 + m*l*omega/2)
        + (r0 + r + l_dot/omega)*(m*omega*l_dot/2 - m*omega**2*(r0 + r)/2) + k*(l**2 + r**2)/2
      - >-
        m*(r_dot**2 + l_dot**2)/2 + k*(l**2 + r**2)/2 + (r_dot*m*l*omega - l*omega*m*r_dot - m*l**2*omega**2
        + (r0 + r)*m*omega*l_dot - m*omega**2*(r0 + r)**2 - m*omega*l_dot*(r0 + r))/2
      - "m*(r_dot**2 + l_dot**2)/2 + k*(l**2 + r**2)/2 - m*omega**2*(l**2 + (r0 + r)**2)/2"
  - id: jacobi-rotating-conserved
    kind: derivation
    text: "This has no time dependence ... dh/dt = -dL/dt = 0. We have h(r, l) conserved in the rotating frame."
    note: "Checked: dh/dt - r' EL_r - l' EL_l = -dL/dt (explicit) = 0, so h(r, l) is constant on every motion."
    given: *RL
    steps:
      - "Dt(r_dot*diff(L, r_dot) + l_dot*diff(L, l_dot) - L) - r_dot*EL(L, r) - l_dot*EL(L, l)"
      - "-diff(L, t)"
      - "0"
  - id: rotational-energy-term
    kind: identity
    text: "this nice way of writing it reveals an energy term of rotation ... It is of the form E = -(1/2) I omega^2"
    note: >-
      First-principles check: with I = m (x^2 + y^2), the moment of inertia of the mass about the rotation axis at the
      printed x(r, l, t), y(r, l, t), the last term of h(r, l) is -(1/2) I omega^2.
    given: *XY
    lhs: "-m*omega**2*(l**2 + (r0 + r)**2)/2"
    rhs: "-(m*(X**2 + Y**2))*omega**2/2"
  - id: jacobi-integrals-relation
    kind: identity
    text: "Discuss the relationship between the two Jacobi integrals (first-principles check, not printed): h(r, l) = h(x, y) - omega J_z"
    note: >-
      Not printed: the text discusses the relationship only through the term -(1/2) I omega^2. Checked: the printed h(r, l) equals
      the printed h(x, y) = E(x, y) at the transformation, minus omega times the angular momentum J_z = m (x y' - y x')
      about the axis.
    given: *XY
    lhs: "m*(r_dot**2 + l_dot**2)/2 + k*(l**2 + r**2)/2 - m*omega**2*(l**2 + (r0 + r)**2)/2"
    rhs: >-
      m*(Dt(X)**2 + Dt(Y)**2)/2 + k*((X*cos(omega*t) + Y*sin(omega*t) - r0)**2 + (-X*sin(omega*t) + Y*cos(omega*t))**2)/2
      - omega*m*(X*Dt(Y) - Y*Dt(X))
unchecked:
  - text: "The potential, in the rotating frame is V(r, l) = (1/2) k (r^2 + l^2), where r is simply the distance stretched from equilibrium for the large spring. Since the small spring has zero equilibrium length, the potential energy for it is just (1/2) k l^2."
    reason: the model of the two springs, read from the figure and the statement; every later claim uses this V
  - text: "Solving for them, by drawing a diagram, yields x = (r0 + r) cos(omega t) - l sin(omega t), y = (r0 + r) sin(omega t) + l cos(omega t)"
    reason: the geometry of a figure; the inverse formulas and everything built on this transformation are checked
  - text: "Multiplying x by cos(omega t) and y by sin(omega t), adding the two equations and solving for r ... Multiplying x by sin and y by cos, adding and solving for l"
    reason: a procedure in prose; its results are checked in inverse-transformation
  - text: "This energy is explicitly dependent on time. Thus it is NOT conserved in the lab frame. E(x, y) is not conserved."
    reason: "the conclusion is right, and checked through h(x, y) = E(x, y) in jacobi-lab and jacobi-lab-not-conserved (dE/dt = -k omega r0 l on the motion); the explicit time dependence is checked in energy-lab-time-dependent"
  - text: "this nice way of writing it reveals an energy term of rotation in the lab frame that can't be seen in the rotating frame"
    reason: physical interpretation in prose; the form -(1/2) I omega^2 is checked in rotational-energy-term
