"""The HTML report: the math of the claims as written, the index and the problem pages, the `report` command,
and the pages in a real browser (search, filters and permalinks across pages)."""

import json
import os
import re
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest
import yaml

from harness.language.spec import build_problem
from harness.language.verdicts import Verdict, is_ok
from harness.report import annotations, render_html, write_html
from harness.report import json_report as reports
from harness.report.html import report_files, safe_mathml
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
    consequence: result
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

PENDULUM = """
source: {document: synthetic, chapter: 3, problem: "3.8", page: 80}
title: A pendulum, as written
symbols:
  m: positive
  g: positive
  l: positive
  a: real
  p: real
  q: real
coordinates: [theta]
claims:
  - id: euler-lagrange
    kind: identity
    text: the Euler-Lagrange expression of the pendulum is m l^2 theta'' + m g l sin theta
    given: {L: "m*l**2*theta_dot**2/2 + m*g*l*cos(theta)"}
    lhs: "EL(L, theta)"
    rhs: "m*l**2*theta_ddot + m*g*l*sin(theta)"
  - id: derivative-of-a-sum
    kind: identity
    text: d/dq (-p sin a + q cos a) = cos a
    lhs: "diff(-p*sin(a) + q*cos(a), q)"
    rhs: "cos(a)"
  - id: long-sum
    kind: identity
    text: a formula wider than its card
    lhs: "LONG_SUM"
    rhs: "820*a"
""".replace("LONG_SUM", " + ".join(f"{k}*a" for k in range(1, 41)))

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
    "euler-lagrange": ("proved", [("lhs = rhs", "proved", "zero", "simplify", 60)], None, None),
    "derivative-of-a-sum": ("proved", [("lhs = rhs", "proved", "zero", "expand", 60)], None, None),
    "long-sum": ("proved", [("lhs = rhs", "proved", "zero", "expand", 60)], None, None),
}

DETAILS = {"too-slow": "timed out after 3 s", "broken": "ZeroDivisionError: division by zero (at numeric.py:10)"}
DIMENSIONS = {"binomial": {"consistent": True, "detail": "every term has 1"},
              "eom-printed": {"consistent": False, "detail": "m*x_ddot has M L/T^2, 1 has 1"}}  # the others: none
FILES = {"3.7-every-verdict.yaml": SPEC, "3.8-pendulum-as-written.yaml": PENDULUM}


def _record(problem, claim, path):
    verdict, steps, failing, example = OUTCOMES[claim.id]
    parts = None
    if steps:
        parts = [{"label": label, "verdict": v, "detail": f"{label}: {v}",
                  "counterexample": example if i == failing else None,
                  "symbolic": [{"backend": "sympy", "result": result, "strategy": strategy, "seconds": 0.05}],
                  "valid_samples": samples} for i, (label, v, result, strategy, samples) in enumerate(steps)]
    record = {
        "id": claim.global_id, "file": str(path), "kind": claim.kind, "expect": claim.expect,
        "verdict": verdict, "ok": is_ok(claim.expect, Verdict(verdict)), "source": problem.source,
        "title": problem.title, "text": claim.text, "note": claim.note, "erratum": claim.erratum,
        "consequence": claim.consequence, "corrects": f"{problem.stem}/{claim.corrects}" if claim.corrects else None,
        "steps": parts, "failing_step": failing, "counterexample": example,
        "detail": DETAILS.get(claim.id, f"{verdict} detail"), "seconds": 0.25, "math": claim_math(claim)}
    if claim.id in DIMENSIONS:
        record["dimensions"] = DIMENSIONS[claim.id]
    return record


def synthetic_report(tmp_path, maxima=True):
    """A JSON report of two problem files with every verdict, built from real parsed claims (so that the math is
    real)."""
    results = []
    for name, text in FILES.items():
        path = tmp_path / "problems" / "synthetic" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        problem = build_problem(yaml.safe_load(text), path)
        results += [_record(problem, claim, path.relative_to(tmp_path)) for claim in problem.claims]
    report = reports.json_report(results, settings=Settings(samples=60, seed=7, timeout=3.0), seconds=12.5, unchecked=2)
    if maxima:
        report["run"]["versions"]["maxima"] = "5.47.0"
    return report


def files_of(report):
    return dict(report_files(report))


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


def math_text(markup):
    """The characters of a formula in reading order (a browser's textContent of it)."""
    return "".join(ET.fromstring(markup).itertext())


def claims_of(text, path="x.yaml"):
    return {c.id: c for c in build_problem(yaml.safe_load(text), Path(path)).claims}


# -- the math of a claim, as written --------------------------------------------------------------------------

def test_math_of_every_field_shape():
    claims = claims_of(SPEC)
    binomial = claim_math(claims["binomial"])
    assert [e["label"] for e in binomial] == ["lhs = rhs"]
    assert math_text(binomial[0]["mathml"]) == "(a+b)2=a2+2ab+b2"
    chain = claim_math(claims["chain"])
    assert [(e["field"], e["index"]) for e in chain] == [("steps", i) for i in range(4)]
    assert math_text(chain[1]["mathml"]) == "cos(a)2\u2212sin(a)2"
    eom = claim_math(claims["eom-corrected"])
    assert [e["field"] for e in eom] == ["lagrangian", "equations"]
    assert "<mover><mi>x</mi><mo>&#729;</mo></mover>" in eom[0]["mathml"], "a coordinate's derivative is printed with a dot"
    assert "<mi>t</mi>" not in eom[0]["mathml"], "a coordinate is printed bare, x rather than x(t)"
    assert math_text(eom[1]["mathml"]) == "m\u1e8b\u0308+kx=0".replace("\u1e8b\u0308", "x\u00a8")
    rotation = claim_math(claims["rotation"])
    assert "<mtable>" in rotation[0]["mathml"] and rotation[-1]["field"] == "where"
    assert math_text(rotation[-1]["mathml"]) == "a>0"
    broken = claim_math(claims["broken"])
    assert [(e["field"], e.get("key"), math_text(e["mathml"])) for e in broken] == [
        ("expr", None, "mk"), ("value", None, "3"), ("given", "m", "m=1"), ("given", "k", "k=3")]
    for claim in claims.values():
        for entry in claim_math(claim):
            assert "error" not in entry, (claim.id, entry)
            root = ET.fromstring(entry["mathml"])  # well-formed XML, numeric character references only
            assert root.tag == "{http://www.w3.org/1998/Math/MathML}math"
            assert safe_mathml(entry["mathml"]) is not None
            assert entry["mathml"].isascii()


def test_math_as_written_with_the_given_definitions():
    """Issue 12 item 4: EL(L, theta) is shown as written, L as a given definition; a derivative of a sum has
    its parentheses."""
    claims = claims_of(PENDULUM)
    euler = claim_math(claims["euler-lagrange"])
    assert [(e["field"], e.get("key")) for e in euler] == [("lhs = rhs", None), ("given", "L")]
    assert "<mi>EL</mi>" in euler[0]["mathml"]
    assert math_text(euler[0]["mathml"]) == "EL(L,\u03b8)=ml2\u03b8\u00a8+mglsin(\u03b8)", "not the chain rule"
    assert math_text(euler[1]["mathml"]) == "L=ml2\u03b8\u02d922+mglcos(\u03b8)"
    derivative = claim_math(claims["derivative-of-a-sum"])[0]
    assert math_text(derivative["mathml"]) == "\u2202\u2202q(\u2212psin(a)+qcos(a))=cos(a)"


NOTATION = """
source: {document: t, chapter: 1, problem: "1", page: 1}
symbols: {x: real, y: real, a: positive, omega: real, f: {function: [x]}}
coordinates: [x]
canonical: {q: [x], p: [y]}
claims:
"""
WRITTEN = {  # spec text -> the formula's characters as printed
    "integrate(x*y, (y, 0, a - x), (x, 0, a))": "\u222b0a\u222b0a\u2212xxydydx",  # the innermost dy first
    "Sum(1/n**2, (n, 1, oo))": "\u2211n=1\u221e1n2",
    "limit(sin(y)/y, y, 0, '+')": "limy\u21920+sin(y)y",
    "subs(diff(y**3, y), y, 2)": "(\u2202\u2202y(y3))|y=2",
    "diff(f, x, 2)": "\u22022f\u2202x2",
    "Dt(x*y)": "ddt(xy)",
    "PB(x, y)": "[x,y]",
    "Abs(x) + factorial(3)": "|x|+3!",
    "2*3*x": "2\u00b73x",
    "x*(-y) - (a - x)": "x(\u2212y)\u2212(a\u2212x)",
    "-(x + y)**2": "\u2212(x+y)2",
    "(x**y)**2": "(xy)2",
    "1e-5*x": "1\u00d710\u22125x",
    "omega*pi + atan(x)": "\u03c9\u03c0+arctan(x)",
    "transpose(Matrix([[x, 1], [0, y]]))": "(x10y)T",
    r"{tex: '\frac{\partial\,\mathrm{u}}{\partial y}'}": "\u2202u\u2202y",
}


def test_each_notation_as_written():
    claims = "".join(f"  - {{id: c{i}, kind: identity, text: t, given: {{u: 'x*y'}}, lhs: {json.dumps(text) if not text.startswith('{') else text}, rhs: '0'}}\n"
                     for i, text in enumerate(WRITTEN))
    problem = build_problem(yaml.safe_load(NOTATION + claims), Path("t.yaml"))
    for claim, (text, expected) in zip(problem.claims, WRITTEN.items()):
        entry = claim_math(claim)[0]
        assert math_text(entry["mathml"]) == expected + "=0", text


def test_a_huge_expression_falls_back_to_text(monkeypatch):
    import harness.report.mathml as math_render
    monkeypatch.setattr(math_render, "MAX_MATHML", 100)
    entry = claim_math(claims_of(SPEC)["chain"])[0]
    assert "mathml" not in entry and "too large" in entry["error"] and entry["text"] == "cos(2*a)"


def test_text_that_cannot_be_typeset_is_shown_as_written():
    import dataclasses
    claim = claims_of(SPEC)["binomial"]
    broken = dataclasses.replace(claim, raw={**claim.raw, "lhs": "(a + b", "rhs": "x" * 5000})
    [entry] = claim_math(broken)
    assert "mathml" not in entry and entry["error"].startswith("cannot typeset: SyntaxError")
    assert entry["text"].startswith("(a + b = xxx") and len(entry["text"]) < 2100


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
    assert math_text(eps[0]["mathml"]) == "\u03b5ijk\u03b5ijm=2\u03b4km", "ε and δ, not levicivita()"
    assert [(e["label"], e["key"]) for e in rot] == [("transform Q", "Q"), ("transform P", "P")]
    assert math_text(rot[0]["mathml"]) == "Q=qcos(\u03b1)\u2212psin(\u03b1)"


# -- the index and the problem pages ------------------------------------------------------------------------

def test_index_has_every_verdict_and_the_run(report):
    page = Page(render_html(report))
    summary = report["summary"]
    for verdict in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error"):
        assert Page.text(page.ids[f"tile-{verdict}"]) == f"{summary[verdict]} {verdict}"
        assert summary[verdict] == sum(c["verdict"] == verdict for c in report["claims"]) > 0
    assert Page.text(page.ids["tile-mismatches"]).startswith(f"{summary['mismatches']} ")
    assert summary["mismatches"] == 4 and summary["errata_confirmed"] == 1
    header = Page.text(page.elements[[e["tag"] for e in page.elements].index("header")])
    for expected in ("12.50 s", "seed 7", "samples 60", "errata confirmed", "harness 0.1.0", "Maxima 5.47.0",
                     "SymPy", "hypothesis", "Python"):
        assert expected in header, expected
    assert "Maxima" not in Page.text(Page(render_html({**report, "run": {**report["run"], "versions": {
        k: v for k, v in report["run"]["versions"].items() if k != "maxima"}}})).elements[0])


def test_index_chart_lists_and_problem_table(report):
    html = render_html(report)
    page = Page(html)
    bars = [e for e in page.elements if e["tag"] == "rect" and "bar" in Page.classes(e)]
    assert sorted(b["attrs"]["data-verdict"] for b in bars) == ["conflict", "error", "inconclusive", "numeric",
                                                                "proved", "refuted"]
    assert "synthetic ch. 3" in Page.text(page.ids["chart"])
    rows = [e for e in page.ids["problems"]["inner"] if e["tag"] == "tr"]
    assert [r["attrs"].get("data-stem") for r in rows] == [None, "3.7-every-verdict", "3.8-pendulum-as-written"]
    links = [[e for e in r["inner"] if e["tag"] == "a"][0]["attrs"]["href"] for r in rows[1:]]
    assert links == ["problems/3.7-every-verdict.html", "problems/3.8-pendulum-as-written.html"]
    cells = [Page.text(e) for e in rows[1]["inner"] if e["tag"] == "td"]
    assert cells == ["3", "3.7", "77", "Every verdict", "3", "1", "2", "1", "1", "1", "4"]
    listed = {name: [(Page.text(a), a["attrs"]["href"]) for a in page.ids[name]["inner"] if a["tag"] == "a"]
              for name in ("conflict-list", "mismatches", "errata")}
    card = lambda claim_id: (f"3.7-every-verdict/{claim_id}", f"problems/3.7-every-verdict.html#3.7-every-verdict/{claim_id}")
    assert listed["conflict-list"] == [card("cas-conflict")]
    assert listed["mismatches"] == [card(c) for c in ("chain", "cas-conflict", "too-slow", "broken")]
    assert listed["errata"] == [card("eom-printed")]
    assert "the right-hand side is 0, not 1" in Page.text(page.ids["errata"])
    assert "wrong result" in Page.text(page.ids["errata"])
    assert Page.text(page.ids["tile-wrong-results"]) == "1 wrong results in the text"
    assert "<article" not in html and "<math" not in html, "the cards are on the problem pages"


def test_errata_are_listed_by_consequence_the_wrong_results_first():
    """Issue 13 item 5: the index lists the text's wrong results first, then wrong steps, then roundings."""
    from harness.report.html import _lists
    claims = [{"id": f"p/{name}", "expect": False, "ok": True, "verdict": "refuted", "erratum": name,
               "consequence": name} for name in ("rounding", "step", "result")] + [
              {"id": "p/old", "expect": False, "ok": True, "verdict": "refuted", "erratum": "declared none"}]
    (errata,) = [entry for entry in _lists(claims, {"p": "problems/p.html"}) if entry["anchor"] == "errata"]
    assert [row["id"] for row in errata["rows"]] == ["p/result", "p/step", "p/rounding", "p/old"]
    assert [row["consequence"] for row in errata["rows"]] == ["wrong result", "wrong step", "rounding", None]


def test_problem_pages_have_a_card_per_claim(report):
    files = files_of(report)
    assert list(files) == ["problems/3.7-every-verdict.html", "problems/3.8-pendulum-as-written.html", "claims.js",
                           "index.html"]
    first, second = Page(files["problems/3.7-every-verdict.html"]), Page(files["problems/3.8-pendulum-as-written.html"])
    for claim in report["claims"]:
        page = first if claim["id"].startswith("3.7-") else second
        card = page.ids[claim["id"]]  # the stable anchor is the claim's global id
        assert card["tag"] == "article" and card["attrs"]["data-verdict"] == claim["verdict"]
        assert card["attrs"]["data-ok"] == ("ok" if claim["ok"] else "mismatch")
        text = Page.text(card)
        assert claim["text"] in text and claim["verdict"] in text
        assert ("ok: expected" if claim["ok"] else "mismatch: expected") in text
        maths = [e for e in card["inner"] if e["tag"] == "math"]
        assert len(maths) == len(claim["math"]) > 0
    nav = lambda page, rel: [e["attrs"]["href"] for e in page.elements if e["attrs"].get("rel") == rel]
    assert page_link(first) == page_link(second) == "../index.html"
    assert nav(first, "next") == ["3.8-pendulum-as-written.html"] and nav(first, "prev") == []
    assert nav(second, "prev") == ["3.7-every-verdict.html"] and nav(second, "next") == []
    assert "file-3.8-pendulum-as-written" in second.ids


def page_link(page):
    return page.ids["to-index"]["attrs"]["href"]


def test_card_details(report):
    page = Page(files_of(report)["problems/3.7-every-verdict.html"])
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
    assert "wrong result" in printed  # its consequence, declared in the spec
    assert "f(a) = 1 + a" in printed and "x_ddot" in printed
    link = [e for e in page.ids["3.7-every-verdict/eom-printed"]["inner"] if "corrected-by" in Page.classes(e)][0]
    assert link["attrs"]["href"] == "#3.7-every-verdict/eom-corrected"
    back = [e for e in page.ids["3.7-every-verdict/eom-corrected"]["inner"] if "corrects" in Page.classes(e)][0]
    assert back["attrs"]["href"] == "#3.7-every-verdict/eom-printed"
    assert "timed out after 3 s" in Page.text(page.ids["3.7-every-verdict/too-slow"])
    assert "ZeroDivisionError" in Page.text(page.ids["3.7-every-verdict/broken"])
    assert "(no free symbols)" not in printed
    broken_math = [e for e in page.ids["3.7-every-verdict/broken"]["inner"] if "given" in Page.classes(e)]
    assert [Page.text(e) for e in broken_math] == ["m = 1", "k = 3"]


def test_cards_show_the_dimension_check(report):
    """The record's "dimensions" on the card; a record without it (an older report) or with null shows none."""
    report["claims"][1]["dimensions"] = None  # chain
    page = Page(files_of(report)["problems/3.7-every-verdict.html"])
    lines = {c["id"]: [Page.text(e) for e in page.ids[c["id"]]["inner"] if "dimensions" in Page.classes(e)]
             for c in report["claims"] if c["id"].startswith("3.7-")}
    assert lines.pop("3.7-every-verdict/binomial") == ["dimensions: consistent"]
    assert lines.pop("3.7-every-verdict/eom-printed") == ["dimensions: inconsistent: m*x_ddot has M L/T^2, 1 has 1"]
    assert all(found == [] for found in lines.values()), lines
    assert "dimensions" not in report["claims"][2]
    assert reports.report_error(report) is None
    bad = {**report, "claims": [{**report["claims"][0], "dimensions": {"consistent": "yes"}}]}
    assert "dimensions" in reports.report_error(bad)


def test_claims_index_lists_every_claim_with_its_page(report):
    files = files_of(report)
    script = files["claims.js"]
    assert script.startswith("window.claimcheckClaims = ") and script.isascii()
    index = json.loads(script.removeprefix("window.claimcheckClaims = ").rstrip().removesuffix(";"))
    by_id = {row[0]: row for row in index["claims"]}
    assert list(by_id) == [c["id"] for c in report["claims"]]
    for claim in report["claims"]:
        claim_id, page, verdict, kind, flags, text, more, consequence = by_id[claim["id"]]
        assert f'id="{claim_id}"' in files[index["pages"][page][0]], "the page named holds the card"
        assert index["verdicts"][verdict] == claim["verdict"] and index["kinds"][kind] == claim["kind"]
        assert flags & 1 == claim["ok"] and text == claim["text"]
        assert bool(flags & 2) == (not claim["expect"] or bool(claim["erratum"]))
        expected = index["consequences"].index("wrong result") if claim.get("consequence") == "result" else -1
        assert consequence == expected, claim["id"]
    assert "the right-hand side is 0, not 1" in by_id["3.7-every-verdict/eom-printed"][6]


def test_pages_are_self_contained_and_escape_the_spec(report):
    report["claims"][1]["text"] = "<script>alert(1)</script> & <b>"  # chain: a mismatch, listed on the index
    report["claims"][1]["math"][0]["mathml"] = '<math><mi onclick="alert(1)">x</mi></math>'
    report["claims"][2]["math"][0]["mathml"] = "<math><script>alert(2)</script></math>"
    files = files_of(report)
    for name, html in files.items():
        if name == "claims.js":
            continue
        assert "<script>alert" not in html and 'onclick="alert' not in html, name
        assert "<script src" not in html and "<link" not in html, name
        urls = set(re.findall(r"https?://[^\s\"'<>)]+", html))
        assert urls <= {"http://www.w3.org/1998/Math/MathML", "http://www.w3.org/2000/svg"}, urls
    assert "&lt;script&gt;alert(1)" in files["index.html"] and files["index.html"].count("<script>") == 1
    page = files["problems/3.7-every-verdict.html"]
    assert "&lt;script&gt;alert(1)" in page and "MathML refused by the sanitizer" in page and "<script" not in page
    assert "script-src 'none'" in page, "a problem page runs no script"
    claims = json.loads(files["claims.js"].removeprefix("window.claimcheckClaims = ").rstrip().removesuffix(";"))
    assert claims["claims"][1][5] == "<script>alert(1)</script> & <b>", "claims.js is data, read back as text"


def test_page_names_are_plain_file_names_and_distinct(report, tmp_path):
    first = dict(report["claims"][0])
    stems = ["..", "a b?c#d%2F", "Same", "same", ".hidden", "plain-1.2", "\u00e9t\u00e9"]
    claims = [{**first, "id": f"{stem}/c", "file": f"problems/x/{i}.yaml"} for i, stem in enumerate(stems)]
    bad = {**report, "claims": claims, "summary": reports.summary(claims)}
    index = write_html(tmp_path / "site", bad)
    written = sorted(str(p.relative_to(tmp_path / "site")) for p in (tmp_path / "site").rglob("*") if p.is_file())
    pages = [name for name in written if name.startswith("problems/")]
    assert len(pages) == len(stems) and len({p.lower() for p in pages}) == len(stems)
    assert all(re.fullmatch(r"problems/[A-Za-z0-9_][A-Za-z0-9._-]*\.html", p) for p in pages), pages
    assert "problems/plain-1.2.html" in pages and "problems/Same.html" in pages
    rows = [e for e in Page(index.read_text()).ids["problems"]["inner"] if e["tag"] == "tr" and "data-stem" in e["attrs"]]
    for row in rows:
        href = [e for e in row["inner"] if e["tag"] == "a"][0]["attrs"]["href"]
        assert f'id="{row["attrs"]["data-stem"]}/c"' in (tmp_path / "site" / href).read_text()


def test_report_command_renders_a_saved_json_and_annotates(report, tmp_path):
    saved = tmp_path / "results.json"
    reports.write_json(saved, report)
    result = subprocess.run([sys.executable, "-m", "harness.cli", "report", str(saved), "--html", str(tmp_path / "html"),
                             "--github"], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert result.returncode == 0, result.stderr
    expected = files_of(json.loads(saved.read_text()))
    for name, text in expected.items():
        assert (tmp_path / "html" / name).read_text(encoding="utf-8") == text, "the pages are the JSON's, without specs"
    assert expected["index.html"] == render_html(json.loads(saved.read_text()))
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
    # Run outside the project, whose [tool.claimcheck] names a source text: its view is not in the JSON.
    result = subprocess.run([sys.executable, "-m", "harness.cli", "run", str(ROOT / "tests/runs/mismatch.yaml"),
                             "--samples", "30", "--json", str(tmp_path / "r.json"), "--html", str(tmp_path / "html")],
                            capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert result.returncode == 1, result.stdout + result.stderr
    saved = json.loads((tmp_path / "r.json").read_text())
    for claim in saved["claims"]:
        assert [e["label"] for e in claim["math"]] == ["lhs = rhs"] and claim["math"][0]["mathml"].startswith("<math")
    assert (tmp_path / "html" / "index.html").read_text(encoding="utf-8") == render_html(saved)
    page = Page((tmp_path / "html" / "problems" / "mismatch.html").read_text(encoding="utf-8"))
    wrong = Page.text(page.ids["mismatch/binomial-wrong"])
    assert "refuted" in wrong and "mismatch: expected holds" in wrong and "lhs" in wrong
    right = Page.text(page.ids["mismatch/binomial-right"])
    assert "proved" in right and "ok: expected holds" in right and "SymPy (expand)" in right


def test_the_index_holds_no_card_however_many_claims(report):
    """Issue 12 item 3: the index grows by a table row per problem, not by the claims' cards."""
    claims = [{**c, "id": f"copy{k}-{c['id']}"} for k in range(30) for c in report["claims"]]
    big = render_html({**report, "claims": claims, "summary": reports.summary(claims)})
    small = render_html(report)
    assert "<article" not in big and "<math" not in big
    assert big.count('<tr class=') - small.count('<tr class=') == 29 * (2 + 4 + 1 + 1), "problems and listed claims"


def test_index_shows_proof_rates_the_backend_notice_and_conflicts(report):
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
    assert page.index("problems/1.9-earlier.html") < page.index("problems/1.10-later.html") < page.index(
        "problems/notes-1.2-notes.html")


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


VISIBLE = "[...document.querySelectorAll('#results li')].map(li => li.dataset.id)"
COUNT = "document.getElementById('f-count').textContent"


def wait_until(page, expression, timeout=15.0):
    """Poll a JavaScript expression until it is true (a navigation in between is waited out)."""
    from harness.report.browser import BrowserError
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if page.evaluate(f"document.readyState === 'complete' && !!({expression})"):
                return
        except BrowserError:
            pass
        time.sleep(0.05)
    raise AssertionError(f"not true after {timeout} s: {expression}; at {page.evaluate('location.href')}")


def choose(page, select, value):
    page.evaluate(f"(() => {{ const s = document.getElementById('{select}'); s.value = {json.dumps(value)};"
                  f" s.dispatchEvent(new Event({json.dumps('input' if select == 'f-search' else 'change')})); }})()")


def test_search_filters_and_permalinks_reach_every_page(report, tmp_path):
    """Issue 12 item 3: from the index, search, filters and permalinks #<global id> reach the cards of every
    problem page; the page loads nothing but its own files."""
    from harness.report.browser import Browser
    executable = chromium_or_skip()
    index = write_html(tmp_path / "html", report).resolve()
    site = index.parent.as_uri()
    ids = [c["id"] for c in report["claims"]]
    with Browser(executable, width=1000, height=900) as browser:
        page = browser.open(index.as_uri())
        assert page.evaluate(COUNT) == f"{len(ids)} of {len(ids)} claims", "claims.js is loaded with the page"
        assert page.evaluate(VISIBLE) == [], "no filter: no list"
        choose(page, "f-search", "euler-lagrange PENDULUM")  # a claim of the second page
        assert page.evaluate(VISIBLE) == ["3.8-pendulum-as-written/euler-lagrange"]
        since = len(browser.events)
        page.evaluate("document.querySelector('#results a').click()")
        browser.wait_for("Page.loadEventFired", session=page.session, since=since)
        wait_until(page, "document.querySelector(':target')")
        assert page.evaluate("document.querySelector(':target').id") == "3.8-pendulum-as-written/euler-lagrange"

        for target in ("3.8-pendulum-as-written/long-sum", "3.7-every-verdict/eom-printed"):
            page.navigate(f"{index.as_uri()}#{target}")  # a permalink of the index
            wait_until(page, f"document.getElementById({json.dumps(target)})")
            assert page.evaluate("document.querySelector(':target').id") == target
            top = page.evaluate(f"document.getElementById({json.dumps(target)}).getBoundingClientRect().top")
            assert 0 <= top < 900, "the card is scrolled into view"
        page.navigate(f"{index.as_uri()}#file-3.8-pendulum-as-written")
        wait_until(page, "location.pathname.endsWith('/problems/3.8-pendulum-as-written.html')")

        page.evaluate("(() => { const f = document.querySelector('form[role=search]');"
                      " f.querySelector('input').value = 'derivative-of-a-sum'; f.requestSubmit(); })()")
        wait_until(page, "location.pathname.endsWith('/index.html') && document.querySelector('#results li')")
        assert page.evaluate(VISIBLE) == ["3.8-pendulum-as-written/derivative-of-a-sum"], "a problem page's search box"
        assert all(url.startswith(site) for url in page.requests()), page.requests()
        assert page.console_errors() == []


def test_filters_act_on_the_whole_run(report, tmp_path):
    from harness.report.browser import Browser
    executable = chromium_or_skip()
    index = write_html(tmp_path / "html", report).resolve()
    claims = report["claims"]
    with Browser(executable, width=1280, height=900) as browser:
        page = browser.open(index.as_uri())
        page.evaluate("document.getElementById('f-mismatches').click()")
        assert page.evaluate(VISIBLE) == [c["id"] for c in claims if not c["ok"]]
        assert page.evaluate(COUNT) == f"4 of {len(claims)} claims"
        page.evaluate("document.getElementById('f-mismatches').click()")
        page.evaluate("document.getElementById('f-errata').click()")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/eom-printed"]
        page.evaluate("document.getElementById('f-errata').click()")
        choose(page, "f-consequence", "wrong result")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/eom-printed"]
        choose(page, "f-consequence", "wrong step")
        assert page.evaluate(VISIBLE) == []
        choose(page, "f-consequence", "")
        page.evaluate("document.getElementById('tile-wrong-results').click()")  # the headline: the text's wrong answers
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/eom-printed"]
        page.evaluate("document.querySelector('#totals .tile').click()")  # all claims: the filters reset
        for verdict in ("proved", "refuted", "conflict", "error"):
            choose(page, "f-verdict", verdict)
            assert page.evaluate(VISIBLE) == [c["id"] for c in claims if c["verdict"] == verdict]
        choose(page, "f-verdict", "proved")
        assert {i.split("/")[0] for i in page.evaluate(VISIBLE)} == {"3.7-every-verdict", "3.8-pendulum-as-written"}
        choose(page, "f-verdict", "")
        choose(page, "f-kind", "equations-of-motion")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/eom-printed", "3.7-every-verdict/eom-corrected"]
        choose(page, "f-kind", "")
        choose(page, "f-search", "SQRT(a^2")
        assert page.evaluate(VISIBLE) == ["3.7-every-verdict/cas-conflict"]
        choose(page, "f-search", "no such claim")
        assert page.evaluate(VISIBLE) == [] and page.evaluate("document.getElementById('f-empty').hidden") is False
        page.evaluate("document.getElementById('tile-refuted').click()")
        assert page.evaluate(VISIBLE) == [c["id"] for c in claims if c["verdict"] == "refuted"]
        assert page.evaluate("document.getElementById('f-search').value") == ""
        page.evaluate("document.querySelector('#totals .tile.good').click()")  # ok
        assert page.evaluate(VISIBLE) == [c["id"] for c in claims if c["ok"]]
        page.screenshot(tmp_path / "index.png")
        assert page.console_errors() == []
    assert (tmp_path / "index.png").stat().st_size > 10_000


def test_cards_show_the_math_as_written_in_the_browser(report, tmp_path):
    """Issue 12 item 4: EL(L, θ) with the given L on the card, every formula laid out, a long one scrolling
    inside its card rather than widening the page."""
    from harness.report.browser import Browser
    executable = chromium_or_skip()
    write_html(tmp_path / "html", report)
    pages = sorted((tmp_path / "html" / "problems").glob("*.html"))
    with Browser(executable, width=1000, height=900) as browser:
        for path in pages:
            page = browser.open(path.resolve().as_uri())
            sizes = page.evaluate("[...document.querySelectorAll('math')].map(m => { const r = m.getBoundingClientRect();"
                                  " return [r.width, r.height]; })")
            stem = path.stem
            assert len(sizes) == sum(len(c["math"]) for c in report["claims"] if c["id"].startswith(stem + "/"))
            assert all(w > 0 and h > 0 for w, h in sizes), "every formula is laid out"
            assert page.evaluate("document.documentElement.scrollWidth <= innerWidth"), "no formula widens the page"
            assert page.console_errors() == [] and page.requests() == [path.resolve().as_uri()]
        card = "document.getElementById('3.8-pendulum-as-written/euler-lagrange')"
        rows = page.evaluate(f"[...{card}.querySelectorAll('.math .eq')].map(e => [e.previousElementSibling.textContent,"
                             " e.querySelector('math').textContent])")
        assert rows == [["lhs = rhs", "EL(L,\u03b8)=ml2\u03b8\u00a8+mglsin(\u03b8)"],
                        ["given", "L=ml2\u03b8\u02d922+mglcos(\u03b8)"]]
        long = "document.getElementById('3.8-pendulum-as-written/long-sum').querySelector('.eq')"
        assert page.evaluate(f"{long}.scrollWidth > {long}.clientWidth"), "the long formula scrolls in its card"
        card_box = page.evaluate(f"{card}.getBoundingClientRect().right")
        assert card_box <= 1000
        page.screenshot(tmp_path / "pendulum.png")
