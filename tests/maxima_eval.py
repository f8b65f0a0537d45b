"""Maxima's numeric value of an expression at a point, for the tests that check the translation
against mpmath (the harness itself never asks Maxima for numbers)."""

from __future__ import annotations

import re

import mpmath
import sympy as sp

from harness.backends.maxima import (
    MaximaCrashed,
    MaximaError,
    MaximaSession,
    NameTable,
    assumption_code,
    result_statement,
    session,
    to_maxima,
)
from harness.numeric.evaluation import exact


def _bfloat_to_mpf(text):
    text = text.strip()
    if not re.fullmatch(r"-?[0-9.]+(b[-+]?[0-9]+)?|-?[0-9]+", text):
        raise MaximaCrashed(f"not a number: {text!r}")
    return mpmath.mpf(text.replace("b", "e"))


def evaluate(expr, point, *, dps=30, timeout=30.0, maxima: MaximaSession | None = None):
    """Maxima's value of expr at point (symbol -> number), as an mpmath number at `dps` digits.

    The point is substituted in Maxima (so that Maxima's own functions are what
    is evaluated); integrals, sums and limits are evaluated symbolically first.
    Raises MaximaError when there is no numeric value.
    """
    names = NameTable()
    expr = sp.sympify(expr)
    code = to_maxima(expr, names)
    declarations = "".join(f"errcatch({s})$\n" for s in assumption_code([expr], (), names))
    subs = ", ".join(f"{names.symbol(s)} = {to_maxima(exact(v), names)}" for s, v in point.items())
    maxima = maxima or session()
    request = (
        "cc_end()$\ncc_begin()$\n" + declarations +
        f"cc_r: errcatch(block([fpprec: {dps + 15}, cc_v],\n"
        f"  cc_v: subst([{subs}], {code}),\n"
        f"  cc_v: ev(cc_v, nouns),\n"
        f"  cc_v: rectform(bfloat(cc_v)),\n"
        f"  [bfloat(realpart(cc_v)), bfloat(imagpart(cc_v))]))$\n"
        "cc_end()$\n"
        + result_statement('if cc_r = [] then "error" else "ok"',
                           'if cc_r = [] then "" else string(first(cc_r)[1])',
                           'if cc_r = [] then "" else string(first(cc_r)[2])'))
    reply = maxima.request(request, timeout)
    status, re_text, im_text = (reply.fields + ["", "", ""])[:3]
    if status != "ok":
        raise MaximaError(f"maxima could not evaluate it: {names.show(reply.chatter)[-300:]}")
    with mpmath.workdps(dps):
        re_v, im_v = _bfloat_to_mpf(re_text), _bfloat_to_mpf(im_text)
        return re_v if im_v == 0 else mpmath.mpc(re_v, im_v)