"""The dimension check outside the case files: lint's report of it, the record, the algebra's wording."""

import json

from click.testing import CliRunner

from harness.cli import main
from harness.language import dimensions
from harness.language.spec import load_problem
from harness.runner import run_claims
from harness.settings import Settings

SPEC = """\
source: {document: tests, chapter: 0, problem: dims, page: 1}
dimensions: true
symbols:
  m: {positive: true, dimension: M}
  g: {positive: true, dimension: L/T**2}
  h: {positive: true, dimension: L}
claims:
  - id: energy
    kind: identity
    text: m g h is an energy
    lhs: "m*g*h"
    rhs: "m*(g*h + g*h)/2"
  - id: energy-plus-force
    kind: identity
    text: m g h + m g, true as algebra
    lhs: "m*g*h + m*g"
    rhs: "m*g*(h + 1)"
"""
PRINTED_WRONG = """\
  - id: printed-wrong
    kind: identity
    text: a force plus a length, printed
    lhs: "m*g + h"
    rhs: "h + g*m"
    expect: false
    consequence: step
    erratum: the sum of a force and a length
"""


def _spec(tmp_path, text):
    path = tmp_path / "dims.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_lint_reports_a_dimension_error_and_fails(tmp_path):
    result = CliRunner().invoke(main, ["lint", str(_spec(tmp_path, SPEC))])
    assert result.exit_code == 1
    assert "dimension error" in result.output and "energy-plus-force" in result.output
    message = " ".join(result.output.split())
    assert "the terms of a sum:" in message
    assert "g*h*m has M L^2/T^2" in message and "g*m has M L/T^2" in message
    assert ": energy:" not in result.output  # the consistent claim is not reported


def test_lint_warns_of_an_inconsistent_claim_expected_to_be_refuted(tmp_path):
    text = SPEC.split("  - id: energy-plus-force")[0] + PRINTED_WRONG
    result = CliRunner().invoke(main, ["lint", str(_spec(tmp_path, text))])
    assert result.exit_code == 0, result.output
    assert "dimension warning" in result.output and "printed-wrong" in result.output
    assert "expected to be refuted" in " ".join(result.output.split())


def test_an_inconsistent_claim_is_refuted_whatever_the_calculus_says(tmp_path):
    problem = load_problem(_spec(tmp_path, SPEC))
    energy, wrong = run_claims(problem.claims, Settings(samples=20, seed=0, timeout=60.0))
    assert energy["verdict"] == "proved"
    assert energy["dimensions"] == {"consistent": True, "detail": "lhs = rhs: M L^2/T^2"}
    assert wrong["verdict"] == "refuted" and not wrong["ok"]
    assert wrong["detail"].startswith("dimensions: lhs: the terms of a sum")
    assert wrong["steps"][0]["label"] == "dimensions" and wrong["counterexample"] is None
    json.dumps(wrong)  # a record stays JSON


def test_a_file_without_dimensions_has_no_dimension_check(tmp_path):
    text = SPEC.replace("dimensions: true\n", "").replace(", dimension: M}", "}").replace(
        ", dimension: L/T**2}", "}").replace(", dimension: L}", "}")
    problem = load_problem(_spec(tmp_path, text))
    assert problem.dimensions is None
    assert dimensions.check_claim(problem.claims[1]) is None


def test_dimensions_are_written_as_a_physicist_writes_them():
    M, L, T = (dimensions.BASE[name] for name in ("M", "L", "T"))
    assert dimensions.show(M * L ** 2 / T ** 2) == "M L^2/T^2"
    assert dimensions.show(1 / (L * T)) == "1/(L T)"
    assert dimensions.show(dimensions.ONE) == "1"
    assert dimensions.show(L ** dimensions.sp.Rational(1, 2)) == "L^(1/2)"
    assert dimensions.same(M * L / L, M) and not dimensions.same(M, L)


def _problem(variable, dimension, factor=2):
    from harness.language.spec import build_problem
    return build_problem({
        "source": {"document": "tests", "chapter": 0, "problem": f"subs-{variable}", "page": 1}, "dimensions": True,
        "symbols": {"x": {"real": True, "dimension": "L"}, "m": {"positive": True, "dimension": "M"},
                    variable: {"real": True, "dimension": dimension}, "V": {"function": ["x"], "dimension": "M*L"}},
        "claims": [{"id": "at-2x", "kind": "identity", "text": "m V'(2x), two ways",
                    "lhs": f"m*subs(diff(V({variable}), {variable}), {variable}, {factor}*x)",
                    "rhs": f"subs(diff(V({variable}), {variable}), {variable}, {factor}*x)*m"}],
    }, f"subs-{variable}.yaml")


def test_a_claim_is_checked_in_its_own_names_whatever_else_was_parsed():
    """SymPy takes Subs that differ only in the names of their variables for equal, and its cache hands out the
    first one built: a file's m*subs(..., s, x) came back with another file's variable, which this file does not
    declare (so it had dimension 1, and the claim was refuted by its dimensions; found by bench/synth.py's renamed
    copies). The variable's dimension is then its point's."""
    first, second = _problem("s", "L"), _problem("u", "L")
    (claim,) = second.claims
    subs = next(iter(claim.fields["lhs"].atoms(__import__("sympy").Subs)))
    assert str(subs.variables[0]) == "s", "the cache handed out the first file's Subs (the case this test is for)"
    assert dimensions.check_claim(claim)["consistent"], dimensions.check_claim(claim)
    assert dimensions.check_claim(first.claims[0])["consistent"]
    wrong = _problem("w", "T", factor=3)  # a Subs of its own, its variable declared with the wrong dimension
    assert not dimensions.check_claim(wrong.claims[0])["consistent"]
