"""Issue 10, item 2 and the Maxima half of item 4: the Maxima backend proves no false equality.

A table of branch-sensitive rewrites (radcan-, rootscontract- and log-type, and the general simplifier's
own) run through harness.backends.maxima.prove_zero on real arguments of both signs and on complex ones.
A row expected "not zero" carries a point where mpmath's principal values make it nonzero, so the table
cannot lie; a row expected "zero" is an identity that must still be proved. The end-to-end claims are
tests/hostile/maxima/*.yaml, run through the real loader and runner with the Maxima backend alone.
"""

from __future__ import annotations

from pathlib import Path

import mpmath
import pytest
import sympy as sp
from conftest import load_case_file

from harness.backends import maxima
from harness.runner import run_claims
from harness.settings import Settings

pytestmark = pytest.mark.skipif(not maxima.available(), reason="maxima is not installed")

HOSTILE = Path(__file__).parent / "hostile" / "maxima"

x, y = sp.symbols("x y", real=True)
p, q = sp.symbols("p q", positive=True)
z, w = sp.symbols("z w")                      # complex
k = sp.Symbol("k", real=True, nonzero=True)
f = sp.Function("f")                         # a complex generic function
g = sp.Function("g", real=True)              # a real one
R = sp.Rational

# (expression that should be 0, `where` conditions, expected, a point where it is not 0 if expected "not zero")
RULES = [
    # the general simplifier, as Maxima reads the expression (item 2's examples)
    (((x + 6)**2)**R(1, 3) - (x + 6)**R(2, 3), (), "not zero", {x: -7}),
    (sp.Abs(x)**R(2, 3) - x**R(2, 3), (), "not zero", {x: -1}),
    (sp.Abs(x)**R(4, 5) - x**R(4, 5), (), "not zero", {x: -1}),
    (sp.Abs(x)**R(-2, 3) - x**R(-2, 3), (), "not zero", {x: -1}),
    (sp.Abs(x)**R(1, 3) * sp.Abs(x)**R(1, 3) - x**R(2, 3), (), "not zero", {x: -1}),
    (sp.log(1/x) + sp.log(x), (), "not zero", {x: -1}),
    (sp.log(1/z) + sp.log(z), (), "not zero", {z: -2}),
    (sp.log(1/(x + 6)) + sp.log(x + 6), (), "not zero", {x: -7}),
    # radcan-type: (a b)^r -> a^r b^r, (a^p)^q -> a^(p q), sqrt(a^2) -> a
    (sp.sqrt(x*y) - sp.sqrt(x)*sp.sqrt(y), (), "not zero", {x: -1, y: -1}),
    ((x*y)**R(1, 3) - x**R(1, 3)*y**R(1, 3), (), "not zero", {x: -1, y: -1}),
    (sp.sqrt(z*w) - sp.sqrt(z)*sp.sqrt(w), (), "not zero", {z: -1, w: -1}),
    ((x**3)**R(1, 3) - x, (), "not zero", {x: -1}),
    ((x**R(3, 2))**R(2, 3) - x, (), "not zero", {x: -1}),
    ((z**2)**R(1, 3) - z**R(2, 3), (), "not zero", {z: -1}),
    ((k**2*y**2)**R(1, 3) - (k*y)**R(2, 3), (), "not zero", {k: -1, y: 1}),
    (sp.sqrt(x**2 + 2*x + 1) - (x + 1), (), "not zero", {x: -3}),
    ((x**2 + 2*x + 1)**R(1, 3) - (x + 1)**R(2, 3), (), "not zero", {x: -3}),
    (sp.sqrt(x**2 - 2*x*y + y**2) - (x - y), (), "not zero", {x: 0, y: 1}),
    (sp.sqrt(x**2 - 2*x*y + y**2) - (y - x), (x > y,), "not zero", {x: 1, y: 0}),
    (sp.sqrt(z**2) - z, (), "not zero", {z: -1}),
    (sp.sqrt(z**2) - sp.Abs(z), (), "not zero", {z: sp.I}),
    (sp.exp(z)**R(1, 3) - sp.exp(z/3), (), "not zero", {z: 6*sp.I}),
    (sp.sqrt(1/x) - 1/sp.sqrt(x), (), "not zero", {x: -1}),
    (sp.sqrt(x**3) - x**R(3, 2), (), "not zero", {x: -1}),
    (sp.sqrt(x**3*y) - x**R(3, 2)*sp.sqrt(y), (), "not zero", {x: -1, y: 1}),
    (sp.sqrt((x + sp.I)**2) - sp.sqrt(x**2 + 1), (), "not zero", {x: 1}),
    # rootscontract-type: a^r b^r -> (a b)^r
    (sp.sqrt(x)/sp.sqrt(y) - sp.sqrt(x/y), (), "not zero", {x: 1, y: -1}),
    (x**R(1, 3)*y**R(1, 3) - (x*y)**R(1, 3), (), "not zero", {x: -1, y: -1}),
    # log-type: log(a b) -> log a + log b, log(a^p) -> p log a, log(exp(u)) -> u
    (sp.log(x*y) - sp.log(x) - sp.log(y), (), "not zero", {x: -1, y: -1}),
    (sp.log(x/y) - sp.log(x) + sp.log(y), (), "not zero", {x: 1, y: -1}),
    (sp.log(x**2) - 2*sp.log(x), (), "not zero", {x: -1}),
    (sp.log(x**3) - 3*sp.log(x), (), "not zero", {x: -1}),
    (sp.log(z**R(3, 2)) - R(3, 2)*sp.log(z), (), "not zero", {z: -1}),
    (sp.log(sp.exp(z)) - z, (), "not zero", {z: 4*sp.I}),
    (sp.log(k**2) - 2*sp.log(k), (), "not zero", {k: -1}),
    # ... and where they are valid, they still prove
    (((x + 6)**2)**R(1, 3) - (x + 6)**R(2, 3), (x > -6,), "zero", None),
    (sp.log(1/(x + 6)) + sp.log(x + 6), (x > -6,), "zero", None),
    (sp.sqrt(p**2 + 2*p*q + q**2) - (p + q), (), "zero", None),
    (sp.sqrt((p + 1)*(q + 1)) - sp.sqrt(p + 1)*sp.sqrt(q + 1), (), "zero", None),
    (sp.log((p + 1)*(q + 1)) - sp.log(p + 1) - sp.log(q + 1), (), "zero", None),
    (sp.log((p + 1)**3) - 3*sp.log(p + 1), (), "zero", None),
    (sp.log((p + 1)/(q + 1)) - sp.log(p + 1) + sp.log(q + 1), (), "zero", None),
    (sp.sqrt(x**2 + 2*x + 1) - sp.Abs(x + 1), (), "zero", None),
    (sp.Abs(x)**2 - x**2, (), "zero", None),
    (sp.log(z**R(1, 3)) - sp.log(z)/3, (), "zero", None),
    (sp.log(z**R(-1, 2)) + sp.log(z)/2, (), "zero", None),
    (sp.exp(sp.log(z)) - z, (), "zero", None),
    (sp.sqrt(z)**2 - z, (), "zero", None),
    # item 4: a generic function declared complex is not real to Maxima; a real one still is
    (sp.sqrt(f(x)**2) - sp.Abs(f(x)), (), "not zero", {f(x): sp.I}),
    (sp.sqrt(sp.Derivative(f(x), x)**2) - sp.Abs(sp.Derivative(f(x), x)), (), "not zero",
     {sp.Derivative(f(x), x): sp.I}),
    (sp.sqrt(f(x)**2 + 2*f(x) + 1) - sp.Abs(f(x) + 1), (), "not zero", {f(x): sp.I - 1}),
    (sp.sqrt(g(x)**2 + 2*g(x) + 1) - sp.Abs(g(x) + 1), (), "zero", None),
]


def _value(expr, point):
    """mpmath's principal value of expr at point (generic-function applications replaced first)."""
    replaced = expr.subs(point)
    return complex(sp.N(replaced, 30))


@pytest.mark.parametrize("expr, where, expected, point", RULES, ids=[str(r[0]) for r in RULES])
def test_rule(expr, where, expected, point):
    """Issue 10 items 2 and 4: Maxima says "zero" for the true rows only; each false row is false at its point."""
    if expected == "not zero":
        with mpmath.workdps(30):
            assert abs(_value(expr, point)) > 1e-6, f"{expr} is 0 at {point}: the table is wrong"
    result = maxima.prove_zero(expr, assumptions=where, budget=20.0, per_strategy=5.0)
    if expected == "zero":
        assert result.result == "zero", result
    else:
        assert result.result != "zero", f"proved by {result.strategy}"


def _maxima_results(result):
    return [s["result"] for step in result.get("steps") or [] for s in step.get("symbolic") or []
            if s["backend"] == "maxima"]


def test_claims_end_to_end():
    """Issue 10 items 2 and 4: through the loader and the runner with Maxima alone, ((x+6)^2)^(1/3) =
    (x+6)^(2/3) and log(1/(x+6)) = -log(x+6) for real x, and sqrt(f^2) = |f| for a complex function f,
    are not proved; their true versions (x positive, a `where`, a real function) still are."""
    problem, expectations = load_case_file(HOSTILE / "branches.yaml")
    results = run_claims(problem.claims, Settings(samples=30, seed=0, timeout=60.0, backends=("maxima",)), jobs=1)
    for claim, result in zip(problem.claims, results):
        maxima_says = _maxima_results(result)
        assert maxima_says, f"{claim.id}: Maxima did not run ({result['detail']})"
        if expectations[claim.id]["proved"]:
            assert result["verdict"] == "proved", f"{claim.id}: {result['verdict']} ({result['detail']})"
        else:
            assert result["verdict"] != "proved" and "zero" not in maxima_says, f"{claim.id}: {maxima_says}"
