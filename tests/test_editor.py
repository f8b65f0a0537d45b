"""Editor support (issue 14 item 5): a draft-07 schema, the VS Code settings that use it, and
`claimcheck schema --write` that rewrites a source checkout's copy only (issue 14 item 7)."""

import json
import re
from pathlib import Path

import jsonschema
import pytest
from click.testing import CliRunner

from harness import cli
from harness.language import schema

ROOT = Path(__file__).parent.parent
DRAFT_07 = "http://json-schema.org/draft-07/schema#"
DRAFT_07_KEYWORDS = set(jsonschema.Draft7Validator.META_SCHEMA["properties"])

# Where a schema holds subschemas: one, a list of them, or a mapping name -> subschema.
ONE = {"not", "if", "then", "else", "additionalProperties", "propertyNames", "contains", "additionalItems", "items"}
LIST = {"allOf", "anyOf", "oneOf", "items"}
MAP = {"properties", "patternProperties", "definitions", "dependencies"}


def keywords(subschema):
    """Every keyword used in a schema and its subschemas (property names are not keywords)."""
    if not isinstance(subschema, dict):
        return set()
    found = set(subschema)
    for key, value in subschema.items():
        if key in ONE and isinstance(value, dict):
            found |= keywords(value)
        elif key in LIST and isinstance(value, list):
            found |= set().union(*map(keywords, value))
        elif key in MAP and isinstance(value, dict):
            found |= set().union(*map(keywords, value.values()))
    return found


def shipped():
    return json.loads(schema.SHIPPED.read_text(encoding="utf-8"))


def test_the_schema_declares_draft_07_and_is_a_valid_draft_07_schema():
    """Issue 14 item 5: the YAML language server supports draft-07, not 2020-12."""
    document = shipped()
    assert document["$schema"] == DRAFT_07
    assert jsonschema.validators.validator_for(document) is jsonschema.Draft7Validator
    jsonschema.Draft7Validator.check_schema(document)


def test_the_schema_uses_no_keyword_later_than_draft_07():
    """Issue 14 item 5: check_schema ignores unknown keywords, so list them: none may be from 2019-09 or 2020-12."""
    used = keywords(schema.full_schema())
    assert {"properties", "allOf", "if", "then", "propertyNames", "const"} <= used, "the walk reaches the kinds"
    assert used <= DRAFT_07_KEYWORDS, f"not draft-07: {sorted(used - DRAFT_07_KEYWORDS)}"
    later = {"type": "array", "prefixItems": [{"type": "number"}], "items": {"$defs": {}, "unevaluatedItems": False}}
    assert keywords(later) - DRAFT_07_KEYWORDS == {"prefixItems", "$defs", "unevaluatedItems"}, "the walk is real"


def test_the_loader_validates_with_draft_07():
    """Issue 14 item 5: the loader and the editors read the schema by the same draft."""
    assert isinstance(schema._validator(), jsonschema.Draft7Validator)
    assert isinstance(schema._validator("identity"), jsonschema.Draft7Validator)
    erratum = {"id": "a", "kind": "identity", "text": "t", "lhs": "1", "rhs": "1", "expect": False}
    errors = list(jsonschema.Draft7Validator(shipped()).iter_errors(
        {"source": {"document": "d", "chapter": 1, "problem": "1", "page": 1}, "claims": [erratum]}))
    assert sorted(e.message for e in errors) == ["'consequence' is a required property",
                                                 "'erratum' is a required property"], "if/then works in draft-07"


def vscode_settings():
    return json.loads((ROOT / ".vscode" / "settings.json").read_text(encoding="utf-8"))


def test_the_shipped_vscode_settings_map_the_schema_to_the_library():
    """Issue 14 item 5: .vscode/settings.json names the real schema file and a glob that matches every spec."""
    mapping = vscode_settings()["yaml.schemas"]
    assert len(mapping) == 1
    ((path, globs),) = mapping.items()
    assert (ROOT / path).resolve() == schema.SHIPPED.resolve()
    globs = [globs] if isinstance(globs, str) else globs
    assert globs == ["problems/**/*.yaml"]
    matched = {p for pattern in globs for p in ROOT.glob(pattern)}
    assert matched == set((ROOT / "problems").rglob("*.yaml")) and len(matched) > 50


def test_the_readme_shows_both_hookups():
    """Issue 14 item 5: the modeline (its path relative to a library file) and the settings the project ships."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "## Editor support" in readme
    modeline = re.search(r"# yaml-language-server: \$schema=(\S+)", readme)
    assert modeline, "the README shows the modeline"
    chapter = ROOT / "problems" / "goldstein" / "ch09"
    assert (chapter / modeline.group(1)).resolve() == schema.SHIPPED.resolve(), "relative to problems/goldstein/chNN/"
    blocks = [json.loads(b) for b in re.findall(r"```json\n(.*?)\n *```", readme, re.S) if "yaml.schemas" in b]
    assert vscode_settings() in blocks, "the README shows the settings file the project ships"


def installed_layout(tmp_path, pyproject=None):
    """A harness/language/claim.schema.json under tmp_path, beside a pyproject.toml if given."""
    target = tmp_path / "harness" / "language" / "claim.schema.json"
    target.parent.mkdir(parents=True)
    target.write_text("stale\n")
    if pyproject is not None:
        (tmp_path / "pyproject.toml").write_text(pyproject)
    return target


def schema_command(*args):
    return CliRunner().invoke(cli.main, ["schema", *args])


@pytest.mark.parametrize("pyproject", [None, '[project]\nname = "someone-else"\n', "not toml ["])
def test_schema_write_never_writes_into_an_installed_package(tmp_path, monkeypatch, pyproject):
    """Issue 14 item 7: site-packages/harness/ is the package manager's, so --write there is a usage error."""
    target = installed_layout(tmp_path / "site-packages", pyproject)
    monkeypatch.setattr(schema, "SHIPPED", target)
    result = schema_command("--write")
    assert result.exit_code == 2, result.output
    assert "source checkout" in result.output and "--output" in result.output
    assert target.read_text() == "stale\n"


def test_schema_write_rewrites_a_source_checkout(tmp_path, monkeypatch):
    """Issue 14 item 7: in a checkout of claimcheck --write still keeps the shipped copy current."""
    target = installed_layout(tmp_path / "checkout", '[project]\nname = "claimcheck"\n')
    monkeypatch.setattr(schema, "SHIPPED", target)
    result = schema_command("--write")
    assert result.exit_code == 0, result.output
    assert json.loads(target.read_text()) == schema.full_schema()


def test_schema_output_writes_anywhere(tmp_path, monkeypatch):
    """Issue 14 item 7: an explicit path, for a user of an installed claimcheck (such as an editor's copy)."""
    target = installed_layout(tmp_path / "site-packages")
    monkeypatch.setattr(schema, "SHIPPED", target)
    result = schema_command("--write", "--output", str(tmp_path / "claim.schema.json"))
    assert result.exit_code == 0, result.output
    assert json.loads((tmp_path / "claim.schema.json").read_text()) == schema.full_schema()
    assert target.read_text() == "stale\n"
    result = schema_command("-o", str(tmp_path / "no-such-folder" / "x.json"))
    assert result.exit_code == 2 and "Traceback" not in result.output


def test_this_repository_is_a_source_checkout():
    assert schema.checkout_copy() == schema.SHIPPED
