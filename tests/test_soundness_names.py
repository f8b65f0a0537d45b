"""Issue 10 items 1, 8, 9, 10: bound variables, generated names, limits and one-step derivations.

The hostile claims are data under tests/hostile/names/, run through the real loader and runner with
each backend alone; every false claim must also be left unproved by each backend on its own.
"""

import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp
from conftest import load_case_file

from harness.backends import BACKENDS, maxima
from harness.language.errors import SpecError
from harness.language.parser import ExpressionParser
from harness.language.spec import load_problem
from harness.language.symbols import SymbolTable
from harness.runner import run_claims
from harness.settings import Settings

HOSTILE = Path(__file__).parent / "hostile" / "names"
BACKEND_NAMES = [name for name, backend in BACKENDS.items() if backend.available()]
LADDER_BUDGET = 20.0  # seconds of a backend's ladder on a false claim, alone


def _failures(filename, backend):
    """What went wrong for the claims of one hostile file, run with one backend alone."""
    problem, expectations = load_case_file(HOSTILE / filename)
    settings = Settings(samples=60, seed=0, timeout=60.0, backends=(backend,))
    failures = []
    for claim, result in zip(problem.claims, run_claims(problem.claims, settings, jobs=1)):
        expected = expectations[claim.id]["verdict"]
        if expected == "not-proved":
            ok = result["verdict"] not in ("proved", "numeric")
        else:
            ok = result["verdict"] == expected
        if not ok:
            failures.append(f"{claim.id}: {result['verdict']}, expected {expected} ({result['detail']})")
        # A false claim: the backend alone must not reduce it to 0 (asked here unless the run gave it its ladder).
        if expected != "proved" and not _spent_the_budget(result, LADDER_BUDGET):
            difference = claim.fields["lhs"] - claim.fields["rhs"]
            symbolic = BACKENDS[backend].prove(difference, claim.where, budget=LADDER_BUDGET, per_strategy=5.0)
            if symbolic.result == "zero":
                failures.append(f"{claim.id}: {backend} proves it ({symbolic.strategy})")
    return failures


def _spent_the_budget(result, seconds):
    """The run gave the backend at least `seconds` of its ladder on every part (its full ladder: a counterexample
    that rests on a quadrature is not taken as final) and it reduced none to 0: that is the backend alone leaving
    the claim unproved, and asking its ladder again would cost as much once more."""
    symbolic = [info for step in result.get("steps") or [result] for info in step.get("symbolic") or ()]
    return bool(symbolic) and all(info["result"] != "zero" and info["seconds"] >= seconds for info in symbolic)


def _parser(symbols):
    return ExpressionParser(SymbolTable.build(symbols, [], file="test"))


@pytest.mark.parametrize("backend", BACKEND_NAMES)
def test_a_bound_variable_does_not_inherit_assumptions(backend):
    """Issue 10 item 1: with x: positive, integrate(Abs(x), (x, -1, 1)) = 0 was proved by both backends;
    so were a given in x integrated over [-1, 1], a sum over negative n and a limit from below."""
    assert not _failures("bound-variables.yaml", backend)


@pytest.mark.parametrize("backend", BACKEND_NAMES)
def test_true_claims_with_bound_variables_stay_proved(backend):
    """Issue 10 items 1 and 9: a bound variable still reaches a given and a bare generic function of its
    name; two-sided and one-sided limits that exist are taken."""
    assert not _failures("bound-variables-true.yaml", backend)


def test_a_bound_variable_takes_its_assumptions_from_its_range():
    """Issue 10 item 1: real (integer in a sum), and of one sign only when both bounds have it."""
    parser = _parser({"x": "positive", "n": {"integer": True, "positive": True}, "b": "positive"})
    x = parser.table.names["x"]
    whole = parser.expression("integrate(x, (x, -1, 1))").limits[0][0]
    assert whole != x and whole.is_real and whole.is_positive is None
    assert parser.expression("integrate(x, (x, 0, b))").limits[0][0].is_nonnegative
    assert parser.expression("integrate(x, (x, -b, -1))").limits[0][0].is_negative
    n = parser.expression("Sum(1/n**2, (n, -3, 3))").limits[0][0]
    assert n.is_integer and n.is_positive is None
    limit_variable = parser.expression("limit(x, x, 0)").args[1]
    assert limit_variable != x and limit_variable.is_positive is None


def test_maxima_names_a_bound_variable_apart():
    """Issue 10 item 1: Maxima's facts are per name; a bound x must not get the declared x's `> 0`."""
    parser = _parser({"x": "positive"})
    expr = parser.expression("x + integrate(Abs(x), (x, -1, 1))")
    names = maxima.NameTable()
    code = maxima.assumption_code([expr], (), names)
    bound = expr.atoms(sp.Integral).pop().limits[0][0]
    declared = parser.table.names["x"]
    assert names.symbol(bound) != names.symbol(declared)
    assert f"assume({names.symbol(declared)} > 0)" in code
    assert not any(names.symbol(bound) + " >" in line for line in code)


def test_subs_outside_the_declared_domain_is_refused():
    """Issue 10 item 1: subs(Abs(x), x, -1) with x: positive was -1 (Abs(x) is x there): refused at lint."""
    with pytest.raises(SpecError) as caught:
        load_problem(HOSTILE / "subs-outside-domain.yaml")
    message = str(caught.value)
    assert "abs-at-minus-one" in message and "'lhs'" in message and "declared positive" in message


@pytest.mark.parametrize("backend", BACKEND_NAMES)
def test_generated_names_are_fresh(backend):
    """Issue 10 item 8: an integration variable named e captured mpmath's e (E) in the numeric code; a
    declared x_where was the helper symbol of a `where` rewrite; `where: z != 0` made a complex z real."""
    assert not _failures("generated-names.yaml", backend)


@pytest.mark.parametrize("backend", BACKEND_NAMES)
def test_a_limit_is_two_sided(backend):
    """Issue 10 item 9: limit(Abs(x)/x, x, 0) = 1 was proved (the limit was from the right); a limit that
    does not exist (und, ind, infinity in Maxima, where und - und is 0) is equal to nothing."""
    assert not _failures("limits.yaml", backend)


def test_the_direction_of_a_limit():
    """Issue 10 item 9: limit(f, x, x0) is two-sided; "+" and "-" are one-sided; anything else is refused."""
    parser = _parser({"x": "real"})
    assert str(parser.expression("limit(Abs(x)/x, x, 0)").args[3]) == "+-"
    assert str(parser.expression('limit(Abs(x)/x, x, 0, "+")').args[3]) == "+"
    assert str(parser.expression('limit(Abs(x)/x, x, 0, "-")').args[3]) == "-"
    assert parser.expression('limit(Abs(x)/x, x, 0, "-")').doit() == -1
    for bad in ('limit(x, x, 0, "left")', "limit(x, x, 0, 1)", 'limit(x, x, 0, "+", "+")'):
        with pytest.raises(SpecError):
            parser.expression(bad)


def test_a_one_step_derivation_is_refused_at_lint():
    """Issue 10 item 10: a derivation of one step compared the step with itself and was proved."""
    path = HOSTILE / "one-step-derivation.yaml"
    with pytest.raises(SpecError) as caught:
        load_problem(path)
    assert caught.value.field == "steps" and caught.value.claim == "one-step"
    result = subprocess.run([sys.executable, "-m", "harness.cli", "lint", str(path)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "field 'steps'" in result.stderr and "Traceback" not in result.stderr
