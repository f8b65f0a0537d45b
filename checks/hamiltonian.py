import sympy as sp

from harness.language.errors import SpecError
from harness.language.dimensions import ENERGY
from harness.language.fields import Expr
from harness.language.kinds import Comparison, kind


def validate(claim):
    coordinates = claim.problem.table.coordinates
    qs, ps = claim.problem.canonical
    if len(ps) != len(coordinates):
        raise SpecError(f"canonical has {len(ps)} momenta for {len(coordinates)} coordinates", field="kind",
                        hint="canonical.p lists one momentum per coordinate, in the same order")


def dimensions(claim, d):
    d.relation("lagrangian (an energy)", claim.fields["lagrangian"], ENERGY)
    d.relation("hamiltonian (an energy)", claim.fields["hamiltonian"], ENERGY)
    d.relation("p q' (an energy) of each coordinate", ENERGY, *[p * d.table.jet_symbol(q, 1) for q, p in
                                                              zip(claim.problem.table.coordinates.values(), claim.problem.canonical[1])])


@kind("hamiltonian", needs=("coordinates", "canonical"), validate=validate, dimensions=dimensions,
      fields={"lagrangian": Expr("the Lagrangian in the coordinates and their _dot derivatives"),
              "hamiltonian": Expr("the claimed Hamiltonian in the coordinates and the momenta of canonical.p")})
def check(claim, engine):
    """H is the Legendre transform of L: H(q, dL/dq') = sum p q' - L, and q' = dH/dp there.

    The velocities are compared for each coordinate L depends on (a file may hold two systems, in coordinates
    of their own). They refute an H that agrees with sum p q' - L only because L is degenerate in a velocity
    (L with v but without v': p_v = 0, and an H without its p_v^2 term agrees)."""
    f, table = claim.fields, claim.problem.table
    coordinates = list(table.coordinates.values())
    qs, ps = claim.problem.canonical
    L = f["lagrangian"]
    velocities = [table.jet_symbol(q, 1) for q in coordinates]
    momenta = [sp.diff(L, v) for v in velocities]
    on_legendre = {**dict(zip(qs, coordinates)), **dict(zip(ps, momenta))}
    H = f["hamiltonian"].xreplace(on_legendre)
    energy = sum((p * v for p, v in zip(momenta, velocities)), sp.Integer(0)) - L
    used = L.free_symbols
    rates = [(v, sp.diff(f["hamiltonian"], p).xreplace(on_legendre)) for q, v, p in zip(coordinates, velocities, ps)
             if {q, v} & used]
    return engine.compare([Comparison("H(q, dL/dq') = sum p q' - L", [(H, energy)]),
                           Comparison("q' = dH/dp at p = dL/dq'", rates)])
