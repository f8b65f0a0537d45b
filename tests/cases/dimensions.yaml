# Test cases of the dimension check (README "Dimensions"): each kind, consistent and not. `test.dimensions`
# is "consistent", or a fragment of the inconsistency's detail. Most inconsistent claims here are true
# as mathematics (the calculus would prove them): the dimension check refutes them on its own.
source: {document: tests, chapter: 0, problem: dimensions, page: 1}
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  k: {positive: true, dimension: M/T**2}
  b: {positive: true, dimension: M/T}
  g: {positive: true, dimension: L/T**2}
  l: {positive: true, dimension: L}
  omega: {positive: true, dimension: 1/T}
  x: {real: true, dimension: L}
  theta: {real: true, dimension: 1}
  p: {real: true, dimension: M*L/T}
  X: {real: true, dimension: L}
  P: {real: true, dimension: M*L/T}
  V: {function: [x], dimension: M*L**2/T**2}
coordinates: [x]
canonical: {q: [x], p: [p]}
new_canonical: {q: [X], p: [P]}
claims:
  - id: identity-consistent
    kind: identity
    text: the energy of an oscillator at rest, by an integral
    lhs: "integrate(k*x, (x, 0, l))"
    rhs: "k*l**2/2"
    test: {verdict: proved, dimensions: "lhs = rhs: M L^2/T^2"}
  - id: identity-sum-of-energy-and-action
    kind: identity
    text: an energy plus an action (true as algebra)
    lhs: "m*l**2*omega**2 + m*l**2*omega"
    rhs: "m*l**2*omega*(omega + 1)"
    test: {verdict: refuted, dimensions: "l**2*m*omega has M L^2/T"}
  - id: identity-sine-of-a-length
    kind: identity
    text: sin^2 x + cos^2 x = 1, x a length (true as algebra)
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: 1
    test: {verdict: refuted, dimensions: "must be a pure number: x has L"}
  - id: identity-exponent
    kind: identity
    text: a length in an exponent
    lhs: "omega**x"
    rhs: "omega**x"
    test: {verdict: refuted, dimensions: "the exponent of omega**x has dimension L"}
  - id: identity-derivative
    kind: identity
    text: dV/dx is a force
    lhs: "diff(V(x), x)"
    rhs: "m*g"
    expect: false
    consequence: step
    erratum: "not true either: a test of a derivative's dimension"
    test: {verdict: refuted, dimensions: consistent}
  - id: identity-derivative-wrong
    kind: identity
    text: dV/dx is an energy (an erratum of dimensions)
    lhs: "diff(V(x), x)"
    rhs: "V(x)"
    expect: false
    consequence: step
    erratum: "dV/dx is a force, not an energy"
    test: {verdict: refuted, dimensions: "M L/T^2"}
  - id: given-declared
    kind: identity
    text: l = g/omega^2 as a given
    given: {l: "g/omega**2"}
    lhs: "m*l*omega**2"
    rhs: "m*g"
    test: {verdict: proved, dimensions: consistent}
  - id: given-of-another-dimension
    kind: identity
    text: l = g/omega, a speed for a length
    given: {l: "g/omega"}
    lhs: "l*omega"
    rhs: "g"
    test: {verdict: refuted, dimensions: "given l: its value g/omega has L/T, and l is declared L"}
  - id: where-consistent
    kind: identity
    text: "|x| = x for x > l"
    where: ["x > l"]
    lhs: "Abs(x)"
    rhs: "x"
    test: {verdict: proved, dimensions: consistent}
  - id: where-of-two-dimensions
    kind: identity
    text: a condition comparing a length and a mass
    where: ["x > m"]
    lhs: "Abs(x)"
    rhs: "x"
    test: {verdict: refuted, dimensions: "where[1]"}
  - id: derivation-consistent
    kind: derivation
    text: (x + l)^2 expanded
    steps: ["(x + l)**2", "x**2 + 2*x*l + l**2"]
    test: {verdict: proved, dimensions: "step 1 = step 2: L^2"}
  - id: derivation-length-plus-one
    kind: derivation
    text: (x + 1)^2 expanded, x a length (true as algebra)
    steps: ["(x + 1)**2", "x**2 + 2*x + 1"]
    test: {verdict: refuted, dimensions: "1 has 1"}
  - id: value-consistent
    kind: value
    text: m g l with numbers in the text's units
    given: {m: 2, g: 9.8, l: 3}
    expr: "m*g*l"
    value: 58.8
    test: {verdict: proved, dimensions: "expr: M L^2/T^2"}
  - id: value-force-plus-length
    kind: value
    text: m g + l with numbers (true as arithmetic)
    given: {m: 2, g: 9.8, l: 3}
    expr: "m*g + l"
    value: 22.6
    test: {verdict: refuted, dimensions: "g*m has M L/T^2, l has L"}
  - id: poisson-bracket-consistent
    kind: poisson-bracket
    text: "[x, p^2/2m] = p/m"
    f: x
    g: "p**2/(2*m)"
    equals: "p/m"
    test: {verdict: proved, dimensions: "[f, g] = equals: L/T"}
  - id: poisson-bracket-of-another-dimension
    kind: poisson-bracket
    text: "[x, m g x] = 0 claimed as an energy: [f, g] has [f][g]/[q p]"
    f: "x"
    g: "p*x"
    equals: "x*k*l"
    expect: false
    consequence: step
    erratum: "[x, p x] = x, a length"
    test: {verdict: refuted, dimensions: "[f, g] = equals: L is expected, k*l*x has M L^2/T^2"}
  - id: poisson-bracket-inconsistent-function
    kind: poisson-bracket
    text: "[x, p + x] = 1 (true as algebra)"
    f: x
    g: "p + x"
    equals: 1
    test: {verdict: refuted, dimensions: "g: the terms of a sum"}
  - id: jacobi-consistent
    kind: jacobi-identity
    text: Jacobi identity of x, p, x p
    functions: ["x", "p", "x*p"]
    test: {verdict: proved, dimensions: consistent}
  - id: jacobi-inconsistent
    kind: jacobi-identity
    text: Jacobi identity with x p + x (true as algebra)
    functions: ["x", "p", "x*p + x"]
    test: {verdict: refuted, dimensions: "functions[3]: the terms of a sum"}
  - id: symplectic-consistent
    kind: symplectic
    text: X = p/(m omega), P = -m omega x is canonical
    transform: {X: "p/(m*omega)", P: "-m*omega*x"}
    test: {verdict: proved, dimensions: consistent}
  - id: symplectic-wrong-new-dimension
    kind: symplectic
    text: X = p/m, P = -m x (symplectic as algebra, but X is a speed)
    transform: {X: "p/m", P: "-m*x"}
    test: {verdict: refuted, dimensions: "transform.X (as declared): p/m has L/T"}
  - id: generating-function-consistent
    kind: generating-function
    text: F1 = m omega x X generates X = p/(m omega), P = -m omega x
    type: F1
    F: "m*omega*x*X"
    transform: {X: "p/(m*omega)", P: "-m*omega*x"}
    test: {verdict: proved, dimensions: consistent}
  - id: generating-function-not-an-action
    kind: generating-function
    text: F1 = x X generates X = p, P = -x (true as algebra)
    type: F1
    F: "x*X"
    transform: {X: "p", P: "-x"}
    test: {verdict: refuted, dimensions: "transform.X (as declared)"}
  - id: tensor-consistent
    kind: tensor-identity
    text: l delta_ii = 3 l
    indices: [i]
    lhs: "l*delta(i, i)"
    rhs: "3*l"
    test: {verdict: proved, dimensions: "lhs = rhs: L"}
  - id: tensor-exponential-of-a-length
    kind: tensor-identity
    text: e^l delta_ij, l a length
    indices: [i, j]
    lhs: "exp(l)*delta(i, j)"
    rhs: "delta(i, j)*exp(l)"
    test: {verdict: refuted, dimensions: "argument of exp must be a pure number: l has L"}
  - id: equations-of-motion-consistent
    kind: equations-of-motion
    text: a damped oscillator in a potential
    lagrangian: "m*x_dot**2/2 - k*x**2/2 - V"
    dissipation: "b*x_dot**2/2"
    equations: ["m*x_ddot + b*x_dot + k*x + diff(V, x) = 0"]
    test: {verdict: proved, dimensions: "lagrangian (an energy): M L^2/T^2; dissipation (an energy per time): M L^2/T^3"}
  - id: equations-of-motion-lagrangian-not-an-energy
    kind: equations-of-motion
    text: "L = m x'^2/2 - m g x^2 (true as algebra)"
    lagrangian: "m*x_dot**2/2 - m*g*x**2"
    equations: ["x_ddot + 2*g*x = 0"]
    test: {verdict: refuted, dimensions: "lagrangian: the terms of a sum"}
  - id: equations-of-motion-force
    kind: equations-of-motion
    text: "a generalized force k x': not a force"
    lagrangian: "m*x_dot**2/2"
    forces: {x: "-k*x_dot"}
    equations: ["m*x_ddot + k*x = 0"]
    test: {verdict: refuted, dimensions: "forces.x (an energy per x)"}
  - id: equations-of-motion-multiplier
    kind: equations-of-motion
    text: "a mass held at x = l: the multiplier is a force"
    lagrangian: "m*x_dot**2/2 - V"
    constraints: ["x - l"]
    multipliers: [lam]
    equations: ["m*x_ddot + diff(V, x) - lam = 0"]
    test: {verdict: proved, dimensions: consistent}
  - id: hamiltonian-consistent
    kind: hamiltonian
    text: H of an oscillator
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    hamiltonian: "p**2/(2*m) + k*x**2/2"
    test: {verdict: proved, dimensions: "hamiltonian (an energy): M L^2/T^2"}
  - id: hamiltonian-not-an-energy
    kind: hamiltonian
    text: "L = m x'^2/2 - k x, H = p^2/2m + k x (true as algebra)"
    lagrangian: "m*x_dot**2/2 - k*x"
    hamiltonian: "p**2/(2*m) + k*x"
    test: {verdict: refuted, dimensions: "-k*x has M L/T^2"}
  - id: constant-of-motion-consistent
    kind: constant-of-motion
    text: the energy of an oscillator is conserved
    quantity: "p**2/(2*m) + k*x**2/2"
    hamiltonian: "p**2/(2*m) + k*x**2/2"
    test: {verdict: proved, dimensions: consistent}
  - id: constant-of-motion-not-an-energy
    kind: constant-of-motion
    text: "H = p^2/2m + k x is conserved (true as algebra)"
    quantity: "p**2/(2*m) + k*x"
    hamiltonian: "p**2/(2*m) + k*x"
    test: {verdict: refuted, dimensions: "the terms of a sum"}
  - id: holonomic-consistent
    kind: holonomic
    text: dx + l dtheta = 0 is integrable
    pfaffian: {x: 1, theta: l}
    test: {verdict: proved, dimensions: "the terms of form 1: L"}
  - id: holonomic-length-plus-angle
    kind: holonomic
    text: dx + dtheta = 0 is integrable (true as algebra)
    pfaffian: {x: 1, theta: 1}
    test: {verdict: refuted, dimensions: "the terms of form 1: x has L, theta has 1"}
  - id: matrix-of-mixed-entries
    kind: identity
    text: a vector (x, p) whose entries have their own dimensions
    lhs: ["x", "p"]
    rhs: ["x", "p"]
    test: {verdict: proved, dimensions: "lhs = rhs: entry by entry"}
  - id: matrix-entries-of-two-dimensions
    kind: identity
    text: a vector whose entries differ from the other side's
    lhs: ["x", "p"]
    rhs: ["p", "x"]
    expect: false
    consequence: step
    erratum: a test of entry-by-entry dimensions
    test: {verdict: refuted, dimensions: "lhs = rhs, entry 1: x has L, p has M L/T"}
  - id: equations-of-motion-equation-of-two-dimensions
    kind: equations-of-motion
    text: "m x'' = -k, a force equal to a spring constant (printed so)"
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: ["m*x_ddot = -k"]
    expect: false
    consequence: step
    erratum: "m x'' = -k x"
    test: {verdict: refuted, dimensions: "equations[1]: the two sides: m*x_ddot has M L/T^2, -k has M/T^2"}
  - id: nested-integral
    kind: identity
    text: the area of a right triangle of legs l, by a double integral (the inner bounds use y)
    lhs: "integrate(integrate(1, (x, 0, l - y)), (y, 0, l))"
    rhs: "l**2/2"
    test: {verdict: proved, dimensions: "lhs = rhs: L^2"}
  - id: approximation-consistent
    kind: approximation
    text: V(x) ~ V(l) + (x - l) V'(l) about x = l, through order 1
    lhs: "V(x)"
    rhs: "V(l) + (x - l)*subs(diff(V(u), u), u, l)"
    small: x
    at: l
    order: 1
    test: {verdict: proved, dimensions: "lhs ~ rhs: M L^2/T^2; x -> at: L"}
  - id: approximation-length-and-number
    kind: approximation
    text: l (1 - cos theta) ~ theta^2/2 through order 1 (true as algebra, the coefficients of orders 0 and 1 vanish)
    lhs: "l*(1 - cos(theta))"
    rhs: "theta**2/2"
    small: theta
    order: 1
    test: {verdict: refuted, dimensions: "lhs ~ rhs: l*(1 - cos(theta)) has L, theta**2/2 has 1"}
