"""Limits at a sample point: SymPy's value, confirmed by mpmath's extrapolation of the body's values.

The symbolic backends compute a limit by the same algorithm as SymPy's `limit` here: without a value of
another origin, a wrong limit of SymPy's would be proved by SymPy and confirmed by every sample.
"""

from __future__ import annotations

import functools

import mpmath
import sympy as sp

from harness.numeric.evaluation import EVALUATION_ERRORS, SLOW_ONLY, WORKING_DPS, InvalidPoint, close, compile_mpmath


def take_limits(expr, subs):
    """expr at the point subs (symbol -> exact value), each limit in it carried out (its variable kept apart
    from a symbol of the same name outside it)."""
    return _take_limits(_protect_limit_variables(expr).xreplace(subs)).doit()


def _take_limits(expr):
    """Carry out each limit at a sample point: by continuity where its body is a polynomial in its variable
    and the point is finite (exact from both sides, and cheap: a two-sided limit is two limits), else by
    SymPy's limit."""
    def take(limit):
        body, variable, point, _ = limit.args
        if point.is_finite and body.is_polynomial(variable):
            return body.xreplace({variable: point})
        return _extrapolation_agrees(limit, limit.doit())
    return expr.replace(lambda e: isinstance(e, sp.Limit), take)


LIMIT_STEP = mpmath.mpf(2) ** -8   # mpmath.limit samples f(x0 + step/n), n = 1, 2, ...: near x0, not a unit away
LIMIT_AGREEMENT = mpmath.mpf(10) ** -6  # relative: Richardson extrapolation keeps fewer digits than evalf
_VARIABLE = sp.Symbol("_limit_variable")  # no spec name starts with "_": the cache key of a limit at a point


def _extrapolation_agrees(limit, value):
    """SymPy's value of a limit at a sample point, once mpmath's extrapolation towards the point agrees with
    it; else InvalidPoint. A value that is no number (the point is invalid downstream), an outer limit's body
    that still holds an inner one's variable, and a body mpmath's printer cannot write (a sum, an nsolve)
    keep SymPy's value alone."""
    body, variable, point, direction = limit.args
    numeric = value.evalf(20)
    if (not numeric.is_number or numeric.has(sp.nan, sp.zoo, sp.oo, -sp.oo) or body.free_symbols - {variable}
            or body.has(*SLOW_ONLY)):
        return value
    _confirm(body.xreplace({variable: _VARIABLE}), point, str(direction), numeric)
    return value


@functools.lru_cache(maxsize=256)  # a point is judged at several precisions: one extrapolation per limit
def _confirm(body, point, direction, numeric):
    compiled = compile_mpmath([_VARIABLE], [body])
    if compiled is None:  # a node the printer cannot write: SymPy's value alone, as for a sum
        return

    def f(x):
        return compiled(x)[0]

    with mpmath.workdps(WORKING_DPS):
        expected = mpmath.mpmathify(complex(numeric)) if not numeric.is_real else mpmath.mpf(numeric)
        x0 = mpmath.mpmathify(point) if point.is_finite else (mpmath.inf if point == sp.oo else -mpmath.inf)
        for side in {"+": (1,), "-": (-1,), "+-": (1, -1)}[direction]:
            found = [_extrapolated(f, x0, side, spacing) for spacing in (True, False)]
            if not any(v is not None and close(v, expected, LIMIT_AGREEMENT, LIMIT_AGREEMENT) for v in found):
                shown = ", ".join("none" if v is None else mpmath.nstr(v, 10) for v in found)
                raise InvalidPoint(f"the limit of {body} at {point} ({direction}): SymPy's value "
                                   f"{mpmath.nstr(expected, 10)}, mpmath's extrapolations {shown}")


def _extrapolated(f, x0, side, exponential):
    """mpmath's extrapolation of f towards x0 from one side, at points spaced exponentially (which converge
    fast where the approach has logarithms, as x log x) or linearly; None when it finds no value."""
    try:
        if mpmath.isinf(x0):
            return mpmath.limit(f, x0, exp=exponential)
        return mpmath.limit(f, x0, direction=side * LIMIT_STEP, exp=exponential)
    except EVALUATION_ERRORS + (NameError,):
        return None


def _protect_limit_variables(expr):
    """Rename each limit's variable apart, so that substituting a sample value for a symbol of the
    same name outside the limit leaves the limit itself alone."""
    def renamed(limit):
        body, variable, point, direction = limit.args
        fresh = sp.Dummy(variable.name, **variable.assumptions0)
        return sp.Limit(body.xreplace({variable: fresh}), fresh, point, str(direction))
    return expr.replace(lambda e: isinstance(e, sp.Limit), renamed)
