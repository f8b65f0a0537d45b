"""Tests of the harness are mostly data: YAML claims under tests/cases/ with the verdict
the harness must reach (`test:`), run through the real loader and runner."""

import subprocess
import traceback
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from harness.cli import main
from harness.language.spec import build_problem

CASES = Path(__file__).parent / "cases"


def load_case_file(path):
    """A problem file whose claims carry `test:` expectations; returns (problem, {claim id: expectation})."""
    document = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    expectations = {raw["id"]: raw.pop("test") for raw in document["claims"]}
    return build_problem(document, path), expectations


@pytest.fixture(autouse=True)
def cold_verdict_cache(tmp_path_factory, monkeypatch):
    """Every test starts with an empty verdict cache of its own (the CLI and its subprocesses read
    CLAIMCHECK_CACHE_DIR), so that no test passes on a verdict another run left behind."""
    monkeypatch.setenv("CLAIMCHECK_CACHE_DIR", str(tmp_path_factory.mktemp("verdict-cache")))


def cli(*args):
    """`claimcheck ARGS` in this process (click's CliRunner), as a CompletedProcess: what the command prints and
    its exit code, without a Python and SymPy started per call. An exception that escaped the command appears in
    stderr as a process would print it ("Traceback ..."). For commands that check no claim (lint, a spec error)."""
    result = CliRunner().invoke(main, [str(a) for a in args])
    stderr = result.stderr
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        stderr += "".join(traceback.format_exception(result.exception))
    return subprocess.CompletedProcess(args, result.exit_code, result.stdout, stderr)
