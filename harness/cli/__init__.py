"""The claimcheck command: run, report and cache here; new and explain in authoring.py; lint, kinds, schema in specs.py."""

from __future__ import annotations

import contextlib
import fnmatch
import json
import os
import sqlite3
import sys
import tempfile
import time
import traceback
from pathlib import Path

import click
from rich.console import Console
from rich.table import Table
from rich.text import Text

from harness import config as project_config
from harness.language.errors import SpecError, printable
from harness.language.kinds import all_kinds
from harness.language.spec import load_library
from harness.language.verdicts import describe_consequences, expectation
from harness.settings import (
    BACKEND_CHOICES,
    CACHE_DIRECTORY,
    CACHE_DIRECTORY_ENV,
    DEFAULT_BACKEND,
    DEFAULT_JOBS,
    DEFAULTS,
    EXECUTOR_CHOICES,
    Settings,
    backend_title,
)

# The engine, the backends and the reports are imported by the commands that use them, so that
# `lint` loads the language layer only.

# The exit codes (the README's command section): 0 every claim meets its expectation, 1 some claim does not.
SPEC_ERROR = 2  # an invalid spec or bad usage (an output path that cannot be written, an unreadable saved report)
INTERNAL_ERROR = 3  # a bug in claimcheck: never 1
NOTHING_SELECTED = 5  # no claim to check (pytest's "no tests collected")
INTERRUPTED = 130  # Ctrl-C: 128 + SIGINT
BROKEN_PIPE = 141  # the reader of the output closed it: 128 + SIGPIPE, as a shell reports a command killed so
err = Console(stderr=True, highlight=False)
out = Console(highlight=False)


def _load(paths, unparsed=None):
    """Load the library, or print every spec error and exit 2. unparsed(outline): a file to keep unparsed."""
    try:
        problems, errors = load_library(paths or ["problems"], unparsed)
    except SpecError as exc:
        errors, problems = [exc], []
    for e in errors:
        err.print(Text("spec error ", style="red") + Text(printable(e, keep="")), soft_wrap=True)
    if errors:
        err.print(f"{len(errors)} invalid spec(s)")
        sys.exit(SPEC_ERROR)
    return problems


def _matches(claim_id, pattern):
    """A substring of the id, or a glob over the whole id when the pattern has a wildcard."""
    return fnmatch.fnmatch(claim_id, pattern) if any(ch in pattern for ch in "*?[") else pattern in claim_id


def _chosen(claim, patterns, kind):
    """Whether -k (any of the patterns) and --kind select the claim (a Claim, or a ClaimOutline)."""
    return ((not patterns or any(_matches(claim.global_id, pattern) for pattern in patterns))
            and (not kind or claim.kind == kind))


def _select(problems, patterns, kind):
    return [c for p in problems for c in p.claims if _chosen(c, patterns, kind)]


def _unselected(patterns, kind, also=None):
    """None, or which files need not be parsed: those with no claim that -k and --kind select (their
    outlines give the ids and kinds), and those that `also` names (the verdict cache's, see _cached_files)."""
    if not (patterns or kind):
        return also
    unselected = lambda outline: not any(_chosen(c, patterns, kind) for c in outline.claims)
    return unselected if also is None else lambda outline: unselected(outline) or also(outline)


class _Main(click.Group):
    """Exit 3 on an internal error, never 1 (which says that a claim did not meet its expectation)."""

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.ClickException, click.Abort):
            raise
        except KeyboardInterrupt:
            err.print("interrupted")
            sys.exit(INTERRUPTED)
        except BrokenPipeError:  # `claimcheck kinds | head`: the reader has gone; say nothing more
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # Python's own flush at exit fails too
            sys.exit(BROKEN_PIPE)
        except Exception as exc:
            err.print(Text(printable(traceback.format_exc()), style="dim"), soft_wrap=True)
            message = f"internal error (a bug in claimcheck): {type(exc).__name__}: {exc}"
            err.print(Text(printable(message), style="red"), soft_wrap=True)
            sys.exit(INTERNAL_ERROR)


def _writable(path, option, folder=False):
    """Refuse, before the run, an output path that cannot be written: a usage error (exit 2)."""
    path = Path(path)
    target = path / "index.html" if folder else path
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        if target.is_dir():
            raise IsADirectoryError(f"{target} is a folder")
        with tempfile.NamedTemporaryFile(dir=target.parent, prefix=f".{target.name}.", suffix=".probe"):
            pass  # the report is written as a temporary file in the same folder, then renamed into place
    except OSError as exc:
        raise click.BadParameter(printable(f"cannot write {str(target)!r}: {exc}", keep=""),
                                 param_hint=option) from None


# The options of a check, shared by `run` and `explain`.
_samples_option = click.option("--samples", default=DEFAULTS.samples, show_default=True,
                               type=click.IntRange(1, 100_000), help="Valid sample points per claim.")
_seed_option = click.option("--seed", default=DEFAULTS.seed, show_default=True, type=int,
                            help="Seed of the sampler (runs are reproducible).")
_timeout_option = click.option("--timeout", default=DEFAULTS.timeout, show_default=True,
                               type=click.FloatRange(min=0.5), help="Seconds per claim.")
_backend_option = click.option("--backend", type=click.Choice(BACKEND_CHOICES), default=DEFAULT_BACKEND,
                               show_default=True,
                               help="The computer algebra: SymPy, Maxima, or both (both: every installed one).")
_cache_dir_option = click.option(
    "--cache-dir", type=click.Path(file_okay=False), envvar=CACHE_DIRECTORY_ENV, show_envvar=True,
    help=f"The verdict cache's folder (default: {CACHE_DIRECTORY} at the project root).")
_source_option = click.option("--source", type=click.Path(dir_okay=False),
                              help="The source text of the claims: the HTML report gets its source view, "
                                   "source.html, each line coloured by what checks it (claimcheck coverage).")


class _Jobs(click.ParamType):
    """A number of jobs, or "auto" for one per CPU."""

    name = "N|auto"

    def convert(self, value, param, ctx):
        if value == "auto" or isinstance(value, int):
            return project_config.jobs(value)
        return click.IntRange(1, 64).convert(value, param, ctx)


def _selection_options(command):
    """-k and --kind: which claims a command checks (`run`, `mutate`)."""
    command = click.option("--kind", type=click.Choice(sorted(all_kinds())), help="Only claims of this kind.")(command)
    return click.option("-k", "patterns", multiple=True, metavar="PATTERN",
                        help="Only claims whose id (file stem/claim id) contains PATTERN, or matches it as a glob "
                             "(with * ? [ ]); repeat -k for several, a claim matching any. Unlike pytest's -k, "
                             "there are no and/or/not expressions.")(command)


def _executor_options(command):
    """--executor and --scheduler: where a command checks its claims (`run`, `mutate`)."""
    command = click.option("--scheduler", metavar="ADDRESS",
                           help="With --executor dask: its scheduler (default: a LocalCluster).")(command)
    return click.option("--executor", type=click.Choice(EXECUTOR_CHOICES), default=EXECUTOR_CHOICES[0],
                        show_default=True,
                        help="local: forked workers here; dask: a Dask cluster (the README's Beyond one machine).")(command)


_jobs_option = click.option("--jobs", "-j", default=DEFAULT_JOBS, show_default=True, type=_Jobs(),
                            help="Claims checked at once; auto: one per CPU.")

# What each command takes from [tool.claimcheck]: its key -> the command's parameter.
_CONFIGURED = {
    "run": {"paths": "paths", "jobs": "jobs", "timeout": "timeout", "samples": "samples", "seed": "seed",
            "backend": "backend", "json": "json_path", "junit": "junit_path", "html": "html_dir",
            "cache_dir": "cache_dir", "executor": "executor", "scheduler": "scheduler", "source": "source"},
    "coverage": {"paths": "paths", "source": "source"},
    "lint": {"paths": "paths"},
    "explain": {"paths": "paths", "timeout": "timeout", "samples": "samples", "seed": "seed", "backend": "backend"},
    "cache": {},
}


def _default_map(table):
    """click's defaults per command from the project's table (the command line still wins)."""
    defaults = {command: {param: table.get(key) for key, param in keys.items() if table.get(key) is not None}
                for command, keys in _CONFIGURED.items()}
    if table.get("cache_dir"):
        defaults["cache"] = {"clear": {"cache_dir": table.get("cache_dir")}}
    return defaults


@click.group(cls=_Main)
@click.version_option(package_name="claimcheck")
@click.option("--color/--no-color", default=None,
              help="Colour the output even when it is not a terminal, or never (NO_COLOR=1 means never, too).")
@click.pass_context
def main(ctx, color):
    """Check the claims of physics texts, written as YAML specs, with computer algebra and sampling.

    Defaults come from the [tool.claimcheck] table of the project's pyproject.toml (see the README's
    Configuration), then from the built-in ones; an option on the command line wins over both."""
    global err, out
    if color is not None:  # --no-color: no styles at all, on a terminal too (rich's no_color keeps bold)
        style = {"force_terminal": True, "no_color": False} if color else {"color_system": None}
        err, out = Console(stderr=True, highlight=False, **style), Console(highlight=False, **style)
    try:
        table = project_config.load()
    except project_config.ConfigError as exc:
        err.print(Text(printable(f"configuration error: {exc}", keep=""), style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    ctx.default_map = _default_map(table)


@main.command()
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--json", "json_path", type=click.Path(dir_okay=False), help="Write the JSON report here.")
@click.option("--junit", "junit_path", type=click.Path(dir_okay=False), help="Write JUnit XML here.")
@click.option("--html", "html_dir", type=click.Path(file_okay=False), help="Write the HTML report to DIR/index.html.")
@_samples_option
@_seed_option
@_timeout_option
@_jobs_option
@_selection_options
@_backend_option
@_cache_dir_option
@click.option("--no-cache", is_flag=True, help="Check every claim again; neither read nor write the cache.")
@_executor_options
@click.option("--mutation", "mutation_path", type=click.Path(exists=True, dir_okay=False),
              help="A mutation report (claimcheck mutate --json) whose claim strengths the HTML report shows.")
@_source_option
def run(paths, json_path, junit_path, html_dir, samples, seed, timeout, jobs, patterns, kind, backend, cache_dir, no_cache,
        executor, scheduler, mutation_path, source):
    """Check the claims under PATHS (default: problems/)."""
    from harness import backends
    from harness.report import json_report as reports
    from harness.runner import run_claims
    for path, option in ((json_path, "--json"), (junit_path, "--junit"), (html_dir, "--html")):
        if path:
            _writable(path, option, folder=option == "--html")
    mutation = mutate.read_mutation(mutation_path) if mutation_path else None
    try:
        chosen = backends.choose(backend)
    except backends.BackendUnavailable as exc:
        err.print(Text(f"error: {exc}", style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    notice = backends.notice(chosen) if backend == "both" else None  # said once, with the summary
    settings = Settings(samples=samples, seed=seed, timeout=timeout, backends=chosen)
    with _opened_cache(cache_dir, no_cache) as cache:
        problems = _load(paths, _unselected(patterns, kind, also=_cached_files(cache, settings)))
        claims = _select(problems, patterns, kind)
        if not claims:
            _nothing_selected(problems, patterns, kind)
        start = time.perf_counter()
        with _hypothesis_home(cache), _executor(executor, scheduler) as chosen_executor, _progress(len(claims)) as done:
            results = run_claims(claims, settings, jobs, cache=cache, on_done=done, executor=chosen_executor)
    seconds = time.perf_counter() - start
    unchecked = sum(len(p.unchecked) for p in problems)
    report = reports.json_report(results, settings=settings, seconds=seconds, unchecked=unchecked, notice=notice)
    if json_path:
        reports.write_json(json_path, report)
    if junit_path:
        reports.write_junit(junit_path, results, seconds)
    if html_dir:
        from harness.report import write_html
        text_coverage = _coverage(source, problems)
        err.print(Text(printable(f"HTML report: {write_html(html_dir, report, mutation, text_coverage)}", keep="")),
                  soft_wrap=True)
    _print_summary(results, report["summary"], seconds, notice)
    sys.exit(0 if report["summary"]["mismatches"] == 0 else 1)


def _coverage(source, problems):
    """The text coverage of the loaded problems, for the HTML report's source view; None without a source text.
    A source text named by [tool.claimcheck] but absent here (a clone without it) is said, and skipped."""
    if source is None:
        return None
    if not Path(source).is_file():
        if click.get_current_context().get_parameter_source("source").name == "COMMANDLINE":
            raise click.BadParameter(f"no such file: {source!r}", param_hint="--source")
        err.print(Text(printable(f"no source view: the source text {source} is not here", keep=""), style="yellow"))
        return None
    from harness.audit.coverage import coverage
    from harness.language.spec import read_outline
    return coverage(Path(source), [read_outline(p.path) for p in problems])


def _executor(name, scheduler):
    """None (the local executor), or a Dask executor (its errors are usage errors: harness.dask_executor)."""
    if name != "dask":  # a scheduler from the table is for the dask executor only; on the command line, an error
        if scheduler and click.get_current_context().get_parameter_source("scheduler").name == "COMMANDLINE":
            raise click.BadParameter("a scheduler is for --executor dask", param_hint="--scheduler")
        return contextlib.nullcontext()
    try:  # an optional extra; it connects when the run starts, so that a bad address fails before any claim
        from harness.dask_executor import DaskExecutor
        return DaskExecutor(scheduler)
    except ImportError as exc:
        raise click.UsageError(f"--executor dask needs distributed (pip install 'claimcheck[dask]'): {exc}") from None


def _cached_files(cache, settings):
    """None, or which files the run needs not parse: those whose every claim the verdict cache holds (a warm
    rerun then reads their YAML only; a file with a spec error has no claim there)."""
    if cache is None:
        return None
    from harness.cache import run_context
    context = run_context(settings)
    return lambda outline: cache.holds_every_claim(outline, context)


@contextlib.contextmanager
def _opened_cache(cache_dir, no_cache):
    """The verdict cache of a run, or None with --no-cache."""
    if no_cache:
        yield None
        return
    from harness.cache import ResultCache
    folder = _cache_folder(cache_dir)
    try:
        cache = ResultCache(folder)
    except (OSError, sqlite3.Error) as exc:
        raise click.BadParameter(printable(f"cannot use the cache in {str(folder)!r}: {exc}", keep=""),
                                 param_hint="--cache-dir") from None
    try:
        yield cache
    finally:
        cache.close()


@contextlib.contextmanager
def _hypothesis_home(cache):
    """hypothesis keeps its files under the verdict cache, or in a temporary folder: never in the current one."""
    from hypothesis.configuration import set_hypothesis_home_dir
    with contextlib.ExitStack() as stack:
        home = cache.directory / "hypothesis" if cache is not None else stack.enter_context(tempfile.TemporaryDirectory())
        set_hypothesis_home_dir(home)
        try:
            yield
        finally:
            set_hypothesis_home_dir(None)


PLAIN_EVERY = 30.0  # seconds between two progress lines when stderr is not a terminal (a CI log)


@contextlib.contextmanager
def _progress(total):
    """on_done for the runner: a bar with an ETA on a terminal, else plain lines (about every 5% or 30 s, and
    one line per mismatch as it happens). Nothing here runs a thread: the runner forks its workers."""
    if err.is_terminal:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
        with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      TimeRemainingColumn(), TextColumn("{task.fields[last]}", markup=False), console=err,
                      transient=True, auto_refresh=False) as progress:
            task = progress.add_task("checking", total=total, last="")

            def advance(r):
                progress.update(task, advance=1, last=printable(f"{r['id']}: {r['verdict']}", keep=""))
                progress.refresh()
            yield advance
        return
    state = {"done": 0, "mismatches": 0, "said": time.monotonic(), "start": time.monotonic()}
    every = max(1, total // 20)

    def line(r):
        state["done"] += 1
        if not r["ok"]:
            state["mismatches"] += 1
            err.print(Text(printable(f"mismatch: {r['id']}: {r['verdict']}, expected {expectation(r['expect'])}",
                                     keep="")), soft_wrap=True)
        now = time.monotonic()
        if state["done"] % every == 0 or state["done"] == total or now - state["said"] >= PLAIN_EVERY:
            state["said"] = now
            err.print(f"checked {state['done']}/{total} claims, {state['mismatches']} mismatch(es), "
                      f"{now - state['start']:.0f} s", soft_wrap=True)
    yield line


def _cache_folder(cache_dir):
    from harness.cache import default_directory
    return Path(cache_dir) if cache_dir else default_directory()


@main.group()
def cache():
    """The verdict cache, which lets a rerun check only the claims that changed."""


@cache.command("clear")
@_cache_dir_option
def cache_clear(cache_dir):
    """Forget every cached result."""
    from harness.cache import DATABASE_NAME
    folder = _cache_folder(cache_dir)
    if not (folder / DATABASE_NAME).exists():
        out.print(Text(printable(f"no verdict cache in {folder}", keep="")), soft_wrap=True)
        return
    with _opened_cache(cache_dir, no_cache=False) as store:
        out.print(Text(printable(f"cleared {store.clear()} result(s) from {store.directory}", keep="")), soft_wrap=True)


def _nothing_selected(problems, patterns, kind):
    """An empty selection is not a success: exit 5, as pytest does when it collects no test."""
    chosen = " and ".join(w for w in (patterns and " ".join(f"-k {p!r}" for p in patterns),
                                      kind and f"--kind {kind}") if w)
    if not problems:
        message = "no claim to check: no spec file (*.yaml, *.yml) under the given paths"
    elif chosen:
        message = f"no claim to check: of the {len(problems)} spec file(s), no claim matches {chosen}"
    else:
        message = f"no claim to check in the {len(problems)} spec file(s)"
    err.print(Text(printable(message, keep=""), style="red"), soft_wrap=True)
    sys.exit(NOTHING_SELECTED)


def _print_summary(results, totals, seconds, notice=None):
    from harness.report.json_report import failure_text
    mismatches = [r for r in results if not r["ok"]]
    if mismatches:
        table = Table(title="Claims that do not meet their expectation", show_lines=True)
        for column in ("claim", "expect", "verdict", "detail"):
            table.add_column(column, overflow="fold")
        for r in mismatches:
            table.add_row(*(Text(printable(cell)) for cell in (r["id"], expectation(r["expect"]),
                                                               r["verdict"], failure_text(r))))
        out.print(table)
    counts = Table(title=f"{totals['total']} claims in {seconds:.1f} s")
    for column in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error", "ok", "mismatches"):
        counts.add_column(column, justify="right")
    counts.add_row(*(str(totals[c]) for c in ("proved", "numeric", "refuted", "conflict", "inconclusive", "error",
                                               "ok", "mismatches")))
    out.print(counts)
    out.print(f"errata confirmed: {totals['errata_confirmed']} ({describe_consequences(totals.get('errata_by_consequence', {}))})")
    reused = sum(1 for r in results if r.get("cached"))
    if reused:
        out.print(f"{reused} of the {len(results)} results are from the verdict cache (--no-cache checks all again)")
    rates = totals.get("proof_rates")
    if rates and rates["claims"]:
        shown = [printable(f"{backend_title(name)} alone {n}", keep="") for name, n in rates["alone"].items()]
        if len(shown) > 1:
            shown.append(f"together {rates['together']}")
        out.print(Text(f"proved, of the {rates['claims']} claims expected to hold that have an equality to prove: "
                  + ", ".join(shown)), soft_wrap=True)
    if notice:
        out.print(Text(printable(f"note: {notice}", keep="")), soft_wrap=True)


@main.command()
@click.argument("results", type=click.Path(exists=True, dir_okay=False))
@click.option("--html", "html_dir", type=click.Path(file_okay=False), help="Write the HTML report to DIR/index.html.")
@click.option("--github", is_flag=True, help="Print a GitHub Actions ::error annotation for each mismatch.")
@click.option("--mutation", "mutation_path", type=click.Path(exists=True, dir_okay=False),
              help="A mutation report (claimcheck mutate --json) whose claim strengths the HTML report shows.")
def report(results, html_dir, github, mutation_path):
    """Render a saved JSON report (from `claimcheck run --json`)."""
    from harness.report import annotations, write_html
    from harness.report.json_report import summary
    data = _read_report(results)
    mutation = mutate.read_mutation(mutation_path) if mutation_path else None
    if html_dir:
        _writable(html_dir, "--html", folder=True)
        err.print(Text(printable(f"HTML report: {write_html(html_dir, data, mutation)}", keep="")), soft_wrap=True)
    if github:
        for line in annotations(data):
            click.echo(line)
    if not html_dir and not github:
        summary = data.get("summary") or summary(data["claims"])
        run = data.get("run") or {}
        _print_summary(data["claims"], summary, run.get("seconds") or 0.0, run.get("notice"))


def _refuse_constant(name):
    raise ValueError(f"{name} is not a JSON number")


def _read_report(path):
    """The saved report, or a clean error (exit 2) when it cannot be read or is not shaped like a report."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"), parse_constant=_refuse_constant)
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as exc:  # ValueError: JSONDecodeError too
        err.print(Text(printable(f"cannot read the report {path}: {exc}", keep=""), style="red"), soft_wrap=True)
        sys.exit(SPEC_ERROR)
    from harness.report.json_report import report_error
    problem = report_error(data)
    if problem:
        err.print(Text(printable(f"{path} is not a claimcheck JSON report ({problem})", keep=""), style="red"),
                  soft_wrap=True)
        sys.exit(SPEC_ERROR)
    return data


from harness.cli import authoring, coverage, mutate, specs  # noqa: E402,F401  (new, explain; coverage; mutate; lint, kinds, schema)
