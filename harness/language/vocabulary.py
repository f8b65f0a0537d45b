"""The functions and constants an expression may use, and nothing else.

Each entry maps a spec name to (SymPy callable, allowed argument counts).
The mechanics operators PB, Dt and EL need the problem's context, so they are
methods of Mechanics, bound per problem.
"""

from __future__ import annotations

import functools

import mpmath
import sympy as sp

from harness.language.errors import SpecError

CONSTANTS = {"pi": sp.pi, "E": sp.E, "I": sp.I, "oo": sp.oo}
# det and inv expand at parse time (Berkowitz, and the adjugate's n^2 minors): their cost grows fast with
# the size of a matrix of symbols (inv of 5x5 takes 1 s, of 8x8 45 s). The library needs 2x2.
MAX_DET_SIZE = 6
MAX_INV_SIZE = 4


def _exp(x):
    if not isinstance(x, sp.MatrixBase):
        return sp.exp(x)
    if not x.is_square:
        raise SpecError(f"exp() of a matrix needs a square matrix, got {x.shape[0]}x{x.shape[1]}")
    m = sp.ImmutableMatrix(x)
    return sp.Matrix(*m.shape, lambda i, j: MatrixExpEntry(m, i, j))


@functools.lru_cache(maxsize=64)
def _matrix_exp(m):
    return sp.ImmutableMatrix(m.exp())


class MatrixExpEntry(sp.Function):
    """Entry (i, j) of exp(M), left unevaluated until a backend or a sample point asks for it.

    The exponential of a symbolic matrix goes through its eigenvalues and can take minutes: done at
    parse time, it would hang `lint`, outside every time limit. The SymPy backend evaluates it with
    doit, under its limits; a sample point takes mpmath's expm of the numeric matrix.
    """

    nargs = 3  # (ImmutableMatrix, i, j)

    def doit(self, **hints):
        m, i, j = self.args
        if hints.get("deep", True):
            m = m.doit(**hints)
        return _matrix_exp(m)[int(i), int(j)]

    def _eval_derivative(self, s):
        return sp.diff(self.doit(), s)

    def _eval_evalf(self, prec):
        m, i, j = self.args
        if m.free_symbols:
            return None
        prec = 128 * (prec // 128 + 2)  # evalf raises the precision step by step: let the steps share one expm
        with mpmath.workprec(prec):
            rows = tuple(tuple(sp.N(e, mpmath.mp.dps)._to_mpmath(prec) for e in row) for row in m.tolist())
        return sp.Expr._from_mpmath(numeric_matrix_exp(rows, prec)[int(i), int(j)], prec)


@functools.lru_cache(maxsize=16)  # the n^2 entries of one exponential at one point: one expm
def numeric_matrix_exp(rows, prec):
    """mpmath's expm of a matrix of numbers (a tuple of rows), at `prec` bits."""
    with mpmath.workprec(prec):
        return mpmath.expm(mpmath.matrix([list(row) for row in rows]))


class IndexDelta(sp.KroneckerDelta):
    """The Kronecker delta of a spec: SymPy's, but delta(i, j)**2 stays a square. SymPy writes it delta(i, j),
    which hides the repeated indices of delta(i, j)*delta(i, j) (a sum over i and j, 3) from Einstein's
    rule: the claim was refused for "different free indices"."""

    def _eval_power(self, exponent):
        return None

    def _sympystr(self, printer):  # a message shows the name the spec wrote
        return "delta({}, {})".format(*map(printer._print, self.args))


def _matrix_only(name, method):
    def apply(m):
        if not isinstance(m, sp.MatrixBase):
            raise SpecError(f"{name}() needs a matrix, got {m}")
        bound = {"det": MAX_DET_SIZE, "adjugate_over_det": MAX_INV_SIZE}.get(method)
        if bound is not None and max(m.shape) > bound:
            raise SpecError(f"{name}() of a {m.rows}x{m.cols} matrix is refused (at most {bound}x{bound}: too costly)")
        if method == "adjugate_over_det":  # no Gaussian elimination with zero tests at parse time
            if not m.is_square:
                raise SpecError(f"inv() needs a square matrix, got {m.shape[0]}x{m.shape[1]}")
            return m.adjugate() / m.det(method="berkowitz")
        return getattr(m, method)()
    return apply


def _vector_pair(name, op):
    def apply(a, b):
        if not (isinstance(a, sp.MatrixBase) and isinstance(b, sp.MatrixBase)):
            raise SpecError(f"{name}() needs two vectors such as [x, y, z]")
        if name == "cross" and (len(a) != 3 or len(b) != 3):
            raise SpecError("cross() needs two 3-vectors")
        if len(a) != len(b):
            raise SpecError(f"{name}() needs vectors of equal length")
        return op(sp.Matrix(a).reshape(len(a), 1), sp.Matrix(b).reshape(len(b), 1))
    return apply


def _eye(n):
    if not (isinstance(n, sp.Integer) and 1 <= n <= 12):
        raise SpecError("eye(n) needs an integer n between 1 and 12")
    return sp.eye(int(n))


def _bounded_integer_function(function, limit=1000):
    def apply(*args):
        for a in args:
            if a.is_Number and abs(a) > limit:
                raise SpecError(f"{function.__name__}() of a number over {limit} is refused (too costly)")
        return function(*args)
    return apply


FUNCTIONS = {
    "sqrt": (sp.sqrt, {1}),
    "exp": (_exp, {1}),
    "log": (sp.log, {1, 2}),
    "sin": (sp.sin, {1}), "cos": (sp.cos, {1}), "tan": (sp.tan, {1}),
    "cot": (sp.cot, {1}), "sec": (sp.sec, {1}), "csc": (sp.csc, {1}),
    "asin": (sp.asin, {1}), "acos": (sp.acos, {1}), "atan": (sp.atan, {1}),
    "atan2": (sp.atan2, {2}),
    "sinh": (sp.sinh, {1}), "cosh": (sp.cosh, {1}), "tanh": (sp.tanh, {1}),
    "coth": (sp.coth, {1}), "asinh": (sp.asinh, {1}), "acosh": (sp.acosh, {1}),
    "atanh": (sp.atanh, {1}),
    "Abs": (sp.Abs, {1}), "sign": (sp.sign, {1}),
    "re": (sp.re, {1}), "im": (sp.im, {1}), "conjugate": (sp.conjugate, {1}),
    "gamma": (_bounded_integer_function(sp.gamma), {1}),  # gamma(n) is evaluated as (n - 1)!
    "factorial": (_bounded_integer_function(sp.factorial), {1}),
    "binomial": (_bounded_integer_function(sp.binomial), {2}),
    "erf": (sp.erf, {1}),
    "elliptic_k": (sp.elliptic_k, {1}),
    "elliptic_e": (sp.elliptic_e, {1, 2}),
    "Matrix": (lambda m: sp.Matrix(m), {1}),
    "transpose": (_matrix_only("transpose", "transpose"), {1}),
    "det": (_matrix_only("det", "det"), {1}),
    "inv": (_matrix_only("inv", "adjugate_over_det"), {1}),
    "eye": (_eye, {1}),
    "dot": (_vector_pair("dot", lambda a, b: a.dot(b)), {2}),
    "cross": (_vector_pair("cross", lambda a, b: a.cross(b)), {2}),
    "eps": (sp.LeviCivita, {2, 3, 4, 5, 6}),
    "delta": (lambda i, j: IndexDelta(i, j, evaluate=i != j), {2}),  # delta(i, i) is a trace
}


SUM_HINT = ("a sum runs over the integers from its lower bound up to its upper one: declare the symbols of "
            "its bounds integer (n: {integer: true}), and nonnegative where the range needs it")


def check_sum_range(limits, is_outer):
    """A SpecError when a Sum with these (variable, lo, hi) limits has no meaning as written.

    A sum runs over the integers lo <= n <= hi: its bounds are integers (or oo), and hi >= lo - 1 (at
    hi = lo - 1 it is the empty sum). SymPy's Sum follows Karr's convention instead, which gives a real
    bound, or a range that runs backwards, a value of its own (Sum(1, (k, 1, -3)) is -3, not the empty 0):
    both backends and evalf would then prove a claim that is false as written. A range that runs backwards
    at a sample point puts the point outside the claim's domain (evaluation.py); a range whose bounds use
    the variable of an enclosing sum (is_outer(symbol)) must not run backwards for any of its values.
    """
    for variable, lo, hi in limits:
        for bound in (lo, hi):
            if bound not in (sp.oo, -sp.oo) and bound.is_integer is not True:
                raise SpecError(f"the bounds of a sum are integers, and {bound} is not known to be one", hint=SUM_HINT)
        backwards = runs_backwards(lo, hi)
        outer = sorted((s for s in lo.free_symbols | hi.free_symbols if is_outer(s)), key=str)
        if backwards or (outer and backwards is not False):
            some = f" for some values of {', '.join(map(str, outer))}" if not backwards else ""
            raise SpecError(f"the sum over {variable} from {lo} to {hi} runs backwards{some}", hint=SUM_HINT)


def runs_backwards(lo, hi):
    """Whether a sum from lo to hi runs backwards (hi < lo - 1): True, False, or None when unknown."""
    return (hi - lo + 1).is_extended_negative


# Parsed by the parser itself, because they bind a variable or take a literal.
SPECIAL_FORMS = ("diff", "integrate", "Sum", "limit", "nsolve", "subs")
MECHANICS = ("PB", "Dt", "EL")
ALL_NAMES = sorted(set(CONSTANTS) | set(FUNCTIONS) | set(SPECIAL_FORMS) | set(MECHANICS))


class NSolve(sp.Function):
    """A root of equation(x) = 0 near a guess, found only when evaluated numerically."""

    nargs = 2  # (Lambda(x, equation), guess)

    @property
    def free_symbols(self):
        return self.args[0].free_symbols | self.args[1].free_symbols

    def _eval_evalf(self, prec):
        lam, guess = self.args
        (x,), equation = lam.signature, lam.expr
        dps = max(15, int(prec * 0.30103) + 5)
        return sp.Float(sp.nsolve(equation, x, guess.evalf(dps), prec=dps), dps)


class Mechanics:
    """PB, Dt and EL, bound to one problem's canonical variables and coordinates."""

    def __init__(self, table, canonical):
        self.table = table
        self.canonical = canonical  # (list of q objects, list of p objects) or None

    def PB(self, f, g):
        if self.canonical is None:
            raise SpecError("PB() needs the problem's 'canonical' variables", hint="add canonical: {q: [...], p: [...]}")
        return poisson_bracket(f, g, *self.canonical, diff=lazy_diff)

    def Dt(self, f):
        return total_derivative(f, self.table, diff=lazy_diff)

    def EL(self, lagrangian, q):
        if q not in self.table.coordinates.values():
            raise SpecError(f"EL(L, q) needs a coordinate as q, got {q}", hint="list it under 'coordinates'")
        return euler_lagrange(lagrangian, q, self.table, diff=lazy_diff)


def lazy_diff(f, x, n=1):
    """d^n f/dx^n left unevaluated: parsing builds the claim, the worker does the calculus.

    Evaluating derivatives (and inverses) while loading would make `lint` do the costly part
    of every check, outside any time limit.
    """
    if isinstance(f, sp.MatrixBase):
        return f.applyfunc(lambda e: lazy_diff(e, x, n))
    if n == 0:
        return f
    if not f.has(x):
        return sp.Integer(0)
    return sp.Derivative(f, (x, n))


def total_derivative(f, table, diff=sp.diff):
    """Dt f = df/dt + sum over the jet symbols s in f of df/ds times the next derivative of s."""
    if isinstance(f, sp.MatrixBase):
        return f.applyfunc(lambda e: total_derivative(e, table, diff))
    jet = sorted(f.free_symbols & set(table.jet), key=lambda s: (s.name, table.jet[s][1]))
    return sp.Add(diff(f, table.t), *[diff(f, s) * table.next_derivative(s) for s in jet])


def poisson_bracket(f, g, qs, ps, diff=sp.diff):
    """[f, g] = sum_i df/dq_i dg/dp_i - df/dp_i dg/dq_i."""
    if isinstance(f, sp.MatrixBase) or isinstance(g, sp.MatrixBase):
        raise SpecError("PB() takes scalar functions")
    return sp.Add(*[diff(f, q) * diff(g, p) - diff(f, p) * diff(g, q) for q, p in zip(qs, ps)])


def euler_lagrange(lagrangian, q, table, diff=sp.diff):
    """d/dt dL/dq' - dL/dq, extended to Lagrangians with higher derivatives.

    For L(q, q', q'', ...) this is sum_n (-1)^(n+1) d^n/dt^n dL/dq^(n) - dL/dq,
    which for second derivatives is minus d2/dt2 dL/dq'' + ... : the same equation.
    """
    orders = [table.jet[s][1] for s in lagrangian.free_symbols if s in table.jet and table.jet[s][0] == q]
    terms = []
    for n in range(1, max(orders + [1]) + 1):
        term = diff(lagrangian, table.jet_symbol(q, n))
        for _ in range(n):
            term = total_derivative(term, table, diff)
        terms.append((-1) ** (n + 1) * term)
    return sp.Add(*terms) - diff(lagrangian, q)
