"""The machine-readable reports of a run: JSON and JUnit XML."""

from __future__ import annotations

import json
import platform
import xml.etree.ElementTree as ET
from collections import Counter

import hypothesis
import mpmath
import sympy

from harness import __version__, backends
from harness.language.verdicts import Verdict


def summary(results):
    counts = Counter(r["verdict"] for r in results)
    ok = sum(r["ok"] for r in results)
    return {"total": len(results), "ok": ok, "mismatches": len(results) - ok,
            **{str(v): counts.get(str(v), 0) for v in Verdict},
            "errata_confirmed": sum(1 for r in results if not r["expect"] and r["ok"]),
            "proof_rates": proof_rates(results)}


def proof_rates(results):
    """Of the claims expected to hold that have an equality to prove: how many each backend proves
    alone, and how many the run proved with all its backends together."""
    counted = [r for r in results if r["expect"] and r.get("proved_alone")]
    names = list(dict.fromkeys(name for r in counted for name in r["proved_alone"]))
    return {"claims": len(counted),
            "alone": {name: sum(1 for r in counted if r["proved_alone"].get(name)) for name in names},
            "together": sum(1 for r in counted if r["verdict"] == str(Verdict.PROVED))}


def versions(chosen=()):
    found = {"claimcheck": __version__, "sympy": sympy.__version__, "mpmath": mpmath.__version__,
             "hypothesis": hypothesis.__version__, "python": platform.python_version()}
    if "maxima" in chosen:
        found["maxima"] = backends.BACKENDS["maxima"].version()
    return found


def json_report(results, *, settings, seconds, unchecked=0, notice=None):
    return {
        "version": __version__,
        "run": {"seed": settings.seed, "samples": settings.samples, "timeout": settings.timeout,
                "backends": list(settings.backends), "notice": notice,
                "seconds": round(seconds, 2), "versions": versions(settings.backends), "unchecked_statements": unchecked},
        "claims": results,
        "summary": summary(results),
    }


def write_json(path, report):
    with open(path, "w", encoding="utf-8") as out:
        json.dump(report, out, indent=1, ensure_ascii=False)
        out.write("\n")


def write_junit(path, results, seconds):
    """One testsuite per problem file, one testcase per claim; a mismatch is a failure."""
    root = ET.Element("testsuites", name="claimcheck", tests=str(len(results)),
                      failures=str(sum(not r["ok"] for r in results)), time=f"{seconds:.3f}")
    by_file = {}
    for r in results:
        by_file.setdefault(r["file"], []).append(r)
    for file, group in by_file.items():
        suite = ET.SubElement(root, "testsuite", name=file, tests=str(len(group)),
                              failures=str(sum(not r["ok"] for r in group)),
                              time=f"{sum(r['seconds'] for r in group):.3f}")
        for r in group:
            stem, claim_id = r["id"].split("/", 1)
            case = ET.SubElement(suite, "testcase", classname=stem, name=claim_id, file=file, time=f"{r['seconds']:.3f}")
            expected = "holds" if r["expect"] else "is refuted"
            if not r["ok"]:
                failure = ET.SubElement(case, "failure", type=r["verdict"],
                                        message=f"expected the claim {expected}; verdict {r['verdict']}")
                failure.text = failure_text(r)
            props = ET.SubElement(case, "properties")
            ET.SubElement(props, "property", name="verdict", value=r["verdict"])
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)


def failure_text(r):
    """What a reader needs to see of a claim that did not meet its expectation."""
    lines = [f"{r['id']} ({r['kind']}): {r['text']}", f"verdict: {r['verdict']}", f"detail: {r['detail']}"]
    if r.get("counterexample"):
        example = r["counterexample"]
        point = ", ".join(f"{k} = {v}" for k, v in example.get("point", {}).items())
        lines.append(f"counterexample: {point or '(no free symbols)'}; lhs = {example.get('lhs')}, rhs = {example.get('rhs')}")
        for f in example.get("functions", []):
            lines.append(f"  with {f}")
    if r.get("erratum"):
        lines.append(f"erratum: {r['erratum']}")
    return "\n".join(lines)
