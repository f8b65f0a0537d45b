"""The claimcheck command: run, lint, kinds, schema."""

from __future__ import annotations

import fnmatch
import json
import sys
import time

import click
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table
from rich.text import Text

from harness.language import schema
from harness.language.errors import SpecError
from harness.language.kinds import all_kinds
from harness.language.spec import load_library
from harness.settings import BACKEND_CHOICES, DEFAULT_BACKEND, DEFAULT_JOBS, DEFAULTS, Settings, backend_title

# The engine, the backends and the reports are imported by the commands that use them, so that
# `lint` loads the language layer only.

SPEC_ERROR = 2
err = Console(stderr=True, highlight=False)
out = Console(highlight=False)


def _load(paths):
    """Load the library, or print every spec error and exit 2."""
    try:
        problems, errors = load_library(paths or ["problems"])
    except SpecError as exc:
        errors, problems = [exc], []
    for e in errors:
        err.print(Text("spec error ", style="red") + Text(str(e)), soft_wrap=True)
    if errors:
        err.print(f"{len(errors)} invalid spec(s)")
        sys.exit(SPEC_ERROR)
    return problems


def _select(problems, pattern, kind):
    claims = [c for p in problems for c in p.claims]
    if pattern:
        wildcard = any(ch in pattern for ch in "*?[")
        claims = [c for c in claims if (fnmatch.fnmatch(c.global_id, pattern) if wildcard else pattern in c.global_id)]
    if kind:
        claims = [c for c in claims if c.kind == kind]
    return claims


@click.group()
@click.version_option(package_name="claimcheck")
def main():
    """Check the claims of physics texts, written as YAML specs, with computer algebra and sampling."""


@main.command()
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--json", "json_path", type=click.Path(dir_okay=False), help="Write the JSON report here.")
@click.option("--junit", "junit_path", type=click.Path(dir_okay=False), help="Write JUnit XML here.")
@click.option("--html", "html_dir", type=click.Path(file_okay=False), help="Write the HTML report to DIR/index.html.")
@click.option("--samples", default=DEFAULTS.samples, show_default=True, type=click.IntRange(1, 100_000), help="Valid sample points per claim.")
@click.option("--seed", default=DEFAULTS.seed, show_default=True, type=int, help="Seed of the sampler (runs are reproducible).")
@click.option("--timeout", default=DEFAULTS.timeout, show_default=True, type=click.FloatRange(min=0.5), help="Seconds per claim.")
@click.option("--jobs", "-j", default=DEFAULT_JOBS, show_default=True, type=click.IntRange(1, 64), help="Claims checked at once.")
@click.option("-k", "pattern", help="Only claims whose id (file stem/claim id) contains this, or matches this glob.")
@click.option("--kind", type=click.Choice(sorted(all_kinds())), help="Only claims of this kind.")
@click.option("--backend", type=click.Choice(BACKEND_CHOICES), default=DEFAULT_BACKEND, show_default=True,
              help="The computer algebra: SymPy, Maxima, or both (both: every installed one).")
def run(paths, json_path, junit_path, html_dir, samples, seed, timeout, jobs, pattern, kind, backend):
    """Check the claims under PATHS (default: problems/)."""
    from harness import backends
    from harness.report import json_report as reports
    from harness.runner import run_claims
    try:
        chosen = backends.choose(backend)
    except backends.BackendUnavailable as exc:
        err.print(Text(f"error: {exc}", style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    notice = backends.notice(chosen) if backend == "both" else None  # said once, with the summary
    problems = _load(paths)
    claims = _select(problems, pattern, kind)
    settings = Settings(samples=samples, seed=seed, timeout=timeout, backends=chosen)
    start = time.perf_counter()
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TextColumn("{task.fields[last]}", markup=False), console=err, transient=True) as progress:
        task = progress.add_task("checking", total=len(claims), last="")
        results = run_claims(claims, settings, jobs,
                             on_done=lambda r: progress.update(task, advance=1, last=f"{r['id']}: {r['verdict']}"))
    seconds = time.perf_counter() - start
    unchecked = sum(len(p.unchecked) for p in problems)
    report = reports.json_report(results, settings=settings, seconds=seconds, unchecked=unchecked, notice=notice)
    if json_path:
        reports.write_json(json_path, report)
    if junit_path:
        reports.write_junit(junit_path, results, seconds)
    if html_dir:
        from harness.report import write_html
        err.print(f"HTML report: {write_html(html_dir, report)}", soft_wrap=True)
    _print_summary(results, report["summary"], seconds, notice)
    sys.exit(0 if report["summary"]["mismatches"] == 0 else 1)


def _print_summary(results, totals, seconds, notice=None):
    from harness.report.json_report import failure_text
    mismatches = [r for r in results if not r["ok"]]
    if mismatches:
        table = Table(title="Claims that do not meet their expectation", show_lines=True)
        for column in ("claim", "expect", "verdict", "detail"):
            table.add_column(column, overflow="fold")
        for r in mismatches:
            table.add_row(*map(Text, (r["id"], "holds" if r["expect"] else "refuted", r["verdict"],
                                      failure_text(r))))
        out.print(table)
    counts = Table(title=f"{totals['total']} claims in {seconds:.1f} s")
    for column in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error", "ok", "mismatches"):
        counts.add_column(column, justify="right")
    counts.add_row(*(str(totals[c]) for c in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error",
                                               "ok", "mismatches")))
    out.print(counts)
    out.print(f"errata confirmed: {totals['errata_confirmed']}")
    rates = totals.get("proof_rates")
    if rates and rates["claims"]:
        shown = [f"{backend_title(name)} alone {n}" for name, n in rates["alone"].items()]
        if len(shown) > 1:
            shown.append(f"together {rates['together']}")
        out.print(f"proved, of the {rates['claims']} claims expected to hold that have an equality to prove: "
                  + ", ".join(shown), soft_wrap=True)
    if notice:
        out.print(f"note: {notice}", soft_wrap=True)


@main.command()
@click.argument("results", type=click.Path(exists=True, dir_okay=False))
@click.option("--html", "html_dir", type=click.Path(file_okay=False), help="Write the HTML report to DIR/index.html.")
@click.option("--github", is_flag=True, help="Print a GitHub Actions ::error annotation for each mismatch.")
def report(results, html_dir, github):
    """Render a saved JSON report (from `claimcheck run --json`)."""
    from harness.report import annotations, write_html
    from harness.report.json_report import summary
    try:
        data = json.loads(open(results, encoding="utf-8").read())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        err.print(Text(f"cannot read the report {results}: {exc}", style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    if not isinstance(data, dict) or not isinstance(data.get("claims"), list):
        err.print(Text(f"{results} is not a claimcheck JSON report (no 'claims' list)", style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    if html_dir:
        err.print(f"HTML report: {write_html(html_dir, data)}", soft_wrap=True)
    if github:
        for line in annotations(data):
            click.echo(line)
    if not html_dir and not github:
        summary = data.get("summary") or summary(data["claims"])
        run = data.get("run") or {}
        _print_summary(data["claims"], summary, run.get("seconds") or 0.0, run.get("notice"))


@main.command()
@click.argument("paths", nargs=-1, type=click.Path())
def lint(paths):
    """Validate the specs under PATHS without checking them."""
    problems = _load(paths)
    n = sum(len(p.claims) for p in problems)
    out.print(f"{len(problems)} file(s), {n} claim(s): all valid")


@main.command()
def kinds():
    """List the claim kinds and their fields."""
    for name, k in sorted(all_kinds().items()):
        click.echo(f"{name}: {k.summary}")
        for field_name, f in k.fields.items():
            click.echo(f"    {field_name}{'' if f.required else ' (optional)'}: {f.description}")


@main.command("schema")
@click.option("--write", is_flag=True, help="Rewrite the shipped harness/language/claim.schema.json.")
def schema_command(write):
    """Print the JSON Schema of the claim format."""
    text = json.dumps(schema.full_schema(), indent=2) + "\n"
    if write:
        schema.SHIPPED.write_text(text, encoding="utf-8")
    else:
        click.echo(text, nl=False)
if __name__ == "__main__":
    main()
