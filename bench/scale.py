"""How claimcheck scales (issue 12): the synthetic library of bench/synth.py, run at several sizes.

    python bench/scale.py --scale 10 --out /tmp/synth10 --mutation mut.json --expected results.json
    python bench/scale.py --scale 10 --out /tmp/synth10 --steps 1,2 ...      # in parts: the same --out and options
    python bench/scale.py --scale 10 --out /tmp/synth10 --steps 10 ...       # ... then the largest

It writes the synthetic library of --scale copies into --out (once: a later call with the same library options
reuses it), then, for each step k of --steps, runs `claimcheck run copy-1 .. copy-k --jobs J --no-cache --json`
(executor local) and times it; at the largest step of --scale it also runs it with `--executor dask` (a
LocalCluster of J workers), and renders the HTML report of the local run and measures its index in headless
Chromium (bench/report_bench.py). Each run's verdicts are compared with the library's expected.json.

The measurements are kept in OUT/scale.json (a run in parts adds to them; rebuilding the library drops them),
and the table of every measured step is printed: claims, wall seconds, claims per second, seconds per claim
relative to the smallest local step, and whether every verdict is the expected one. The growth of the time
with the size is the exponent b of wall ~ claims^b fitted over the local steps: linear or better is b <= 1.05
(a margin for a shared machine's noise). Exit 1 when any verdict measured is not the expected one.

Options after the library's: --backend, --samples, --timeout and --run-seed are passed to `claimcheck run`.
A 10x run of the library takes hours on 2 CPUs: the progress of `claimcheck run` is shown as it goes. In parts,
with the same --out and options: `--steps 1,10 --no-dask --no-html`, then `--steps 10 --no-local` (the Dask
run and the HTML report's measure), each about 1.5-2 h on 2 CPUs.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
import time
from pathlib import Path

BENCH = Path(__file__).resolve().parent
sys.path.insert(0, str(BENCH))
sys.path.insert(0, str(BENCH.parent))

import synth

HOLDS = ("proved", "numeric")
LINEAR = 1.05


def log(line):
    print(f"[scale {time.strftime('%H:%M:%S')}] {line}", file=sys.stderr, flush=True)


def library(args):
    """The synthetic library in args.out: reused when its manifest has these options, else written again."""
    params = {"library": [str(p) for p in args.library], "scale": args.scale, "seed": args.seed,
              "mutation": [str(p) for p in args.mutation], "expected": str(args.expected) if args.expected else None,
              "slips": args.slips, "dimension_kills": args.dimension_kills, "rename": True, "reorder": True,
              "rescale": True}
    manifest_path = args.out / "manifest.json"
    if manifest_path.is_file():
        manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
        if manifest.get("params") == params and all((args.out / f"copy-{k}").is_dir() for k in range(1, args.scale + 1)):
            log(f"reusing the synthetic library in {args.out} ({manifest['claims']} claims)")
            return manifest
    log(f"writing the synthetic library of {args.scale} copies into {args.out}")
    manifest = synth.build(args.library, args.out, args.scale, seed=args.seed, mutation=args.mutation,
                           expected=args.expected, slips=args.slips, dimension_kills=args.dimension_kills, log=log)
    for stale in (args.out / "runs", args.out / "html"):
        shutil.rmtree(stale, ignore_errors=True)
    (args.out / "scale.json").unlink(missing_ok=True)
    log(f"{manifest['claims']} claims ({manifest['errata_slips']} slips) in {manifest['seconds']} s")
    return manifest


def run_options(args):
    options = []
    for flag, value in (("--backend", args.backend), ("--samples", args.samples), ("--timeout", args.timeout),
                        ("--seed", args.run_seed)):
        if value is not None:
            options += [flag, str(value)]
    return options


def compare(report, expected):
    """(claims, [(id, expected, got)] of the claims whose verdict is not the expected one, the run's mismatches)."""
    got = {c["id"]: c["verdict"] for c in report["claims"]}
    wrong = []
    for claim_id, verdict in got.items():
        want = expected.get(claim_id)
        if want is None or not (verdict == want or (want == synth.HOLDS and verdict in HOLDS)):
            wrong.append((claim_id, want, verdict))
    mismatches = (report.get("summary") or {}).get("mismatches")
    return len(got), wrong, mismatches


def measure_run(args, manifest, executor, k, expected):
    """Run copies 1..k with the executor; the row of the table."""
    runs = args.out / "runs"
    runs.mkdir(exist_ok=True)
    results = runs / f"{executor}-{k}.json"
    paths = [str(args.out / f"copy-{i}") for i in range(1, k + 1)]
    command = [sys.executable, "-m", "harness.cli", "--no-color", "run", *paths, "--jobs", str(args.jobs),
               "--no-cache", "--json", str(results), "--executor", executor, *run_options(args)]
    log(f"{executor}, {k} cop{'y' if k == 1 else 'ies'}: claimcheck run copy-1..copy-{k} "
        f"{' '.join(command[5 + k:])}")
    start = time.perf_counter()
    with open(runs / f"{executor}-{k}.out", "w", encoding="utf-8") as out:
        # cwd: the synthetic library's folder, so that no project's [tool.claimcheck] table adds reports
        done = subprocess.run(command, cwd=args.out, stdout=out, check=False)
    seconds = time.perf_counter() - start
    if done.returncode not in (0, 1) or not results.is_file():
        log(f"claimcheck run exited {done.returncode} without a report (see {runs / f'{executor}-{k}.out'})")
        return {"executor": executor, "copies": k, "claims": None, "seconds": round(seconds, 2), "exit": done.returncode,
                "unexpected": None, "mismatches": None, "options": run_options(args)}
    report = json.loads(results.read_text(encoding="utf-8"))
    claims, wrong, mismatches = compare(report, expected)
    stems = {Path(f).stem for f in manifest["files"] if int(f.split("/", 1)[0].removeprefix("copy-")) <= k}
    want = sum(1 for claim_id in expected if claim_id.split("/", 1)[0] in stems)
    row = {"executor": executor, "copies": k, "claims": claims, "expected_claims": want, "seconds": round(seconds, 2),
           "exit": done.returncode, "unexpected": len(wrong) + max(0, want - claims), "mismatches": mismatches,
           "examples": [f"{i}: expected {w}, got {g}" for i, w, g in wrong[:10]], "options": run_options(args),
           "report": str(results)}
    log(f"{executor}, {k} cop{'y' if k == 1 else 'ies'}: {claims} claims in {seconds:.1f} s ({claims / seconds:.2f}/s), "
        f"{row['unexpected']} verdict(s) not as expected, {mismatches} mismatch(es)")
    return row


def measure_html(args, k, loads):
    """The HTML report of the local run of k copies: its index's size and load time in headless Chromium."""
    import report_bench
    results = args.out / "runs" / f"local-{k}.json"
    if not results.is_file():
        return {"skipped": f"no local run of {k} copies"}
    if not report_bench.find_chromium():
        return {"skipped": "no chromium (apt-get install -y chromium)"}
    site = args.out / "html" / f"local-{k}"
    shutil.rmtree(site, ignore_errors=True)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "harness.cli", "report", str(results), "--html", str(site)], cwd=args.out,
                   stdout=subprocess.DEVNULL, check=False)
    if not (site / "index.html").is_file():
        return {"skipped": f"claimcheck report wrote no {site / 'index.html'}"}
    result = {"copies": k, "render_s": round(time.perf_counter() - start, 2), **report_bench.sizes(site),
              **report_bench.measure(site, loads)}
    result["index_megabytes"] = round(result["index_bytes"] / 1024 / 1024, 3)
    result["size_ok"] = result["index_bytes"] <= report_bench.INDEX_BUDGET
    result["load_ok"] = result["load_median_s"] < report_bench.LOAD_BUDGET
    log(f"HTML of {k} copies: index {result['index_megabytes']} MB, loaded in {result['load_median_s']} s median")
    return result


def growth(rows):
    """The exponent b of seconds ~ claims^b, least squares over the local rows (None with fewer than two sizes)."""
    points = [(math.log(r["claims"]), math.log(r["seconds"])) for r in rows
              if r["executor"] == "local" and r.get("claims") and r["seconds"] > 0]
    if len({x for x, _ in points}) < 2:
        return None
    mx, my = sum(x for x, _ in points) / len(points), sum(y for _, y in points) / len(points)
    return sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x, _ in points)


def table(rows):
    local = sorted((r for r in rows if r["executor"] == "local" and r.get("claims")), key=lambda r: r["copies"])
    base = local[0]["seconds"] / local[0]["claims"] if local else None
    lines = [f"{'executor':<8} {'copies':>6} {'claims':>7} {'wall s':>9} {'claims/s':>9} {'s/claim vs ' + (str(local[0]['copies']) + 'x' if local else '-'):>14}  verdicts"]
    for r in sorted(rows, key=lambda r: (r["copies"], r["executor"] != "local")):
        if not r.get("claims"):
            lines.append(f"{r['executor']:<8} {r['copies']:>6} {'-':>7} {r['seconds']:>9.1f} {'-':>9} {'-':>14}  "
                         f"no report (exit {r['exit']})")
            continue
        rel = (r["seconds"] / r["claims"]) / base if base else float("nan")
        verdicts = "all as expected" if r["unexpected"] == 0 else f"{r['unexpected']} NOT as expected"
        lines.append(f"{r['executor']:<8} {r['copies']:>6} {r['claims']:>7} {r['seconds']:>9.1f} "
                     f"{r['claims'] / r['seconds']:>9.2f} {rel:>14.3f}  {verdicts} ({r['mismatches']} mismatches)")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", type=int, default=10, help="copies of the library (default 10)")
    parser.add_argument("--out", type=Path, default=Path("/tmp/claimcheck-synth"), help="the synthetic library's folder")
    parser.add_argument("--steps", help="comma-separated numbers of copies to run (default 1,2,5,10 within --scale)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--library", nargs="+", type=Path, default=[synth.ROOT / "problems"])
    parser.add_argument("--mutation", action="append", type=Path, default=[], help="mutation report(s) for the slips")
    parser.add_argument("--expected", type=Path, help="the JSON report of a run of the real library")
    parser.add_argument("--seed", type=int, default=0, help="the seed of the synthetic library")
    parser.add_argument("--slips", type=float, default=0.1)
    parser.add_argument("--dimension-kills", action="store_true")
    parser.add_argument("--no-dask", dest="dask", action="store_false", help="skip the run on a Dask LocalCluster")
    parser.add_argument("--no-local", dest="local", action="store_false",
                        help="skip the local runs of --steps (with --steps 10: the Dask run alone, for a session of its own)")
    parser.add_argument("--no-html", dest="html", action="store_false", help="skip the HTML report's measure")
    parser.add_argument("--loads", type=int, default=5, help="loads of the HTML index measured")
    parser.add_argument("--backend", choices=("sympy", "maxima", "both"))
    parser.add_argument("--samples", type=int)
    parser.add_argument("--timeout", type=float)
    parser.add_argument("--run-seed", type=int, help="--seed of claimcheck run")
    args = parser.parse_args(argv)
    steps = sorted({int(s) for s in args.steps.split(",")}) if args.steps else [s for s in (1, 2, 5, 10)
                                                                              if s <= args.scale] or [args.scale]
    if args.scale < 1 or any(not 1 <= s <= args.scale for s in steps):
        parser.error("each step is a number of copies, 1 to --scale")
    manifest = library(args)
    expected = json.loads((args.out / "expected.json").read_text(encoding="utf-8"))
    state_path = args.out / "scale.json"
    state = json.loads(state_path.read_text(encoding="utf-8")) if state_path.is_file() else {"rows": [], "html": None}

    def keep(row):
        state["rows"] = [r for r in state["rows"] if (r["executor"], r["copies"], r["options"]) !=
                         (row["executor"], row["copies"], row["options"])] + [row]
        state_path.write_text(json.dumps(state, indent=1), encoding="utf-8")

    for k in steps if args.local else ():
        keep(measure_run(args, manifest, "local", k, expected))
    if args.scale in steps and args.dask:
        try:
            import distributed  # noqa: F401
        except ImportError:
            log("no dask: pip install 'claimcheck[dask]'; the Dask run is skipped")
        else:
            keep(measure_run(args, manifest, "dask", args.scale, expected))
    if args.scale in steps and args.html:
        state["html"] = measure_html(args, args.scale, args.loads)
        state_path.write_text(json.dumps(state, indent=1), encoding="utf-8")
    rows = [r for r in state["rows"] if r["options"] == run_options(args)]
    b = growth(rows)
    state["summary"] = {"library_claims": manifest["claims"], "real_claims": manifest["real_claims"],
                        "slips": manifest["errata_slips"], "jobs": args.jobs, "options": run_options(args),
                        "growth_exponent": round(b, 3) if b is not None else None,
                        "linear_or_better": None if b is None else b <= LINEAR,
                        "all_as_expected": all(r.get("unexpected") == 0 for r in rows)}
    state_path.write_text(json.dumps(state, indent=1), encoding="utf-8")
    print(f"synthetic library: {manifest['claims']} claims in {args.scale} copies of {manifest['real_claims']} "
          f"({manifest['errata_slips']} synthetic slips), {args.out}; jobs {args.jobs}; "
          f"options {' '.join(run_options(args)) or '(defaults)'}")
    print(table(rows))
    if b is not None:
        print(f"growth: wall ~ claims^{b:.3f} over the local steps: "
              f"{'linear or better' if b <= LINEAR else 'WORSE than linear'} (linear or better: b <= {LINEAR})")
    if state.get("html") and "skipped" not in state["html"]:
        h = state["html"]
        print(f"HTML report of {h['copies']} copies: index {h['index_megabytes']} MB (budget 1.5 MB), loaded in "
              f"{h['load_median_s']} s median, {h['load_max_s']} s worst of {args.loads} (budget 2 s); claims.js "
              f"{h['claims_js_bytes'] / 1024 / 1024:.2f} MB; {h['pages']} problem pages, the largest "
              f"{h['largest_page_bytes'] // 1024} KB; search {h['search_ms']} ms")
    elif state.get("html"):
        print(f"HTML report: skipped ({state['html']['skipped']})")
    for r in rows:
        for example in r.get("examples") or []:
            print(f"  {r['executor']} {r['copies']}x: {example}")
    print(f"measurements: {state_path}")
    return 0 if state["summary"]["all_as_expected"] else 1


if __name__ == "__main__":
    sys.exit(main())
