"""Integrability of Pfaffian constraints, by Frobenius: dw_a ^ w_1 ^ ... ^ w_m = 0 for every a."""


import sympy as sp

from harness.language.errors import SpecError
from harness.language.fields import EXPR, Field, Flag
from harness.language.kinds import Comparison, kind
from harness.language.verdicts import Outcome, Part, Verdict

_FORM = {"type": "object", "minProperties": 1, "propertyNames": {"type": "string"}, "additionalProperties": EXPR}


class Pfaffians(Field):
    """One form {variable: coefficient of d(variable)}, or a list of them for several constraints."""

    schema_fragment = {"anyOf": [_FORM, {"type": "array", "minItems": 1, "items": _FORM}]}

    def parse(self, value, parser):
        forms = value if isinstance(value, list) else [value]
        parsed = []
        for form in forms:
            one = {}
            for name, text in form.items():
                variable = parser.table.symbol_named(name)
                if variable is None:
                    raise SpecError(f"{name!r} is not a declared symbol or coordinate", field=name)
                one[variable] = parser.expression(text)
            parsed.append(one)
        return parsed


def _sign(sequence):
    """Sign of the permutation that sorts a sequence of distinct integers."""
    sign, items = 1, list(sequence)
    for i in range(len(items)):
        for j in range(i + 1, len(items)):
            if items[i] > items[j]:
                sign = -sign
    return sign


def wedge(a, b):
    """Exterior product of forms stored as {sorted index tuple: coefficient}."""
    out = {}
    for I, x in a.items():
        for J, y in b.items():
            if set(I) & set(J):
                continue
            K = I + J
            key = tuple(sorted(K))
            out[key] = out.get(key, 0) + _sign(K) * x * y
    return out


def exterior_derivative(form, variables):
    out = {}
    for (i,), coefficient in form.items():
        for j, x in enumerate(variables):
            if j == i:
                continue
            key = tuple(sorted((j, i)))
            out[key] = out.get(key, 0) + _sign((j, i)) * sp.diff(coefficient, x)
    return out


def dimensions(claim, d):
    """The terms a_i dx_i of each constraint form agree."""
    for k, form in enumerate(claim.fields["pfaffian"]):
        d.relation(f"the terms of form {k + 1}", *[coefficient * variable for variable, coefficient in form.items()])


@kind("holonomic", dimensions=dimensions, fields={
    "pfaffian": Pfaffians("variable -> coefficient of d(variable); a list for several constraints"),
    "integrable": Flag("false: the text claims the constraints are nonholonomic (default true)", required=False,
                       default=True)})
def check(claim, engine):
    """The Pfaffian constraint(s) are integrable (holonomic), or with integrable: false, that they are not."""
    forms = [{engine.jet(v): engine.jet(c) for v, c in form.items()} for form in claim.fields["pfaffian"]]
    # The variables are the keys, and every coordinate (and t) a coefficient depends on, with coefficient 0.
    coordinates = {engine.jet(q) for q in claim.problem.table.coordinates.values()} | {claim.problem.table.t}
    variables = {v for form in forms for v in form}
    variables |= {s for form in forms for c in form.values() for s in c.free_symbols if s in coordinates}
    variables = sorted(variables, key=str)
    index = {v: i for i, v in enumerate(variables)}
    one_forms = [{(index[v],): c for v, c in form.items()} for form in forms]
    product = {(): sp.Integer(1)}
    for w in one_forms:
        product = wedge(product, w)
    components = []
    for a, w in enumerate(one_forms):
        for key, c in wedge(exterior_derivative(w, variables), product).items():
            names = "^".join(f"d{variables[i]}" for i in key)
            components.append((f"constraint {a + 1}, {names}", c))
    if not claim.fields["integrable"]:
        # Nonholonomic: a confirmed point where some component of the Frobenius form is nonzero proves it.
        witness = sum((c ** 2 for _, c in components), sp.Integer(0))
        part = engine.nonvanishing("dw ^ w is not zero (Frobenius)", witness)
        return Outcome.of_parts([part])
    if not components:
        return Outcome.of_parts([Part("Frobenius", Verdict.PROVED,
                                      f"trivially integrable: {len(forms)} constraint(s) in {len(variables)} variables")])
    return engine.compare([Comparison("dw ^ w = 0 (Frobenius)", [(c, 0) for _, c in components])])
