from harness.language.fields import Expr
from harness.language.kinds import Comparison, kind
from harness.language.vocabulary import poisson_bracket


@kind("poisson-bracket", needs=("canonical",),
      fields={"f": Expr("first function of the canonical variables"),
              "g": Expr("second function"),
              "equals": Expr("the claimed value of [f, g]")})
def check(claim, engine):
    """[f, g] in the problem's canonical variables equals the claimed expression."""
    f = claim.fields
    bracket = poisson_bracket(f["f"], f["g"], *claim.problem.canonical)
    return engine.compare([Comparison("[f, g] = equals", [(bracket, f["equals"])])])
