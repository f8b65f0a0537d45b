source: {document: goldstein-solutions, chapter: 1, problem: "1.20", page: 37}
title: "The Lagrangian m^2 x'^4/12 + m x'^2 V(x) - V^2(x) (Exercises version)"
symbols:
  m: positive
  V: {function: [x]}
coordinates: [x]
claims:
  - id: dl-dx
    kind: identity
    text: "with L = m^2 x'^4/12 - m x'^2 V(x) - V^2(x): dL/dx = -m x'^2 V'(x) - 2 V(x) V'(x)"
    note: >-
      Page 37 estimated from the page breaks after the marker of page 36. The text replaces the problem's
      L = m^2 x'^4/12 + m x'^2 V(x) - V2(x) by L = m^2 x'^4/12 - m x'^2 V(x) - V^2(x), believing the sign of the middle
      term to be a misprint of the 3rd edition; this and the following claims use the text's Lagrangian. OCR lost the overdots.
    given: {L: "m**2*x_dot**4/12 - m*x_dot**2*V - V**2"}
    lhs: "diff(L, x)"
    rhs: "-m*x_dot**2*diff(V, x) - 2*V*diff(V, x)"
  - id: dl-dxdot
    kind: identity
    text: "dL/dx' = m^2 x'^3/3 + 2 m x' V(x)"
    given: {L: "m**2*x_dot**4/12 - m*x_dot**2*V - V**2"}
    lhs: "diff(L, x_dot)"
    rhs: "m**2*x_dot**3/3 + 2*m*x_dot*V"
    expect: false
    consequence: step
    erratum: "With the text's L (-m x'^2 V) the derivative is m^2 x'^3/3 - 2 m x' V; the printed +2 m x' V is the derivative of the problem's original L (+m x'^2 V)."
  - id: dl-dxdot-corrected
    kind: identity
    text: "(corrected) dL/dx' = m^2 x'^3/3 - 2 m x' V(x) for the text's L"
    corrects: dl-dxdot
    given: {L: "m**2*x_dot**4/12 - m*x_dot**2*V - V**2"}
    lhs: "diff(L, x_dot)"
    rhs: "m**2*x_dot**3/3 - 2*m*x_dot*V"
  - id: ddt-dl-dxdot
    kind: identity
    text: "d/dt dL/dx' = d/dt(m^2 x'^3/3 + 2 m x' V) = m^2 x'^2 x'' + 2 m V(x) x''"
    note: "Checked as the time derivative of the printed dL/dx'."
    lhs: "Dt(m**2*x_dot**3/3 + 2*m*x_dot*V)"
    rhs: "m**2*x_dot**2*x_ddot + 2*m*V*x_ddot"
    expect: false
    consequence: step
    erratum: "d/dt [2 m x' V(x)] = 2 m V x'' + 2 m V'(x) x'^2: the term 2 m V' x'^2 from the time dependence of V(x(t)) is dropped."
  - id: ddt-dl-dxdot-corrected
    kind: identity
    text: "(corrected) d/dt(m^2 x'^3/3 + 2 m x' V) = m^2 x'^2 x'' + 2 m V x'' + 2 m V' x'^2"
    corrects: ddt-dl-dxdot
    lhs: "Dt(m**2*x_dot**3/3 + 2*m*x_dot*V)"
    rhs: "m**2*x_dot**2*x_ddot + 2*m*V*x_ddot + 2*m*diff(V, x)*x_dot**2"
  - id: eom-text-lagrangian
    kind: equations-of-motion
    text: "m x'^2 V' + 2 V V' + m^2 x'^2 x'' + 2 m V x'' = 0 is our equation of motion"
    note: "Checked against the text's Lagrangian L = m^2 x'^4/12 - m x'^2 V - V^2."
    lagrangian: "m**2*x_dot**4/12 - m*x_dot**2*V - V**2"
    equations: ["m*x_dot**2*diff(V, x) + 2*V*diff(V, x) + m**2*x_dot**2*x_ddot + 2*m*V*x_ddot = 0"]
    expect: false
    consequence: step
    erratum: >-
      The two slips above cancel into the equation of motion of the problem's original Lagrangian
      L = m^2 x'^4/12 + m x'^2 V - V^2, not of the text's L with -m x'^2 V, whose equation is
      m^2 x'^2 x'' - 2 m V x'' - m x'^2 V' + 2 V V' = 0 (and does not factor). The sign the text 'corrects' was right.
  - id: eom-text-lagrangian-corrected
    kind: equations-of-motion
    text: "(corrected) the text's L gives m^2 x'^2 x'' - 2 m V x'' - m x'^2 V' + 2 V V' = 0"
    corrects: eom-text-lagrangian
    lagrangian: "m**2*x_dot**4/12 - m*x_dot**2*V - V**2"
    equations: ["m**2*x_dot**2*x_ddot - 2*m*V*x_ddot - m*x_dot**2*diff(V, x) + 2*V*diff(V, x) = 0"]
  - id: eom-original-lagrangian
    kind: equations-of-motion
    text: "(corrected) the printed equation is that of the problem's L = m^2 x'^4/12 + m x'^2 V(x) - V^2(x)"
    corrects: eom-text-lagrangian
    lagrangian: "m**2*x_dot**4/12 + m*x_dot**2*V - V**2"
    equations: ["m*x_dot**2*diff(V, x) + 2*V*diff(V, x) + m**2*x_dot**2*x_ddot + 2*m*V*x_ddot = 0"]
  - id: factorization
    kind: derivation
    text: >-
      dividing by 2: (m x'^2/2) V' + V V' + (m x'^2/2) m x'' + m x'' V = 0; (m x'^2/2 + V) V' + m x'' (m x'^2/2 + V) = 0;
      therefore (m x'^2/2 + V)(m x'' + V') = 0
    steps:
      - "(m*x_dot**2*diff(V, x) + 2*V*diff(V, x) + m**2*x_dot**2*x_ddot + 2*m*V*x_ddot)/2"
      - "m*x_dot**2/2*diff(V, x) + V*diff(V, x) + m*x_dot**2/2*m*x_ddot + m*x_ddot*V"
      - "(m*x_dot**2/2 + V)*diff(V, x) + m*x_ddot*(m*x_dot**2/2 + V)"
      - "(m*x_dot**2/2 + V)*(m*x_ddot + diff(V, x))"
  - id: energy-squared
    kind: identity
    text: "this looks like E . E' = 0 because E = m x'^2/2 + V(x); that would mean d/dt E^2 = 2 E E' = 0, so E^2 is a constant"
    note: "With E' = dE/dt = x'(m x'' + V'), d/dt E^2 = 2 x' (m x'^2/2 + V)(m x'' + V'), which vanishes on the factored equation."
    given: {E: "m*x_dot**2/2 + V"}
    lhs: "Dt(E**2)"
    rhs: "2*x_dot*(m*x_dot**2/2 + V)*(m*x_ddot + diff(V, x))"
unchecked:
  - text: "I believe there are two errors in the 3rd edition version of this question. Namely, there should be a negative sign in front of m x'^2 V(x) and the V2(x) should be a V^2(x)."
    reason: "a judgement on the problem statement; V2 read as V^2 is accepted, while the sign change is shown wrong by eom-text-lagrangian"
  - text: "if E = 0 at t = 0 then E = 0 for all other times. If E != 0 at t = 0 then E != 0 all other times while m x'' + V' = 0."
    reason: qualitative discussion of the two branches
