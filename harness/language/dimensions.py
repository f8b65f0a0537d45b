"""Dimensional analysis, the physicist's first check: every term of a sum, both sides of a claim and the
argument of every sin, exp or log agree in dimension.

A dimension is a product of powers of the base dimensions M, L, T, Q, Theta: `Dimension`, its vector of
rational exponents. (SymPy's sympy.physics.units has the same algebra, but importing it costs `lint`
0.15 s, a third of what linting a file may take, and its operations are slower than this vector's.)
This module says what each node of an expression does to dimensions: one `_of_<Node>` method per node
type, as SymPy's printers have one `_print_<Node>`, and tables for the functions. Zero, and the
infinities that bound an integral, have every dimension (`ANY`).

A problem file opts in with `dimensions: true`; then every symbol, coordinate and generic function
declares one (`dimension: "L/T**2"`, in the expression syntax). A kind relates its fields' dimensions
in its `dimensions` hook (harness/language/kinds.py), on top of the consistency of every expression.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction

import sympy as sp
from sympy.core.function import AppliedUndef

from harness.language import vocabulary
from harness.language.errors import SpecError

BASE_NAMES = ("M", "L", "T", "Q", "Theta")


@dataclass(frozen=True)
class Dimension:
    """M^a L^b T^c Q^d Theta^e: the exponents (a, b, c, d, e), rational numbers."""

    powers: tuple[Fraction, ...] = (Fraction(0),) * len(BASE_NAMES)

    @classmethod
    def base(cls, name) -> Dimension:
        return cls(tuple(Fraction(int(n == name)) for n in BASE_NAMES))

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a + b for a, b in zip(self.powers, other.powers)))

    def __truediv__(self, other: Dimension) -> Dimension:
        return self * other ** -1

    def __rtruediv__(self, one: int) -> Dimension:  # 1/d
        if one != 1:
            return NotImplemented
        return self ** -1

    def __pow__(self, exponent) -> Dimension:
        power = Fraction(int(exponent.p), int(exponent.q)) if isinstance(exponent, sp.Rational) else Fraction(exponent)
        return Dimension(tuple(a * power for a in self.powers))


BASE = {name: Dimension.base(name) for name in BASE_NAMES}
ONE = Dimension()
TIME = BASE["T"]
ENERGY = BASE["M"] * BASE["L"] ** 2 / BASE["T"] ** 2
ANY = None  # the dimension of 0: it agrees with every other
HINT = f"a dimension is a product of powers of {', '.join(BASE)}, or 1: e.g. M*L**2/T**2"
MAX_SHOWN = 80  # characters of a term quoted in a message

# Functions whose value has the dimension of their arguments, which must agree (|x|, max(a, b)).
SAME_AS_ARGUMENTS = (sp.Abs, sp.re, sp.im, sp.conjugate, sp.Max, sp.Min)
# Functions whose arguments must agree with each other, and whose value is a pure number.
NUMBER_OF_LIKE_ARGUMENTS = (sp.atan2, sp.KroneckerDelta, sp.sign)
# Every other function (sin, exp, log, gamma, erf, elliptic_k...) takes and gives pure numbers.


class DimensionError(Exception):
    """Two things that must agree in dimension do not: the message names both and their dimensions."""


@functools.lru_cache(maxsize=1)
def _base_table():
    """The base dimensions as the symbols of a problem: what a declared dimension is written in."""
    from harness.language.symbols import SymbolTable
    return SymbolTable.build({name: "positive" for name in BASE}, [], file=None)


def parse(text, *, where) -> Dimension:
    """A declared dimension, "M*L**2/T**2" or 1, read by the whitelist parser over the base names."""
    from harness.language.parser import ExpressionParser
    table = _base_table()
    try:
        expr = ExpressionParser(table).expression(text)
    except SpecError as exc:
        raise SpecError(f"{text!r} is not a dimension: {exc.problem}", **where, hint=HINT) from None
    base = {table.names[name]: dimension for name, dimension in BASE.items()}
    result = ONE
    for factor in sp.Mul.make_args(expr):
        symbol, exponent = factor.as_base_exp()
        if factor == 1:
            continue
        if symbol not in base or not exponent.is_Rational:
            raise SpecError(f"{text!r} is not a dimension", **where, hint=HINT)
        result *= base[symbol] ** exponent
    return result


def show(dimension) -> str:
    """M L^2/T^2: the base dimensions and their powers, as a physicist writes them."""
    if dimension is ANY:
        return "any dimension (0)"

    def written(sign):
        return " ".join(name if abs(p) == 1 else f"{name}^{abs(p)}" if abs(p).denominator == 1 else f"{name}^({abs(p)})"
                        for name, p in zip(BASE_NAMES, dimension.powers) if p * sign > 0)

    above, below = written(1) or "1", written(-1)
    if not below:
        return above
    return f"{above}/{below}" if " " not in below else f"{above}/({below})"


def same(a, b) -> bool:
    """Whether two dimensions agree (ANY agrees with everything)."""
    return a is ANY or b is ANY or a == b


def dimensionless(d) -> bool:
    return same(d, ONE)


def _shown(expr) -> str:
    text = sp.sstr(expr)
    return text if len(text) <= MAX_SHOWN else text[:MAX_SHOWN] + "..."


class Dimensions:
    """The dimension of each expression of one claim, from its problem's declarations."""

    def __init__(self, table, declared, known=None):
        self.table = table
        self.declared = declared        # name -> Dimension: the problem's symbols, coordinates, functions
        self.known = dict(known or {})  # symbol -> dimension: given names, bound variables, a kind's own names
        self.memo = {}                  # (expression, scope) -> dimension
        self.scope = 0                  # changes with each binding: a bound variable's dimension is its scope's
        self.found = []                 # "label: dimension" of each relation a kind stated

    # what kinds use -----------------------------------------------------------

    def of(self, expr):
        """The dimension of a scalar expression; DimensionError when a part of it is inconsistent."""
        expr = sp.sympify(expr)
        key = (expr, self.scope)
        if key not in self.memo:
            method = next((getattr(self, f"_of_{cls.__name__}") for cls in type(expr).__mro__
                           if hasattr(self, f"_of_{cls.__name__}")), self._of_function)
            self.memo[key] = method(expr)
        return self.memo[key]

    def agree(self, label, *items):
        """Every item (an expression, a matrix of them, or a Dimension) has one dimension; that dimension."""
        found = [(item, self._dimension(item)) for item in _entries(items)]
        first = next(((item, d) for item, d in found if d is not ANY), None)
        for item, d in found:
            if first is not None and not same(d, first[1]):
                raise DimensionError(f"{label}: {_named(*first)}, {_named(item, d)}")
        return first[1] if first else ANY

    def relation(self, label, *items):
        """agree(), for a relation a kind states (label names its fields): the report lists each."""
        try:
            dimension = self.agree(label, *items)
        except DimensionError as exc:
            raise DimensionError(str(exc) if str(exc).startswith(label) else f"{label}: {exc}") from None
        self.found.append(f"{label}: {show(dimension)}")
        return dimension

    def pairs(self, label, lhs, rhs):
        """relation() of lhs and rhs, scalars or matrices of one shape, entry by entry."""
        left, right = list(_entries([lhs])), list(_entries([rhs]))
        if len(left) == 1 or len(left) != len(right):
            return self.relation(label, lhs, rhs)
        for index, (a, b) in enumerate(zip(left, right)):
            self.relation(f"{label}, entry {index + 1}", a, b)
            self.found.pop()
        self.found.append(f"{label}: entry by entry")

    def action(self, label, qs, ps):
        """The dimension of q p, one for every canonical pair: a Poisson bracket divides by it."""
        return self.relation(label, *[q * p for q, p in zip(qs, ps)])

    def declare(self, symbol, dimension):
        """Bind a name to a dimension (a given name, a bound variable, a kind's own name)."""
        self.known[symbol] = dimension
        self.scope += 1

    def named(self, name):
        """The declared dimension of a problem's name (a symbol or a coordinate)."""
        return self.of(self.table.names[name])

    def _dimension(self, item):
        return item if isinstance(item, Dimension) else self.of(item)

    # symbols -------------------------------------------------------------------

    def _of_Symbol(self, symbol):
        if symbol in self.known:
            return self.known[symbol]
        if symbol == self.table.t:
            return TIME
        if symbol in self.table.jet:
            coordinate, order = self.table.jet[symbol]
            if order:
                return self.of(coordinate) / TIME ** order
        if symbol in self.table.declarations:
            return self._declared(symbol.name)
        # A bound variable not bound here, a claim's index: the problem's name of its name, or 1.
        twin = self.table.symbol_named(symbol.name)
        return self.of(twin) if twin is not None and twin != symbol else ONE

    def _declared(self, name):
        if name not in self.declared:
            raise DimensionError(f"{name} has no declared dimension")
        return self.declared[name]

    def _of_AppliedUndef(self, expr):
        for arg in expr.args:
            self.of(arg)
        return self._declared(type(expr).__name__)

    # numbers -------------------------------------------------------------------

    def _of_Number(self, number):
        return ANY if number.is_zero or number.is_infinite else ONE

    def _of_NumberSymbol(self, _):
        return ONE

    def _of_ImaginaryUnit(self, _):
        return ONE

    def _of_ComplexInfinity(self, _):
        return ANY

    # arithmetic ----------------------------------------------------------------

    def _of_Add(self, expr):
        return self.agree("the terms of a sum", *expr.args)

    def _of_Mul(self, expr):
        result = ONE
        for factor in expr.args:
            d = self.of(factor)
            if d is ANY:
                return ANY
            result *= d
        return result

    def _of_Pow(self, expr):
        base, exponent = self.of(expr.base), self.of(expr.exp)
        if not dimensionless(exponent):
            raise DimensionError(f"the exponent of {_shown(expr)} has dimension {show(exponent)}")
        if base is ANY or dimensionless(base):
            return base
        power = expr.exp
        if power.is_Float:
            power = sp.Rational(str(power))
        if not power.is_Rational:
            raise DimensionError(f"{_shown(expr)}: {_shown(expr.base)} has dimension {show(base)}, so its "
                                 f"exponent must be a number, not {_shown(expr.exp)}")
        return base ** power

    # calculus ------------------------------------------------------------------

    def _of_Derivative(self, expr):
        result = self.of(expr.expr)
        for variable, order in expr.variable_count:
            d = self.of(variable)
            if result is ANY or d is ANY:
                return ANY
            result = result / d ** order
        return result

    def _of_Subs(self, expr):
        for variable, point in zip(expr.variables, expr.point):
            if variable in self.known or self.table.symbol_named(variable.name) is not None:
                dimension = self.agree(f"{_shown(point)} put for {variable}", point, self.of(variable))
            else:  # undeclared (subs needs no declaration), or another file's: SymPy takes Subs that differ
                dimension = self.of(point)  # only in their variables' names for equal, and caches the first built
            self.declare(variable, dimension)
        return self.of(expr.expr)

    def _of_Integral(self, expr):
        result = self._bind_limits(expr.limits)
        body = self.of(expr.function)
        if body is ANY or result is ANY:
            return ANY
        return body * result

    def _bind_limits(self, limits):
        """Bind each variable of an integral to the dimension of its bounds; the product of those. SymPy
        lists the innermost first, whose bounds may use the outer variables: those are bound first."""
        product = ONE
        for limit in reversed(limits):
            variable, bounds = limit[0], limit[1:]
            d = self.agree(f"the bounds of {variable}", *bounds) if bounds else ANY
            if d is ANY:
                d = self.of(variable)
            self.declare(variable, d)
            product *= d
        return product

    def _of_Sum(self, expr):
        for limit in expr.limits:
            self.declare(limit[0], ONE)
            for bound in limit[1:]:
                self.agree(f"the bounds of {limit[0]}", bound, ONE)
        return self.of(expr.function)

    def _of_Limit(self, expr):
        body, variable, point = expr.args[:3]
        d = self.of(point)
        self.declare(variable, d if d is not ANY else self.of(variable))
        return self.of(body)

    def _of_NSolve(self, expr):
        lam, guess = expr.args
        (variable,) = lam.signature
        self.declare(variable, self.of(guess))
        self.of(lam.expr)
        return self.known[variable]

    # conditions and choices ----------------------------------------------------

    def _of_Relational(self, expr):
        self.agree(f"the two sides of {_shown(expr)}", expr.lhs, expr.rhs)
        return ONE

    def _of_BooleanFunction(self, expr):
        for arg in expr.args:
            self.of(arg)
        return ONE

    def _of_BooleanAtom(self, _):
        return ONE

    def _of_Piecewise(self, expr):
        for _, condition in expr.args:
            self.of(condition)
        return self.agree("the branches of a piecewise expression", *(value for value, _ in expr.args))

    # functions -----------------------------------------------------------------

    def _of_function(self, expr):
        """A function of the vocabulary: the tables above decide; otherwise it takes pure numbers."""
        if isinstance(expr, SAME_AS_ARGUMENTS):
            return self.agree(f"the arguments of {type(expr).__name__}", *expr.args)
        if isinstance(expr, NUMBER_OF_LIKE_ARGUMENTS):
            self.agree(f"the arguments of {type(expr).__name__}", *expr.args)
            return ONE
        if isinstance(expr, vocabulary.MatrixExpEntry):
            self.agree("the entries of a matrix exponential", *expr.args[0], ONE)
            return ONE
        for arg in expr.args:
            d = self.of(arg)
            if not dimensionless(d):
                raise DimensionError(f"the argument of {type(expr).__name__} must be a pure number: "
                                     f"{_named(arg, d)}")
        return ONE


def _named(item, dimension) -> str:
    if isinstance(item, Dimension):
        return f"{show(dimension)} is expected"
    return f"{_shown(item)} has {show(dimension)}"


def _entries(items):
    """The scalars of items: matrices and lists give their entries."""
    for item in items:
        if isinstance(item, sp.MatrixBase):
            yield from item
        elif isinstance(item, (list, tuple)):
            yield from _entries(item)
        else:
            yield item


class GivenName(sp.Symbol):
    """A given name kept as a name, for the dimension check: the claim as written, whose numbers may be
    quantities in the text's units (g = 9.81 has the dimension declared for g)."""


def check_claim(claim) -> dict | None:
    """{"consistent": bool, "detail": str} for a claim of a file that declares dimensions, else None."""
    problem = claim.problem
    if problem.dimensions is None:
        return None
    from harness.language.kinds import all_kinds
    d = Dimensions(problem.table, problem.dimensions)
    try:
        view = _as_written(claim, d)
        # Each expression on its own, then the kind's relations; an expression with the kind's own names
        # (multipliers) after them, as the kind gives those names their dimensions.
        own = {s for s in view.names.values() if isinstance(s, sp.Basic)}
        later = []
        for label, value in _expressions(view.fields):
            if own & _free_symbols(value):
                later.append((label, value))
            else:
                _consistent(d, label, value)
        hook = all_kinds()[claim.kind].dimensions
        if hook is not None:
            hook(view, d)
        for label, value in later:
            _consistent(d, label, value)
        for i, condition in enumerate(view.where):
            d.relation(f"where[{i + 1}]", condition)
            d.found.pop()
    except DimensionError as exc:
        return {"consistent": False, "detail": str(exc)}
    return {"consistent": True, "detail": "; ".join(d.found)}


def _consistent(d, label, value):
    """Each entry of value consistent in itself (the entries of a matrix may differ: a mass matrix's do);
    an equation (lhs, rhs) also has two sides that agree."""
    if isinstance(value, tuple):
        lhs, rhs = value
        _consistent(d, f"{label} (lhs)", lhs)
        _consistent(d, f"{label} (rhs)", rhs)
        try:
            d.agree("the two sides", lhs, rhs)
        except DimensionError as exc:
            raise DimensionError(f"{label}: {exc}") from None
        return
    entries = list(_entries([value]))
    for index, entry in enumerate(entries):
        where = f"{label}, entry {index + 1}" if len(entries) > 1 else label
        try:
            d.of(entry)
        except DimensionError as exc:
            raise DimensionError(f"{where}: {exc}") from None


def _as_written(claim, d):
    """The claim with its given names kept (bound to their dimensions), when it has any."""
    if not claim.raw.get("given"):
        return claim
    from harness.language.spec import reparsed

    def bind(name, value):
        if isinstance(value, sp.MatrixBase):
            return value
        dimension = d.agree(f"given {name}", value)
        if name in d.declared and value.free_symbols and not same(dimension, d.declared[name]):
            raise DimensionError(f"given {name}: its value {_named(value, dimension)}, and {name} is declared "
                                 f"{show(d.declared[name])}")
        flags = {flag: True for flag in ("integer", "positive", "nonnegative", "nonzero", "real")
                 if getattr(value, f"is_{flag}") is True}
        symbol = GivenName(name, **flags)
        d.declare(symbol, d.declared.get(name, dimension))
        return symbol

    try:
        return reparsed(claim, bind)
    except SpecError:  # a given used where only its value will do (eye(n)): check the claim as parsed
        return claim


def _free_symbols(value):
    return set().union(*(side.free_symbols for side in value)) if isinstance(value, tuple) else value.free_symbols


def _expressions(value, label=""):
    """(label, expression) of every expression in a claim's parsed fields: lists and maps give their items."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield from _expressions(item, f"{label}.{key}" if label else str(key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _expressions(item, f"{label}[{i + 1}]")
    elif isinstance(value, (sp.Basic, sp.MatrixBase)) or (isinstance(value, tuple) and len(value) == 2):
        yield label, value  # an expression, a matrix, or an equation (lhs, rhs)
