"""Issue 10, the numeric half of soundness: hostile specs under tests/hostile/sampling/, each claim with
the verdict (or the verdicts allowed) it must get, run through the real loader and runner."""

from fractions import Fraction
from pathlib import Path

import pytest
import sympy as sp
from conftest import load_case_file
from hypothesis import given, settings
from hypothesis import strategies as st

from harness.language.symbols import Declaration
from harness.numeric import sampling
from harness.runner import run_claims
from harness.settings import Settings

HOSTILE = Path(__file__).parent / "hostile" / "sampling"


def _check(name, **kw):
    problem, expectations = load_case_file(HOSTILE / name)
    results = run_claims(problem.claims, Settings(**{"samples": 60, "seed": 0, "timeout": 60.0, **kw}), jobs=1)
    failures = []
    for result, claim in zip(results, problem.claims):
        expected = expectations[claim.id]
        allowed = expected["verdict"] if isinstance(expected["verdict"], list) else [expected["verdict"]]
        if result["verdict"] not in allowed:
            failures.append(f"{claim.id}: {result['verdict']}, expected {allowed} ({result['detail']})")
        elif result["verdict"] == "refuted":
            example = result["counterexample"] or {}
            missing = [s for s in expected.get("counterexample", []) if s not in example.get("point", {})]
            if missing or (expected.get("functions") and not example.get("functions")):
                failures.append(f"{claim.id}: counterexample {example} lacks {missing or 'functions'}")
    assert not failures, "\n".join(failures)
    return {claim.id: result for claim, result in zip(problem.claims, results)}


def test_sampling_reaches_the_whole_domain():
    """Issue 10 item 3: claims false only beyond [-5, 5], for integers beyond [-5, 5], or within 1e-6 of a
    pole are refuted; an explicit range and a positive flag stay hard bounds; counterexamples still shrink."""
    results = _check("domain.yaml")
    point = results["true-only-below-seven"]["counterexample"]["point"]
    assert float(point["x"]) > 7 and len(point["x"]) <= 8, point  # shrunk to a short number, not 1234.5678
    assert abs(int(results["product-of-eleven-consecutive"]["counterexample"]["point"]["n"])) == 6  # shrunk


def test_domain_strategies_respect_hard_bounds():
    """Issue 10 item 3: wide draws keep to the flags and explicit ranges, and do reach beyond the defaults."""
    cases = [Declaration("x"), Declaration("r", frozenset({"positive"})),
             Declaration("w", frozenset({"real"}), range=(-1.0, 1.0)),
             Declaration("n", frozenset({"integer"})), Declaration("m", frozenset({"integer", "positive"}))]
    seen = {d.name: [] for d in cases}

    @settings(max_examples=300, database=None, derandomize=True)
    @given(st.tuples(*[sampling.strategy_for(d) for d in cases]))
    def draw(values):
        for d, v in zip(cases, values):
            seen[d.name].append(v)

    draw()
    assert max(abs(v) for v in seen["x"]) > 100 and 0 < min(abs(v) for v in seen["x"] if v) < 1e-5
    assert min(seen["r"]) > 0 and max(seen["r"]) > 100
    assert all(-1 <= v <= 1 for v in seen["w"])
    assert max(abs(v) for v in seen["n"]) > 5 and min(seen["m"]) >= 1


def test_a_first_look_is_the_beginning_of_the_whole_search():
    """Issue 11 item 2: search(enough=k) stops at k valid points, the first k of the whole search with the same
    seed (the engine looks at them before the backends' full ladders, and a whole search meets them again);
    a counterexample among them is found and shrunk as the whole search finds and shrinks it."""
    x, y = sp.symbols("x y", real=True)
    declarations = {x: Declaration("x"), y: Declaration("y", frozenset({"positive"}))}

    def probe(tried, fails=lambda point: False):
        def look(point):
            tried.append(point)
            return {"at": dict(point)} if fails(point) else True
        return look

    first, whole = [], []
    look = sampling.search(probe(first), declarations, samples=60, seed_value=7, enough=12)
    everything = sampling.search(probe(whole), declarations, samples=60, seed_value=7)
    assert look.stopped and look.valid == 12 and len(first) == 12
    assert not everything.stopped and everything.valid == 60 and whole[:12] == first
    assert any(point[x] > 4 for point in first[7:]) and not any(point[x] > 4 for point in first[:7])

    def fails(point):  # first met at the 8th point, then shrunk over points that agree: a shrink is never cut
        return point[x] > 4
    found = [sampling.search(probe([], fails), declarations, samples=60, seed_value=7, **extra)
             for extra in ({"enough": 12}, {})]
    assert found[0].point is not None and not found[0].stopped and found[0].point == found[1].point
    assert found[0].valid > 12, "the shrink went on past `enough` points that agree"


def test_the_points_of_a_seed_do_not_depend_on_the_modules_loaded(tmp_path, monkeypatch):
    """Issue 12: the same seed gives the same points in every process (a Dask worker imports other modules of
    the harness than `claimcheck run`). hypothesis would otherwise mix in the literal constants of every local
    module loaded (here one full of integers the grid of the reals could draw)."""
    x, y = sp.symbols("x y", real=True)
    declarations = {x: Declaration("x"), y: Declaration("y", frozenset({"positive"}))}

    def points():
        tried = []
        sampling.search(lambda point: tried.append(point) or True, declarations, samples=60, seed_value=3)
        return tried

    before = points()
    (tmp_path / "constants_elsewhere.py").write_text(
        "NUMBERS = [" + ", ".join(str(k) for k in range(-49_000, 49_000, 977)) + "]\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    __import__("constants_elsewhere")
    assert points() == before
    # Turned off for our searches only: the hypothesis tests of a project beside the plugin keep them.
    from hypothesis.internal.conjecture import providers
    if hasattr(providers, "_get_local_constants"):  # hypothesis >= 6.131
        assert -49_000 in providers._get_local_constants().integers


def test_a_shrunk_counterexample_that_fails_its_recheck_gives_way_to_one_met_before(monkeypatch):
    """Issue 12: a shrink may end on a point whose disagreement cannot be certified at 200 digits; the claim is
    then refuted at the last point met before it that can be (here the recheck is made to refuse the shrunk
    point), not left inconclusive with "only k valid samples"."""
    from harness import engine
    from harness.language.spec import build_problem

    spec = {"source": {"document": "tests", "chapter": 0, "problem": "recheck", "page": 1},
            "symbols": {"x": "real"},
            "claims": [{"id": "beyond-two", "kind": "identity", "text": "|x - 2| = 2 - x (false for x > 2)",
                        "lhs": "Abs(x - 2)", "rhs": "2 - x"}]}
    settings = Settings(samples=40, seed=0, backends=("sympy",))

    def counterexample():
        (claim,) = build_problem(spec, "recheck.yaml").claims
        (result,) = run_claims([claim], settings, jobs=1)
        assert result["verdict"] == "refuted", result["detail"]
        return result["counterexample"]["point"]

    shrunk = counterexample()
    recheck = engine.Engine._recheck

    def refusing_the_shrunk_one(sides, point, info, tolerance):
        if {s.name: v for s, v in point.items()} == {name: Fraction(v) for name, v in shrunk.items()}:
            return False
        return recheck(sides, point, info, tolerance)
    monkeypatch.setattr(engine.Engine, "_recheck", staticmethod(refusing_the_shrunk_one))
    other = counterexample()
    assert other != shrunk  # the refusal reached the claim's worker (it is forked: nothing comes back but its record)
    assert Fraction(other["x"]) > 2  # a true counterexample
    assert engine._rechecked_first([(1, "a"), (2, "b"), (3, "c"), (4, "d"), (5, "e"), (6, "f")]) == [
        (6, "f"), (5, "e"), (4, "d"), (3, "c"), (1, "a")]


def test_a_strategy_is_built_once_per_declaration():
    """Issue 11 item 3: declarations alike but for their names (a generic function's coefficients) share one
    strategy, built and validated once; another flag or range or singular point is another strategy."""
    same = sampling.strategy_for(Declaration("a"))
    assert sampling.strategy_for(Declaration("b")) is same
    assert all(sampling.strategy_for(other) is not same for other in (
        Declaration("a", frozenset({"positive"})), Declaration("a", range=(-1.0, 1.0))))
    assert sampling.strategy_for(Declaration("a"), [Fraction(1)]) is not same


def test_complex_generic_functions_take_complex_values():
    """Issue 10 item 4 (sampling half): sqrt(f**2) = Abs(f) with f declared complex is refuted by sampling
    (SymPy only: declaring f complex to Maxima is the other half of the item)."""
    _check("complex-function.yaml", backends=("sympy",))


def test_tolerance_follows_the_scale_of_the_terms():
    """Issue 10 item 5: hbar*omega = 2*hbar*omega with hbar = 1.05e-34 (given, or a tiny declared range) is
    refuted; an equation of motion multiplied by hbar is still proved (its factor hbar is not zero)."""
    _check("scale.yaml")


def test_precision_is_raised_before_a_disagreement_counts():
    """Issue 10 item 6: cosh(140)^2 - sinh(140)^2 = 1 and (y + 1e40)^2 - (y - 1e40)^2 = 4e40 y are proved,
    not refuted or in conflict; the same expressions with a wrong right-hand side are still refuted."""
    _check("precision.yaml")


def test_a_quadrature_that_misses_a_peak_is_no_counterexample():
    """Issue 10 item 7: a normal density of width 1e-8 is not refuted by a quadrature that misses its peak;
    a false integral claim still is. (A long timeout: the symbolic ladder must get its turn on a loaded machine.)"""
    _check("quadrature.yaml", timeout=150.0)


def test_a_side_that_lost_its_digits_inside_a_term_is_no_counterexample():
    """Issue 10 item 6: inv(exp(B)) = exp(-B) at B = (1 1; 1 -1000) loses ~430 digits in the determinant of
    exp(B), so that at 30, 50 and 200 digits one entry of inv(exp(B)) is garbage far smaller than the entry of
    exp(-B), and the difference (dominated by exp(-B)) looks stable: the library's true claim
    4.10-matrix-exponential/inverse was refuted at this point. Each side must keep its own digits."""
    import sympy as sp

    from harness.language.vocabulary import _exp
    from harness.numeric import evaluation as numeric
    a, d = sp.symbols("a d", real=True)
    B = sp.Matrix([[a, 1], [1, d]])
    lhs, rhs = _exp(B).adjugate() / _exp(B).det(method="berkowitz"), _exp(-B)
    sides = numeric.Sides(list(zip(lhs, rhs)), [a, d])
    assert numeric.judge(sides, {a: 1, d: -1000}) in (True, None)  # agrees, or unsettled by 800 digits
    _check("cancellation-in-a-term.yaml")


def test_a_cancellation_inside_a_term_of_a_matrix_exponential_is_no_counterexample():
    """Issue 12, found by the 10x synthetic library: the true e^(CBC^-1) = C e^B C^-1 (B = (a b; b a)) was refuted at
    a = 1, b = -10^6, p = q = r = 1, s = 0. There entry (0, 0) of C e^B C^-1 is e^(a+b), a sum of two entries of e^B
    of size e^(10^6) inside one term of the side (a product): mpmath computes it as 0 at every precision (and both
    sides' digits settle), so only SymPy's own adaptive precision can tell that it is not a number."""
    from harness.engine import Engine
    from harness.language.parser import ExpressionParser
    from harness.language.symbols import SymbolTable
    from harness.numeric import evaluation as numeric
    names = "a b p q r s"
    parser = ExpressionParser(SymbolTable.build({n: "real" for n in names.split()}, [], file="test"))
    B, C = "Matrix([[a, b], [b, a]])", "Matrix([[p, q], [r, s]])"
    lhs, rhs = parser.expression(f"exp({C}*{B}*inv({C}))"), parser.expression(f"{C}*exp({B})*inv({C})")
    symbols = sorted(lhs.free_symbols | rhs.free_symbols, key=lambda x: x.name)
    sides = numeric.Sides(list(zip(lhs, rhs)), symbols)
    point = dict(zip(symbols, (1, -10 ** 6, 1, 1, 1, 0)))
    verdict = numeric.judge(sides, point)
    assert verdict is not True and verdict is not None  # what mpmath alone concludes: entry 0 "disagrees"
    i, values, dps = verdict
    assert i == 0 and values[1] == 0 and values[0] > 0
    assert sides.certified_difference(i, point) is None  # SymPy cannot tell the difference from 0
    info = {"component": i, "values": values, "dps": dps}
    assert not Engine._recheck(sides, point, info, (numeric.REL_TOL, 0))


def test_a_quadrature_is_judged_against_the_size_of_its_integrand():
    """Issue 10 items 5 and 7: a quadrature has no absolute floor. An odd integrand's rounding residue is a
    cancellation (exactly 0, so that an outer integral does not integrate noise, and quickly: the 5.15 lamina's
    off-diagonal moment timed out before); a tiny integrand keeps all its digits; a missed narrow peak is no value."""
    import mpmath

    from harness.numeric import evaluation as numeric
    with mpmath.workdps(30):
        y = mpmath.mpf("0.3")
        assert numeric.adaptive_quad(lambda x: x * y, (-(2 - y), 2 - y)) == 0
        assert numeric.adaptive_quad(lambda y: numeric.adaptive_quad(lambda x: x * y, (-(2 - y), 2 - y)), (0, 2)) == 0
        tiny = numeric.adaptive_quad(lambda x: mpmath.mpf("1e-40") * x ** 2, (0, 1))
        assert abs(tiny - mpmath.mpf("1e-40") / 3) <= mpmath.mpf("1e-65")
        with pytest.raises(numeric.InvalidPoint):
            s = mpmath.mpf("1e-8")
            numeric.adaptive_quad(lambda x: mpmath.exp(-(x - 1) ** 2 / (2 * s ** 2)) / (mpmath.sqrt(2 * mpmath.pi) * s),
                                  (-mpmath.inf, mpmath.inf))


def test_a_cancellation_inside_one_term_is_no_counterexample():
    """Issue 10 item 6, by sampling alone: a residue inside one term that shrinks with the precision is a zero
    (10.17-projectile-hamilton-jacobi/initial-conditions had no valid sample without this rule); an exact zero
    computed as 0 through a cancellation deeper than every precision tried is not certified by SymPy's evalf,
    and so is no counterexample (1.9-gauge-transformation/motion-unaffected was a conflict at t = 1000)."""
    _check("residue.yaml", backends=())
    import sympy as sp

    from harness.numeric import evaluation as numeric
    y = sp.Symbol("y", real=True)
    sides = numeric.Sides([(y * (sp.cosh(1000 * y) ** 2 - sp.sinh(1000 * y) ** 2), y), (y + 1, y)], [y])
    assert sides(({y: 1}), 800)[0][0] == 0  # what mpmath computes, at every precision up to 800 digits
    assert sides.certified_difference(0, {y: 1}) is None
    assert abs(sides.certified_difference(1, {y: 1}) - 1) < 1e-14


def test_a_point_without_a_value_says_why():
    """mpmath raises a bare ZeroDivisionError in the quadrature of a divergent integral: a value claim's error
    read "cannot evaluate: ;"."""
    from harness.numeric import evaluation as numeric
    y = sp.Symbol("y", real=True)
    with pytest.raises(numeric.InvalidPoint, match="ZeroDivisionError"):
        numeric.Evaluator([sp.Integral(1 / y**2, (y, -1, 1))], [])({})


def test_a_limit_at_a_sample_point_is_confirmed_by_an_extrapolation():
    """The backends and the sample points took limits by the same algorithm (SymPy's): a wrong limit of SymPy's
    (issue sympy/sympy#25885 gave 1 for this one, which is exp(-1/2)) would have been proved and confirmed by
    every sample. Its value at a point now counts only once mpmath's extrapolation agrees, which a slow
    approach (x log x, with its logarithm) must still do."""
    from harness.numeric import evaluation as numeric
    from harness.numeric import limits
    y = sp.Dummy("y", real=True)
    wrong = sp.Limit((1 + 1 / y) ** (y**2) / sp.exp(y), y, sp.oo)
    with pytest.raises(numeric.InvalidPoint, match="mpmath's extrapolations 0.6065306597"):
        limits._extrapolation_agrees(wrong, sp.Integer(1))
    assert limits._extrapolation_agrees(wrong, sp.exp(-sp.Rational(1, 2))) == sp.exp(-sp.Rational(1, 2))
    slow = sp.Limit(y * sp.log(y), y, 0, "+")
    assert limits._extrapolation_agrees(slow, slow.doit()) == 0
