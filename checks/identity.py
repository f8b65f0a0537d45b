from harness.language.fields import ExprArray
from harness.language.kinds import Comparison, kind, pairs_of


def dimensions(claim, d):
    d.pairs("lhs = rhs", claim.fields["lhs"], claim.fields["rhs"])


def equalities(claim):
    return [("lhs", "rhs")]


@kind("identity", dimensions=dimensions, equalities=equalities,
      fields={"lhs": ExprArray("left-hand side: scalar, vector or matrix"),
              "rhs": ExprArray("right-hand side, of the same shape")})
def check(claim, engine):
    """lhs = rhs for every value of the symbols (scalars, or vectors and matrices entry by entry)."""
    return engine.compare([Comparison("lhs = rhs", pairs_of(claim.fields["lhs"], claim.fields["rhs"]))])
