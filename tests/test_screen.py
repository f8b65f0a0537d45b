"""Issue 11 item 3: the double-precision screen (harness/numeric/screen.py) says "agree" only where the
sides clearly agree in floating point, and hands every other point to mpmath."""

from fractions import Fraction
from pathlib import Path

import sympy as sp
from conftest import load_case_file
from test_soundness_sampling import HOSTILE, _check

from harness.numeric import evaluation
from harness.numeric.screen import Screen
from harness.runner import check_claim, run_claims
from harness.settings import Settings

x, y, a = sp.symbols("x y a", real=True)


def screen(lhs, rhs, symbols=(x,)):
    return Screen(evaluation.Sides([(lhs, rhs)], list(symbols)), evaluation.REL_TOL)


def test_clear_agreement_is_accepted():
    assert screen(sp.sin(x) ** 2 + sp.cos(x) ** 2, sp.Integer(1))({x: Fraction(3, 7)}) is True
    assert screen(sp.Integral(y * x, (y, 0, x)), x ** 3 / 2)({x: Fraction(5, 4)}) is True


def test_everything_unclear_goes_to_mpmath():
    point = {x: Fraction(3, 2)}
    assert screen(x * (1 + sp.Rational(1, 10 ** 6)), x)(point) is None          # a real difference
    assert screen(x * (1 + sp.Rational(1, 10 ** 10)), x)(point) is None         # inside the tolerance, not by far
    assert screen(2 * sp.exp(-800 - x ** 2), sp.exp(-800 - x ** 2))(point) is None  # underflow: 0.0 = 0.0
    assert screen(10 ** 20 * (1 + x) ** 2 - 10 ** 20 * (x ** 2 + 2 * x + 1) + x, x)(point) is None  # cancellation
    assert screen(sp.sqrt(x), sp.sqrt(x))({x: Fraction(-2)}) is None            # a complex value
    assert screen(1 / (x - 1), 1 / (x - 1))({x: Fraction(1)}) is None           # a pole
    assert screen(sp.exp(x), sp.exp(x))({x: Fraction(10 ** 6)}) is None       # an overflow
    assert screen(sp.besselj(0, x), sp.besselj(0, x))(point) is None            # a function it cannot print
    assert screen(x, x)({x: (Fraction(1), Fraction(2))}) is None                # a complex sample value
    assert screen(sp.Integral(1 / sp.sqrt(sp.Abs(y - x)), (y, 0, 2)), sp.Integer(1))(point) is None  # no quadrature


def test_false_claims_that_fool_double_precision_are_still_refuted():
    _check("double-precision.yaml")


def test_a_part_a_backend_proved_is_sampled_as_a_check():
    """Settings.sanity_samples points for a part a backend reduced to zero, in the quick pass or in its full
    ladder (an integral is not evaluated in the quick pass: its search stops at as many before the ladders);
    every sample for a part no backend proves (the binomial theorem for every n: numeric)."""
    problem, _ = load_case_file(HOSTILE / "double-precision.yaml")
    claims = {c.id: c for c in problem.claims}
    identities, _ = load_case_file(Path(__file__).parent / "cases" / "identity.yaml")
    binomial = next(c for c in identities.claims if c.id == "binomial-theorem")
    settings = Settings(samples=60, seed=0, timeout=30.0)  # the binomial theorem spends each backend's budget
    quick, integral, numeric = run_claims([claims["polynomial-true"], claims["integral-true"], binomial],
                                          settings, jobs=1)
    assert quick["verdict"] == "proved" and quick["steps"][0]["valid_samples"] == settings.sanity_samples == 12
    assert integral["verdict"] == "proved" and integral["steps"][0]["valid_samples"] == 12
    assert numeric["verdict"] == "numeric" and numeric["steps"][0]["valid_samples"] == 60


def test_a_whole_search_judges_no_point_twice(monkeypatch):
    """The whole search of a part no backend proves begins with the points of its first look: each point
    is judged once (a sum evaluated at n up to 1000 is not evaluated again)."""
    from harness import engine
    judged = []
    build = engine._probe

    def counting(*args):
        probe = build(*args)

        def counted(point):
            judged.append(tuple(point.items()))
            return probe(point)
        return counted

    monkeypatch.setattr(engine, "_probe", counting)
    identities, _ = load_case_file(Path(__file__).parent / "cases" / "identity.yaml")
    binomial = next(c for c in identities.claims if c.id == "binomial-theorem")
    outcome = check_claim(binomial.parse(), Settings(samples=60, seed=0, timeout=20.0, backends=("sympy",)))
    assert outcome.verdict == "numeric" and outcome.parts[0].valid_samples == 60
    assert len(judged) == len(set(judged)) > Settings(samples=60).sanity_samples
