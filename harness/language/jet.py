"""Carrying out the calculus that parsing deferred, over expressions in jet form."""

from __future__ import annotations

import sympy as sp

MAX_PASSES = 4


def evaluate_derivatives(expr):
    """Carry out derivatives and substitutions, leaving integrals, sums and limits alone.

    Integrals are evaluated symbolically only by the symbolic backend, under its
    time limit; sampling evaluates them numerically.
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(evaluate_derivatives)
    # Until nothing changes: a derivative carried out can leave a new Subs (the chain rule through a
    # generic function's argument, d/da L(q + a eta) at a = 0), which one pass does not revisit.
    for _ in range(MAX_PASSES):
        done = expr.replace(lambda e: isinstance(e, (sp.Derivative, sp.Subs)), lambda e: e.doit(deep=False))
        if done == expr:
            break
        expr = done
    return expr


def evaluate_all(value):
    """evaluate_derivatives over a claim's parsed fields: expressions, matrices, lists, tuples, dicts."""
    if isinstance(value, dict):
        return {k: evaluate_all(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(evaluate_all(v) for v in value)
    if isinstance(value, (sp.Basic, sp.MatrixBase)):
        return evaluate_derivatives(value)
    return value


def to_jet(expr):
    """A claim's expression ready to check: its derivatives carried out.

    Expressions are built in jet form already (symbols.py); what is left is the calculus the
    parser deferred.
    """
    return evaluate_derivatives(sp.sympify(expr))
