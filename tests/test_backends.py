"""The two backends together: choosing them, per-backend results, conflicts, and what a Maxima
that crashes, hangs or prints garbage costs (the claim it happens in, and nothing else)."""

from pathlib import Path

import pytest
import yaml
from conftest import load_case_file

from harness import backends
from harness.backends import maxima
from harness.backends.result import SymbolicResult
from harness.language.spec import load_library, load_problem
from harness.runner import run_claims
from harness.settings import Settings

HERE = Path(__file__).parent
needs_maxima = pytest.mark.skipif(not maxima.available(), reason="maxima is not installed")


def _maxima(result):
    """The Maxima entry of each part of a claim's result."""
    return [info for step in result["steps"] for info in step["symbolic"] if info["backend"] == "maxima"]


@pytest.fixture
def fake_maxima(monkeypatch, tmp_path):
    """tests/fake_maxima.py in place of maxima; returns the file where it logs the pid of each start."""
    log = tmp_path / "starts.log"
    monkeypatch.setattr(maxima.process, "BINARY", str(HERE / "fake_maxima.py"))
    monkeypatch.setenv("FAKE_MAXIMA_LOG", str(log))
    return log


@needs_maxima
def test_a_crash_a_hang_or_garbage_costs_that_claim_only(fake_maxima):
    claims = load_problem(HERE / "runs" / "maxima-failures.yaml").claims
    settings = Settings(samples=20, timeout=20.0)  # Maxima's budget, 7 s, is what the hang may cost
    results = {r["id"].split("/")[1]: r for r in run_claims(claims, settings, jobs=1)}
    for name, trace in (("crash", "exited"), ("hang", "timeout"), ("garbage", "garbage")):
        failed, after = results[name], results[f"after-{name}"]
        assert failed["verdict"] == "proved", failed  # by SymPy: the claim itself still gets its verdict
        assert all(info["result"] == "unknown" and trace in info["residue"] for info in _maxima(failed)), failed
        assert failed["proved_alone"] == {"sympy": True, "maxima": False}
        assert after["verdict"] == "proved" and after["proved_alone"]["maxima"] is True, after
    # the hang was cut within Maxima's budget, far from the claim's timeout
    assert sum(info["seconds"] for info in _maxima(results["hang"])) <= settings.symbolic_budget + 1


@needs_maxima
def test_one_maxima_process_serves_many_claims(fake_maxima):
    claims = load_problem(HERE / "runs" / "maxima-failures.yaml").claims
    plain = [c for c in claims if c.id.startswith("after-")] * 3
    results = run_claims(plain, Settings(samples=20, timeout=20.0), jobs=2)
    assert all(r["proved_alone"] == {"sympy": True, "maxima": True} for r in results), results
    starts = fake_maxima.read_text().split()
    assert len(starts) == 2, f"{len(plain)} claims on 2 job slots started Maxima {len(starts)} times"


class Liar:
    """A backend that 'proves' every difference zero: what a CAS bug looks like."""

    @staticmethod
    def prove(difference, where, *, budget, per_strategy, quick=False):
        return SymbolicResult("zero", "lie", 0.0, backend="liar")


class Denier:
    """A backend that reduces every difference to the nonzero constant 1."""

    @staticmethod
    def prove(difference, where, *, budget, per_strategy, quick=False):
        return SymbolicResult("nonzero" if difference != 0 else "zero", "deny", 0.0, backend="denier", residue="1")


@pytest.fixture
def fake_backends(monkeypatch):
    for name, fake in (("liar", Liar), ("denier", Denier)):
        monkeypatch.setitem(backends.BACKENDS, name, backends.Backend(
            name, name, fake.prove, lambda: 0.0, ("lie", "deny"), lambda: True, lambda: "1"))


def _claims(*ids):
    claims = {c.id: c for c in load_problem(HERE / "runs" / "maxima-failures.yaml").claims}
    return [claims[i] for i in ids]


def test_a_symbolic_zero_that_the_samples_contradict_is_a_conflict(fake_backends):
    case, _ = load_case_file(HERE / "cases" / "identity.yaml")
    wrong = next(c for c in case.claims if c.id == "binomial-wrong")
    (result,) = run_claims([wrong], Settings(samples=20, backends=("sympy", "liar")))
    assert result["verdict"] == "conflict" and "liar (lie) reduces the difference to 0, but at" in result["detail"]


def test_zero_from_one_backend_and_a_nonzero_constant_from_the_other_is_a_conflict(fake_backends):
    (result,) = run_claims(_claims("after-crash"), Settings(samples=20, backends=("sympy", "denier")))
    assert result["verdict"] == "conflict", result
    assert "SymPy (trigsimp) reduces the difference to 0, but denier (deny) to the nonzero constant 1" in result["detail"]


def test_choosing_backends(monkeypatch):
    monkeypatch.setattr(maxima.process, "BINARY", "no-such-maxima-binary")
    assert backends.choose("both") == ("sympy",) == backends.choose(None)
    assert backends.notice(("sympy",)) == "Maxima is not installed: the claims were checked with SymPy alone"
    with pytest.raises(backends.BackendUnavailable, match="Maxima backend is not installed"):
        backends.choose("maxima")
    assert backends.choose("sympy") == ("sympy",)


SPLIT = yaml.safe_load((HERE / "split-claims.yaml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def library_claims():
    """The split claims, from their files of the library (a global id is the file's stem, then the claim's id)."""
    stems = {case["id"].split("/")[0] for case in SPLIT["claims"]}
    paths = [path for stem in sorted(stems) for path in (HERE.parent / "problems").rglob(f"{stem}.yaml")]
    assert len(paths) == len(stems), "each split claim's file is in the library, once"
    problems, errors = load_library(paths)
    assert not errors
    return {c.global_id: c for p in problems for c in p.claims}


@needs_maxima
@pytest.mark.parametrize("case", SPLIT["claims"], ids=[c["id"] for c in SPLIT["claims"]])
def test_a_claim_that_one_backend_alone_proves(case, library_claims):
    claim = library_claims[case["id"]]
    other = {"sympy": "maxima", "maxima": "sympy"}[case["proves"]]
    alone = {name: run_claims([claim], Settings(timeout=SPLIT["timeout"], backends=(name,)))[0]
             for name in (case["proves"], other)}
    assert alone[case["proves"]]["verdict"] == "proved", alone[case["proves"]]
    assert alone[other]["verdict"] != "proved" and alone[other]["ok"], alone[other]  # numeric: true, unproved
    (both,) = run_claims([claim], Settings(timeout=SPLIT["timeout"], backends=("sympy", "maxima")))
    assert both["verdict"] == "proved" and both["proved_alone"] == {case["proves"]: True, other: False}


def test_the_readme_lists_the_split_claims():
    readme = (HERE.parent / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Backends", 1)[1].split("\n## ", 1)[0]
    for case in SPLIT["claims"]:
        assert f"`{case['id']}`" in section, f"README's Backends section must list {case['id']}"
    assert len(SPLIT["claims"]) >= 5, "the issue asks for at least 5 such claims"
