"""The HTML report: the math of the claims, the page's content, the `report` command, and the page in a real browser."""

import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest
import sympy as sp
import yaml

from harness.language.spec import build_problem
from harness.report import annotations, render_html, write_html
from harness.report import json_report as reports
from harness.report.html import safe_mathml
from harness.report.mathml import claim_math
from harness.settings import Settings

ROOT = Path(__file__).parent.parent

SPEC = """
source: {document: synthetic, chapter: 3, problem: "3.7", page: 77}
title: Every verdict
symbols:
  a: real
  b: real
  m: positive
  k: positive
  f: {function: [a]}
coordinates: [x]
canonical: {q: [x], p: [b]}
claims:
  - id: binomial
    kind: identity
    text: (a+b)^2 = a^2 + 2ab + b^2
    lhs: "(a + b)**2"
    rhs: "a**2 + 2*a*b + b**2"
  - id: chain
    kind: derivation
    text: cos(2a) = cos^2 a - sin^2 a = 1 - sin^2 a (the second step is wrong)
    steps: ["cos(2*a)", "cos(a)**2 - sin(a)**2", "1 - sin(a)**2", "cos(a)**2"]
  - id: numeric-one
    kind: identity
    text: a numeric identity
    lhs: "f(a) + sin(a)**2"
    rhs: "f(a) + 1 - cos(a)**2"
  - id: cas-conflict
    kind: identity
    text: sqrt(a^2) = a
    lhs: "sqrt(a**2)"
    rhs: "a"
  - id: too-slow
    kind: identity
    text: a hard integral
    lhs: "integrate(exp(-a**2), (a, 0, oo))"
    rhs: "sqrt(pi)/2"
  - id: broken
    kind: value
    text: a value that fails to evaluate
    expr: "m*k"
    value: 3
    given: {m: 1, k: 3}
  - id: eom-printed
    kind: equations-of-motion
    text: "m x'' + k x = 1"
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: ["m*x_ddot + k*x = 1"]
    expect: false
    erratum: "the right-hand side is 0, not 1"
  - id: eom-corrected
    kind: equations-of-motion
    text: "(corrected) m x'' + k x = 0"
    corrects: eom-printed
    lagrangian: "m*x_dot**2/2 - k*x**2/2"
    equations: ["m*x_ddot + k*x = 0"]
  - id: rotation
    kind: identity
    text: a rotation matrix is orthogonal
    lhs: "transpose(Matrix([[cos(a), -sin(a)], [sin(a), cos(a)]])) * Matrix([[cos(a), -sin(a)], [sin(a), cos(a)]])"
    rhs: "eye(2)"
    where: ["a > 0"]
"""

OUTCOMES = {  # claim id -> what the run reported (verdict, ok, failing_step, counterexample, steps)
    "binomial": ("proved", [("lhs = rhs", "proved", "zero", "expand", 60)], None, None),
    "chain": ("refuted", [("step 1 = step 2", "proved", "zero", "expand_trig", 60),
                          ("step 2 = step 3", "refuted", "unknown", None, 0),
                          ("step 3 = step 4", "proved", "zero", "trigsimp", 60)], 1,
              {"point": {"a": "0.5"}, "lhs": "0.5403023058681398", "rhs": "0.7701511529340699"}),
    "numeric-one": ("numeric", [("lhs = rhs", "numeric", "unknown", None, 60)], None, None),
    "cas-conflict": ("conflict", [("lhs = rhs", "conflict", "zero", "simplify", 3)], 0,
                     {"point": {"a": "-1"}, "lhs": "1", "rhs": "-1"}),
    "too-slow": ("inconclusive", None, None, None),
    "broken": ("error", None, None, None),
    "eom-printed": ("refuted", [("x", "refuted", "nonzero", "expand", 0)], 0,
                    {"point": {"m": "1", "k": "2", "x": "0", "x_dot": "0", "x_ddot": "0"}, "lhs": "-1", "rhs": "0",
                     "functions": ["f(a) = 1 + a"]}),
    "eom-corrected": ("proved", [("x", "proved", "zero", "as written", 60)], None, None),
    "rotation": ("proved", [("lhs = rhs", "proved", "zero", "trigsimp", 60)], None, None),
}
DETAILS = {"too-slow": "timed out after 3 s", "broken": "ZeroDivisionError: division by zero (at numeric.py:10)"}


def synthetic_report(tmp_path, maxima=True):
    """A JSON report with every verdict, built from real parsed claims (so that the math is real)."""
    path = tmp_path / "problems" / "synthetic" / "3.7-every-verdict.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(SPEC, encoding="utf-8")
    problem = build_problem(yaml.safe_load(SPEC), path)
    results = []
    for claim in problem.claims:
        verdict, steps, failing, example = OUTCOMES[claim.id]
        from harness.language.verdicts import Verdict, is_ok
        parts = None
        if steps:
            parts = [{"label": label, "verdict": v, "detail": f"{label}: {v}",
                      "counterexample": example if i == failing else None,
                      "symbolic": [{"backend": "sympy", "result": result, "strategy": strategy, "seconds": 0.05}],
                      "valid_samples": samples} for i, (label, v, result, strategy, samples) in enumerate(steps)]
        results.append({
            "id": claim.global_id, "file": str(path.relative_to(tmp_path)), "kind": claim.kind, "expect": claim.expect,
            "verdict": verdict, "ok": is_ok(claim.expect, Verdict(verdict)), "source": problem.source,
            "title": problem.title, "text": claim.text, "note": claim.note, "erratum": claim.erratum,
            "corrects": f"{problem.stem}/{claim.corrects}" if claim.corrects else None,
            "steps": parts, "failing_step": failing, "counterexample": example,
            "detail": DETAILS.get(claim.id, f"{verdict} detail"), "seconds": 0.25, "math": claim_math(claim)})
    report = reports.json_report(results, settings=Settings(samples=60, seed=7, timeout=3.0), seconds=12.5, unchecked=2)
    if maxima:
        report["run"]["versions"]["maxima"] = "5.47.0"
    return report


class Page(HTMLParser):
    """The parts of the page the tests look at: elements by id, their classes and text."""

    def __init__(self, text):
        super().__init__(convert_charrefs=True)
        self.ids, self.stack, self.elements = {}, [], []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        element = {"tag": tag, "attrs": dict(attrs), "text": []}
        for open_element in self.stack:
            open_element["inner"].append(element)
        element["inner"] = []
        self.elements.append(element)
        if "id" in element["attrs"]:
            self.ids[element["attrs"]["id"]] = element
        if tag not in ("meta", "input", "br", "rect", "link", "img", "mprescripts", "none", "mspace"):
            self.stack.append(element)

    def handle_endtag(self, tag):
        for i in range(len(self.stack) - 1, -1, -1):
            if self.stack[i]["tag"] == tag:
                del self.stack[i:]
                break

    def handle_data(self, data):
        for element in self.stack:
            element["text"].append(data)

    @staticmethod
    def text(element):
        return re.sub(r"\s+", " ", " ".join(element["text"])).strip()

    @staticmethod
    def classes(element):
        return element["attrs"].get("class", "").split()


@pytest.fixture
def report(tmp_path):
    return synthetic_report(tmp_path)


def test_math_of_every_field_shape(tmp_path):
    problem = build_problem(yaml.safe_load(SPEC), tmp_path / "x.yaml")
    claims = {c.id: c for c in problem.claims}
    binomial = claim_math(claims["binomial"])
    assert [e["label"] for e in binomial] == ["lhs = rhs"]
    chain = claim_math(claims["chain"])
    assert [(e["field"], e["index"]) for e in chain] == [("steps", i) for i in range(4)]
    eom = claim_math(claims["eom-corrected"])
    assert [e["field"] for e in eom] == ["lagrangian", "equations"]
    assert "<mover><mi>x</mi><mo>&#729;</mo></mover>" in eom[0]["mathml"], "a coordinate's derivative is printed with a dot"
    assert "<mi>t</mi>" not in eom[0]["mathml"], "a coordinate is printed bare, x rather than x(t)"
    rotation = claim_math(claims["rotation"])
    assert "<mtable>" in rotation[0]["mathml"] and rotation[-1]["field"] == "where"
    for claim in problem.claims:
        for entry in claim_math(claim):
            assert "error" not in entry, (claim.id, entry)
            root = ET.fromstring(entry["mathml"])  # well-formed XML, numeric character references only
            assert root.tag == "{http://www.w3.org/1998/Math/MathML}math"
            assert safe_mathml(entry["mathml"]) is not None
            assert entry["mathml"].isascii()


def test_tensor_and_mapping_math():
    doc = yaml.safe_load("""
source: {document: t, chapter: 4, problem: "4.14", page: 1}
symbols: {q: real, p: real, alpha: real, Q: real, P: real}
canonical: {q: [q], p: [p]}
new_canonical: {q: [Q], p: [P]}
claims:
  - id: eps
    kind: tensor-identity
    text: eps eps
    indices: [i, j, k, m]
    lhs: "eps(i, j, k)*eps(i, j, m)"
    rhs: "2*delta(k, m)"
  - id: rot
    kind: symplectic
    text: rotation
    transform: {Q: "q*cos(alpha) - p*sin(alpha)", P: "q*sin(alpha) + p*cos(alpha)"}
""")
    problem = build_problem(doc, Path("t.yaml"))
    eps, rot = (claim_math(c) for c in problem.claims)
    assert "&#949;" in eps[0]["mathml"] and "&#948;" in eps[0]["mathml"], "ε and δ, not levicivita()"
    assert [(e["label"], e["key"]) for e in rot] == [("transform Q", "Q"), ("transform P", "P")]
    assert rot[0]["mathml"].count("<mo>=</mo>") == 1


def test_a_huge_expression_falls_back_to_text(monkeypatch, tmp_path):
    import harness.report.mathml as math_render
    monkeypatch.setattr(math_render, "MAX_MATHML", 100)
    problem = build_problem(yaml.safe_load(SPEC), tmp_path / "x.yaml")
    entry = claim_math(problem.claims[1])[0]
    assert "mathml" not in entry and "too large" in entry["error"] and "cos" in entry["text"]


def test_page_has_every_verdict_and_the_run(report):
    html = render_html(report)
    page = Page(html)
    summary = report["summary"]
    assert {summary[v] for v in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error")} - {0} == {1, 2, 3}
    for verdict in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error"):
        tile = page.ids[f"tile-{verdict}"]
        assert Page.text(tile) == f"{summary[verdict]} {verdict}"
    assert Page.text(page.ids["tile-mismatches"]).startswith(f"{summary['mismatches']} ")
    assert summary["mismatches"] == 4 and summary["errata_confirmed"] == 1
    header = Page.text(page.elements[[e["tag"] for e in page.elements].index("header")])
    for expected in ("12.50 s", "seed 7", "samples 60", "errata confirmed", "harness 0.1.0", "Maxima 5.47.0",
                     "SymPy", "hypothesis", "Python"):
        assert expected in header, expected
    assert "Maxima" not in Page.text(Page(render_html({**report, "run": {**report["run"], "versions": {
        k: v for k, v in report["run"]["versions"].items() if k != "maxima"}}})).elements[0])


def test_page_chart_table_and_cards(report):
    page = Page(render_html(report))
    bars = [e for e in page.elements if e["tag"] == "rect" and "bar" in Page.classes(e)]
    assert sorted(b["attrs"]["data-verdict"] for b in bars) == ["conflict", "error", "inconclusive", "numeric",
                                                                "proved", "refuted"]
    assert "synthetic ch. 3" in Page.text(page.ids["chart"])
    rows = [e for e in page.ids["problems"]["inner"] if e["tag"] == "tr"]
    assert len(rows) == 2  # the head and the one problem
    link = [e for e in rows[1]["inner"] if e["tag"] == "a"][0]
    assert link["attrs"]["href"] == "#file-3.7-every-verdict" and "file-3.7-every-verdict" in page.ids
    cells = [Page.text(e) for e in rows[1]["inner"] if e["tag"] == "td"]
    assert cells == ["3", "3.7", "77", "Every verdict", "3", "1", "2", "1", "1", "1", "4"]
    for claim in report["claims"]:
        card = page.ids[claim["id"]]  # the stable anchor is the claim's global id
        assert card["tag"] == "article" and card["attrs"]["data-verdict"] == claim["verdict"]
        assert card["attrs"]["data-ok"] == ("ok" if claim["ok"] else "mismatch")
        text = Page.text(card)
        assert claim["text"] in text and claim["verdict"] in text
        assert ("ok: expected" if claim["ok"] else "mismatch: expected") in text
        maths = [e for e in card["inner"] if e["tag"] == "math"]
        assert len(maths) == len(claim["math"]) > 0


def test_card_details(report):
    page = Page(render_html(report))
    chain = page.ids["3.7-every-verdict/chain"]
    text = Page.text(chain)
    assert "SymPy (expand_trig)" in text and "SymPy: no proof" in text and "claim took 0.25 s" in text
    failing_rows = [e for e in chain["inner"] if e["tag"] == "tr" and "failing" in Page.classes(e)]
    assert len(failing_rows) == 1 and "step 2 = step 3" in Page.text(failing_rows[0])
    failing_math = [e for e in chain["inner"] if "eq" in Page.classes(e) and "failing" in Page.classes(e)]
    assert len(failing_math) == 2, "the two steps that do not agree are highlighted"
    chained = [e for e in chain["inner"] if "chain" in Page.classes(e)]
    assert len(chained) == 3, "steps after the first are written '= ...'"
    table = [e for e in chain["inner"] if e["tag"] == "table" and "ce" in Page.classes(e)][0]
    cells = [Page.text(e) for e in table["inner"] if e["tag"] == "td"]
    assert cells == ["a", "0.5", "lhs", "0.5403023058681398", "rhs", "0.7701511529340699"]
    printed = Page.text(page.ids["3.7-every-verdict/eom-printed"])
    assert "Erratum. the right-hand side is 0, not 1" in printed and "erratum confirmed" in printed
    assert "f(a) = 1 + a" in printed and "x_ddot" in printed
    link = [e for e in page.ids["3.7-every-verdict/eom-printed"]["inner"] if "corrected-by" in Page.classes(e)][0]
    assert link["attrs"]["href"] == "#3.7-every-verdict/eom-corrected"
    back = [e for e in page.ids["3.7-every-verdict/eom-corrected"]["inner"] if "corrects" in Page.classes(e)][0]
    assert back["attrs"]["href"] == "#3.7-every-verdict/eom-printed"
    assert "timed out after 3 s" in Page.text(page.ids["3.7-every-verdict/too-slow"])
    assert "ZeroDivisionError" in Page.text(page.ids["3.7-every-verdict/broken"])
    assert "(no free symbols)" not in printed


def test_page_is_self_contained_and_escapes_the_spec(report):
    report["claims"][0]["text"] = "<script>alert(1)</script> & <b>"
    report["claims"][1]["math"][0]["mathml"] = '<math><mi onclick="alert(1)">x</mi></math>'
    report["claims"][2]["math"][0]["mathml"] = "<math><script>alert(2)</script></math>"
    html = render_html(report)
    assert "<script>alert" not in html and "&lt;script&gt;alert(1)" in html
    assert 'onclick="alert' not in html and "MathML refused by the sanitizer" in html
    assert html.count("<script>") == 1 and "<script src" not in html and "<link" not in html
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", html))
    assert urls <= {"http://www.w3.org/1998/Math/MathML", "http://www.w3.org/2000/svg"}, urls


def test_report_command_renders_a_saved_json_and_annotates(report, tmp_path):
    saved = tmp_path / "results.json"
    reports.write_json(saved, report)
    result = subprocess.run([sys.executable, "-m", "harness.cli", "report", str(saved), "--html", str(tmp_path / "html"),
                             "--github"], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert result.returncode == 0, result.stderr
    html = (tmp_path / "html" / "index.html").read_text(encoding="utf-8")
    assert html == render_html(json.loads(saved.read_text())), "the page is the JSON's, without re-parsing specs"
    lines = result.stdout.splitlines()
    assert len(lines) == report["summary"]["mismatches"]
    chain = [line for line in lines if "chain" in line][0]
    assert chain.startswith("::error file=problems/synthetic/3.7-every-verdict.yaml,line=")
    line = int(re.search(r"line=(\d+)", chain).group(1))
    assert (tmp_path / "problems/synthetic/3.7-every-verdict.yaml").read_text().splitlines()[line - 1].strip() == "- id: chain"
    assert "counterexample: a = 0.5" in chain and "%0A" in chain and "\n" not in chain
    assert annotations({"claims": [c for c in report["claims"] if c["ok"]]}) == []
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]")
    refused = subprocess.run([sys.executable, "-m", "harness.cli", "report", str(bad)], capture_output=True, text=True)
    assert refused.returncode == 2 and "not a claimcheck JSON report" in refused.stderr


def test_a_real_run_writes_the_html_report(tmp_path):
    result = subprocess.run([sys.executable, "-m", "harness.cli", "run", "tests/runs/mismatch.yaml", "--samples", "30",
                             "--json", str(tmp_path / "r.json"), "--html", str(tmp_path / "html")],
                            capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert result.returncode == 1, result.stdout + result.stderr
    saved = json.loads((tmp_path / "r.json").read_text())
    for claim in saved["claims"]:
        assert [e["label"] for e in claim["math"]] == ["lhs = rhs"] and claim["math"][0]["mathml"].startswith("<math")
    html = (tmp_path / "html" / "index.html").read_text(encoding="utf-8")
    assert html == render_html(saved)
    page = Page(html)
    wrong = Page.text(page.ids["mismatch/binomial-wrong"])
    assert "refuted" in wrong and "mismatch: expected holds" in wrong and "lhs" in wrong
    right = Page.text(page.ids["mismatch/binomial-right"])
    assert "proved" in right and "ok: expected holds" in right and "SymPy (expand)" in right


# -- in a real browser -------------------------------------------------------------------------------------------

def chromium_or_skip():
    from harness.report.browser import find_chromium
    found = find_chromium()
    if found is None and os.geteuid() == 0 and shutil.which("apt-get"):
        env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
        for command in (["apt-get", "install", "-y", "-q", "chromium"], ["apt-get", "update", "-q"],
                        ["apt-get", "install", "-y", "-q", "chromium"]):
            try:
                subprocess.run(command, capture_output=True, timeout=600, env=env)
            except (OSError, subprocess.TimeoutExpired):
                break
            found = find_chromium()
            if found:
                break
    if found is None:
        pytest.skip("chromium is not installed and could not be installed (apt-get install chromium)")
    return found


VISIBLE = "[...document.querySelectorAll('article.card')].filter(c => !c.hidden).map(c => c.id)"


def test_the_page_in_a_headless_browser(report, tmp_path):
    from harness.report.browser import Browser
    executable = chromium_or_skip()
    page_path = write_html(tmp_path / "html", report)
    ids = {c["verdict"]: [] for c in report["claims"]}
    for c in report["claims"]:
        ids[c["verdict"]].append(c["id"])
    with Browser(executable, width=1280, height=1000) as browser:
        page = browser.open(page_path.resolve().as_uri())
        sizes = page.evaluate("[...document.querySelectorAll('math')].map(m => { const r = m.getBoundingClientRect();"
                              " return [r.width, r.height]; })")
        assert len(sizes) == sum(len(c["math"]) for c in report["claims"])
        assert all(w > 0 and h > 0 for w, h in sizes), "every formula is laid out"
        fraction = page.evaluate("(() => { const f = document.querySelector('mfrac'); const r = f.getBoundingClientRect();"
                                 " return [r.width, r.height]; })()")
        assert fraction[0] > 0 and fraction[1] > 0
        assert page.evaluate("document.querySelector('math').namespaceURI") == "http://www.w3.org/1998/Math/MathML"
        all_ids = [c["id"] for c in report["claims"]]
        assert page.evaluate(VISIBLE) == all_ids
        page.screenshot(tmp_path / "report.png")

        page.evaluate("document.getElementById('f-mismatches').click()")
        assert page.evaluate(VISIBLE) == [c["id"] for c in report["claims"] if not c["ok"]]
        assert page.evaluate("document.getElementById('f-count').textContent") == f"4 of {len(all_ids)} claims"
        page.evaluate("document.getElementById('f-mismatches').click()")
        page.evaluate("document.getElementById('f-errata').click()")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/eom-printed"]
        page.evaluate("document.getElementById('f-errata').click()")
        for verdict in ("refuted", "conflict", "error"):
            page.evaluate(f"(() => {{ const s = document.getElementById('f-verdict'); s.value = '{verdict}';"
                          " s.dispatchEvent(new Event('change')); })()")
            assert page.evaluate(VISIBLE) == ids[verdict]
        page.evaluate("(() => { const s = document.getElementById('f-verdict'); s.value = '';"
                      " s.dispatchEvent(new Event('change')); })()")
        page.evaluate("(() => { const s = document.getElementById('f-kind'); s.value = 'equations-of-motion';"
                      " s.dispatchEvent(new Event('change')); })()")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/eom-printed", "3.7-every-verdict/eom-corrected"]
        page.evaluate("(() => { const s = document.getElementById('f-kind'); s.value = '';"
                      " s.dispatchEvent(new Event('change')); })()")
        page.evaluate("(() => { const s = document.getElementById('f-search'); s.value = 'SQRT(a^2';"
                      " s.dispatchEvent(new Event('input')); })()")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/cas-conflict"]
        page.evaluate("(() => { const s = document.getElementById('f-search'); s.value = 'no such claim';"
                      " s.dispatchEvent(new Event('input')); })()")
        assert page.evaluate(VISIBLE) == [] and page.evaluate("document.getElementById('f-empty').hidden") is False
        assert page.evaluate("document.querySelector('section.problem').hidden") is True
        page.evaluate("document.getElementById('tile-refuted').click()")
        assert page.evaluate(VISIBLE) == ids["refuted"] and page.evaluate("document.getElementById('f-search').value") == ""
        page.evaluate("location.hash = '#3.7-every-verdict/binomial'")  # a link to a hidden claim shows it again
        page.evaluate("new Promise(r => setTimeout(r, 100))")
        assert "3.7-every-verdict/binomial" in page.evaluate(VISIBLE)
        page.evaluate("document.getElementById('f-mismatches').click()")
        page.screenshot(tmp_path / "report-mismatches.png")
        assert page.console_errors() == []
        assert page.requests() == [page_path.resolve().as_uri()], "the page loads nothing else"
    assert (tmp_path / "report.png").stat().st_size > 10_000


def test_page_shows_proof_rates_the_backend_notice_and_conflicts(report):
    alone = {"binomial": {"sympy": True, "maxima": False}, "rotation": {"sympy": True, "maxima": True},
             "eom-corrected": {"sympy": False, "maxima": True}}
    for claim in report["claims"]:
        claim["proved_alone"] = alone.get(claim["id"].split("/")[1])
    report["summary"] = reports.summary(report["claims"])
    assert report["summary"]["proof_rates"] == {"claims": 3, "alone": {"sympy": 2, "maxima": 2}, "together": 3}
    page = Page(render_html(report))
    rates = Page.text(page.ids["proof-rates"])
    for row in ("SymPy alone 2 / 3 66.7%", "Maxima alone 2 / 3 66.7%", "together 3 / 3 100.0%"):
        assert row in rates, rates
    assert "1 claim in conflict" in Page.text(page.ids["conflicts"])
    assert "backend-notice" not in page.ids
    notice = "Maxima is not installed: the claims were checked with SymPy alone"
    alone_run = Page(render_html({**report, "run": {**report["run"], "notice": notice}}))
    assert Page.text(alone_run.ids["backend-notice"]) == notice


def test_problems_are_in_natural_order(report):
    first = dict(report["claims"][0])
    claims = []
    for stem in ("1.10-later", "1.9-earlier", "notes-1.2-notes"):
        claims.append({**first, "id": f"{stem}/c", "file": f"problems/x/{stem}.yaml"})
    page = render_html({**report, "claims": claims, "summary": reports.summary(claims)})
    assert page.index("file-1.9-earlier") < page.index("file-1.10-later") < page.index("file-notes-1.2-notes")


def test_an_iterated_integral_ends_with_the_innermost_differential_first():
    from harness.report.mathml import PhysicsMathMLPrinter

    x, y, a = sp.symbols("x y a")
    mathml = PhysicsMathMLPrinter().doprint(sp.Integral(sp.Integral(x * y, (y, 0, a - x)), (x, 0, a)))
    assert mathml.endswith("<mo>&dd;</mo><mi>y</mi><mo>&dd;</mo><mi>x</mi></mrow>")
