source: {document: tests, chapter: 0, problem: hamiltonian, page: 1}
symbols: {m: positive, k: positive, r: {positive: true, range: [0.5, 3]}, p_r: real, p_phi: real, e: real, A: real}
coordinates: [r, phi]
canonical: {q: [r, phi], p: [p_r, p_phi]}
claims:
  - id: central-force
    kind: hamiltonian
    text: H = p_r^2/2m + p_phi^2/(2 m r^2) - k/r
    lagrangian: "m*(r_dot**2 + r**2*phi_dot**2)/2 + k/r"
    hamiltonian: "p_r**2/(2*m) + p_phi**2/(2*m*r**2) - k/r"
    test: {verdict: proved}
  - id: central-force-wrong
    kind: hamiltonian
    text: H = p_r^2/2m + p_phi^2/(2 m r) - k/r (false)
    lagrangian: "m*(r_dot**2 + r**2*phi_dot**2)/2 + k/r"
    hamiltonian: "p_r**2/(2*m) + p_phi**2/(2*m*r) - k/r"
    test: {verdict: refuted}
  - id: vector-potential
    kind: hamiltonian
    text: L with a velocity term e A r^2 phi' gives H with (p_phi - e A r^2)^2
    lagrangian: "m*(r_dot**2 + r**2*phi_dot**2)/2 + e*A*r**2*phi_dot"
    hamiltonian: "p_r**2/(2*m) + (p_phi - e*A*r**2)**2/(2*m*r**2)"
    test: {verdict: proved}
  - id: degenerate-lagrangian-wrong
    kind: hamiltonian
    text: "a Lagrangian in phi without phi' (p_phi = 0) and an H without a p_phi^2 term agree on sum p q' - L; q' = dH/dp refutes it"
    lagrangian: "m*r_dot**2/2 + k*cos(phi)/r"
    hamiltonian: "p_r**2/(2*m) - k*cos(phi)/r"
    test: {verdict: refuted}
  - id: other-system-in-the-file
    kind: hamiltonian
    text: "a Lagrangian in r alone, in a file whose coordinates are r and phi: phi is another system's, not checked"
    lagrangian: "m*r_dot**2/2 + k/r"
    hamiltonian: "p_r**2/(2*m) - k/r"
    test: {verdict: proved}
