"""The Maxima proof ladder: strategies (ratsimp, trigsimp, trigreduce, ...), each under its own time
limit, returning a SymbolicResult with backend="maxima"."""

from __future__ import annotations

import sympy as sp

from harness.backends.maxima.errors import (
    MaximaCrashed,
    MaximaError,
    MaximaTimeout,
    MaximaTranslationError,
    MaximaUnavailable,
)
from harness.backends.maxima.process import MaximaSession, available, result_statement, session
from harness.backends.maxima.translator import NameTable, assumption_code, to_maxima
from harness.backends.result import SymbolicResult

BACKEND = "maxima"

# (name, Maxima expression of cc_e); cc_skip means "not applicable here". The branch-choosing ones (radcan, logcontract) run
# only when cc_safe(cc_e) holds: every non-integer power has a base Maxima knows to be
# positive, every log a positive argument, no inverse function, no complex symbol;
# factor-real only when cc_real(cc_e) holds (see there).
STRATEGIES = (
    ("ratsimp", "ratsimp(cc_e)"),
    ("trigsimp", "trigsimp(ratsimp(cc_e))"),
    # trigreduce simplifies asin(sin(x)) to x (whatever triginverses says): not with inverse functions
    ("trigreduce", ("if freeof(asin, acos, atan, acot, asec, acsc, asinh, acosh, atanh, acoth, atan2, cc_e) "
                    "then ratsimp(trigreduce(cc_e)) else cc_skip")),
    ("trigexpand", "trigsimp(ratsimp(trigexpand(cc_e)))"),
    ("exponentialize", "ratsimp(rectform(exponentialize(cc_e)))"),
    ("fullratsimp", "fullratsimp(cc_e)"),
    ("algebraic", "ev(fullratsimp(cc_e), algebraic: true)"),
    ("rectform", "trigsimp(ratsimp(rectform(cc_e)))"),
    ("factor", "factor(cc_e)"),
    # sqrt(u^2) = abs(u), decided by the assumptions: sound only when every symbol is real and every
    # root a square root (domain: real would take (-8)^(1/3) as -2, SymPy's principal root is not)
    # (checked on the factored form, whose radicands are the ones domain: real rewrites)
    ("factor-real", "block([cc_f: scanmap(factor, cc_e)], if cc_real(cc_f) then ratsimp(ev(cc_f, domain: real)) else cc_skip)"),
    # and then radicands polynomial in sin and cos made canonical (cc_real excludes inverse functions)
    ("factor-real-trigreduce",
     "block([cc_f: scanmap(factor, cc_e)], if cc_real(cc_f) then ratsimp(trigreduce(ev(cc_f, domain: real))) else cc_skip)"),
    ("radcan", "if cc_safe(cc_e) then radcan(cc_e) else cc_skip"),
    ("logcontract", "if cc_safe(cc_e) then ratsimp(radcan(logcontract(cc_e))) else cc_skip"),
    ("exponentialize-radcan", "block([cc_x: exponentialize(cc_e)], if cc_safe(cc_x) then radcan(cc_x) else cc_skip)"),
)


QUICK_STRATEGIES = ("ratsimp", "trigsimp")


def prove(difference, where, *, budget, per_strategy, quick=False) -> SymbolicResult:
    """The backend's entry point (quick: the cheap strategies only, integrals unevaluated)."""
    return prove_zero(difference, budget=budget, per_strategy=per_strategy, assumptions=where,
                      strategies=QUICK_STRATEGIES if quick else None)


def prove_zero(difference, *, budget, per_strategy, assumptions=(), strategies=None,
               maxima: MaximaSession | None = None) -> SymbolicResult:
    """Reduce `difference` to 0 in Maxima with the first strategy that can, within `budget` seconds.

    `assumptions` are `where` conditions (SymPy relations); symbol assumptions
    (positive, integer, real, ...) come from the symbols themselves. The result
    is "zero" (strategy: the one that did it), "nonzero" (Maxima reduced it to a
    nonzero number) or "unknown"; the residue says why when nothing decided.
    strategies: names from STRATEGIES to try (default all); with a subset, integrals,
    sums and limits are not evaluated.
    """
    attempt = _Attempt(maxima or session(), budget, per_strategy)
    difference = sp.sympify(difference)
    if difference == 0:
        return attempt.result("zero", "as written")
    if not available():
        return attempt.result("unknown", residue="maxima is not installed")
    try:
        attempt.translate(difference, assumptions)
    except MaximaTranslationError as exc:
        return attempt.result("unknown", residue=f"not translated: {exc}")
    except Exception as exc:  # a SymPy failure while inspecting the expression
        return attempt.result("unknown", residue=f"not translated: {type(exc).__name__}: {exc}")
    # Step 0: the expression as loaded, with its nouns (integrals, sums, limits) evaluated if any.
    attempt.with_nouns = strategies is None and difference.has(sp.Integral, sp.Sum, sp.Limit, sp.Product)
    ladder = [("nouns" if attempt.with_nouns else "as written", "cc_e0")]
    ladder += [(name, code) for name, code in STRATEGIES if strategies is None or name in strategies]
    try:
        return attempt.climb(ladder)
    except MaximaUnavailable as exc:
        return attempt.result("unknown", residue=str(exc))
    finally:
        _cleanup(attempt.maxima)


_CLASSIFY = result_statement('if cc_r = [] then "error" elseif first(cc_r) = cc_skip then "skipped" '
                             'else cc_classify(first(cc_r))',
                             'if cc_r = [] then "" else cc_show(first(cc_r))')


class _OutOfTime(Exception):
    """Loading the expression took the rest of the budget."""


class _Attempt:
    """One prove_zero: the expression loaded in Maxima's context, and the strategies tried on it."""

    def __init__(self, maxima, budget, per_strategy):
        self.maxima, self.budget, self.per_strategy = maxima, budget, per_strategy
        self.start = maxima.charged
        self.names = NameTable()
        self.notes, self.last_residue = [], None
        self.generation = None  # the Maxima process the expression is loaded in
        self.with_nouns = False

    def elapsed(self):
        return self.maxima.charged - self.start  # the seconds charged to this proof's requests

    def result(self, verdict, strategy=None, residue=None):
        return SymbolicResult(verdict, strategy, self.elapsed(), backend=BACKEND, residue=residue)

    def translate(self, difference, assumptions):
        self.code = to_maxima(difference, self.names)
        setup = assumption_code([difference], assumptions, self.names)
        self.context = "cc_begin()$\n" + "".join(f"errcatch({s})$\n" for s in setup)

    def climb(self, ladder):
        """The result of the first strategy that decides, or "unknown" with what each one said."""
        for name, code in ladder:
            remaining = self.budget - self.elapsed()
            if remaining <= 0:
                self.notes.append("budget exhausted")
                break
            try:
                answer = self.attempt(name, code, min(self.per_strategy, remaining))
            except MaximaTimeout:
                self.notes.append(f"{name}: timeout")
                self.with_nouns = self.with_nouns and name != "nouns"  # reload it as written
                continue
            except MaximaCrashed as exc:
                self.notes.append(f"{name}: {exc}")
                continue
            except _OutOfTime:
                break
            if answer is not None:
                return answer
        residue = "; ".join(([f"residue: {self.last_residue[:500]}"] if self.last_residue else []) + self.notes)
        return self.result("unknown", residue=residue or None)

    def attempt(self, name, code, limit):
        """One strategy: its result when it decides, None when it does not."""
        if self.maxima.generation != self.generation or not self.maxima.alive():
            limit = self.load(limit)
            if limit <= 0:
                raise _OutOfTime
        reply = self.maxima.request(f"cc_e: cc_e0$\ncc_r: errcatch({code})$\n" + _CLASSIFY, limit)
        verdict, shown = (reply.fields + ["", ""])[:2]
        if verdict in ("zero", "nonzero"):
            return self.result(verdict, name, residue=self.names.show(shown) if verdict == "nonzero" else None)
        if verdict == "error":
            self.notes.append(f"{name}: maxima error {self.names.show(reply.chatter)[-200:]!r}")
        elif verdict == "unknown":
            self.last_residue = self.names.show(shown)
        elif verdict != "skipped":  # skipped: a branch-choosing strategy where it is not known to be safe
            self.notes.append(f"{name}: garbage {verdict[:100]!r}")
        return None

    def load(self, limit):
        """Set up the context and the expression in a fresh process (first use, or after a restart);
        the seconds left of `limit` for the strategy."""
        body = f"cc_e0: {self.code}$\n"
        if self.with_nouns:
            body += "cc_ev: errcatch(ev(cc_e0, nouns))$\ncc_e0: if cc_ev = [] then cc_e0 else first(cc_ev)$\n"
        self.maxima.request("kill(cc_e0, cc_e, cc_r)$\ncc_end()$\n" + self.context + body
                            + result_statement('"loaded"'), limit)
        self.generation = self.maxima.generation
        return min(self.per_strategy, self.budget - self.elapsed())


def _cleanup(maxima):
    """Forget the claim's facts and values (the next request starts from a clean context)."""
    if maxima.alive():
        try:
            maxima.request("kill(cc_e0, cc_e, cc_r)$\ncc_end()$\n" + result_statement('"clean"'), 5.0)
        except MaximaError:
            pass
