"""bench/synth.py: the synthetic library for measuring (issue 12). Over the two small fixtures of tests/synth/
(and their mutation report, made by `claimcheck mutate tests/synth --backend sympy --samples 20 --per-claim 3
--json tests/synth/mutation.json`), at scale 2: it lints, renames, counts its slips, expects every claim, and
one copy checked by the real pipeline gives exactly the expected verdicts."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
HERE = Path(__file__).parent / "synth"
sys.path.insert(0, str(ROOT / "bench"))

import synth

from harness.language.spec import load_library
from harness.runner import run_claims
from harness.settings import Settings

SETTINGS = Settings(samples=20, backends=("sympy",))
LIBRARY = [HERE / "oscillator.yaml", HERE / "algebra.yaml"]
MUTATION = HERE / "mutation.json"


def _claims(paths):
    problems, errors = load_library(paths)
    assert not errors, errors
    return [c for p in problems for c in p.claims]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("synth")
    originals = _claims(LIBRARY)
    records = run_claims(originals, SETTINGS)
    report = tmp / "results.json"
    report.write_text(json.dumps({"claims": [{"id": r["id"], "verdict": r["verdict"]} for r in records]}))
    out = tmp / "lib"
    manifest = synth.build(LIBRARY, out, 2, seed=1, mutation=[MUTATION], expected=report)
    return out, manifest, {r["id"]: r["verdict"] for r in records}


def test_every_file_lints(built):
    out, manifest, _ = built
    done = subprocess.run([sys.executable, "-m", "harness.cli", "lint", str(out)], capture_output=True, text=True,
                          timeout=120, cwd=out, check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    assert len(list(out.rglob("*.yaml"))) == 4 and all(f["fallback"] is None for f in manifest["files"].values())


def test_renamed_symbols_are_gone(built):
    out, manifest, _ = built
    renamed = 0
    for relative, done in manifest["files"].items():
        document = synth.read_yaml((out / relative).read_text(), out / relative)
        tokens = set(document["symbols"])
        for claim in document["claims"]:
            for _, text in synth._leaves(claim):
                tokens |= set(synth.TOKEN.findall(text))
        assert not tokens & set(done["renamed"]), relative
        assert set(done["renamed"].values()) <= tokens
        renamed += len(done["renamed"])
        if "algebra" in relative:  # a and b are written in LaTeX in one claim: never renamed; u and w are
            assert set(done["renamed"]) == {"u", "w"}
        else:  # x is a coordinate
            assert set(done["renamed"]) == {"m", "k", "A"}
    assert renamed == 10


def test_reordered_and_rescaled(built):
    _, manifest, _ = built
    files = manifest["files"].values()
    assert sum(f["reordered"] for f in files) > 0 and sum(len(f["scaled"]) for f in files) > 0
    scaled_kinds = {s.split(" x ")[0] for f in files for s in f["scaled"]}
    assert not scaled_kinds & {"number", "vector", "tex-names", "motion"}  # value, vector, LaTeX, not a kind scaled


def test_errata_are_the_killed_mutants_used(built):
    out, manifest, _ = built
    report = json.loads(MUTATION.read_text())
    killed = {m["id"] for c in report["claims"] for m in c["details"] if m["status"] == "killed"
              and m["verdict"] == "refuted" and not m["by_dimensions"]}
    used = [s["mutant"] for f in manifest["files"].values() for s in f["slips"]]
    assert used and set(used) <= killed
    slips = [c for c in _claims([out]) if (c.erratum or "").startswith("synthetic slip: ")]
    assert len(slips) == len(used) == manifest["errata_slips"]
    assert all(not c.expect and c.consequence == "result" and c.corrects is None for c in slips)


def test_expected_covers_every_claim(built):
    out, _, origins = built
    expected = json.loads((out / "expected.json").read_text())
    claims = _claims([out])
    assert set(expected) == {c.global_id for c in claims}
    for c in claims:
        origin = c.global_id.split("/", 1)[0].rsplit("-k", 1)[0] + "/" + c.id
        assert expected[c.global_id] == ("refuted" if "-slip-" in c.id else origins[origin])


def test_a_copy_gives_exactly_the_expected_verdicts(built):
    out, _, _ = built
    expected = json.loads((out / "expected.json").read_text())
    claims = _claims([out / "copy-2"])
    records = run_claims(claims, SETTINGS)
    assert {r["id"]: r["verdict"] for r in records} == {c.global_id: expected[c.global_id] for c in claims}
    assert all(r["ok"] for r in records)


def test_without_a_mutation_report_there_are_no_slips(tmp_path):
    manifest = synth.build(LIBRARY, tmp_path / "lib", 1)
    assert manifest["errata_slips"] == 0
    expected = json.loads((tmp_path / "lib" / "expected.json").read_text())
    assert set(expected.values()) == {synth.HOLDS, "refuted"}


def test_refuses_to_write_into_the_library(tmp_path):
    with pytest.raises(SystemExit):
        synth.build(LIBRARY, ROOT / "problems" / "synthetic", 1)
    (tmp_path / "other.txt").write_text("not ours")
    with pytest.raises(SystemExit):
        synth.build(LIBRARY, tmp_path, 1)
