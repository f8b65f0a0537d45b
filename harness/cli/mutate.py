"""`claimcheck mutate`: mutation analysis of the library (harness/audit/mutation.py)."""

from __future__ import annotations

import contextlib
import json
import sys
from pathlib import Path

import click
from rich.table import Table
from rich.text import Text

import harness.cli as cli
from harness.cli import (
    SPEC_ERROR,
    _backend_option,
    _cache_dir_option,
    _executor,
    _executor_options,
    _hypothesis_home,
    _jobs_option,
    _load,
    _nothing_selected,
    _opened_cache,
    _progress,
    _refuse_constant,
    _samples_option,
    _seed_option,
    _select,
    _selection_options,
    _timeout_option,
    _unselected,
    _writable,
    main,
)
from harness.language.errors import printable
from harness.settings import Settings

SHOWN = 100  # characters of a surviving mutant's text in the table


@main.command()
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--json", "json_path", type=click.Path(dir_okay=False), help="Write the mutation report (JSON) here.")
@click.option("--per-claim", default=6, show_default=True, type=click.IntRange(1, 100),
              help="Mutants per claim at most, spread over the operators and fields.")
@_samples_option
@_seed_option
@_timeout_option
@_jobs_option
@_selection_options
@_backend_option
@_cache_dir_option
@click.option("--no-cache", is_flag=True, help="Check every claim and mutant again; neither read nor write the cache.")
@_executor_options
def mutate(paths, json_path, per_claim, samples, seed, timeout, jobs, patterns, kind, backend, cache_dir, no_cache,
           executor, scheduler):
    """Make the slips a solution manual makes in each claim under PATHS expected to hold, check each mutant,
    and report per claim how many were caught (refuted) and which survived.

    Deterministic with --seed (which also seeds the sampler, as for `run`). Exit 0 (the results are
    information), 2 on a spec error or bad usage."""
    from harness import backends
    from harness.audit.mutation import analyse
    from harness.report.json_report import write_json
    if json_path:
        _writable(json_path, "--json")
    try:
        chosen = backends.choose(backend)
    except backends.BackendUnavailable as exc:
        cli.err.print(Text(f"error: {exc}", style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    settings = Settings(samples=samples, seed=seed, timeout=timeout, backends=chosen)
    with _opened_cache(cache_dir, no_cache) as cache:
        problems = _load(paths, _unselected(patterns, kind))
        claims = _select(problems, patterns, kind)
        if not claims:
            _nothing_selected(problems, patterns, kind)
        with _hypothesis_home(cache), _executor(executor, scheduler) as chosen_executor:
            report = analyse(claims, settings, per_claim=per_claim, jobs=jobs, cache=cache, executor=chosen_executor,
                             progress=_phase_progress)
    if json_path:
        write_json(json_path, report)
    print_mutation(report)


@contextlib.contextmanager
def _phase_progress(total, what):
    """The run's progress for one phase (the claims, then their mutants). A killed mutant is no mismatch."""
    cli.err.print(f"checking {total} {what}", soft_wrap=True)
    with _progress(total) as done:
        yield lambda record: done({**record, "ok": True})


def _short(text):
    text = printable(str(text))
    return text if len(text) <= SHOWN else text[:SHOWN - 1] + "…"


def _percent(rate):
    return "–" if rate is None else f"{100 * rate:.0f}%"


def print_mutation(report):
    """The claims with survivors, then the totals per operator and over all."""
    weak = [c for c in report["claims"] if c["survived"]]
    if weak:
        table = Table(title="Claims with surviving mutants", show_lines=True)
        for column in ("claim", "strength", "survived (operator @ field: the slip → the mutant)"):
            table.add_column(column, overflow="fold")
        for c in weak:
            survivors = "\n".join(f"{m['operator']} @ {m['field']}: {m['what']} → {_short(m['mutant'])}"
                                  for m in c["survived"])
            survivors += f"\nexplained: {_short(c['explained'])}" if c["explained"] else "\nnot explained"
            table.add_row(Text(printable(c["id"])), f"{c['killed']}/{c['killed'] + len(c['survived'])}",
                          Text(survivors))
        cli.out.print(table)
    per_operator = Table(title="Mutants per operator")
    for column in ("operator", "mutants", "killed", "survived", "equivalent", "undecided", "kill rate"):
        per_operator.add_column(column, justify="left" if column == "operator" else "right")
    rows = [("all", report["totals"])] + [(name, counts) for name, counts in report["operators"].items()
                                          if counts["mutants"]]
    for name, counts in rows:
        per_operator.add_row(name, *(str(counts[k]) for k in ("mutants", "killed", "survived", "equivalent",
                                                               "undecided")), _percent(counts["kill_rate"]))
    cli.out.print(per_operator)
    totals, run = report["totals"], report["run"]
    cli.out.print(Text(printable(
        f"kill rate {_percent(totals['kill_rate'])}: {totals['killed']} of {totals['killed'] + totals['survived']} "
        f"decided mutants killed, over {totals['measured']} claims ({totals['with_survivors']} with survivors, "
        f"{totals['unexplained']} of them not explained by a 'survivors' key, "
        f"{totals['skipped']} skipped, {totals['invalid']} invalid mutants discarded); {run['checked']} mutants "
        f"checked in {run['mutant_seconds']:.1f} s ({run['mutants_per_second']:.2f}/s), {run['seconds']:.1f} s in all",
        keep="")), soft_wrap=True)


def read_mutation(path, option="--mutation"):
    """A saved mutation report (`claimcheck mutate --json`), or a usage error (exit 2)."""
    from harness.audit.mutation import report_error
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"), parse_constant=_refuse_constant)
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as exc:
        problem = f"cannot read the mutation report {path}: {exc}"
    else:
        problem = report_error(data)
        if problem is None:
            return data
        problem = f"{path} is not a claimcheck mutation report ({problem})"
    cli.err.print(Text(printable(f"{option}: {problem}", keep=""), style="red"), soft_wrap=True)
    sys.exit(SPEC_ERROR)
