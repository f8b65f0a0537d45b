"""`claimcheck coverage`: how much of a source text the claims cover (harness/audit/coverage.py).

It reads the problem files as written (their YAML only: nothing is parsed or checked) and the text, and
prints the shares of lines and of displayed equations claimed, unchecked-with-reason or not covered, per
chapter (or per problem), the claims it could not align, and the displayed results nothing covers.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import click
from rich import box
from rich.table import Table
from rich.text import Text

from harness import cli
from harness.cli import _load, _nothing_selected, _writable, main
from harness.language.errors import printable

STATUSES = ("claimed", "unchecked", "uncovered")
UNALIGNED_SHOWN = 10


@main.command()
@click.option("--source", "source", required=True, type=click.Path(exists=True, dir_okay=False),
              help="The source text (UTF-8), e.g. ../shared/seed/goldstein-solutions.txt.")
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--by", type=click.Choice(["chapter", "problem"]), default="chapter", show_default=True,
              help="One row per chapter, or per problem.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False), help="Write the coverage as JSON here.")
@click.option("--html", "html_dir", type=click.Path(file_okay=False),
              help="Write the source view, source.html, into this folder (the HTML report's, for its links).")
@click.option("--list", "listed", type=click.IntRange(0), default=20, show_default=True,
              help="Uncovered displayed results to print (all are in the JSON and the page).")
def coverage(source, paths, by, json_path, html_dir, listed):
    """How much of the text SOURCE the claims under PATHS cover: per chapter (or problem), the shares of its
    lines and of its displayed equations that are claimed, unchecked (with a reason) or not covered."""
    if json_path:
        _writable(json_path, "--json")
    if html_dir:
        _writable(html_dir, "--html", folder=True)
    outlines = _load(paths, unparsed=lambda outline: True)
    if not outlines:
        _nothing_selected(outlines, None, None)
    from harness.audit.coverage import coverage as measure
    start = time.perf_counter()
    try:
        result = measure(Path(source), outlines)
    except (OSError, UnicodeDecodeError) as exc:
        raise click.BadParameter(printable(f"cannot read {source!r}: {exc}", keep=""), param_hint="--source") from None
    seconds = time.perf_counter() - start
    _print_table(result, by)
    _print_unaligned(result)
    _print_results(result, listed)
    if json_path:
        from harness.report.json_report import write_atomic
        write_atomic(Path(json_path), json.dumps(result, ensure_ascii=False, indent=1).encode("utf-8", "backslashreplace"))
        cli.out.print(f"JSON: {json_path}")
    if html_dir:
        from harness.report.source_view import write_source_page
        cli.out.print(f"source view: {write_source_page(html_dir, result)}")
    cli.out.print(f"{len(outlines)} file(s), {len(result['entries'])} claims and unchecked entries, "
                  f"{seconds:.2f} s")


def _cells(shares):
    counts = shares["percent"]
    return [str(shares["total"])] + [f"{counts[s]:.1f}%" for s in STATUSES]


def _print_table(result, by):
    table = Table(title=f"coverage of {Path(result['source']).name} (eqs: displayed equations; unchkd: "
                  "unchecked, with a reason; uncov: not covered)", title_justify="left", box=box.SIMPLE_HEAD)
    table.add_column(by if by == "chapter" else "problem file")
    for head in ("lines", "claimed", "unchkd", "uncov", "eqs", "claimed", "unchkd", "uncov"):
        table.add_column(head, justify="right")
    rows = result["chapters"] if by == "chapter" else result["problems"]
    for row in rows:
        label = str(row["chapter"]) if by == "chapter" else ", ".join(row["stems"])
        table.add_row(label, *_cells(row["lines"]), *_cells(row["displays"]))
    if result["outside"]["lines"]["total"]:
        table.add_row("outside", *_cells(result["outside"]["lines"]), *_cells(result["outside"]["displays"]),
                      style="dim")
    table.add_row("total", *_cells(result["total"]["lines"]), *_cells(result["total"]["displays"]), style="bold")
    cli.out.print(table)


def _print_unaligned(result):
    unaligned = result["unaligned"]
    cli.out.print(f"{len(unaligned)} of {len(result['entries'])} claims and unchecked entries not aligned with the "
                  "text (paraphrases, corrections not printed)" + (":" if unaligned else ""))
    for entry in unaligned[:UNALIGNED_SHOWN]:
        cli.out.print(Text(printable(f"  {entry['id']}: {entry['text'][:100]}", keep="")), soft_wrap=True)
    if len(unaligned) > UNALIGNED_SHOWN:
        cli.out.print(f"  ... and {len(unaligned) - UNALIGNED_SHOWN} more (--json lists them all)")


def _print_results(result, listed):
    results = result["uncovered_results"]
    cli.out.print(f"{len(results)} displayed results no claim or unchecked entry covers" + (":" if results and listed else ""))
    for display in results[:listed]:
        where = display["problem"] or "outside any problem"
        lines = f"{display['first']}" + (f"-{display['last']}" if display["last"] != display["first"] else "")
        cli.out.print(Text(printable(f"  line {lines} ({where}): {display['text'][:100]}", keep="")), soft_wrap=True)
    if 0 < listed < len(results):
        cli.out.print(f"  ... and {len(results) - listed} more (--json and --html list them all)")
