"""The JSON Schema of the claim format, built from the base format and each kind's fields.

`claim.schema.json` beside this module is the shipped copy (for editors and CI);
`claimcheck schema` regenerates it and a test keeps the two equal.
"""

from __future__ import annotations

import difflib
import json
import tomllib
from functools import lru_cache
from pathlib import Path

import jsonschema

from harness.language.errors import SpecError
from harness.language.fields import EXPR
from harness.language.kinds import all_kinds
from harness.language.symbols import FLAGS, NAME_SCHEMA
from harness.language.verdicts import CONSEQUENCES

SHIPPED = Path(__file__).with_name("claim.schema.json")
# Draft-07, the newest draft the YAML language server (VS Code, vim, Emacs...) supports: the schema
# uses no later keyword, and the loader validates with the same draft's validator.
DRAFT = "http://json-schema.org/draft-07/schema#"
VALIDATOR = jsonschema.Draft7Validator
NAME = NAME_SCHEMA
NAMES = {"type": "array", "items": NAME, "uniqueItems": True}

SYMBOL = {
    "anyOf": [
        {"enum": list(FLAGS)},
        {"type": "object", "additionalProperties": False, "properties": {
            **{flag: {"const": True} for flag in FLAGS},
            "range": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2,
                      "description": "sampling range [low, high]"},
            "function": {**NAMES, "description": "a generic function of these arguments"},
            "dimension": {"type": ["string", "integer"],
                          "description": "with dimensions: true, e.g. \"M*L**2/T**2\" (a function: its value's), 1 for none"},
        }},
    ]
}

COMMON_CLAIM_FIELDS = {
    "id": {"type": "string", "pattern": "^[a-z0-9][a-z0-9-]*$", "description": "lowercase slug, unique in the file"},
    "kind": {"type": "string", "description": "the claim kind"},
    "text": {"type": "string", "minLength": 1, "description": "the statement as printed"},
    "note": {"type": "string"},
    "expect": {"type": "boolean", "default": True, "description": "false: the source is wrong here"},
    "erratum": {"type": "string", "minLength": 1, "description": "what is wrong in the source"},
    "consequence": {"enum": list(CONSEQUENCES),
                    "description": "of an erratum: " + "; ".join(f"{k}: {v}" for k, v in CONSEQUENCES.items())},
    "corrects": {"type": "string", "description": "id of the printed claim this one corrects"},
    "where": {"type": "array", "items": {"type": "string"},
              "description": "conditions: assumptions for the symbolic check, a filter for sampling"},
    "given": {"type": "object", "propertyNames": NAME, "additionalProperties": EXPR,
              "description": "name -> expression, substituted first"},
    "survivors": {"type": "string", "minLength": 1,
                  "description": "why the slips that survive `claimcheck mutate` do not make the claim weak"},
    "line": {"type": "integer", "minimum": 1,
             "description": "the line of the source text where the claim is printed: `claimcheck coverage` aligns it there"},
}
REQUIRED_CLAIM_FIELDS = ["id", "kind", "text"]
# What a claim says of itself in words, which no verdict reads: the verdict cache's key leaves them out, and a
# cached record takes them from the claim at hand (editing a note checks nothing again).
PROSE_FIELDS = ("text", "note", "erratum", "consequence", "survivors", "line")
# An erratum says what is wrong and what follows from it; only an erratum has a consequence.
ERRATUM_RULES = {"allOf": [
    {"if": {"properties": {"expect": {"const": False}}, "required": ["expect"]},
     "then": {"required": ["erratum", "consequence"]}},
    {"if": {"required": ["consequence"]},
     "then": {"properties": {"expect": {"const": False}}, "required": ["expect"]}},
]}

BASE = {
    "type": "object",
    "additionalProperties": False,
    "required": ["source", "claims"],
    "properties": {
        "source": {"type": "object", "additionalProperties": False,
                   "required": ["document", "chapter", "problem", "page"],
                   "properties": {"document": {"type": "string"}, "chapter": {"type": ["integer", "string"]},
                                  "problem": {"type": "string"}, "page": {"type": "integer", "minimum": 1}}},
        "title": {"type": "string"},
        "note": {"type": "string", "description": "about the whole file: its conventions, its units"},
        "symbols": {"type": "object", "propertyNames": NAME, "additionalProperties": SYMBOL},
        "coordinates": NAMES,
        "dimensions": {"type": "boolean",
                       "description": "true: every name declares its dimension, and every claim is checked for them"},
        "canonical": {"type": "object", "additionalProperties": False, "required": ["q", "p"],
                      "properties": {"q": NAMES, "p": NAMES}},
        "new_canonical": {"type": "object", "additionalProperties": False, "required": ["q", "p"],
                          "properties": {"q": NAMES, "p": NAMES}},
        "claims": {"type": "array", "items": {"type": "object", "required": REQUIRED_CLAIM_FIELDS}},
        "unchecked": {"type": "array", "items": {
            "type": "object", "additionalProperties": False, "required": ["text", "reason"],
            "properties": {"text": {"type": "string"}, "reason": {"type": "string"}}}},
    },
}


def kind_schema(kind):
    """The schema of one claim of this kind: the common fields plus the kind's own."""
    properties = dict(COMMON_CLAIM_FIELDS)
    properties["kind"] = {"const": kind.name}
    properties.update({name: f.schema() for name, f in kind.fields.items()})
    required = REQUIRED_CLAIM_FIELDS + [name for name, f in kind.fields.items() if f.required]
    return {"type": "object", "additionalProperties": False, "properties": properties,
            "required": required, **ERRATUM_RULES, "description": kind.summary}


def full_schema():
    """The whole format as one JSON Schema document."""
    kinds = all_kinds()
    schema = json.loads(json.dumps(BASE))
    schema["properties"]["claims"]["items"] = {
        "type": "object", "required": REQUIRED_CLAIM_FIELDS,
        "properties": {"kind": {"enum": sorted(kinds)}},
        "allOf": [{"if": {"properties": {"kind": {"const": k.name}}}, "then": kind_schema(k)}
                  for k in kinds.values()],
    }
    return {"$schema": DRAFT,
            "$id": "https://claimcheck.invalid/claim.schema.json",
            "title": "claimcheck problem file", **schema}


def checkout_copy():
    """The shipped copy when this harness runs from a source checkout of claimcheck (pyproject.toml of
    project claimcheck beside harness/), else None: an installed package is never rewritten."""
    pyproject = SHIPPED.parent.parent.parent / "pyproject.toml"
    try:
        name = tomllib.loads(pyproject.read_text(encoding="utf-8")).get("project", {}).get("name")
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return None
    return SHIPPED if name == "claimcheck" else None


@lru_cache(maxsize=None)
def _validator(kind_name=None):
    schema = BASE if kind_name is None else kind_schema(all_kinds()[kind_name])
    return VALIDATOR(schema)


def _first_error(validator, document):
    errors = sorted(validator.iter_errors(document), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    return errors[0] if errors else None


def _describe(error):
    """A jsonschema error as a sentence with a hint, for the person who wrote the spec."""
    if error.validator == "additionalProperties":
        known = list(error.schema.get("properties", {}))
        extra = [k for k in error.instance if k not in known]
        name = str(extra[0]) if extra else "?"  # YAML keys may be numbers, null or booleans
        close = difflib.get_close_matches(name, known, n=1)
        hint = f"did you mean {close[0]!r}?" if close else f"allowed fields: {', '.join(known)}"
        return f"unknown field {name!r}", hint, name
    if error.validator == "required":
        hint = ("only an erratum (expect: false, with its erratum) has a consequence"
                if error.message.startswith("'expect'") and "consequence" in error.instance else None)
        return error.message.replace("is a required property", "is required"), hint, None
    if error.validator == "pattern" and error.path and error.path[-1] == "id":
        return f"id {error.instance!r} is not a lowercase slug", "use lowercase letters, digits and -", None
    return error.message, None, None


def validate_problem(document, file):
    """Validate the file's top level; raise SpecError naming the field."""
    if not isinstance(document, dict):
        raise SpecError("a problem file must be a YAML mapping", file=file, hint="start with 'source:'")
    error = _first_error(_validator(), document)
    if error is not None:
        problem, hint, extra = _describe(error)
        path = [str(p) for p in error.absolute_path]
        claim = None
        if len(path) >= 2 and path[0] == "claims":
            claim = _claim_label(document, int(path[1]))
            path = path[2:]
        field = ".".join(path + ([extra] if extra else [])) or None
        raise SpecError(problem, file=file, claim=claim, field=field, hint=hint)


def validate_claim(raw, index, file):
    kinds = all_kinds()
    label = _claim_label({"claims": [raw]}, 0) if "id" in raw else f"#{index + 1}"
    name = raw.get("kind")
    if not isinstance(name, str) or name not in kinds:  # a list or a mapping is not even hashable
        close = difflib.get_close_matches(str(name), list(kinds), n=1)
        hint = f"did you mean {close[0]!r}?" if close else f"known kinds: {', '.join(sorted(kinds))}"
        raise SpecError(f"unknown kind {name!r}", file=file, claim=label, field="kind", hint=hint)
    error = _first_error(_validator(name), raw)
    if error is not None:
        problem, hint, extra = _describe(error)
        path = [str(p) for p in error.absolute_path] + ([extra] if extra else [])
        raise SpecError(problem, file=file, claim=label, field=".".join(path) or None, hint=hint)
    return kinds[name]


def _claim_label(document, index):
    claims = document.get("claims") or []
    raw = claims[index] if index < len(claims) else None
    return str(raw["id"]) if isinstance(raw, dict) and "id" in raw else f"#{index + 1}"
