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


@kind("symplectic", needs=("canonical", "new_canonical"), validate=transformation,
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
