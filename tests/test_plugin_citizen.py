"""Issue 14 item 7: the pytest plugin is active wherever claimcheck is installed (its pytest11 entry point), so
it collects claims only where asked and imports nothing heavy at start-up."""

from pathlib import Path

import pytest

from harness.language.kinds import all_kinds

pytest_plugins = ["pytester"]

ROOT = Path(__file__).parent.parent
all_kinds()  # imported before pytester's snapshot of sys.modules, the kinds outlive its in-process runs

SPEC = """\
source: {document: elsewhere, chapter: 1, problem: "1.1", page: 1}
symbols: {x: real}
claims:
  - id: pythagoras
    kind: identity
    text: sin^2 + cos^2 = 1
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: "1"
"""

HEAVY = ("sympy", "mpmath", "hypothesis", "jsonschema", "harness.backends", "harness.runner", "harness.language")

REPORT_MODULES = f"""\
import sys

HEAVY = {HEAVY!r}


def pytest_sessionfinish():
    print("PLUGIN", "harness.pytest_plugin" in sys.modules)
    print("HEAVY", sorted(m for m in sys.modules if m.startswith(HEAVY)))
"""


@pytest.fixture
def unrelated(pytester, monkeypatch):
    """Someone else's project, with claimcheck installed: a problems/ folder of YAML specs and one test."""
    monkeypatch.setenv("PYTHONPATH", str(ROOT))  # a subprocess imports this checkout's harness
    pytester.mkdir("problems")
    pytester.mkdir("specs")
    (pytester.path / "problems" / "exercise.yaml").write_text(SPEC)
    (pytester.path / "problems" / "notes.yaml").write_text("colour: blue\n")
    (pytester.path / "specs" / "mine.yaml").write_text(SPEC)
    pytester.makepyfile(test_own="def test_own():\n    pass\n")
    return pytester


def collected(result):
    return sorted(line for line in result.outlines if "::" in line)


def test_the_plugin_is_active_through_its_entry_point(unrelated):
    assert unrelated.parseconfig().pluginmanager.hasplugin("claimcheck")
    result = unrelated.runpytest("--help")
    assert "claimcheck_paths" in result.stdout.str() and "--claim-backend" in result.stdout.str()


def test_an_unrelated_project_s_problems_folder_is_left_alone(unrelated):
    """Issue 14 item 7: without the ini option, no YAML is taken for claims, under problems/ or anywhere."""
    result = unrelated.runpytest("--collect-only", "-q")
    assert collected(result) == ["test_own.py::test_own"], result.outlines
    result = unrelated.runpytest("--collect-only", "-q", "problems")
    assert collected(result) == [], "naming the folder does not make its YAML claims"


def test_the_ini_option_names_the_claim_folders(unrelated):
    """Issue 14 item 7: claimcheck_paths (relative to the configuration file) is where claims are collected."""
    unrelated.makefile(".ini", pytest="[pytest]\nclaimcheck_paths = problems\n")
    result = unrelated.runpytest("--collect-only", "-q")
    assert collected(result) == ["problems/exercise.yaml::pythagoras", "test_own.py::test_own"], result.outlines
    unrelated.makepyprojecttoml('[tool.pytest.ini_options]\nclaimcheck_paths = ["specs"]\n')
    (unrelated.path / "pytest.ini").unlink()
    result = unrelated.runpytest("--collect-only", "-q")
    assert collected(result) == ["specs/mine.yaml::pythagoras", "test_own.py::test_own"], result.outlines


def test_a_spec_named_on_the_command_line_is_collected(unrelated):
    result = unrelated.runpytest("--collect-only", "-q", "problems/exercise.yaml")
    assert collected(result) == ["problems/exercise.yaml::pythagoras"], result.outlines


def test_pytest_start_up_imports_nothing_heavy(unrelated):
    """Issue 14 item 7: in a fresh interpreter, a session without claims loads neither SymPy nor the backends,
    even with --claim-backend given; a session with claims loads them when it collects them."""
    unrelated.makeconftest(REPORT_MODULES)
    result = unrelated.runpytest_subprocess("-s", "-q", "--claim-backend", "sympy")
    assert result.ret == 0, result.outlines
    result.stdout.fnmatch_lines(["*PLUGIN True", "HEAVY []"])
    result = unrelated.runpytest_subprocess("-s", "-q", "--collect-only", "problems/exercise.yaml")
    assert "HEAVY []" not in result.outlines and any("PLUGIN True" in line for line in result.outlines), result.outlines


def test_a_missing_backend_is_still_a_usage_error_once_claims_are_collected(unrelated, monkeypatch):
    """Choosing the backends moved from start-up to collection: a named backend that is not installed stops
    the session (exit 4) before any claim runs, and does not trouble a session without claims."""
    monkeypatch.setenv("CLAIMCHECK_MAXIMA", "no-such-maxima")
    result = unrelated.runpytest_subprocess("--claim-backend", "maxima", "problems/exercise.yaml")
    assert result.ret == 4 and "the Maxima backend is not installed" in result.stderr.str(), result.outlines
    result = unrelated.runpytest_subprocess("--claim-backend", "maxima", "test_own.py")
    assert result.ret == 0, result.outlines


def test_the_package_metadata():
    """Issue 14 item 7: a license, Linux only (the runner forks, the Maxima session reads /proc), project URLs,
    and the version in one place (harness.__version__, read by setuptools)."""
    import tomllib

    import harness

    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    metadata = project["project"]
    assert metadata["license"] and all((ROOT / name).is_file() for name in metadata["license-files"])
    systems = [c for c in metadata["classifiers"] if c.startswith("Operating System ::")]
    assert systems == ["Operating System :: POSIX :: Linux"]
    assert {"Homepage", "Source", "Issues"} <= set(metadata["urls"])
    assert "version" not in metadata and metadata["dynamic"] == ["version"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "harness.__version__"}
    assert harness.__version__.count(".") == 2
    pytest_ini = project["tool"]["pytest"]["ini_options"]
    assert pytest_ini["testpaths"] == ["tests"], "`python -m pytest` runs the harness's tests only"
    assert pytest_ini["claimcheck_paths"] == ["problems"], "`pytest problems/` runs the library"
