source: {document: goldstein-solutions, chapter: 3, problem: "3.7a", page: 83}
title: "Elastic scattering off a target at rest: the recoil angle is Phi = (pi - Theta)/2"
# The problem opens on page 83 (Homework 5); v_cm = m1 v0/(m1 + m2) and the triangle are on page 84.
dimensions: true
symbols:
  m1: {positive: true, dimension: M}
  m2: {positive: true, dimension: M}
  v: {positive: true, dimension: "L/T"}
  v0: {positive: true, dimension: "L/T"}
  Theta: {positive: true, range: [0.01, 3.13], dimension: 1}
claims:
  - id: relative-speed
    kind: identity
    text: "in the center of mass frame both the particles momentum are equal, m1 v1' = m2 v2'; v1' = (mu/m1) v = m2 v/(m1 + m2)"
    note: >-
      First-principles check: in the CM frame the two particles move oppositely with speeds v1', v2' whose sum is the
      relative speed v; v1' = m2 v/(m1 + m2), v2' = m1 v/(m1 + m2) give equal momenta and v1' + v2' = v, with
      mu = m1 m2/(m1 + m2) the reduced mass.
    given: {mu: "m1*m2/(m1 + m2)", v1p: "m2*v/(m1 + m2)", v2p: "m1*v/(m1 + m2)"}
    lhs: ["m1*v1p", "v1p + v2p", "mu/m1*v"]
    rhs: ["m2*v2p", "v", "m2/(m1 + m2)*v"]
  - id: cm-speeds
    kind: identity
    text: "v = v0: v1' = m2 v0/(m1 + m2); this equation works the same way for v2', v2' = m1 v0/(m1 + m2)"
    note: >-
      First-principles check: before the collision, in the CM frame, the incident particle moves at v0 - v_cm and
      the target at -v_cm, v_cm = (m1 v0 + m2 0)/(m1 + m2) the velocity of the center of mass; an elastic collision
      keeps these speeds, so they are v1' and v2'.
    given: {vcm: "(m1*v0 + m2*0)/(m1 + m2)"}
    lhs: ["v0 - vcm", "0 - vcm"]
    rhs: ["m2/(m1 + m2)*v0", "-m1/(m1 + m2)*v0"]
  - id: elastic-energy
    kind: identity
    text: "because elastic collisions conserve kinetic energy, v = v0: the relative speed after the collision equals the initial speed"
    note: >-
      First-principles check: the CM-frame kinetic energy (1/2) m1 v1'^2 + (1/2) m2 v2'^2 with v1' = m2 v/(m1 + m2),
      v2' = m1 v/(m1 + m2) is (1/2) mu v^2, and before the collision it is (1/2) mu v0^2 (target at rest); so equal
      energies give v = v0 (v, v0 > 0).
    given: {mu: "m1*m2/(m1 + m2)", v1p: "m2*v/(m1 + m2)", v2p: "m1*v/(m1 + m2)"}
    lhs: "m1*v1p**2/2 + m2*v2p**2/2"
    rhs: "mu*v**2/2"
  - id: cm-velocity
    kind: identity
    text: "(m1 + m2) v_cm = m1 v0; we see v_cm = m1 v0/(m1 + m2); this is the same as v2': v2' = v_cm"
    note: >-
      First-principles check: v_cm is the rate of the center of mass (m1 x1 + m2 x2)/(m1 + m2), the incident
      particle at x1 = v0 t and the target at rest at x2 = 0; the second entry is v2' of cm-speeds.
    given: {xcm: "(m1*v0*t + m2*0)/(m1 + m2)"}
    lhs: ["(m1 + m2)*diff(xcm, t)", "diff(xcm, t)"]
    rhs: ["m1*v0", "m1/(m1 + m2)*v0"]
  - id: triangle
    kind: identity
    text: "an isosceles triangle where the two equal sides are v2' and v_cm: Phi + Phi + Theta = pi; Phi = (1/2)(pi - Theta)"
    given: {Phi: "(pi - Theta)/2"}
    lhs: "Phi + Phi + Theta"
    rhs: "pi"
  - id: recoil-angle-first-principles
    kind: identity
    text: "the angle of recoil of the target particle relative to the incident direction is Phi = (1/2)(pi - Theta)"
    note: >-
      First-principles check: the target's lab velocity is v_cm along the incident direction plus its CM velocity of
      speed v2' = v_cm, opposite to the scattered particle's, i.e. at angle Theta + pi (Theta the CM scattering angle).
      Its direction, atan2 of the transverse and the longitudinal components, measured on the side away from the
      scattered particle, is (pi - Theta)/2 for 0 < Theta < pi. Stays numeric (100 samples agree): neither backend
      reduces atan2(sin(Theta), 1 - cos(Theta)) to (pi - Theta)/2 (SymPy unknown; Maxima leaves the atan2, also with
      a where Theta < pi); the same direction is proved through its tangent in recoil-angle-tangent.
    given: {vcm: "m1*v0/(m1 + m2)", v2p: "m1*v0/(m1 + m2)"}
    lhs: "atan2(v2p*sin(Theta), vcm - v2p*cos(Theta))"
    rhs: "(pi - Theta)/2"
  - id: recoil-angle-tangent
    kind: identity
    text: "the angle of recoil of the target particle relative to the incident direction is Phi = (1/2)(pi - Theta)"
    note: >-
      The same first-principles check through the tangent: the target's lab velocity has components
      (v_cm - v2' cos(Theta), v2' sin(Theta)) with v2' = v_cm, both positive for 0 < Theta < pi, so its angle Phi lies in
      (0, pi/2) and is fixed by tan(Phi) = v2' sin(Theta)/(v_cm - v2' cos(Theta)); (pi - Theta)/2 lies in (0, pi/2) too.
    given: {vcm: "m1*v0/(m1 + m2)", v2p: "m1*v0/(m1 + m2)"}
    lhs: "tan((pi - Theta)/2)"
    rhs: "v2p*sin(Theta)/(vcm - v2p*cos(Theta))"
unchecked:
  - text: "It helps to draw a figure for this problem ... If we draw both frames in the same diagram, we can see an isosceles triangle"
    reason: "a figure described in prose; its content is checked in recoil-angle-first-principles"
  - text: "the equation after (3.110) in Goldstein for the relationship of the relative speed v after the collision to the speed in the CM system; equation (3.2)"
    reason: "textbook equations quoted; they are checked from first principles in relative-speed"
