"""The SymPy backend: a ladder of simplification strategies, each under a time limit.

prove_zero(d) tries to reduce a difference to exactly 0. It answers "zero"
(with the strategy that did it), "nonzero" (it reduced to a nonzero number)
or "unknown" (no strategy decided within its time).
"""

from __future__ import annotations

import time

import sympy as sp

from harness.backends.result import SymbolicResult
from harness.language.vocabulary import MatrixExpEntry
from harness.limits import StrategyTimeout, time_limit

# What only doit evaluates: the ladder's first step, and never a "nonzero" before it.
DEFERRED = (sp.Integral, sp.Sum, sp.Limit, MatrixExpEntry)


def _rewrite_exp(d):
    return sp.simplify(sp.expand(d.rewrite(sp.exp)))


def _trig_expand(d):
    return sp.simplify(sp.expand_trig(d))


def _radsimp(d):
    return sp.simplify(sp.radsimp(sp.sqrtdenest(sp.powsimp(sp.together(d)))))


# Cheap and common first; each later step subsumes more and costs more.
STRATEGIES = (
    ("expand", sp.expand),
    ("cancel", lambda d: sp.cancel(sp.together(d))),
    ("trigsimp", lambda d: sp.trigsimp(sp.cancel(sp.together(d)))),
    ("simplify", sp.simplify),
    ("expand_trig", _trig_expand),
    ("rewrite_exp", _rewrite_exp),
    ("radsimp", _radsimp),
)


def _classify(value):
    if value == 0 or value.is_zero is True:
        return "zero"
    if value.is_number and not value.has(*DEFERRED):
        try:
            if abs(complex(value.evalf(30))) > 1e-20:
                return "nonzero"
        except (TypeError, ValueError):
            pass
    return None


def _residue(verdict, value):
    """The nonzero constant a difference reduced to, for the report."""
    return str(value)[:500] if verdict == "nonzero" else None


QUICK_STRATEGIES = ("expand", "cancel")


def prove(difference, where, *, budget, per_strategy, quick=False) -> SymbolicResult:
    """The backend's entry point: `where` conditions become symbol assumptions, then the ladder
    (quick: the cheap strategies only, integrals unevaluated)."""
    stronger = assumptions_from(where, difference.free_symbols)
    return prove_zero(difference.xreplace(stronger), budget=budget, per_strategy=per_strategy,
                      strategies=QUICK_STRATEGIES if quick else None)


def prove_zero(difference, *, budget, per_strategy, strategies=None) -> SymbolicResult:
    """Reduce `difference` to 0 with the first strategy that can, within the budget (seconds).

    strategies: names from STRATEGIES to try (default all); with a subset, integrals are not evaluated.
    """
    start = time.process_time()
    last = difference
    unevaluated = difference.has(*DEFERRED) and strategies is None
    try:
        with time_limit(min(per_strategy, budget)):
            last = difference.doit() if unevaluated else difference
        verdict = _classify(last)
        if verdict:
            return SymbolicResult(verdict, "doit" if unevaluated else "as written", time.process_time() - start,
                                  residue=_residue(verdict, last))
    except StrategyTimeout:
        pass
    except Exception:  # a SymPy failure on one step is only a failed strategy
        pass
    for name, strategy in STRATEGIES:
        if strategies is not None and name not in strategies:
            continue
        remaining = budget - (time.process_time() - start)
        if remaining <= 0:
            break
        try:
            with time_limit(min(per_strategy, remaining)):
                value = strategy(last)
        except StrategyTimeout:
            continue
        except Exception:
            continue
        verdict = _classify(value)
        if verdict:
            return SymbolicResult(verdict, name, time.process_time() - start, residue=_residue(verdict, value))
    return SymbolicResult("unknown", None, time.process_time() - start)


_FLAGS = {sp.StrictGreaterThan: "positive", sp.GreaterThan: "nonnegative", sp.StrictLessThan: "negative",
          sp.LessThan: "nonpositive", sp.Unequality: "nonzero"}
_KEPT = ("real", "integer", "positive", "nonnegative", "nonzero", "negative", "nonpositive")


def assumptions_from(conditions, symbols):
    """Substitutions that carry `where` conditions into SymPy's assumptions.

    `s > 0` (and >=, <, <=, !=) makes s a positive (...) symbol. A condition on an expression
    linear in one of its symbols, such as `t + beta < 0`, names the expression: t becomes
    n - beta with n a negative symbol. Other conditions only filter the samples.
    """
    substitutions: dict = {}
    for condition in conditions:
        if not isinstance(condition, sp.core.relational.Relational) or type(condition) not in _FLAGS:
            continue
        flag = _FLAGS[type(condition)]
        expr = (condition.lhs - condition.rhs).xreplace(substitutions)
        if expr.is_Symbol and expr in symbols:
            replacement = _stronger(expr, expr, flag)
            if replacement is not None:
                substitutions[_original(expr, substitutions)] = replacement
            continue
        for v in sorted(expr.free_symbols & set(symbols) - set(substitutions), key=str):
            coefficient = expr.coeff(v)
            rest = sp.expand(expr - coefficient * v)
            if coefficient in (1, -1) and not rest.has(v) and v.is_real:
                named = _stronger(sp.Dummy(f"{v.name}_where", real=True), v, flag)  # a fresh name: x_where may be declared
                if named is not None:
                    substitutions[v] = (named - rest) / coefficient
                break
    return substitutions


def _original(symbol, substitutions):
    for key, value in substitutions.items():
        if value == symbol:
            return key
    return symbol


def _stronger(symbol, base, flag):
    """A symbol named like `symbol`, with base's assumptions and the flag; None if they contradict."""
    assumptions: dict[str, bool] = {k: v for k, v in base.assumptions0.items() if v is True and k in _KEPT}
    if flag == "nonzero" and not base.is_real:
        assumptions["zero"] = False  # SymPy's nonzero means real and not zero: z != 0 leaves z complex
    else:
        assumptions[flag] = True
    if flag != "nonzero":
        assumptions["real"] = True
    try:
        return type(symbol)(symbol.name, **assumptions)
    except Exception:  # inconsistent assumptions (a positive symbol said to be negative): leave it alone
        return None
