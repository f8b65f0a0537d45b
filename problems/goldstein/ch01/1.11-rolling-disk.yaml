source: {document: goldstein-solutions, chapter: 1, problem: "1.11", page: 21}
title: Uniform disk rolling without slipping, pushed by a horizontal force in its plane
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  r: {positive: true, dimension: L}
  Q: {real: true, dimension: "M*L/T**2"}
  x: {real: true, dimension: L}
coordinates: [x]
claims:
  - id: kinetic-energy
    kind: identity
    text: "T = (1/2) m v^2 = (1/2) m (r omega)^2, V = 0"
    note: >-
      Page 21 estimated from the page breaks between the markers of pages 19 and 23. x is the position of the
      centre of the disk and omega = x'/r its angular velocity (rolling without slipping). Checked from first
      principles: translation of the centre plus rotation of a uniform thin disk about its axis, I = m r^2/2.
    given: {omega: "x_dot/r"}
    lhs: "m*(r*omega)**2/2"
    rhs: "m*x_dot**2/2 + (m*r**2/2)*omega**2/2"
    expect: false
    consequence: result
    erratum: >-
      The kinetic energy omits the rotation of the disk. A uniform disk rolling without slipping has
      T = m v^2/2 + (1/2)(m r^2/2) omega^2 = (3/4) m r^2 omega^2 = (3/4) m x'^2, not m (r omega)^2/2.
  - id: kinetic-energy-corrected
    kind: identity
    text: "(corrected) T = (1/2) m (r omega)^2 + (1/2)(m r^2/2) omega^2 = (3/4) m r^2 omega^2"
    corrects: kinetic-energy
    given: {omega: "x_dot/r"}
    lhs: "3*m*r**2*omega**2/4"
    rhs: "m*x_dot**2/2 + (m*r**2/2)*omega**2/2"
  - id: lagrange-equation
    kind: equations-of-motion
    text: "L = (1/2) m (r omega)^2; d/dt dL/dx' - dL/dx = Q gives d/dt m (r omega) = Q, m (r omega)' = Q"
    note: "OCR lost the overdots; read as L = m x'^2/2 with x' = r omega, and m r omega' = m x'' = Q. Checked against the printed Lagrangian."
    lagrangian: "m*x_dot**2/2"
    forces: {x: Q}
    equations: ["m*x_ddot = Q"]
  - id: lagrange-equation-corrected
    kind: equations-of-motion
    text: "(corrected) with L = (3/4) m x'^2 the equation is (3/2) m x'' = Q"
    corrects: kinetic-energy
    note: "The printed m (r omega)' = Q holds for a point mass (or a disk sliding without rotation), not for the rolling disk."
    lagrangian: "3*m*x_dot**2/4"
    forces: {x: Q}
    equations: ["3*m*x_ddot/2 = Q"]
unchecked:
  - text: "If the force is not applied parallel to the plane of the disk, there might be some slipping, or another generalized coordinate such as theta would have to be introduced; the velocity would not be only in the x-direction."
    reason: qualitative discussion in prose
  - text: "find the generalized force"
    reason: "the text names Q but never gives it (for a horizontal force F at the centre, Q_x = F); nothing to check"
