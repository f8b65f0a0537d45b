"""Mutation analysis: the slips a solution manual makes, made in each claim expected to hold, and checked.

A mutant is the claim as written with one slip in one expression: the expression's text is read by Python's
`ast` (as the whitelist parser reads it; nothing is evaluated), one operator rewrites one node of the tree,
and `ast.unparse` writes it back. The mutant is a copy of the claim's YAML with that text, loaded by the real
loader (a mutant it refuses is "invalid") and checked by the real runner, with the run's verdict cache and
executor. A mutant the check refutes is killed; one it proves (or finds numerically true) survived: either the
slip does not change the claim (an equivalent mutant: the obvious ones are found symbolically before checking,
and not counted), or the claim is weak there. A claim's strength is killed / (killed + survived).
"""

from __future__ import annotations

import ast
import copy
import dataclasses
import hashlib
import random
import time
from decimal import Decimal

import sympy as sp

from harness.audit.slips import ELEMENTARY, Printed, bound_names, replaced, slots
from harness.backends.sympy_ladder import prove_zero
from harness.language import latex, vocabulary
from harness.language.errors import SpecError
from harness.language.fields import EXPR, Equations, ExprList
from harness.language.jet import evaluate_all
from harness.language.kinds import all_kinds
from harness.language.parser import EQUALS
from harness.language.spec import _load_claim
from harness.language.symbols import derivative_name
from harness.language.verdicts import HOLDS, Verdict
from harness.limits import StrategyTimeout, time_limit

VERSION = 1
DEFAULT_PER_CLAIM = 6
EQUIVALENCE_SECONDS = 2.0  # CPU seconds to show a mutant equivalent to its claim (the calculus deferred, then quick proofs)
OPERATORS = {  # name -> what the slip is, in the README's words
    "sign": "a sign flipped: one term of a sum (or a whole side, or a function's argument) negated",
    "drop-term": "one term of a sum dropped",
    "drop-factor": "one factor (or divisor) of a product dropped",
    "coefficient": "an integer coefficient changed by one",
    "exponent": "an exponent changed: an integer by one, another negated, a square root taken away",
    "swap-symbol": "one occurrence of a symbol replaced by another declared one (the same dimension first)",
    "sin-cos": "a function swapped for its partner: sin/cos, tan/cot, sec/csc, sinh/cosh, tanh/coth, asin/acos",
    "last-digit": "a decimal number off by one unit of its last printed digit",
    "step": "one step of a derivation altered by one of the slips above",
    "equation": "one equation of a set (equations of motion, constraints) altered by one of the slips above",
}
KILLED, SURVIVED, EQUIVALENT, UNDECIDED = "killed", "survived", "equivalent", "undecided"


class _Env:
    """What the operators of one claim know: its problem's names and dimensions, the names it uses."""

    def __init__(self, claim, rng):
        self.table, self.rng = claim.problem.table, rng
        self.dims = claim.problem.dimensions or {}
        self.used, self.bound, self.partners = set(), set(), {}

    def _base(self, name):
        symbol = self.table.names.get(name)
        coordinate, order = self.table.jet.get(symbol, (symbol, 0))
        return (coordinate.name if isinstance(coordinate, sp.Symbol) else name), order

    def partner(self, name):
        """The symbol a slip would write for this one: of the same derivative order, the same dimension
        first, then one sharing its first letter, then one the claim uses; ties by the claim's seed."""
        if name not in self.partners:
            base, order = self._base(name)
            coordinates = set(self.table.coordinates)
            pool = [derivative_name(c, order) if order else c for c in sorted(coordinates)] if order else [
                n for n in sorted(self.table.names) if self._base(n)[1] == 0 and n != "t"]
            pool = [n for n in pool if n != name and n in self.table.names]
            score = lambda n: ((self.dims.get(self._base(n)[0]) == self.dims.get(base) and base in self.dims) * 4
                               + (n[:1] == name[:1]) * 2 + (n in self.used))
            best = max(map(score, pool), default=None)
            self.partners[name] = self.rng.choice([n for n in pool if score(n) == best]) if pool else None
        return self.partners[name]


# ---- the expressions of a claim, and writing one back -----------------------------------------------------

def _admits_expression(schema):
    if schema == EXPR:
        return True
    if isinstance(schema, dict):
        return any(_admits_expression(v) for v in schema.values())
    if isinstance(schema, list):
        return any(_admits_expression(v) for v in schema)
    return False


def _leaves(value, path):
    if isinstance(value, dict) and set(value) == {"tex"}:
        yield path, value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _leaves(item, (*path, key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _leaves(item, (*path, i))
    elif isinstance(value, (str, int, float)) and not isinstance(value, bool):
        yield path, value


def expression_fields(claim):
    """(path, operator group, is an equation, value as written) of every expression of the claim: its kind's
    expression fields, then its given definitions. The group is "step" for a derivation's steps, "equation"
    for an equation of a set, else None (the elementary operators by their own names)."""
    found = []
    for name, field_type in all_kinds()[claim.kind].fields.items():
        if name in claim.raw and _admits_expression(field_type.schema_fragment):
            group = ("equation" if isinstance(field_type, Equations) or name == "constraints" else
                     "step" if isinstance(field_type, ExprList) and name == "steps" else None)
            for path, value in _leaves(claim.raw[name], (name,)):
                found.append((path, group, isinstance(field_type, Equations), value))
    for name, value in (claim.raw.get("given") or {}).items():
        if not isinstance(value, bool) and isinstance(value, (str, int, float, dict)):
            found.append((("given", name), None, False, value))
    return found


def field_label(path):
    """steps.2 (1-based, as the reports number steps), given.v, lhs, equations.theta1."""
    return ".".join(str(p + 1) if isinstance(p, int) else str(p) for p in path)


def _trees(claim, value, equation):
    """The ast trees of a written value (two for 'lhs = rhs'), each float constant keeping its printed form."""
    if isinstance(value, dict):
        local = set(claim.names) | set(claim.raw.get("given") or {})
        table = claim.problem.table
        declared = lambda name: name in local or table.lookup(name) is not None
        function = lambda name: (name in table.functions or name in vocabulary.FUNCTIONS) and name not in local
        return latex.translate(value["tex"], declared, function)
    if not isinstance(value, str):
        return [ast.Constant(value)]
    trees = []
    for part in (EQUALS.split(value) if equation else [value]):
        text = part.strip()
        tree = ast.parse(text, mode="eval").body
        for node in ast.walk(tree):  # a decimal keeps its printed digits, in the mutant and for last-digit
            if isinstance(node, ast.Constant) and type(node.value) is float:
                segment = ast.get_source_segment(text, node) or repr(node.value)
                node.value = Printed(Decimal(segment.replace("_", "")), segment)
        trees.append(tree)
    return trees


def _written(trees, original):
    if len(trees) == 1 and isinstance(trees[0], ast.Constant) and isinstance(original, (int, float)):
        value = trees[0].value  # a YAML number stays one; a decimal with its digits is quoted, as a value's are
        return str(value) if isinstance(value, Printed) else value
    return " = ".join(ast.unparse(t) for t in trees)


def _with(raw, path, value):
    """A deep copy of the raw claim with the value at path replaced."""
    raw = copy.deepcopy(raw)
    holder = raw
    for key in path[:-1]:
        holder = holder[key]
    holder[path[-1]] = value
    return raw


# ---- the mutants of a claim ---------------------------------------------------------------------------------

@dataclasses.dataclass
class Candidate:
    operator: str  # the group: step, equation, or the slip itself
    slip: str      # the elementary operator
    path: tuple
    what: str
    build: object  # () -> the field's new written value


@dataclasses.dataclass
class Mutant:
    claim: object  # the mutant, loaded: a harness.language.spec.Claim
    operator: str
    slip: str
    field: str
    what: str
    original: str
    text: str
    status: str | None = None
    record: dict | None = None

    def as_dict(self):
        record = self.record or {}
        detail = record.get("detail") or ""
        return {"id": self.claim.global_id, "operator": self.operator, "slip": self.slip, "field": self.field,
                "what": self.what, "original": self.original, "mutant": self.text, "status": self.status,
                "verdict": record.get("verdict"), "by_dimensions": detail.startswith("dimensions:"),
                "detail": detail[:300] or None, "seconds": record.get("seconds"), "cached": record.get("cached", False)}


def claim_seed(seed, global_id):
    """The seed of a claim's choice of mutants: the run's seed and a digest of its id (never hash())."""
    return seed * 1_000_003 + int.from_bytes(hashlib.sha256(global_id.encode("utf-8")).digest()[:8], "big")


def candidates(claim, rng):
    """Every slip the operators can make in the claim's expressions, in a fixed order."""
    env, leaves = _Env(claim, rng), []
    for path, group, equation, value in expression_fields(claim):
        try:
            trees = _trees(claim, value, equation)
        except (SpecError, SyntaxError, ValueError, RecursionError):
            continue  # the loader reads what this cannot; a value it cannot read is not mutated
        leaves.append((path, group, value, trees))
        for tree in trees:
            env.used |= {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
            env.bound |= bound_names(tree)
    found = []
    for path, group, value, trees in leaves:
        for side, tree in enumerate(trees):
            where = ("left side: ", "right side: ")[side] if len(trees) == 2 else ""
            for index, slot in enumerate(slots(tree)):
                for name, operator in ELEMENTARY.items():
                    for what, new in operator(slot, env):
                        if ast.dump(new) == ast.dump(slot.node):
                            continue  # a slip that writes the same tree (1 of 1/2 dropped)
                        build = (lambda trees=trees, side=side, index=index, new=new, value=value:
                                 _written([replaced(t, index, new) if s == side else t for s, t in enumerate(trees)],
                                          value))
                        found.append(Candidate(group or name, name, path, where + what, build))
    return found


def _round_robin(lists):
    lists = [list(items) for items in lists]
    while any(lists):
        for items in lists:
            if items:
                yield items.pop(0)


def spread(found, rng):
    """The candidates in the order they are tried: one operator after another, each spread over the fields."""
    groups = {}
    for c in found:
        groups.setdefault(c.operator, {}).setdefault(c.path, []).append(c)
    queues = []
    for operator in sorted(groups):
        fields = groups[operator]
        for items in fields.values():
            rng.shuffle(items)
        paths = sorted(fields, key=repr)
        rng.shuffle(paths)
        queues.append(list(_round_robin(fields[p] for p in paths)))
    rng.shuffle(queues)
    return list(_round_robin(queues))


def load_mutant(claim, raw, mutant_id):
    """The mutant's YAML through the real loader, expected to hold; its id <claim id>~<operator>@<field>:<n>.
    Its YAML id is a slug the schema accepts (the loader validates it)."""
    raw = {k: v for k, v in raw.items() if k not in ("expect", "erratum", "consequence", "corrects")}
    raw["id"] = f"{claim.id}-mutant-{mutant_id.rsplit(':', 1)[-1]}"
    return dataclasses.replace(_load_claim(claim.problem, raw, 0), id=mutant_id)


def mutants_of(claim, seed, per_claim=DEFAULT_PER_CLAIM):
    """At most per_claim mutants of the claim, chosen from seed and its id, and how many the loader refused."""
    rng = random.Random(claim_seed(seed, claim.global_id))
    chosen, invalid, seen = [], 0, {_key(claim.raw)}
    for c in spread(candidates(claim, rng), rng):
        if len(chosen) >= per_claim or invalid >= 4 * per_claim:
            break
        try:
            value = c.build()
        except (RecursionError, ValueError, TypeError):
            continue
        raw = _with(claim.raw, c.path, value)
        if _key(raw) in seen:
            continue
        seen.add(_key(raw))
        label = field_label(c.path)
        try:
            loaded = load_mutant(claim, raw, f"{claim.id}~{c.operator}@{label}:{len(chosen) + 1}")
        except (SpecError, RecursionError, ValueError, TypeError):
            invalid += 1
            continue
        chosen.append(Mutant(loaded, c.operator, c.slip, label, c.what, _text(_at(claim.raw, c.path)), _text(value)))
    return chosen, invalid


def _key(raw):
    return repr(raw)


def _at(raw, path):
    for key in path:
        raw = raw[key]
    return raw


def _text(value):
    return value["tex"] if isinstance(value, dict) else str(value)


# ---- equivalent mutants ----------------------------------------------------------------------------------------

class _Differs(Exception):
    pass


def _pairs(a, b):
    """The pairs of expressions of two claims' parsed fields, or _Differs when their shapes differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        if list(a) != list(b):
            raise _Differs
        return [p for k in a for p in _pairs(a[k], b[k])]
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        if len(a) != len(b):
            raise _Differs
        return [p for x, y in zip(a, b) for p in _pairs(x, y)]
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        if not (isinstance(a, sp.MatrixBase) and isinstance(b, sp.MatrixBase) and a.shape == b.shape):
            raise _Differs
        return list(zip(a, b))
    if isinstance(a, sp.Basic) and isinstance(b, sp.Basic):
        return [(a, b)]
    if a != b:
        raise _Differs
    return []


def _differs_at_a_point(d, rng):
    """True when d is clearly nonzero at a rational point of its symbols' domains (a cheap first look)."""
    point = {}
    for s in d.free_symbols:
        value = sp.Integer(rng.randint(2, 9)) if s.is_integer else sp.Rational(rng.randint(3, 97), 37)
        point[s] = -value if s.is_negative or s.is_nonpositive else value
    try:
        value = complex(d.xreplace(point).evalf(30))
    except (TypeError, ValueError, ZeroDivisionError, AttributeError):
        return False
    return abs(value) > 1e-12 and value == value


def equivalent(evaluated, mutant, rng):
    """Whether the mutant says what the claim says: each of its fields the same expression, or one whose
    difference from the claim's the quick strategies of the SymPy ladder reduce to 0. evaluated: the claim's
    fields with their derivatives carried out. False when it cannot tell within EQUIVALENCE_SECONDS."""
    try:
        with time_limit(EQUIVALENCE_SECONDS):
            pairs = [(a, b) for a, b in _pairs(evaluated, evaluate_all(mutant.claim.fields)) if a != b]
            differences = [sp.sympify(a - b) for a, b in pairs]
            if any(_differs_at_a_point(d, rng) for d in differences):
                return False
    except (StrategyTimeout, _Differs, Exception):
        return False
    budget = EQUIVALENCE_SECONDS / max(1, len(differences))
    return all(prove_zero(d, budget=budget, per_strategy=budget / 2,
                          strategies=("expand", "cancel", "trigsimp")).result == "zero" for d in differences)


def _evaluated(claim):
    try:
        with time_limit(EQUIVALENCE_SECONDS):
            return evaluate_all(claim.fields)
    except (StrategyTimeout, Exception):
        return None


# ---- the analysis: the claims, then their mutants, through the runner ------------------------------------------

def _status(verdict):
    if verdict == str(Verdict.REFUTED):
        return KILLED
    return SURVIVED if verdict in HOLDS else UNDECIDED


def _checked(claims, settings, jobs, cache, executor, progress, what):
    """The runner's records of the claims, in their order (progress(total, what): on_done, a context manager)."""
    from contextlib import nullcontext
    from harness.runner import run_claims
    if not claims:
        return []
    with progress(len(claims), what) if progress else nullcontext(None) as done:
        return run_claims(claims, settings, jobs, on_done=done, cache=cache, executor=executor)


def analyse(claims, settings, *, per_claim=DEFAULT_PER_CLAIM, jobs=1, cache=None, executor=None, progress=None):
    """The mutation report of the claims: those expected to hold are checked first; of each that holds, at
    most per_claim mutants (chosen from settings.seed), the equivalent ones set aside, the others checked."""
    start = time.perf_counter()
    measured = [c for c in claims if c.expect]
    originals = _checked(measured, settings, jobs, cache, executor, progress, "claims")
    entries, to_check = [], []
    for claim, record in zip(measured, originals):
        entry = {"id": claim.global_id, "kind": claim.kind, "file": claim.file, "verdict": record["verdict"],
                 "skipped": None, "mutants": [], "invalid": 0, "explained": claim.raw.get("survivors")}
        entries.append(entry)
        if record["verdict"] not in HOLDS:
            entry["skipped"] = f"the claim itself is {record['verdict']}"
            continue
        mutants, entry["invalid"] = mutants_of(claim, settings.seed, per_claim)
        if not mutants:
            entry["skipped"] = "no slip applies to its expressions"
        evaluated, rng = _evaluated(claim), random.Random(claim_seed(settings.seed, claim.global_id))
        for mutant in mutants:
            entry["mutants"].append(mutant)
            if evaluated is not None and equivalent(evaluated, mutant, rng):
                mutant.status = EQUIVALENT
            else:
                to_check.append(mutant)
    mutant_start = time.perf_counter()
    # A mutant needs its verdict only: its counterexample, still confirmed at 50 digits, is not shrunk.
    unshrunk = dataclasses.replace(settings, shrink=False)
    for mutant, record in zip(to_check, _checked([m.claim for m in to_check], unshrunk, jobs, cache, executor,
                                                  progress, "mutants")):
        mutant.record, mutant.status = record, _status(record["verdict"])
    seconds = time.perf_counter() - start
    every = [m for e in entries for m in e["mutants"]]
    claims_out = [_claim_entry(e) for e in entries]
    return {"format": "claimcheck-mutation", "version": VERSION,
            "run": {"seed": settings.seed, "per_claim": per_claim, "samples": settings.samples,
                    "timeout": settings.timeout, "backends": list(settings.backends or ()), "seconds": round(seconds, 3),
                    "mutant_seconds": round(time.perf_counter() - mutant_start, 3), "checked": len(to_check),
                    "mutants_per_second": round(len(to_check) / max(1e-9, time.perf_counter() - mutant_start), 3),
                    "errata_skipped": len(claims) - len(measured)},
            "totals": _totals(every, claims_out),
            "operators": {name: _counts([m for m in every if m.operator == name])
                          for name in OPERATORS},
            "claims": claims_out}


def _rate(killed, survived):
    return round(killed / (killed + survived), 4) if killed + survived else None


def _counts(mutants):
    counts = {status: sum(1 for m in mutants if m.status == status) for status in (KILLED, SURVIVED, EQUIVALENT,
                                                                                      UNDECIDED)}
    return {"mutants": len(mutants), **counts, "kill_rate": _rate(counts[KILLED], counts[SURVIVED])}


def _totals(mutants, claims_out):
    return {"claims": len(claims_out), "measured": sum(1 for c in claims_out if c["strength"] is not None),
            "skipped": sum(1 for c in claims_out if c["skipped"]), "invalid": sum(c["invalid"] for c in claims_out),
            "with_survivors": sum(1 for c in claims_out if c["survived"]),
            "unexplained": sum(1 for c in claims_out if c["survived"] and not c["explained"]), **_counts(mutants)}


def _claim_entry(entry):
    """A claim's result: how many of its mutants were killed, and which survived, were equivalent, undecided."""
    mutants = entry["mutants"]
    listed = [m.as_dict() for m in mutants]
    of = lambda status: [m for m in listed if m["status"] == status]
    killed = len(of(KILLED))
    return {**entry, "mutants": len(mutants), "killed": killed, "killed_by_dimensions":
            sum(1 for m in of(KILLED) if m["by_dimensions"]), "survived": of(SURVIVED), "equivalent": of(EQUIVALENT),
            "undecided": of(UNDECIDED), "strength": _rate(killed, len(of(SURVIVED))), "details": listed}


def report_error(data):
    """Why data is not a mutation report (`claimcheck mutate --json`), or None."""
    if not isinstance(data, dict) or data.get("format") != "claimcheck-mutation":
        return "no 'format: claimcheck-mutation'"
    if not isinstance(data.get("claims"), list) or not all(isinstance(c, dict) and isinstance(c.get("id"), str)
                                                           for c in data["claims"]):
        return "'claims' is not a list of claims with ids"
    return None
