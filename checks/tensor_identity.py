"""Index identities with eps and delta, checked over every assignment of the free indices."""

from collections import Counter
from itertools import product
from math import comb, prod

import sympy as sp

from harness.language.errors import SpecError
from harness.language.fields import Expr, Integer, Names
from harness.language.verdicts import describe_counterexample
from harness.language.kinds import Comparison, kind


MAX_TERMS = 5_000  # terms of an expanded side: expand runs at lint (analyse), where nothing costly may run


def index_symbols(raw, table):
    return {name: sp.Symbol(name, integer=True, positive=True) for name in raw.get("indices", [])}


def _occurrences(expr, indices):
    """How often each index occurs in a product, powers counted."""
    if expr in indices:
        return Counter({expr: 1})
    if isinstance(expr, sp.Pow) and expr.exp.is_Integer and expr.exp > 0:
        inner = _occurrences(expr.base, indices)
        return Counter({k: v * int(expr.exp) for k, v in inner.items()})
    total = Counter()
    for arg in expr.args:
        total.update(_occurrences(arg, indices))
    return total


def expanded_terms(expr, side, known=None):
    """A bound on the number of terms of sp.expand(expr), found without expanding; refused past MAX_TERMS.

    Products multiply the counts, and (a sum of k terms)**n has comb(n + k - 1, k - 1) of them; expand
    also works inside function arguments and denominators, so those are bounded too."""
    known = {} if known is None else known
    if expr in known:
        return known[expr]
    counts = [expanded_terms(a, side, known) for a in expr.args]
    n = 1
    if isinstance(expr, sp.Add):
        n = sum(counts)
    elif isinstance(expr, sp.Mul):
        n = prod(counts)  # each count is at most MAX_TERMS
    elif isinstance(expr, sp.Pow) and isinstance(expr.exp, sp.Rational) and abs(expr.exp) > 1:
        k, e = counts[0], int(abs(expr.exp))
        expanded = 1 if k == 1 else MAX_TERMS + 1 if e > MAX_TERMS else comb(e + k - 1, k - 1)
        n = expanded if expr.exp > 0 or expanded > MAX_TERMS else 1  # a denominator is one term, expanded too
    if n > MAX_TERMS:
        raise SpecError(f"expanding it would give more than {MAX_TERMS} terms", field=side)
    known[expr] = n
    return n


def einstein_terms(expr, indices, side):
    """[(term, free indices, summed indices)] of an expanded expression, with the repeated-index rule."""
    expanded_terms(expr, side)
    terms = []
    for term in sp.Add.make_args(sp.expand(expr)):
        if term == 0:
            continue
        counts = _occurrences(term, indices)
        over = [str(i) for i, n in counts.items() if n > 2]
        if over:
            raise SpecError(f"index {', '.join(over)} occurs more than twice in the term {term}", field=side)
        terms.append((term, frozenset(i for i, n in counts.items() if n == 1),
                      tuple(sorted((i for i, n in counts.items() if n == 2), key=str))))
    return terms


def evaluate(terms, assignment, dim):
    total = sp.Integer(0)
    for term, _, summed in terms:
        fixed = term.xreplace(assignment)
        for values in product(range(1, dim + 1), repeat=len(summed)):
            total += fixed.xreplace(dict(zip(summed, map(sp.Integer, values))))
    return total


def analyse(claim):
    """The Einstein terms of both sides and the free indices, in the order declared."""
    f = claim.fields
    indices = [claim.names[n] for n in claim.raw["indices"]]
    sides = {side: einstein_terms(f[side], set(indices), side) for side in ("lhs", "rhs")}
    free_sets = {frees for terms in sides.values() for _, frees, _ in terms}
    if len(free_sets) > 1:
        shown = " vs ".join("{" + ", ".join(sorted(map(str, s))) + "}" for s in free_sets)
        raise SpecError(f"the terms have different free indices: {shown}", field="lhs",
                        hint="every term of both sides must have the same free indices")
    free = sorted(next(iter(free_sets), frozenset()), key=lambda s: claim.raw["indices"].index(s.name))
    return sides, free


def dimensions(claim, d):
    d.relation("lhs = rhs", claim.fields["lhs"], claim.fields["rhs"])


def equalities(claim):
    return [("lhs", "rhs")]


@kind("tensor-identity", local_names=index_symbols, validate=analyse, dimensions=dimensions, equalities=equalities,
      fields={"indices": Names("the index names used in lhs and rhs"),
              "dim": Integer("the dimension the indices run over (default 3)", required=False, default=3),
              "lhs": Expr("left-hand side, with eps(...) and delta(i, j); repeated indices are summed"),
              "rhs": Expr("right-hand side")})
def check(claim, engine):
    """An eps-delta identity with Einstein summation, checked for every value of the free indices."""
    dim = claim.fields["dim"]
    sides, free = analyse(claim)
    assignments = [dict(zip(free, map(sp.Integer, values))) for values in product(range(1, dim + 1), repeat=len(free))]
    pairs = [(evaluate(sides["lhs"], a, dim), evaluate(sides["rhs"], a, dim)) for a in assignments]
    label = "for every " + (", ".join(map(str, free)) + f" in 1..{dim}" if free else "value (no free index)")
    outcome = engine.compare([Comparison(label, pairs)])
    example = outcome.counterexample
    if example is not None:
        assignment = assignments[example.get("component", 0)]
        example["point"] = {**{str(k): str(v) for k, v in assignment.items()}, **example["point"]}
        example.pop("component", None)
        outcome.detail = f"fails at {describe_counterexample(example)}"
        outcome.parts[0].detail = outcome.detail
    return outcome
