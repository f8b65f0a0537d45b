source: {document: goldstein-solutions, chapter: 9, problem: "9.31", page: 134}
title: A complex constant of the motion of the harmonic oscillator
symbols:
  q: real
  p: real
  m: positive
  k: positive
coordinates: [q]
canonical: {q: [q], p: [p]}
claims:
  - id: constant
    kind: constant-of-motion
    text: "u(q, p, t) = ln(p + i m omega q) - i omega t, omega = sqrt(k/m), is a constant of the motion"
    given: {omega: {tex: '\sqrt{k/m}'}}
    quantity: {tex: '\ln(p + i m\omega q) - i\omega t'}
    hamiltonian: {tex: '\frac{p^2}{2m} + \frac{k q^2}{2}'}
    survivors: >-
      sign @ given.omega (omega = -sqrt(k/m)): equivalent. The check uses omega only through omega^2 = k/m: with the
      other root, u = ln(p - i m sqrt(k/m) q) + i sqrt(k/m) t is the complex conjugate of the text's u (q, p real), and
      [u, H] = i omega (p + i m omega q)/(p + i m omega q) = i omega still cancels -i omega, so it is a constant of the
      motion too. Which root is named omega is a convention the statement does not depend on.
  - id: hamiltonian
    kind: hamiltonian
    text: "The Hamiltonian is H(q, p) = p^2/2m + k q^2/2"
    note: "Checked as the Legendre transform of the oscillator Lagrangian m q'^2/2 - k q^2/2, which the text presumes."
    lagrangian: {tex: '\frac{1}{2} m\dot q^2 - \frac{1}{2} k q^2'}
    hamiltonian: {tex: '\frac{p^2}{2m} + \frac{k q^2}{2}'}
  - id: du-dt
    kind: derivation
    text: >-
      du/dt = du/dq dH/dp - du/dp dH/dq + du/dt = i m omega/(p + i m omega q) (p/m) - kq/(p + i m omega q) - i omega
      = (i omega p - k q)/(p + i m omega q) - i omega = (i omega p - m omega^2 q)/(p + i m omega q) - i omega
      = i omega (p + i omega m q)/(p + i m omega q) - i omega = i omega - i omega
    given: {omega: {tex: '\sqrt{k/m}'}, u: {tex: '\ln(p + i m\omega q) - i\omega t'}, H: {tex: '\frac{p^2}{2m} + \frac{k q^2}{2}'}}
    steps:
      - {tex: '\{u, H\} + \frac{\partial u}{\partial t}'}
      - {tex: '\frac{\partial u}{\partial q} \frac{\partial H}{\partial p} - \frac{\partial u}{\partial p} \frac{\partial H}{\partial q} + \frac{\partial u}{\partial t}'}
      - {tex: '\frac{i m\omega}{p + i m\omega q} \frac{p}{m} - \frac{k q}{p + i m\omega q} - i\omega'}
      - {tex: '\frac{i\omega p - k q}{p + i m\omega q} - i\omega'}
      - {tex: '\frac{i\omega p - m\omega^2 q}{p + i m\omega q} - i\omega'}
      - {tex: '\frac{i\omega (p + i\omega m q)}{p + i m\omega q} - i\omega'}
      - {tex: 'i\omega - i\omega'}
      - 0
  - id: bracket-u-h
    kind: poisson-bracket
    text: "[u, H] = i omega (p + i omega m q)/(p + i m omega q) = i omega, which the explicit du/dt = -i omega cancels"
    given: {omega: {tex: '\sqrt{k/m}'}}
    f: {tex: '\ln(p + i m\omega q) - i\omega t'}
    g: {tex: '\frac{p^2}{2m} + \frac{k q^2}{2}'}
    equals: {tex: 'i\omega'}
  - id: explicit-time-derivative
    kind: identity
    text: "du/dt (explicit) = -i omega"
    given: {omega: {tex: '\sqrt{k/m}'}}
    lhs: {tex: '\frac{\partial}{\partial t} \left(\ln(p + i m\omega q) - i\omega t\right)'}
    rhs: {tex: '-i\omega'}
unchecked:
  - text: "What is the physical significance of this constant of motion? Its physical significance relates to phase."
    reason: qualitative remark
