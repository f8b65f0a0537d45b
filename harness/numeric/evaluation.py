"""Evaluating expressions at a point with mpmath, at a chosen precision, and comparing values."""

from __future__ import annotations

import heapq
from fractions import Fraction

import mpmath
import sympy as sp
from sympy.printing.pycode import MpmathPrinter

from harness.language.vocabulary import MatrixExpEntry, NSolve, numeric_matrix_exp

WORKING_DPS = 30
CONFIRM_DPS = 50
ABS_TOL = mpmath.mpf("1e-12")
REL_TOL = mpmath.mpf("1e-9")
EVALUATION_ERRORS = (ZeroDivisionError, ValueError, OverflowError, TypeError, ArithmeticError,
                     mpmath.libmp.libhyper.NoConvergence)


class InvalidPoint(Exception):
    """The expression has no finite value here (a pole, a branch cut, a failed quadrature)."""


class NotNumeric(Exception):
    """The expression still contains something that has no number: a harness or spec gap, not a bad point."""


def to_mp(value):
    """A sample value (int, Fraction or (re, im) pair) as an mpmath number at the current precision."""
    if isinstance(value, tuple):
        return mpmath.mpc(to_mp(value[0]), to_mp(value[1]))
    if isinstance(value, Fraction):
        return mpmath.mpf(value.numerator) / value.denominator
    return mpmath.mpf(value)


def show(value):
    """A sample or computed value as a short string for reports."""
    if isinstance(value, tuple):
        return f"{show(value[0])} + {show(value[1])}*I"
    if isinstance(value, Fraction):
        return str(float(value)) if value.denominator != 1 else str(value.numerator)
    if isinstance(value, mpmath.mpc):
        return mpmath.nstr(value, 15)
    if isinstance(value, mpmath.mpf):
        return mpmath.nstr(value, 15)
    return str(value)


MAX_PIECES = 64
QUAD_TOLERANCE = mpmath.mpf(10) ** -12  # relative: well inside the comparison tolerance


def adaptive_quad(f, *intervals):
    """mpmath.quad on a finite interval, split where the error is largest until the total error
    estimate meets QUAD_TOLERANCE (QUADPACK's global adaptive scheme).

    Plain tanh-sinh quadrature loses digits at a kink inside the interval (an |x - c|, a max): each
    split shrinks the piece that holds it. A value that does not converge within MAX_PIECES is no
    value at all (InvalidPoint), never a number with wrong digits that would refute a true claim.
    """
    if len(intervals) != 1:
        return mpmath.quad(f, *intervals)
    a, b = (mpmath.mpmathify(v) for v in intervals[0])
    if not (mpmath.isfinite(a) and mpmath.isfinite(b)):
        return mpmath.quad(f, [a, b])

    def piece(lo, hi):
        value, error = mpmath.quad(f, [lo, hi], error=True)
        return (-error, lo, hi, value)  # a heap of the largest errors first

    pieces = [piece(a, b)]
    while True:
        total = mpmath.fsum(p[3] for p in pieces)
        if -mpmath.fsum(p[0] for p in pieces) <= QUAD_TOLERANCE * max(1, abs(total)):
            return total
        if len(pieces) >= MAX_PIECES:
            raise InvalidPoint(f"the quadrature over [{mpmath.nstr(a, 8)}, {mpmath.nstr(b, 8)}] does not converge")
        _, lo, hi, _ = heapq.heappop(pieces)
        middle = (lo + hi) / 2
        heapq.heappush(pieces, piece(lo, middle))
        heapq.heappush(pieces, piece(middle, hi))


# Nodes that lambdify's mpmath printer mistranslates or cannot print.
SLOW_ONLY = (sp.Sum, sp.Product, sp.Limit, NSolve)


# What lambdify gives the printer it makes itself when none is passed.
LAMBDIFY_SETTINGS = {"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": True}


class NumericPrinter(MpmathPrinter):
    """lambdify's mpmath printer, with one quadrature per variable of an iterated integral, and the
    entries of a matrix exponential.

    SymPy prints one multidimensional quad with every interval fixed, so an inner bound that depends on
    an outer variable (the triangle 0 <= y <= a - x) names a variable that is not defined there.
    """

    def _print_MatrixExpEntry(self, e):
        m, i, j = e.args
        rows = ", ".join("(" + ", ".join(self._print(x) for x in row) + ",)" for row in m.tolist())
        return f"matrix_exp_entry(({rows},), {int(i)}, {int(j)})"

    def _print_Integral(self, e):
        if any(len(limit) != 3 for limit in e.limits):
            return super()._print_Integral(e)  # an indefinite integral: refused as SymPy refuses it
        # Each variable printed under a fresh name: a variable named e, quad or mpf would capture mpmath's.
        fresh = {variable: sp.Dummy() for variable, _, _ in e.limits}
        e = e.xreplace(fresh)
        text = self._print(e.function)
        for variable, lower, upper in e.limits:  # innermost first
            text = f"quad(lambda {self._print(variable)}: {text}, ({self._print(lower)}, {self._print(upper)}))"
        return text


def matrix_exp_entry(rows, i, j):
    """What NumericPrinter prints for an entry of exp(M): rows are M's entries at the point."""
    return numeric_matrix_exp(rows, mpmath.mp.prec)[i, j]


class Evaluator:
    """Many expressions in the same variables, evaluated together at a point.

    lambdify with mpmath is fast; expressions that it cannot print (sums, nsolve)
    fall back to SymPy's evalf with substitution, which handles everything.
    """

    def __init__(self, exprs, symbols):
        self.exprs = [sp.sympify(e) for e in exprs]
        self.symbols = list(symbols)
        self._fast = None
        if not any(e.has(*SLOW_ONLY) for e in self.exprs):
            try:
                functions = {"quad": adaptive_quad, "matrix_exp_entry": matrix_exp_entry}
                self._fast = sp.lambdify(self.symbols, self.exprs, modules=[functions, "mpmath"],
                                         printer=NumericPrinter(LAMBDIFY_SETTINGS), dummify=True)
            except Exception:  # lambdify cannot print some node: evaluate with evalf instead
                self._fast = None

    def __call__(self, point, dps=WORKING_DPS):
        """Values at point (symbol -> sample value); raises InvalidPoint where undefined."""
        with mpmath.workdps(dps):
            args = [to_mp(point[s]) for s in self.symbols]
            values = None
            if self._fast is not None:
                try:
                    values = self._fast(*args)
                except NameError:
                    self._fast = None
                except EVALUATION_ERRORS as exc:
                    raise InvalidPoint(str(exc)) from None
            if values is None:
                values = self._evalf([point[s] for s in self.symbols], dps)
            result = [mpmath.mpmathify(v) for v in values]
        for v in result:
            if not mpmath.isfinite(v):
                raise InvalidPoint("not finite")
        return result

    def _evalf(self, values_at_point, dps):
        # Exact values: an integer substituted as a Float puts a Sum's bound or a factorial on a pole.
        subs = {s: exact(v) for s, v in zip(self.symbols, values_at_point)}
        values = []
        for expr in self.exprs:
            try:
                if expr.has(sp.Limit):  # evalf does not look inside a limit: substitute, take it, then evaluate
                    value = _take_limits(_protect_limit_variables(expr).xreplace(subs)).doit().evalf(dps)
                elif expr.has(MatrixExpEntry):  # nor inside the matrix of an exponential
                    value = expr.xreplace(subs).evalf(dps)
                else:
                    value = expr.evalf(dps, subs=subs)
            except EVALUATION_ERRORS as exc:
                raise InvalidPoint(str(exc)) from None
            leftover = value.free_symbols | value.atoms(sp.core.function.AppliedUndef)
            if leftover:
                raise NotNumeric(f"cannot evaluate {expr} numerically: {', '.join(map(str, leftover))} has no value")
            if not value.is_number or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
                raise InvalidPoint(f"no numeric value: {value}")
            try:
                values.append(mpmath.mpmathify(complex(value)) if not value.is_real
                              else mpmath.mpf(sp.Float(value, dps)._mpf_))
            except (TypeError, ValueError) as exc:
                raise InvalidPoint(str(exc)) from None
        return values


def exact(value):
    """A sample value (int, Fraction or (re, im) pair) as an exact SymPy number."""
    if isinstance(value, tuple):
        return exact(value[0]) + sp.I * exact(value[1])
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, int):
        return sp.Integer(value)
    return sp.Float(mpmath.mpmathify(value), WORKING_DPS)


def _take_limits(expr):
    """Carry out each limit at a sample point: by continuity where its body is a polynomial in its variable
    and the point is finite (exact from both sides, and cheap: a two-sided limit is two limits), else by
    SymPy's limit."""
    def take(limit):
        body, variable, point, _ = limit.args
        if point.is_finite and body.is_polynomial(variable):
            return body.xreplace({variable: point})
        return limit.doit()
    return expr.replace(lambda e: isinstance(e, sp.Limit), take)


def _protect_limit_variables(expr):
    """Rename each limit's variable apart, so that substituting a sample value for a symbol of the
    same name outside the limit leaves the limit itself alone."""
    def renamed(limit):
        body, variable, point, direction = limit.args
        fresh = sp.Dummy(variable.name, **variable.assumptions0)
        return sp.Limit(body.xreplace({variable: fresh}), fresh, point, str(direction))
    return expr.replace(lambda e: isinstance(e, sp.Limit), renamed)


def close(a, b, rel_tol=REL_TOL, abs_tol=ABS_TOL):
    """|a - b| <= abs_tol + rel_tol * max(|a|, |b|)."""
    return abs(a - b) <= abs_tol + rel_tol * max(abs(a), abs(b))


class Conditions:
    """`where` conditions evaluated at a point: the sampling filter."""

    def __init__(self, conditions, symbols):
        self.conditions = list(conditions)
        relations = [r for c in self.conditions for r in _relations(c)]
        self.relations = relations
        self.evaluator = Evaluator([r.lhs - r.rhs for r in relations], symbols) if relations else None

    def hold(self, point):
        if not self.conditions:
            return True
        try:
            differences = self.evaluator(point)
        except InvalidPoint:
            return False
        values = {}
        for relation, d in zip(self.relations, differences):
            if isinstance(d, mpmath.mpc):
                if abs(d.imag) > ABS_TOL and not isinstance(relation, (sp.Eq, sp.Ne)):
                    return False
            values[relation] = _holds(relation, d)
        return all(_truth(c, values) for c in self.conditions)


def _relations(condition):
    if isinstance(condition, sp.core.relational.Relational):
        return [condition]
    return [r for arg in getattr(condition, "args", ()) for r in _relations(arg)]


def _holds(relation, d):
    """Whether lhs - rhs = d satisfies the relation; != keeps clear of near-zeros."""
    if isinstance(relation, sp.Ne):
        return abs(d) > mpmath.mpf("1e-9")
    if isinstance(relation, sp.Eq):
        return abs(d) <= mpmath.mpf("1e-9")
    d = mpmath.re(d)
    return {sp.StrictGreaterThan: d > 0, sp.GreaterThan: d >= 0,
            sp.StrictLessThan: d < 0, sp.LessThan: d <= 0}[type(relation)]


def _truth(condition, values):
    if condition in values:
        return values[condition]
    if isinstance(condition, sp.And):
        return all(_truth(a, values) for a in condition.args)
    if isinstance(condition, sp.Or):
        return any(_truth(a, values) for a in condition.args)
    if isinstance(condition, sp.Not):
        return not _truth(condition.args[0], values)
    return bool(condition)
