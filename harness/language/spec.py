"""Loading problem files: YAML (safe_load only) -> validated, fully parsed Problems and Claims."""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
import yaml

from harness.language.errors import SpecError
from harness.language.kinds import all_kinds
from harness.language.parser import ExpressionParser
from harness.language.schema import validate_claim, validate_problem
from harness.language.symbols import Declaration, SymbolTable

MAX_SPEC_BYTES = 1_000_000  # bytes of a spec file, and characters of its YAML with the aliases expanded
# The top-level fields of a file that no claim's verdict reads: where it is from, its claims, what it leaves
# unchecked. Every other field (symbols, coordinates, canonical, ... and any added later) is a declaration.
NOT_DECLARATIONS = ("source", "title", "note", "claims", "unchecked")
MAX_YAML_DEPTH = 40         # nesting of YAML collections (the library needs 6)


@dataclass
class Problem:
    path: Path
    source: dict
    title: str
    table: SymbolTable
    canonical: tuple | None       # ([q objects], [p objects])
    new_canonical: tuple | None
    claims: list = field(default_factory=list)
    unchecked: list = field(default_factory=list)
    declared: dict = field(default_factory=dict)  # the declarations as written: what a claim may depend on
    dimensions: dict | None = None  # name -> Dimension, when the file declares dimensions (dimensions.py)

    @property
    def stem(self):
        return self.path.stem


@dataclass
class Claim:
    problem: Problem
    id: str
    kind: str
    text: str
    expect: bool
    where: list            # SymPy relations
    fields: dict           # the kind's fields, parsed
    raw: dict
    names: dict = field(default_factory=dict)         # the claim's own names: indices, multipliers
    declarations: dict = field(default_factory=dict)  # how to sample those that are symbols
    note: str | None = None
    erratum: str | None = None
    consequence: str | None = None  # of an erratum: result, step or rounding (verdicts.CONSEQUENCES)
    corrects: str | None = None

    @property
    def global_id(self):
        return f"{self.problem.stem}/{self.id}"

    @property
    def file(self):
        return str(self.problem.path)

    def parse(self) -> "Claim":
        return self  # parsed already (an outline's claim is parsed by its own parse())


@dataclass
class Outline:
    """A problem file read and validated at its top level, its claims not parsed: all that a run needs of a
    file whose every claim the verdict cache holds, since a claim's key is what it says as written."""

    path: Path
    document: dict

    @property
    def stem(self):
        return self.path.stem

    @property
    def source(self):
        return self.document["source"]

    @property
    def title(self):
        return self.document.get("title", "")

    @property
    def unchecked(self):
        return self.document.get("unchecked", [])

    @property
    def declared(self):
        return {k: v for k, v in self.document.items() if k not in NOT_DECLARATIONS}

    @functools.cached_property
    def claims(self):
        return [ClaimOutline(self, raw) for raw in self.document["claims"]]

    @functools.cached_property
    def problem(self) -> Problem:
        return _built(self.document, self.path)  # read_outline validated its top level


@dataclass
class ClaimOutline:
    """A claim as written, for the verdict cache's key and a cached record: what Claim has but its parse."""

    problem: Outline
    raw: dict

    id = property(lambda self: self.raw["id"])
    kind = property(lambda self: self.raw["kind"])
    expect = property(lambda self: self.raw.get("expect", True))
    corrects = property(lambda self: self.raw.get("corrects"))
    global_id = Claim.global_id
    file = Claim.file

    def parse(self) -> Claim:
        """The claim, parsed (its whole file is, once)."""
        return next(c for c in self.problem.problem.claims if c.id == self.id)


def find_files(paths):
    """Every problem file under the given files and folders, in a stable order."""
    found = []
    for path in map(Path, paths):
        if path.is_dir():
            found.extend(sorted(p for p in path.rglob("*") if p.suffix in (".yaml", ".yml") and p.is_file()))
        elif path.is_file():
            found.append(path)
        else:
            raise SpecError("no such file or folder", file=path)
    return found


def load_library(paths, unparsed=None):
    """Load every problem; collect the spec errors of all files instead of stopping at the first.
    unparsed(outline): true for a file to keep as its Outline, unparsed (the verdict cache has its claims)."""
    outlines, errors = read_library(paths)
    problems = []
    for outline in outlines:
        try:
            problems.append(outline if unparsed is not None and unparsed(outline) else outline.problem)
        except SpecError as exc:
            errors.append(exc)
    return problems, errors


def read_library(paths):
    """The Outline of every problem file, and the spec errors of those that cannot be read."""
    outlines, errors, stems = [], [], {}
    for path in find_files(paths):
        try:
            outline = read_outline(path)
        except SpecError as exc:
            errors.append(exc)
            continue
        if outline.stem in stems:
            errors.append(SpecError(f"file stem {outline.stem!r} is also used by {stems[outline.stem]}",
                                    file=path, hint="claim ids are <file stem>/<id>: rename one file"))
            continue
        stems[outline.stem] = path
        outlines.append(outline)
    return outlines, errors


def load_problem(path):
    return read_outline(path).problem


def read_outline(path):
    path = Path(path)
    try:
        if path.stat().st_size > MAX_SPEC_BYTES:
            raise SpecError(f"the file is larger than {MAX_SPEC_BYTES} bytes", file=path,
                            hint="split it into several problem files")
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(f"cannot read the file: {exc}", file=path) from None
    document = read_yaml(text, path)
    validate_problem(document, path)
    return Outline(path, document)


class _Bounded:
    """A safe loader that refuses what would make validation or its messages unbounded: aliases that expand
    the document past MAX_SPEC_BYTES (a "billion laughs"), recursive aliases, nesting past MAX_YAML_DEPTH."""

    def get_single_node(self):
        node = super().get_single_node()
        if node is not None:
            _expanded_size(node, {}, set(), 0)
        return node


class BoundedLoader(_Bounded, yaml.SafeLoader):
    """On the pure-Python parser: the reference, which words the errors."""


class FastBoundedLoader(_Bounded, getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """On libyaml's parser, ten times faster. What it refuses is read again by the reference parser, which
    also accepts escapes libyaml does not (a lone surrogate)."""


def _expanded_size(node, sizes, open_nodes, depth):
    """Characters of the node with its aliases expanded (one per node, plus each scalar's length)."""
    if id(node) in open_nodes:
        raise SpecError("a recursive alias: a YAML node contains itself", hint="do not refer to an anchor inside it")
    if id(node) in sizes:
        return sizes[id(node)]
    if depth > MAX_YAML_DEPTH:
        raise SpecError(f"YAML nested deeper than {MAX_YAML_DEPTH} levels")
    if isinstance(node, yaml.ScalarNode):
        size = 1 + len(node.value)
    else:
        open_nodes.add(id(node))
        children = [c for pair in node.value for c in pair] if isinstance(node, yaml.MappingNode) else node.value
        size = 1
        for child in children:
            size += _expanded_size(child, sizes, open_nodes, depth + 1)
            if size > MAX_SPEC_BYTES:
                raise SpecError(f"the YAML aliases expand the document past {MAX_SPEC_BYTES} characters",
                                hint="write the repeated parts out, or use fewer aliases")
        open_nodes.discard(id(node))
    sizes[id(node)] = size
    return size


def read_yaml(text, path):
    if len(text) > MAX_SPEC_BYTES:
        raise SpecError(f"the file is larger than {MAX_SPEC_BYTES} bytes", file=path)
    try:
        try:
            return yaml.load(text, Loader=FastBoundedLoader)
        except yaml.YAMLError:
            return yaml.load(text, Loader=BoundedLoader)
    except SpecError as exc:
        raise exc.located(file=path)
    except RecursionError:
        raise SpecError(f"YAML nested deeper than {MAX_YAML_DEPTH} levels", file=path) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise SpecError(f"malformed YAML{at}: {getattr(exc, 'problem', None) or exc}", file=path,
                        hint="check indentation and quote expressions that contain ': ' or start with '*', '[' or '{'") from None


def build_problem(document, path):
    """A Problem from an already-read YAML document."""
    validate_problem(document, path)
    return _built(document, path)


def _built(document, path):
    """A Problem from a document whose top level is validated (an Outline's)."""
    path = Path(path)
    table = SymbolTable.build(document.get("symbols"), document.get("coordinates"), file=path)
    problem = Problem(path, document["source"], document.get("title", ""), table,
                      _canonical(document, "canonical", table, path), _canonical(document, "new_canonical", table, path),
                      unchecked=document.get("unchecked", []),
                      declared={k: v for k, v in document.items() if k not in NOT_DECLARATIONS},
                      dimensions=_dimensions(document, path))
    seen = set()
    for index, raw in enumerate(document["claims"]):
        claim = _load_claim(problem, raw, index)
        if claim.id in seen:
            raise SpecError(f"claim id {claim.id!r} is used twice in this file", file=path, claim=claim.id, field="id")
        seen.add(claim.id)
        problem.claims.append(claim)
    for claim in problem.claims:
        if claim.corrects is not None and claim.corrects not in seen:
            raise SpecError(f"'corrects' names {claim.corrects!r}, which is not a claim of this file",
                            file=path, claim=claim.id, field="corrects")
    return problem


def _dimensions(document, path):
    """name -> Dimension of every symbol, coordinate and generic function, when the file opts in; else None."""
    symbols = document.get("symbols") or {}
    written = {name: spec["dimension"] for name, spec in symbols.items() if isinstance(spec, dict) and "dimension" in spec}
    if not document.get("dimensions"):
        if written:
            name = next(iter(written))
            raise SpecError(f"{name} declares a dimension, and the file does not declare dimensions", file=path,
                            field=f"symbols.{name}.dimension",
                            hint="add 'dimensions: true' at the top level; then every name declares its dimension")
        return None
    from harness.language import dimensions
    for name in [*(document.get("coordinates") or []), *symbols]:
        if name not in written:
            raise SpecError(f"{name} has no dimension, and the file declares dimensions", file=path,
                            field=f"symbols.{name}",
                            hint=f'declare it as {name}: {{real: true, dimension: "L"}} (1 for a pure number); '
                                 "t is T")
    return {name: dimensions.parse(text, where=dict(file=path, field=f"symbols.{name}.dimension"))
            for name, text in written.items()}


def _canonical(document, key, table, path):
    spec = document.get(key)
    if spec is None:
        return None
    if len(spec["q"]) != len(spec["p"]):
        raise SpecError(f"{key} has {len(spec['q'])} q's but {len(spec['p'])} p's", file=path, field=key)
    objects = []
    for side in ("q", "p"):
        column = []
        for name in spec[side]:
            obj = table.symbol_named(name)
            if obj is None:
                raise SpecError(f"{name!r} is not a declared symbol or coordinate", file=path, field=f"{key}.{side}",
                                hint=f"declare it under 'symbols' (e.g. {name}: real)")
            column.append(obj)
        objects.append(column)
    return tuple(objects)


def _load_claim(problem, raw, index):
    kind = validate_claim(raw, index, problem.path)
    where = dict(file=problem.path, claim=raw["id"])
    for need in kind.needs:
        present = bool(problem.table.coordinates) if need == "coordinates" else getattr(problem, need) is not None
        if not present:
            raise SpecError(f"a {kind.name} claim needs the problem's {need!r}", **where, field="kind",
                            hint=f"add '{need}:' at the top level of the file")
    parser, local, declarations = _claim_parser(problem, kind, raw, where)
    parser = _parse_given(raw, parser, where, bind=lambda name, value: value)
    claim = Claim(problem, raw["id"], raw["kind"], raw["text"], raw.get("expect", True),
                  _parse_conditions(raw, parser, where), _parse_fields(kind, raw, parser, where), raw,
                  names=local, declarations=declarations, note=raw.get("note"), erratum=raw.get("erratum"),
                  consequence=raw.get("consequence"), corrects=raw.get("corrects"))
    if kind.validate:
        try:
            kind.validate(claim)
        except SpecError as exc:
            raise exc.located(**where)
    return claim


def reparsed(claim, bind):
    """The claim parsed again with each given name standing for bind(name, its value) instead of its value:
    what the dimension check reads, the claim as written."""
    kind = all_kinds()[claim.kind]
    where = dict(file=claim.problem.path, claim=claim.id)
    parser, _, _ = _claim_parser(claim.problem, kind, claim.raw, where)
    parser = _parse_given(claim.raw, parser, where, bind)
    return dataclasses.replace(claim, where=_parse_conditions(claim.raw, parser, where),
                               fields=_parse_fields(kind, claim.raw, parser, where))


def _claim_parser(problem, kind, raw, where):
    """The parser of a claim's expressions, its own names (indices, multipliers), and how to sample those."""
    parser = ExpressionParser(problem.table, problem.canonical)
    if not kind.local_names:
        return parser, {}, {}
    try:
        local = kind.local_names(raw, problem.table)
    except SpecError as exc:
        raise exc.located(**where)
    clash = [name for name in local if problem.table.lookup(name) is not None]
    if clash:
        raise SpecError(f"{', '.join(clash)} is already declared in the problem", **where,
                        hint="a claim's own names (indices, multipliers) must be new")
    declarations = {s: Declaration(s.name, frozenset(["integer" if s.is_integer else "real"]))
                    for s in local.values() if isinstance(s, sp.Symbol)}
    return parser.with_local(local), local, declarations


def _parse_given(raw, parser, where, bind):
    """The parser with each given name defined, in order: a name stands for bind(name, its value)."""
    for name, text in (raw.get("given") or {}).items():
        try:
            value = parser.expression(text)
        except SpecError as exc:
            raise exc.located(**where, field=f"given.{name}")
        parser = parser.with_local({name: bind(name, value)}, texts={name: text})
    return parser


def _parse_conditions(raw, parser, where):
    conditions = []
    for i, text in enumerate(raw.get("where") or []):
        try:
            conditions.append(parser.condition(text))
        except SpecError as exc:
            raise exc.located(**where, field=f"where[{i}]")
    return conditions


def _parse_fields(kind, raw, parser, where):
    fields = {}
    for name, field_type in kind.fields.items():
        if name not in raw:
            fields[name] = field_type.default
            continue
        try:
            fields[name] = field_type.parse(raw[name], parser)
        except SpecError as exc:
            sub = exc.field
            exc.field = None
            raise exc.located(**where, field=f"{name}.{sub}" if sub else name)
    return fields
