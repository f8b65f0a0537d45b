"""Every claim kind on true and false examples: tests/cases/*.yaml."""

import pytest
from conftest import CASES, load_case_file

from harness.runner import run_claims
from harness.settings import Settings

CASE_FILES = sorted(CASES.glob("*.yaml"))


def _results(path):
    problem, expectations = load_case_file(path)
    results = run_claims(problem.claims, Settings(samples=60, seed=0, timeout=60.0), jobs=2)
    return list(zip(results, (expectations[c.id] for c in problem.claims)))


@pytest.mark.parametrize("path", CASE_FILES, ids=[p.stem for p in CASE_FILES])
def test_case_file(path):
    failures = []
    for result, expected in _results(path):
        problems = []
        if result["verdict"] != expected["verdict"]:
            problems.append(f"verdict {result['verdict']}, expected {expected['verdict']} ({result['detail']})")
        problems += _dimension_problems(result, expected.get("dimensions"))
        dimensional = bool(result["dimensions"]) and not result["dimensions"]["consistent"]
        if result["verdict"] == "refuted" and not dimensional:
            example = result["counterexample"]
            if not example:
                problems.append("a refutation without a counterexample")
            else:
                missing = [s for s in expected.get("counterexample", []) if s not in example.get("point", {})]
                if missing:
                    problems.append(f"counterexample {example} does not name {missing}")
                if expected.get("functions") and not example.get("functions"):
                    problems.append("counterexample does not show the concrete functions")
        if "failing_step" in expected and result["failing_step"] != expected["failing_step"]:
            problems.append(f"failing step {result['failing_step']}, expected {expected['failing_step']}")
        if problems:
            failures.append(f"{result['id']}: " + "; ".join(problems))
    assert not failures, "\n".join(failures)


def _dimension_problems(result, expected):
    """expected: "consistent", or a fragment of the inconsistency's detail (None: the file declares none)."""
    found = result["dimensions"]
    if expected is None:
        return [] if found is None else [f"a dimension check ran: {found}"]
    if found is None:
        return ["no dimension check"]
    if expected == "consistent":
        return [] if found["consistent"] else [f"dimensions inconsistent: {found['detail']}"]
    if expected not in found["detail"]:
        return [f"dimensions: {expected!r} not in {found['detail']!r}"]
    if not found["consistent"] and not result["detail"].startswith("dimensions: "):
        return [f"an inconsistent claim refuted otherwise: {result['detail']}"]
    return []


def test_every_kind_has_a_consistent_and_an_inconsistent_dimension_case():
    problem, expectations = load_case_file(CASES / "dimensions.yaml")
    seen = {}
    for claim in problem.claims:
        seen.setdefault(claim.kind, set()).add(expectations[claim.id]["verdict"] != "refuted"
                                               or expectations[claim.id]["dimensions"] == "consistent")
    from harness.language.kinds import all_kinds
    for name in all_kinds():
        assert seen.get(name) == {True, False}, f"kind {name} needs a consistent and an inconsistent dimension case"


def test_every_kind_has_a_true_and_a_false_case():
    from harness.language.kinds import all_kinds
    seen = {}
    for path in CASE_FILES:
        problem, expectations = load_case_file(path)
        for claim in problem.claims:
            seen.setdefault(claim.kind, set()).add(expectations[claim.id]["verdict"] == "refuted")
    for name in all_kinds():
        assert seen.get(name) == {True, False}, f"kind {name} needs a true and a false test case"
