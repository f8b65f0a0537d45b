import sympy as sp

from checks.symplectic import transformation
from harness.language.errors import SpecError
from harness.language.fields import Choice, Expr, ExprMap
from harness.language.kinds import Comparison, kind

# type -> (old variable it depends on, new variable it depends on, sign of dF/d(old), sign of dF/d(new))
# F1(q,Q): p = dF/dq, P = -dF/dQ;  F2(q,P): p = dF/dq, Q = dF/dP
# F3(p,Q): q = -dF/dp, P = -dF/dQ; F4(p,P): q = -dF/dp, Q = dF/dP
RELATIONS = {"F1": ("q", "Q", 1, -1), "F2": ("q", "P", 1, 1), "F3": ("p", "Q", -1, -1), "F4": ("p", "P", -1, 1)}


def validate(claim):
    transformation(claim)
    _variables(claim)


def _variables(claim):
    """(old variables F depends on, the other old ones, new ones it depends on, the other new ones)."""
    f = claim.fields
    qs, ps = claim.problem.canonical
    Qs, Ps = claim.problem.new_canonical
    old_name, new_name, _, _ = RELATIONS[f["type"]]
    old_vars, other_old = (qs, ps) if old_name == "q" else (ps, qs)
    new_vars, other_new = (Qs, Ps) if new_name == "Q" else (Ps, Qs)
    stray = [str(s) for s in other_old + other_new if f["F"].has(s)]
    if stray:
        raise SpecError(f"an {f['type']} depends on {old_name} and {new_name} only, but F contains {', '.join(stray)}",
                        field="F")
    return old_vars, other_old, new_vars, other_new


def dimensions(claim, d):
    """p = dF/dq and P = -dF/dQ (and the like): F has the dimension of q p, and of Q P."""
    for name, expr in claim.fields["transform"].items():
        d.relation(f"transform.{name} (as declared)", expr, d.named(name))
    action = d.action("q p of each canonical pair", *claim.problem.canonical)
    d.relation("F, q p and Q P", claim.fields["F"], action, d.action("Q P of each new pair", *claim.problem.new_canonical))


@kind("generating-function", needs=("canonical", "new_canonical"), validate=validate, dimensions=dimensions,
      fields={"type": Choice(RELATIONS, description="F1(q,Q), F2(q,P), F3(p,Q) or F4(p,P)"),
              "F": Expr("the generating function"),
              "transform": ExprMap("new variable -> expression in the old canonical variables")})
def check(claim, engine):
    """F of the given type generates the transformation (Goldstein's relations hold on it)."""
    f = claim.fields
    Qs, Ps = claim.problem.new_canonical
    new = dict(zip(Qs + Ps, transformation(claim)))
    old_name, new_name, old_sign, new_sign = RELATIONS[f["type"]]
    old_vars, other_old, new_vars, other_new = _variables(claim)
    on_transformation = {v: new[v] for v in new_vars}
    comparisons = []
    for variables, partners, sign, symbol in ((old_vars, other_old, old_sign, old_name),
                                              (new_vars, other_new, new_sign, new_name)):
        partner_values = [new.get(x, x) for x in partners]
        pairs = [(value, sign * sp.diff(f["F"], v).xreplace(on_transformation))
                 for v, value in zip(variables, partner_values)]
        partner = {"q": "p", "p": "q", "Q": "P", "P": "Q"}[symbol]
        comparisons.append(Comparison(f"{partner} = {'-' if sign < 0 else ''}dF/d{symbol}", pairs))
    return engine.compare(comparisons)
