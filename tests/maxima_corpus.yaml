# Data for tests/test_maxima.py (the Maxima backend, harness/maxima.py).
#
# numeric: every function of the vocabulary at least once. Each group declares its
#   symbols (the spec syntax of problems/); Maxima's value at random points must equal
#   mpmath's (harness.numeric.Evaluator) to 12 digits. The library's own expressions
#   are added by the test itself (problems/ and tests/cases/, through the loader).
#
# sound: false identities a careless CAS "proves" (branch cuts, real roots); Maxima
#   must never answer zero for them.
#
# split: identities one backend proves and the other cannot, measured with
#   harness.symbolic.prove_zero(budget=10, per_strategy=5) (CPU seconds; 30 and 15 where
#   SymPy is the one that proves it, since its time there varies from run to run) and
#   harness.maxima.prove_zero(budget=10, per_strategy=4) (Maxima 5.46.0 on GCL,
#   SymPy 1.14, the harness at commit 8671992). `proves` names the backend that
#   proves it; `sympy_result` is what SymPy's ladder answered instead.

numeric:
  - symbols:
      x: {real: true, range: [-3, 3]}
      y: {real: true, range: [-3, 3]}
    exprs:
      - "sqrt(x**2 + 1) + sqrt(x)"            # sqrt of a negative real: principal branch
      - "exp(x) - E**y + pi*x"
      - "log(x**2 + 1) + log(x)"              # log of a negative real: log|x| + i pi
      - "sin(x) + cos(y) + tan(x/3)"
      - "cot(x) + sec(y) + csc(x)"
      - "asin(x) + acos(y)"                   # outside [-1, 1] too: the branch cuts
      - "atan(x) + atan2(y, x)"
      - "sinh(x) + cosh(y) + tanh(x)"
      - "coth(x) + asinh(y)"
      - "acosh(x) + atanh(y)"                 # on the cuts for |y| > 1 and x < 1
      - "Abs(x) + sign(y) + sign(x - y)"
      - "x**(1/3) + (x*y)**(2/3)"             # principal roots, not Maxima's real roots
      - "erf(x) + gamma(y)"
      - "elliptic_k(x/4) + elliptic_e(y/4)"   # parameter m = k^2 in both
      - "elliptic_e(x, y/4)"                  # incomplete E(phi | m)
      - "9.81*x + 1e-3*y + 6.674e-11"         # decimals are exact rationals
      - "I*x + 1/(2 + I*y) + exp(-1/(x**2 + 1))"
  - symbols:
      z: complex
      w: complex
    exprs:
      - "re(z) + im(w) + conjugate(z)*w"
      - "Abs(z) + sign(z)"
      - "sqrt(z) + log(w) + z**(1/3)"
      - "exp(I*z) + sin(w) + atan(z)"
      - "gamma(z) + erf(w)"
      - "asin(z) + acosh(w) + atanh(z)"
  - symbols:
      n: {integer: true, range: [0, 8]}
      k: {integer: true, range: [0, 4]}
      s: {positive: true, range: [0.2, 3]}
    exprs:
      - "factorial(n) + binomial(n, k)"
      - "binomial(s, 2) + factorial(s) + gamma(s)"
      - "integrate(exp(-s*u**2), (u, 0, oo))"
      - "integrate(u**n*exp(-u), (u, 0, s))"
      - "Sum(1/j**2, (j, 1, oo)) + Sum(j**k, (j, 1, n))"
      - "limit(sin(s*u)/u, u, 0)"
      - "limit((1 + s/u)**u, u, oo)"

sound:
  - symbols:
      x: real
      y: real
      z: complex
      r: positive
    cases:
      - "sqrt(x*y) - sqrt(x)*sqrt(y)"
      - "log(x*y) - log(x) - log(y)"
      - "log(x**2) - 2*log(x)"
      - "(x**3)**(1/3) - x"
      - "x**(1/3) - sqrt(x**(2/3))*sign(x)"
      - "sqrt(x**2) - x"
      - "sqrt(z**2) - z"
      - "log(exp(z)) - z"
      - "asin(sin(x)) - x"
      - "atan(tan(x)) - x"
      - "acos(cos(x)) - x"
      - "acosh(cosh(x)) - x"
      - "asin(sin(x))**2 - x**2 + cos(x)**2 + sin(x)**2 - 1"
      - "sqrt((x - 1)**2) - (x - 1)"
      - "sqrt(r**2*(x - 1)**2) - r*(x - 1)"
      - "re(z) - z"
      - "conjugate(z) - z"
      - "1/sqrt(r - (x - r*cos(y))**2/sin(y)**2) - sin(y)/sqrt(sin(y)**2*r - (x - r*cos(y))**2)"

split:
  # --- Maxima proves, SymPy's ladder does not ---------------------------------------------
  - id: log-over-one-plus-x
    from: "new: int_0^1 log(x)/(1 + x) dx = -pi^2/12 (a classic; the alternating zeta(2)/2)"
    proves: maxima
    maxima_strategy: nouns
    sympy_result: unknown   # SymPy's doit gives no usable closed form (with x real, not known to be >= 0, it was a wrong one)
    symbols: {}
    lhs: "integrate(log(x)/(1 + x), (x, 0, 1))"
    rhs: "-pi**2/12"
  - id: gaussian-with-linear-term
    from: "new: int exp(-a x^2 - b x) dx over the line = sqrt(pi/a) exp(b^2/(4a)) (Gaussian integrals of ch. 9-10)"
    proves: maxima
    maxima_strategy: nouns
    sympy_result: unknown   # the integral comes back unevaluated within the budget
    symbols: {a: positive, b: positive}
    lhs: "integrate(exp(-a*x**2 - b*x), (x, -oo, oo))"
    rhs: "sqrt(pi/a)*exp(b**2/(4*a))"
  - id: root-of-a-square
    from: "new: sqrt(a^2 + 2ab + b^2) = a + b for a, b > 0 (as in |r1 - r2| of positive lengths)"
    proves: maxima
    maxima_strategy: factor-real   # sqrt((a + b)^2) = abs(a + b) = a + b, a and b real and positive
    sympy_result: unknown     # SymPy does not factor under the root
    symbols: {a: positive, b: positive}
    lhs: "sqrt(a**2 + 2*a*b + b**2)"
    rhs: "a + b"
  - id: log-transformation-root
    from: "problems/goldstein/ch09/9.6-log-transformation.yaml, claim solve-root (jet form), where cos(p) > 0"
    proves: maxima
    maxima_strategy: trigsimp
    sympy_result: unknown   # SymPy's assumptions take s > 0 for symbols only, not for cos(p) > 0
    symbols: {q: positive, p: real}
    where: ["cos(p) > 0"]
    lhs: "sqrt(q)/Abs(sec(p))"
    rhs: "sqrt(q)*cos(p)"
  - id: asinh-as-log
    from: "new: asinh(x) = log(x + sqrt(x^2 + 1)) for real x (rapidity, catenary)"
    proves: maxima
    maxima_strategy: exponentialize
    sympy_result: unknown   # every strategy returns quickly without reaching 0
    symbols: {x: real}
    lhs: "log(sqrt(x**2 + 1) + x)"
    rhs: "asinh(x)"
  # --- SymPy proves, Maxima does not ----------------------------------------------------
  - id: integral-by-parts
    from: "tests/cases/identity.yaml, claim integral-by-parts"
    proves: sympy
    sympy_strategy: doit
    note: "Maxima's integrate asks 'Is a positive, negative or zero?', which the backend refuses to answer"
    symbols: {a: real}
    lhs: "integrate(x*exp(x), (x, 0, a))"
    rhs: "(a - 1)*exp(a) + 1"
  - id: linear-potential-closed-loop
    from: "problems/goldstein/ch10/10.13-action-linear-potential.yaml, claim closed-loop (jet form)"
    proves: sympy
    sympy_strategy: doit
    note: "Maxima cannot integrate sqrt(E - F*abs(x)) over [-E/F, E/F]"
    symbols: {m: positive, E: positive, F: positive}
    lhs: "2*integrate(sqrt(2)*sqrt(m)*sqrt(E - F*Abs(x)), (x, -E/F, E/F))"
    rhs: "4*integrate(sqrt(2)*sqrt(m)*sqrt(E - F*x), (x, 0, E/F))"
  - id: cot-half-angle
    from: "new: cot(x/2) = (1 + cos x)/sin x"
    proves: sympy
    sympy_strategy: rewrite_exp
    note: "Maxima's ladder does not expand half angles (halfangles is left off: its formulas choose signs)"
    symbols: {x: real}
    lhs: "cot(x/2)"
    rhs: "(1 + cos(x))/sin(x)"
  - id: kepler-angle-integral
    from: "new: int_0^2pi dx/(a + b + b cos x) = 2 pi/sqrt((a + b)^2 - b^2) (orbit averages, ch. 3)"
    proves: sympy
    sympy_strategy: simplify
    note: "Maxima's integrate asks about the sign of an expression in a and b"
    symbols: {a: positive, b: positive}
    lhs: "integrate(1/(a + b + b*cos(x)), (x, 0, 2*pi))"
    rhs: "2*pi/sqrt((a + b)**2 - b**2)"
