"""Bad input: every file under tests/invalid/ must be refused by `claimcheck lint` with exit 2,
a message naming what its `# error:` lines say, and no traceback."""

from pathlib import Path

import pytest
from conftest import cli as claimcheck

INVALID = sorted((Path(__file__).parent / "invalid").glob("*.yaml"))


@pytest.mark.parametrize("path", INVALID, ids=[p.stem for p in INVALID])
def test_invalid_spec_is_refused_with_a_clear_message(path):
    expected = [line.split("# error:", 1)[1].strip() for line in path.read_text().splitlines()
                if line.startswith("# error:")]
    assert expected, f"{path.name} says no '# error:' to expect"
    for command in ("lint", "run"):
        result = claimcheck(command, str(path))
        message = " ".join(result.stderr.split())
        assert result.returncode == 2, (command, result.stdout, result.stderr)
        assert "Traceback" not in result.stderr + result.stdout
        assert str(path) in message
        for fragment in expected:
            assert fragment in message, f"{fragment!r} not in {message!r}"


def test_no_code_from_a_spec_ran():
    # The code-* and yaml-python-tag specs above try to create these files.
    for name in ("claimcheck-code-pwned", "claimcheck-yaml-pwned"):
        assert not Path("/tmp", name).exists()


def test_a_missing_path_is_a_usage_error(tmp_path):
    result = claimcheck("lint", str(tmp_path / "nowhere"))
    assert result.returncode == 2 and "no such file or folder" in result.stderr


def test_every_error_of_a_library_is_reported(tmp_path):
    for name in ("undeclared-name.yaml", "unknown-kind.yaml"):
        (tmp_path / name).write_text((Path(__file__).parent / "invalid" / name).read_text())
    result = claimcheck("lint", str(tmp_path))
    assert result.returncode == 2
    assert "undeclared name 'z'" in result.stderr and "unknown kind 'identiy'" in result.stderr
