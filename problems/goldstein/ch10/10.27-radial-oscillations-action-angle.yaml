source: {document: goldstein-solutions, chapter: 10, problem: "10.27", page: 145}
title: Small radial oscillations about circular motion in action-angle variables
dimensions: true
symbols:
  r: {positive: true, range: [0.5, 3], dimension: L}
  th: {real: true, dimension: 1}
  p_r: {real: true, dimension: "M*L/T"}
  p_th: {real: true, dimension: "M*L**2/T"}
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: "M/T**2"}
  eps: {positive: true, dimension: "M*L**2/T**2"}
  E: {real: true, dimension: "M*L**2/T**2"}
  U0: {real: true, dimension: "M*L**2/T**2"}
  lam: {real: true, dimension: L}
  r0: {positive: true, dimension: L}
  J: {positive: true, dimension: "M*L**2/T"}
  w: {real: true, dimension: 1}
  V: {function: [r], dimension: "M*L**2/T**2"}
coordinates: [r, th]
canonical: {q: [r, th], p: [p_r, p_th]}
claims:
  - id: hamiltonian
    kind: hamiltonian
    text: "H = (1/2m)(p_r^2 + l^2/r^2) + V(r)"
    note: "Checked as the Legendre transform of L = m(r'^2 + r^2 theta'^2)/2 - V(r); l is the angular momentum p_theta."
    lagrangian: "m*(r_dot**2 + r**2*th_dot**2)/2 - V"
    hamiltonian: "(p_r**2 + p_th**2/r**2)/(2*m) + V"
  - id: effective-potential-first-derivative
    kind: identity
    text: "U(r) = l^2/(2 m r^2) + V(r); at its minimum U'(r0) = -l^2/(m r0^3) + V'(r0) = 0"
    note: "The derivative checked at a general r (the text evaluates it at r0, which the condition = 0 defines); l = p_theta."
    given: {U: "p_th**2/(2*m*r**2) + V"}
    lhs: "diff(U, r)"
    rhs: "-p_th**2/(m*r**3) + diff(V, r)"
  - id: effective-potential-second-derivative
    kind: identity
    text: "U'' = 3 l^2/(m r0^4) + V''(r0) = k"
    note: "At a general r; k is the name given to U''(r0)."
    given: {U: "p_th**2/(2*m*r**2) + V"}
    lhs: "diff(U, r, 2)"
    rhs: "3*p_th**2/(m*r**4) + diff(V, r, 2)"
  - id: taylor-effective-potential
    kind: approximation
    text: "U(r) = U(r0) + (r - r0) U'(r0) + (1/2)(r - r0)^2 U''(r0) + ..."
    note: >-
      U is the effective potential l^2/(2 m r^2) + V(r) defined below (l = p_theta, V generic); the truncated series
      is checked as an approximation: U(r) minus the three printed terms is O((r - r0)^3), about any r0.
    given: {U: "p_th**2/(2*m*r**2) + V"}
    lhs: U
    rhs: "subs(U, r, r0) + (r - r0)*subs(diff(U, r), r, r0) + (r - r0)**2/2*subs(diff(U, r, 2), r, r0)"
    small: r
    at: r0
    order: 2
  - id: hamiltonian-near-the-minimum
    kind: approximation
    text: "H = p_r^2/2m + U(r0 + lambda); this is H = p_r^2/2m + U(r0) + (1/2)(r - r0)^2 U''(r0)"
    note: >-
      r0 is the minimum of U, U'(r0) = -l^2/(m r0^3) + V'(r0) = 0, so l^2 = p_theta^2 = m r0^3 V'(r0) (given), and the
      first-order term of taylor-effective-potential drops out: H minus the printed terms is O((r - r0)^3), i.e.
      O(lambda^3) with lambda = r - r0. The next printed line, with lambda^2 U''(r0)/2, is the same expression.
    given:
      p_th: "sqrt(m*r0**3*subs(diff(V, r), r, r0))"
      U: "p_th**2/(2*m*r**2) + V"
    lhs: "p_r**2/(2*m) + U"
    rhs: "p_r**2/(2*m) + subs(U, r, r0) + (r - r0)**2/2*subs(diff(U, r, 2), r, r0)"
    small: r
    at: r0
    order: 2
  - id: small-energy
    text: "H = p_r^2/2m + U(r0) + lambda^2 U''(r0)/2 = E; with eps = E - U(r0), eps = p_r^2/2m + lambda^2 k/2"
    note: >-
      Checked from the exact energy rather than from the printed expansion: eps = E - U(r0) with E = H = p_r^2/2m + U(r)
      at lambda = r - r0, and k = U''(r0), r0 the minimum of U (p_theta as in hamiltonian-near-the-minimum);
      eps minus the printed p_r^2/2m + lambda^2 k/2 is O(lambda^3).
    kind: approximation
    given:
      p_th: "sqrt(m*r0**3*subs(diff(V, r), r, r0))"
      U: "p_th**2/(2*m*r**2) + V"
      kk: "subs(diff(U, r, 2), r, r0)"
    lhs: "p_r**2/(2*m) + U - subs(U, r, r0)"
    rhs: "p_r**2/(2*m) + (r - r0)**2*kk/2"
    small: r
    at: r0
    order: 2
  - id: action
    kind: identity
    text: "We have for the action variable J = 2 pi eps sqrt(m/k)"
    note: "J = oint p_r dlambda over the ellipse p_r = +-sqrt(2m(eps - k lambda^2/2)), between the turning points +-sqrt(2 eps/k)."
    lhs: "2*integrate(sqrt(2*m*(eps - k*x**2/2)), (x, -sqrt(2*eps/k), sqrt(2*eps/k)))"
    rhs: "2*pi*eps*sqrt(m/k)"
  - id: energy-in-action-printed
    kind: identity
    text: "This energy is the effect on the frequency, so following section 10.6, eps = J omega"
    note: >-
      OCR 'ε =Jω', read as printed: eps = J omega, omega = sqrt(k/m) (the frequency of the oscillation, as in the motion
      below). The OCR keeps the denominators of this page on lines of their own ('J = 2πε√m' then 'k', 'τ =∂J' then
      '∂ε= 2π'); after 'ε =Jω' comes the next sentence, so no 2 pi was printed under it. Checked with the J of the
      next line, J = 2 pi eps sqrt(m/k).
    given: {omega: "sqrt(k/m)", J: "2*pi*eps*sqrt(m/k)"}
    lhs: "J*omega"
    rhs: eps
    expect: false
    consequence: step
    erratum: >-
      A factor 2 pi: for the oscillator of section 10.6, eps = J nu = J omega/(2 pi), with omega = sqrt(k/m) the angular
      frequency; eps = J omega contradicts the next line, J = 2 pi eps sqrt(m/k), by which J omega = 2 pi eps. The
      lines after it (the action, the period 2 pi sqrt(m/k) and the motion with sqrt(J/(pi m omega))) follow from
      eps = J omega/(2 pi).
  - id: energy-in-action
    kind: identity
    text: "(corrected) following section 10.6, eps = J omega/(2 pi), omega = sqrt(k/m)"
    corrects: energy-in-action-printed
    note: "Goldstein's section 10.6 for the oscillator, E = J nu with nu = omega/(2 pi); the J of the next line."
    given: {omega: "sqrt(k/m)", J: "2*pi*eps*sqrt(m/k)"}
    lhs: "J*omega/(2*pi)"
    rhs: eps
  - id: period
    kind: identity
    text: "a period tau = dJ/deps = 2 pi sqrt(m/k)"
    lhs: "diff(2*pi*eps*sqrt(m/k), eps)"
    rhs: "2*pi*sqrt(m/k)"
  - id: motion-energy
    kind: identity
    text: "with motion given by r = r0 + sqrt(J/(pi m omega)) sin 2 pi w, p_r = sqrt(m J omega/pi) cos 2 pi w"
    note: >-
      OCR writes the angle variable as omega ('sin 2πω'); read as w, Goldstein's angle variable conjugate to J, and the
      first omega as sqrt(k/m). Checked: on this motion eps = p_r^2/2m + k lambda^2/2 equals J omega/(2 pi) for every w.
    given:
      omega: "sqrt(k/m)"
      lamw: "sqrt(J/(pi*m*omega))*sin(2*pi*w)"
      prw: "sqrt(m*J*omega/pi)*cos(2*pi*w)"
    lhs: "prw**2/(2*m) + k*lamw**2/2"
    rhs: "J*omega/(2*pi)"
  - id: motion-canonical
    kind: identity
    text: "(w, J) -> (lambda = r - r0, p_r) as printed is a canonical transformation: J and w are conjugate"
    note: >-
      The problem asks for the motion in terms of J and its conjugate angle; for one degree of freedom the map is
      canonical when its Jacobian determinant d(lambda, p_r)/d(w, J) is 1. (The top-level canonical variables are those
      of the Hamiltonian claim, so this is an identity on the determinant rather than a symplectic claim.)
    given:
      omega: "sqrt(k/m)"
      lamw: "sqrt(J/(pi*m*omega))*sin(2*pi*w)"
      prw: "sqrt(m*J*omega/pi)*cos(2*pi*w)"
    lhs: "diff(lamw, w)*diff(prw, J) - diff(lamw, J)*diff(prw, w)"
    rhs: 1
unchecked:
  - text: "k > 0 because we are at a minimum that is concave up"
    reason: "a qualitative condition on the potential"
