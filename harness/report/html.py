"""Render a JSON report (the dict that harness.report.json_report.json_report makes) as HTML pages.

The index (index.html: totals, chart, lists of conflicts, mismatches and errata, the table of problems, and a
search with filters over the whole run) stays small however many claims there are: the cards are on one page
per problem file (problems/<file stem>.html), and what the search needs of every claim is in claims.js, which
the index loads. index.html#<global id> opens that claim's card on its page.
"""

from __future__ import annotations

import base64
import functools
import hashlib
import json
import re
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path, PurePosixPath
from urllib.parse import quote

import jinja2
from markupsafe import Markup, escape

from harness.language.verdicts import CONSEQUENCE_LABELS, Verdict, describe_consequences
from harness.report.json_report import errata_by_consequence, proof_rates, write_atomic
from harness.report.strength import mutation_totals, problem_strength, strength, strengths_of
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


@functools.lru_cache(maxsize=1)
def _environment():
    env = jinja2.Environment(loader=jinja2.PackageLoader("harness.report", "templates"),
                             autoescape=jinja2.select_autoescape(["html", "j2"], default=True),
                             trim_blocks=True, lstrip_blocks=True, undefined=jinja2.StrictUndefined)
    env.filters["seconds"] = _seconds
    env.filters["consequences"] = describe_consequences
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


def _dimensions(claim):
    """The dimension check's outcome as the card says it, or None (no dimensions declared; an older report)."""
    found = claim.get("dimensions")
    if not isinstance(found, dict):
        return None
    consistent = bool(found.get("consistent"))
    detail = found.get("detail")
    text = "consistent" if consistent else "inconsistent" + (f": {detail}" if detail else "")
    return {"consistent": consistent, "text": text}


def _claim_link(claim_id, stem):
    """A link to a claim's card from the page of `stem`: an anchor on that page, else through the index."""
    on_page = claim_id.split("/", 1)[0] == stem
    return {"id": claim_id, "href": ("#" if on_page else "../index.html#") + quote(claim_id, safe="/")}


def _card(claim, corrected_by, stem, strengths=None):
    verdict = claim.get("verdict", "error")
    steps = []
    for index, part in enumerate(claim.get("steps") or []):
        steps.append({"label": part.get("label", ""), "verdict": part.get("verdict", ""), "detail": part.get("detail", ""),
                      "backends": [f"{_backend_label(i)}, {_seconds(i.get('seconds'))}" for i in part.get("symbolic") or []],
                      "samples": part.get("valid_samples"), "failing": index == claim.get("failing_step"),
                      "counterexample": _counterexample(part.get("counterexample"))})
    erratum = _is_erratum(claim)
    return {
        "id": claim["id"], "kind": claim.get("kind", ""), "verdict": verdict,
        "ok": bool(claim.get("ok")), "expect": claim.get("expect", True), "text": claim.get("text", ""),
        "note": claim.get("note"), "erratum": claim.get("erratum"), "is_erratum": erratum,
        "consequence": _consequence(claim),
        "erratum_confirmed": erratum and bool(claim.get("ok")),
        "corrects": _claim_link(claim["corrects"], stem) if claim.get("corrects") else None,
        "corrected_by": [_claim_link(other, stem) for other in corrected_by.get(claim["id"], [])],
        "detail": claim.get("detail", ""), "seconds": claim.get("seconds"), "page": (claim.get("source") or {}).get("page"),
        "math": _math_entries(claim), "steps": steps, "multi_step": len(steps) > 1, "dimensions": _dimensions(claim),
        "backends": _backends(claim), "samples": sum((p.get("valid_samples") or 0) for p in claim.get("steps") or []),
        "counterexample": _counterexample(claim.get("counterexample")),
        "strength": strength((strengths or {}).get(claim["id"])),
    }


def _is_erratum(claim):
    return bool(claim.get("erratum")) or not claim.get("expect", True)


def _consequence(claim):
    """The erratum's consequence as the reports word it ("wrong result"), or None (none declared)."""
    return CONSEQUENCE_LABELS.get(claim.get("consequence")) if _is_erratum(claim) else None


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


def _summary(report, claims):
    """The run's totals: the report's own, any missing one counted from the claims."""
    summary = dict(report.get("summary") or {})
    counts = _counts(claims)
    for verdict in VERDICTS:
        summary.setdefault(verdict, counts[verdict])
    summary.setdefault("total", len(claims))
    summary.setdefault("ok", sum(bool(c.get("ok")) for c in claims))
    summary.setdefault("mismatches", summary["total"] - summary["ok"])
    summary.setdefault("errata_confirmed", sum(1 for c in claims if not c.get("expect", True) and c.get("ok")))
    summary.setdefault("errata_by_consequence", errata_by_consequence(claims))
    return summary


def _page_names(stems):
    """Each problem's page, problems/<file stem>.html; a stem that is no plain file name (a saved report is
    data from anywhere) is made one, with a digest of it so that two such stems never share a page."""
    names, taken = {}, set()
    for stem in stems:
        name = re.sub(r"[^A-Za-z0-9._-]", "_", stem)[:100]
        if name != stem or name.startswith(".") or name.lower() in taken:  # lower: case-blind file systems
            name = f"_{name}-{hashlib.sha256(stem.encode('utf-8', 'surrogatepass')).hexdigest()[:12]}"
        taken.add(name.lower())
        names[stem] = f"problems/{name}.html"
    return names


def _problems(claims):
    """The claims by problem file (the file stem, which starts each global id), in natural order."""
    problems = {}
    for claim in claims:
        stem = claim["id"].split("/", 1)[0]
        if stem not in problems:
            source = claim.get("source") or {}
            problems[stem] = {"stem": stem, "file": claim.get("file") or stem, "source": source,
                              "title": claim.get("title") or "", "label": str(source.get("problem", stem)), "claims": []}
        problems[stem]["claims"].append(claim)
    ordered = sorted(problems.values(), key=lambda p: (_chapter_key(p["source"]), _natural(p["stem"])))
    pages = _page_names(p["stem"] for p in ordered)
    for problem in ordered:
        problem.update(counts=_counts(problem["claims"]), mismatches=sum(1 for c in problem["claims"] if not c.get("ok")),
                       anchor="file-" + problem["stem"], href=pages[problem["stem"]])
    return ordered


def _chapters(problems):
    chapters = {}
    for problem in problems:
        source = problem["source"]
        label = f"{source.get('document', '')} ch. {source.get('chapter', '?')}"
        chapter = chapters.setdefault(_chapter_key(source), {"label": label, "counts": {v: 0 for v in VERDICTS}})
        for verdict in VERDICTS:
            chapter["counts"][verdict] += problem["counts"][verdict]
    return [chapters[k] for k in sorted(chapters)]


MAX_LISTED = 1000  # claims in each list of the index; the filters reach the others


def _lists(claims, pages):
    """The index's lists of claims to look at: conflicts, mismatches, errata (each row linking to its card)."""
    lists = []
    for anchor, heading, selected, column, shown in (
            ("conflict-list", "Conflicts", [c for c in claims if c.get("verdict") == "conflict"], "statement", "text"),
            ("mismatches", "Mismatches", [c for c in claims if not c.get("ok")], "statement", "text"),
            ("errata", "Errata, the wrong results of the text first",
             sorted((c for c in claims if _is_erratum(c)), key=_consequence_rank), "erratum", "erratum")):
        rows = [{"id": c["id"], "href": _card_href(pages, c["id"]), "verdict": c.get("verdict", "error"),
                 "ok": bool(c.get("ok")), "is_erratum": _is_erratum(c), "consequence": _consequence(c),
                 "shown": c.get(shown) or c.get("text", "")}
                for c in selected[:MAX_LISTED]]
        lists.append({"anchor": anchor, "title": heading, "column": column, "rows": rows, "total": len(selected),
                      "more": max(0, len(selected) - MAX_LISTED)})
    return lists


def _consequence_rank(claim):
    names = list(CONSEQUENCE_LABELS)
    return names.index(claim["consequence"]) if claim.get("consequence") in names else len(names)


def _card_href(pages, claim_id):
    """The link from the index to a claim's card: its page, at the claim's anchor."""
    return f"{pages[claim_id.split('/', 1)[0]]}#{quote(claim_id, safe='/')}"


def claims_script(claims, problems) -> str:
    """claims.js: what the index's search and filters need of every claim (in the order of the pages), as
    compact JSON in a script."""
    page_of = {p["stem"]: i for i, p in enumerate(problems)}
    kinds = sorted({c.get("kind", "") for c in claims})
    verdict_of, kind_of = {v: i for i, v in enumerate(VERDICTS)}, {k: i for i, k in enumerate(kinds)}
    rows = [[c["id"], page_of[c["id"].split("/", 1)[0]], verdict_of.get(c.get("verdict"), verdict_of["error"]),
             kind_of[c.get("kind", "")], bool(c.get("ok")) | _is_erratum(c) << 1, c.get("text") or "",
             " ".join(filter(None, (c.get("note"), c.get("erratum")))),
             list(CONSEQUENCE_LABELS).index(c["consequence"]) if c.get("consequence") in CONSEQUENCE_LABELS else -1]
            for p in problems for c in p["claims"]]
    index = {"verdicts": VERDICTS, "kinds": kinds, "consequences": list(CONSEQUENCE_LABELS.values()), "pages": [[p["href"], f"{p['label']} {p['title']}"] for p in problems],
             "claims": rows}
    # ensure_ascii: every character beyond ASCII (a lone surrogate, U+2028) is a JSON escape, valid JavaScript
    return "window.claimcheckClaims = " + json.dumps(index, ensure_ascii=True, separators=(",", ":")) + ";\n"


def _common(report):
    """What every page shows of the run."""
    return {"title": "claimcheck report", "verdicts": VERDICTS, "colors": COLORS, "report_version": report.get("version")}


def context(report, claims=None, problems=None, mutation=None, coverage=None):
    """The index page's values (claims and problems: the report's, when already at hand; mutation: a mutation
    report, for the problems' strength; coverage: a text coverage, for the link to the source view)."""
    if claims is None:
        claims = report.get("claims") or []
    if problems is None:
        problems = _problems(claims)
    strengths = strengths_of(mutation)
    for problem in problems:
        problem["strength"] = problem_strength(problem, strengths)
    run, summary = report.get("run") or {}, _summary(report, claims)
    versions = run.get("versions") or {}
    return {
        **_common(report), "summary": summary, "run": run,
        "versions": [(label, versions[key]) for key, label in VERSION_KEYS if versions.get(key)]
        + [(key, value) for key, value in versions.items() if key not in dict(VERSION_KEYS)],
        "problems": problems, "chart": _chart(_chapters(problems)), "rates": _rates(claims, summary),
        "lists": _lists(claims, {p["stem"]: p["href"] for p in problems}),
        "kinds": sorted({c.get("kind", "") for c in claims}), "consequences": list(CONSEQUENCE_LABELS.values()),
        "mutation": mutation_totals(mutation, strengths),
        "coverage": (coverage or {}).get("total") if coverage else None,
    }



@functools.lru_cache(maxsize=1)
def _index_script():
    return _environment().get_template("index.js.j2").render()


def _render(template, values, script=None):
    """A page. Its Content-Security-Policy lets one script run: the page's own, by its hash (no 'unsafe-inline':
    nothing injected, an inline event handler above all, can run), and what that script loads (claims.js),
    by 'strict-dynamic'. A page without a script runs none."""
    source = "'none'"
    if script is not None:
        digest = base64.b64encode(hashlib.sha256(script.encode("utf-8")).digest()).decode("ascii")
        source = f"'sha256-{digest}' 'strict-dynamic'"
    return _environment().get_template(template).render(**values, script=Markup(script or ""),
                                                         script_source=Markup(source))


def render_html(report, mutation=None) -> str:
    """The index page, as a string."""
    return _render("index.html.j2", context(report, mutation=mutation), _index_script())


def report_files(report, mutation=None, coverage=None):
    """(path, text) of every file of the report, the index last: problems/<stem>.html, claims.js, source.html
    (with a coverage), index.html. mutation: a mutation report (`claimcheck mutate --json`): each card then
    shows its claim's strength; coverage: a text coverage (`claimcheck coverage`), for the source view."""
    claims, strengths = report.get("claims") or [], strengths_of(mutation)
    problems = _problems(claims)
    corrected_by = {}
    for claim in claims:
        if claim.get("corrects"):
            corrected_by.setdefault(claim["corrects"], []).append(claim["id"])
    for i, problem in enumerate(problems):
        cards = [_card(c, corrected_by, problem["stem"], strengths) for c in problem["claims"]]
        values = {**_common(report), "p": {**problem, "cards": cards},
                  "previous": _neighbour(problems, i - 1), "next": _neighbour(problems, i + 1)}
        yield problem["href"], _render("problem.html.j2", values)
    yield "claims.js", claims_script(claims, problems)
    if coverage:
        from harness.report.source_view import source_page  # it renders with this module's environment
        yield "source.html", source_page(coverage, {p["stem"]: p["href"] for p in problems})
    yield "index.html", _render("index.html.j2", context(report, claims, problems, mutation, coverage),
                                _index_script())


def _neighbour(problems, i):
    """The link from a problem page to the i-th page (a file beside it), or None."""
    if not 0 <= i < len(problems):
        return None
    return {"href": PurePosixPath(problems[i]["href"]).name, "label": problems[i]["label"]}


def write_html(directory, report, mutation=None, coverage=None) -> Path:
    """Write the report's pages into DIRECTORY (index.html, claims.js, problems/, source.html with a coverage);
    returns the index's path. mutation: a mutation report, shown as each claim's strength.

    Each file is written whole or not at all, the index last, so that it never links to a page not written yet.
    """
    directory = Path(directory)
    (directory / "problems").mkdir(parents=True, exist_ok=True)
    for name, text in report_files(report, mutation, coverage):
        write_atomic(directory / name, text.encode("utf-8", "backslashreplace"))  # a lone surrogate as \udXXX
    return directory / "index.html"


__all__ = ["render_html", "write_html", "report_files", "claims_script", "context", "safe_mathml"]
