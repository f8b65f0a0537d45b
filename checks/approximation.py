"""lhs approximates rhs to a stated order in a small parameter: a truncated Taylor series, a small-angle step.

The claim `lhs ~ rhs to order n in x about a` says that lhs - rhs = O((x - a)^(n+1)). It is checked through
the Taylor coefficients of the difference: c_k = (1/k!) d^k/dx^k (lhs - rhs) at x = a must vanish for every
k = 0..n, identically in the other symbols. Each order is one part, an equality the engine decides (both
backends, and sampling of the coefficient over the other symbols, which names the values where it is not 0).
A coefficient is the value of the derivative at the point, or its limit there when a side is singular at the
point by itself (ln(mf/me) at me = 0, whose difference with ln((me + mf)/me) is not). Vanishing coefficients
bound the difference by (x - a)^(n+1) only when its derivative of order n + 1 stays finite near the point
(x^(3/2) has c_0 = c_1 = 0 and is not O(x^2)), so a last part shows that coefficient finite; the claim says
nothing about its value (sin x ~ x holds to order 2, whose x^3 coefficient is -1/6).
"""

import sympy as sp

from harness.language.errors import SpecError
from harness.language.fields import Expr, Field
from harness.language.kinds import Comparison, kind
from harness.language.symbols import NAME_SCHEMA
from harness.language.verdicts import HOLDS, Outcome, Part, Verdict
from harness.limits import StrategyTimeout, time_limit

MAX_ORDER = 10          # an expansion to order 10 differentiates 11 times: beyond it a spec is refused
REMAINDER_SECONDS = 5.0  # CPU seconds for the limit that shows the coefficient of order n + 1 finite
REWRITE_SECONDS = 2.0    # CPU seconds for rewriting a difference whose sides are singular at the point
SINGULAR = (sp.nan, sp.zoo, sp.oo, sp.S.NegativeInfinity, sp.DiracDelta, sp.Heaviside, sp.AccumBounds)
SHOWN = 80              # characters of a coefficient shown in a detail


class SmallName(Field):
    """The name of a declared real symbol or coordinate."""

    schema_fragment = NAME_SCHEMA


class Order(Field):
    """The order through which the two sides agree."""

    schema_fragment = {"type": "integer", "minimum": 0, "maximum": MAX_ORDER}


def small_symbol(claim):
    """The symbol of `small`, checked: a declared real symbol or coordinate that the sides depend on."""
    name, table = claim.fields["small"], claim.problem.table
    symbol = table.symbol_named(name)
    if symbol is None or name in (claim.raw.get("given") or {}):
        raise SpecError(f"small names {name!r}, which is not a declared symbol or coordinate", field="small",
                        hint=f"declare it under 'symbols' (e.g. {name}: real)")
    if table.declarations[symbol].domain in ("integer", "complex"):
        raise SpecError(f"{name} is declared {table.declarations[symbol].domain}: a small parameter must be real",
                        field="small", hint=f"declare it real (e.g. {name}: real, or positive)")
    lhs, rhs = claim.fields["lhs"], claim.fields["rhs"]
    if symbol not in lhs.free_symbols | rhs.free_symbols:
        raise SpecError(f"neither side depends on {name}, so the approximation claims nothing", field="small",
                        hint="name the parameter the expansion is in")
    at = claim.fields["at"]
    if at is not None and symbol in at.free_symbols:
        raise SpecError(f"the point {name} tends to depends on {name}", field="at")
    if at is not None and at.has(sp.oo, sp.S.NegativeInfinity, sp.zoo):
        raise SpecError("a Taylor expansion is about a finite point", field="at",
                        hint=f"for large {name}, expand in a small parameter such as 1/{name}")
    return symbol


def validate(claim):
    small_symbol(claim)


def dimensions(claim, d):
    d.relation("lhs ~ rhs", claim.fields["lhs"], claim.fields["rhs"])
    if claim.fields["at"] is not None:
        d.relation(f"{claim.fields['small']} -> at", d.named(claim.fields["small"]), claim.fields["at"])


def equalities(claim):
    """An approximation whose two sides are one expression approximates nothing."""
    return [("lhs", "rhs")]


@kind("approximation", validate=validate, dimensions=dimensions, equalities=equalities,
      fields={"lhs": Expr("the exact expression"),
              "rhs": Expr("its approximation"),
              "small": SmallName("the small parameter: a declared real symbol or coordinate"),
              "order": Order("n: lhs - rhs = O((small - at)^(n+1)), 0 to 10"),
              "at": Expr("the point the small parameter tends to (default 0)", required=False)})
def check(claim, engine):
    """lhs - rhs = O((small - at)^(order+1)): its Taylor coefficients in small about at vanish through order."""
    x, order = small_symbol(claim), claim.fields["order"]
    at = claim.fields["at"] if claim.fields["at"] is not None else sp.Integer(0)
    point = Point(x, at)
    lhs = _scaled_derivatives(engine.jet(claim.fields["lhs"]), x, order, engine)
    rhs = _scaled_derivatives(engine.jet(claim.fields["rhs"]), x, order, engine)
    try:
        comparisons = [Comparison(f"coefficient of {point.power(k)}", [point.coefficients(left, right, k)])
                       for k, (left, right) in enumerate(zip(lhs[:-1], rhs[:-1]))]
    except NotSmooth as exc:
        return Outcome.of_parts([Part(f"coefficient of {point.power(exc.order)}", Verdict.INCONCLUSIVE, str(exc))])
    outcome = engine.compare(comparisons)
    if outcome.verdict not in HOLDS:
        return outcome
    return Outcome.of_parts([*outcome.parts, point.remainder(lhs[-1] - rhs[-1], order + 1)])


def _scaled_derivatives(expr, x, order, engine):
    """[d^k expr/dx^k / k! for k = 0..order + 1], each in the engine's time form (derivatives carried out)."""
    found = [expr]
    for k in range(1, order + 2):
        found.append(engine.jet(sp.diff(found[-1], x)) / k)
    return found


class NotSmooth(Exception):
    """The difference is not differentiable at the point (|x| at 0): its Taylor coefficients decide nothing."""

    def __init__(self, point, order):
        super().__init__(f"lhs - rhs has no derivative of order {order} at {point.x} = {point.at} (a sign or "
                         "an absolute value whose argument vanishes there): the Taylor coefficients decide nothing")
        self.order = order


class Point:
    """x tending to at: the coefficients of expressions in x there."""

    def __init__(self, x, at):
        self.x, self.at = x, at
        self.direction = "+-"  # the side x comes from: above, for a positive parameter tending to 0
        if at.is_zero and x.is_nonnegative:
            self.direction = "+"
        elif at.is_zero and x.is_nonpositive:
            self.direction = "-"

    def power(self, k):
        base = str(self.x) if self.at.is_zero else f"({self.x} - {self.at})"
        return base if k == 1 else f"{base}^{k}"

    def coefficients(self, lhs, rhs, order=None):
        """The pair that says one coefficient of lhs - rhs vanishes: each side's value at the point, or where a
        side is singular there, the value of their difference (its limit, when no rewriting removes the pole)."""
        left, right = self.value(lhs), self.value(rhs)
        if left is not None and right is not None:
            return left, right
        difference = lhs - rhs
        value = self.rewritten_value(difference)
        if value is None:
            self.smooth(difference, order)
            value = sp.Limit(difference, self.x, self.at, self.direction)
        return value, sp.Integer(0)

    def value(self, expr):
        """expr at the point by substitution, or None where that gives no finite value."""
        try:
            value = expr.subs(self.x, self.at)
        except Exception:  # SymPy's own errors of evaluation: no value, as at a pole
            return None
        return None if value.has(*SINGULAR) else value

    def rewritten_value(self, expr):
        """The value at the point of expr, or of expr with its logarithms split or its fractions combined
        (ln((me + mf)/me) - ln(mf/me), infinite term by term at me = 0, is ln(me + mf) - ln(mf)); else None."""
        value = self.value(expr)
        try:
            with time_limit(REWRITE_SECONDS):
                for rewrite in (sp.expand_log, lambda e: sp.cancel(sp.together(e))):
                    if value is None:
                        value = self.value(rewrite(expr))
        except StrategyTimeout:
            pass
        except Exception:  # a rewriting SymPy cannot do leaves the limit to decide
            pass
        return value

    def smooth(self, expr, order):
        """Raise NotSmooth when expr at the point is a delta function: the derivative of a sign there."""
        try:
            at_point = expr.subs(self.x, self.at)
        except Exception:
            return
        if at_point.has(sp.DiracDelta, sp.Heaviside):
            raise NotSmooth(self, order)

    def remainder(self, expr, n):
        """The part that shows the coefficient of order n finite, so that the difference is O((x - at)^n)."""
        label, power = f"remainder O({self.power(n)})", self.power(n)
        value, how = self.rewritten_value(expr), "at the point"
        try:
            if value is None:
                self.smooth(expr, n)
                how = "its limit"
                with time_limit(REMAINDER_SECONDS):
                    value = sp.limit(expr, self.x, self.at, self.direction)
        except NotSmooth as exc:
            return Part(label, Verdict.INCONCLUSIVE, str(exc))
        except StrategyTimeout:
            value = None
        except Exception:  # a limit SymPy cannot take decides nothing
            value = None
        if value is None or value.has(*SINGULAR, sp.Limit):
            shown = "could not be found finite" if value is None else f"is {_short(value)}"
            return Part(label, Verdict.INCONCLUSIVE,
                        f"the coefficient of {power} {shown}: without a finite derivative of order {n} at "
                        f"{self.x} = {self.at}, vanishing coefficients through order {n - 1} do not bound the "
                        f"difference by {power}")
        return Part(label, Verdict.PROVED, f"the coefficient of {power} is finite ({how}: {_short(value)})")


def _short(value):
    text = sp.sstr(value)
    return text if len(text) <= SHOWN else text[:SHOWN - 3] + "..."
