import sympy as sp

from harness.language.dimensions import ENERGY
from harness.language.fields import Expr
from harness.language.kinds import Comparison, kind
from harness.language.vocabulary import poisson_bracket


def dimensions(claim, d):
    d.relation("hamiltonian (an energy)", claim.fields["hamiltonian"], ENERGY)


@kind("constant-of-motion", needs=("canonical",), dimensions=dimensions,
      fields={"quantity": Expr("the claimed constant, in the canonical variables and t"),
              "hamiltonian": Expr("the Hamiltonian")})
def check(claim, engine):
    """dQ/dt = [Q, H] + dQ/dt (explicit) vanishes: the quantity is conserved."""
    # In phase space q and p are independent of t: work in jet form, where they are plain symbols.
    quantity, H = engine.jet(claim.fields["quantity"]), engine.jet(claim.fields["hamiltonian"])
    qs, ps = ([engine.jet(x) for x in side] for side in claim.problem.canonical)
    rate = poisson_bracket(quantity, H, qs, ps) + sp.diff(quantity, claim.problem.table.t)
    return engine.compare([Comparison("[Q, H] + dQ/dt = 0", [(rate, 0)])])
