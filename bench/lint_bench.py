"""How long `claimcheck lint` of one file takes, beside the floor it cannot beat (starting Python and
importing SymPy, which the parser builds its expressions with), in one run on one machine.

    python bench/lint_bench.py [FILE] [--runs N] [--baseline DIR]

--baseline DIR: also time the lint of a checkout of another commit (e.g. `git worktree add /tmp/old 9c136b8`),
so that the two are compared in the same run. Prints medians of wall time and their ratios.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_FILE = "problems/goldstein/ch09/9.2-phase-space-rotation.yaml"


def median_seconds(command, cwd, runs):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, cwd=cwd, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file", nargs="?", default=DEFAULT_FILE)
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--baseline", type=Path, help="a checkout of another commit to compare with")
    args = parser.parse_args()
    lint = [sys.executable, "-m", "harness.cli", "lint", args.file]
    rows = {"python + import sympy": median_seconds([sys.executable, "-c", "import sympy"], ROOT, args.runs),
            "claimcheck lint (this checkout)": median_seconds(lint, ROOT, args.runs)}
    if args.baseline:
        rows["claimcheck lint (baseline)"] = median_seconds(lint, args.baseline, args.runs)
    floor = rows["python + import sympy"]
    for name, seconds in rows.items():
        print(f"{name:34s} {seconds:6.3f} s   {seconds / floor:5.2f} x the floor")
    if args.baseline:
        print(f"this checkout / baseline: {rows['claimcheck lint (this checkout)'] / rows['claimcheck lint (baseline)']:.2f}")


if __name__ == "__main__":
    main()
