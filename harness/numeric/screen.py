"""A double-precision screen in front of mpmath: a sample point whose sides agree by a wide margin in
floating point is an agreeing point, without the 30-digit evaluation.

The screen only ever says "agree" (True) or "ask mpmath" (None), never "disagree": every counterexample is
still found, confirmed and shrunk by `evaluation.judge` at 30 digits and more. It answers only where the
answer is clear in double precision: every term a finite real float, no side near 0 or overflow, no
cancellation between a side's terms beyond what its rounding allows, and the sides equal to a hundredth
of the comparison's tolerance. A quadrature is scipy's (QUADPACK), accepted only when it raises no
warning and its own error estimate is small against its value. Anything else (a complex value, an
exception, a node the printer does not know, a complex sample value) goes to mpmath, as every point did.
"""

from __future__ import annotations

import math
import warnings
from fractions import Fraction

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from harness.language.vocabulary import MatrixExpEntry
from harness.numeric.evaluation import SLOW_ONLY, compile_at_once

MARGIN = 100                    # the sides agree to REL_TOL / MARGIN: far inside the tolerance
TERM_ROUNDING = 1e-13           # relative error of one term in double precision (a few dozen ulps)
SMALLEST, LARGEST = 1e-250, 1e250  # magnitudes where double precision is trusted
QUAD_RELATIVE = 1e-12           # a quadrature's error estimate against its value, at most
QUAD_SUBINTERVALS = 200


class DoublePrinter(PythonCodePrinter):
    """Python's math module, with one scipy quadrature per variable of an iterated integral
    (innermost first, so an inner bound may depend on an outer variable)."""

    def _print_Integral(self, e):
        if any(len(limit) != 3 for limit in e.limits):
            return self._print_not_supported(e)
        fresh = {variable: sp.Dummy() for variable, _, _ in e.limits}
        e = e.xreplace(fresh)
        text = self._print(e.function)
        for variable, lower, upper in e.limits:
            text = f"dquad(lambda {self._print(variable)}: {text}, {self._print(lower)}, {self._print(upper)})"
        return text


class Unsure(Exception):
    """Double precision cannot answer here: ask mpmath."""


def dquad(f, lower, upper):
    """scipy's quadrature, when its error estimate is small against the value; else Unsure."""
    from scipy.integrate import IntegrationWarning, quad  # only claims with an integral pay for scipy's import
    with warnings.catch_warnings():  # QUADPACK's warning (no convergence, roundoff, a divergence): ask mpmath
        warnings.simplefilter("error", IntegrationWarning)
        value, error = quad(f, lower, upper, epsabs=0, epsrel=QUAD_RELATIVE / 10, limit=QUAD_SUBINTERVALS)
    if not (math.isfinite(value) and error <= QUAD_RELATIVE * abs(value)):
        raise Unsure
    return value


def _as_float(value):
    if isinstance(value, (Fraction, int)):
        return float(value)  # OverflowError for a huge one: ask mpmath
    raise Unsure  # a complex sample value


class Screen:
    """The terms of `evaluation.Sides`, compiled for double precision; call it at a point."""

    def __init__(self, sides, rel_tol):
        self.symbols = sides.symbols
        self.tolerance = float(rel_tol) / MARGIN
        self._function = None
        exprs = sides.evaluator.exprs
        # A pair whose sides are both the number 0 agrees everywhere (its 0.0 is exact, not an underflow).
        self.layout = [pair for pair in sides.layout
                       if not all(exprs[start + k] == 0 for start, count, _ in pair for k in range(count))]
        # What mpmath's own printer cannot print either (evaluation.SLOW_ONLY), and matrix exponentials.
        if any(e.has(*SLOW_ONLY, MatrixExpEntry) or not e.free_symbols <= set(self.symbols) for e in exprs):
            return
        try:
            self._function = compile_at_once(self.symbols, exprs, modules=[{"dquad": dquad}, "math"],
                                             printer=DoublePrinter({"fully_qualified_modules": False, "strict": True}))
        except Exception:  # noqa: BLE001 - a node the printer does not know, however it fails: mpmath evaluates it
            self._function = None

    def __call__(self, point) -> bool | None:
        """True when every pair clearly agrees at point in double precision; None: ask mpmath."""
        if self._function is None:
            return None
        try:
            terms = self._function(*[_as_float(point[s]) for s in self.symbols])
            return True if all(self._agree(terms, sides) for sides in self.layout) else None
        except Exception:  # noqa: BLE001 - overflow, a domain error, a pole, Unsure, anything: mpmath decides
            return None

    def _agree(self, terms, sides):
        values, sizes = [], []
        for start, count, _ in sides:
            part = terms[start:start + count]
            if not all(type(t) in (float, int) and math.isfinite(t) for t in part):
                return False  # a complex value (a root of a negative), or no value
            values.append(math.fsum(part))
            sizes.append(max(abs(t) for t in part))
        (a, b), largest = values, max(abs(values[0]), abs(values[1]))
        if not (SMALLEST < min(abs(a), abs(b)) and largest < LARGEST):
            return False
        if max(sizes) * TERM_ROUNDING > self.tolerance * largest:  # the terms cancel: their rounding may decide
            return False
        return abs(a - b) <= self.tolerance * largest
