"""Benchmark of the HTML report: its size, and how long headless Chromium takes to load it.

Budgets (issue 5): the report of the full library stays under 5 MB and opens in under 2 s.

    python bench/report_bench.py                          # runs the whole library first (slow), then measures
    python bench/report_bench.py --json reports/results.json   # measures the report of a saved run
    python bench/report_bench.py --json reports/results.json --scale 4   # the same claims 4 times: headroom

It prints one JSON object, and exits 1 when a budget is exceeded. "load" is the
wall time from Page.navigate to the load event, and "navigation" the page's own
timing (performance.getEntriesByType("navigation")): parse, style and layout of
the whole page, median and worst of --loads loads after one warm-up load, in a
fresh headless browser (flags as in harness/report/browser.py).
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

from harness.report import render_html  # noqa: E402
from harness.report.browser import Browser, find_chromium  # noqa: E402

SIZE_BUDGET = 5 * 1024 * 1024
LOAD_BUDGET = 2.0


def library_report(workdir, jobs):
    results = Path(workdir) / "results.json"
    command = [sys.executable, "-m", "harness.cli", "run", "problems/", "--jobs", str(jobs), "--json", str(results)]
    print(f"running the library: {' '.join(command[1:])}", file=sys.stderr)
    subprocess.run(command, cwd=ROOT, stdout=subprocess.DEVNULL)  # exit 1 on a mismatch is still a report
    return json.loads(results.read_text(encoding="utf-8"))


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


def measure(html_path, loads):
    url = Path(html_path).resolve().as_uri()
    with Browser(width=1280, height=900) as browser:
        page = browser.open(url)  # warm-up
        walls, navigations, interactive = [], [], []
        for _ in range(loads):
            walls.append(page.navigate(url))
            timing = page.evaluate("(e => [e.domInteractive, e.loadEventEnd])(performance.getEntriesByType('navigation')[0])")
            interactive.append(timing[0] / 1000)
            navigations.append(timing[1] / 1000)
        laid_out = page.evaluate("[...document.querySelectorAll('math')].filter(m => { const r = m.getBoundingClientRect();"
                                 " return r.width > 0 && r.height > 0; }).length")
        maths = page.evaluate("document.querySelectorAll('math').length")
        cards = page.evaluate("document.querySelectorAll('article.card').length")
        errors = page.console_errors()
    return {"load_median_s": round(statistics.median(walls), 3), "load_max_s": round(max(walls), 3),
            "navigation_median_s": round(statistics.median(navigations), 3),
            "dom_interactive_median_s": round(statistics.median(interactive), 3),
            "cards": cards, "math_elements": maths, "math_laid_out": laid_out, "console_errors": errors}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", type=Path, help="a saved JSON report (default: run the whole library now)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--loads", type=int, default=5)
    parser.add_argument("--scale", type=int, default=1, help="repeat the claims this many times")
    parser.add_argument("--out", type=Path, help="also write the page here")
    args = parser.parse_args(argv)
    if not find_chromium():
        sys.exit("no chromium: apt-get install -y chromium")
    with tempfile.TemporaryDirectory(prefix="claimcheck-bench-") as workdir:
        report = json.loads(args.json.read_text(encoding="utf-8")) if args.json else library_report(workdir, args.jobs)
        report = scaled(report, args.scale)
        start = time.perf_counter()
        html = render_html(report)
        render_seconds = time.perf_counter() - start
        page = args.out or Path(workdir) / "index.html"
        page.parent.mkdir(parents=True, exist_ok=True)
        page.write_text(html, encoding="utf-8")
        size = page.stat().st_size
        result = {"claims": len(report["claims"]), "scale": args.scale, "bytes": size,
                  "megabytes": round(size / 1024 / 1024, 3), "render_s": round(render_seconds, 3),
                  **measure(page, args.loads)}
    result["size_ok"] = size < SIZE_BUDGET
    result["load_ok"] = result["load_median_s"] < LOAD_BUDGET
    print(json.dumps(result, indent=1))
    return 0 if result["size_ok"] and result["load_ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
