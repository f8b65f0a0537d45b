"""Render a JSON report (the dict that harness.report.json_report.json_report makes) as one HTML page."""

from __future__ import annotations

import base64
import hashlib
import re
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import jinja2
from markupsafe import Markup, escape

from harness.language.verdicts import Verdict
from harness.report.json_report import proof_rates, write_atomic
from harness.settings import backend_title as title

VERDICTS = [str(v) for v in Verdict]
COLORS = {"proved": "#1a7f37", "numeric": "#4c9f70", "refuted": "#cf222e", "conflict": "#8250df",
          "inconclusive": "#bf8700", "error": "#6e7781"}
VERSION_KEYS = [("claimcheck", "harness"), ("sympy", "SymPy"), ("maxima", "Maxima"), ("mpmath", "mpmath"),
                ("hypothesis", "hypothesis"), ("python", "Python")]

# What may appear in the MathML of a report: presentation elements and a few harmless attributes.
MATHML_TAGS = {"math", "mrow", "mi", "mn", "mo", "ms", "mtext", "mspace", "msub", "msup", "msubsup", "mfrac",
               "msqrt", "mroot", "mover", "munder", "munderover", "mtable", "mtr", "mtd", "mfenced", "mstyle",
               "mpadded", "mphantom", "menclose", "merror", "semantics", "annotation", "mmultiscripts",
               "mprescripts", "none"}
MATHML_ATTRIBUTES = {"xmlns", "display", "mathvariant", "accent", "accentunder", "stretchy", "fence", "separator",
                     "lspace", "rspace", "form", "open", "close", "separators", "linethickness", "columnalign",
                     "rowalign", "notation", "scriptlevel", "displaystyle", "largeop", "movablelimits",
                     "symmetric", "width", "height", "depth", "bevelled", "encoding"}
_NS = re.compile(r"^\{[^}]*\}")
MATHML_NAMESPACE = "http://www.w3.org/1998/Math/MathML"


def safe_mathml(markup):
    """The MathML rebuilt from its parsed tree when it is a well-formed <math> of presentation elements only,
    else None.

    A saved JSON report is data: rendering it must not let it inject script or styles into the page. What the
    XML parser drops or reads differently from a browser (processing instructions, comments, CDATA) must not
    reach the page, so the markup is never passed on as given: only the whitelisted elements and attributes
    of the tree are written out, every text escaped.
    """
    if not isinstance(markup, str) or not markup.startswith("<math"):
        return None
    try:
        root = ET.fromstring(markup)
    except (ET.ParseError, ValueError):
        return None
    for element in root.iter():
        if element.tag not in MATHML_TAGS and element.tag.removeprefix(f"{{{MATHML_NAMESPACE}}}") not in MATHML_TAGS:
            return None
        if any(_NS.sub("", name) not in MATHML_ATTRIBUTES or "javascript" in value.lower()
               for name, value in element.attrib.items()):
            return None
    return Markup(_mathml_markup(root, top=True))


def _mathml_markup(element, top=False):
    """An element of a checked MathML tree as markup: its local name, its attributes and its text escaped."""
    tag = _NS.sub("", element.tag)
    attributes = {_NS.sub("", name): value for name, value in element.attrib.items() if _NS.sub("", name) != "xmlns"}
    if top:
        attributes = {"xmlns": MATHML_NAMESPACE, **attributes}
    opening = "".join(f' {name}="{escape(value)}"' for name, value in attributes.items())
    inner = "".join([str(escape(element.text or ""))]
                    + [_mathml_markup(child) + str(escape(child.tail or "")) for child in element])
    return f"<{tag}{opening}>{inner}</{tag}>"


def _environment():
    env = jinja2.Environment(loader=jinja2.PackageLoader("harness.report", "templates"),
                             autoescape=jinja2.select_autoescape(["html", "j2"], default=True),
                             trim_blocks=True, lstrip_blocks=True, undefined=jinja2.StrictUndefined)
    env.filters["seconds"] = _seconds
    return env


def _seconds(value):
    if value is None:
        return "–"
    value = float(value)
    if value < 0.01:
        return f"{value * 1000:.1f} ms"
    if value < 100:
        return f"{value:.2f} s"
    minutes, seconds = divmod(value, 60)
    return f"{int(minutes)} min {seconds:.0f} s"


def _counts(claims):
    counts = Counter(c.get("verdict") for c in claims)
    return {v: counts.get(v, 0) for v in VERDICTS}


def _chapter_key(source):
    chapter = source.get("chapter")
    return (str(source.get("document", "")), (0, int(chapter)) if isinstance(chapter, int) or str(chapter).isdecimal()
            else (1, str(chapter)))


def _math_entries(claim):
    """The claim's math, each entry sanitized, the failing step's entries marked."""
    entries = []
    for entry in claim.get("math") or []:
        markup = safe_mathml(entry.get("mathml"))
        entries.append({"label": entry.get("label", ""), "field": entry.get("field", ""), "index": entry.get("index"),
                        "key": entry.get("key"), "tex": entry.get("tex"), "mathml": markup, "text": entry.get("text") if markup is None else None,
                        "error": entry.get("error") or (None if markup is not None or entry.get("mathml") is None
                                                        else "MathML refused by the sanitizer"),
                        "failing": False, "chained": False})
    failing, steps = claim.get("failing_step"), claim.get("steps") or []
    groups = {}
    for entry in entries:
        if entry["index"] is not None:
            groups.setdefault(entry["field"], []).append(entry)
    for group in groups.values():
        is_list = all(e["key"] is None for e in group)
        chain = is_list and len(steps) > 0 and len(group) == len(steps) + 1  # part k compares item k with k + 1
        for entry in group:
            entry["chained"] = chain and entry["index"] > 0
        if failing is None or not steps:
            continue
        if chain:
            marked = (failing, failing + 1)
        elif len(group) == len(steps):  # one item per part
            marked = (failing,)
        else:
            continue
        for entry in group:
            entry["failing"] = entry["index"] in marked
    return entries


RESULTS = {"zero": "= 0", "nonzero": "nonzero", "unknown": "no proof"}


def _backend_label(info):
    name, strategy, result = title(info.get("backend", "?")), info.get("strategy"), info.get("result")
    if result == "zero":
        return f"{name} ({strategy})" if strategy else name
    text = RESULTS.get(result, result)
    return f"{name} ({strategy}): {text}" if strategy else f"{name}: {text}"


def _backends(claim):
    """How the parts were decided symbolically: 'SymPy (simplify)', 'SymPy: no proof', with the time it took."""
    seen, out = {}, []
    for part in claim.get("steps") or []:
        for info in part.get("symbolic") or []:
            label = _backend_label(info)
            if label in seen:
                seen[label]["seconds"] = (seen[label]["seconds"] or 0) + (info.get("seconds") or 0)
                continue
            seen[label] = {"label": label, "result": info.get("result"), "seconds": info.get("seconds")}
            out.append(seen[label])
    return out


def _counterexample(example):
    if not example:
        return None
    rows = [(name, value) for name, value in (example.get("point") or {}).items()]
    return {"point": rows, "lhs": example.get("lhs"), "rhs": example.get("rhs"),
            "component": example.get("component"), "functions": example.get("functions") or []}


def _card(claim, corrected_by):
    verdict = claim.get("verdict", "error")
    source = claim.get("source") or {}
    steps = []
    for index, part in enumerate(claim.get("steps") or []):
        steps.append({"label": part.get("label", ""), "verdict": part.get("verdict", ""), "detail": part.get("detail", ""),
                      "backends": [f"{_backend_label(i)}, {_seconds(i.get('seconds'))}" for i in part.get("symbolic") or []],
                      "samples": part.get("valid_samples"), "failing": index == claim.get("failing_step"),
                      "counterexample": _counterexample(part.get("counterexample"))})
    erratum = bool(claim.get("erratum")) or not claim.get("expect", True)
    return {
        "id": claim["id"], "file": claim.get("file", ""), "kind": claim.get("kind", ""), "verdict": verdict,
        "ok": bool(claim.get("ok")), "expect": claim.get("expect", True), "text": claim.get("text", ""),
        "note": claim.get("note"), "erratum": claim.get("erratum"), "is_erratum": erratum,
        "erratum_confirmed": erratum and bool(claim.get("ok")),
        "corrects": claim.get("corrects"), "corrected_by": corrected_by.get(claim["id"], []),
        "detail": claim.get("detail", ""), "seconds": claim.get("seconds"), "page": source.get("page"),
        "math": _math_entries(claim), "steps": steps, "multi_step": len(steps) > 1,
        "backends": _backends(claim), "samples": sum((p.get("valid_samples") or 0) for p in claim.get("steps") or []),
        "counterexample": _counterexample(claim.get("counterexample"))
    }


def _chart(chapters, width=720):
    """Verdicts per chapter as a horizontal stacked bar chart in inline SVG."""
    bar, gap, label_width, top = 22, 8, 170, 28
    most = max((sum(c["counts"].values()) for c in chapters), default=0) or 1
    plot = width - label_width - 50
    rows = []
    for i, chapter in enumerate(chapters):
        y = top + i * (bar + gap)
        x = label_width
        segments = []
        for verdict in VERDICTS:
            n = chapter["counts"][verdict]
            if not n:
                continue
            w = n / most * plot
            segments.append({"x": round(x, 2), "w": round(w, 2), "n": n, "verdict": verdict, "color": COLORS[verdict]})
            x += w
        rows.append({"y": y, "label": chapter["label"], "segments": segments, "total": sum(chapter["counts"].values()),
                     "end": round(x, 2)})
    legend, x = [], label_width
    for verdict in VERDICTS:
        legend.append({"x": x, "verdict": verdict, "color": COLORS[verdict]})
        x += 14 + 8 * len(verdict) + 18
    height = top + len(chapters) * (bar + gap) + 10
    return {"width": width, "height": height, "bar": bar, "rows": rows, "legend": legend, "label_width": label_width}


def _rates(claims, summary):
    """The proof-rate table: each backend alone, then together (None when nothing had an equality)."""
    rates = summary.get("proof_rates") or proof_rates(claims)
    if not rates or not rates.get("claims"):
        return None
    rows = [{"label": f"{title(name)} alone", "proved": n} for name, n in (rates.get("alone") or {}).items()]
    if len(rows) != 1:  # with one backend, "together" is the same number again
        rows.append({"label": "together", "proved": rates.get("together", 0)})
    for row in rows:
        row["percent"] = f"{100 * row['proved'] / rates['claims']:.1f}%"
    return {"claims": rates["claims"], "rows": rows}


def _natural(text):
    """'1.9' before '1.10': digit runs compare as numbers."""
    return [(0, int(part)) if part.isdecimal() else (1, part) for part in re.split(r"(\d+)", text)]  # '²' is no int


def context(report):
    claims = report.get("claims") or []
    run = report.get("run") or {}
    summary = dict(report.get("summary") or {})
    counts = _counts(claims)
    for verdict in VERDICTS:
        summary.setdefault(verdict, counts[verdict])
    summary.setdefault("total", len(claims))
    summary.setdefault("ok", sum(bool(c.get("ok")) for c in claims))
    summary.setdefault("mismatches", summary["total"] - summary["ok"])
    summary.setdefault("errata_confirmed", sum(1 for c in claims if not c.get("expect", True) and c.get("ok")))
    corrected_by = {}
    for claim in claims:
        if claim.get("corrects"):
            corrected_by.setdefault(claim["corrects"], []).append(claim["id"])
    problems = {}
    for claim in claims:
        key = claim.get("file") or claim["id"].split("/", 1)[0]
        if key not in problems:
            source = claim.get("source") or {}
            problems[key] = {"file": key, "stem": claim["id"].split("/", 1)[0], "source": source,
                             "title": claim.get("title") or "", "cards": []}
        problems[key]["cards"].append(_card(claim, corrected_by))
    problem_list = sorted(problems.values(), key=lambda p: (_chapter_key(p["source"]), _natural(p["stem"])))
    for problem in problem_list:
        problem["counts"] = {v: sum(1 for c in problem["cards"] if c["verdict"] == v) for v in VERDICTS}
        problem["mismatches"] = sum(1 for c in problem["cards"] if not c["ok"])
        problem["anchor"] = "file-" + problem["stem"]
    chapters = {}
    for problem in problem_list:
        source = problem["source"]
        key = _chapter_key(source)
        label = f"{source.get('document', '')} ch. {source.get('chapter', '?')}"
        chapter = chapters.setdefault(key, {"label": label, "counts": {v: 0 for v in VERDICTS}})
        for verdict in VERDICTS:
            chapter["counts"][verdict] += problem["counts"][verdict]
    chapter_list = [chapters[k] for k in sorted(chapters)]
    versions = run.get("versions") or {}
    return {
        "title": "claimcheck report",
        "summary": summary, "verdicts": VERDICTS, "colors": COLORS, "run": run,
        "versions": [(label, versions[key]) for key, label in VERSION_KEYS if versions.get(key)]
        + [(key, value) for key, value in versions.items() if key not in dict(VERSION_KEYS)],
        "problems": problem_list, "chart": _chart(chapter_list), "chapters": chapter_list,
        "rates": _rates(claims, summary),
        "kinds": sorted({c.get("kind", "") for c in claims}),
        "report_version": report.get("version"),
    }


# The page's Content-Security-Policy allows one script: the page's own, by its hash (no 'unsafe-inline', so that
# nothing injected, an inline event handler above all, can run). The hash is computed from the rendered page.
_SCRIPT_SOURCE = "'sha256-of-the-page-script'"


def render_html(report) -> str:
    """The page as a string."""
    page = _environment().get_template("report.html.j2").render(**context(report),
                                                                script_source=Markup(_SCRIPT_SOURCE))
    start = page.rindex("<script>") + len("<script>")  # the last one: after it comes no data of the report
    script = page[start:page.index("</script>", start)]
    digest = base64.b64encode(hashlib.sha256(script.encode("utf-8", "surrogatepass")).digest()).decode("ascii")
    return page.replace(_SCRIPT_SOURCE, f"'sha256-{digest}'", 1)  # the first one: the policy, before any data


def write_html(directory, report) -> Path:
    """Write DIRECTORY/index.html; returns its path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "index.html"
    write_atomic(path, render_html(report).encode("utf-8", "backslashreplace"))  # a lone surrogate as \udXXX
    return path


__all__ = ["render_html", "write_html", "context", "safe_mathml"]
