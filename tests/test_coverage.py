"""Text coverage (issue 13 item 3): the claims and unchecked entries aligned with a source text, the shares of
lines and displayed equations they cover, the `coverage` command, and the source view in a real browser.

The fixture, tests/coverage/: source.txt (two problems on two pages, as the OCR lays them out: a blank line
between lines) and problems/ (a file for each). Its lines, as the test counts them (not blank, no page marker):
3 the homework's heading (outside any problem); 1.1: 5 header, 7 "Answer:", 9-11 claimed (prose and a
display), 13 prose, 15 claimed (OCR: v = √2gh for v = sqrt(2 g h)), 17 prose, 19 "E = T + V" uncovered,
21-23 unchecked (prose and a display); 1.2: 27 header, 29 "Answer:", 31 "E = T + V" claimed (by 1.2's claim,
not 1.1's copy), 33-35 claimed (OCR: θ + glθ = 0 for theta'' + (g/l) theta = 0), 37 prose, 39 claimed by a
pinned paraphrase (line: 39), 41 prose.
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from harness.audit import coverage as cov
from harness.cli import main
from harness.language.errors import SpecError
from harness.language.spec import build_problem, read_library
from harness.report.source_view import source_page, write_source_page
from tests.test_html_report import chromium_or_skip, wait_until

FIXTURE = Path(__file__).parent / "coverage"
SOURCE = FIXTURE / "source.txt"
PROBLEMS = FIXTURE / "problems"


def outlines(path=PROBLEMS):
    found, errors = read_library([path])
    assert errors == []
    return found


@pytest.fixture(scope="module")
def result():
    return cov.coverage(SOURCE, outlines())


def status_of(result, n):
    return next(line["status"] for line in result["lines"] if line["n"] == n)


def spans(result, claim_id):
    return next(e for e in result["entries"] if e["id"] == claim_id).get("spans")


def test_each_line_has_its_status(result):
    claimed, unchecked = {9, 11, 15, 31, 33, 35, 39}, {21, 23}
    counted = [line["n"] for line in result["lines"] if line["status"] != "marker"]
    assert counted == [3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 27, 29, 31, 33, 35, 37, 39, 41]
    for n in counted:
        expected = "claimed" if n in claimed else "unchecked" if n in unchecked else "uncovered"
        assert status_of(result, n) == expected, n
    assert [line["n"] for line in result["lines"] if line["status"] == "marker"] == [1, 25]


def test_shares_are_exact(result):
    assert result["total"]["lines"] == {"total": 19, "claimed": 7, "unchecked": 2, "uncovered": 10,
                                        "percent": {"claimed": 36.8, "unchecked": 10.5, "uncovered": 52.6}}
    assert result["total"]["displays"] == {"total": 7, "claimed": 5, "unchecked": 1, "uncovered": 1,
                                           "percent": {"claimed": 71.4, "unchecked": 14.3, "uncovered": 14.3}}
    first, second = result["problems"]
    assert (first["problem"], first["stems"], first["first"], first["last"]) == ("1.1", ["1.1-falling-stone"], 5, 26)
    assert {k: first["lines"][k] for k in ("total", "claimed", "unchecked", "uncovered")} == \
        {"total": 10, "claimed": 3, "unchecked": 2, "uncovered": 5}
    assert {k: first["displays"][k] for k in ("total", "claimed", "unchecked", "uncovered")} == \
        {"total": 4, "claimed": 2, "unchecked": 1, "uncovered": 1}
    assert (second["problem"], second["first"]) == ("1.2", 27)
    assert {k: second["lines"][k] for k in ("total", "claimed", "uncovered")} == {"total": 8, "claimed": 4, "uncovered": 4}
    assert second["displays"]["claimed"] == second["displays"]["total"] == 3
    assert result["outside"]["lines"]["total"] == 1 and result["outside"]["lines"]["uncovered"] == 1
    assert [c["chapter"] for c in result["chapters"]] == ["1"]
    assert result["chapters"][0]["lines"]["total"] == 18, "the chapter holds its problems' lines"


def test_uncovered_displayed_results_are_named(result):
    assert [(d["first"], d["problem"], d["text"]) for d in result["uncovered_results"]] == [(19, "1.1", "E = T + V")]


def test_a_claim_is_searched_in_its_problem_first(result):
    """1.2's "E = T + V" is printed in 1.1 too: the claim covers 1.2's line, and 1.1's stays uncovered."""
    assert spans(result, "1.2-small-pendulum/energy-sum") == [[31, 31]]
    assert status_of(result, 19) == "uncovered"


def test_ocr_damaged_text_aligns():
    """The OCR's √, ∂, flattened fractions, lost dots and primes, and a superscript before a subscript."""
    assert cov.normalise("v = sqrt(2 g h)") == cov.normalise("v = √2gh")
    assert cov.normalise("theta'' + (g/l) theta = 0") == cov.normalise("θ + glθ = 0")
    assert cov.normalise("d/dt dL/dr' = m r''") == cov.normalise("d\n\ndt\n\n∂L\n\n∂r= mr")
    assert cov.normalise("r_ij^2 = r_i^2 - 2 r_i . r_j") == cov.normalise("r2ij = r2i − 2ri · rj")
    assert cov.normalise("theta0 = cos^-1(2/3) = 48.2 degrees") == cov.normalise("θ0 = cos−1(23) = 48.2o")
    assert cov.normalise("the ratio between") == "theratiobetween", "no eta inside a word"


def test_a_pinned_claim_is_placed_at_its_line(result, tmp_path):
    assert spans(result, "1.2-small-pendulum/period") == [[39, 39]]
    assert next(e for e in result["entries"] if e["id"].endswith("/period"))["how"] == "pinned"
    unpinned = tmp_path / "problems"
    unpinned.mkdir()
    for path in PROBLEMS.glob("*.yaml"):
        (unpinned / path.name).write_text(path.read_text(encoding="utf-8").replace("    line: 39\n", ""), encoding="utf-8")
    again = cov.coverage(SOURCE, outlines(unpinned))
    assert "1.2-small-pendulum/period" in [u["id"] for u in again["unaligned"]], "the paraphrase aligns by its pin only"
    assert status_of(again, 39) == "uncovered"


def test_unaligned_claims_are_listed_never_dropped(result):
    assert [u["id"] for u in result["unaligned"]] == ["1.1-falling-stone/not-printed"]
    assert len(result["entries"]) == 7


def test_a_corrected_claim_that_does_not_align_takes_the_place_of_the_claim_it_corrects(tmp_path):
    folder = tmp_path / "problems"
    folder.mkdir()
    for path in PROBLEMS.glob("*.yaml"):
        text = path.read_text(encoding="utf-8").replace('    rhs: "m*g*h"\n', '    rhs: "m*g*h"\n    corrects: energy\n', 1)
        (folder / path.name).write_text(text, encoding="utf-8")
    found = cov.coverage(SOURCE, outlines(folder))
    corrected = next(e for e in found["entries"] if e["id"] == "1.1-falling-stone/not-printed")
    assert (corrected["how"], corrected["spans"]) == ("corrects", [[9, 11]])
    assert found["unaligned"] == []


def test_the_display_classifier():
    for line in ("mgh =12mv2", "θ + glθ = 0", "dvdt", "= ma.", "∂r= λ ∗ 1", "T = 2π√lg", "cos θ", "dLdt"):
        assert cov.is_display(line), line
    for line in ("Answer:", "thus", "Energy conservation gives", "so that the speed at the bottom is",
                 " Page 2: Fixture Manual", "", ".", "The Lagrangian is L = T − V and the potential energy is mgr."):
        assert not cov.is_display(line), line
    assert cov.display_runs(["a = b", "", "c", "", "Some prose words here", "x = 1"]) == [(0, 2), (5, 5)]


def test_the_header_of_a_problem_is_found_near_its_page():
    lines = [" Page 1: X", "1. Write T and V first.", " Page 2: X", "1. Show that the energy is constant.",
             "1.1 Mechanics", " Page 3: X", "Homework 1: # 1.1", "1. Show that the energy is constant."]
    pages = cov.page_starts(lines)
    assert pages == {1: 0, 2: 2, 3: 5}
    assert cov.header_line(lines, pages, {"problem": "1.1", "page": 2}) == 3, "the numbered item on its page"
    assert cov.header_line(lines, pages, {"problem": "1.1", "page": 3}) == 7, "a homework's copy, by its page"
    assert cov.header_line(lines, pages, {"problem": "notes 1.1", "page": 2}) == 4
    assert cov.header_line(lines, pages, {"problem": "Homework 1: energy is constant", "page": 3}) == 7
    assert cov.header_line(lines, pages, {"problem": "4.2", "page": 3}) == 5, "no header: the page's start"
    assert cov.page_start({1: 0, 5: 400}, 3) == 200, "a page the OCR lost lies between its neighbours"


def test_the_pin_is_part_of_the_format():
    document = yaml.safe_load((PROBLEMS / "1.2-small-pendulum.yaml").read_text(encoding="utf-8"))
    assert build_problem(document, "x.yaml").claims[-1].raw["line"] == 39
    document["claims"][-1]["line"] = 0
    with pytest.raises(SpecError, match="line"):
        build_problem(document, "x.yaml")


# -- the command ----------------------------------------------------------------------------------------------

def test_the_command_prints_the_shares_and_writes_json(result, tmp_path):
    out = tmp_path / "coverage.json"
    run = CliRunner().invoke(main, ["coverage", "--source", str(SOURCE), str(PROBLEMS), "--json", str(out),
                                    "--html", str(tmp_path / "html")])
    assert run.exit_code == 0, run.output
    saved = json.loads(out.read_text(encoding="utf-8"))
    assert saved["total"] == result["total"] and saved["unaligned"] == result["unaligned"]
    assert "36.8%" in run.output and "71.4%" in run.output
    assert "1 displayed results no claim or unchecked entry covers" in run.output
    assert "line 19 (1.1): E = T + V" in run.output
    assert "1.1-falling-stone/not-printed" in run.output
    assert (tmp_path / "html" / "source.html").is_file()
    by_problem = CliRunner().invoke(main, ["coverage", "--source", str(SOURCE), str(PROBLEMS), "--by", "problem"])
    assert by_problem.exit_code == 0 and "1.2-s" in by_problem.output, by_problem.output  # rich may cut the label


def test_the_command_refuses_bad_input(tmp_path):
    missing = CliRunner().invoke(main, ["coverage", "--source", str(tmp_path / "nope.txt"), str(PROBLEMS)])
    assert missing.exit_code == 2
    empty = tmp_path / "empty"
    empty.mkdir()
    nothing = CliRunner().invoke(main, ["coverage", "--source", str(SOURCE), str(empty)])
    assert nothing.exit_code == 5
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "x.yaml").write_text("claims: []\n", encoding="utf-8")
    invalid = CliRunner().invoke(main, ["coverage", "--source", str(SOURCE), str(bad)])
    assert invalid.exit_code == 2 and "source" in invalid.output


# -- the source view -------------------------------------------------------------------------------------------

def test_the_source_view_links_each_claimed_passage_to_its_card(result):
    page = source_page(result)
    assert 'href="problems/1.1-falling-stone.html#1.1-falling-stone/energy"' in page
    assert 'id="L19"' in page and "open-result" in page
    assert "http://" not in page.replace('xmlns="http://www.w3.org', "") and "https://" not in page
    other = source_page(result, pages={"1.1-falling-stone": "elsewhere/a.html"})
    assert 'href="elsewhere/a.html#1.1-falling-stone/energy"' in other
    assert 'href="problems/1.2-small-pendulum.html' not in other, "a stem without a page is not linked"


def _report(found):
    """A saved run of the fixture's claims, as the HTML report reads it (their verdicts do not matter here)."""
    claims = []
    for outline in found:
        for raw in outline.document["claims"]:
            claims.append({"id": f"{outline.stem}/{raw['id']}", "kind": raw["kind"], "text": raw["text"], "verdict": "proved",
                           "ok": True, "expect": True, "source": outline.source, "title": outline.title,
                           "file": str(outline.path)})
    return {"version": 1, "claims": claims, "summary": {},
            "run": {"seed": 0, "samples": 100, "timeout": 60, "backends": ["sympy"], "notice": None, "seconds": 1.0,
                    "versions": {}, "unchecked_statements": 1}}


def test_the_source_view_in_a_browser(result, tmp_path):
    from harness.report.browser import Browser
    from harness.report.html import write_html
    executable = chromium_or_skip()
    write_html(tmp_path, _report(outlines()))
    path = write_source_page(tmp_path, result).resolve()
    with Browser(executable, width=1200, height=900) as browser:
        page = browser.open(path.as_uri())
        background = "n => getComputedStyle(document.getElementById('L' + n)).backgroundColor"
        assert page.evaluate(f"({background})(11)") == "rgb(218, 251, 225)", "a claimed display is green"
        assert page.evaluate(f"({background})(21)") == "rgb(255, 248, 197)", "an unchecked line is yellow"
        assert page.evaluate(f"({background})(19)") == "rgb(255, 235, 233)", "an uncovered display is red"
        assert page.evaluate(f"({background})(13)") == "rgb(255, 255, 255)"
        visible = "[...document.querySelectorAll('#source .ln')].filter(e => e.offsetParent !== null).map(e => +e.id.slice(1))"
        assert len(page.evaluate(visible)) == 21
        page.evaluate("(() => { const b = document.getElementById('only-open'); b.checked = true;"
                      " b.dispatchEvent(new Event('change')); })()")
        assert page.evaluate(visible) == [19], "the filter leaves the uncovered displayed result only"
        assert page.evaluate("document.getElementById('open-count').textContent").startswith("1 line")
        page.evaluate("(() => { const b = document.getElementById('only-open'); b.checked = false;"
                      " b.dispatchEvent(new Event('change')); })()")
        assert 19 in page.evaluate(visible) and 11 in page.evaluate(visible)
        since = len(browser.events)
        page.evaluate("document.querySelector('#L9 .chips a').click()")
        browser.wait_for("Page.loadEventFired", session=page.session, since=since)
        wait_until(page, "document.querySelector(':target')")
        assert page.evaluate("document.querySelector(':target').id") == "1.1-falling-stone/energy"
        assert page.evaluate("location.pathname").endswith("/problems/1.1-falling-stone.html")
        assert all(url.startswith(tmp_path.resolve().as_uri()) for url in page.requests()), page.requests()
        assert page.console_errors() == []


def test_run_writes_the_source_view_into_its_html_report(tmp_path):
    """`claimcheck run --source TEXT --html DIR`: source.html beside the pages it links to, linked from the index;
    a source text named on the command line must exist; one named by [tool.claimcheck] but absent is skipped."""
    quick = ["--backend", "sympy", "--samples", "5", "--no-cache"]
    result = CliRunner().invoke(main, ["run", str(PROBLEMS), "--source", str(SOURCE), "--html", str(tmp_path / "h"), *quick])
    assert result.exit_code in (0, 1), result.output
    page = (tmp_path / "h" / "source.html").read_text()
    assert 'href="problems/1.1-falling-stone.html#1.1-falling-stone/energy"' in page
    assert (tmp_path / "h" / "problems" / "1.1-falling-stone.html").exists()
    index = (tmp_path / "h" / "index.html").read_text()
    assert 'id="coverage-totals"' in index and 'href="source.html"' in index
    missing = CliRunner().invoke(main, ["run", str(PROBLEMS), "--source", str(tmp_path / "none.txt"), "--html",
                                        str(tmp_path / "m"), *quick])
    assert missing.exit_code == 2 and "no such file" in missing.output
    (tmp_path / "pyproject.toml").write_text('[tool.claimcheck]\nsource = "none.txt"\n')
    configured = subprocess.run([sys.executable, "-m", "harness.cli", "run", str(PROBLEMS), "--html", "c", *quick],
                                cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert configured.returncode in (0, 1) and "no source view" in configured.stderr
    assert not (tmp_path / "c" / "source.html").exists() and (tmp_path / "c" / "index.html").exists()
