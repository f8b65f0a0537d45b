"""The command line: exit codes, selection, and the JSON and JUnit reports."""

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from harness.language import schema

ROOT = Path(__file__).parent.parent


def claimcheck(*args, cwd=ROOT, timeout=600):
    return subprocess.run([sys.executable, "-m", "harness.cli", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=cwd)


# A fixed sample of the library with a claim of every kind, and errata: the whole library is checked by
# the CI's own step (.ci/run and the workflow), not a second time here.
SAMPLE = ["ch01/1.11-rolling-disk.yaml", "ch01/1.12-escape-velocity.yaml", "ch01/1.13-rocket.yaml",
          "ch01/1.17-beta-decay-recoil.yaml",
          "ch01/1.6-velocity-towards-moving-point.yaml", "ch04/4.14-permutation-symbol.yaml",
          "ch09/9.31-oscillator-constant.yaml", "ch09/9.6-log-transformation.yaml", "ch09/hw10-jacobi-identity.yaml"]


def test_the_library_holds_a_claim_of_every_kind_and_the_sample_too():
    from harness.language.kinds import all_kinds
    from harness.language.spec import load_library
    problems, errors = load_library(["problems"])
    assert not errors
    assert {c.kind for p in problems for c in p.claims} == set(all_kinds())
    sample, _ = load_library([f"problems/goldstein/{name}" for name in SAMPLE])
    assert {c.kind for p in sample for c in p.claims} == set(all_kinds())
    assert any(not c.expect for p in sample for c in p.claims), "the sample holds errata"


def test_run_exits_0_on_a_sample_of_the_library_and_writes_reports(tmp_path):
    # A generous wall-clock timeout: the symbolic limits are CPU time, but a loaded CI machine slows sampling.
    result = claimcheck("run", *(f"problems/goldstein/{name}" for name in SAMPLE), "--json", str(tmp_path / "r.json"),
                        "--junit", str(tmp_path / "r.xml"), "--jobs", "2", "--timeout", "150", timeout=3600)
    assert result.returncode == 0, result.stdout + result.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert set(report) >= {"version", "claims", "summary"}
    summary = report["summary"]
    assert summary["total"] == len(report["claims"]) == 61 and summary["mismatches"] == 0
    assert summary["ok"] == summary["total"] and summary["errata_confirmed"] == 4
    assert summary["errata_by_consequence"] == {"result": 1, "step": 0, "rounding": 3}
    assert "errata confirmed: 4 (1 wrong result, 0 wrong steps, 3 roundings)" in result.stdout
    for claim in report["claims"]:
        assert set(claim) >= {"id", "file", "kind", "expect", "verdict", "ok", "source", "text", "steps",
                              "counterexample", "detail", "seconds", "cached"}
    suites = ET.parse(tmp_path / "r.xml").getroot()
    assert int(suites.get("tests")) == summary["total"] and suites.get("failures") == "0"
    # the proof rate of each backend alone and of the backends together
    from harness.backends import maxima
    assert report["run"]["backends"] == (["sympy", "maxima"] if maxima.available() else ["sympy"])
    rates = summary["proof_rates"]
    assert rates["claims"] > 30 and set(rates["alone"]) == set(report["run"]["backends"])
    assert all(n <= rates["together"] <= rates["claims"] for n in rates["alone"].values())
    assert "proved, of the" in result.stdout and "SymPy alone" in result.stdout


def test_run_exits_1_on_a_mismatch_and_reports_it(tmp_path):
    result = claimcheck("run", "tests/runs/mismatch.yaml", "--junit", str(tmp_path / "r.xml"))
    assert result.returncode == 1
    assert "binomial-wrong" in result.stdout and "counterexample" in result.stdout
    wrong, right = ET.parse(tmp_path / "r.xml").getroot().iter("testcase")
    assert wrong.get("name") == "binomial-wrong" and wrong.find("failure").get("type") == "refuted"
    assert right.find("failure") is None


def test_selection_by_pattern_and_kind(tmp_path):
    out = tmp_path / "r.json"
    claimcheck("run", "problems", "--kind", "value", "--json", str(out))
    kinds = {c["kind"] for c in json.loads(out.read_text())["claims"]}
    assert kinds == {"value"}
    claimcheck("run", "problems", "-k", "4.14-*/two-*", "--json", str(out))
    ids = [c["id"] for c in json.loads(out.read_text())["claims"]]
    assert ids == ["4.14-permutation-symbol/two-epsilons-one-contraction", "4.14-permutation-symbol/two-contractions"]
    claimcheck("run", "problems", "-k", "9.2-phase-space-rotation/f1", "--json", str(out))
    ids = [c["id"] for c in json.loads(out.read_text())["claims"]]
    assert "9.2-phase-space-rotation/f1" in ids and all(i.startswith("9.2-phase-space-rotation/f1") for i in ids)


def test_without_maxima_the_run_says_once_that_sympy_ran_alone(tmp_path):
    import os
    env = {**os.environ, "CLAIMCHECK_MAXIMA": "no-such-maxima"}
    run = lambda *args: subprocess.run([sys.executable, "-m", "harness.cli", "run", "tests/runs/mismatch.yaml", *args],
                                       capture_output=True, text=True, cwd=ROOT, timeout=600, env=env)
    result = run("--json", str(tmp_path / "r.json"))
    notice = "Maxima is not installed: the claims were checked with SymPy alone"
    assert (result.stdout + result.stderr).count(notice) == 1, result.stdout + result.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["run"]["notice"] == notice and report["run"]["backends"] == ["sympy"]
    asked = run("--backend", "maxima")
    assert asked.returncode == 2 and "the Maxima backend is not installed" in asked.stderr


def test_bad_usage_exits_2():
    assert claimcheck("run", "--samples", "zero").returncode == 2
    assert claimcheck("frobnicate").returncode == 2


def test_lint_is_clean_on_the_library():
    result = claimcheck("lint")
    assert result.returncode == 0, result.stderr
    assert "all valid" in result.stdout


def test_shipped_schema_is_current_and_accepts_the_library():
    import jsonschema
    import yaml
    shipped = json.loads(schema.SHIPPED.read_text())
    assert shipped == schema.full_schema(), "run `claimcheck schema --write`"
    validator = jsonschema.Draft7Validator(shipped)
    for path in sorted((ROOT / "problems").rglob("*.yaml")):
        errors = list(validator.iter_errors(yaml.safe_load(path.read_text())))
        assert not errors, f"{path}: {errors[0].message}"
    bad = yaml.safe_load((ROOT / "tests" / "invalid" / "unknown-field.yaml").read_text())
    assert list(validator.iter_errors(bad)), "the schema must reject an unknown field"


def test_a_reader_that_goes_away_ends_the_command_quietly():
    """`claimcheck kinds | true`, a reader gone before the first line: no traceback and no "internal error"
    (exit 3), but 141 (128 + SIGPIPE)."""
    command = f"{sys.executable} -m harness.cli kinds | true; exit ${{PIPESTATUS[0]}}"
    done = subprocess.run(["bash", "-c", command], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert done.returncode == 141, done.stderr
    assert "internal error" not in done.stderr and "Traceback" not in done.stderr
