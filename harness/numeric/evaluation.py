"""Evaluating expressions at a point with mpmath, at a chosen precision, and comparing values."""

from __future__ import annotations

import heapq
from fractions import Fraction
from itertools import count

import mpmath
import sympy as sp
from sympy.core.evalf import PrecisionExhausted
from sympy.printing.pycode import MpmathPrinter

from harness.language.vocabulary import MatrixExpEntry, NSolve, numeric_matrix_exp, runs_backwards

WORKING_DPS = 30
CONFIRM_DPS = 50
ABS_TOL = mpmath.mpf("1e-12")
REL_TOL = mpmath.mpf("1e-9")
EVALUATION_ERRORS = (ZeroDivisionError, ValueError, OverflowError, TypeError, ArithmeticError,
                     mpmath.libmp.libhyper.NoConvergence)


class InvalidPoint(Exception):
    """The expression has no finite value here (a pole, a branch cut, a failed quadrature)."""


def _reason(exc):
    """What an evaluation error says, or its name when it says nothing (mpmath's bare ZeroDivisionError)."""
    return str(exc) or type(exc).__name__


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
QUAD_NOISE = mpmath.mpf(10) ** -10      # relative noise of a quadrature's value (QUAD_TOLERANCE, with a margin)
PROBES = 7                              # interior points that give a finite integral its rough size


def adaptive_quad(f, *intervals):
    """mpmath.quad on a finite interval, split where the error is largest until the total error
    estimate is small against the size of the integral (QUADPACK's global adaptive scheme).

    Plain tanh-sinh quadrature loses digits at a kink inside the interval (an |x - c|, a max): each
    split shrinks the piece that holds it. A value that does not converge within MAX_PIECES is no
    value at all (InvalidPoint), never a number with wrong digits that would refute a true claim;
    nor is a value whose error is as large as itself (a missed narrow peak). A value far below the
    size of its integrand is a cancellation (an odd integrand): it is exactly 0, so that an outer
    integral does not integrate rounding noise.
    """
    if len(intervals) != 1:
        return mpmath.quad(f, *intervals)
    a, b = (mpmath.mpmathify(v) for v in intervals[0])
    size = _QuadSize(f, a, b)
    if not (mpmath.isfinite(a) and mpmath.isfinite(b)):
        return size.settle(*mpmath.quad(f, [a, b], error=True))

    scale = size.size() / abs(b - a) if b != a else 0  # the mean of |f|: the integrand is refined relative to it

    def piece(lo, hi):
        value, error = _unit_quad(f, lo, hi, scale or 1)
        return (-error, lo, hi, value)  # a heap of the largest errors first

    pieces = [piece(a, b)]
    while True:
        total, error = mpmath.fsum(p[3] for p in pieces), -mpmath.fsum(p[0] for p in pieces)
        if error <= QUAD_TOLERANCE * max(abs(total), size.size()) or len(pieces) >= MAX_PIECES:
            return size.settle(total, error)
        _, lo, hi, _ = heapq.heappop(pieces)
        middle = (lo + hi) / 2
        heapq.heappush(pieces, piece(lo, middle))
        heapq.heappush(pieces, piece(middle, hi))


class _QuadSize:
    """The size of an integral's integrand, |f| integrated roughly: the scale against which its value and
    its error estimate are judged, with no absolute floor."""

    def __init__(self, f, a, b):
        self.f, self.a, self.b, self._size = f, a, b, None

    def settle(self, value, error):
        """The integral's value, 0 for a cancellation, or InvalidPoint when the error is not small.

        Over a finite interval the size is cheap and always taken; over an infinite one (a quadrature of
        |f|) only when the error estimate is not already small against the value."""
        finite = mpmath.isfinite(self.a) and mpmath.isfinite(self.b)
        if error <= QUAD_TOLERANCE * abs(value) and not finite:
            return value
        size = self.size()
        if error > QUAD_TOLERANCE * max(abs(value), size):
            raise InvalidPoint(f"the quadrature over [{mpmath.nstr(self.a, 8)}, {mpmath.nstr(self.b, 8)}] "
                               "does not converge")
        return value if abs(value) > QUAD_NOISE * size else mpmath.mpf(0)

    def size(self):
        if self._size is None:
            a, b, magnitude = self.a, self.b, (lambda x: abs(self.f(x)))
            if mpmath.isfinite(a) and mpmath.isfinite(b):  # the mean of |f| at a few points: a scale, not a value
                width = b - a
                self._size = abs(width) * mpmath.fsum(magnitude(a + width * k / (PROBES + 1))
                                                      for k in range(1, PROBES + 1)) / PROBES
            else:
                with mpmath.workdps(15):
                    self._size = mpmath.quad(magnitude, [a, b])
        return self._size


def _unit_quad(f, lo, hi, scale):
    """(value, error) of the integral over [lo, hi], computed over [0, 1] with f divided by scale (its size):
    mpmath stops refining once its error estimate is below eps in absolute terms, so that a tiny interval (an
    inner integral near a corner) or a tiny integrand would otherwise keep only its first digits."""
    width = hi - lo
    value, error = mpmath.quad(lambda u: f(lo + width * u) / scale, [0, 1], error=True)
    return value * width * scale, error * abs(width) * scale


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


def compile_at_once(symbols, exprs, **options):
    """sp.lambdify(symbols, exprs, dummify=True, **options), the same function made faster: lambdify's own
    dummify rewrites every expression once per argument (quadratic in a claim's size, a third of the time of
    a proved claim's samples); here each argument becomes a fresh identifier in one rewrite."""
    taken = {str(s) for e in exprs for s in e.atoms(sp.Symbol)}  # bound variables too
    names = (f"_x{n}" for n in count())
    fresh = [sp.Symbol(next(name for name in names if name not in taken)) for _ in symbols]
    renaming = dict(zip(symbols, fresh))
    return sp.lambdify(fresh, [e.xreplace(renaming) for e in exprs], dummify=False, **options)


def compile_mpmath(symbols, exprs):
    """The values of exprs at a point (symbols' values as mpmath numbers), as one compiled function; None where
    lambdify's printer cannot write a node (then evalf evaluates instead)."""
    functions = {"quad": adaptive_quad, "matrix_exp_entry": matrix_exp_entry}
    try:
        return compile_at_once(symbols, exprs, modules=[functions, "mpmath"], printer=NumericPrinter(LAMBDIFY_SETTINGS))
    except Exception:  # whatever lambdify raises on a node it cannot print
        return None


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
        slow = any(e.has(*SLOW_ONLY) for e in self.exprs)
        self._fast = None if slow else compile_mpmath(self.symbols, self.exprs)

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
                    raise InvalidPoint(_reason(exc)) from None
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
            if expr.has(sp.Sum) and _runs_backwards_at(expr, subs):
                raise InvalidPoint("a sum runs backwards here: the point is outside the claim's domain")
            try:
                # Substituted exactly, then evaluated: evalf(subs=...) makes a number of no digits of an exact 0/0
                # (the 1048576 of (1 - x**N)/(1 - x) at x = 1, which refuted a true claim), and does not look
                # inside a limit or the matrix of an exponential.
                if expr.has(sp.Limit):  # substitute, take the limit, then evaluate
                    from harness.numeric.limits import take_limits  # limits.py builds on this module
                    value = take_limits(expr, subs).evalf(dps)
                else:
                    value = expr.xreplace(subs).evalf(dps)
                    if value.has(sp.Sum):  # evalf leaves a sum whose bounds use another's variable: sum it out
                        value = value.replace(lambda e: isinstance(e, sp.Sum), lambda e: e.doit()).evalf(dps)
            except EVALUATION_ERRORS as exc:
                raise InvalidPoint(_reason(exc)) from None
            leftover = value.free_symbols | value.atoms(sp.core.function.AppliedUndef)
            if leftover:
                raise NotNumeric(f"cannot evaluate {expr} numerically: {', '.join(map(str, leftover))} has no value")
            if not value.is_number or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
                raise InvalidPoint(f"no numeric value: {value}")
            try:
                values.append(mpmath.mpmathify(complex(value)) if not value.is_real
                              else mpmath.mpf(sp.Float(value, dps)._mpf_))
            except (TypeError, ValueError) as exc:
                raise InvalidPoint(_reason(exc)) from None
        return values


def _runs_backwards_at(expr, subs):
    """Whether a sum of expr runs backwards at the point, where SymPy's Sum is not the sum as written
    (vocabulary.check_sum_range refuses the sums that may do so anywhere else)."""
    return any(runs_backwards(lo.xreplace(subs), hi.xreplace(subs))
               for s in expr.atoms(sp.Sum) for _, lo, hi in s.limits)


def exact(value):
    """A sample value (int, Fraction or (re, im) pair) as an exact SymPy number."""
    if isinstance(value, tuple):
        return exact(value[0]) + sp.I * exact(value[1])
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, int):
        return sp.Integer(value)
    return sp.Float(mpmath.mpmathify(value), WORKING_DPS)


def close(a, b, rel_tol=REL_TOL, abs_tol=ABS_TOL):
    """|a - b| <= abs_tol + rel_tol * max(|a|, |b|)."""
    return abs(a - b) <= abs_tol + rel_tol * max(abs(a), abs(b))


GUARD_DIGITS = 5        # digits a sum of terms may lose to rounding, beyond the working precision
MAX_DPS = 800           # how far a disagreement is pursued before the point counts as unsettled
STABLE = mpmath.mpf(10) ** -3  # a difference whose leading digits survive a precision raise is real
CERTIFIED_DIGITS = 15   # digits SymPy's strict evalf must get right of a counterexample's difference


class Sides:
    """The pairs lhs_i = rhs_i evaluated term by term (the terms of each side's sum), so that each side
    comes with the size of the terms it is made of: the scale of its rounding error."""

    def __init__(self, pairs, symbols):
        self.pairs, self.symbols = [tuple(sp.sympify(side) for side in pair) for pair in pairs], list(symbols)
        exprs, self.layout = [], []
        for pair in self.pairs:
            sides = []
            for side in pair:
                terms = sp.Add.make_args(side)
                sides.append((len(exprs), len(terms), [t.has(sp.Integral) for t in terms]))
                exprs.extend(terms)
            self.layout.append(sides)
        self.evaluator = Evaluator(exprs, symbols)

    def __call__(self, point, dps=WORKING_DPS):
        """[(lhs, rhs, lhs noise, rhs noise)] at point; raises InvalidPoint where undefined."""
        values = self.evaluator(point, dps)
        with mpmath.workdps(dps):  # the sums at the precision of their terms
            return self._sums(values, dps)

    def _sums(self, values, dps):
        rounding = mpmath.mpf(10) ** (GUARD_DIGITS - dps)
        result = []
        for sides in self.layout:
            side_values = []
            for start, count, integral in sides:
                terms = values[start:start + count]
                noise = max(abs(t) * (QUAD_NOISE if q else rounding) for t, q in zip(terms, integral))
                side_values.append((mpmath.fsum(terms), noise))
            (a, noise_a), (b, noise_b) = side_values
            result.append((a, b, noise_a, noise_b))
        return result

    def certified_difference(self, i, point):
        """lhs_i - rhs_i at point by SymPy's evalf, which raises its working precision until the digits it
        returns are right (strict): None when they cannot be (an exact zero that mpmath computed as a number
        or as 0 through a cancellation deeper than its precision). Only for what evalf evaluates directly: an
        entry of a matrix exponential too, so that C e^B C^-1, whose entry (0, 0) is a sum of two entries of e^B
        that cancel to e^(a+b) inside one term, is not taken for 0 at b = -10^6 (a true claim was refuted)."""
        subs = {s: exact(point[s]) for s in self.symbols}
        difference = self.pairs[i][0] - self.pairs[i][1]
        if difference.has(*SLOW_ONLY, sp.Integral):
            return NotImplemented
        try:
            value = difference.xreplace(subs).evalf(CERTIFIED_DIGITS, strict=True, maxn=2 * MAX_DPS)
        except PrecisionExhausted:
            return None
        except EVALUATION_ERRORS:
            return NotImplemented
        return value if value.is_number else NotImplemented


def agreement(a, b, noise_a, noise_b, rel_tol=REL_TOL, abs_tol=0):
    """'agree', 'disagree' or 'unsure' (the rounding noise of the terms hides the answer).

    The tolerance is relative to the values; beneath it, a difference within the rounding noise of the
    terms is zero only when both sides are (an exact cancellation), never when one side is a clear number."""
    difference, noise = abs(a - b), noise_a + noise_b
    tol = abs_tol + rel_tol * max(abs(a), abs(b))
    if difference > tol + noise:
        return "disagree"
    if noise <= tol or (abs(a) <= noise_a and abs(b) <= noise_b):
        return "agree"
    return "unsure"


def judge(sides, point, rel_tol=REL_TOL, abs_tol=0, dps=WORKING_DPS, max_dps=MAX_DPS):
    """True when every pair agrees at point; (i, (lhs, rhs, lhs noise, rhs noise), dps) for a pair that disagrees
    with digits that stay stable as the precision rises (dps: the precision they settled at); None when the
    digits do not settle by max_dps (not a counterexample). Raises InvalidPoint.

    A difference that shrinks as fast as the precision rises is a rounding residue, not a difference: an
    exact zero computed through a cancellation inside one term (sin^2 + cos^2 - 1 under a limit), whose
    terms are not visible to the noise estimate of its side."""
    previous, previous_dps, shrinks = {}, dps, {}
    while True:
        values = sides(point, dps)
        states = [agreement(*v, rel_tol, abs_tol) for v in values]
        for i, state in enumerate(states):
            shrunk = state == "disagree" and i in previous and residue(values[i], previous[i], dps - previous_dps)
            shrinks[i] = shrinks.get(i, 0) + 1 if shrunk else 0
            if shrinks[i] >= 2:  # twice in a row: a tiny true difference stops shrinking once its digits show
                states[i] = "agree"
        if all(state == "agree" for state in states):
            return True
        for i, state in enumerate(states):
            if state == "disagree" and i in previous and settled(values[i], previous[i]):
                return i, values[i], dps
        previous, previous_dps = {i: values[i] for i, state in enumerate(states) if state == "disagree"}, dps
        if dps >= max_dps:
            return None
        dps = min(max_dps, max(CONFIRM_DPS, 2 * dps))


def residue(now, before, digits):
    """Whether a difference fell by (nearly) the digits the precision rose by: rounding, not a difference."""
    (a, b, _, _), (a0, b0, _, _) = now, before
    return abs(a - b) <= abs(a0 - b0) * mpmath.mpf(10) ** (GUARD_DIGITS - digits)


def settled(now, before):
    """Whether a disagreement (lhs, rhs, lhs noise, rhs noise) keeps its digits from one precision to a higher one.

    The difference alone is not enough: when one side loses all its digits inside a single term (1/det of a
    matrix exponential whose entries cancel), the other side's size dominates the difference, which then looks
    stable. Each side must keep its own leading digits, or be a rounding residue of its terms at both precisions."""
    (a, b, noise_a, noise_b), (a0, b0, noise_a0, noise_b0) = now, before
    if abs((a - b) - (a0 - b0)) > STABLE * abs(a - b):
        return False
    return all(abs(v - v0) <= STABLE * abs(v) or (abs(v) <= noise and abs(v0) <= noise0)
               for v, v0, noise, noise0 in ((a, a0, noise_a, noise_a0), (b, b0, noise_b, noise_b0)))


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
