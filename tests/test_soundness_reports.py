"""Issue 10, items 15 to 20: reports are never lost and never unsafe.

The hostile data is under tests/hostile/reports/. The CLI runs in-process (click's CliRunner).
"""

import base64
import hashlib
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from click.testing import CliRunner

from harness import cli
from harness.language.errors import SpecError
from harness.report import annotations, render_html, write_html
from harness.report import json_report as reports
from harness.report.html import report_files, safe_mathml

ROOT = Path(__file__).parent.parent
HOSTILE = Path(__file__).parent / "hostile" / "reports"
SPEC = HOSTILE / "hostile-text.yaml"
MISSPELT_KIND = "source: {document: d, chapter: 1, problem: p, page: 1}\nclaims: [{id: a, kind: identiy, text: t}]\n"
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ud800-\udfff]")  # what must reach no terminal and no XML


def claimcheck(*args):
    return CliRunner().invoke(cli.main, [str(a) for a in args])


def saved(name):
    return json.loads((HOSTILE / name).read_text(encoding="utf-8"))


# -- item 15 -------------------------------------------------------------------------------------------------------

def test_a_lone_surrogate_loses_no_report(tmp_path):
    """Issue 10 item 15: a lone surrogate in a claim's text: the JSON, JUnit and HTML reports are all written,
    whole, and the JSON reads back as the same text."""
    result = claimcheck("run", SPEC, "--samples", 10, "--json", tmp_path / "r.json", "--junit", tmp_path / "r.xml",
                        "--html", tmp_path / "html")
    assert result.exit_code == 1, result.output
    report = json.loads((tmp_path / "r.json").read_text(encoding="utf-8"))
    assert "\ud800" in report["claims"][0]["text"] and "\x1b[31m" in report["claims"][0]["text"]
    assert report["summary"]["total"] == 2
    assert ET.parse(tmp_path / "r.xml").getroot().get("tests") == "2"
    html = (tmp_path / "html" / "index.html").read_text(encoding="utf-8")
    assert "\\ud800" in html and html.rstrip().endswith("</html>")
    assert not [p.name for p in tmp_path.rglob(".*")], "no temporary file is left behind"


def test_a_report_that_fails_half_way_leaves_the_old_one(tmp_path):
    """Issue 10 item 15: a report is written to a temporary file and renamed into place: a failure while
    writing leaves the previous report whole, and no temporary file."""
    path = tmp_path / "r.json"
    path.write_text('{"old": true}\n')
    with pytest.raises(TypeError):
        reports.write_json(path, {"claims": [{"id": "a/b"}], "summary": {"unserializable": {1, 2}}})
    assert json.loads(path.read_text()) == {"old": True}
    assert [p.name for p in tmp_path.iterdir()] == ["r.json"]


# -- item 16 -------------------------------------------------------------------------------------------------------

HOSTILE_RESULT = {"id": "st\x1bem/claim", "file": "f\x00.yaml", "kind": "identity", "expect": True,
                  "verdict": "refuted", "ok": False, "text": "\x1b[31mred\x0c \x07 \x9b \ud800 \ufffe", "detail": "\x01",
                  "seconds": 0.1,
                  "counterexample": {"point": {"a\x1b": "1"}, "lhs": "\x08", "rhs": "2"}, "erratum": None}


def test_junit_is_well_formed_whatever_the_text(tmp_path):
    """Issue 10 item 16: control characters (and a lone surrogate) in a claim's text: the JUnit XML is
    well-formed, and shows each as an escape."""
    reports.write_junit(tmp_path / "r.xml", [HOSTILE_RESULT], 1.0)
    root = ET.parse(tmp_path / "r.xml").getroot()
    failure = root.find(".//failure").text
    assert "\\x1b[31mred\\x0c \\x07 \\x9b \\ud800 \\ufffe" in failure
    assert root.find(".//testcase").get("classname") == "st\\x1bem"
    assert not CONTROL.search((tmp_path / "r.xml").read_text(encoding="utf-8"))


def test_no_escape_sequence_of_a_spec_reaches_the_terminal(tmp_path):
    """Issue 10 item 16: ESC sequences, C1 controls and other control characters of a spec's text are shown
    as escapes in the table of mismatches, in spec errors and in `claimcheck report`, never sent raw."""
    result = claimcheck("run", SPEC, "--samples", 10, "--json", tmp_path / "r.json")
    assert result.exit_code == 1, result.output
    assert "\\x1b[31mRED" in result.output and "\\x9b31m" in result.output and "\\ud800" in result.output
    assert not CONTROL.search(result.output)
    shown = claimcheck("report", tmp_path / "r.json")
    assert shown.exit_code == 0 and "\\x1b[31mRED" in shown.output and not CONTROL.search(shown.output)
    bad = tmp_path / "esc\x1b[2J\x9b.yaml"
    bad.write_text(MISSPELT_KIND)
    linted = claimcheck("lint", bad)
    assert linted.exit_code == 2 and "unknown kind" in linted.output
    assert "esc\\x1b[2J\\x9b.yaml" in linted.output and not CONTROL.search(linted.output)


def test_annotations_carry_no_control_character():
    """Issue 10 item 16: a GitHub annotation shows a control character of the report as an escape."""
    lines = annotations({"claims": [{**HOSTILE_RESULT, "detail": "detail \x1b[2J\x07 \ud800"}]})
    assert len(lines) == 1 and "detail \\x1b[2J\\x07 \\ud800" in lines[0]
    assert not CONTROL.search(lines[0])


# -- item 17 -------------------------------------------------------------------------------------------------------

@pytest.fixture
def no_run(monkeypatch):
    """run_claims replaced: the calls are recorded, no claim is checked."""
    calls = []
    import harness.runner
    monkeypatch.setattr(harness.runner, "run_claims", lambda claims, *a, **k: calls.append(claims) or [])
    return calls


@pytest.mark.parametrize("option", ["--json", "--junit", "--html"])
def test_an_output_path_that_cannot_be_written_is_refused_before_the_run(tmp_path, no_run, option):
    """Issue 10 item 17: an output path that cannot be written (here: under a regular file) is a usage error,
    exit 2, before any claim is checked."""
    (tmp_path / "a-file").write_text("")
    result = claimcheck("run", ROOT / "tests/runs/mismatch.yaml", option, tmp_path / "a-file" / "report")
    assert result.exit_code == 2, result.output
    assert "cannot write" in result.output and option in result.output
    assert no_run == [], "no claim was checked"


def test_an_output_folder_is_made_when_missing(tmp_path):
    """Issue 10 item 17: a path whose folders do not exist yet can be written: they are made."""
    out = tmp_path / "reports" / "ci" / "r.json"
    result = claimcheck("run", ROOT / "tests/runs/mismatch.yaml", "--samples", 10, "--json", out)
    assert result.exit_code == 1 and json.loads(out.read_text())["summary"]["total"] == 2


def test_an_internal_error_exits_3_not_1(monkeypatch):
    """Issue 10 item 17: an internal error (a bug) exits 3, never 1, which says that a claim did not meet its
    expectation."""
    def broken(*args, **kwargs):
        raise RuntimeError("a bug in the runner")

    import harness.runner
    monkeypatch.setattr(harness.runner, "run_claims", broken)
    result = claimcheck("run", ROOT / "tests/runs/mismatch.yaml")
    assert result.exit_code == 3, result.output
    assert "internal error" in result.output and "a bug in the runner" in result.output


def test_an_empty_selection_exits_5(tmp_path, no_run):
    """Issue 10 item 17: -k that matches nothing, or a folder with no YAML, is not a success: exit 5, with a
    message (as pytest when it collects nothing)."""
    nothing = claimcheck("run", ROOT / "tests/runs/mismatch.yaml", "-k", "no-such-claim")
    assert nothing.exit_code == 5 and "no claim matches -k 'no-such-claim'" in nothing.output
    empty = tmp_path / "empty"
    empty.mkdir()
    for command in ("run", "lint"):
        result = claimcheck(command, empty)
        assert result.exit_code == 5 and "no spec file" in result.output, (command, result.output)
    assert no_run == []


# -- item 18 -------------------------------------------------------------------------------------------------------

MALFORMED = sorted(HOSTILE.glob("bad-*.json"))


@pytest.mark.parametrize("mode", [[], ["--html", "HTML"], ["--github"]], ids=["summary", "html", "github"])
@pytest.mark.parametrize("path", MALFORMED, ids=[p.stem for p in MALFORMED])
def test_a_malformed_saved_report_is_refused_cleanly(tmp_path, path, mode):
    """Issue 10 item 18: `claimcheck report` on valid JSON of the wrong shape (claims not objects, missing
    keys, wrong types, NaN) exits 2 with a message naming what is wrong, never a traceback."""
    result = claimcheck("report", path, *[str(tmp_path / m) if m == "HTML" else m for m in mode])
    assert result.exit_code == 2, result.output
    assert isinstance(result.exception, SystemExit), result.exception
    assert "not a claimcheck JSON report" in result.output or "cannot read the report" in result.output
    assert not (tmp_path / "HTML").exists(), "nothing is written for a refused report"


def test_json_that_python_cannot_read_is_refused_cleanly(tmp_path):
    """Issue 10 item 18: a number of 5000 digits and nesting deeper than the recursion limit exit 2."""
    for name, text in (("digits", '{"run": {}, "claims": [], "n": ' + "9" * 5000 + "}"),
                       ("deep", "[" * 100_000 + "]" * 100_000)):
        (tmp_path / name).write_text(text)
        result = claimcheck("report", tmp_path / name)
        assert result.exit_code == 2 and "cannot read the report" in result.output, (name, result.output)


def test_a_well_formed_saved_report_still_renders(tmp_path):
    """Issue 10 item 18: the shape check accepts what `claimcheck run --json` writes, and an odd chapter
    ('²' is a digit to str.isdigit, but no int) renders."""
    for name in ("valid.json", "chapter-superscript.json"):
        for mode in ([], ["--html", str(tmp_path / name)], ["--github"]):
            result = claimcheck("report", HOSTILE / name, *mode)
            assert result.exit_code == 0, (name, mode, result.output)
    assert reports.report_error(saved("valid.json")) is None


def test_a_report_naming_a_fifo_as_its_file_does_not_hang(tmp_path):
    """Issue 10 item 18: --github looks for a claim's line only in a regular file (a saved report may name a
    FIFO or /dev/zero)."""
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    report = saved("valid.json")
    for claim in report["claims"]:
        claim["file"] = str(fifo)
    (tmp_path / "r.json").write_text(json.dumps(report))
    result = subprocess.run([sys.executable, "-m", "harness.cli", "report", str(tmp_path / "r.json"), "--github"],
                            capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert result.returncode == 0 and result.stdout.startswith(f"::error file={fifo},title="), result.stdout


# -- item 19 -------------------------------------------------------------------------------------------------------

BYPASS = saved("mathml-bypass.json")["claims"][0]["math"][0]["mathml"]


def test_the_sanitizer_rebuilds_the_markup_from_the_tree():
    """Issue 10 item 19: a processing instruction that hides an <img onerror> from the XML parser does not
    reach the page; the markup is rebuilt from the parsed tree, never passed on as given."""
    rebuilt = safe_mathml(BYPASS)
    assert rebuilt == '<math xmlns="http://www.w3.org/1998/Math/MathML"><mi>x</mi></math>'
    for hidden in ("<math><mi><![CDATA[<img src=x onerror=alert(1)>]]></mi></math>",
                   "<math><mi>x</mi><!-- <img src=x onerror=alert(1)> --></math>",
                   '<math><mtext>&lt;img src=x onerror="alert(1)"&gt;</mtext></math>'):
        markup = safe_mathml(hidden)
        assert markup is not None and "<img" not in markup, markup
    assert safe_mathml('<math xmlns:h="http://www.w3.org/1999/xhtml"><h:mi>x</h:mi></math>') is None
    files = dict(report_files(saved("mathml-bypass.json")))  # the index, claims.js and the problem pages
    assert rebuilt in files["problems/mismatch.html"], "the page shows the rebuilt formula"
    for name, text in files.items():
        assert "onerror" not in text and "<img" not in text, name


def _policy(html):
    return re.search(r'http-equiv="Content-Security-Policy" content="([^"]*)"', html).group(1)


def test_the_policy_allows_the_page_script_by_its_hash_only():
    """Issue 10 item 19: script-src has no 'unsafe-inline': it names the hash of the page's own script, and
    'strict-dynamic', so that the script may load claims.js (a script it creates; markup that would load one,
    an injected <script src>, is ignored); base-uri 'none', so that no injected <base> moves what it loads.
    A problem page runs no script at all."""
    files = dict(report_files(saved("valid.json")))
    html = files["index.html"]
    assert html == render_html(saved("valid.json"))
    policy = _policy(html)
    script_src = re.search(r"script-src ([^;]*)", policy).group(1).split()
    assert "'unsafe-inline'" not in script_src and "'self'" not in script_src and len(script_src) == 2
    assert "base-uri 'none'" in policy and "default-src 'none'" in policy
    assert html.count("<script") == 1
    script = re.search(r"<script>(.*?)</script>", html, re.S).group(1)
    digest = base64.b64encode(hashlib.sha256(script.encode()).digest()).decode()
    assert script_src == [f"'sha256-{digest}'", "'strict-dynamic'"]
    assert 'script.src = "claims.js"' in script, "what the script loads is fixed, not read from the page"
    page = files["problems/mismatch.html"]
    assert "script-src 'none'" in _policy(page) and "base-uri 'none'" in _policy(page) and "<script" not in page


INJECTED = ("<img src=x onerror=\"window.__pwned=1;document.title='pwned'\">"
            "<script>window.__pwned=2</script><script src=\"evil.js\"></script><base href=\"https://example.invalid/\">")


def test_no_injected_handler_runs_in_chromium(tmp_path):
    """Issue 10 item 19: in Chromium, the handler of the sanitizer bypass does not run, nor does an inline
    handler, an inline script or a script file that got into a page by any other way (the policy blocks them);
    the index's own script runs, and loads claims.js."""
    from harness.report.browser import Browser, find_chromium
    executable = find_chromium()
    if executable is None:
        pytest.skip("chromium is not installed")
    bypass = write_html(tmp_path / "bypass", saved("mathml-bypass.json")).parent
    injected = write_html(tmp_path / "injected", saved("valid.json")).parent
    (injected / "evil.js").write_text("window.__pwned = 3; document.title = 'pwned';\n")
    (injected / "problems" / "evil.js").write_text("window.__pwned = 4;\n")
    for name, mark in (("index.html", '<section class="overview" id="search">'), ("problems/mismatch.html", "<main>")):
        text = (injected / name).read_text(encoding="utf-8")
        assert mark in text
        (injected / name).write_text(text.replace(mark, mark + INJECTED, 1), encoding="utf-8")
    with Browser(executable) as browser:
        for site in (bypass, injected):
            for name in ("problems/mismatch.html", "index.html"):
                page = browser.open((site / name).resolve().as_uri())
                page.evaluate("new Promise(r => setTimeout(r, 300))")  # time for the image to fail and its handler
                assert page.evaluate("window.__pwned") is None and page.evaluate("document.title") != "pwned", (site, name)
            page.evaluate("document.getElementById('f-mismatches').click()")  # the index's own script works
            assert page.evaluate("document.getElementById('f-count').textContent") == "1 of 2 claims"
            assert page.evaluate("document.querySelector('#results a').href").startswith(site.resolve().as_uri())


# -- item 20 -------------------------------------------------------------------------------------------------------

INJECTED_NAME = "bad\n::error title=pwned::injected line\n.yaml"


def test_a_file_name_with_a_newline_injects_no_line_into_a_spec_error(tmp_path):
    """Issue 10 item 20: a spec error quotes its file name, so a newline in the name cannot start a line of
    its own (a workflow command in CI)."""
    assert "\n" not in str(SpecError("unknown kind", file=INJECTED_NAME, claim="a", field="kind"))
    path = tmp_path / INJECTED_NAME
    path.write_text(MISSPELT_KIND)
    for command in ("lint", "run"):
        result = claimcheck(command, path)
        assert result.exit_code == 2 and "unknown kind" in result.output, result.output
        assert not [line for line in result.output.splitlines() if line.lstrip().startswith("::")], result.output
        assert repr(str(path)) in result.output


def test_annotations_keep_a_file_name_on_one_line():
    """Issue 10 item 20: an annotation is one line whatever the file name and the claim id hold (a guard: the
    workflow-command escaping of github.py held already)."""
    claim = {**HOSTILE_RESULT, "file": INJECTED_NAME, "id": "bad\n::error::x/claim"}
    lines = annotations({"claims": [claim]})
    assert len(lines) == 1 and "\n" not in lines[0] and "\r" not in lines[0]
    assert lines[0].startswith("::error file=bad%0A%3A%3Aerror title=pwned%3A%3Ainjected line%0A.yaml,title=")
