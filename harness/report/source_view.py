"""The source view of a text's coverage: the source text, each line coloured by its status, each claimed
passage linked to its claims' cards in the HTML report.

It renders the plain dict that `claimcheck coverage --json` writes (harness/audit/coverage.py makes it);
it never imports the audit layer.

    source_page(coverage, pages=None) -> str        # the page, source.html
    write_source_page(directory, coverage, pages=None) -> Path

pages maps a problem file's stem to its page in the HTML report, relative to the folder of source.html;
by default the report's own layout (problems/<stem>.html, html._page_names), so that a source.html written
into the report's folder links to its cards (PAGE.html#<global id>). The page loads nothing and runs one
script of its own (the filter), allowed by its hash: it works from file://.
"""

from __future__ import annotations

from pathlib import Path
from urllib.parse import quote

from harness.report.html import COLORS, VERDICTS, _page_names, _render
from harness.report.json_report import write_atomic

STATUSES = ("claimed", "unchecked", "uncovered")
MAX_CHIPS = 6  # claim links shown on one line; the others are counted


# The page's one script: the filter "uncovered displayed results only" and its count.
SCRIPT = """(function () {
  "use strict";
  var box = document.getElementById("only-open"), count = document.getElementById("open-count");
  function apply() {
    document.body.classList.toggle("only-open", box.checked);
    count.textContent = box.checked ? document.querySelectorAll("#source .ln.open-result").length + " lines of uncovered displayed results" : "";
  }
  box.addEventListener("change", apply);
  apply();
})();
"""


def _chip(entry, pages):
    stem, claim = entry["stem"], entry["id"].split("/", 1)[-1]
    page = pages.get(stem)
    href = None
    if page is not None:
        href = f"{page}#{quote(entry['id'], safe='/')}" if entry["kind"] == "claim" else page
    how = entry.get("how", "")
    score = entry.get("score")
    title = f"{entry['id']} ({how}{f', {score:.0f}%' if isinstance(score, (int, float)) else ''}): {entry['text']}"
    if entry.get("reason"):
        title += f" (unchecked: {entry['reason']})"
    return {"label": claim, "href": href, "title": title, "kind": entry["kind"]}


def _heading(region, pages):
    stems = region.get("stems") or []
    shares = region.get("lines", {}).get("percent", {})
    return {"label": f"{region.get('problem')}", "page": region.get("page"),
            "links": [{"stem": s, "href": pages.get(s)} for s in stems],
            "shares": [(s, shares.get(s, 0)) for s in STATUSES],
            "results": region.get("displays", {}).get("uncovered", 0)}


def _rows(coverage, pages):
    entries, regions, displays = coverage.get("entries") or [], coverage.get("problems") or [], coverage.get("displays") or []
    uncovered = {k for k, d in enumerate(displays) if d.get("result") and d.get("status") == "uncovered"}
    rows, region = [], None
    for line in coverage.get("lines") or []:
        if line.get("region") != region:
            region = line.get("region")
            if region is not None and 0 <= region < len(regions):
                rows.append({"heading": _heading(regions[region], pages)})
        starting = [entries[k] for k in line.get("entries") or []
                    if any(span[0] == line["n"] for span in entries[k].get("spans") or [])]
        chips = [_chip(e, pages) for e in starting]
        display = line.get("display")
        classes = [line.get("status", "uncovered")]
        if display is not None:
            classes.append("display")
            if display in uncovered:
                classes.append("open-result")
        rows.append({"n": line["n"], "text": line.get("text", ""), "classes": " ".join(classes),
                     "chips": chips[:MAX_CHIPS], "more": max(0, len(chips) - MAX_CHIPS)})
    return rows


def _legend(coverage):
    total = coverage.get("total") or {}
    return [{"what": what, "label": label, "total": (total.get(what) or {}).get("total", 0),
             "counts": [(s, (total.get(what) or {}).get(s, 0), ((total.get(what) or {}).get("percent") or {}).get(s, 0))
                        for s in STATUSES]}
            for what, label in (("lines", "lines"), ("displays", "displayed equations"))]


def source_page(coverage, pages=None) -> str:
    """The source view of a coverage dict, as a string. pages: {stem: href of its problem page} (see above)."""
    stems = sorted({s for p in coverage.get("problems") or [] for s in p.get("stems") or []}
                   | {e["stem"] for e in coverage.get("entries") or []})
    pages = dict(_page_names(stems)) if pages is None else dict(pages)
    values = {"title": "claimcheck text coverage", "verdicts": VERDICTS, "colors": COLORS,
              "report_version": coverage.get("version"), "source": Path(str(coverage.get("source", ""))).name,
              "legend": _legend(coverage), "chapters": coverage.get("chapters") or [], "statuses": STATUSES,
              "rows": _rows(coverage, pages), "results": coverage.get("uncovered_results") or [],
              "unaligned": len(coverage.get("unaligned") or [])}
    return _render("source.html.j2", values, SCRIPT)


def write_source_page(directory, coverage, pages=None) -> Path:
    """Write source.html into DIRECTORY (whole or not at all); returns its path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "source.html"
    write_atomic(path, source_page(coverage, pages).encode("utf-8", "backslashreplace"))
    return path


__all__ = ["source_page", "write_source_page"]
