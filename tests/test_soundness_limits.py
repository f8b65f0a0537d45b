"""Issue 10, items 11-14: limits that must hold while loading and reporting.

Every spec under tests/hostile/limits/ must be refused by `claimcheck lint` with exit 2, within a hard
wall-clock bound and a memory bound, with a message naming what its `# error:` lines say and no
traceback. Each command runs in a subprocess, so that a regression hangs or crashes only that process.
"""

import os
import resource
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
HOSTILE = Path(__file__).parent / "hostile" / "limits"
WALL = float(os.environ.get("CLAIMCHECK_LIMIT_SECONDS", "20"))  # seconds per command
MEMORY = 2 * 1024 ** 3  # bytes of address space per command
MAX_MESSAGE = 4000  # characters of stderr a refusal may print

ITEM_11 = ["gamma-huge", "float-literal-huge", "power-tower", "power-of-product", "given-squaring",
           "matrix-power", "det-9x9", "inv-9x9", "tensor-expand", "dt-nested", "given-chain-40"]
ITEM_13 = ["alias-bomb", "recursive-alias", "deep-nesting", "long-message"]
ITEM_14 = ["ragged-matrix", "mixed-matrix", "matrix-entry-matrix", "empty-matrix", "non-string-key",
           "non-string-key-claim", "unhashable-kind"]


def _limit_memory():
    hard = resource.getrlimit(resource.RLIMIT_AS)[1]
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, hard))  # the soft limit: a worker sets its own


def bounded(args, **kw):
    """Run a command from the worktree root under the wall-clock and memory bounds."""
    try:
        return subprocess.run(args, capture_output=True, text=True, timeout=WALL, cwd=ROOT,
                              preexec_fn=_limit_memory, **kw)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{' '.join(map(str, args))[:200]} did not finish within {WALL:g} s")


def claimcheck(*args):
    return bounded([sys.executable, "-m", "harness.cli", *map(str, args)])


def assert_refused(path, command="lint", *extra):
    expected = [line.split("# error:", 1)[1].strip() for line in path.read_text().splitlines()
                if line.startswith("# error:")]
    assert expected, f"{path.name} says no '# error:' to expect"
    result = claimcheck(command, *extra, path)
    message = " ".join(result.stderr.split())
    assert "Traceback" not in result.stderr + result.stdout, result.stderr[-2000:]
    assert result.returncode == 2, (result.returncode, result.stdout[-500:], result.stderr[-2000:])
    assert str(path) in message
    for fragment in expected:
        assert fragment in message, f"{fragment!r} not in {message[:1000]!r}"
    assert len(result.stderr) < MAX_MESSAGE, f"a message of {len(result.stderr)} characters"


@pytest.mark.parametrize("name", ITEM_11)
def test_loading_computes_nothing_costly(name):
    """Issue 10 item 11: huge gamma, literals, power towers, matrix powers, 9x9 det/inv, the tensor
    kind's expand, nested Dt and doubling `given` chains are refused by lint in bounded time."""
    assert_refused(HOSTILE / f"{name}.yaml")


@pytest.mark.parametrize("name", ["gamma-huge", "matrix-power", "tensor-expand"])
def test_loading_part_of_run_is_bounded(name):
    """Issue 10 item 11: `run` loads with the same bounds (exit 2 before any claim is checked)."""
    assert_refused(HOSTILE / f"{name}.yaml", "run", "--backend", "sympy")


@pytest.mark.parametrize("name", ITEM_13)
def test_yaml_bombs_and_long_messages_are_refused(name):
    """Issue 10 item 13: alias bombs, recursive aliases and deep nesting are refused; every message
    quoting the spec is cut to a bounded length."""
    assert_refused(HOSTILE / f"{name}.yaml")


def test_a_spec_file_has_a_size_limit(tmp_path):
    """Issue 10 item 13: a file past the documented size limit is refused before it is parsed."""
    path = tmp_path / "huge.yaml"
    path.write_text("source: {document: tests, chapter: 0, problem: x, page: 1}\nclaims: []\n"
                    + "# padding\n" * 200_000)
    result = claimcheck("lint", path)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert str(path) in result.stderr and "larger than" in result.stderr


@pytest.mark.parametrize("name", ITEM_14)
def test_malformed_shapes_are_spec_errors(name):
    """Issue 10 item 14: ragged, mixed and empty matrices, a matrix as an entry, non-string keys, a list as kind
    get a spec error naming the file, claim and field, never a traceback."""
    assert_refused(HOSTILE / f"{name}.yaml")


def test_a_ragged_matrix_does_not_stop_the_run():
    """Issue 10 item 14: `run` refuses the ragged matrix as a spec error (exit 2), no traceback."""
    assert_refused(HOSTILE / "ragged-matrix.yaml", "run", "--backend", "sympy")


# Item 12: the parent renders a claim's math after a timeout. The chain of 40 `given` definitions is
# refused at load now (item 11), so the script lifts the parser's size bound to build the claim.
TIMED_OUT_CLAIM = textwrap.dedent("""
    import sys
    import harness.language.parser
    harness.language.parser.MAX_NODES = 10 ** 30  # build the claim the loader now refuses
    from harness.settings import Settings
    from harness.runner import run_claims
    from harness.language.spec import load_problem
    claim = load_problem(sys.argv[1]).claims[0]
    [result] = run_claims([claim], Settings(samples=5, timeout=1.0, backends=("sympy",)))
    assert result["verdict"] == "inconclusive", result["verdict"]
    from harness.report.mathml import MAX_MATHML
    assert result["math"] and all(len(e.get("mathml", "")) <= MAX_MATHML and len(e.get("text", "")) < 5000
                                  for e in result["math"])
    print("ok")
""")


def test_the_parent_renders_a_timed_out_claim_in_bounded_time():
    """Issue 10 item 12: after a timeout, the math of a claim whose expression tree is huge (a chain of
    40 `given`, each using the previous one twice) is shown as bounded text, quickly."""
    result = bounded([sys.executable, "-c", TIMED_OUT_CLAIM, HOSTILE / "given-chain-40.yaml"])
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr[-2000:]


RENDER = textwrap.dedent("""
    import dataclasses, sys
    import sympy as sp
    from harness.report.mathml import claim_math
    import yaml
    from harness.language.spec import build_problem
    from harness.report.mathml import MAX_MATHML
    wide = " + ".join(f"sin(x)**{i}*cos(x)/(1 + x**{i})" for i in range(150))  # as wide as the parser allows
    spec = {"source": {"document": "t", "chapter": 0, "problem": "x", "page": 1}, "symbols": {"x": "real"},
            "claims": [{"id": "a", "kind": "identity", "text": "t", "lhs": wide, "rhs": [wide, wide],
                        "given": {"y": wide}, "where": [wide + " > 0"]}]}
    claim = build_problem(spec, "t.yaml").claims[0]
    x = sp.Symbol("x")
    e = x + 1
    for _ in range(60):
        e = e * x + e  # a tree of 2**60 nodes, held in a few hundred
    claim = dataclasses.replace(claim, fields={"lhs": e, "rhs": [e, e], "steps": [e, (e, x)]}, where=[e > 0])
    entries = claim_math(claim)  # the math as written: the parsed tree of 2**60 nodes is never walked
    assert entries and all(len(e.get("mathml", "")) <= MAX_MATHML and len(e.get("text", "")) < 5000
                           for e in entries), entries
    print("ok")
""")


def test_claim_math_is_bounded_for_huge_trees():
    """Issue 10 item 12: claim_math prints the spec's own text, bounded (MathML or a plain-text fallback),
    for the widest expressions the parser accepts in every place (a field, a list, a given, a condition),
    and never walks the parsed tree (here one of 2**60 nodes)."""
    result = bounded([sys.executable, "-c", RENDER])
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr[-2000:]
