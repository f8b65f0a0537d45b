# LaTeX input (issue 14 item 1): claims of every kind that takes expressions, each a LaTeX twin of a
# SymPy-syntax claim of the same file, reaching the same verdict.
source: {document: tests, chapter: 0, problem: latex, page: 1}
symbols:
  a: real
  b: real
  m: positive
  k: positive
  g: positive
  l: positive
  h: positive
  p_x: real
  p_theta: real
  Q1: real
  Q2: real
  P1: real
  P2: real
  f: {function: [a]}
coordinates: [x, theta]
canonical: {q: [x, theta], p: [p_x, p_theta]}
new_canonical: {q: [Q1, Q2], p: [P1, P2]}
claims:
  - id: pythagoras
    kind: identity
    text: sin^2 + cos^2 = 1
    lhs: "sin(a)**2 + cos(a)**2"
    rhs: 1
    test: {verdict: proved}
  - id: pythagoras-tex
    kind: identity
    text: sin^2 + cos^2 = 1, in LaTeX
    lhs: {tex: '\sin^2 a + \cos^2 a'}
    rhs: {tex: '1'}
    test: {verdict: proved}
  - id: binomial-wrong-tex
    kind: identity
    text: (a+b)^2 = a^2 + b^2 (false), in LaTeX
    lhs: {tex: '\left(a + b\right)^2'}
    rhs: {tex: 'a^2 + b^2'}
    test: {verdict: refuted, counterexample: [a, b]}
  - id: product-rule-tex
    kind: identity
    text: (a f)' = f + a f', in LaTeX
    lhs: {tex: '\frac{d}{da}\left(a f(a)\right)'}
    rhs: {tex: 'f(a) + a \frac{d f}{d a}'}
    test: {verdict: proved}
  - id: matrix-tex
    kind: identity
    text: a rotation matrix times its transpose, entry by entry, in LaTeX and YAML lists
    lhs: {tex: '\begin{pmatrix} \cos^2 a + \sin^2 a & 0 \\ 0 & \cos^2 a + \sin^2 a \end{pmatrix}'}
    rhs: [[{tex: '1'}, 0], [0, {tex: '1'}]]
    test: {verdict: proved}
  - id: chain
    kind: derivation
    text: cos(2a) = cos^2 a - sin^2 a = 1 - sin^2 a (the second step is wrong)
    steps: ["cos(2*a)", "cos(a)**2 - sin(a)**2", "1 - sin(a)**2"]
    test: {verdict: refuted, failing_step: 1, counterexample: [a]}
  - id: chain-tex
    kind: derivation
    text: the same chain in LaTeX
    steps: [{tex: '\cos 2a'}, {tex: '\cos^2 a - \sin^2 a'}, {tex: '1 - \sin^2 a'}]
    test: {verdict: refuted, failing_step: 1, counterexample: [a]}
  - id: integral-chain-tex
    kind: derivation
    text: the integral of a^2 from 0 to b is b^3/3, mixing LaTeX and SymPy syntax
    steps: [{tex: '\int_0^b u^2 \, du'}, "b**3/3"]
    test: {verdict: proved}
  - id: fall-time-tex
    kind: value
    text: a stone falls 20 m in 2.02 s (g = 9.8), with LaTeX givens
    given: {g: {tex: '9.8'}, h: {tex: '20'}}
    expr: {tex: '\sqrt{\frac{2h}{g}}'}
    value: 2.02
    tolerance: 0.005
    test: {verdict: proved}
  - id: oscillator-pendulum
    kind: equations-of-motion
    text: m x'' + k x = 0 and theta'' = -(g/l) sin theta
    lagrangian: "m*x_dot**2/2 - k*x**2/2 + m*l**2*theta_dot**2/2 + m*g*l*cos(theta)"
    equations: ["m*x_ddot + k*x = 0", "theta_ddot = -g/l*sin(theta)"]
    test: {verdict: proved}
  - id: oscillator-pendulum-tex
    kind: equations-of-motion
    text: the same in LaTeX
    lagrangian: {tex: '\frac{1}{2} m \dot{x}^2 - \frac{1}{2} k x^2 + \frac{1}{2} m l^2 \dot\theta^2 + m g l \cos\theta'}
    equations: [{tex: 'm \ddot{x} + k x = 0'}, {tex: '\ddot{\theta} = -\frac{g}{l} \sin\theta'}]
    test: {verdict: proved}
  - id: oscillator-wrong-sign-tex
    kind: equations-of-motion
    text: m x'' - k x = 0 (false), in LaTeX, as a mapping
    lagrangian: {tex: '\frac{1}{2} m \dot{x}^2 - \frac{1}{2} k x^2'}
    equations: {x: {tex: 'm \ddot x - k x = 0'}}
    test: {verdict: refuted}
  - id: euler-lagrange-tex
    kind: identity
    text: d/dt dL/dx' - dL/dx = m x'' + k x, written with LaTeX's derivatives
    given: {L: {tex: '\frac{1}{2} m \dot{x}^2 - \frac{1}{2} k x^2'}}
    lhs: {tex: '\frac{d}{dt}\left(\frac{\partial L}{\partial \dot x}\right) - \frac{\partial L}{\partial x}'}
    rhs: {tex: 'm \ddot x + k x'}
    test: {verdict: proved}
  - id: hamiltonian
    kind: hamiltonian
    text: H = p_x^2/2m + k x^2/2 + p_theta^2/(2 m l^2) - m g l cos theta
    lagrangian: "m*x_dot**2/2 - k*x**2/2 + m*l**2*theta_dot**2/2 + m*g*l*cos(theta)"
    hamiltonian: "p_x**2/(2*m) + k*x**2/2 + p_theta**2/(2*m*l**2) - m*g*l*cos(theta)"
    test: {verdict: proved}
  - id: hamiltonian-tex
    kind: hamiltonian
    text: the same in LaTeX
    lagrangian: {tex: '\frac{1}{2} m \dot{x}^2 - \frac{1}{2} k x^2 + \frac{1}{2} m l^2 \dot\theta^2 + m g l \cos\theta'}
    hamiltonian: {tex: '\frac{p_x^2}{2m} + \frac{k x^2}{2} + \frac{p_\theta^2}{2 m l^2} - m g l \cos\theta'}
    test: {verdict: proved}
  - id: hamiltonian-wrong-tex
    kind: hamiltonian
    text: H with p_theta^2/(2 m l) (false), in LaTeX
    lagrangian: {tex: '\frac{1}{2} m \dot{x}^2 - \frac{1}{2} k x^2 + \frac{1}{2} m l^2 \dot\theta^2 + m g l \cos\theta'}
    hamiltonian: {tex: '\frac{p_x^2}{2m} + \frac{k x^2}{2} + \frac{p_\theta^2}{2 m l} - m g l \cos\theta'}
    test: {verdict: refuted}
  - id: bracket
    kind: poisson-bracket
    text: "[x p_theta, theta] = -x"
    f: "x*p_theta"
    g: theta
    equals: "-x"
    test: {verdict: proved}
  - id: bracket-tex
    kind: poisson-bracket
    text: "the same in LaTeX, and the bracket of \\{x, p_x\\} written as such"
    f: {tex: 'x p_\theta'}
    g: {tex: '\theta'}
    equals: {tex: '-x \{x, p_x\}'}
    test: {verdict: proved}
  - id: bracket-wrong-tex
    kind: poisson-bracket
    text: "[x p_theta, theta] = x (false), in LaTeX"
    f: {tex: 'x p_\theta'}
    g: {tex: '\theta'}
    equals: {tex: 'x'}
    test: {verdict: refuted}
  - id: energy-tex
    kind: constant-of-motion
    text: the oscillator's energy is conserved, in LaTeX
    hamiltonian: {tex: '\frac{p_x^2}{2m} + \frac{1}{2} k x^2'}
    quantity: {tex: '\frac{p_x^2}{2m} + \frac{1}{2} k x^2'}
    test: {verdict: proved}
  - id: momentum-not-tex
    kind: constant-of-motion
    text: the oscillator's momentum is conserved (false), in LaTeX
    hamiltonian: {tex: '\frac{p_x^2}{2m} + \frac{1}{2} k x^2'}
    quantity: {tex: 'p_x'}
    test: {verdict: refuted}
  - id: scaling-tex
    kind: symplectic
    text: Q1 = 2x, P1 = p_x/2 is canonical, in LaTeX
    transform: {Q1: {tex: '2x'}, Q2: {tex: '\theta'}, P1: {tex: '\frac{p_x}{2}'}, P2: {tex: 'p_\theta'}}
    test: {verdict: proved}
  - id: scaling-wrong-tex
    kind: symplectic
    text: Q1 = 2x, P1 = p_x is canonical (false), in LaTeX
    transform: {Q1: {tex: '2x'}, Q2: {tex: '\theta'}, P1: {tex: 'p_x'}, P2: {tex: 'p_\theta'}}
    test: {verdict: refuted}
  - id: exchange-f1-tex
    kind: generating-function
    text: F1 = x Q1 + theta Q2 generates Q = p, P = -q, in LaTeX
    type: F1
    F: {tex: 'x Q_1 + \theta Q_2'}
    transform: {Q1: {tex: 'p_x'}, Q2: {tex: 'p_\theta'}, P1: {tex: '-x'}, P2: {tex: '-\theta'}}
    test: {verdict: proved}
  - id: pfaffian-latex
    kind: holonomic
    text: "x dx + a da = 0 is integrable, its coefficients in LaTeX"
    pfaffian: {x: {tex: 'x'}, a: {tex: 'a'}}
    test: {verdict: proved}
  - id: pfaffian-latex-contact
    kind: holonomic
    text: "d theta - x da = 0 is not integrable, its coefficients in LaTeX"
    pfaffian: {theta: {tex: '1'}, a: {tex: '-x'}, x: 0}
    expect: false
    consequence: step
    erratum: (test) the contact form is the standard nonintegrable one
    test: {verdict: refuted}
  - id: eps-delta-latex
    kind: tensor-identity
    text: "eps_ijn eps_irs = delta_jr delta_ns - delta_js delta_nr, in LaTeX"
    indices: [i, j, n, r, s]
    lhs: {tex: '\varepsilon_{ijn} \varepsilon_{irs}'}
    rhs: {tex: '\delta_{jr} \delta_{ns} - \delta_{js} \delta_{nr}'}
    test: {verdict: proved}
  - id: eps-delta-latex-wrong-sign
    kind: tensor-identity
    text: "eps_ijn eps_irs = delta_js delta_nr - delta_jr delta_ns (false), in LaTeX"
    indices: [i, j, n, r, s]
    lhs: {tex: '\epsilon_{ijn} \epsilon_{irs}'}
    rhs: {tex: '\delta_{js} \delta_{nr} - \delta_{jr} \delta_{ns}'}
    test: {verdict: refuted}
  - id: jacobi-latex
    kind: jacobi-identity
    text: "the canonical bracket satisfies the Jacobi identity for three functions written in LaTeX"
    functions: [{tex: 'x^2 + \theta'}, {tex: 'p_x \sin\theta'}, {tex: 'e^{x} p_\theta'}]
    test: {verdict: proved}
