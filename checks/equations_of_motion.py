"""Equations of motion against the Euler-Lagrange equations of a Lagrangian."""

import sympy as sp

from harness.language.dimensions import ANY, ENERGY, ONE, TIME
from harness.language.errors import SpecError
from harness.language.fields import Equations, Expr, ExprList, ExprMap, Names, written
from harness.language.kinds import Comparison, kind
from harness.language.verdicts import Outcome
from harness.language.vocabulary import euler_lagrange
from harness.limits import StrategyTimeout, time_limit


def multiplier_symbols(raw, table):
    """Lagrange multipliers: real unknowns (they are never differentiated in the equations)."""
    return {name: sp.Symbol(name, real=True) for name in raw.get("multipliers", [])}


def lagrange_equations(claim):
    """coordinate name -> E such that the Euler-Lagrange equation is E = 0 (validate() checked the fields)."""
    f, table = claim.fields, claim.problem.table
    coordinates = table.coordinates
    forces = f["forces"] or {}
    constraints = f["constraints"] or []
    multipliers = list(claim.names.values())
    equations = {}
    for name, q in coordinates.items():
        E = euler_lagrange(f["lagrangian"], q, table)
        if f["dissipation"] is not None:
            E += sp.diff(f["dissipation"], table.jet_symbol(q, 1))
        E -= forces.get(name, 0)
        E -= sum((lam * sp.diff(g, q) for lam, g in zip(multipliers, constraints)), sp.Integer(0))
        equations[name] = E
    return equations


def claimed_equations(claim):
    equations = claim.fields["equations"]
    names = list(claim.problem.table.coordinates)
    if isinstance(equations, dict):
        unknown = [n for n in equations if n not in names]
        if unknown:
            raise SpecError(f"equations given for {', '.join(unknown)}, which are not coordinates", field="equations")
        return {n: equations[n] for n in names if n in equations}
    if len(equations) != len(names):
        raise SpecError(f"{len(equations)} equation(s) for {len(names)} coordinate(s)", field="equations",
                        hint="give one per coordinate, in the order of 'coordinates', or a mapping coordinate -> equation")
    return dict(zip(names, equations))


def highest_derivatives(exprs, table):
    """For each coordinate, the symbol of its highest time derivative in any of the expressions."""
    order = {}
    for e in exprs:
        # In the order of the names: a set's order follows string hashing, which differs between processes.
        for s in sorted(e.free_symbols & set(table.jet), key=str):
            q, n = table.jet[s]
            if n > 0:
                order[q] = max(order.get(q, 0), n)
    return {q: table.jet_symbol(q, n) for q, n in order.items()}


def validate(claim):
    """What can be said wrong without calculus: unknown coordinates, counts that do not match."""
    coordinates = claim.problem.table.coordinates
    unknown = [name for name in (claim.fields["forces"] or {}) if name not in coordinates]
    if unknown:
        raise SpecError(f"forces given for {', '.join(unknown)}, which are not coordinates", field="forces")
    if len(claim.fields["constraints"] or []) != len(claim.names):
        raise SpecError(f"{len(claim.fields['constraints'] or [])} constraint(s) but {len(claim.names)} multiplier(s)",
                        field="multipliers", hint="give one Lagrange multiplier per constraint")
    claimed_equations(claim)


def dimensions(claim, d):
    """L is an energy, a dissipation function an energy per time, a generalized force an energy per its
    coordinate; a multiplier is an energy per its constraint (lambda df/dq is such a force)."""
    f, coordinates = claim.fields, claim.problem.table.coordinates
    for multiplier, constraint in zip(claim.names.values(), f["constraints"] or []):
        d.declare(multiplier, ENERGY / _nonzero(d.of(constraint)))
    d.relation("lagrangian (an energy)", f["lagrangian"], ENERGY)
    if f["dissipation"] is not None:
        d.relation("dissipation (an energy per time)", f["dissipation"], ENERGY / TIME)
    for name, force in (f["forces"] or {}).items():
        d.relation(f"forces.{name} (an energy per {name})", force, ENERGY / d.of(coordinates[name]))


def _nonzero(dimension):
    return ONE if dimension is ANY else dimension


@kind("equations-of-motion", needs=("coordinates",), local_names=multiplier_symbols, validate=validate,
      dimensions=dimensions,
      fields={"lagrangian": Expr("the Lagrangian in the coordinates and their _dot derivatives"),
              "dissipation": Expr("Rayleigh dissipation function", required=False),
              "forces": ExprMap("coordinate -> generalized force", required=False),
              "constraints": ExprList("holonomic constraints f = 0", required=False),
              "multipliers": Names("one Lagrange multiplier per constraint", required=False),
              "equations": Equations("one equation per coordinate: 'lhs = rhs' or an expression = 0")})
def check(claim, engine):
    """Each equation is its coordinate's Euler-Lagrange equation times a nonzero factor free of the highest derivatives."""
    table = claim.problem.table
    lagrange = lagrange_equations(claim)
    claimed = {name: lhs - rhs for name, (lhs, rhs) in claimed_equations(claim).items()}
    top = highest_derivatives(list(lagrange.values()) + list(claimed.values()), table)
    parts = []
    for name, C in claimed.items():
        E = lagrange[name]
        label = f"{name}: {_text(claim, name)}"
        # C = factor * E with the factor free of every highest derivative a:  C dE/da = E dC/da.
        pairs = [(C * sp.diff(E, a), E * sp.diff(C, a)) for a in top.values()]
        part = engine.decide(Comparison(label, pairs or [(C, E)]))
        own = top.get(table.coordinates[name])
        if part.verdict.value in ("proved", "numeric"):
            witness = sp.diff(C, own) if own is not None and sp.diff(E, own) != 0 else C
            nonzero = engine.nonvanishing(label + " (the factor is not zero)", witness)
            if nonzero.verdict.value not in ("proved", "numeric"):
                part = nonzero
            else:
                part.detail += _factor_detail(_factor(engine, C, E), table)
        parts.append(part)
    return Outcome.of_parts(parts, what="equation")


def _text(claim, name):
    equations = claim.raw["equations"]
    if isinstance(equations, dict):
        return written(equations[name])
    return written(equations[list(claim.problem.table.coordinates).index(name)])


def _factor(engine, C, E):
    """The factor C/E, when SymPy can cancel it quickly; only for the report."""
    try:
        with time_limit(2.0):
            return sp.cancel(sp.together(engine.jet(C) / engine.jet(E)))
    except (StrategyTimeout, Exception):
        return None


def _factor_detail(factor, table):
    """The factor, for the report; and, when it depends on a coordinate or a velocity, what that admits.

    Such a factor is accepted (Goldstein multiplies an equation through by r or sin theta), but the
    claimed equation then also holds where the factor vanishes (r = 0, a fixed sin theta = 0), where the
    Euler-Lagrange equation need not: a spurious solution, which the detail names."""
    if factor is None:
        return ""
    shown = f" {factor}" if len(str(factor)) < 80 else ""
    moving = sorted({str(s) for s in factor.free_symbols if s in table.jet})
    if not moving:
        return f"; factor{shown}" if shown else ""
    return (f"; factor{shown}, which depends on {', '.join(moving)}: the claimed equation also holds where "
            "the factor vanishes, a spurious solution that the Euler-Lagrange equation does not have")
