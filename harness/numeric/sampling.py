"""Random sample points from the declarations, searched and shrunk by hypothesis.

Each declared domain maps to one strategy; a claim's sampler is their
composition. Generic functions are replaced by a parametric family of smooth
functions whose coefficients are sampled like any other variable, so that a
claim "for every f" is tested on many different concrete f.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from itertools import combinations_with_replacement
from typing import Any

import sympy as sp
from hypothesis import HealthCheck, Phase, Verbosity, given, reject, seed, settings
from hypothesis import strategies as st
from hypothesis.errors import HypothesisException

from harness.language.symbols import Declaration

GRID = 10_000  # reals are drawn on a grid of 1e-4: no subnormal trouble, exact in decimal
# Values a counterexample shrinks to first, so that it reads "a = 1, b = 2", not "a = 0.0001".
SIMPLE = [Fraction(v) for v in (1, 2, "1/2", -1, 3, -2, "3/2", "-1/2", 0, 4, -3, 5, "1/4", -4, -5)]


def real_strategy(lo, hi, exclude_zero=False):
    """Reals in [lo, hi]: a quarter simple values, the rest on the grid; shrinking prefers the simple ones."""
    grid = st.integers(math.ceil(lo * GRID), math.floor(hi * GRID)).map(lambda k: Fraction(k, GRID))
    simple = [v for v in SIMPLE if lo <= v <= hi and not (exclude_zero and v == 0)]
    strategy = st.one_of(st.sampled_from(simple), grid, grid, grid) if simple else grid
    return strategy.filter(lambda v: v != 0) if exclude_zero else strategy


def strategy_for(declaration: Declaration):
    """The one strategy a declaration maps to."""
    lo, hi = declaration.sampling_range
    domain = declaration.domain
    if domain == "integer":
        return st.integers(math.ceil(lo), math.floor(hi))
    if domain == "complex":
        return st.tuples(real_strategy(lo, hi), real_strategy(lo, hi))
    if domain == "positive":
        return real_strategy(max(lo, 0), hi, exclude_zero=True)
    if domain == "nonnegative":
        return real_strategy(max(lo, 0), hi)
    return real_strategy(lo, hi, exclude_zero=domain == "nonzero")


def domain_size(declarations):
    """How many distinct points there are, when every variable is an integer; else None."""
    size = 1
    for d in declarations:
        if d.domain != "integer":
            return None
        lo, hi = d.sampling_range
        size *= max(0, math.floor(hi) - math.ceil(lo) + 1)
    return size


@dataclass
class FunctionFamily:
    """f(u1..un) = a0 + sum a_i u_i + sum b_ij u_i u_j + c sin(sum k_i u_i + phi) + d exp(sum g_i u_i)."""

    template: sp.Lambda
    coefficients: dict  # coefficient symbol -> Declaration

    @classmethod
    def for_function(cls, generic):
        name, n = generic.name, len(generic.args)
        u = sp.symbols(f"_u0:{n}", real=True)
        coeffs = {}

        def coefficient(label, rng=(-2.0, 2.0)):
            symbol = sp.Symbol(f"{name}.{label}", real=True)
            coeffs[symbol] = Declaration(symbol.name, range=rng)
            return symbol

        body = coefficient("a0")
        body += sum(coefficient(f"a{i + 1}") * u[i] for i in range(n))
        body += sum(coefficient(f"b{i + 1}{j + 1}", (-1.0, 1.0)) * u[i] * u[j]
                    for i, j in combinations_with_replacement(range(n), 2))
        phase = sum((coefficient(f"k{i + 1}") * u[i] for i in range(n)), coefficient("phi", (-3.0, 3.0)))
        body += coefficient("c") * sp.sin(phase)
        body += coefficient("d", (-1.0, 1.0)) * sp.exp(sum(coefficient(f"g{i + 1}", (-0.5, 0.5)) * u[i] for i in range(n)))
        return cls(sp.Lambda(u, body), coeffs)

    def describe(self, generic, point):
        """The concrete function at a sample point, for a counterexample.

        Coefficients that are not in the point did not matter (they dropped out): they show as 0.
        """
        values = {s: sp.Rational(point.get(s, 0)) for s in self.coefficients}
        args = list(generic.args)
        body = self.template.expr.xreplace(values).xreplace(dict(zip(self.template.signature, args)))
        return f"{generic.name}({', '.join(map(str, args))}) = {body}"


def concretize(exprs, table):
    """Replace every generic function by its family; return the new expressions and the families used."""
    families = {}
    for generic in table.functions.values():
        if any(e.has(generic.function) for e in exprs):
            families[generic.name] = FunctionFamily.for_function(generic)
    if not families:
        return list(exprs), families
    replaced = []
    for e in exprs:
        for name, family in families.items():
            e = e.replace(table.functions[name].function, family.template)
        replaced.append(e.doit(deep=True) if e.has(sp.Derivative, sp.Subs) else e)
    return replaced, families


class _Found(Exception):
    def __init__(self, point, info):
        self.point, self.info = point, info


@dataclass
class SearchResult:
    valid: int
    point: dict | None = None   # the shrunk counterexample, symbol -> value
    info: Any = None            # what the probe said of it
    error: str | None = None
    needed: int = 0             # valid points the engine asks for (fewer when the domain is small)
    counterexample: dict | None = None  # the point as the report shows it


def search(probe, declarations: dict, *, samples: int, seed_value: int, shrink: bool = True) -> SearchResult:
    """Look for a point where probe(point) returns a failure.

    probe returns None (invalid point: rejected), True (agrees) or a truthy
    non-True object describing a confirmed failure. Deterministic for a seed.
    """
    symbols = list(declarations)
    strategy = st.tuples(*[strategy_for(declarations[s]) for s in symbols]) if symbols else st.just(())
    counted = {"valid": 0}

    def check(values):
        point = dict(zip(symbols, values))
        outcome = probe(point)
        if outcome is None:
            reject()
        if outcome is not True:
            raise _Found(point, outcome)
        counted["valid"] += 1

    runner = settings(max_examples=max(1, samples), database=None, deadline=None, derandomize=False,
                      suppress_health_check=list(HealthCheck), verbosity=Verbosity.quiet,
                      phases=(Phase.generate, Phase.shrink) if shrink else (Phase.generate,), report_multiple_bugs=False, print_blob=False)(
        seed(seed_value)(given(strategy)(check)))
    try:
        runner()
    except _Found as found:
        return SearchResult(counted["valid"], found.point, found.info)
    except HypothesisException as exc:  # Unsatisfiable: nothing valid at all
        return SearchResult(counted["valid"], error=type(exc).__name__)
    return SearchResult(counted["valid"])
