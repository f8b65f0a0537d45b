"""Issue 14 item 3: `claimcheck explain ID` checks one claim through the real pipeline and says why its verdict
is what it is."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parent.parent


def explain(*args):
    return subprocess.run([sys.executable, "-m", "harness.cli", "explain", *args], capture_output=True, text=True,
                          timeout=600, cwd=ROOT)


def test_explain_an_erratum_shows_the_counterexample_with_both_sides():
    done = explain("1.10-point-transformation/ds-printed", "--samples", "20")
    assert done.returncode == 0, done.stderr
    text = done.stdout
    assert "(identity) in problems/goldstein/ch01/1.10-point-transformation.yaml" in text
    assert "erratum: L depends on s_j also through the velocities" in text
    assert "fields, with `given` substituted" in text and "lhs: " in text and "Derivative(g(s, t), s)" in text
    assert "verdict: refuted" in text and "expected: is refuted, so ok" in text
    assert "counterexample: s = " in text and "lhs = " in text and "rhs = " in text and "with g(s, t) = " in text
    assert "dimensions: consistent (lhs = rhs: " in text  # the file declares dimensions; the slip is not one of them


def test_explain_a_numeric_claim_shows_what_no_backend_could_reduce():
    done = explain("3.32-rectangular-well-refraction/arcsin-as-arccos", "--samples", "20")
    assert done.returncode == 0, done.stderr
    text = done.stdout
    assert "verdict: numeric" in text and "not a proof" in text
    assert "SymPy: unknown" in text and "what it could not reduce: " in text
    assert "20 valid sample point(s), e.g. a = " in text
    assert "dimensions: consistent" in text


def test_explain_needs_one_claim():
    done = explain("no-such-claim")
    assert done.returncode == 2 and "names 0 claims" in done.stderr
    done = explain("1.10-point-transformation/")
    assert done.returncode == 2 and "claims, not one" in done.stderr
