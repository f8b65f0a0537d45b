source: {document: goldstein-solutions, chapter: 2, problem: "2.7", page: 56}
title: "Minimum surface of revolution, symmetric case: k = cosh(k alpha), alpha0 = 1/sqrt(k^2 - 1) ~ 0.66"
# Page: the OCR marks pages 55 and 57 only; the page break (a line that opens with a space) between them is
# the line of the problem itself, so 2.7 opens on page 56. b = 0 and the first method (rho, beta) are on
# page 57; the second method (k = cosh(k alpha), from "This symmetric but physically equivalent example")
# is on page 58.
symbols:
  a: positive
  b: real
  x: real
  x0: positive
  y0: positive
  x2: positive
  y2: positive
  rho: {positive: true, range: [0.1, 5]}
  k: {positive: true, range: [1.05, 5]}
  alpha: positive
  alpha0: positive
  u: positive
  A: real
coordinates: [y]
claims:
  - id: area-euler-lagrange
    kind: equations-of-motion
    text: "Starting with Goldstein's form for a catenary ... interchanged ... y = a cosh((x - b)/a)"
    note: >-
      First-principles check of the catenary, part 1: the surface of revolution about the x axis has area
      2 pi int y sqrt(1 + y'^2) dx; with the abscissa x written as the harness's independent variable t, the
      Euler-Lagrange equation of f = y sqrt(1 + y'^2) is y y'' = 1 + y'^2 (times (1 + y'^2)^(-3/2)). The
      equation itself is not printed; catenary-solves checks the printed curve against it.
    lagrangian: "y*sqrt(1 + y_dot**2)"
    equations: ["y*y_ddot = 1 + y_dot**2"]
  - id: catenary-solves
    kind: identity
    text: "y = a cosh((x - b)/a)"
    note: >-
      First-principles check of the catenary, part 2: the printed curve satisfies y y'' = 1 + y'^2, the
      Euler-Lagrange equation of area-euler-lagrange, for every a and b. The OCR flattens the fraction
      (x - b)/a onto two lines ("a coshx- b" / "a").
    given: {Y: "a*cosh((x - b)/a)"}
    lhs: "Y*diff(Y, x, 2)"
    rhs: "1 + diff(Y, x)**2"
  - id: cosh-even
    kind: identity
    text: "cosh(-x) = cosh(x)"
    lhs: "cosh(-x)"
    rhs: "cosh(x)"
  - id: endpoint-condition
    kind: identity
    text: >-
      The two endpoints are (x0, y0) and (-x0, y0). Thus y0 = a cosh((x0 - b)/a) = a cosh((-x0 - b)/a) and because
      cosh(-x) = cosh(x) we have cosh((-x0 + b)/a) = cosh((-x0 - b)/a)
    note: >-
      Checked as the rewriting the text makes: by cosh(-x) = cosh(x) the left side a cosh((x0 - b)/a) of the endpoint
      condition equals a cosh((-x0 + b)/a), so the condition reads cosh((-x0 + b)/a) = cosh((-x0 - b)/a).
    lhs: "a*cosh((x0 - b)/a)"
    rhs: "a*cosh((-x0 + b)/a)"
  - id: b-zero
    kind: identity
    text: "-x0 + b = -x0 - b, b = -b, b = 0"
    note: >-
      First-principles check that the endpoint condition forces b = 0: cosh((-x0 + b)/a) - cosh((-x0 - b)/a)
      = -2 sinh(x0/a) sinh(b/a), which for x0 > 0 vanishes only at b = 0 (the text equates the arguments; the
      other branch, -x0 + b = x0 + b, would need x0 = 0).
    lhs: "cosh((-x0 + b)/a) - cosh((-x0 - b)/a)"
    rhs: "-2*sinh(x0/a)*sinh(b/a)"
  - id: symmetric-catenary
    kind: identity
    text: "By symmetry ... b = 0, simplifies the problem to a much nicer form: y = a cosh(x/a). Including our end points: y0 = a cosh(x0/a)"
    note: "Checked as: with b = 0 the curve y = a cosh((x - b)/a) is a cosh(x/a), and both endpoints (x0, y0) and (-x0, y0) give y0 = a cosh(x0/a)."
    given: {b: 0}
    lhs: ["a*cosh((x - b)/a)", "a*cosh((x0 - b)/a)", "a*cosh((-x0 - b)/a)"]
    rhs: ["a*cosh(x/a)", "a*cosh(x0/a)", "a*cosh(x0/a)"]
  - id: beta-derivative
    kind: identity
    text: "The minimum value of beta in terms of rho can be found by taking the derivative, and setting to zero: 0 = d/drho((1/rho) cosh rho) = (1/rho) sinh rho - cosh rho/rho^2"
    note: "The OCR flattens the fractions (\"1ρ sinh ρ− cosh ρ ρ2\"); read as (1/rho) sinh rho - cosh(rho)/rho^2."
    lhs: "diff(cosh(rho)/rho, rho)"
    rhs: "sinh(rho)/rho - cosh(rho)/rho**2"
  - id: coth-condition
    kind: identity
    text: "0 = (1/rho) sinh rho - cosh rho/rho^2 -> sinh rho = cosh rho/rho -> rho = coth rho"
    note: >-
      Checked as: each equation, written as (left side - right side), is the one before it times a nonzero factor
      (rho, then rho/sinh rho, both nonzero for rho > 0), so the three equations are equivalent.
    lhs: ["rho*(sinh(rho)/rho - cosh(rho)/rho**2)", "rho/sinh(rho)*(sinh(rho) - cosh(rho)/rho)"]
    rhs: ["sinh(rho) - cosh(rho)/rho", "rho - coth(rho)"]
  - id: rho-value
    kind: value
    text: "Thus, solved numerically, rho ~ 1.2"
    note: "The root of rho = coth rho is 1.19968."
    expr: "nsolve(s == coth(s), s, 1)"
    value: 1.2
    survivors: >-
      coefficient @ expr (nsolve guess 1 -> 2): equivalent. The guess is the transcription's, not the text's ("solved
      numerically"): it only seeds the root search. rho - coth(rho) increases on rho > 0, so rho = coth rho has one
      positive root (and its mirror -1.19968), and nsolve finds it from 2 as from 1: the mutant computes 1.19967864,
      the claim's own number, against the printed 1.2.
  - id: beta0-value
    kind: value
    text: "Plugging this in to find beta0, the value is: beta0 ~ 1.51"
    note: "beta0 = cosh(rho)/rho at the printed rho = 1.2 is 1.5089 (at the exact root 1.19968 it is 1.5089 too)."
    given: {rho: 1.2}
    expr: "cosh(rho)/rho"
    value: 1.51
  - id: alpha0-from-beta0
    kind: value
    text: "Since beta0 = 1/alpha0, alpha0 ~ .66"
    note: "1/1.51 = 0.6623."
    given: {beta0: 1.51}
    expr: "1/beta0"
    value: 0.66
  - id: tangency
    kind: identity
    text: "Taking the derivative with respect to k, 1 = alpha0 sinh(k alpha0)"
    note: >-
      Checked as the derivative of both sides of k = cosh(k alpha0) with respect to k at fixed alpha0 (the line k and
      the curve cosh(k alpha) touch at alpha = alpha0, where the two roots k merge).
    lhs: ["diff(k, k)", "diff(cosh(k*alpha0), k)"]
    rhs: [1, "alpha0*sinh(k*alpha0)"]
  - id: hyperbolic-identity
    kind: identity
    text: "Using the hyperbolic identity, cosh^2 A - sinh^2 A = 1"
    lhs: "cosh(A)**2 - sinh(A)**2"
    rhs: 1
  - id: k-alpha0-relation
    kind: identity
    text: "a more manageable expression in terms of k and alpha becomes apparent, k^2 - 1/alpha0^2 = 1"
    note: >-
      OCR "k2 − 1α2 0 = 1", read as k^2 - 1/alpha0^2 = 1. First-principles check: with u = k alpha0 the two equations
      k = cosh(k alpha0) and 1 = alpha0 sinh(k alpha0) read k = cosh u, 1/alpha0 = sinh u, and then
      k^2 - 1/alpha0^2 = cosh^2 u - sinh^2 u = 1.
    given: {k: "cosh(u)", alpha0: "1/sinh(u)"}
    lhs: "k**2 - 1/alpha0**2"
    rhs: 1
  - id: alpha0-of-k
    kind: identity
    text: "alpha0 = 1/sqrt(k^2 - 1)"
    note: "Checked as: alpha0 = 1/sqrt(k^2 - 1) solves k^2 - 1/alpha0^2 = 1 (k = cosh(k alpha0) > 1)."
    given: {alpha0: "1/sqrt(k**2 - 1)"}
    lhs: "k**2 - 1/alpha0**2"
    rhs: 1
  - id: k-transcendental
    kind: identity
    text: "Plug this into k = cosh(k alpha): k = cosh(k/sqrt(k^2 - 1))"
    note: >-
      Checked where the plug-in is made, on the tangency k^2 - 1/alpha0^2 = 1, parametrized as in k-alpha0-relation
      (k = cosh u, alpha0 = 1/sinh u, u > 0): there k/sqrt(k^2 - 1) is k alpha0, so the printed equation is
      k = cosh(k alpha0).
    given: {k: "cosh(u)", alpha0: "1/sinh(u)"}
    lhs: "cosh(k/sqrt(k**2 - 1))"
    rhs: "cosh(k*alpha0)"
  - id: k-value
    kind: value
    text: "Solving this numerically for k yields, k ~ 1.81"
    note: "The root of k = cosh(k/sqrt(k^2 - 1)) for k > 1 is 1.8102 (= cosh 1.19968)."
    expr: "nsolve(s == cosh(s/sqrt(s**2 - 1)), s, 2)"
    value: 1.81
    survivors: >-
      sign @ expr (nsolve guess 2 -> -2): equivalent. The guess only seeds the root search and is not printed. k =
      cosh(k/sqrt(k^2 - 1)) has one real root: for |k| < 1 the square root sqrt(k^2 - 1) is imaginary, for k < -1 the
      left side is negative and the cosh positive, and for k > 1 k - cosh(k/sqrt(k^2 - 1)) increases and crosses 0
      once. nsolve from -2 lands on that root, 1.81017058, the claim's own number.
  - id: alpha0-from-k
    kind: value
    text: "Since alpha0 = 1/sqrt(k^2 - 1) => alpha0 ~ .66"
    note: "1/sqrt(1.81^2 - 1) = 0.6628."
    given: {k: 1.81}
    expr: "1/sqrt(k**2 - 1)"
    value: 0.66
  - id: hill-curve
    kind: identity
    text: "This graph is arccosh(k)/k = alpha"
    note: "Checked as: alpha = arccosh(k)/k solves k = cosh(k alpha) (k > 1)."
    given: {alpha: "acosh(k)/k"}
    lhs: "cosh(k*alpha)"
    rhs: k
  - id: hill-slope
    kind: identity
    text: "This graph is arccosh(k)/k = alpha and looks like a little hill"
    note: >-
      First-principles support of the hill: d/dk (arccosh(k)/k) = (k/sqrt(k^2 - 1) - arccosh k)/k^2, which vanishes
      where arccosh k = k/sqrt(k^2 - 1); hill-top-k and hill-top-alpha locate the top. SymPy proves it; Maxima leaves
      (sqrt(k^2 - 1) - sqrt(k - 1) sqrt(k + 1))/(...), since it knows only k > 0, not k > 1 (the range of arccosh).
    lhs: "diff(acosh(k)/k, k)"
    rhs: "(k/sqrt(k**2 - 1) - acosh(k))/k**2"
  - id: hill-top-k
    kind: value
    text: "if alpha = alpha0 then only k ~ 1.81 will work"
    note: "First-principles check: the top of the hill alpha = arccosh(k)/k is at k = 1.8102, the root of arccosh k = k/sqrt(k^2 - 1)."
    expr: "nsolve(acosh(s) == s/sqrt(s**2 - 1), s, 2)"
    value: 1.81
  - id: hill-top-alpha
    kind: value
    text: "alpha0 ~ .66 (the height of the hill arccosh(k)/k)"
    note: "First-principles check: the maximum of arccosh(k)/k, at the k of hill-top-k, is 0.6627 = alpha0."
    given: {K: "nsolve(acosh(s) == s/sqrt(s**2 - 1), s, 2)"}
    expr: "acosh(K)/K"
    value: 0.66
unchecked:
  - text: >-
      In terms of the dimensionless quantities rho = x2/a, beta = 1/alpha = y2/x2, the equation is y0 = a cosh(x0/a),
      y0/x0 = a cosh(rho)/x0, y0/x0 = cosh(rho)/rho, beta = cosh(rho)/rho
    reason: >-
      a change of variables: rho = x0/a and beta = y0/x0 put into the endpoint condition y0 = a cosh(x0/a) (checked in
      symmetric-catenary) give beta = cosh(rho)/rho term for term, so a check would only repeat the substitution (it
      was the claim beta-of-rho, which lint found to check nothing)
  - text: >-
      only this time recognize b = 0 due to symmetry from the start: x = a cosh(y/a), x/a = cosh((x/a)(y/x)). Using the
      dimensional quantities defined in the problem, k = x2/a, alpha = y2/x2, we have k = cosh(k alpha)
    reason: >-
      a change of variables: k = x2/a and alpha = y2/x2 put into the endpoint condition x2 = a cosh(y2/a) (the curve of
      symmetric-catenary with x and y interchanged) give k = cosh(k alpha) term for term (it was the claim k-equation,
      which lint found to check nothing)
  - text: "Starting with Goldstein's form for a catenary, in section 2.2, not 2.1 ... In Marion and Thorton this is made clear (pg 222) ... MathWorld's analysis of a surface of revolution"
    reason: "references to other texts; the catenary itself is checked in area-euler-lagrange and catenary-solves"
  - text: "recognizing by symmetry that the soap film problem and the catenary problem are the same ... if you hang a rope from two points ... This shape revolved around the x-axis looks like a horizontal worm hole ... The two shapes are physically equivalent"
    reason: physical interpretation in prose
  - text: "To preserve symmetry, x1 = -x2 and y2 = y1"
    reason: "the choice of the endpoints (x and y interchanged with respect to the problem's x1 = x2, y2 = -y1); used in endpoint-condition"
  - text: "The minimum value of beta in terms of rho can be found by taking the derivative, and setting to zero"
    reason: "that the stationary point of cosh(rho)/rho is its minimum is not checked (only the stationarity condition, in beta-derivative and coth-condition)"
  - text: "If alpha < alpha0, two values of k are possible. If alpha > alpha0, no real values of k exist, but if alpha = alpha0 then only k ~ 1.81 will work."
    reason: >-
      counting the roots of k = cosh(k alpha) is not a claim the harness can check. The answer's direction agrees with
      the hill alpha = arccosh(k)/k, whose maximum alpha0 ~ 0.66 at k ~ 1.81 is checked in hill-top-k and hill-top-alpha;
      it is the reverse of the problem statement as printed ("for alpha greater than a certain value alpha0 two values of
      k are possible ... if alpha < alpha0 no real value of k"), which with alpha = y2/x2 has the inequalities exchanged.
  - text: "This symmetric but physically equivalent example is not what the problem asked for, but I think its interesting"
    reason: a remark in prose
  - text: "It can be graphed by typing acosh(x)/x on a free applet at http://www.tacoma.ctc.edu/home/jkim/gcalc.html"
    reason: a pointer to a graphing tool
