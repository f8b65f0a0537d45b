"""Benchmark of the HTML report: the size of its files, and how long headless Chromium takes to load them.

Budgets (issue 12): for about 10,000 claims (--scale 12 of the library) the index, the first page a reader
opens, is at most 1.5 MB and loads in under 2 s; the cards are on the problem pages.

    python bench/report_bench.py                          # runs the whole library first (slow), then measures
    python bench/report_bench.py --json reports/results.json   # measures the report of a saved run
    python bench/report_bench.py --json reports/results.json --scale 12   # the same claims 12 times
    python bench/report_bench.py --json old.json --math-from problems/    # the math as claim_math makes it now

It prints one JSON object, and exits 1 when a budget is exceeded. "load" is the wall time from
Page.navigate to the load event of the index (which waits for claims.js, the search index it loads),
"navigation" the page's own timing (performance.getEntriesByType("navigation")), median and worst of
--loads loads after one warm-up load, in a fresh headless browser (flags as in harness/report/browser.py).
"search_ms" is the time the index takes to filter every claim by a word; the largest problem page is
loaded too, and its formulas counted.
"""

from __future__ import annotations

import argparse
import copy
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from harness.report import write_html  # noqa: E402
from harness.report.browser import Browser, find_chromium  # noqa: E402

INDEX_BUDGET = 1.5 * 1024 * 1024
LOAD_BUDGET = 2.0


def library_report(workdir, jobs):
    results = Path(workdir) / "results.json"
    command = [sys.executable, "-m", "harness.cli", "run", "problems/", "--jobs", str(jobs), "--json", str(results)]
    print(f"running the library: {' '.join(command[1:])}", file=sys.stderr)
    subprocess.run(command, cwd=ROOT, stdout=subprocess.DEVNULL)  # exit 1 on a mismatch is still a report
    return json.loads(results.read_text(encoding="utf-8"))


def with_current_math(report, paths):
    """The report with each claim's math made again from its spec (claims matched by global id)."""
    from harness.language.spec import load_library
    from harness.report.mathml import claim_math

    problems, _ = load_library(paths)
    math = {claim.global_id: claim_math(claim) for problem in problems for claim in problem.claims}
    for claim in report["claims"]:
        claim["math"] = math.get(claim["id"], claim.get("math"))
    return report


def scaled(report, factor):
    """The report with every claim repeated `factor` times under new ids: what a bigger library would weigh."""
    if factor == 1:
        return report
    out = copy.deepcopy(report)
    claims = []
    for copy_index in range(factor):
        for claim in report["claims"]:
            claim = copy.deepcopy(claim)
            if copy_index:
                stem, rest = claim["id"].split("/", 1)
                claim["id"] = f"{stem}-copy{copy_index}/{rest}"
                claim["file"] = claim["file"].replace(".yaml", f"-copy{copy_index}.yaml")
                if claim.get("corrects"):
                    claim["corrects"] = claim["corrects"].replace(f"{stem}/", f"{stem}-copy{copy_index}/")
            claims.append(claim)
    out["claims"] = claims
    out.pop("summary", None)
    return out


def sizes(site):
    """Bytes of the index, of claims.js, of the largest problem page, and of everything."""
    pages = sorted((site / "problems").glob("*.html"), key=lambda p: p.stat().st_size)
    return {"index_bytes": (site / "index.html").stat().st_size,
            "claims_js_bytes": (site / "claims.js").stat().st_size,
            "pages": len(pages), "largest_page": pages[-1].name, "largest_page_bytes": pages[-1].stat().st_size,
            "total_bytes": sum(p.stat().st_size for p in site.rglob("*") if p.is_file())}


def timed_loads(page, url, loads):
    walls, navigations, interactive = [], [], []
    for _ in range(loads):
        walls.append(page.navigate(url))
        timing = page.evaluate("(e => [e.domInteractive, e.loadEventEnd])(performance.getEntriesByType('navigation')[0])")
        interactive.append(timing[0] / 1000)
        navigations.append(timing[1] / 1000)
    return walls, navigations, interactive


SEARCH = ("(() => { const s = document.getElementById('f-search'), t = performance.now(); s.value = 'lagrangian';"
          " s.dispatchEvent(new Event('input')); const ms = performance.now() - t; s.value = '';"
          " s.dispatchEvent(new Event('input')); return ms; })()")


def measure(site, loads):
    index, largest = (site / "index.html").resolve().as_uri(), max((site / "problems").glob("*.html"),
                                                                   key=lambda p: p.stat().st_size).resolve().as_uri()
    with Browser(width=1280, height=900) as browser:
        page = browser.open(index)  # warm-up
        walls, navigations, interactive = timed_loads(page, index, loads)
        claims = page.evaluate("document.getElementById('f-count').textContent")
        search_ms = page.evaluate(SEARCH)
        errors = page.console_errors()
        page_walls, _, _ = timed_loads(page, largest, loads)
        laid_out = page.evaluate("[...document.querySelectorAll('math')].filter(m => { const r = m.getBoundingClientRect();"
                                 " return r.width > 0 && r.height > 0; }).length")
        maths = page.evaluate("document.querySelectorAll('math').length")
        errors += page.console_errors()
    return {"load_median_s": round(statistics.median(walls), 3), "load_max_s": round(max(walls), 3),
            "navigation_median_s": round(statistics.median(navigations), 3),
            "dom_interactive_median_s": round(statistics.median(interactive), 3),
            "search_index": claims, "search_ms": round(search_ms, 1),
            "largest_page_load_median_s": round(statistics.median(page_walls), 3),
            "largest_page_math_elements": maths, "largest_page_math_laid_out": laid_out, "console_errors": errors}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", type=Path, help="a saved JSON report (default: run the whole library now)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--loads", type=int, default=5)
    parser.add_argument("--scale", type=int, default=1, help="repeat the claims this many times")
    parser.add_argument("--math-from", nargs="+", type=Path, metavar="PATH",
                        help="make each claim's math again from the specs under PATH (a report older than the math)")
    parser.add_argument("--out", type=Path, help="write the pages into this folder (default: a temporary one)")
    args = parser.parse_args(argv)
    if not find_chromium():
        sys.exit("no chromium: apt-get install -y chromium")
    with tempfile.TemporaryDirectory(prefix="claimcheck-bench-") as workdir:
        report = json.loads(args.json.read_text(encoding="utf-8")) if args.json else library_report(workdir, args.jobs)
        if args.math_from:
            report = with_current_math(report, args.math_from)
        report = scaled(report, args.scale)
        site = args.out or Path(workdir) / "html"
        start = time.perf_counter()
        write_html(site, report)
        render_seconds = time.perf_counter() - start
        result = {"claims": len(report["claims"]), "scale": args.scale, **sizes(site),
                  "render_s": round(render_seconds, 3), **measure(site, args.loads)}
    result["index_megabytes"] = round(result["index_bytes"] / 1024 / 1024, 3)
    result["size_ok"] = result["index_bytes"] <= INDEX_BUDGET
    result["load_ok"] = result["load_median_s"] < LOAD_BUDGET
    print(json.dumps(result, indent=1))
    return 0 if result["size_ok"] and result["load_ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
