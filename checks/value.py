"""A numeric answer, checked to the precision the text gives it: one rule for every value claim.

The tolerance is read from the claim as written, never chosen per claim:

- a value written as a decimal (3.04, 6.67e-11, "1.118e4") holds to half a unit of its last printed digit
  (±0.005, ±0.005e-11, ±5): it is the text's rounding of the computed number;
- an integer (274) or an expression (sqrt(pi)) is exact (relative 1e-9), unless the claim says `rounded: true`
  (an integer the text gives rounded to units: ±0.5);
- a value the text calls approximate ("approximately 3.04 s", "~ 41 hours") lists under `inputs` the data of the
  problem it is computed from, as printed ("0.3", "1.2 m"; not the text's own rounded intermediates, whose
  rounding the printed-digit rule checks where they are printed); it holds to the significant figures of the least precise of
  them: half a unit of the value's digit at that many significant figures (3.04 from data of one figure:
  ±0.5), never tighter than its printed digits.

An explicit `tolerance` (relative) or `abs_tolerance` replaces the rule, for a reason the claim's note states.
YAML reads an unquoted 1.20 as the number 1.2: a decimal whose last printed digit is 0 is quoted ("1.20"), and
so is every entry of `inputs`.
"""

import dataclasses
import re
from decimal import Decimal

import mpmath

from harness.language.errors import SpecError
from harness.language.fields import Expr, Field, Flag, Number
from harness.language.kinds import kind
from harness.language.verdicts import Outcome

EXACT = Decimal("1e-9")  # the relative tolerance of an exact value
# A number as printed: sign, digits with an optional decimal point, an optional exponent; for an input, a unit
# may follow after a space ("1.2 m", "0.3 m/s^2").
NUMBER = r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
_NUMBER = re.compile(rf"({NUMBER})")
_INPUT = re.compile(rf"^({NUMBER})(?: .*)?$")


class Inputs(Field):
    """The data an approximate value is computed from, as printed: quoted numbers, each with its unit or not."""

    schema_fragment = {"type": "array", "minItems": 1,
                       "items": {"type": "string", "pattern": rf"^{NUMBER}( .*)?$"}}


@dataclasses.dataclass(frozen=True)
class Printed:
    """A number as the text prints it: its value, and the place of its last digit (None: an integer)."""

    value: Decimal
    last_place: int | None  # the exponent of the unit of the last printed digit; None for an integer
    text: str

    @property
    def half_unit(self) -> Decimal:
        return Decimal(5).scaleb((self.last_place or 0) - 1)

    @property
    def significant_figures(self) -> int:
        """Leading zeros are not significant, nor are the trailing zeros of an integer (2100: 2)."""
        mantissa = re.split("[eE]", self.text.lstrip("+-"))[0]
        digits = mantissa.replace(".", "").lstrip("0")
        if "." not in mantissa:
            digits = digits.rstrip("0")
        return max(1, len(digits))


def printed(text):
    """The Printed number that text is, or None when it is not a plain number (an expression)."""
    text = text.strip()
    if not _NUMBER.fullmatch(text):
        return None
    mantissa, _, exponent = text.lower().partition("e")
    if "." not in mantissa and not exponent:
        return Printed(Decimal(text), None, text)
    decimals = len(mantissa.partition(".")[2])
    return Printed(Decimal(text), int(exponent or 0) - decimals, text)


def printed_value(claim):
    """The claimed value as written (YAML has made a number of it, or left it a string), or None."""
    raw = claim.raw["value"]
    if isinstance(raw, bool):
        return None
    if isinstance(raw, int):
        return Printed(Decimal(raw), None, str(raw))
    if isinstance(raw, float):
        return printed(repr(raw))  # the shortest form that reads back as the same number: 3.04, 6.67e-11
    if isinstance(raw, dict):
        raw = raw.get("tex")
    return printed(raw) if isinstance(raw, str) else None


def printed_inputs(claim):
    return [printed(_INPUT.match(text).group(1)) for text in claim.fields["inputs"] or []]


def validate(claim):
    f = claim.fields
    explicit = f["tolerance"] is not None or f["abs_tolerance"] is not None
    value = printed_value(claim)
    if f["rounded"] and (value is None or value.last_place is not None):
        raise SpecError("'rounded' is for an integer value the text gives rounded to units: a decimal is checked to "
                        "half a unit of its last digit already, and an expression is exact", field="rounded",
                        hint="remove 'rounded'")
    if explicit and (f["rounded"] or f["inputs"]):
        raise SpecError("an explicit tolerance replaces the rule that 'rounded' and 'inputs' choose",
                        field="abs_tolerance" if f["abs_tolerance"] is not None else "tolerance",
                        hint="keep either the explicit tolerance (with its reason in the note) or the rule")
    if f["inputs"]:
        if not claim.fields["value"].is_number or claim.fields["value"].is_zero:
            raise SpecError("an approximate value must be a nonzero number: its significant figures set the tolerance",
                            field="inputs")
        for text in f["inputs"]:
            if not _INPUT.match(text):
                raise SpecError(f"input {text!r} is not a number as printed (digits, a point, an exponent), with "
                                "its unit or not", field="inputs", hint='write it as a string, e.g. "0.3 m/s^2"')


def tolerance(claim):
    """(relative, absolute, why): the tolerance of the claim by the rule, or as it states it."""
    f = claim.fields
    if f["tolerance"] is not None or f["abs_tolerance"] is not None:
        rel = Decimal(str(f["tolerance"])) if f["tolerance"] is not None else Decimal(0)
        absolute = Decimal(str(f["abs_tolerance"])) if f["abs_tolerance"] is not None else Decimal(0)
        stated = [f"relative {rel}"] * (rel > 0) + [f"±{absolute}"] * (absolute > 0)
        return rel, absolute, f"tolerance {' and '.join(stated)}, as the claim states"
    value = printed_value(claim)
    rounded = value is not None and (value.last_place is not None or f["rounded"])
    absolute, why = Decimal(0), ""
    if rounded:
        absolute = value.half_unit
        why = (f"±{_show(absolute)}, half a unit of the last printed digit of {value.text}" if value.last_place
               is not None else f"±{_show(absolute)}, {value.text} rounded to units")
    if f["inputs"]:
        data = dict(zip(claim.fields["inputs"], printed_inputs(claim)))
        figures = min(d.significant_figures for d in data.values())
        least = next(text for text, d in data.items() if d.significant_figures == figures)
        magnitude = _magnitude(claim, value)
        approximate = Decimal(5).scaleb(magnitude - figures)
        if approximate > absolute:
            absolute = approximate
            why = (f"±{_show(absolute)}, approximate: {figures} significant figure{'s' * (figures > 1)}, as "
                   f"the least precise input, {least}")
    if absolute:
        return Decimal(0), absolute, "tolerance " + why
    return EXACT, Decimal(0), f"exact (relative {EXACT})"


def _magnitude(claim, value):
    """The exponent of the leading digit of the claimed value (3.04: 0, 41: 1, 0.66: -1)."""
    if value is not None:
        return value.value.adjusted()
    return int(mpmath.floor(mpmath.log10(abs(mpmath.mpf(claim.fields["value"].evalf(30))))))


def _show(d):
    return format(d.normalize(), "f") if -7 < d.adjusted() < 7 else format(d.normalize(), "E")


def dimensions(claim, d):
    """A value written as a bare number is a quantity in the text's units; a value with names agrees with expr."""
    expr, value = claim.fields["expr"], claim.fields["value"]
    if value.free_symbols:
        d.relation("expr = value", expr, value)
    else:
        d.relation("expr", expr)


def equalities(claim):
    return [("expr", "value")]


@kind("value", validate=validate, dimensions=dimensions, equalities=equalities,
      fields={"expr": Expr("the expression whose value is claimed; every symbol fixed by 'given'"),
              "value": Expr("the claimed value, as printed: a decimal holds to half a unit of its last digit "
                            "(quote one that ends in 0: \"1.20\"), an integer or an expression exactly"),
              "rounded": Flag("an integer value the text gives rounded to units (274 for 274.06): it holds to ±0.5",
                              required=False),
              "inputs": Inputs("the value is approximate (the text says so): the data it is computed from, as "
                               "printed and quoted (\"0.3\", \"1.2 m\"); it holds to the significant figures of "
                               "the least precise, never tighter than its printed digits", required=False),
              "tolerance": Number("relative tolerance, replacing the rule, for a reason the note states",
                                  required=False),
              "abs_tolerance": Number("absolute tolerance, replacing the rule, for a reason the note states",
                                      required=False)})
def check(claim, engine):
    """A numeric answer: expr evaluated at 50 digits is within the precision the text gives the value."""
    f = claim.fields
    rel, absolute, why = tolerance(claim)
    part = engine.value("value", f["expr"], f["value"], mpmath.mpf(str(rel)), mpmath.mpf(str(absolute)))
    return Outcome.of_parts([dataclasses.replace(part, detail=f"{part.detail}; {why}")])
