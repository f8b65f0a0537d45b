"""The machine-readable reports of a run: JSON and JUnit XML."""

from __future__ import annotations

import json
import os
import tempfile
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import jsonschema

from harness import __version__, backends
from harness.language.errors import printable
from harness.language.verdicts import CONSEQUENCES, Verdict, describe_counterexample, expectation


def summary(results):
    counts = Counter(r["verdict"] for r in results)
    ok = sum(r["ok"] for r in results)
    return {"total": len(results), "ok": ok, "mismatches": len(results) - ok,
            **{str(v): counts.get(str(v), 0) for v in Verdict},
            "errata_confirmed": sum(1 for r in results if not r["expect"] and r["ok"]),
            "errata_by_consequence": errata_by_consequence(results),
            "proof_rates": proof_rates(results)}


def errata_by_consequence(results):
    """Of the confirmed errata: how many are a wrong result of the text, a wrong step, a rounding."""
    confirmed = Counter(r.get("consequence") for r in results if not r["expect"] and r["ok"])
    return {name: confirmed.get(name, 0) for name in CONSEQUENCES}


def proof_rates(results):
    """Of the claims expected to hold that have an equality to prove: how many each backend proves
    alone, and how many the run proved with all its backends together."""
    counted = [r for r in results if r["expect"] and r.get("proved_alone")]
    names = list(dict.fromkeys(name for r in counted for name in r["proved_alone"]))
    return {"claims": len(counted),
            "alone": {name: sum(1 for r in counted if r["proved_alone"].get(name)) for name in names},
            "together": sum(1 for r in counted if r["verdict"] == str(Verdict.PROVED))}


def json_report(results, *, settings, seconds, unchecked=0, notice=None):
    settings = backends.resolve(settings)
    return {
        "version": __version__,
        "run": {"seed": settings.seed, "samples": settings.samples, "timeout": settings.timeout,
                "backends": list(settings.backends or ()), "notice": notice,
                "seconds": round(seconds, 2), "versions": backends.versions(settings.backends), "unchecked_statements": unchecked},
        "claims": results,
        "summary": summary(results),
    }


# Characters that are unsafe in a terminal or not allowed in XML 1.0: C0 controls, DEL, C1 controls (0x9b is
# a CSI on many terminals), lone surrogates, and the noncharacters U+FFFE and U+FFFF.
def write_atomic(path, data: bytes):
    """Write the whole file or nothing: a temporary file in the same folder, renamed into place."""
    path = Path(path)
    descriptor, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(descriptor, "wb") as out:
            out.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # mkstemp makes it private; a report is as readable as any file
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_json(path, report):
    # Lone surrogates: backslashreplace writes them as the JSON escape \udXXX, which reads back as the same text.
    text = json.dumps(report, indent=1, ensure_ascii=False) + "\n"
    write_atomic(path, text.encode("utf-8", "backslashreplace"))


def write_junit(path, results, seconds):
    """One testsuite per problem file, one testcase per claim; a mismatch is a failure."""
    clean = printable  # XML 1.0 allows no control character but tab, newline and carriage return
    root = ET.Element("testsuites", name="claimcheck", tests=str(len(results)),
                      failures=str(sum(not r["ok"] for r in results)), time=f"{seconds:.3f}")
    by_file = {}
    for r in results:
        by_file.setdefault(r["file"], []).append(r)
    for file, group in by_file.items():
        suite = ET.SubElement(root, "testsuite", name=clean(file), tests=str(len(group)),
                              failures=str(sum(not r["ok"] for r in group)),
                              time=f"{sum(r['seconds'] for r in group):.3f}")
        for r in group:
            stem, claim_id = r["id"].split("/", 1)
            case = ET.SubElement(suite, "testcase", classname=clean(stem), name=clean(claim_id), file=clean(file),
                                 time=f"{r['seconds']:.3f}")
            if not r["ok"]:
                failure = ET.SubElement(case, "failure", type=clean(r["verdict"]),
                                        message=clean(f"expected the claim {expectation(r['expect'])}; verdict {r['verdict']}"))
                failure.text = clean(failure_text(r))
            props = ET.SubElement(case, "properties")
            ET.SubElement(props, "property", name="verdict", value=clean(r["verdict"]))
    write_atomic(path, ET.tostring(root, encoding="utf-8", xml_declaration=True))


def failure_text(r):
    """What a reader needs to see of a claim that did not meet its expectation."""
    lines = [f"{r['id']} ({r['kind']}): {r['text']}", f"verdict: {r['verdict']}", f"detail: {r['detail']}"]
    if r.get("counterexample"):
        example = r["counterexample"]
        lines.append(f"counterexample: {describe_counterexample(example)}")
        for f in example.get("functions", []):
            lines.append(f"  with {f}")
    if r.get("erratum"):
        lines.append(f"erratum: {r['erratum']}")
    return "\n".join(lines)


# The shape of a saved JSON report, as far as `claimcheck report` and the HTML page rely on it: a saved report is
# data from anywhere, checked once before it is rendered.
_TEXT, _OPTIONAL_TEXT = {"type": "string"}, {"type": ["string", "null"]}
_SCALAR = {"type": ["string", "number", "boolean", "null"]}
_COUNT = {"type": "integer", "minimum": 0, "maximum": 10 ** 15}
_SECONDS = {"type": ["number", "null"], "minimum": 0, "maximum": 1e15}  # finite: the page formats it
_EXAMPLE = {"type": ["object", "null"], "properties": {
    "point": {"type": ["object", "null"], "additionalProperties": _SCALAR}, "lhs": _SCALAR, "rhs": _SCALAR,
    "component": _SCALAR, "functions": {"type": ["array", "null"], "items": _SCALAR}}}
_PART = {"type": "object", "properties": {
    "label": _TEXT, "verdict": _TEXT, "detail": _TEXT, "counterexample": _EXAMPLE,
    "valid_samples": {"type": ["integer", "null"], "minimum": 0, "maximum": 10 ** 15},
    "examples": {"type": ["array", "null"], "items": {"type": "object", "additionalProperties": _SCALAR}},
    "symbolic": {"type": ["array", "null"], "items": {"type": "object", "properties": {
        "backend": _TEXT, "strategy": _OPTIONAL_TEXT, "result": _OPTIONAL_TEXT, "seconds": _SECONDS}}}}}
_MATH = {"type": "object", "properties": {
    "label": _TEXT, "field": _TEXT, "index": {"type": ["integer", "null"], "minimum": 0, "maximum": 10 ** 15},
    "key": _OPTIONAL_TEXT, "mathml": _OPTIONAL_TEXT, "text": _OPTIONAL_TEXT, "error": _OPTIONAL_TEXT,
    "tex": _OPTIONAL_TEXT}}
_DIMENSIONS = {"type": ["object", "null"], "required": ["consistent"],  # null: the file declares no dimensions
               "properties": {"consistent": {"type": "boolean"}, "detail": _OPTIONAL_TEXT}}
_SOURCE = {"type": "object", "required": ["document", "chapter", "problem", "page"],
           "properties": {key: _SCALAR for key in ("document", "chapter", "problem", "page")}}
_CLAIM = {"type": "object", "required": ["id", "file", "kind", "expect", "verdict", "ok", "source", "text", "detail"],
          "properties": {
              "id": {"type": "string", "pattern": "^[^/]+/"}, "file": _TEXT, "kind": _TEXT,
              "expect": {"type": "boolean"}, "verdict": {"enum": [str(v) for v in Verdict]}, "ok": {"type": "boolean"},
              "source": _SOURCE,
              "title": _OPTIONAL_TEXT, "text": _TEXT, "note": _OPTIONAL_TEXT, "erratum": _OPTIONAL_TEXT,
              "corrects": _OPTIONAL_TEXT, "steps": {"type": ["array", "null"], "items": _PART},
              "failing_step": {"type": ["integer", "null"], "minimum": 0, "maximum": 10 ** 15},
              "proved_alone": {"type": ["object", "null"], "additionalProperties": {"type": "boolean"}},
              "counterexample": _EXAMPLE, "detail": _TEXT, "seconds": _SECONDS,
              "math": {"type": ["array", "null"], "items": _MATH}, "cached": {"type": "boolean"},
              "dimensions": _DIMENSIONS, "consequence": {"enum": [*CONSEQUENCES, None]}}}
_RUN = {"type": "object", "required": ["seed", "samples", "timeout", "seconds"], "properties": {
    "seed": _SCALAR, "samples": _SCALAR, "timeout": _SCALAR, "seconds": _SECONDS, "notice": _OPTIONAL_TEXT,
    "backends": {"type": "array", "items": _TEXT}, "unchecked_statements": _SCALAR,
    "versions": {"type": ["object", "null"], "additionalProperties": _SCALAR}}}
_TOTALS = ["total", "ok", "mismatches", *(str(v) for v in Verdict), "errata_confirmed"]
_SUMMARY = {"type": "object", "required": _TOTALS, "properties": {
    **{key: _COUNT for key in _TOTALS},
    "errata_by_consequence": {"type": "object", "additionalProperties": _COUNT},
    "proof_rates": {"type": ["object", "null"], "required": ["claims", "alone", "together"], "properties": {
        "claims": _COUNT, "alone": {"type": "object", "additionalProperties": _COUNT}, "together": _COUNT}}}}
REPORT_SCHEMA = {"$schema": "https://json-schema.org/draft/2020-12/schema", "type": "object",
                 "required": ["run", "claims"],
                 "properties": {"version": _SCALAR, "run": _RUN, "claims": {"type": "array", "items": _CLAIM},
                                "summary": _SUMMARY}}


def report_error(data):
    """Why the data is not a JSON report that can be rendered (the first problem, and where), or None."""
    error = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(REPORT_SCHEMA).iter_errors(data))
    if error is None:
        return None
    where = "".join(f"[{part}]" if isinstance(part, int) else f".{part}" for part in error.absolute_path)
    message = error.message if len(error.message) <= 200 else error.message[:200] + "…"
    return f"{where.lstrip('.') or 'the report'}: {message}"
