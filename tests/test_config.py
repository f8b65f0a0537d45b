"""Issue 14 items 2, 4 and 6: `claimcheck new`, the [tool.claimcheck] table (CLI and pytest plugin), and output
that fits CI logs and terminals. Each test is a small project in a temporary folder, run through the real CLI."""

import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.language.kinds import all_kinds

pytest_plugins = ["pytester"]

ROOT = Path(__file__).parent.parent
all_kinds()  # imported before pytester's snapshot of sys.modules

SPEC = """\
source: {document: notes, chapter: 1, problem: "1.1", page: 1}
symbols: {x: real}
claims:
  - id: pythagoras
    kind: identity
    text: sin^2 + cos^2 = 1
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: "1"
  - id: square
    kind: identity
    text: (x + 1)^2 = x^2 + 2x + 1
    lhs: "(x + 1)**2"
    rhs: "x**2 + 2*x + 1"
"""
WRONG = SPEC.replace('rhs: "x**2 + 2*x + 1"', 'rhs: "x**2 + x + 1"')


def claimcheck(*args, cwd, env=None, timeout=600):
    environment = {**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}
    return subprocess.run([sys.executable, "-m", "harness.cli", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=cwd, env=environment)


@pytest.fixture
def project(tmp_path):
    (tmp_path / "specs").mkdir()
    (tmp_path / "specs" / "one.yaml").write_text(SPEC)
    (tmp_path / "pyproject.toml").write_text(
        '[project]\nname = "notes"\n\n[tool.claimcheck]\npaths = ["specs"]\nsamples = 7\nseed = 3\n'
        'backend = "sympy"\njobs = "auto"\njson = "out/results.json"\ncache_dir = "store"\n')
    return tmp_path


def test_the_table_gives_the_defaults_and_the_command_line_wins(project):
    """Issue 14 item 4: paths, samples, seed, backend, jobs, an output path and the cache folder from the table,
    relative to the pyproject.toml even when run from a subfolder; an option on the command line wins."""
    done = claimcheck("run", cwd=project / "specs", env={"CLAIMCHECK_CACHE_DIR": ""})  # the variable would win
    assert done.returncode == 0, done.stderr
    run = json.loads((project / "out" / "results.json").read_text())["run"]
    assert (run["samples"], run["seed"], run["backends"]) == (7, 3, ["sympy"])
    assert (project / "store").is_dir()
    done = claimcheck("run", "--samples", "5", "--json", "other.json", cwd=project)
    assert done.returncode == 0, done.stderr
    assert json.loads((project / "other.json").read_text())["run"]["samples"] == 5


def test_a_bad_table_is_a_usage_error_naming_the_file_and_the_key(project):
    pyproject = project / "pyproject.toml"
    pyproject.write_text('[tool.claimcheck]\nsampels = 7\n')
    done = claimcheck("lint", cwd=project)
    assert done.returncode == 2 and "pyproject.toml" in done.stderr and "'sampels' is not a setting" in done.stderr
    pyproject.write_text('[tool.claimcheck]\nsamples = "many"\n')
    done = claimcheck("lint", cwd=project)
    assert done.returncode == 2 and "samples" in done.stderr and "Traceback" not in done.stderr
    pyproject.write_text('[tool.claimcheck\n')
    done = claimcheck("lint", cwd=project)
    assert done.returncode == 2 and "cannot read it" in done.stderr


def test_the_pytest_plugin_reads_the_table_and_its_ini_options_win(pytester, monkeypatch):
    """Issue 14 item 4: the plugin takes samples from [tool.claimcheck]; its ini option claimcheck_samples wins
    over the table, and --claim-samples over both."""
    monkeypatch.setenv("PYTHONPATH", str(ROOT))
    pytester.mkdir("problems")
    (pytester.path / "problems" / "one.yaml").write_text(SPEC)
    table = '[tool.claimcheck]\nsamples = 7\nbackend = "sympy"\n'
    ini = '[tool.pytest.ini_options]\nclaimcheck_paths = ["problems"]\n'

    def samples(*args):
        result = pytester.runpytest("-p", "no:cacheprovider", "--junitxml=junit.xml", "-n", "0", *args)
        assert result.ret == 0, result.outlines
        properties = ET.parse(pytester.path / "junit.xml").getroot().iter("property")
        return {p.get("value") for p in properties if p.get("name") == "samples"}

    pytester.makepyprojecttoml(table + ini)
    assert samples() == {"7"}
    pytester.makepyprojecttoml(table + ini + "claimcheck_samples = 9\n")
    assert samples() == {"9"}
    assert samples("--claim-samples", "4") == {"4"}


def test_progress_is_plain_lines_in_a_log_and_mismatches_are_said_at_once(project):
    """Issue 14 item 6: with stderr not a terminal, progress lines and one line per mismatch as it happens."""
    (project / "specs" / "one.yaml").write_text(WRONG)
    done = claimcheck("run", cwd=project)
    assert done.returncode == 1
    assert "checked 2/2 claims, 1 mismatch(es)" in done.stderr, done.stderr
    assert "mismatch: one/square: refuted, expected holds" in done.stderr, done.stderr


def test_nothing_is_written_to_the_current_folder_but_what_was_asked(tmp_path):
    """Issue 14 item 6: hypothesis keeps its files under the verdict cache (or a temporary folder), never in
    the working folder; with the default cache, the working folder holds only what the run was asked to write."""
    (tmp_path / "one.yaml").write_text(SPEC)
    work = tmp_path / "work"
    work.mkdir()
    for extra in ([], ["--no-cache"]):
        done = claimcheck("run", str(tmp_path / "one.yaml"), "--backend", "sympy", "--cache-dir",
                          str(tmp_path / "cache"), *extra, cwd=work)
        assert done.returncode == 0, done.stderr
        assert list(work.iterdir()) == []
    # What hypothesis would write (it writes nothing now: no example database, no cache of the constants of
    # the modules loaded, which the sampler turns off) goes under the verdict cache, or a temporary folder.
    from hypothesis.configuration import storage_directory

    from harness.cli import _hypothesis_home

    def storage():
        where = storage_directory("examples")
        return Path(getattr(where, "path", where))  # a StorageDirectory in recent versions, a Path before

    class Cache:
        directory = tmp_path / "cache"
    with _hypothesis_home(Cache()):
        assert storage().is_relative_to(tmp_path / "cache" / "hypothesis")
    with _hypothesis_home(None):
        assert storage().is_relative_to(tempfile.gettempdir()) and not storage().is_relative_to(tmp_path)


def test_several_patterns_select_claims_matching_any(project):
    done = claimcheck("run", "-k", "pythag", "-k", "one/squ*", "--json", "r.json", cwd=project)
    assert done.returncode == 0, done.stderr
    assert [c["id"] for c in json.loads((project / "r.json").read_text())["claims"]] == ["one/pythagoras", "one/square"]
    done = claimcheck("run", "-k", "pythag", "--json", "r.json", cwd=project)
    assert [c["id"] for c in json.loads((project / "r.json").read_text())["claims"]] == ["one/pythagoras"]


def test_colour_on_and_off(project):
    coloured = claimcheck("--color", "run", cwd=project)
    plain = claimcheck("--no-color", "run", cwd=project, env={"FORCE_COLOR": "1"})
    assert "\x1b[" in coloured.stdout and "\x1b[" not in plain.stdout


def test_new_writes_a_lint_clean_skeleton_and_never_overwrites(tmp_path):
    """Issue 14 item 2: in the chapter's folder of the document's folder, named after the problem and its title,
    with its source; lint-clean, and its example claim checks through the real pipeline."""
    library = tmp_path / "problems" / "notes-folder" / "ch01"
    library.mkdir(parents=True)
    (library / "1.1-first.yaml").write_text(SPEC)
    done = claimcheck("new", "2.7", "--title", "A bead on a hoop, rotating", "--page", "12", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    path = tmp_path / "problems" / "notes-folder" / "ch02" / "2.7-a-bead-on-a-hoop-rotating.yaml"
    import yaml
    document = yaml.safe_load(path.read_text())
    assert document["source"] == {"document": "notes", "chapter": 2, "problem": "2.7", "page": 12}
    assert document["title"] == "A bead on a hoop, rotating"
    assert claimcheck("lint", str(path), cwd=tmp_path).returncode == 0
    done = claimcheck("run", str(path), "--backend", "sympy", "--json", "r.json", cwd=tmp_path)
    assert done.returncode == 0 and json.loads((tmp_path / "r.json").read_text())["claims"][0]["verdict"] == "proved"
    path.write_text("edited")
    done = claimcheck("new", "2.7", "--title", "A bead on a hoop, rotating", cwd=tmp_path)
    assert done.returncode == 2 and "never overwrites" in done.stderr and path.read_text() == "edited"
    done = claimcheck("new", "x", cwd=tmp_path)
    assert done.returncode == 2 and "--chapter" in done.stderr
