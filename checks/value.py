import mpmath

from harness.language.fields import Expr, Number
from harness.language.kinds import kind
from harness.language.verdicts import Outcome


def dimensions(claim, d):
    """A value written as a bare number is a quantity in the text's units; a value with names agrees with expr."""
    expr, value = claim.fields["expr"], claim.fields["value"]
    if value.free_symbols:
        d.relation("expr = value", expr, value)
    else:
        d.relation("expr", expr)


def equalities(claim):
    return [("expr", "value")]


@kind("value", dimensions=dimensions, equalities=equalities,
      fields={"expr": Expr("the expression whose value is claimed; every symbol fixed by 'given'"),
              "value": Expr("the claimed value"),
              "tolerance": Number("relative tolerance (default 1e-9)", required=False),
              "abs_tolerance": Number("absolute tolerance, instead of a relative one", required=False)})
def check(claim, engine):
    """A numeric answer: expr evaluated at 50 digits is within the tolerance of the claimed value."""
    f = claim.fields
    rel = f["tolerance"] if f["tolerance"] is not None else (0 if f["abs_tolerance"] is not None else 1e-9)
    absolute = f["abs_tolerance"] or 0
    part = engine.value("value", f["expr"], f["value"], mpmath.mpf(str(rel)), mpmath.mpf(str(absolute)))
    return Outcome.of_parts([part])
