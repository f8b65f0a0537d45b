import sympy as sp

from harness.language.errors import SpecError
from harness.language.fields import ExprMap
from harness.language.kinds import Comparison, kind, pairs_of


def transformation(claim):
    """The new variables (Q..., P...) as expressions in the old ones, in new_canonical order."""
    transform = claim.fields["transform"]
    new_q, new_p = claim.problem.new_canonical
    names = [str(s) for s in new_q + new_p]
    missing = [n for n in names if n not in transform]
    extra = [n for n in transform if n not in names]
    if missing or extra:
        problem = f"missing {', '.join(missing)}" if missing else f"{', '.join(extra)} not in new_canonical"
        raise SpecError(f"transform must give every new variable: {problem}", field="transform",
                        hint=f"new_canonical lists {', '.join(names)}")
    return [transform[n] for n in names]


def symplectic_matrix(n):
    return sp.Matrix(sp.BlockMatrix([[sp.zeros(n), sp.eye(n)], [-sp.eye(n), sp.zeros(n)]]))


def dimensions(claim, d):
    """Each new variable has its declared dimension, and M^T J M = J needs [Q P] = [q p]."""
    for name, expr in claim.fields["transform"].items():
        d.relation(f"transform.{name} (as declared)", expr, d.named(name))
    d.relation("q p and Q P", d.action("q p of each canonical pair", *claim.problem.canonical),
               d.action("Q P of each new pair", *claim.problem.new_canonical))


@kind("symplectic", needs=("canonical", "new_canonical"), validate=transformation, dimensions=dimensions,
      fields={"transform": ExprMap("new variable -> expression in the old canonical variables")})
def check(claim, engine):
    """The transformation satisfies M^T J M = J, M the Jacobian of (Q, P) with respect to (q, p)."""
    qs, ps = claim.problem.canonical
    new = transformation(claim)
    if len(new) != len(qs) + len(ps):
        raise SpecError("new_canonical and canonical have different numbers of variables", field="transform")
    M = sp.Matrix(new).jacobian(sp.Matrix(qs + ps))
    J = symplectic_matrix(len(qs))
    return engine.compare([Comparison("M^T J M = J", pairs_of(M.T * J * M, J))])
