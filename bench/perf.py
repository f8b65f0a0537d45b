"""The user's loop, measured: a cold run of the library, a warm rerun, and a rerun after editing one file.

    python bench/perf.py [--library problems] [--jobs 2]

In one run on one machine (ratios, not absolute times, are the result: these machines are shared):
  (a) cold: the README's main command on a copy of the library, with an empty verdict cache;
  (b) warm: the same command again, every claim in the cache;
  (c) edited: one file edited (a symbol declared that no claim uses: every claim of that file has a new
      key, no claim of another file has), then the same command.
It prints each wall time, the claims checked (not taken from the cache) and the ratios to the cold run,
and exits 1 if the reports of (a) and (b) differ in anything but timings and the cache flag, or if (c)
checked any claim outside the edited file.

Issue 11's other figures (the cold run against an older commit, the naive simplify baseline, the median
refutation time) are not measured here yet.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def timed_run(library, cache_dir, report, jobs):
    command = [sys.executable, "-m", "harness.cli", "run", str(library), "--jobs", str(jobs),
               "--cache-dir", str(cache_dir), "--json", str(report)]
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)
    seconds = time.perf_counter() - start
    if done.returncode not in (0, 1):
        sys.exit(f"the run failed (exit {done.returncode}):\n{done.stderr[-2000:]}")
    return seconds, json.loads(Path(report).read_text())


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if k not in ("seconds", "cached")}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def edit_one_file(library):
    """Declare an unused symbol in the library's first file (in order); its path."""
    path = sorted(library.rglob("*.yaml"))[0]
    document = yaml.safe_load(path.read_text(encoding="utf-8"))
    document.setdefault("symbols", {})["zz_bench_unused"] = "real"
    path.write_text(yaml.safe_dump(document, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, default=ROOT / "problems")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="claimcheck-perf-") as scratch:
        scratch = Path(scratch)
        library, cache_dir = scratch / "problems", scratch / "cache"
        shutil.copytree(args.library, library)
        cold_s, cold = timed_run(library, cache_dir, scratch / "cold.json", args.jobs)
        warm_s, warm = timed_run(library, cache_dir, scratch / "warm.json", args.jobs)
        edited = edit_one_file(library)
        edited_s, after = timed_run(library, cache_dir, scratch / "edited.json", args.jobs)
    checked = lambda report: [c for c in report["claims"] if not c["cached"]]
    outside = [c["id"] for c in checked(after) if Path(c["file"]).name != edited.name]
    inside = [c for c in after["claims"] if Path(c["file"]).name == edited.name]
    rows = [("cold", cold_s, len(checked(cold))), ("warm", warm_s, len(checked(warm))),
            (f"edited {edited.name}", edited_s, len(checked(after)))]
    print(f"{len(cold['claims'])} claims, --jobs {args.jobs}, mismatches of the cold run: "
          f"{cold['summary']['mismatches']}")
    for name, seconds, count in rows:
        print(f"{name:40s} {seconds:8.1f} s  {count:4d} checked  {seconds / cold_s:6.3f} x cold")
    failures = []
    if without_timing(warm) != without_timing(cold):
        failures.append("the warm report differs from the cold one")
    if outside or len(checked(after)) != len(inside):
        failures.append(f"the edited run checked claims outside {edited.name} or missed some of it: {outside[:5]}")
    for failure in failures:
        print(f"FAIL: {failure}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
