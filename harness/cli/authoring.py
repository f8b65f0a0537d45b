"""The commands that help write claims: `new` (a skeleton spec) and `explain` (why a claim's verdict is what it is)."""

from __future__ import annotations

from pathlib import Path

import click
from rich.text import Text

from harness import cli
from harness.cli import _backend_option, _load, _samples_option, _seed_option, _timeout_option, main
from harness.language.errors import printable
from harness.language.verdicts import expectation
from harness.settings import Settings

EXPLAIN_WIDTH = 600  # characters of one parsed field that `explain` shows


@main.command()
@click.argument("claim_id")
@click.argument("paths", nargs=-1, type=click.Path())
@_samples_option
@_seed_option
@_timeout_option
@_backend_option
def explain(claim_id, paths, samples, seed, timeout, backend):
    """Check one claim (CLAIM_ID: file stem/claim id, or a unique part of it) and show why its verdict is what it
    is: its parsed fields, each backend's strategies and residue, the sample points, the counterexample."""
    from harness import backends
    from harness.language.verdicts import MEANINGS, Verdict
    from harness.runner import run_claims
    # Only a file with a claim the id may name is parsed; the others are read as outlines (their claims' ids).
    candidate = lambda outline: any(claim_id in c.global_id for c in outline.claims)
    claims = [c for p in _load(paths, unparsed=lambda outline: not candidate(outline)) for c in p.claims]
    chosen = [c for c in claims if c.global_id == claim_id] or [c for c in claims if claim_id in c.global_id]
    if len(chosen) != 1:
        found = ", ".join(c.global_id for c in chosen[:10]) if chosen else "none"
        raise click.UsageError(printable(f"{claim_id!r} names {len(chosen)} claims, not one ({found})", keep=""))
    claim = chosen[0].parse()
    try:
        settings = Settings(samples=samples, seed=seed, timeout=timeout, backends=backends.choose(backend))
    except backends.BackendUnavailable as exc:
        raise click.UsageError(str(exc)) from None
    _show_claim(claim)
    (result,) = run_claims([claim], settings, jobs=1)
    verdict = Verdict(result["verdict"])
    cli.out.print(Text(f"\nverdict: {verdict}", style="bold") + Text(
        f" ({MEANINGS[verdict]}); expected: {expectation(claim.expect)}, so {'ok' if result['ok'] else 'a MISMATCH'}"),
        soft_wrap=True)
    cli.out.print(Text(printable(result["detail"] or "")), soft_wrap=True)
    if not (result["detail"] or "").startswith("dimensions: "):
        cli.out.print(Text(printable(_dimension_line(result.get("dimensions")))), soft_wrap=True)
    for index, part in enumerate(result["steps"] or []):
        _show_part(index, part)


def _dimension_line(found):
    if found is None:
        return "dimensions: not checked (the file does not declare dimensions)"
    if not found["consistent"]:
        return f"dimensions: inconsistent: {found['detail']}"
    detail = found["detail"]
    return f"dimensions: consistent ({detail})" if detail else "dimensions: consistent"


def _show_claim(claim):
    from harness.language.jet import evaluate_all
    source = claim.problem.source
    lines = [f"{claim.global_id} ({claim.kind}) in {claim.file}",
             f"source: {source['document']}, chapter {source['chapter']}, problem {source['problem']}, "
             f"page {source['page']}", f"text: {claim.text}"]
    lines += [f"{label}: {value}" for label, value in (("note", claim.note), ("erratum", claim.erratum)) if value]
    lines.append("fields, with `given` substituted and derivatives carried out:")
    for name, value in evaluate_all(claim.fields).items():
        if value is not None:
            text = str(value)
            lines.append(f"  {name}: {text[:EXPLAIN_WIDTH]}{' ...' if len(text) > EXPLAIN_WIDTH else ''}")
    for line in lines:
        cli.out.print(Text(printable(line)), soft_wrap=True)


def _show_part(index, part):
    from harness.language.verdicts import describe_counterexample, describe_point
    from harness.settings import backend_title
    lines = [f"\n{index + 1}. {part['label']}: {part['verdict']}"]
    for attempt in part.get("symbolic") or []:
        how = f" by {attempt['strategy']}" if attempt.get("strategy") else ""
        lines.append(f"   {backend_title(attempt['backend'])}: {attempt['result']}{how} in {attempt['seconds']:.2f} s")
        if attempt.get("residue"):
            residue = attempt["residue"].removeprefix("residue: ")
            lines.append(f"     what it could not reduce: {residue[:EXPLAIN_WIDTH]}")
    if part.get("counterexample"):
        lines.append(f"   counterexample: {describe_counterexample(part['counterexample'])}")
        lines += [f"     with {f}" for f in part["counterexample"].get("functions") or []]
    examples = "; ".join(describe_point(p, empty="(no free symbols)") for p in part.get("examples") or [])
    lines.append(f"   {part.get('valid_samples', 0)} valid sample point(s)" + (f", e.g. {examples}" if examples else ""))
    for line in lines:
        cli.out.print(Text(printable(line)), soft_wrap=True)


SKELETON = Path(__file__).parent.parent / "language" / "skeleton.yaml"  # the body of a new problem file


@main.command()
@click.argument("problem")
@click.option("--document", help="The source document (default: the one document of the library's files).")
@click.option("--chapter", type=click.IntRange(0), help="The chapter (default: PROBLEM's number before the dot).")
@click.option("--page", type=click.IntRange(1), default=1, show_default=True, help="The page the problem starts on.")
@click.option("--title", help="The problem's title; it also names the file.")
@click.option("--root", type=click.Path(file_okay=False), default="problems", show_default=True,
              help="The library's folder.")
def new(problem, document, chapter, page, title, root):
    """Write a skeleton spec file for PROBLEM (such as 5.15) in its chapter's folder of the library."""
    import re

    import yaml
    root = Path(root)
    documents = _library_documents(root)
    if document is None:
        if len(documents) != 1:
            raise click.UsageError(f"give --document: the library under {root} has "
                                   f"{'no' if not documents else len(documents)} document(s)")
        document = next(iter(documents))
    if chapter is None:
        head = problem.split(".")[0]
        if not head.isdigit():
            raise click.UsageError(f"give --chapter: {problem!r} does not start with a chapter number")
        chapter = int(head)
    slug = re.sub(r"[^a-z0-9]+", "-", (title or "").lower()).strip("-")
    name = f"{problem}-{'-'.join(slug.split('-')[:6])}" if slug else problem
    path = root / documents.get(document, document) / f"ch{chapter:02d}" / f"{name}.yaml"
    if path.exists():
        raise click.UsageError(f"{path} exists already: claimcheck new never overwrites a file")
    header = yaml.safe_dump({"source": {"document": document, "chapter": chapter, "problem": problem, "page": page},
                             "title": title or f"TODO: the title of problem {problem}"},
                            sort_keys=False, default_flow_style=None, allow_unicode=True, width=120)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(header + SKELETON.read_text(encoding="utf-8"), encoding="utf-8")
    cli.out.print(Text(printable(f"wrote {path}: edit it, then `claimcheck lint {path}` and `claimcheck run {path}`",
                             keep="")), soft_wrap=True)


def _library_documents(root):
    """document name -> its folder under root, from the first spec file of each folder."""
    import yaml
    found = {}
    for folder in sorted(p for p in root.iterdir() if p.is_dir()) if root.is_dir() else ():
        first = next(iter(sorted(folder.rglob("*.yaml"))), None)
        try:
            source = yaml.safe_load(first.read_text(encoding="utf-8"))["source"] if first else None
        except (OSError, yaml.YAMLError, TypeError, KeyError):
            continue
        if isinstance(source, dict) and isinstance(source.get("document"), str):
            found.setdefault(source["document"], folder.name)
    return found


