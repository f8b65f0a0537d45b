source: {document: goldstein-solutions, chapter: 9, problem: "9.16", page: 133}
title: Poisson brackets of the Euler-angle rates of a symmetric body
note: >-
  Dimensions: f is "any arbitrary function of the Euler angles" (which are pure numbers), with no physical quantity
  named; it is declared a pure number.
dimensions: true
symbols:
  theta: {real: true, range: [0.2, 2.9], dimension: 1}
  phi: {real: true, dimension: 1}
  psi: {real: true, dimension: 1}
  p_theta: {real: true, dimension: "M*L**2/T"}
  p_phi: {real: true, dimension: "M*L**2/T"}
  p_psi: {real: true, dimension: "M*L**2/T"}
  I1: {positive: true, dimension: "M*L**2"}
  I3: {positive: true, dimension: "M*L**2"}
  f: {function: [theta, phi, psi], dimension: 1}
coordinates: [theta, phi, psi]
canonical: {q: [theta, phi, psi], p: [p_theta, p_phi, p_psi]}
claims:
  - id: phi-dot-from-goldstein
    kind: identity
    text: "From Goldstein's section on Euler angles, phi' = (I1 b - I1 a cos theta)/(I1 sin^2 theta) = (p_phi - p_psi cos theta)/(I1 sin^2 theta)"
    note: >-
      Goldstein's constants of the heavy symmetric top: p_psi = I1 a, p_phi = I1 b. First-principles check of the
      first form, as in rates-from-lagrangian (which checks the second): with the momenta p = dT/dq' of
      T = I1(w1^2 + w2^2)/2 + I3 w3^2/2, a = p_psi/I1 and b = p_phi/I1 give back phi'.
    given:
      w1: {tex: '\dot\phi\sin\theta\sin\psi + \dot\theta\cos\psi'}
      w2: {tex: '\dot\phi\sin\theta\cos\psi - \dot\theta\sin\psi'}
      w3: {tex: '\dot\phi\cos\theta + \dot\psi'}
      L: {tex: '\frac{1}{2} I_1 (w_1^2 + w_2^2) + \frac{1}{2} I_3 w_3^2'}
      a: {tex: '\frac{1}{I_1}\frac{\partial L}{\partial\dot\psi}'}
      b: {tex: '\frac{1}{I_1}\frac{\partial L}{\partial\dot\phi}'}
    lhs: {tex: '\frac{I_1 b - I_1 a\cos\theta}{I_1\sin^2\theta}'}
    rhs: {tex: '\dot\phi'}
  - id: rates-from-lagrangian
    kind: identity
    text: "phi' = (p_phi - p_psi cos theta)/(I1 sin^2 theta) and psi' = p_psi/I3 - (p_phi - p_psi cos theta)/(I1 sin^2 theta) cos theta"
    note: >-
      First-principles check of the quoted rates: T = I1(w1^2 + w2^2)/2 + I3 w3^2/2 with the body components
      w1 = phi' sin theta sin psi + theta' cos psi, w2 = phi' sin theta cos psi - theta' sin psi, w3 = phi' cos theta + psi';
      with p = dT/dq' (a potential V(theta) does not change the momenta) the two formulas give back phi' and psi'.
    given:
      w1: {tex: '\dot\phi\sin\theta\sin\psi + \dot\theta\cos\psi'}
      w2: {tex: '\dot\phi\sin\theta\cos\psi - \dot\theta\sin\psi'}
      w3: {tex: '\dot\phi\cos\theta + \dot\psi'}
      L: {tex: '\frac{1}{2} I_1 (w_1^2 + w_2^2) + \frac{1}{2} I_3 w_3^2'}
      p_theta: {tex: '\frac{\partial L}{\partial\dot\theta}'}
      p_phi: {tex: '\frac{\partial L}{\partial\dot\phi}'}
      p_psi: {tex: '\frac{\partial L}{\partial\dot\psi}'}
    lhs:
      - {tex: '\frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}'}
      - {tex: '\frac{p_\psi}{I_3} - \frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}\cos\theta'}
    rhs: [{tex: '\dot\phi'}, {tex: '\dot\psi'}]
  # phidot and psidot (given below) are written \mathrm{phidot}, \mathrm{psidot}: \dot\phi, \dot\psi would be the
  # velocities phi_dot, psi_dot of the coordinates, not these functions of the momenta.
  - id: phi-dot-bracket-reduced
    kind: identity
    text: "f = f(theta, phi, psi) and not of momenta, so [phi', f] = -(d phi'/dp_i)(df/dq_i); phi' doesn't depend on p_theta"
    given: {phidot: {tex: '\frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}'}}
    lhs: [{tex: '\{\mathrm{phidot}, f\}'}, {tex: '\frac{\partial\,\mathrm{phidot}}{\partial p_\theta}'}]
    rhs: [{tex: '-\left(\frac{\partial \,\mathrm{phidot}}{\partial p_\theta}\frac{\partial f}{\partial \theta} + \frac{\partial \,\mathrm{phidot}}{\partial p_\phi}\frac{\partial f}{\partial \phi} + \frac{\partial \,\mathrm{phidot}}{\partial p_\psi}\frac{\partial f}{\partial \psi}\right)'}, 0]
    survivors: >-
      drop-term @ given.phidot (p_phi/(I1 sin^2 theta), the p_psi cos theta term dropped) and exponent 2 -> 1 @
      given.phidot (sin theta for sin^2 theta): weak by what the text asserts. Both of the text's statements here are
      structural: [phi', f] = -(d phi'/dp_i)(df/dq_i) holds for every function phi' of the angles and momenta once f
      has no momenta, and "phi' doesn't depend on p_theta" holds for every form of phi' built from p_phi, p_psi and
      theta, as both mutants are; neither statement depends on the formula for phi'. That formula is checked against
      the Lagrangian in rates-from-lagrangian and phi-dot-from-goldstein, and the bracket's value in phi-dot-bracket
      and phi-dot-bracket-final-corrected, which carry their own phidot.
  - id: phi-dot-bracket
    kind: poisson-bracket
    text: "[phi', f] = (-1/(I1 sin^2 theta) df/dphi) + (cos theta/(I1 sin^2 theta) df/dpsi)"
    note: "phi' = (p_phi - p_psi cos theta)/(I1 sin^2 theta), as quoted from Goldstein's section on Euler angles."
    given: {phidot: {tex: '\frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}'}}
    f: {tex: '\mathrm{phidot}'}
    g: {tex: 'f'}
    equals: {tex: '-\frac{1}{I_1\sin^2\theta}\frac{\partial f}{\partial \phi} + \frac{\cos\theta}{I_1\sin^2\theta}\frac{\partial f}{\partial \psi}'}
  - id: phi-dot-bracket-final
    kind: poisson-bracket
    text: "[phi', f] = 1/(I1 sin^2 theta) (-df/dpsi + df/dpsi cos theta)"
    note: "Printed this way twice (the line after the derivation and 'Both together, in final form')."
    given: {phidot: {tex: '\frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}'}}
    f: {tex: '\mathrm{phidot}'}
    g: {tex: 'f'}
    equals: {tex: '\frac{1}{I_1\sin^2\theta}\left(-\frac{\partial f}{\partial \psi} + \frac{\partial f}{\partial \psi}\cos\theta\right)'}
    expect: false
    consequence: result
    erratum: "The first term is -df/dphi, not -df/dpsi, as the line before it has: [phi', f] = (-df/dphi + cos(theta) df/dpsi)/(I1 sin^2 theta)."
  - id: phi-dot-bracket-final-corrected
    kind: poisson-bracket
    text: "(corrected) [phi', f] = 1/(I1 sin^2 theta) (-df/dphi + df/dpsi cos theta)"
    corrects: phi-dot-bracket-final
    given: {phidot: {tex: '\frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}'}}
    f: {tex: '\mathrm{phidot}'}
    g: {tex: 'f'}
    equals: {tex: '\frac{1}{I_1\sin^2\theta}\left(-\frac{\partial f}{\partial \phi} + \frac{\partial f}{\partial \psi}\cos\theta\right)'}
  - id: psi-dot-bracket-reduced
    kind: identity
    text: "For the next relation, [psi', f] = -(d psi'/dp_i)(df/dq_i)"
    given: {psidot: {tex: '\frac{p_\psi}{I_3} - \frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}\cos\theta'}}
    lhs: {tex: '\{\mathrm{psidot}, f\}'}
    rhs: {tex: '-\left(\frac{\partial \,\mathrm{psidot}}{\partial p_\theta}\frac{\partial f}{\partial \theta} + \frac{\partial \,\mathrm{psidot}}{\partial p_\phi}\frac{\partial f}{\partial \phi} + \frac{\partial \,\mathrm{psidot}}{\partial p_\psi}\frac{\partial f}{\partial \psi}\right)'}
    survivors: >-
      drop-term @ given.psidot (the p_psi/I3 term dropped) and exponent 2 -> 3 @ given.psidot (sin^3 theta for
      sin^2 theta): weak by what the text asserts. The text's statement, [psi', f] = -(d psi'/dp_i)(df/dq_i), is the
      Poisson bracket with a function f of the angles alone, and holds for every function psi' of the angles and
      momenta, so it cannot see a slip in the formula for psi'. That formula is checked against the Lagrangian in
      rates-from-lagrangian, and the bracket's value in psi-dot-corrected and psi-dot-bracket-final, which carry their
      own psidot.
  - id: psi-dot
    kind: derivation
    text: >-
      [psi', f] = -(1/I3 + cos^2 theta/(I1 sin^2 theta)) df/dpsi + -(-cos theta/(I1 sin^2 theta) df/dpsi)
      = -(I1 sin^2 theta/(I3 I1 sin^2 theta) + I3 cos^2 theta/(I3 I1 sin^2 theta)) df/dpsi + I3 cos theta/(I3 I1 sin^2 theta) df/dphi
      = 1/(I3 I1 sin^2 theta) (I3 cos theta df/dphi - (I3 cos^2 theta + I1 sin^2 theta) df/dpsi)
    note: "psi' = p_psi/I3 - (p_phi - p_psi cos theta) cos theta/(I1 sin^2 theta), as printed."
    given: {psidot: {tex: '\frac{p_\psi}{I_3} - \frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}\cos\theta'}}
    steps:
      - {tex: '\{\mathrm{psidot}, f\}'}
      - {tex: '-\left(\frac{1}{I_3} + \frac{\cos^2\theta}{I_1\sin^2\theta}\right)\frac{\partial f}{\partial \psi} - \left(-\frac{\cos\theta}{I_1\sin^2\theta}\frac{\partial f}{\partial \psi}\right)'}
      - {tex: '-\left(\frac{I_1\sin^2\theta}{I_3 I_1\sin^2\theta} + \frac{I_3\cos^2\theta}{I_3 I_1\sin^2\theta}\right)\frac{\partial f}{\partial \psi} + \frac{I_3\cos\theta}{I_3 I_1\sin^2\theta}\frac{\partial f}{\partial \phi}'}
      - {tex: '\frac{1}{I_3 I_1\sin^2\theta}\left(I_3\cos(\theta)\frac{\partial f}{\partial \phi} - (I_3\cos^2\theta + I_1\sin^2\theta)\frac{\partial f}{\partial \psi}\right)'}
    expect: false
    consequence: step
    erratum: "In the first line the second term has df/dpsi where df/dphi belongs: [psi', f] = -(1/I3 + cos^2/(I1 sin^2)) df/dpsi + cos/(I1 sin^2) df/dphi. The next lines are right."
  - id: psi-dot-corrected
    kind: derivation
    text: "(corrected) the same chain with df/dphi in the second term of the first line"
    corrects: psi-dot
    given: {psidot: {tex: '\frac{p_\psi}{I_3} - \frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}\cos\theta'}}
    steps:
      - {tex: '\{\mathrm{psidot}, f\}'}
      - {tex: '-\left(\frac{1}{I_3} + \frac{\cos^2\theta}{I_1\sin^2\theta}\right)\frac{\partial f}{\partial \psi} - \left(-\frac{\cos\theta}{I_1\sin^2\theta}\frac{\partial f}{\partial \phi}\right)'}
      - {tex: '-\left(\frac{I_1\sin^2\theta}{I_3 I_1\sin^2\theta} + \frac{I_3\cos^2\theta}{I_3 I_1\sin^2\theta}\right)\frac{\partial f}{\partial \psi} + \frac{I_3\cos\theta}{I_3 I_1\sin^2\theta}\frac{\partial f}{\partial \phi}'}
      - {tex: '\frac{1}{I_3 I_1\sin^2\theta}\left(I_3\cos(\theta)\frac{\partial f}{\partial \phi} - (I_3\cos^2\theta + I_1\sin^2\theta)\frac{\partial f}{\partial \psi}\right)'}
  - id: psi-dot-bracket-final
    kind: poisson-bracket
    text: "[psi', f] = 1/(I3 I1 sin^2 theta) (I3 cos theta df/dphi - (I3 cos^2 theta + I1 sin^2 theta) df/dpsi)"
    given: {psidot: {tex: '\frac{p_\psi}{I_3} - \frac{p_\phi - p_\psi\cos\theta}{I_1\sin^2\theta}\cos\theta'}}
    f: {tex: '\mathrm{psidot}'}
    g: {tex: 'f'}
    equals: {tex: '\frac{1}{I_3 I_1\sin^2\theta}\left(I_3\cos(\theta)\frac{\partial f}{\partial \phi} - (I_3\cos^2\theta + I_1\sin^2\theta)\frac{\partial f}{\partial \psi}\right)'}
