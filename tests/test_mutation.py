"""Mutation analysis (`claimcheck mutate`): the slips each operator makes, the choice of mutants, equivalent
mutants, the command and its JSON, and the strength the HTML report shows."""

import ast
import json
import random
from pathlib import Path

import pytest
from click.testing import CliRunner

from harness.audit import mutation
from harness.audit.slips import ELEMENTARY, Printed, replaced, slots
from harness.cli import main
from harness.language.spec import load_problem
from harness.report.json_report import json_report
from harness.settings import Settings

HERE = Path(__file__).parent / "mutation"
SLIPS, STRUCTURES = HERE / "slips.yaml", HERE / "structures.yaml"
QUICK = ["--backend", "sympy", "--samples", "20", "--timeout", "30", "--jobs", "1", "--no-cache"]


class _Env:
    """What swap-symbol asks of a claim: its names, and the partner of each."""

    bound = set()

    class table:
        names = {"x": None, "y": None, "a": None}

    @staticmethod
    def partner(name):
        return {"x": "y", "y": "x"}.get(name, "x")


def made(operator, text):
    """The texts the operator writes for an expression: one per slip, in slot order."""
    tree = ast.parse(text, mode="eval").body
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and type(node.value) is float:
            node.value = Printed(__import__("decimal").Decimal(ast.get_source_segment(text, node)),
                                 ast.get_source_segment(text, node))
    return [ast.unparse(replaced(tree, i, new)) for i, slot in enumerate(slots(tree))
            for _, new in ELEMENTARY[operator](slot, _Env())]


def test_sign_flips_one_term_a_whole_side_or_an_argument():
    assert made("sign", "a*x - b + 3") == ["-(a * x) - b + 3", "a * x + b + 3", "a * x - b - 3"]
    assert made("sign", "-x") == ["x"]
    assert made("sign", "cos(x)") == ["-cos(x)", "cos(-x)"]


def test_drop_term_and_drop_factor():
    assert made("drop-term", "a - b + c") == ["-b + c", "a + c", "a - b"]
    assert made("drop-factor", "m*v**2/2") == ["v ** 2 / 2", "m / 2", "m * v ** 2"]
    assert made("drop-factor", "a/b") == ["1 / b", "a"]


def test_coefficient_and_exponent():
    assert made("coefficient", "3*x**2 + 1") == ["4 * x ** 2 + 1", "2 * x ** 2 + 1", "3 * x ** 2 + 2"]
    assert made("exponent", "x**2") == ["x ** 3", "x ** 1"]
    assert made("exponent", "x**(-1)") == ["x ** (-2)"]  # never x**0
    assert made("exponent", "x**(1/2)") == ["x ** (-(1 / 2))"]
    assert made("exponent", "sqrt(2*x)") == ["2 * x"]


def test_swap_symbol_and_function_pairs():
    assert made("swap-symbol", "x + sin(a)") == ["y + sin(a)", "x + sin(x)"]
    assert made("sin-cos", "sin(x)*cosh(y) + exp(x)") == ["cos(x) * cosh(y) + exp(x)", "sin(x) * sinh(y) + exp(x)"]


def test_last_digit_keeps_the_printed_digits():
    assert made("last-digit", "1.118e4*x") == ["1.119e4 * x", "1.117e4 * x"]
    assert made("last-digit", "1.40") == ["1.41", "1.39"]
    assert made("last-digit", "6e6") == ["7e6", "5e6"]
    assert made("last-digit", "3*x") == []  # integers are the coefficient operator's


def _claim(path, claim_id):
    return next(c for c in load_problem(path).claims if c.id == claim_id)


def test_the_swap_partner_is_of_the_same_order_of_derivative():
    claim = _claim(STRUCTURES, "oscillator")
    env = mutation._Env(claim, random.Random(0))
    assert env.partner("m") in ("k", "x") and env.partner("x_dot") is None  # one coordinate: no other velocity


def test_a_step_and_an_equation_are_operators_of_their_own():
    chain = mutation.candidates(_claim(STRUCTURES, "chain"), random.Random(0))
    assert {c.operator for c in chain} == {"step"} and {c.path for c in chain} == {("steps", i) for i in range(3)}
    assert {"sign", "drop-term", "exponent"} <= {c.slip for c in chain}
    oscillator = mutation.candidates(_claim(STRUCTURES, "oscillator"), random.Random(0))
    equations = [c for c in oscillator if c.operator == "equation"]
    assert equations and all(c.path == ("equations", "x") for c in equations)
    assert "m * x_ddot = -k * k" in [c.build() for c in equations]
    assert {c.operator for c in oscillator if c.path == ("lagrangian",)} >= {"sign", "drop-term", "coefficient"}


def test_latex_is_mutated_after_translation():
    texts = [c.build() for c in mutation.candidates(_claim(STRUCTURES, "tex"), random.Random(0))]
    assert "sin(a) ** 2 + sin(a) ** 2" in texts and "cos(a) ** 2 - sin(a) ** 2" in texts


def test_the_choice_is_deterministic_and_follows_the_seed():
    claim = _claim(STRUCTURES, "chain")
    texts = lambda seed: [(m.operator, m.field, m.text) for m in mutation.mutants_of(claim, seed, 6)[0]]
    assert texts(0) == texts(0)
    assert len(texts(0)) == 6 and len({t for _, _, t in texts(0)}) == 6
    assert any(texts(0) != texts(seed) for seed in (1, 2, 3))
    assert mutation.claim_seed(0, "a/b") == mutation.claim_seed(0, "a/b") != mutation.claim_seed(1, "a/b")


def test_mutants_are_spread_over_operators_and_fields():
    claim = _claim(STRUCTURES, "oscillator")
    chosen, invalid = mutation.mutants_of(claim, 0, 4)
    assert invalid == 0 and len({m.operator for m in chosen}) == 4
    assert all(m.claim.id == f"oscillator~{m.operator}@{m.field}:{i + 1}" and m.claim.expect
               for i, m in enumerate(chosen))
    assert all(m.claim.raw["id"].startswith("oscillator-mutant-") for m in chosen)  # a slug the schema accepts


def test_a_mutant_the_loader_refuses_is_invalid_not_killed(monkeypatch):
    claim = _claim(SLIPS, "pythagoras")
    bad = mutation.Candidate("sign", "sign", ("lhs",), "a slip", lambda: "undeclared_name + 1")
    good = mutation.Candidate("sign", "sign", ("rhs",), "a slip", lambda: "-1")
    monkeypatch.setattr(mutation, "candidates", lambda claim, rng: [bad, good])
    chosen, invalid = mutation.mutants_of(claim, 0, 6)
    assert invalid == 1 and [m.text for m in chosen] == ["-1"]


def test_an_equivalent_mutant_is_found_symbolically():
    claim = _claim(SLIPS, "even")
    evaluated = mutation._evaluated(claim)
    by_text = {}
    for c in mutation.candidates(claim, random.Random(0)):
        by_text.setdefault(c.build(), c)
    even = mutation.load_mutant(claim, mutation._with(claim.raw, ("rhs",), "a*cos(x) + b*cos(-x)"), "even~sign@rhs:1")
    odd = mutation.load_mutant(claim, mutation._with(claim.raw, ("rhs",), "a*sin(x) + b*cos(x)"), "even~sin-cos@rhs:1")
    wrap = lambda loaded: mutation.Mutant(loaded, "sign", "sign", "rhs", "", "", "")
    assert mutation.equivalent(evaluated, wrap(even), random.Random(0))
    assert not mutation.equivalent(evaluated, wrap(odd), random.Random(0))
    assert "a * cos(x) + b * cos(-x)" in by_text  # the sign operator makes it


@pytest.fixture(scope="module")
def mutated(tmp_path_factory):
    """`claimcheck mutate` over the small spec, its JSON read back."""
    out = tmp_path_factory.mktemp("mutate") / "mutation.json"
    result = CliRunner().invoke(main, ["mutate", str(SLIPS), "--json", str(out), *QUICK])
    assert result.exit_code == 0, result.output
    return result.output, json.loads(out.read_text())


def test_the_command_reports_kills_survivors_and_equivalents(mutated):
    output, report = mutated
    claims = {c["id"].split("/")[1]: c for c in report["claims"]}
    assert "printed-wrong" not in claims and report["run"]["errata_skipped"] == 1  # errata are not mutated
    assert claims["pythagoras"]["strength"] == 1.0 and claims["pythagoras"]["killed"] == 6
    rounded = claims["rounded"]  # its tolerance of 0.5 lets a slip of its last digit through
    assert rounded["survived"] and any(m["operator"] == "last-digit" for m in rounded["survived"])
    assert 0 < rounded["strength"] < 1 and rounded["killed"] + len(rounded["survived"]) <= 6
    assert [m["mutant"] for m in claims["even"]["equivalent"]] and all(
        m["verdict"] is None for m in claims["even"]["equivalent"])  # not checked
    totals = report["totals"]
    assert totals["killed"] == sum(c["killed"] for c in report["claims"])
    assert totals["kill_rate"] == round(totals["killed"] / (totals["killed"] + totals["survived"]), 4)
    assert report["operators"]["last-digit"]["survived"] >= 1
    assert rounded["explained"] == "its tolerance of 0.5 lets any slip of the last digit through"
    weak = [c for c in report["claims"] if c["survived"]]
    assert totals["unexplained"] == sum(1 for c in weak if not c["explained"])
    assert "explained: its tolerance of 0.5" in output and "not explained by a 'survivors' key" in output
    assert "Claims with surviving mutants" in output and "slips/rounded" in output and "kill rate" in output


def test_a_rerun_with_the_seed_makes_the_same_mutants(mutated, tmp_path):
    _, report = mutated
    out = tmp_path / "again.json"
    result = CliRunner().invoke(main, ["mutate", str(SLIPS), "-k", "double-angle", "--json", str(out), *QUICK])
    assert result.exit_code == 0, result.output
    again = json.loads(out.read_text())["claims"][0]
    first = next(c for c in report["claims"] if c["id"] == again["id"])
    assert [m["mutant"] for m in again["details"]] == [m["mutant"] for m in first["details"]]


def test_the_html_report_shows_each_claims_strength(mutated, tmp_path):
    _, report = mutated
    (tmp_path / "mutation.json").write_text(json.dumps(report))
    runner = CliRunner()
    result = runner.invoke(main, ["run", str(SLIPS), "--json", str(tmp_path / "results.json"), *QUICK])
    assert result.exit_code == 0, result.output
    with_strength, plain = tmp_path / "html", tmp_path / "plain"
    result = runner.invoke(main, ["report", str(tmp_path / "results.json"), "--html", str(with_strength),
                                  "--mutation", str(tmp_path / "mutation.json")])
    assert result.exit_code == 0, result.output
    page = (with_strength / "problems" / "slips.html").read_text()
    assert "6 of 6 slips caught" in page  # pythagoras
    rounded = next(c for c in report["claims"] if c["id"] == "slips/rounded")
    decided = rounded["killed"] + len(rounded["survived"])
    assert f"{rounded['killed']} of {decided} slips caught" in page and "survived: " in page
    assert rounded["survived"][0]["mutant"] in page and "equivalent (the same claim; not counted)" in page
    assert "why they survive: its tolerance of 0.5 lets any slip of the last digit through" in page
    index = (with_strength / "index.html").read_text()
    totals = report["totals"]
    assert ">strength</th>" in index and f"({totals['killed']}/{totals['killed'] + totals['survived']})" in index
    assert f"{totals['killed']} of {totals['killed'] + totals['survived']} slips caught" in index
    result = runner.invoke(main, ["report", str(tmp_path / "results.json"), "--html", str(plain)])
    assert result.exit_code == 0
    assert "slips caught" not in (plain / "problems" / "slips.html").read_text()
    assert ">strength</th>" not in (plain / "index.html").read_text()


def test_a_file_that_is_no_mutation_report_is_a_usage_error(tmp_path):
    results = tmp_path / "results.json"
    results.write_text(json.dumps(json_report([], settings=Settings(), seconds=0.0)))  # a run report, not a mutation one
    result = CliRunner().invoke(main, ["report", str(results), "--html", str(tmp_path / "h"), "--mutation",
                                       str(results)])
    assert result.exit_code == 2 and "not a claimcheck mutation report" in result.output
    assert not (tmp_path / "h").exists()


def test_a_spec_error_exits_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("source: {document: x, chapter: 1, problem: '1', page: 1}\nclaims: [{id: a, kind: identity}]\n")
    result = CliRunner().invoke(main, ["mutate", str(bad), *QUICK])
    assert result.exit_code == 2
