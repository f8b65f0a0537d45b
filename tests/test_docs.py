"""The README's commands are the ones CI runs, and its examples are real."""

import re
from pathlib import Path

ROOT = Path(__file__).parent.parent


def readme_commands():
    return re.findall(r"```sh\n(.*?)\n```", (ROOT / "README.md").read_text(), re.S)


def test_ci_runs_the_readme_test_command():
    test_command = "pip install -e '.[test]' && python -m pytest"
    assert test_command in readme_commands()
    ci = (ROOT / ".ci" / "run").read_text()
    assert test_command in ci and "bash .ci/system-packages maxima chromium" in ci


def test_readme_main_command_installs_maxima_and_runs_the_library():
    assert any(c.startswith("bash .ci/system-packages maxima && pip install -e . && claimcheck run problems/")
               for c in readme_commands())


def test_readme_example_is_the_library_file():
    text = (ROOT / "README.md").read_text()
    example = (ROOT / "problems/goldstein/ch09/9.2-phase-space-rotation.yaml").read_text()
    assert example.split("claims:")[0] in text


def test_readme_lists_every_kind():
    from harness.language.kinds import all_kinds
    text = (ROOT / "README.md").read_text()
    for name in all_kinds():
        assert f"| `{name}` |" in text, name
