# Claims of the library that one backend proves and the other cannot, within the timeout below.
# Each is run twice, with SymPy alone and with Maxima alone: `proves` must prove it, the other not.
# The README's "Backends" section lists them (tests/test_backends.py keeps the two in step).
timeout: 60
claims:
  - id: 9.6-log-transformation/solve-root
    proves: maxima
    why: "sqrt(q)/|sec p| = sqrt(q) cos p needs cos p > 0, a `where` on an expression: SymPy's assumptions are on symbols only"
  - id: 10.26-heavy-top-quadrature/u-substitution
    proves: maxima
    why: "sin(theta) out of sqrt(sin^2(theta) X) for sin(theta) > 0 and X of unknown sign (factor-real-trigreduce)"
  - id: 10.13-action-linear-potential/closed-loop
    proves: sympy
    why: "the integral of sqrt(E - F|x|) over [-E/F, E/F]: Maxima's integrate leaves it unevaluated"
  - id: 3.31-inverse-cube-scattering/s-root
    proves: maxima
    why: "sqrt((1 - x)^2 ...) = (1 - x) ... needs x < 1, a `where` SymPy cannot use (factor-real)"
  - id: 3.31-inverse-cube-scattering/theta-integral
    proves: sympy
    why: "Maxima evaluates the integral but leaves i (log 4 - 2 log 2) s/r_m, which it does not reduce (logexpand is off)"
  - id: 3.31-inverse-cube-scattering/s-of-x
    proves: sympy
    why: "Maxima leaves nested radicals sqrt((sqrt(2E s^2 + k) - sqrt(2E) s)/sqrt(2E)) uncombined"
  - id: 3.32-rectangular-well-refraction/cos-half-angle
    proves: sympy
    why: "Maxima leaves cos(asin(s/(a n)) - asin(s/a)) unexpanded"
