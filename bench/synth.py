"""A synthetic library N times the real one, for measuring (issue 12): its expected verdicts known by construction.

    python bench/synth.py --scale 10 --out /tmp/synth10 --mutation mut.json --expected results.json

Each copy k = 1..N of each real problem file becomes DIR/copy-k/<stem>-k<k>.yaml: a new stem, so new claim ids
(<stem>-k<k>/<claim id>), the same `source` and title. The claims are transformed as written, on the `ast` trees
of their expression strings (as harness/audit/slips.py reads them; nothing is evaluated), written back with
`ast.unparse`, so that each keeps its truth:

- renamed symbols: every declared plain symbol (not t, a coordinate, a generic function, a name a coordinate's
  derived names use such as x_dot or p_x, nor a name that a LaTeX formula or a string no parser reads holds)
  becomes <name>_k<k>, in the declarations and in every expression, given key and name list of the file;
- reordered terms: the terms of every sum are shuffled (a subtracted term stays a negated one);
- rescaled constants: both sides of an identity or an approximation, and every step of a derivation, all
  scalar and none in LaTeX, are multiplied by the same positive rational (in about half of them): a = b iff
  c a = c b, and c (lhs - rhs) vanishes to the same order; value claims are never rescaled (their printed digits
  are what the tolerance rule reads);
- single slips as errata: mutants of a mutation report (`claimcheck mutate --json`, --mutation) that it killed
  with the verdict refuted (not by their dimensions alone, unless --dimension-kills), each written as a claim
  after the claim it mutates, with `expect: false`, `erratum: "synthetic slip: ..."`, `consequence: result`,
  and transformed like the others. About --slips (0.1) of each copy's claims are slips. Without a mutation
  report there are none.

The expected verdict of a synthetic claim is its origin's verdict in --expected (the JSON report of a run of the
real library), or, without it, "holds" (proved or numeric) for a claim expected to hold and "refuted" for an
erratum; a slip's is "refuted". DIR/expected.json maps every global id to it, and DIR/manifest.json says what
was done to each file. Each file written is loaded again by the real loader; a file whose transformations it
refused is written with fewer of them (said in the manifest), so that DIR always lints.
"""

from __future__ import annotations

import argparse
import ast
import copy
import json
import random
import re
import shutil
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import sympy as sp
import yaml

from harness.audit.slips import Printed, _sum, _terms
from harness.language import vocabulary
from harness.language.errors import SpecError
from harness.language.parser import EQUALS
from harness.language.spec import _load_claim, build_problem, find_files, read_yaml
from harness.language.symbols import DERIVATIVE_SUFFIXES

FORMAT, VERSION = "claimcheck-synth", 1
HOLDS = "holds"  # the expected verdict "proved or numeric", without a report of the real library
# Fields of a claim in words, or that no expression parser reads: never renamed nor reordered.
WORDS = frozenset({"id", "kind", "text", "note", "erratum", "consequence", "corrects", "survivors", "expect", "type",
                   "inputs", "line"})
# Fields of a value claim whose printed digits count: never reordered.
PRINTED = frozenset({"value", "rounded", "tolerance", "abs_tolerance", "inputs"})
FACTORS = ("2", "3", "3/2", "2/3", "5/4", "7/3", "4/5")
SCALED_KINDS = {"identity": ("lhs", "rhs"), "approximation": ("lhs", "rhs"), "derivation": ("steps",)}
TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
RESERVED = set(vocabulary.FUNCTIONS) | set(vocabulary.CONSTANTS) | set(vocabulary.SPECIAL_FORMS) | set(
    vocabulary.MECHANICS) | {"t"}


# ---- expressions as written: read, transformed, written back ------------------------------------------------

def _parts(text):
    """The ast trees of a string (two for 'lhs = rhs'), floats keeping their printed digits; None if unreadable."""
    trees = []
    for part in EQUALS.split(text):
        part = part.strip()
        try:
            tree = ast.parse(part, mode="eval").body
        except (SyntaxError, ValueError, RecursionError):
            return None
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and type(node.value) is float:
                segment = ast.get_source_segment(part, node) or repr(node.value)
                try:
                    node.value = Printed(segment.replace("_", ""), segment)
                except ValueError:
                    return None
        trees.append(tree)
    return trees


def _rewritten(text, change):
    """The string with change(tree) -> tree applied to each of its trees; the same string when nothing changed."""
    trees = _parts(text)
    if trees is None:
        return text
    new = [change(copy.deepcopy(t)) for t in trees]
    if all(ast.dump(a) == ast.dump(b) for a, b in zip(trees, new)):
        return text
    return " = ".join(ast.unparse(t) for t in new)


class _Rename(ast.NodeTransformer):
    def __init__(self, mapping):
        self.mapping = mapping

    def visit_Call(self, node):  # a call's name is a function, never a renamed symbol
        node.args = [self.visit(a) for a in node.args]
        node.keywords = [self.visit(k) for k in node.keywords]
        return node

    def visit_Name(self, node):
        return ast.Name(self.mapping.get(node.id, node.id), node.ctx)


class _Reorder(ast.NodeTransformer):
    def __init__(self, rng):
        self.rng, self.count = rng, 0

    def visit_BinOp(self, node):
        if not isinstance(node.op, (ast.Add, ast.Sub)):
            return self.generic_visit(node)
        terms = [(negative, self.visit(term)) for negative, term in _terms(node)]
        order = list(range(len(terms)))
        self.rng.shuffle(order)
        if order != sorted(order):
            self.count += 1
        return _sum([terms[i] for i in order])


def _map_strings(value, change, skip=frozenset()):
    """value with change(str) applied to every string leaf (not under the keys in skip, nor inside {tex: ...})."""
    if isinstance(value, dict):
        if set(value) == {"tex"}:
            return value
        return {k: (v if k in skip else _map_strings(v, change)) for k, v in value.items()}
    if isinstance(value, list):
        return [_map_strings(v, change) for v in value]
    if isinstance(value, str):
        return change(value)
    return value


def _rename_keys(value, mapping):
    """Every mapping key of value (given, transform, pfaffian, equations, ...) renamed; {tex: ...} left alone."""
    if isinstance(value, dict):
        if set(value) == {"tex"}:
            return value
        return {mapping.get(k, k): _rename_keys(v, mapping) for k, v in value.items()}
    if isinstance(value, list):
        return [_rename_keys(v, mapping) for v in value]
    return value


# ---- renaming ------------------------------------------------------------------------------------------------

def _leaves(value, words=False):
    """(is TeX, string) for every string leaf and mapping key of value."""
    if isinstance(value, dict):
        if set(value) == {"tex"} and isinstance(value["tex"], str):
            yield True, value["tex"]
            return
        for k, v in value.items():
            yield False, str(k)
            if words or k not in WORDS:
                yield from _leaves(v, words)
    elif isinstance(value, list):
        for v in value:
            yield from _leaves(v, words)
    elif isinstance(value, str):
        yield False, value


def renamable(document):
    """The declared symbols the file may rename consistently, and every identifier the file uses."""
    symbols = document.get("symbols") or {}
    coordinates = set(map(str, document.get("coordinates") or []))
    used, blocked, tex = set(), set(), []
    for claim in document.get("claims") or []:
        for is_tex, text in _leaves(claim):
            if is_tex:
                tex.append((text, re.sub(r"[_{}\s\\]", "", text)))
                used |= set(TOKEN.findall(text))
                continue
            tokens = set(TOKEN.findall(text))
            used |= tokens
            if _parts(text) is None:  # a string no parser reads: its names cannot be renamed in it
                blocked |= tokens
    for section in ("canonical", "new_canonical"):
        used |= {t for _, text in _leaves(document.get(section) or {}) for t in TOKEN.findall(text)}
    used |= set(symbols) | coordinates

    def ok(name, spec):
        if name == "t" or name in coordinates or name in RESERVED or name in blocked:
            return False
        if isinstance(spec, dict) and "function" in spec:
            return False
        if any(name.endswith(suffix) for suffix in DERIVATIVE_SUFFIXES) or re.search(r"_d\d+$", name):
            return False
        if set(name.split("_")) & coordinates and "_" in name:  # p_x, x_0: tied to a coordinate by name
            return False
        # A LaTeX formula may spell a name in ways no tree shows (I_1 for I1, \\omega for omega): never renamed
        return not any(name in text or name.replace("_", "") in squeezed for text, squeezed in tex)

    return [name for name, spec in symbols.items() if ok(name, spec)], used


def new_names(names, used, copy_index):
    mapping, taken = {}, set(used) | RESERVED
    for name in names:
        new, n = f"{name}_k{copy_index}", 1
        while new in taken:
            n += 1
            new = f"{name}_k{copy_index}v{n}"
        mapping[name] = new
        taken.add(new)
    return mapping


def renamed(document, mapping):
    """The document with the symbols of mapping renamed in its declarations and claims."""
    if not mapping:
        return document
    out = dict(document)
    symbols = {}
    for name, spec in (document.get("symbols") or {}).items():
        if isinstance(spec, dict) and "function" in spec:
            spec = {**spec, "function": [mapping.get(a, a) for a in spec["function"]]}
        symbols[mapping.get(name, name)] = spec
    out["symbols"] = symbols
    for section in ("canonical", "new_canonical"):
        if section in document:
            out[section] = {side: [mapping.get(n, n) for n in names] for side, names in document[section].items()}
    out["claims"] = [_renamed_claim(claim, mapping) for claim in document["claims"]]
    return out


def _renamed_claim(claim, mapping):
    """A claim with the symbols of mapping renamed in its expressions and in the keys of its mappings (given,
    transform, pfaffian, ...), never in its own field names."""
    change = lambda text: _rewritten(text, _Rename(mapping).visit)
    return {k: v if k in WORDS else _rename_keys(_map_strings(v, change), mapping) for k, v in claim.items()}


# ---- reordering and rescaling ----------------------------------------------------------------------------------

def reordered(claim, rng):
    """The claim with the terms of every sum of its expressions shuffled, and how many sums changed order."""
    reorder = _Reorder(rng)
    out = _map_strings(claim, lambda text: _rewritten(text, reorder.visit), WORDS | PRINTED)
    return out, reorder.count


def _factor_tree(factor):
    return ast.parse(factor, mode="eval").body


def _scaled_text(value, factor):
    trees = _parts(value) if isinstance(value, str) else [ast.Constant(value)]
    if trees is None or len(trees) != 1:
        return None
    return ast.unparse(ast.BinOp(_factor_tree(factor), ast.Mult(), trees[0]))


def scaled(claim, parsed, factor):
    """The claim with both sides (every step) multiplied by factor, or None where that is not plainly true to
    it: a kind other than identity, approximation and derivation, a side in LaTeX, a vector or a matrix."""
    fields = SCALED_KINDS.get(claim.get("kind"))
    if not fields or parsed is None:
        return None
    out = dict(claim)
    for name in fields:
        values, shapes = claim.get(name), parsed.fields.get(name)
        values, shapes = (values, shapes) if name == "steps" else ([values], [shapes])
        if not isinstance(values, list) or any(isinstance(s, sp.MatrixBase) or not isinstance(s, sp.Basic)
                                               for s in shapes):
            return None
        new = []
        for value in values:
            if isinstance(value, bool) or not isinstance(value, (str, int, float)):
                return None
            text = _scaled_text(value, factor)
            if text is None:
                return None
            new.append(text)
        out[name] = new if name == "steps" else new[0]
    return out


# ---- slips from a mutation report ------------------------------------------------------------------------------

def killed_mutants(reports, dimension_kills=False):
    """origin global id -> [mutant entry] of the mutants the reports killed with the verdict refuted."""
    found = {}
    for path in reports:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        if data.get("format") != "claimcheck-mutation":
            raise SystemExit(f"{path}: not a mutation report (claimcheck mutate --json)")
        for entry in data["claims"]:
            for m in entry.get("details") or []:
                if m.get("status") == "killed" and m.get("verdict") == "refuted" and (
                        dimension_kills or not m.get("by_dimensions")):
                    found.setdefault(entry["id"], []).append(m)
    return found


def _path(raw, label):
    """The path in a raw claim of a mutation report's field label (steps.2, given.v, equations.theta1)."""
    holder, path = raw, []
    for part in label.split("."):
        if isinstance(holder, list):
            if not part.isdigit() or not 0 < int(part) <= len(holder):
                return None
            key = int(part) - 1
        elif isinstance(holder, dict) and part in holder:
            key = part
        else:
            return None
        path.append(key)
        holder = holder[key]
    return path


def slip_claim(raw, mutant):
    """The erratum a killed mutant makes of its claim (raw), or None when the report is not of this claim."""
    path = _path(raw, mutant["field"])
    if not path:
        return None
    holder = raw
    for key in path:
        holder = holder[key]
    original = holder["tex"] if isinstance(holder, dict) else str(holder)
    if original != mutant["original"]:
        return None  # the claim changed since the report
    text = mutant["mutant"]
    value = int(text) if isinstance(holder, int) and re.fullmatch(r"-?\d+", text) else text
    out = {k: copy.deepcopy(v) for k, v in raw.items()
           if k not in ("expect", "erratum", "consequence", "corrects", "survivors", "note")}
    target = out
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    number = mutant["id"].rsplit(":", 1)[-1]
    out["id"] = f"{raw['id']}-slip-{number}"
    out["expect"] = False
    out["consequence"] = "result"
    out["erratum"] = f"synthetic slip: {mutant['operator']} in {mutant['field']}: {mutant['what']}"
    return out


# ---- the library -----------------------------------------------------------------------------------------------

def report_verdicts(path):
    """global id -> verdict of a JSON report of a run (claimcheck run --json)."""
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    return {c["id"]: c["verdict"] for c in data["claims"]}


def _expected(global_id, raw, verdicts):
    if verdicts is not None and global_id in verdicts:
        return verdicts[global_id]
    return HOLDS if raw.get("expect", True) else "refuted"


def _document_text(document):
    return yaml.safe_dump(document, sort_keys=False, allow_unicode=True, width=120, default_flow_style=False)


def _synthetic_file(document, problem, path, k, rng, slips, options):
    """(document, {claim id: origin global id or None}, what was done) of copy k of one file."""
    stem = path.stem
    claims, origin_of, slip_ids = [], {}, []
    parsed = {c.id: c for c in problem.claims}
    for raw in document["claims"]:
        claims.append(raw)
        origin_of[raw["id"]] = f"{stem}/{raw['id']}"
        for mutant in slips.get(f"{stem}/{raw['id']}", []):
            new = slip_claim(raw, mutant)
            if new is None or new["id"] in origin_of:
                continue
            try:
                parsed[new["id"]] = _load_claim(problem, new, 0)
            except (SpecError, RecursionError, ValueError, TypeError):
                continue
            claims.append(new)
            origin_of[new["id"]] = None
            slip_ids.append({"id": new["id"], "mutant": mutant["id"]})
    done = {"scaled": [], "reordered": 0, "renamed": {}, "slips": slip_ids, "fallback": None}
    transformed = []
    for raw in claims:
        if options["rescale"] and rng.random() < 0.5:
            factor = rng.choice(FACTORS)
            new = scaled(raw, parsed.get(raw["id"]), factor)
            if new is not None:
                raw = new
                done["scaled"].append(f"{raw['id']} x {factor}")
        if options["reorder"]:
            raw, count = reordered(raw, rng)
            done["reordered"] += count
        transformed.append(raw)
    base = {**document, "claims": claims}
    out = {**document, "claims": transformed}
    mapping = {}
    if options["rename"]:
        names, used = renamable(out)
        mapping = new_names(names, used, k)
        out = renamed(out, mapping)
    done["renamed"] = mapping
    return out, base, origin_of, done


def build(library, out, scale, *, seed=0, mutation=(), expected=None, slips=0.1, dimension_kills=False,
          rename=True, reorder=True, rescale=True, log=None):
    """Write the synthetic library into out; return its manifest."""
    start = time.perf_counter()
    out = Path(out)
    _prepare(out)
    verdicts = report_verdicts(expected) if expected else None
    killed = killed_mutants(mutation, dimension_kills) if mutation else {}
    files = find_files(library)
    sources = []
    for path in files:
        document = read_yaml(path.read_text(encoding="utf-8"), path)
        sources.append((path, document, build_problem(document, path)))
    real_claims = sum(len(d["claims"]) for _, d, _ in sources)
    stems = {p.stem for p, _, _ in sources}
    pool = sorted(((origin, m) for origin, ms in killed.items() if origin.split("/", 1)[0] in stems for m in ms),
                  key=lambda om: om[1]["id"])
    random.Random(seed).shuffle(pool)
    per_copy = min(len(pool), round(slips * real_claims / (1 - slips))) if pool and slips > 0 else 0
    options = {"rename": rename, "reorder": reorder, "rescale": rescale}
    manifest = {"format": FORMAT, "version": VERSION,
                "params": {"library": [str(p) for p in library], "scale": scale, "seed": seed,
                           "mutation": [str(p) for p in mutation], "expected": str(expected) if expected else None,
                           "slips": slips, "dimension_kills": dimension_kills, "rename": rename, "reorder": reorder,
                           "rescale": rescale},
                "real_claims": real_claims, "killed_mutants": len(pool), "copies": {}, "files": {}}
    expected_out = {}
    for k in range(1, scale + 1):
        folder = out / f"copy-{k}"
        folder.mkdir(parents=True)
        chosen = {}
        for j in range(per_copy):
            origin, mutant = pool[((k - 1) * per_copy + j) % len(pool)]
            chosen.setdefault(origin, []).append(mutant)
        counts = {"claims": 0, "slips": 0}
        for path, document, problem in sources:
            rng = random.Random(f"{seed}/{k}/{path.stem}")
            target = folder / f"{path.stem}-k{k}.yaml"
            new, base, origin_of, done = _synthetic_file(document, problem, path, k, rng, chosen, options)
            new = _loadable(new, base, origin_of, target, done)
            target.write_text(_document_text(new), encoding="utf-8")
            for raw in new["claims"]:
                origin = origin_of[raw["id"]]
                expected_out[f"{target.stem}/{raw['id']}"] = "refuted" if origin is None else _expected(
                    origin, raw, verdicts)
            counts["claims"] += len(new["claims"])
            counts["slips"] += len(done["slips"])
            manifest["files"][str(target.relative_to(out))] = {"origin": str(path), **done}
        manifest["copies"][k] = counts
        if log:
            log(f"copy {k}/{scale}: {counts['claims']} claims ({counts['slips']} slips), "
                f"{time.perf_counter() - start:.1f} s")
    manifest["claims"] = len(expected_out)
    manifest["errata_slips"] = sum(c["slips"] for c in manifest["copies"].values())
    manifest["seconds"] = round(time.perf_counter() - start, 3)
    (out / "expected.json").write_text(json.dumps(expected_out, indent=0, sort_keys=True), encoding="utf-8")
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1), encoding="utf-8")
    return manifest


def _loadable(new, base, origin_of, target, done):
    """new if the real loader accepts it; else the file with fewer transformations (said in done)."""
    try:
        build_problem(copy.deepcopy(new), target)
        return new
    except SpecError as exc:
        reason = str(exc)
    for fallback, document in (("not renamed", None), ("untransformed", base)):
        if document is None:  # the transformations without the renaming
            back = {v: k for k, v in done["renamed"].items()}
            document = {**new, "symbols": base.get("symbols"), "claims": [_renamed_claim(c, back)
                                                                          for c in new["claims"]]}
            for section in ("canonical", "new_canonical"):
                if section in base:
                    document[section] = base[section]
        try:
            build_problem(copy.deepcopy(document), target)
        except SpecError:
            continue
        done["fallback"] = f"{fallback}: {reason}"
        if fallback == "untransformed":
            done["scaled"], done["reordered"] = [], 0
        done["renamed"] = {}
        return document
    raise SystemExit(f"{target}: the loader refuses even the untransformed copy: {reason}")


def _prepare(out):
    """An empty folder for the library: a new one, or one this script wrote before (emptied)."""
    if out.resolve() == (ROOT / "problems").resolve() or (ROOT / "problems").resolve() in out.resolve().parents:
        raise SystemExit("the synthetic library is written outside problems/")
    if out.exists():
        manifest = out / "manifest.json"
        ours = manifest.is_file() and json.loads(manifest.read_text(encoding="utf-8")).get("format") == FORMAT
        if not ours and any(out.iterdir()):
            raise SystemExit(f"{out} is not empty and not a synthetic library: give another --out")
        for child in out.glob("copy-*"):
            shutil.rmtree(child)
        for name in ("expected.json", "manifest.json"):
            (out / name).unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", type=int, default=10, help="copies of the library (default 10)")
    parser.add_argument("--out", type=Path, required=True, help="the folder to write (outside problems/)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--library", nargs="+", type=Path, default=[ROOT / "problems"],
                        help="the real library: files or folders (default problems/)")
    parser.add_argument("--mutation", action="append", type=Path, default=[],
                        help="a mutation report (claimcheck mutate --json); repeat for several")
    parser.add_argument("--expected", type=Path, help="the JSON report of a run of the real library")
    parser.add_argument("--slips", type=float, default=0.1, help="the fraction of each copy's claims that are slips")
    parser.add_argument("--dimension-kills", action="store_true",
                        help="also use the mutants killed by their dimensions alone")
    for name in ("rename", "reorder", "rescale"):
        parser.add_argument(f"--no-{name}", dest=name, action="store_false", help=f"do not {name}")
    args = parser.parse_args(argv)
    if args.scale < 1 or not 0 <= args.slips < 1:
        parser.error("--scale is at least 1, --slips in [0, 1)")
    manifest = build(args.library, args.out, args.scale, seed=args.seed, mutation=args.mutation,
                     expected=args.expected, slips=args.slips, dimension_kills=args.dimension_kills,
                     rename=args.rename, reorder=args.reorder, rescale=args.rescale,
                     log=lambda line: print(line, file=sys.stderr))
    fallbacks = sum(1 for f in manifest["files"].values() if f["fallback"])
    print(json.dumps({"out": str(args.out), "copies": args.scale, "claims": manifest["claims"],
                      "real_claims": manifest["real_claims"], "slips": manifest["errata_slips"],
                      "killed_mutants_available": manifest["killed_mutants"], "files": len(manifest["files"]),
                      "fallbacks": fallbacks, "seconds": manifest["seconds"]}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
