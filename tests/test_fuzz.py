"""Issue 10: a property-based fuzz test of the front door. Generated YAML documents and generated
expression strings (random trees over the vocabulary, random names, random nesting) are thrown at
`lint` and `run`: never a traceback, never a hang past the limits, and only the exit codes that
mean something (0 ok, 1 a claim did not meet its expectation, 2 an invalid spec, 5 nothing selected)."""

import signal
from contextlib import contextmanager

import pytest
import yaml
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harness.cli import main
from harness.language.kinds import all_kinds
from harness.language.vocabulary import ALL_NAMES, FUNCTIONS

DECLARED = ["x", "y", "t", "q", "p", "q_dot", "f", "a"]
NAMES = st.sampled_from(DECLARED) | st.sampled_from(ALL_NAMES) | st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,6}",
                                                                                   fullmatch=True)
NUMBERS = st.one_of(st.integers(-10**6, 10**6).map(str), st.sampled_from(["0", "1e100000000", "10**1000", "1.5",
                                                                          "2**(2**64)", "-0.0", "1/0"]))


def _call(children):
    name = st.sampled_from(sorted(FUNCTIONS) + ["diff", "integrate", "Sum", "limit", "subs", "PB", "Dt", "EL"])
    return st.tuples(name, st.lists(children, min_size=0, max_size=3)).map(lambda c: f"{c[0]}({', '.join(c[1])})")


def _binary(children):
    op = st.sampled_from(["+", "-", "*", "/", "**", "^", "==", "<", " and ", "."])
    return st.tuples(children, op, children).map(lambda t: f"({t[0]}{t[1]}{t[2]})")


EXPRESSIONS = st.recursive(NAMES | NUMBERS, lambda c: _call(c) | _binary(c) | c.map(lambda e: f"-{e}")
                           | st.lists(c, max_size=3).map(lambda xs: f"[{', '.join(xs)}]"), max_leaves=12)
MATRICES = st.lists(st.lists(EXPRESSIONS | NUMBERS, min_size=0, max_size=3), min_size=1, max_size=3)  # ragged too
TEXT = st.text(max_size=20)
IDS = st.from_regex(r"[a-z][a-z0-9-]{0,8}", fullmatch=True)
SCALARS = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True), TEXT, EXPRESSIONS)
VALUES = st.recursive(SCALARS, lambda c: st.lists(c, max_size=3) | st.dictionaries(TEXT | NAMES, c, max_size=3),
                      max_leaves=10)


EQUATIONS = st.tuples(EXPRESSIONS, EXPRESSIONS).map(lambda t: f"{t[0]} = {t[1]}")
BY_FIELD_TYPE = {  # the values a field of each type takes, valid or nearly so
    "Expr": EXPRESSIONS,
    "ExprArray": EXPRESSIONS | MATRICES,
    "ExprList": st.lists(EXPRESSIONS | MATRICES, min_size=1, max_size=3),
    "ExprMap": st.dictionaries(NAMES, EXPRESSIONS, min_size=1, max_size=3),
    "Equations": st.lists(EQUATIONS | EXPRESSIONS, min_size=1, max_size=3) | st.dictionaries(NAMES, EQUATIONS,
                                                                                               min_size=1, max_size=2),
    "Names": st.lists(NAMES, min_size=1, max_size=3),
}


CONDITIONS = st.tuples(EXPRESSIONS, st.sampled_from([" > ", " < ", " != ", " >= "]), EXPRESSIONS).map("".join)
EXTRAS = {"given": st.dictionaries(st.sampled_from(["a", "b", "c"]) | NAMES, EXPRESSIONS, min_size=1, max_size=3),
          "where": st.lists(CONDITIONS, min_size=1, max_size=2), "expect": st.booleans(), "erratum": TEXT,
          "note": TEXT}


def _sometimes_wrong(draw, valid):
    """Mostly the valid strategy, one time in eight any value at all."""
    return draw(VALUES) if draw(st.sampled_from(range(8))) == 7 else draw(valid)


@st.composite
def claims(draw):
    kinds = all_kinds()
    kind = _sometimes_wrong(draw, st.sampled_from(sorted(kinds)))
    claim = {"id": _sometimes_wrong(draw, IDS), "kind": kind, "text": _sometimes_wrong(draw, TEXT.filter(str.strip))}
    for name, field in (kinds[kind].fields.items() if isinstance(kind, str) and kind in kinds else ()):
        if not field.required and draw(st.booleans()):
            continue
        claim[name] = _sometimes_wrong(draw, BY_FIELD_TYPE.get(type(field).__name__, VALUES))
    for key in draw(st.lists(st.sampled_from(sorted(EXTRAS)), max_size=3, unique=True)):
        claim[key] = _sometimes_wrong(draw, EXTRAS[key])
    return claim


@st.composite
def documents(draw):
    doc = {"source": _sometimes_wrong(draw, st.just({"document": "fuzz", "chapter": 1, "problem": "1", "page": 1})),
           "symbols": _sometimes_wrong(draw, st.just({"x": "real", "y": "positive", "p": "real",
                                                      "f": {"function": ["x"]}})),
           "claims": _sometimes_wrong(draw, st.lists(claims(), min_size=1, max_size=2))}
    if draw(st.booleans()):
        doc["coordinates"] = _sometimes_wrong(draw, st.just(["q"]))
        if draw(st.booleans()):
            doc["canonical"] = _sometimes_wrong(draw, st.just({"q": ["q"], "p": ["p"]}))
    if draw(st.sampled_from(range(8))) == 7:
        doc[draw(TEXT)] = draw(VALUES)
    return doc


@contextmanager
def hard_limit(seconds):
    """Fail, instead of hanging, when a case runs past `seconds` of wall time."""
    def expired(signum, frame):
        raise AssertionError(f"a fuzz case ran over {seconds} s")
    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def _invoke(tmp_path, text, *args, limit):
    spec = tmp_path / "fuzz.yaml"
    spec.write_text(text, encoding="utf-8", errors="surrogatepass")
    with hard_limit(limit):
        result = CliRunner().invoke(main, [*args, str(spec)])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exc_info
    assert result.exit_code in (0, 1, 2, 5), result.output
    assert "Traceback" not in result.output
    return result


FUZZ = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                       HealthCheck.data_too_large])


@FUZZ
@given(document=documents())
def test_lint_survives_generated_documents(tmp_path, document):
    _invoke(tmp_path, yaml.safe_dump(document, allow_unicode=True), "lint", limit=60)


@FUZZ
@given(text=st.text(max_size=300) | EXPRESSIONS.map(lambda e: f"lhs: {e}\n"))
def test_lint_survives_arbitrary_text(tmp_path, text):
    _invoke(tmp_path, text, "lint", limit=60)


@pytest.mark.slow
@settings(FUZZ, max_examples=12)
@given(expression=EXPRESSIONS)
def test_run_survives_generated_expressions(tmp_path, expression):
    """A generated expression in an otherwise valid claim, checked for real: within the claim's timeout."""
    document = {"source": {"document": "fuzz", "chapter": 1, "problem": "1", "page": 1},
                "symbols": {"x": "real", "y": "positive", "t": "real", "f": {"function": ["x"]}},
                "claims": [{"id": "c", "kind": "identity", "text": "fuzz", "lhs": expression, "rhs": "x"}]}
    _invoke(tmp_path, yaml.safe_dump(document), "run", "--samples", "5", "--timeout", "5", "--backend", "sympy",
            limit=90)


@pytest.mark.slow
@settings(FUZZ, max_examples=8)
@given(document=documents())
def test_run_survives_generated_documents(tmp_path, document):
    _invoke(tmp_path, yaml.safe_dump(document, allow_unicode=True), "run", "--samples", "5", "--timeout", "5",
            "--backend", "sympy", limit=120)
