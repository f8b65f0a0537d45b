"""The commands of the claim language, which check nothing: `lint` (specs, dimensions, vacuous claims),
`kinds` and `schema`. They load the language layer only."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click
from rich.text import Text

from harness.cli import _load, _nothing_selected, err, main, out
from harness.language import schema
from harness.language.errors import printable
from harness.language.kinds import all_kinds


@main.command()
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--strict", is_flag=True, help="Exit 1 when a claim checks nothing (a vacuous claim), not only warn.")
def lint(paths, strict):
    """Validate the specs under PATHS, and their dimensions, without checking them; warn of vacuous claims."""
    problems = _load(paths)
    n = sum(len(p.claims) for p in problems)
    if not n:
        _nothing_selected(problems, None, None)
    errors = _dimension_errors(problems)
    from harness.language.vacuity import library_findings
    vacuous = library_findings(problems)
    for finding in vacuous:  # in the style of the dimension warnings
        err.print(Text("vacuous claim ", style="yellow") + Text(f"{finding.claim.file}: {finding.claim.id}: "
                                                               f"{finding.detail}: it checks nothing"), soft_wrap=True)
    if errors:
        err.print(f"{errors} claim(s) expected to hold are dimensionally inconsistent")
    if vacuous and strict:
        err.print(f"{len(vacuous)} claim(s) check nothing (--strict)")
    if errors or (vacuous and strict):
        sys.exit(1)
    out.print(f"{len(problems)} file(s), {n} claim(s): all valid" + (f"; {len(vacuous)} claim(s) check nothing "
                                                                      "(warnings)" if vacuous else ""))


def _dimension_errors(problems):
    """Print each claim that fails the dimension check (a warning for a claim expected to be refuted);
    the number expected to hold."""
    from harness.language import dimensions
    errors = 0
    for claim in (c for p in problems if p.dimensions is not None for c in p.claims):
        result = dimensions.check_claim(claim)
        if result["consistent"]:
            continue
        errors += claim.expect
        label = Text("dimension error ", style="red") if claim.expect else Text("dimension warning ", style="yellow")
        err.print(label + Text(f"{claim.file}: {claim.id}: {result['detail']}"
                               + ("" if claim.expect else " (the claim is expected to be refuted)")), soft_wrap=True)
    return errors


@main.command()
def kinds():
    """List the claim kinds and their fields."""
    for name, k in sorted(all_kinds().items()):
        click.echo(f"{name}: {k.summary}")
        for field_name, f in k.fields.items():
            click.echo(f"    {field_name}{'' if f.required else ' (optional)'}: {f.description}")


@main.command("schema")
@click.option("--write", is_flag=True,
              help="Rewrite harness/language/claim.schema.json of the source checkout this claimcheck runs from.")
@click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True, path_type=Path), metavar="FILE",
              help="Write the schema to FILE instead of printing it.")
def schema_command(write, output):
    """Print the JSON Schema of the claim format (draft-07, for editors: see the README's Editor support)."""
    text = json.dumps(schema.full_schema(), indent=2) + "\n"
    if write and output is None:
        output = schema.checkout_copy()
        if output is None:  # an installed package: its files belong to the package manager
            raise click.UsageError(f"--write rewrites the schema of a claimcheck source checkout, and this "
                                   f"claimcheck is installed at {schema.SHIPPED.parent.parent}; "
                                   f"use --output FILE to write the schema elsewhere")
    if output is None:
        click.echo(text, nl=False)
        return
    try:
        output.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise click.UsageError(printable(f"cannot write {str(output)!r}: {exc}", keep="")) from None
