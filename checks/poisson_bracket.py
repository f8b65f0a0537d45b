from harness.language.dimensions import ANY
from harness.language.fields import Expr
from harness.language.kinds import Comparison, kind
from harness.language.vocabulary import poisson_bracket


def dimensions(claim, d):
    """[f, g] has the dimension [f][g]/[q p]."""
    f = claim.fields
    action = d.action("q p of each canonical pair", *claim.problem.canonical)
    sides = [d.of(f["f"]), d.of(f["g"]), action]
    if ANY not in sides:
        d.relation("[f, g] = equals", sides[0] * sides[1] / action, f["equals"])


@kind("poisson-bracket", needs=("canonical",), dimensions=dimensions,
      fields={"f": Expr("first function of the canonical variables"),
              "g": Expr("second function"),
              "equals": Expr("the claimed value of [f, g]")})
def check(claim, engine):
    """[f, g] in the problem's canonical variables equals the claimed expression."""
    f = claim.fields
    bracket = poisson_bracket(f["f"], f["g"], *claim.problem.canonical)
    return engine.compare([Comparison("[f, g] = equals", [(bracket, f["equals"])])])
