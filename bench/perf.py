"""The user's loop, measured: a cold run of the library, a warm rerun, and a rerun after editing one file.

    python bench/perf.py [--library problems] [--jobs 2]

In one run on one machine (ratios, not absolute times, are the result: these machines are shared):
  (a) cold: the README's main command on a copy of the library, with an empty verdict cache;
  (b) warm: the same command again, every claim in the cache;
  (c) edited: one file edited (a symbol declared that no claim uses: every claim of that file has a new
      key, no claim of another file has), then the same command.
  (d) naive: on a seeded sample of the library's identity and derivation claims that hold, the baseline a
      user would write, SymPy's simplify(lhs - rhs) == 0 for every pair the kind compares (no sampling, no
      second CAS), one forked process per claim with the same timeout; against claimcheck on the same
      claims, one job, no cache.
It prints each wall time, the claims checked (not taken from the cache) and the ratios to the cold run,
and exits 1 if the reports of (a) and (b) differ in anything but timings and the cache flag, or if (c)
checked any claim outside the edited file. --naive-only runs (d) alone.

  (e) refutation: the median worker time (each record's seconds) of a refuted claim, over the library's
      errata (from the cold run of (a)) and over single-slip variants of a seeded sample of the library's
      claims that hold (harness.audit.mutation: one slip each, checked as a user's claim is, counterexample
      shrunk), one job, no cache. --refutation-only runs (e) alone.

  (f) against REV (--against REV, e.g. the commit issue 11 was measured on): REV's own README command,
      `run problems --jobs N`, cold, on REV's own library in a git worktree of REV (its code, its claims:
      an older harness cannot read today's specs), beside (a); the ratio of the wall times, and of the
      times per claim.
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


def cold_run_at(revision, scratch, jobs):
    """(wall seconds, claims) of REV's own library checked by REV's own code, in a worktree of REV."""
    tree = scratch / "against"
    subprocess.run(["git", "worktree", "add", "--detach", str(tree), revision], cwd=ROOT, check=True,
                   capture_output=True)
    try:
        report = scratch / "against.json"
        command = [sys.executable, "-m", "harness.cli", "run", "problems", "--jobs", str(jobs), "--json", str(report)]
        start = time.perf_counter()  # `python -m` from the worktree imports the worktree's harness and checks
        done = subprocess.run(command, capture_output=True, text=True, cwd=tree, check=False)
        seconds = time.perf_counter() - start
        if done.returncode not in (0, 1):
            sys.exit(f"the run at {revision} failed (exit {done.returncode}):\n{done.stderr[-2000:]}")
        return seconds, len(json.loads(report.read_text())["claims"])
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT, capture_output=True, check=False)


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
    # In a file that declares dimensions, every name declares one.
    unused = {"real": True, "dimension": 1} if document.get("dimensions") else "real"
    document.setdefault("symbols", {})["zz_bench_unused"] = unused
    path.write_text(yaml.safe_dump(document, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return path


class CapturingEngine:
    """Stands in for the engine: records the pairs a kind compares, decides nothing."""

    def __init__(self):
        self.pairs = []

    def compare(self, comparisons, what="part"):
        from harness.language.verdicts import Outcome, Verdict
        self.pairs.extend(pair for c in comparisons for pair in c.pairs)
        return Outcome(Verdict.INCONCLUSIVE, "captured")

    def jet(self, expr):
        return expr


def naive_proves(claim):
    """The baseline: simplify(lhs - rhs) == 0 for every pair of the claim (in the calling process)."""
    import dataclasses

    import sympy as sp

    from harness.language.jet import evaluate_all
    from harness.language.kinds import all_kinds
    claim = dataclasses.replace(claim, fields=evaluate_all(claim.fields), where=evaluate_all(claim.where))
    engine = CapturingEngine()
    all_kinds()[claim.kind].check(claim, engine)
    return all(sp.simplify(lhs - rhs) == 0 for lhs, rhs in engine.pairs)


def _naive_worker(connection, claim):
    try:
        connection.send(naive_proves(claim))
    except Exception:  # the baseline failing on a claim proves nothing
        connection.send(False)


def naive_run(claims, timeout):
    """(wall seconds, claims proved) of the baseline, a forked process per claim, cut at the timeout."""
    import multiprocessing
    context = multiprocessing.get_context("fork")
    proved, start = 0, time.perf_counter()
    for claim in claims:
        receiver, sender = context.Pipe(duplex=False)
        process = context.Process(target=_naive_worker, args=(sender, claim), daemon=True)
        process.start()
        sender.close()
        if receiver.poll(timeout):
            try:
                proved += bool(receiver.recv())
            except EOFError:
                pass
        process.kill()
        process.join()
    return time.perf_counter() - start, proved


def naive_comparison(library, size, timeout):
    """Part (d): claimcheck against the baseline on the same seeded sample of claims."""
    import random

    from harness.language.spec import load_library
    from harness.runner import run_claims
    from harness.settings import Settings
    problems, errors = load_library([library])
    if errors:
        sys.exit(f"the library has spec errors: {errors[0]}")
    pool = [c for p in problems for c in p.claims if c.kind in ("identity", "derivation") and c.expect]
    sample = random.Random(0).sample(pool, min(size, len(pool)))
    naive_s, naive_proved = naive_run(sample, timeout)
    start = time.perf_counter()
    results = run_claims(sample, Settings(timeout=timeout), jobs=1)
    ours_s = time.perf_counter() - start
    ours_proved = sum(r["verdict"] == "proved" for r in results)
    ours_refuted = sum(r["verdict"] == "refuted" for r in results)
    print(f"naive baseline on {len(sample)} identity/derivation claims (seed 0): {naive_s:.1f} s, {naive_proved} proved")
    print(f"claimcheck on the same claims, one job:        {ours_s:.1f} s, {ours_proved} proved, "
          f"{ours_refuted} refuted")
    print(f"claimcheck / naive: {ours_s / naive_s:.2f}")


def slip_refutations(library, size):
    """Part (e), its variants: (the worker seconds of each refuted variant, variants checked)."""
    import random

    from harness.audit.mutation import mutants_of
    from harness.language.spec import load_library
    from harness.runner import run_claims
    from harness.settings import Settings
    problems, _ = load_library([library])
    pool = [c for p in problems for c in p.claims if c.expect]
    variants = []
    for claim in random.Random(0).sample(pool, min(size, len(pool))):
        found, _ = mutants_of(claim, seed=0, per_claim=1)
        variants.extend(m.claim for m in found)
    results = run_claims(variants, Settings(), jobs=1)
    return [r["seconds"] for r in results if r["verdict"] == "refuted"], len(variants)


def refutation_times(errata_seconds, library, size):
    import statistics
    slips, checked = slip_refutations(library, size)
    print(f"median refuted claim: errata {statistics.median(errata_seconds):.3f} s over {len(errata_seconds)}; "
          f"single-slip variants {statistics.median(slips):.3f} s over {len(slips)} refuted of {checked} checked")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, default=ROOT / "problems")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--naive", type=int, default=125, metavar="N", help="claims in the sample of (d)")
    parser.add_argument("--naive-only", action="store_true", help="run (d) only")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per claim in (d)")
    parser.add_argument("--slips", type=int, default=300, metavar="N", help="claims whose one slip (e) checks")
    parser.add_argument("--refutation-only", action="store_true", help="run (e) alone (errata from a quick run)")
    parser.add_argument("--against", metavar="REV", help="(f): also the cold run of REV's own library at REV")
    parser.add_argument("--cold-json", type=Path, metavar="PATH", help="keep the cold run's JSON report here")
    args = parser.parse_args()
    sys.path.insert(0, str(ROOT))
    if args.refutation_only:
        from harness.language.spec import load_library
        from harness.runner import run_claims
        from harness.settings import Settings
        problems, _ = load_library([args.library])
        errata = run_claims([c for p in problems for c in p.claims if not c.expect], Settings(), jobs=1)
        refutation_times([r["seconds"] for r in errata if r["verdict"] == "refuted"], args.library, args.slips)
        return
    naive_comparison(args.library, args.naive, args.timeout)
    if args.naive_only:
        return
    with tempfile.TemporaryDirectory(prefix="claimcheck-perf-") as scratch:
        scratch = Path(scratch)
        library, cache_dir = scratch / "problems", scratch / "cache"
        shutil.copytree(args.library, library)
        cold_s, cold = timed_run(library, cache_dir, scratch / "cold.json", args.jobs)
        if args.cold_json:
            shutil.copyfile(scratch / "cold.json", args.cold_json)
        warm_s, warm = timed_run(library, cache_dir, scratch / "warm.json", args.jobs)
        edited = edit_one_file(library)
        edited_s, after = timed_run(library, cache_dir, scratch / "edited.json", args.jobs)
        if args.against:
            against_s, against_n = cold_run_at(args.against, scratch, args.jobs)
    checked = lambda report: [c for c in report["claims"] if not c["cached"]]
    outside = [c["id"] for c in checked(after) if Path(c["file"]).name != edited.name]
    inside = [c for c in after["claims"] if Path(c["file"]).name == edited.name]
    rows = [("cold", cold_s, len(checked(cold))), ("warm", warm_s, len(checked(warm))),
            (f"edited {edited.name}", edited_s, len(checked(after)))]
    print(f"{len(cold['claims'])} claims, --jobs {args.jobs}, mismatches of the cold run: "
          f"{cold['summary']['mismatches']}")
    for name, seconds, count in rows:
        print(f"{name:40s} {seconds:8.1f} s  {count:4d} checked  {seconds / cold_s:6.3f} x cold")
    if args.against:
        n = len(cold["claims"])
        print(f"cold at {args.against} ({against_n} claims, its own library) {against_s:8.1f} s; this commit / "
              f"{args.against}: {cold_s / against_s:.3f} (per claim {cold_s / n / (against_s / against_n):.3f})")
    refutation_times([c["seconds"] for c in cold["claims"] if not c["expect"] and c["verdict"] == "refuted"],
                     args.library, args.slips)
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
