"""Field types that claim kinds declare: each knows its JSON Schema and how to parse itself.

A kind lists its fields as {name: FieldType}; the loader validates the YAML
against the schemas and then calls parse() with the claim's expression parser,
so that every expression of every claim is parsed, and every name checked,
before anything runs.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from harness.language.errors import SpecError
from harness.language.symbols import NAME_SCHEMA

# An expression in SymPy syntax, or in LaTeX as {tex: "..."} (harness/language/latex.py)
TEX = {"type": "object", "additionalProperties": False, "required": ["tex"],
       "properties": {"tex": {"type": "string", "minLength": 1, "description": "the expression in LaTeX"}}}
EXPR = {"anyOf": [{"type": ["string", "number"]}, TEX]}
_EXPR_TREE = {"anyOf": [EXPR, {"type": "array", "minItems": 1,
                                "items": {"anyOf": [EXPR, {"type": "array", "minItems": 1, "items": EXPR}]}}]}
_NAME = NAME_SCHEMA


def written(value) -> str:
    """An expression as the spec writes it, for labels and messages: its text, or the LaTeX of {tex: ...}."""
    if isinstance(value, dict) and isinstance(value.get("tex"), str):
        return value["tex"]
    return str(value)


@dataclass(frozen=True)
class Field:
    description: str = ""
    required: bool = True
    default: object = None

    schema_fragment = {}

    def schema(self):
        return {**self.schema_fragment, "description": self.description}

    def parse(self, value, parser):
        return value


class Expr(Field):
    """One scalar expression."""

    schema_fragment = EXPR

    def parse(self, value, parser):
        result = parser.expression(value)
        if isinstance(result, sp.MatrixBase):
            raise SpecError("expected a scalar expression, got a matrix")
        return result


class ExprArray(Field):
    """A scalar, a vector or a matrix: an expression or nested YAML lists of them."""

    schema_fragment = _EXPR_TREE

    def parse(self, value, parser):
        return parser.expression(value)


class ExprList(Field):
    """A list of expressions, such as the steps of a derivation."""

    schema_fragment = {"type": "array", "items": _EXPR_TREE, "minItems": 1}

    def parse(self, value, parser):
        return [parser.expression(item) for item in value]


class ExprMap(Field):
    """name -> expression, such as a transformation or generalized forces."""

    schema_fragment = {"type": "object", "minProperties": 1,
                       "propertyNames": _NAME, "additionalProperties": EXPR}

    def parse(self, value, parser):
        parsed = {}
        for name, text in value.items():
            try:
                parsed[name] = parser.expression(text)
            except SpecError as exc:
                raise exc.located(field=f"{name}")
        return parsed


class Equations(Field):
    """A list of 'lhs = rhs' (or expr = 0), or a mapping coordinate -> equation."""

    schema_fragment = {"anyOf": [{"type": "array", "items": EXPR, "minItems": 1},
                                 {"type": "object", "minProperties": 1, "propertyNames": _NAME,
                                  "additionalProperties": EXPR}]}

    def parse(self, value, parser):
        if isinstance(value, dict):
            return {name: parser.equation(text) for name, text in value.items()}
        return [parser.equation(text) for text in value]


class Names(Field):
    """A list of new names, such as tensor indices or Lagrange multipliers."""

    schema_fragment = {"type": "array", "items": _NAME, "minItems": 1, "uniqueItems": True}


class Choice(Field):
    def __init__(self, choices, **kw):
        super().__init__(**kw)
        object.__setattr__(self, "choices", tuple(choices))

    def schema(self):
        return {"enum": list(self.choices), "description": self.description}


class Flag(Field):
    schema_fragment = {"type": "boolean"}


class Number(Field):
    schema_fragment = {"type": "number", "exclusiveMinimum": 0}


class Integer(Field):
    schema_fragment = {"type": "integer", "minimum": 1, "maximum": 6}
