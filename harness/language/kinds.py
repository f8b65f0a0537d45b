"""The registry of claim kinds, and the contract every kind keeps (as pytest's hookspecs are).

A kind is one module of the top-level `checks` package that registers itself:

    @kind("identity", fields={"lhs": ExprArray("..."), "rhs": ExprArray("...")})
    def check(claim, engine):
        \"\"\"lhs = rhs, entry by entry.\"\"\"   # the first line is the kind's summary
        return engine.compare([Comparison("lhs = rhs", pairs_of(claim.fields["lhs"], claim.fields["rhs"]))])

What a kind declares (the arguments of @kind):
  name         the `kind:` of its claims.
  fields       {field name: a harness.language.fields type}. The loader validates the YAML against each
               field's JSON Schema, parses it (every expression through the whitelist parser) and puts
               the result in claim.fields; an absent optional field is its default.
  needs        top-level entries the problem must have: "coordinates", "canonical", "new_canonical".
  local_names  (raw claim, symbol table) -> {name: SymPy object}: the claim's own new names (tensor
               indices, Lagrange multipliers), visible to its expressions.
  validate     (claim) -> None, raising SpecError: what can be said wrong without calculus, at lint time.
               It must be cheap: no simplification, no expansion.
  dimensions   (claim, d) -> None: how the dimensions of its fields relate, for a file that declares
               dimensions (harness/language/dimensions.py). Every expression is already checked to be
               consistent in itself; the hook states the relations between them with d.relation(label,
               *items) (items: expressions, matrices, or Dimensions such as dimensions.ENERGY), which raises
               DimensionError naming the two that disagree. d.of(expr) is a dimension, d.named(name) a
               declared one, d.declare(symbol, dimension) binds a kind's own name (a multiplier).
               A kind without it has its expressions checked one by one only.
  equalities   (claim) -> [(a, b), ...]: the pairs of fields the claim asserts equal, each a field name
               or (field name, index) for an item of a list field (("steps", 0), ("steps", 1)). A claim
               all of whose pairs are the same expression as written, or once its `given` names are
               substituted, checks nothing: `claimcheck lint` warns, `lint --strict` fails
               (harness/language/vacuity.py reads the pairs' written values). It must be cheap: it names
               fields, it computes nothing. A kind without it is never said to check nothing.

What its check receives:
  claim        a harness.language.spec.Claim whose fields are parsed and whose derivatives are carried out.
  engine       an object with the methods of `Engine` below (harness.engine.Engine): it decides
               equalities symbolically and by sampling. The check knows no backend and no sampler.

What the check returns: an Outcome (harness.language.verdicts). It may raise SpecError for a spec that
is wrong in a way only the check can see; the runner turns it, and any other exception, into an
`error` verdict. Kinds import only the language layer (and harness.limits): never the engine.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from typing import Any, Callable, Protocol

import sympy as sp

from harness.language.errors import SpecError
from harness.language.verdicts import Outcome, Part

KINDS: dict[str, "Kind"] = {}


@dataclass(frozen=True)
class Comparison:
    """lhs_i = rhs_i for every pair: one part of a claim, with one verdict."""

    label: str
    pairs: list


def pairs_of(lhs, rhs) -> list:
    """Scalar pairs of two scalars or two equal-shaped matrices."""
    lm, rm = isinstance(lhs, sp.MatrixBase), isinstance(rhs, sp.MatrixBase)
    if not lm and not rm:
        return [(lhs, rhs)]
    if lm and rm and lhs.shape == rhs.shape:
        return list(zip(lhs, rhs))
    if lm and not rm and rhs == 0:
        return [(x, sp.Integer(0)) for x in lhs]
    shape = lambda m: "x".join(map(str, m.shape)) if isinstance(m, sp.MatrixBase) else "scalar"
    raise SpecError(f"the two sides have different shapes: {shape(lhs)} and {shape(rhs)}")


class Engine(Protocol):
    """What a check may ask of the engine."""

    def compare(self, comparisons: list[Comparison], what: str = "part") -> Outcome:
        """A verdict per comparison; the claim's verdict is that of its first failing one."""

    def decide(self, comparison: Comparison) -> Part:
        """The verdict on one comparison."""

    def nonvanishing(self, label: str, expr: Any) -> Part:
        """Holds when expr is not identically zero (a sample point where it is nonzero)."""

    def value(self, label: str, expr: Any, target: Any, rel_tol: Any, abs_tol: Any) -> Part:
        """A numeric answer: expr and target, which have no free symbols, within the tolerance."""

    def jet(self, expr: Any) -> Any:
        """expr in the time form the engine works in."""


@dataclass(frozen=True)
class Kind:
    name: str
    check: Callable[[Any, Engine], Outcome]
    fields: dict
    summary: str
    local_names: Callable | None = None
    needs: tuple = ()
    validate: Callable | None = None
    dimensions: Callable | None = None
    equalities: Callable | None = None


def kind(name, *, fields, local_names=None, needs=(), validate=None, dimensions=None, equalities=None):
    """Register the decorated function as the check of claims of this kind."""

    def register(check):
        if name in KINDS:
            raise RuntimeError(f"claim kind {name!r} registered twice")
        KINDS[name] = Kind(name, check, fields, (check.__doc__ or "").strip().splitlines()[0], local_names,
                           tuple(needs), validate, dimensions, equalities)
        return check

    return register


KINDS_PACKAGE = "checks"  # found by name, as pytest finds its plugins: the language imports no kind


def all_kinds() -> dict[str, Kind]:
    """Import every module of the kinds' package once, so that each registers its kind."""
    package = importlib.import_module(KINDS_PACKAGE)
    for module in pkgutil.iter_modules(package.__path__):
        importlib.import_module(f"{KINDS_PACKAGE}.{module.name}")
    return KINDS
