"""GitHub Actions annotations for the claims of a JSON report that did not meet their expectation."""

from __future__ import annotations

import re
from pathlib import Path

from harness.language.errors import printable
from harness.language.verdicts import describe_counterexample, expectation

MAX_SPEC_BYTES = 50 * 1024 * 1024  # a saved report may name any file: look for the claim's line in a spec-sized one


def _escape_data(text):
    # A workflow command is one line: newlines are %0A; other control characters (ESC) are shown as escapes.
    return printable(str(text).replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A"), keep="\t")


def _escape_property(text):
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def claim_line(path, claim_id):
    """The line of `- id: <claim id>` in a problem file, or None when the file or the line is not found."""
    try:
        path = Path(path)
        if not path.is_file() or path.stat().st_size > MAX_SPEC_BYTES:  # never /dev/zero, a FIFO, a huge file
            return None
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    pattern = re.compile(r"^\s*(-\s*)?id:\s*['\"]?" + re.escape(claim_id) + r"['\"]?\s*(#.*)?$")
    for number, line in enumerate(lines, 1):
        if pattern.match(line):
            return number
    return None


def annotations(report, root=None):
    """One `::error file=...,line=...,title=...::message` workflow command per mismatch."""
    out = []
    for claim in report.get("claims", []):
        if claim.get("ok"):
            continue
        file = claim.get("file", "")
        claim_id = claim["id"].split("/", 1)[-1]
        line = claim_line(Path(root or ".") / file, claim_id)
        title = f"{claim['id']}: {claim.get('verdict')} (expected: {expectation(claim.get('expect', True))})"
        message = claim.get("detail") or claim.get("verdict", "")
        example = claim.get("counterexample")
        if example and "counterexample" not in message:
            message += f"\ncounterexample: {describe_counterexample(example)}"
        props = [f"file={_escape_property(file)}"] + ([f"line={line}"] if line else []) + [f"title={_escape_property(title)}"]
        out.append(f"::error {','.join(props)}::{_escape_data(message)}")
    return out
