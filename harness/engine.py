"""The engine a check uses: it decides equalities symbolically and by sampling.

A check turns its claim into Comparisons (groups of lhs = rhs pairs in time
form) and asks the engine for a verdict; the engine knows nothing of kinds.
"""

from __future__ import annotations

import time
import zlib
from collections.abc import Callable
from typing import Any

import sympy as sp

from harness import backends
from harness.backends.result import SymbolicResult
from harness.language.errors import SpecError
from harness.language.jet import to_jet
from harness.language.kinds import Comparison
from harness.language.verdicts import Outcome, Part, Verdict, describe_counterexample, describe_point
from harness.limits import StrategyTimeout, time_limit
from harness.numeric import evaluation as numeric
from harness.numeric import sampling
from harness.numeric.screen import Screen
from harness.settings import Settings, backend_title

QUICK_SECONDS = 2.0  # per part and backend, in the first, cheap pass
WALL_SHARE = 0.85   # symbolic work must end within this share of --timeout, in wall time: on a slow machine a
                    # claim then ends with what sampling found, instead of being cut by the runner's timeout
RECHECKED = 4  # the last points of a shrink rechecked before the first counterexample found (_rechecked_first)


class Engine:
    def __init__(self, claim, settings: Settings):
        self.claim = claim
        self.table = claim.problem.table
        self.settings = settings = backends.resolve(settings)
        self.backends = [backends.BACKENDS[name] for name in settings.backends or ()]
        self.spent = {b.name: 0.0 for b in self.backends}  # symbolic seconds, each in its backend's clock
        self.started = time.monotonic()
        self.seed = zlib.crc32(f"{settings.seed}:{claim.global_id}".encode())

    def symbolic_left(self, backend: backends.Backend) -> float:
        """Symbolic seconds left to a backend for this claim: sampling time does not count against it,
        but no more than the claim's wall time allows (a budget second may take up to wall_per_second)."""
        wall = self.settings.timeout * WALL_SHARE - (time.monotonic() - self.started)
        return min(self.settings.symbolic_budget - self.spent[backend.name], wall / backend.wall_per_second)

    def jet(self, expr: Any) -> Any:
        return to_jet(expr)

    # equalities --------------------------------------------------------------

    def compare(self, comparisons: list[Comparison], what: str = "part") -> Outcome:
        """A verdict per comparison. The cheap strategies go over every part first, so that one hard
        part (a derivation's first step, say) cannot spend the symbolic time of all the easy ones."""
        where = [self.jet(c) for c in self.claim.where]
        sides = [([self.jet(l) for l, _ in c.pairs], [self.jet(r) for _, r in c.pairs]) for c in comparisons]
        differences = [[l - r for l, r in zip(lhs, rhs)] for lhs, rhs in sides]
        proofs = [{b.name: self.prove(b, d, where, quick=True) for b in self.backends} for d in differences]
        searches = [self.sampler(lhs, rhs, where, c) for c, (lhs, rhs) in zip(comparisons, sides)]
        # Refutation first: the first points of each part's search come before any long symbolic work.
        samples = [search(proved=all(p.result == "zero" for p in proof.values()))
                   for search, proof in zip(searches, proofs)]
        # Each backend's full ladder, only where it can still change that backend's answer: a part with a
        # confirmed counterexample is refuted (the quick pass above has already looked for a conflict).
        for b in self.backends:
            # A counterexample that rests on a quadrature may be a missed narrow peak: the ladder still speaks.
            undecided = [i for i, proof in enumerate(proofs) if proof[b.name].result == "unknown"
                         and (samples[i].point is None or samples[i].rests_on_integral)]
            for n, i in enumerate(undecided):
                share = max(0.0, self.symbolic_left(b)) / (len(undecided) - n)
                full = self.prove(b, differences[i], where, budget=share)
                full.seconds += proofs[i][b.name].seconds
                proofs[i][b.name] = full
        # A part no backend has proved has its whole search: the points are then the evidence, not a check.
        for i, search in enumerate(searches):
            if samples[i].stopped and not any(p.result == "zero" for p in proofs[i].values()):
                samples[i] = search(whole=True)
        parts = [self._verdict(c.label, proof, found) for c, proof, found in zip(comparisons, proofs, samples)]
        return Outcome.of_parts(parts, what)

    def decide(self, comparison: Comparison) -> Part:
        return self.compare([comparison]).parts[0]

    def prove(self, backend: backends.Backend, differences: list, where: list, quick: bool = False,
              budget: float | None = None) -> SymbolicResult:
        """All differences zero, for one backend? (quick: its cheap strategies only, briefly)"""
        left = max(0.0, self.symbolic_left(backend))
        if quick:
            budget, per_strategy = min(left, QUICK_SECONDS), QUICK_SECONDS
        else:
            budget, per_strategy = left if budget is None else min(left, budget), self.settings.per_strategy
        result = backends.prove_group(backend, differences, where, budget=budget, per_strategy=per_strategy, quick=quick)
        self.spent[backend.name] += result.seconds
        return result

    def sampler(self, lhs: list, rhs: list, where: list,
                comparison: Comparison) -> Callable[..., sampling.SearchResult]:
        """The search for a counterexample to one part, set up once: search(proved=False, whole=False).
        proved: every backend has reduced it to zero, so that the sanity samples are all the search has (a
        check on the backends); else it stops at as many valid points, a first look before the backends'
        full ladders, unless whole. A point is judged once (a whole search meets the first look's again)."""
        exprs, families = sampling.concretize(lhs + rhs + [c for c in where], self.table)
        n = len(lhs)
        values, conditions = exprs[:2 * n], exprs[2 * n:]
        declarations = self._declarations(values + conditions, families)
        symbols = list(declarations)
        sides = numeric.Sides(list(zip(values[:n], values[n:])), symbols)
        condition_check = numeric.Conditions(conditions, symbols)
        integral = any(v.has(sp.Integral) for v in values)
        tolerance = (numeric.REL_TOL, 0)  # no absolute floor: rounding is measured against the terms of each side
        probe = _probe(sides, condition_check, tolerance, integral)
        judged: dict = {}

        def remembered(point):
            key = tuple(point.items())
            if key not in judged:
                judged[key] = probe(point)
            return judged[key]

        size = sampling.domain_size(declarations.values())
        special = sampling.singular_points(values + conditions, symbols)

        def search(proved: bool = False, whole: bool = False) -> sampling.SearchResult:
            sanity = self.settings.sanity_samples
            wanted = sanity if proved and self.backends else self.settings.samples
            enough = None if whole or not self.backends or sanity >= wanted else sanity
            result = sampling.search(remembered, declarations, samples=wanted, seed_value=self.seed,
                                     special=special, shrink=self.settings.shrink, enough=enough)
            result.needed = min(wanted, size) if size is not None else wanted
            result.rests_on_integral = integral
            if result.point is not None and not integral:  # the first whose digits survive 200 digits, or none
                result.point, result.info = next(((point, info) for point, info in _rechecked_first(result.failures)
                                                  if self._recheck(sides, point, info, tolerance)), (None, None))
            if result.point is not None:
                result.counterexample = self._counterexample(result, families, len(comparison.pairs))
            return result

        return search

    @staticmethod
    def _recheck(sides, point, info, tolerance):
        """A counterexample once more, far above the precision it settled at: a cancellation deeper than the
        precisions compared inside one term may still look stable at both."""
        i, previous = info["component"], info["values"]
        try:
            values = sides(point, max(4 * numeric.CONFIRM_DPS, 2 * info["dps"]))[i]
        except numeric.InvalidPoint:
            return False
        if not (numeric.agreement(*values, *tolerance) == "disagree" and numeric.settled(values, previous)):
            return False
        # Last, the difference by SymPy's own adaptive precision: mpmath may compute an exact zero as 0 at every
        # precision tried, through a cancellation deeper than all of them (a generic function's exp term at t = 1000).
        certified = sides.certified_difference(i, point)
        if certified is NotImplemented:
            return True
        return certified is not None and abs(certified) > tolerance[0] * max(abs(values[0]), abs(values[1]))

    def _declarations(self, exprs, families):
        free = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
        known = {**self.table.declarations, **self.claim.declarations}
        for family in families.values():
            known.update(family.coefficients)
        missing = sorted(str(s) for s in free if s not in known)
        if missing:
            raise SpecError(f"cannot sample {', '.join(missing)}: no declaration",
                            hint="a bound variable may have escaped its integral or sum")
        return {s: known[s] for s in sorted(free, key=lambda s: s.name)}

    def _counterexample(self, result, families, n_pairs):
        point = _shown(result.point)
        example = {"point": point, "lhs": result.info["lhs"], "rhs": result.info["rhs"]}
        if n_pairs > 1:
            example["component"] = result.info["component"]
        if families:
            example["functions"] = [family.describe(self.table.functions[name], result.point)
                                    for name, family in families.items()]
        return example

    def _verdict(self, label, proofs, found) -> Part:
        """One part's verdict from each backend's answer and the sampling (see Verdict)."""
        zero = [r for r in proofs.values() if r.result == "zero"]
        nonzero = [r for r in proofs.values() if r.result == "nonzero"]
        part = Part(label, Verdict.INCONCLUSIVE, symbolic=[r.as_dict() for r in proofs.values()],
                    valid_samples=found.valid, proved_by=[r.backend for r in zero],
                    examples=[_shown(point) for point in found.examples])
        if zero and nonzero:
            part.verdict = Verdict.CONFLICT
            part.detail = (f"{_by(zero)} reduces the difference to 0, but {_by(nonzero)} to the nonzero constant "
                           f"{nonzero[0].residue}")
            return part
        if found.error and found.point is None:
            part.detail = f"sampling failed ({found.error}) after {found.valid} valid samples"
            return part
        if found.point is not None:
            part.counterexample = found.counterexample
            shown = describe_counterexample(found.counterexample)
            if zero:
                part.verdict = Verdict.CONFLICT
                part.detail = f"{_by(zero)} reduces the difference to 0, but at {shown}"
            else:
                part.verdict = Verdict.REFUTED
                part.detail = f"counterexample at {shown}"
        elif zero:
            part.verdict = Verdict.PROVED
            part.detail = f"{_by(zero)}; {found.valid} samples agree"
        elif nonzero:
            part.detail = (f"{_by(nonzero)} reduces the difference to the nonzero constant {nonzero[0].residue}, "
                           "but no sample confirms it")
        elif found.valid >= found.needed:
            part.verdict = Verdict.NUMERIC
            part.detail = f"no symbolic proof; {found.valid} samples agree"
        else:
            part.detail = f"no symbolic proof and only {found.valid} valid samples of {found.needed} needed"
        return part

    # single numbers ------------------------------------------------------------

    def value(self, label: str, expr: Any, target: Any, rel_tol: Any, abs_tol: Any) -> Part:
        """A numeric answer: expr and target evaluated at 30+ digits, compared with the tolerance."""
        start = time.perf_counter()
        exprs = [self.jet(expr), self.jet(target)]
        free = sorted(set().union(*(e.free_symbols for e in exprs)), key=str)
        if free:
            raise SpecError(f"a value claim must fix every symbol with 'given'; free: {', '.join(map(str, free))}")
        try:
            with time_limit(max(1.0, self.settings.timeout * 0.8)):
                computed, expected = numeric.Evaluator(exprs, [])({}, numeric.CONFIRM_DPS)
        except numeric.InvalidPoint as exc:
            return Part(label, Verdict.ERROR, f"cannot evaluate: {exc}")
        except StrategyTimeout:
            return Part(label, Verdict.INCONCLUSIVE, "numeric evaluation timed out")
        seconds = time.perf_counter() - start
        ok = numeric.close(computed, expected, rel_tol, abs_tol)
        sides = f"computed {numeric.show(computed)}, claimed {numeric.show(expected)}"
        info = [{"backend": "mpmath", "result": "within tolerance" if ok else "outside tolerance",
                 "strategy": f"{numeric.CONFIRM_DPS} digits", "seconds": round(seconds, 4)}]
        if ok:
            return Part(label, Verdict.PROVED, sides, symbolic=info)
        return Part(label, Verdict.REFUTED, sides, {"point": {}, "lhs": numeric.show(computed),
                                                      "rhs": numeric.show(expected)}, symbolic=info)

    # a quantity that must not vanish identically -----------------------------------

    def nonvanishing(self, label: str, expr: Any) -> Part:
        """Holds when expr is not identically zero: a sample point where it is nonzero."""
        e = self.jet(expr)
        proofs = [self.prove(b, [e], [], budget=5.0) for b in self.backends]
        symbolic_info = [p.as_dict() for p in proofs]
        zero = [p for p in proofs if p.result == "zero"]
        exprs, families = sampling.concretize([e], self.table)
        declarations = self._declarations(exprs, families)
        sides = numeric.Sides([(exprs[0], sp.Integer(0))], list(declarations))

        def probe(point):  # a "failure" here is the nonzero value we are looking for
            try:  # zero means zero against the size of its terms, whatever their scale
                verdict = numeric.judge(sides, point)
            except numeric.InvalidPoint:
                return None
            return verdict if verdict is None or verdict is True else {"value": numeric.show(verdict[1][0])}

        # A witness is not shrunk: shrinking would push it towards the smallest nonzero value.
        found = sampling.search(probe, declarations, samples=self.settings.samples, seed_value=self.seed, shrink=False)
        part = Part(label, Verdict.INCONCLUSIVE, symbolic=symbolic_info, valid_samples=found.valid)
        if found.point is not None:  # one point where it is nonzero proves that it is not identically zero
            point = _shown(found.point)
            witness = f"nonzero, e.g. {found.info['value']} at {describe_point(point, empty='any point')}"
            if zero:
                part.verdict = Verdict.CONFLICT
                part.detail = f"{_by(zero)} reduces it to 0, but it is {witness}"
            else:
                part.verdict, part.detail = Verdict.PROVED, witness
        elif zero:
            part.verdict, part.detail = Verdict.REFUTED, f"it is identically zero ({_by(zero)})"
            part.counterexample = {"point": {}, "lhs": "0", "rhs": "0"}
        elif found.valid < min(self.settings.samples, sampling.domain_size(declarations.values()) or self.settings.samples):
            part.detail = f"only {found.valid} valid samples, all zero"
        else:
            part.verdict, part.detail = Verdict.REFUTED, "zero at every sample point"
            part.counterexample = {"point": {}, "lhs": "0", "rhs": "nonzero"}
        return part


def _rechecked_first(failures):
    """The failures a search met, in the order they are rechecked: the shrunk counterexample, the last few points
    the shrink went through, then the first one found. A shrink may end on a point simpler than it is sound
    (an exact cancellation inside a term at small integers), where the disagreement, real elsewhere, cannot
    be certified: the claim is then refuted at the last point that can be, not left inconclusive."""
    last = failures[::-1][:RECHECKED]
    return last + [failure for failure in failures[:1] if failure not in last]


def _probe(sides, condition_check, tolerance, integral):
    """What sampling.search asks at a point: None (not a valid point), True (the sides agree) or the
    confirmed disagreement."""
    rel_tol, abs_tol = tolerance
    screen = Screen(sides, rel_tol)
    # A quadrature at hundreds of digits is slow, and its noise is its own tolerance, not the precision's.
    max_dps = 2 * numeric.CONFIRM_DPS if integral else numeric.MAX_DPS

    def probe(point):
        if not condition_check.hold(point):
            return None
        if screen(point):  # clear agreement in double precision; anything else is mpmath's to judge
            return True
        try:  # a disagreement counts only once its digits are stable as the precision rises
            verdict = numeric.judge(sides, point, rel_tol, abs_tol, max_dps=max_dps)
        except numeric.InvalidPoint:
            return None
        if verdict is None or verdict is True:
            return verdict  # None: the digits never settled, not a counterexample and not a valid sample
        i, values, dps = verdict
        return {"component": i, "lhs": numeric.show(values[0]), "rhs": numeric.show(values[1]),
                "values": values, "dps": dps}

    return probe


def _shown(point):
    """A sample point as the reports show it: the declared names only (not the coefficients of a function family)."""
    return {s.name: numeric.show(v) for s, v in point.items() if "." not in s.name}


def _by(results):
    """'SymPy (expand) and Maxima (ratsimp)': the backends of these results, with their strategies."""
    return " and ".join(f"{backend_title(r.backend)} ({r.strategy})" for r in results)
