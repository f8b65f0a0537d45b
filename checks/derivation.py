from harness.language.errors import SpecError
from harness.language.fields import ExprList, written
from harness.language.kinds import Comparison, kind, pairs_of


def validate(claim):
    """One step claims nothing: compared with itself, it would be proved."""
    if len(claim.fields["steps"]) < 2:
        raise SpecError("a derivation needs at least two steps, each claimed equal to the next", field="steps",
                        hint="write the expressions of the chain, or use an identity claim (lhs = rhs)")


def dimensions(claim, d):
    steps = claim.fields["steps"]
    for i in range(len(steps) - 1):
        d.pairs(f"step {i + 1} = step {i + 2}", steps[i], steps[i + 1])


def equalities(claim):
    """Each step and the next."""
    return [(("steps", i), ("steps", i + 1)) for i in range(len(claim.fields["steps"]) - 1)]


@kind("derivation", fields={"steps": ExprList("expressions, each claimed equal to the next")}, validate=validate,
      dimensions=dimensions, equalities=equalities)
def check(claim, engine):
    """A chain of equalities: a verdict per step; the claim fails at its first step that does not hold."""
    steps = claim.fields["steps"]
    texts = claim.raw["steps"]
    comparisons = [Comparison(f"{_short(texts[i])} = {_short(texts[i + 1])}", pairs_of(steps[i], steps[i + 1]))
                   for i in range(len(steps) - 1)]
    return engine.compare(comparisons, what="step")


def _short(text, limit=60):
    text = written(text)
    return text if len(text) <= limit else text[:limit - 3] + "..."
