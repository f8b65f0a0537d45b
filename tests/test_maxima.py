"""The Maxima backend (harness/backends/maxima/): translation, the long-lived process, prove_zero.

The translation is checked numerically: for the library's expressions (problems/ and
tests/cases/, collected in jet form through the real loader and the kinds' checks) and
for every function of the vocabulary (tests/maxima_corpus.yaml), Maxima's value at
random points equals mpmath's to 12 digits. Generic functions have no value; their
translation is checked symbolically (Maxima proves the product rule, and so on).
"""

from __future__ import annotations

import os
import random
import time
from fractions import Fraction
from pathlib import Path

import maxima_eval
import mpmath
import pytest
import sympy as sp
import yaml
from sympy.core.function import AppliedUndef

from harness.backends import maxima
from harness.backends import sympy_ladder as symbolic
from harness.backends.maxima import MaximaCrashed, MaximaTimeout, MaximaTranslationError, NameTable, to_maxima
from harness.language import vocabulary
from harness.language.parser import ExpressionParser
from harness.language.symbols import SymbolTable
from harness.numeric import evaluation as numeric

ROOT = Path(__file__).resolve().parent.parent
CORPUS = yaml.safe_load((Path(__file__).parent / "maxima_corpus.yaml").read_text(encoding="utf-8"))

needs_maxima = pytest.mark.skipif(not maxima.available(),
                                  reason="maxima is not installed (apt-get install -y maxima)")

DIGITS = mpmath.mpf(10) ** -12


def agree(a, b):
    return abs(a - b) <= DIGITS * max(1, abs(a), abs(b))


def parse_group(symbols, texts):
    table = SymbolTable.build(symbols, [], file="tests/maxima_corpus.yaml")
    parser = ExpressionParser(table)
    return table, [parser.expression(t) for t in texts]


def draw(declaration, rng):
    """A random sample value for a declaration, on the harness's 1e-4 grid."""
    lo, hi = declaration.sampling_range
    if declaration.domain == "integer":
        return rng.randint(int(lo), int(hi))

    def real():
        while True:
            v = Fraction(rng.randint(int(lo * 10_000), int(hi * 10_000)), 10_000)
            if v != 0 or declaration.domain not in ("positive", "nonzero"):
                return v

    return (real(), real()) if declaration.domain == "complex" else real()


# --------------------------------------------------------------------------------------
# the library, in jet form, through the real loader and the kinds' own checks
# --------------------------------------------------------------------------------------

def library_pairs():
    """(claim, lhs, rhs) in jet form for every comparison the library's checks make."""
    from conftest import load_case_file

    from harness.engine import Engine
    from harness.language.errors import SpecError
    from harness.language.kinds import all_kinds
    from harness.language.spec import load_problem
    from harness.language.verdicts import Outcome, Part, Verdict
    from harness.settings import Settings

    class Recorder(Engine):
        """An engine that records what it is asked to decide instead of deciding it."""

        def __init__(self, claim, sink):
            super().__init__(claim, Settings())
            self.sink = sink

        def compare(self, comparisons, what="part"):
            where = [self.jet(c) for c in self.claim.where]
            for comparison in comparisons:
                for l, r in comparison.pairs:
                    self.sink.append((self.claim, self.jet(l), self.jet(r), where))
            return Outcome.of_parts([Part(c.label, Verdict.PROVED) for c in comparisons], what)

        def decide(self, comparison):
            return self.compare([comparison]).parts[0]

        def nonvanishing(self, label, expr):
            self.sink.append((self.claim, self.jet(expr), None, []))
            return Part(label, Verdict.PROVED)

        def value(self, label, expr, target, rel_tol, abs_tol):
            self.sink.append((self.claim, self.jet(expr), self.jet(target), []))
            return Part(label, Verdict.PROVED)

    problems = []
    for path in sorted((ROOT / "problems").rglob("*.yaml")):
        try:  # other engineers edit the library: a file that does not load is not this test's business
            problems.append(load_problem(path))
        except SpecError:
            pass
    problems += [load_case_file(p)[0] for p in sorted((ROOT / "tests" / "cases").glob("*.yaml"))]
    sink = []
    kinds = all_kinds()
    for problem in problems:
        for claim in problem.claims:
            try:
                kinds[claim.kind].check(claim, Recorder(claim, sink))
            except Exception:
                pass
    return sink


@pytest.fixture(scope="module")
def library():
    return library_pairs()


def numeric_library_exprs(pairs, limit=160):
    """Distinct library expressions that have a value and a Maxima translation (no generic functions, no
    nsolve or matrix exponential, which Maxima refuses), at most `limit`."""
    seen, found = set(), []
    for claim, lhs, rhs, _ in pairs:
        for e in (lhs, rhs):
            if not isinstance(e, sp.Basic) or isinstance(e, sp.MatrixBase) or e.is_Rational:
                continue
            if e.has(AppliedUndef, sp.Derivative, sp.Subs, vocabulary.NSolve, vocabulary.MatrixExpEntry) or e in seen:
                continue
            seen.add(e)
            found.append((claim, e))
    # Interesting ones first: special functions, integrals, sums, limits, then the rest.
    rank = lambda item: -sum(1 for n in sp.preorder_traversal(item[1]) if isinstance(n, (sp.Function, sp.Integral, sp.Sum, sp.Limit)))
    found.sort(key=rank)
    return found[:limit]


# --------------------------------------------------------------------------------------
# translation (no Maxima needed)
# --------------------------------------------------------------------------------------

def test_numbers_and_constants_are_exact():
    assert to_maxima(sp.Rational(3, 7)) == "3/7"
    assert to_maxima(sp.Float(0.1)) == "3602879701896397/36028797018963968"  # the binary value, exactly
    assert to_maxima(sp.Float("2.5")) == "5/2"
    assert to_maxima(sp.pi) == "%pi" and to_maxima(sp.E) == "%e" and to_maxima(sp.I) == "%i"
    assert to_maxima(sp.oo) == "inf" and to_maxima(-sp.oo) == "minf"
    assert to_maxima(sp.exp(sp.Symbol("x"))) == "exp(v_x)"


def test_elliptic_parameter_convention():
    m, phi = sp.symbols("m phi")
    assert to_maxima(sp.elliptic_k(m)) == "elliptic_kc(v_m)"
    assert to_maxima(sp.elliptic_e(m)) == "elliptic_ec(v_m)"
    assert to_maxima(sp.elliptic_e(phi, m)) == "elliptic_e(v_phi, v_m)"


def test_names_are_safe_and_one_to_one():
    names = NameTable()
    clashing = [sp.Symbol(n) for n in ("gamma", "beta", "zeta", "E", "I", "e", "i", "t", "lambda", "inf", "pi", "diff")]
    printed = {to_maxima(s, names) for s in clashing}
    assert len(printed) == len(clashing) and all(p.startswith("v_") for p in printed)
    # different SymPy symbols with one name (assumptions, Dummies) stay different
    a, b, d = sp.Symbol("x"), sp.Symbol("x", positive=True), sp.Dummy("x")
    assert len({to_maxima(s, names) for s in (a, b, d)}) == 3
    # names that are not Maxima identifiers
    assert to_maxima(sp.Symbol("f.a0"), names) == "v_f_x2e_a0"
    f = sp.Function("gamma")
    assert to_maxima(f(a), names) == "f_gamma(v_x)"
    assert names.show("f_gamma(v_x)+v_gamma") == "gamma(x)+gamma"


def test_unknown_nodes_are_refused():
    x = sp.Symbol("x")
    for expr in (sp.Piecewise((x, x > 0), (0, True)), sp.besselj(0, x), sp.zeta(x), sp.nan, sp.zoo,
                 vocabulary.NSolve(sp.Lambda(x, sp.cos(x) - x), 1), sp.Matrix([x])):
        with pytest.raises(MaximaTranslationError):
            to_maxima(expr)


def test_every_vocabulary_function_has_a_translation():
    x, y = sp.symbols("x y", positive=True)
    for name, (function, arities) in vocabulary.FUNCTIONS.items():
        if name in ("Matrix", "transpose", "det", "inv", "eye", "dot", "cross", "delta", "eps"):
            continue  # matrix operations are gone in jet form; eps and delta are below
        n = min(arities)
        expr = function(*[x / 3, y / 5][:n]) if n <= 2 else None
        assert isinstance(to_maxima(expr), str), name
    assert to_maxima(sp.LeviCivita(*sp.symbols("i j k", integer=True)))
    assert to_maxima(sp.KroneckerDelta(*sp.symbols("i j", integer=True))) == "kron_delta(v_i, v_j)"


def test_derivatives_integrals_sums_limits():
    x, y, n = sp.Symbol("x"), sp.Symbol("y"), sp.Symbol("n", integer=True)
    f = sp.Function("f")
    assert to_maxima(sp.Derivative(f(x, y), x, (y, 2))) == "diff(f_f(v_x, v_y), v_x, 1, v_y, 2)"
    assert to_maxima(sp.Integral(x, (x, 0, 1))) == "'integrate(v_x, v_x, 0, 1)"
    assert to_maxima(sp.Integral(x, (x, 0, 1)), nouns=False) == "integrate(v_x, v_x, 0, 1)"
    assert to_maxima(sp.Sum(1 / n**2, (n, 1, sp.oo))) == "'sum(v_n^(-2), v_n, 1, inf)"
    assert to_maxima(sp.Limit(sp.sin(x) / x, x, 0)) == "'cc_limit((v_x^(-1))*sin(v_x), v_x, 0, plus)"
    assert to_maxima(sp.Limit(1 / x, x, sp.oo)) == "'cc_limit(v_x^(-1), v_x, inf)"


# --------------------------------------------------------------------------------------
# numeric agreement with mpmath
# --------------------------------------------------------------------------------------

def _check_numeric(expr, declarations, rng, points=2, attempts=8):
    """Maxima's value equals mpmath's at `points` valid random points; returns how many were checked."""
    symbols = sorted(expr.free_symbols, key=lambda s: s.name)
    evaluator = numeric.Evaluator([expr], symbols)
    checked = 0
    for _ in range(attempts):
        if checked == points:
            break
        point = {s: draw(declarations[s], rng) for s in symbols}
        try:
            (expected,) = evaluator(point, 30)
        except numeric.InvalidPoint:
            continue
        try:
            value = maxima_eval.evaluate(expr, point, dps=30)
        except MaximaTimeout:  # Maxima found no value in time (an integral it cannot do): no verdict on the translation
            return None
        assert agree(expected, value), f"{expr} at {point}: mpmath {expected}, maxima {value}"
        checked += 1
    return checked


@needs_maxima
def test_library_expressions_agree_with_mpmath(library):
    exprs = numeric_library_exprs(library)
    vocabulary_exprs = sum(len(group["exprs"]) for group in CORPUS["numeric"])
    assert len(exprs) + vocabulary_exprs >= 130, f"only {len(exprs)} library expressions"
    rng = random.Random(20240611)
    checked, slow = 0, []
    for claim, expr in exprs:
        declarations = {**claim.problem.table.declarations, **claim.declarations}
        found = _check_numeric(expr, declarations, rng)
        if found is None:
            slow.append(claim.global_id)
        checked += bool(found)
    assert len(slow) <= 3, f"Maxima found no value in time for {slow}"
    assert checked >= min(100, len(exprs) - 10), f"only {checked} library expressions had a valid point"


@needs_maxima
@pytest.mark.parametrize("group", range(len(CORPUS["numeric"])))
def test_vocabulary_agrees_with_mpmath(group):
    spec = CORPUS["numeric"][group]
    table, exprs = parse_group(spec["symbols"], spec["exprs"])
    rng = random.Random(group)
    for text, expr in zip(spec["exprs"], exprs):
        assert _check_numeric(expr, table.declarations, rng, points=4, attempts=30) >= 1, text


def test_the_vocabulary_corpus_uses_every_function():
    used = set()
    for spec in CORPUS["numeric"]:
        for text in spec["exprs"]:
            used |= {name for name in vocabulary.FUNCTIONS if f"{name}(" in text}
    used |= {"integrate", "Sum", "limit"} & {w for spec in CORPUS["numeric"] for t in spec["exprs"] for w in
                                             ("integrate", "Sum", "limit") if w in t}
    matrix_only = {"Matrix", "transpose", "det", "inv", "eye", "dot", "cross", "eps", "delta"}
    assert set(vocabulary.FUNCTIONS) - matrix_only - used == set()


@needs_maxima
def test_levi_civita_and_kronecker_delta_values():
    i, j, k = sp.symbols("i j k", integer=True)
    eps = sp.LeviCivita(i, j, k)
    for values in [(1, 2, 3), (2, 1, 3), (3, 1, 2), (1, 1, 2), (3, 2, 1)]:
        point = dict(zip((i, j, k), values))
        assert maxima_eval.evaluate(eps, point) == sp.LeviCivita(*values)
        assert maxima_eval.evaluate(sp.KroneckerDelta(i, j), point) == (1 if values[0] == values[1] else 0)


# --------------------------------------------------------------------------------------
# generic functions: translated consistently, checked symbolically
# --------------------------------------------------------------------------------------

x_, y_ = sp.symbols("x y", real=True)
f_, g_, h_ = sp.Function("f"), sp.Function("g"), sp.Function("h")
D = lambda e, *v: sp.Derivative(e, *v)  # unevaluated: Maxima does the calculus

GENERIC_TRUE = [
    D(f_(x_) * g_(x_), x_) - (D(f_(x_), x_) * g_(x_) + f_(x_) * D(g_(x_), x_)),
    D(f_(x_) / g_(x_), x_) - (D(f_(x_), x_) * g_(x_) - f_(x_) * D(g_(x_), x_)) / g_(x_) ** 2,
    D(h_(x_, y_), x_, y_) - D(h_(x_, y_), y_, x_),
    D(f_(x_) ** 3, (x_, 2)) - (6 * f_(x_) * D(f_(x_), x_) ** 2 + 3 * f_(x_) ** 2 * D(f_(x_), (x_, 2))),
    D(sp.sin(f_(x_)), x_) - sp.cos(f_(x_)) * D(f_(x_), x_),
    D(sp.exp(h_(x_, y_)), x_, y_) - sp.exp(h_(x_, y_)) * (D(h_(x_, y_), x_) * D(h_(x_, y_), y_) + D(h_(x_, y_), x_, y_)),
    # the chain rule through SymPy's Subs (what jet form holds for f(x^2)')
    sp.diff(f_(x_ ** 2), x_) - 2 * x_ * sp.Subs(D(f_(y_), y_), y_, x_ ** 2),
]
GENERIC_FALSE = [
    D(f_(x_) ** 2, x_) - 2 * D(f_(x_), x_),
    D(h_(x_, y_), x_) - D(h_(x_, y_), y_),
    D(f_(x_) * g_(x_), x_) - D(f_(x_), x_) * D(g_(x_), x_),
]


@needs_maxima
@pytest.mark.parametrize("expr", GENERIC_TRUE, ids=range(len(GENERIC_TRUE)))
def test_generic_function_identities_are_proved(expr):
    result = maxima.prove_zero(expr, budget=20, per_strategy=10)
    assert result.result == "zero", result


@needs_maxima
@pytest.mark.parametrize("expr", GENERIC_FALSE, ids=range(len(GENERIC_FALSE)))
def test_generic_function_non_identities_are_not_proved(expr):
    assert maxima.prove_zero(expr, budget=20, per_strategy=10).result != "zero"


@needs_maxima
def test_library_identities_with_generic_functions(library):
    """Where SymPy proves a library difference that has generic functions, Maxima proves it too."""
    seen, tried = set(), 0
    for claim, lhs, rhs, where in library:
        if rhs is None or not claim.expect:
            continue
        d = lhs - rhs
        if d == 0 or not d.has(AppliedUndef) or d in seen:
            continue
        seen.add(d)
        if symbolic.prove_zero(d, budget=5, per_strategy=2).result != "zero":
            continue
        tried += 1
        result = maxima.prove_zero(d, budget=20, per_strategy=10, assumptions=where)
        assert result.result == "zero", (claim.global_id, str(d), result)
    assert tried >= 5


# --------------------------------------------------------------------------------------
# prove_zero
# --------------------------------------------------------------------------------------

@needs_maxima
def test_prove_zero_true_false_and_constant():
    x, y = sp.symbols("x y", real=True)
    ok = maxima.prove_zero(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1, budget=20, per_strategy=10)
    assert (ok.result, ok.backend) == ("zero", "maxima") and ok.strategy
    assert maxima.prove_zero((x + y) ** 2 - x ** 2 - y ** 2, budget=20, per_strategy=10).result == "unknown"
    constant = maxima.prove_zero(sp.Integral(sp.exp(-x ** 2), (x, -sp.oo, sp.oo)) - 2, budget=20, per_strategy=10)
    assert constant.result == "nonzero" and "sqrt(%pi)" in constant.residue
    integral = maxima.prove_zero(sp.Integral(x ** 2 * sp.exp(-x ** 2), (x, -sp.oo, sp.oo)) - sp.sqrt(sp.pi) / 2,
                                 budget=20, per_strategy=10)
    assert integral.result == "zero" and integral.strategy == "nouns"
    series = maxima.prove_zero(sp.Sum(1 / sp.Symbol("n", integer=True) ** 2, (sp.Symbol("n", integer=True), 1, sp.oo))
                               - sp.pi ** 2 / 6, budget=20, per_strategy=10)
    assert series.result == "zero"


@needs_maxima
def test_assumptions_from_symbols_and_where_and_no_leak():
    r = sp.Symbol("r", positive=True)
    x = sp.Symbol("r", real=True)  # the same name, no sign: must not inherit r > 0
    assert maxima.prove_zero(sp.sqrt(r ** 2 * x ** 2) - r * sp.Abs(x), budget=20, per_strategy=10).result == "zero"
    assert maxima.prove_zero(sp.sqrt(x ** 4) - x ** 2, budget=20, per_strategy=10).result == "zero"
    t = sp.Symbol("t", real=True)
    # sqrt(t^2) = t needs t > 0: from a `where` condition, then not for the next claim
    d = sp.Abs(t) - t
    assert maxima.prove_zero(d, budget=20, per_strategy=10, assumptions=[t > 0]).result == "zero"
    assert maxima.prove_zero(d, budget=20, per_strategy=10).result == "unknown"
    assert maxima.prove_zero(d, budget=20, per_strategy=10, assumptions=[t < 0]).result == "unknown"
    n = sp.Symbol("n", integer=True)
    assert maxima.prove_zero(sp.sin(sp.pi * n), budget=20, per_strategy=10).result == "zero"
    assert maxima.prove_zero(sp.sin(sp.pi * sp.Symbol("n", real=True)), budget=20, per_strategy=10).result != "zero"
    reply = maxima.session().request(maxima.result_statement("string(facts())", "string(contexts)"), 10)
    assert reply.fields[0] == "[]", reply


@needs_maxima
@pytest.mark.parametrize("text", CORPUS["sound"][0]["cases"])
def test_branch_traps_are_never_zero(text):
    _, (expr,) = parse_group(CORPUS["sound"][0]["symbols"], [text])
    result = maxima.prove_zero(expr, budget=20, per_strategy=10)
    assert result.result != "zero", (text, result)


def _split_case(case):
    table, (lhs, rhs) = parse_group(case["symbols"], [case["lhs"], case["rhs"]])
    parser = ExpressionParser(table)
    return lhs - rhs, [parser.condition(c) for c in case.get("where", [])]


@needs_maxima
@pytest.mark.parametrize("case", CORPUS["split"], ids=[c["id"] for c in CORPUS["split"]])
def test_one_backend_proves_what_the_other_cannot(case):
    """The measured split: `proves` names the backend that proves it; the other one cannot.

    Both sides are re-measured every time: each case takes a few seconds.
    """
    d, where = _split_case(case)
    d = d.xreplace(symbolic.assumptions_from(where, d.free_symbols))  # as Engine.prove does
    m = maxima.prove_zero(d, budget=10, per_strategy=4, assumptions=where)
    if case["proves"] == "maxima":
        assert (m.result, m.strategy) == ("zero", case["maxima_strategy"]), m
        s = symbolic.prove_zero(d, budget=10, per_strategy=5)
        assert s.result == case["sympy_result"], s
    else:
        assert m.result != "zero", m
        # Room to spare: SymPy's time on these varies by a second or two from run to run (term order)
        s = symbolic.prove_zero(d, budget=30, per_strategy=15)
        assert (s.result, s.strategy) == ("zero", case["sympy_strategy"]), s


def test_the_split_has_five_cases_each_way_counted():
    assert len(CORPUS["split"]) >= 5
    assert {c["proves"] for c in CORPUS["split"]} == {"maxima", "sympy"}


def test_prove_zero_refuses_untranslatable_quietly():
    x = sp.Symbol("x")
    result = maxima.prove_zero(sp.besselj(0, x) - 1, budget=5, per_strategy=2)
    assert result.result == "unknown" and result.residue.startswith("not translated")


# --------------------------------------------------------------------------------------
# the process
# --------------------------------------------------------------------------------------

@pytest.fixture()
def fresh():
    s = maxima.MaximaSession()
    yield s
    s.close()


def _ask(s, code, timeout=10):
    return s.request(code + "\n" + maxima.result_statement(*( ["string(cc_out)"])), timeout).fields[0]


@needs_maxima
def test_many_requests_on_one_process(fresh):
    answers = [_ask(fresh, f"cc_out: expand((a + {k})^2)$") for k in range(200)]
    assert answers[3] == "a^2+6*a+9"
    assert fresh.restarts == 0 and fresh.generation == 1


@needs_maxima
def test_a_hang_is_cut_and_the_next_request_works(fresh):
    _ask(fresh, "cc_out: 1$")
    pid = fresh.pid
    start = time.monotonic()
    with pytest.raises(MaximaTimeout):
        fresh.request("cc_out: factor(expand((x + y + z + w + 1)^300))$\n" + maxima.result_statement("1"), 1.0)
    assert time.monotonic() - start < 5
    assert _ask(fresh, "cc_out: 2 + 2$") == "4"
    assert fresh.pid != pid and fresh.restarts == 1
    # a prove_zero step that hangs costs that step only
    x, y, z, w = sp.symbols("x y z w", real=True)
    huge = (x + y + z + w + 1) ** 300 - (x + y + z + w + 2) ** 300  # small here, hopeless to expand
    result = maxima.prove_zero(huge, budget=3, per_strategy=0.5, maxima=fresh)
    assert result.result == "unknown" and "timeout" in result.residue and result.seconds < 6, result
    assert maxima.prove_zero(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1, budget=20, per_strategy=10, maxima=fresh).result == "zero"


@needs_maxima
def test_a_crash_is_recovered(fresh):
    _ask(fresh, "cc_out: 1$")
    os.kill(fresh.pid, 9)
    time.sleep(0.2)
    assert _ask(fresh, "cc_out: 3*3$") == "9"  # noticed before the request: restarted, no error
    pid = fresh.pid
    with pytest.raises(MaximaCrashed):  # dies in the middle of a request: that request fails
        fresh.request(':lisp (si::bye 3)\n' + maxima.result_statement("1"), 10)
    assert _ask(fresh, "cc_out: 5*5$") == "25" and fresh.pid != pid


@needs_maxima
def test_garbage_is_recovered(fresh):
    with pytest.raises(MaximaCrashed):  # no result line at all
        fresh.request("cc_out: 1$", 10)
    with pytest.raises(MaximaCrashed):  # two result lines
        fresh.request(maxima.result_statement("1") + maxima.result_statement("2"), 10)
    with pytest.raises((MaximaCrashed, MaximaTimeout)):  # an unterminated string swallows the sentinel
        fresh.request('cc_out: "abc$', 2)
    assert _ask(fresh, "cc_out: 6*7$") == "42"
    # a question Maxima would ask is an error, not a wait for an answer
    reply = fresh.request("cc_r: errcatch(integrate(x^n, x))$\n" + maxima.result_statement("string(cc_r)"), 10)
    assert reply.fields == ["[]"] and "asked a question" in reply.chatter


@needs_maxima
def test_a_forked_worker_gets_its_own_process():
    parent = maxima.session()
    maxima.prove_zero(sp.sin(sp.Symbol("x")) ** 2 + sp.cos(sp.Symbol("x")) ** 2 - 1, budget=20, per_strategy=10)
    parent_pid = parent.pid
    read, write = os.pipe()
    child = os.fork()
    if child == 0:  # the worker: must not talk to the parent's Maxima
        try:
            s = maxima.session()
            answer = _ask(s, "cc_out: 7*6$")
            os.write(write, f"{s.pid} {answer}".encode())
        finally:
            os._exit(0)
    os.close(write)
    os.waitpid(child, 0)
    child_pid, answer = os.read(read, 100).decode().split()
    os.close(read)
    assert answer == "42" and int(child_pid) != parent_pid
    assert parent.pid == parent_pid and _ask(parent, "cc_out: 1 + 1$") == "2"


@needs_maxima
def test_version_and_available():
    assert maxima.available()
    assert maxima.version().startswith("Maxima 5.")
