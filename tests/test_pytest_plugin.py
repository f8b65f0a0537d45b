"""The pytest plugin: claims as test items, through the real runner, with -k, -x, --lf and pytest-xdist."""

import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
HERE = Path(__file__).parent

ALGEBRA = """\
source: {document: plugin-test, chapter: 1, problem: "1.1", page: 3}
title: Binomials
symbols: {a: real, b: real}
claims:
  - id: binomial-right
    kind: identity
    text: (a+b)^2 = a^2 + 2ab + b^2
    lhs: "(a + b)**2"
    rhs: "a**2 + 2*a*b + b**2"
  - id: binomial-wrong
    kind: identity
    text: (a+b)^2 = a^2 + b^2
    lhs: "(a + b)**2"
    rhs: "a**2 + b**2"
  - id: binomial-erratum
    kind: identity
    text: (a-b)^2 = a^2 - b^2, as printed
    lhs: "(a - b)**2"
    rhs: "a**2 - b**2"
    expect: false
    consequence: step
    erratum: the cross term -2ab is missing
  - id: chain-wrong
    kind: derivation
    text: cos(2a) = cos^2 a - sin^2 a = 1 - sin^2 a
    steps: ["cos(2*a)", "cos(a)**2 - sin(a)**2", "1 - sin(a)**2"]
"""

TRIG = """\
source: {document: plugin-test, chapter: 2, problem: "2.1", page: 9}
symbols: {x: real}
claims:
  - id: pythagoras
    kind: identity
    text: sin^2 + cos^2 = 1
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: "1"
"""


@pytest.fixture
def project(tmp_path):
    """A project with a problems/ tree, YAML that is not claims, and test data like the harness's own."""
    (tmp_path / "problems" / "ch01").mkdir(parents=True)
    (tmp_path / "problems" / "ch02").mkdir(parents=True)
    (tmp_path / "problems" / "ch01" / "1.1-binomials.yaml").write_text(ALGEBRA)
    (tmp_path / "problems" / "ch02" / "2.1-trig.yaml").write_text(TRIG)
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "settings.yaml").write_text("colour: blue\n")
    (tmp_path / "data" / "loose-spec.yaml").write_text(TRIG)  # a spec, but neither under problems/ nor named
    (tmp_path / "tests" / "cases").mkdir(parents=True)
    (tmp_path / "tests" / "cases" / "case.yaml").write_text(TRIG.replace('rhs: "1"', 'rhs: "1"\n    test: {verdict: proved}'))
    (tmp_path / "tests" / "invalid").mkdir()
    (tmp_path / "tests" / "invalid" / "bad.yaml").write_text("source: {document: x}\nclaims: [1]\n")
    (tmp_path / "pytest.ini").write_text("[pytest]\nclaimcheck_paths = problems\n")  # the plugin collects only there
    return tmp_path


def this_checkout():
    """The environment in which a pytest run in another folder imports this checkout's harness (not an installed one)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    return env


def pytest_run(cwd, *args, timeout=600):
    result = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:randomly", "--claim-samples", "30", *args],
                            capture_output=True, text=True, cwd=cwd, timeout=timeout, env=this_checkout())
    return result.returncode, result.stdout + result.stderr


def section(output, title):
    """The lines of pytest's report under the header that contains title."""
    lines = output.splitlines()
    start = next(i for i, line in enumerate(lines) if title in line and line.startswith("_"))
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith(("_", "="))), len(lines))
    return "\n".join(lines[start + 1:end])


def collected(output):
    return sorted(line for line in output.splitlines() if "::" in line and not line.startswith(("FAILED", "ERROR")))


def test_collects_every_claim_and_only_claim_specs(project):
    code, out = pytest_run(project, "--collect-only", "-q")
    assert code == 0, out
    assert collected(out) == [
        "problems/ch01/1.1-binomials.yaml::binomial-erratum",
        "problems/ch01/1.1-binomials.yaml::binomial-right",
        "problems/ch01/1.1-binomials.yaml::binomial-wrong",
        "problems/ch01/1.1-binomials.yaml::chain-wrong",
        "problems/ch02/2.1-trig.yaml::pythagoras",
    ]
    code, out = pytest_run(project, "--collect-only", "-q", "data/loose-spec.yaml")
    assert collected(out) == ["data/loose-spec.yaml::pythagoras"], "a spec named on the command line is collected"
    code, out = pytest_run(project, "--collect-only", "-q", "data/settings.yaml")
    assert code == 4 and "not found" in out, "other YAML is not"


def test_outcomes_and_failure_report(project):
    code, out = pytest_run(project, "problems", "-rA", "--junitxml", "junit.xml")
    assert code == 1, out
    assert re.search(r"2 failed, 3 passed", out), out
    assert "PASSED problems/ch01/1.1-binomials.yaml::binomial-erratum" in out, "a confirmed erratum passes"
    failure = section(out, "binomial-wrong [identity]")
    assert "expected: the claim holds; verdict: refuted" in failure
    assert "counterexample: a = " in failure and "lhs = " in failure and "rhs = " in failure
    assert "Traceback" not in out and "runner.py" not in out and "harness/" not in failure
    chain = section(out, "chain-wrong [derivation]")
    assert "> 2. " in chain and "refuted" in chain, "the failing step of a derivation is marked"
    assert "claimcheck: 5 claims: 2 proved, 3 refuted" in out
    cases = {c.get("name"): c for c in ET.parse(project / "junit.xml").getroot().iter("testcase")}
    props = {p.get("name"): p.get("value") for p in cases["binomial-wrong"].iter("property")}
    assert props["verdict"] == "refuted" and props["ok"] == "false" and props["samples"] == "30"


def test_k_x_and_last_failed(project):
    code, out = pytest_run(project, "problems", "-k", "binomial and not wrong")
    assert code == 0 and "2 passed, 3 deselected" in out, out
    code, out = pytest_run(project, "problems", "-k", "derivation")  # the kind is a keyword
    assert "1 failed, 4 deselected" in out, out
    code, out = pytest_run(project, "problems", "-x")
    assert code == 1 and "1 failed, 1 passed" in out, out  # stops at binomial-wrong (files in order)
    code, out = pytest_run(project, "problems")
    assert "2 failed, 3 passed" in out
    code, out = pytest_run(project, "problems", "--lf", "-v")
    assert "rerun previous 2 failures" in out and re.search(r"\b2 failed\b", out) and "passed" not in out, out
    assert "chain-wrong FAILED" in out and "binomial-wrong FAILED" in out


def test_xdist(project):
    code, out = pytest_run(project, "problems", "-n", "2")
    assert code == 1, out
    assert "2 failed, 3 passed" in out and "2 workers" in out, out
    assert "claimcheck: 5 claims: 2 proved, 3 refuted" in out


def test_a_hanging_claim_is_cut_at_the_claim_timeout(project):
    (project / "problems" / "hang.yaml").write_text((HERE / "runs" / "hang.yaml").read_text())
    start = time.monotonic()
    code, out = pytest_run(project, "problems/hang.yaml", "--claim-timeout", "3", "-v")
    assert time.monotonic() - start < 120
    assert code == 1 and "1 failed, 1 passed" in out, out
    assert "verdict: inconclusive" in out and "timed out after 3 s" in out


def test_a_broken_spec_is_a_collection_error(project):
    (project / "problems" / "broken.yaml").write_text(TRIG.replace("sin(x)**2", "sin(y)**2"))
    code, out = pytest_run(project, "problems", "--collect-only", "-q")
    assert code != 0 and "spec error" in out and "'y'" in out, out
    assert "Traceback" not in out


def test_seed_and_samples_reach_the_runner(project):
    code, out = pytest_run(project, "problems/ch01", "-k", "wrong", "--claim-seed", "3", "--claim-samples", "7",
                           "--junitxml", "j.xml")
    props = {p.get("name"): p.get("value") for p in ET.parse(project / "j.xml").getroot().iter("property")}
    assert props["seed"] == "3" and props["samples"] == "7"


def test_the_project_tests_collect_no_claims():
    """`python -m pytest` in this repository (testpaths = tests) must not take tests/ YAML for claims."""
    result = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q"], capture_output=True, text=True,
                            cwd=ROOT, timeout=300)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert not [line for line in result.stdout.splitlines() if ".yaml::" in line or ".yml::" in line]


@pytest.mark.skipif(not __import__("harness.backends.maxima").backends.maxima.available(), reason="maxima is not installed")
def test_one_maxima_serves_the_whole_session(project, tmp_path):
    log = tmp_path / "starts.log"
    env = {**this_checkout(), "CLAIMCHECK_MAXIMA": str(HERE / "fake_maxima.py"), "FAKE_MAXIMA_LOG": str(log)}
    result = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:randomly", "--claim-samples", "30", "problems"],
                            capture_output=True, text=True, cwd=project, timeout=600, env=env)
    assert "2 failed, 3 passed" in result.stdout, result.stdout
    assert len(log.read_text().split()) == 1, "5 claims in one session must share one Maxima process"
    result = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:randomly", "--claim-backend", "maxima",
                             "problems"], capture_output=True, text=True, cwd=project, timeout=600,
                            env={**env, "CLAIMCHECK_MAXIMA": "no-such-maxima"})
    assert result.returncode == 4 and "the Maxima backend is not installed" in result.stdout + result.stderr


def test_a_second_session_takes_its_verdicts_from_the_cache(project, tmp_path):
    import xml.etree.ElementTree as ET

    def session(name, *args):
        code, output = pytest_run(project, "problems", f"--junitxml={tmp_path / name}", *args)
        assert "2 failed, 3 passed" in output, output
        cases = ET.parse(tmp_path / name).getroot().iter("testcase")
        return {case.get("name"): {p.get("name"): p.get("value") for p in case.iter("property")} for case in cases}

    store = ("--claim-cache-dir", str(tmp_path / "verdicts"))
    cold, warm, uncached = session("cold.xml", *store), session("warm.xml", *store), \
        session("uncached.xml", *store, "--claim-no-cache")
    assert {p["cached"] for p in cold.values()} == {"false"} and {p["cached"] for p in warm.values()} == {"true"}
    assert {p["cached"] for p in uncached.values()} == {"false"}
    drop = lambda props: {k: v for k, v in props.items() if k != "cached"}
    assert {n: drop(p) for n, p in warm.items()} == {n: drop(p) for n, p in cold.items()}
