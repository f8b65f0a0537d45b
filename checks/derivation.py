from harness.language.fields import ExprList
from harness.language.kinds import Comparison, kind, pairs_of


@kind("derivation", fields={"steps": ExprList("expressions, each claimed equal to the next")})
def check(claim, engine):
    """A chain of equalities: a verdict per step; the claim fails at its first step that does not hold."""
    steps = claim.fields["steps"]
    texts = claim.raw["steps"]
    comparisons = [Comparison(f"{_short(texts[i])} = {_short(texts[i + 1])}", pairs_of(steps[i], steps[i + 1]))
                   for i in range(len(steps) - 1)]
    if not comparisons:
        return engine.compare([Comparison("single step", [(steps[0], steps[0])])])
    return engine.compare(comparisons, what="step")


def _short(text, limit=60):
    text = str(text)
    return text if len(text) <= limit else text[:limit - 3] + "..."
