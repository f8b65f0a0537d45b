import sympy as sp

from harness.language.errors import SpecError
from harness.language.fields import ExprArray, ExprList, Names
from harness.language.kinds import Comparison, kind
from harness.language.vocabulary import poisson_bracket


def bracket_of(claim):
    """The bracket to test: canonical, or {f, g} = grad f . S . grad g for a given structure matrix S."""
    structure = claim.fields["structure"]
    if structure is None:
        if claim.problem.canonical is None:
            raise SpecError("the Jacobi identity needs the problem's 'canonical' variables, or a 'structure' matrix",
                            field="kind", hint="add canonical: {q: [...], p: [...]}")
        qs, ps = claim.problem.canonical
        return lambda a, b: poisson_bracket(a, b, qs, ps)
    table = claim.problem.table
    names = claim.fields["variables"]
    if names is None:
        if claim.problem.canonical is None:
            raise SpecError("a structure matrix needs 'variables' (or the problem's canonical variables)",
                            field="variables")
        variables = claim.problem.canonical[0] + claim.problem.canonical[1]
    else:
        variables = []
        for name in names:
            if table.symbol_named(name) is None:
                raise SpecError(f"{name!r} is not a declared symbol or coordinate", field="variables")
            variables.append(table.symbol_named(name))
    n = len(variables)
    if not isinstance(structure, sp.MatrixBase) or structure.shape != (n, n):
        raise SpecError(f"the structure must be a {n}x{n} matrix, one row per variable", field="structure")
    if any(sp.simplify(structure[i, j] + structure[j, i]) != 0 for i in range(n) for j in range(i, n)):
        raise SpecError("the structure matrix must be antisymmetric", field="structure")

    def bracket(a, b):
        grad_a = [sp.diff(a, x) for x in variables]
        grad_b = [sp.diff(b, x) for x in variables]
        return sp.Add(*[grad_a[i] * structure[i, j] * grad_b[j] for i in range(n) for j in range(n)])

    return bracket


def validate(claim):
    if len(claim.fields["functions"]) != 3:
        raise SpecError(f"the Jacobi identity takes three functions, got {len(claim.fields['functions'])}",
                        field="functions")
    bracket_of(claim)


@kind("jacobi-identity", validate=validate,
      fields={"functions": ExprList("[u, v, w]: expressions, or names of generic functions"),
              "structure": ExprArray("antisymmetric matrix S of a non-canonical bracket {f,g} = grad f.S.grad g",
                                     required=False),
              "variables": Names("the variables S refers to (default: canonical q then p)", required=False)})
def check(claim, engine):
    """[u,[v,w]] + [v,[w,u]] + [w,[u,v]] = 0 for the canonical bracket, or for a given structure matrix."""
    u, v, w = claim.fields["functions"]
    pb = bracket_of(claim)
    total = pb(u, pb(v, w)) + pb(v, pb(w, u)) + pb(w, pb(u, v))
    return engine.compare([Comparison("[u,[v,w]] + [v,[w,u]] + [w,[u,v]] = 0", [(total, 0)])])
