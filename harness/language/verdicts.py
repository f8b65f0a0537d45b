"""Verdicts, and what a check reports: an Outcome made of Parts."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum


class Verdict(StrEnum):
    PROVED = "proved"              # a symbolic backend reduced the difference to 0; no counterexample
    NUMERIC = "numeric"            # no symbolic proof, but every valid sample agrees
    REFUTED = "refuted"            # a confirmed counterexample
    CONFLICT = "conflict"          # symbolic 0 but a confirmed counterexample: a CAS or domain problem
    INCONCLUSIVE = "inconclusive"  # too few valid samples, or out of time
    ERROR = "error"                # the spec or its evaluation failed


HOLDS = (Verdict.PROVED, Verdict.NUMERIC)

# What each verdict means, in the words of `claimcheck explain` and the README's Verdicts.
MEANINGS = {
    Verdict.PROVED: "a computer algebra system reduced the difference of the two sides to 0, and no sample "
                    "point contradicts it",
    Verdict.NUMERIC: "no computer algebra system could reduce the difference to 0, but every valid sample point "
                     "agrees: strong evidence, not a proof",
    Verdict.REFUTED: "a sample point where the two sides differ, confirmed at raised precision, or two terms "
                     "or sides whose dimensions differ",
    Verdict.CONFLICT: "a computer algebra system reduces the difference to 0 but a confirmed sample point "
                      "contradicts it (or two systems disagree): a backend or a declaration is wrong",
    Verdict.INCONCLUSIVE: "no proof and too few valid sample points, or out of time",
    Verdict.ERROR: "the spec could not be evaluated",
}


# What follows from an erratum (a claim with `expect: false`), in the order a reader wants them.
CONSEQUENCES = {
    "result": "the text's answer, or a conclusion it states, is wrong",
    "step": "an intermediate line is wrong, but the text's result is right (corrected later, or two slips cancel)",
    "rounding": "a number rounded or truncated past what the data justify, or a sign convention",
}


CONSEQUENCE_LABELS = {"result": "wrong result", "step": "wrong step", "rounding": "rounding"}


def describe_consequences(counts: dict) -> str:
    """'3 wrong results, 52 wrong steps, 7 roundings': errata by consequence, as every report words them."""
    return ", ".join(f"{counts.get(name, 0)} {label}{'' if counts.get(name, 0) == 1 else 's'}"
                     for name, label in CONSEQUENCE_LABELS.items())


def is_ok(expect: bool, verdict: Verdict) -> bool:
    return verdict in HOLDS if expect else verdict == Verdict.REFUTED


def expectation(expect: bool) -> str:
    """What a claim is expected to do, in the words of every report: 'holds' or 'is refuted'."""
    return "holds" if expect else "is refuted"


def describe_point(point: dict, empty: str = "(no free symbols)") -> str:
    """A sample point as every report shows it: 'a = 1, b = 2'."""
    return ", ".join(f"{name} = {value}" for name, value in point.items()) or empty


def describe_counterexample(example: dict) -> str:
    """'a = 1, b = 2; lhs = 3, rhs = 4': a counterexample's point and both sides."""
    return f"{describe_point(example.get('point') or {})}; lhs = {example.get('lhs')}, rhs = {example.get('rhs')}"


@dataclass
class Part:
    """The verdict on one equality of a claim: a derivation step, one equation, one matrix."""

    label: str
    verdict: Verdict
    detail: str = ""
    counterexample: dict | None = None
    symbolic: list = field(default_factory=list)  # per backend: result, strategy, seconds
    valid_samples: int = 0
    proved_by: list | None = None  # an equality: the backends that reduced it to 0 (None: not an equality)
    examples: list = field(default_factory=list)  # a few valid sample points, name -> value

    def as_dict(self) -> dict:
        return {"label": self.label, "verdict": str(self.verdict), "detail": self.detail,
                "counterexample": self.counterexample, "symbolic": self.symbolic,
                "valid_samples": self.valid_samples, "proved_by": self.proved_by, "examples": self.examples}


@dataclass
class Outcome:
    verdict: Verdict
    detail: str = ""
    counterexample: dict | None = None
    parts: list = field(default_factory=list)
    failing_part: int | None = None  # index into parts of the part that decided a failure
    dimensions: dict | None = None   # the dimension check (harness/language/dimensions.py), None: not declared

    @classmethod
    def of_parts(cls, parts: list[Part], what: str = "part") -> Outcome:
        """A claim holds when every part holds; otherwise its verdict is that of its first failing part."""
        for index, part in enumerate(parts):
            if part.verdict not in HOLDS:
                label = f"{what} {index + 1}" if len(parts) > 1 else part.label
                return cls(part.verdict, f"{label} ({part.label}): {part.detail}" if len(parts) > 1 else part.detail,
                           part.counterexample, parts, index)
        verdict = Verdict.PROVED if all(p.verdict == Verdict.PROVED for p in parts) else Verdict.NUMERIC
        details = "; ".join(f"{p.label}: {p.detail}" for p in parts) if len(parts) > 1 else (parts[0].detail if parts else "")
        return cls(verdict, details, None, parts)

    def proved_alone(self, backends: tuple[str, ...] | None) -> dict[str, bool] | None:
        """Per backend: would it alone have proved this claim (each equality reduced to 0 by it, and
        the claim proved)? None when the claim has no equality for a backend to prove."""
        equalities = [p for p in self.parts if p.proved_by is not None]
        if not equalities:
            return None
        proved = self.verdict == Verdict.PROVED
        return {b: proved and all(b in (p.proved_by or ()) for p in equalities) for b in backends or ()}

    @classmethod
    def error(cls, detail: str) -> Outcome:
        return cls(Verdict.ERROR, detail)
