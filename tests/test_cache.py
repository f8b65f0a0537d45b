"""The verdict cache: what its key covers, what it keeps, and that a warm run reports as a cold one."""

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from harness import backends, cache
from harness.cache import ResultCache, claim_key, run_context
from harness.language.spec import build_problem
from harness.runner import run_claims
from harness.settings import Settings

ROOT = Path(__file__).parent.parent
SETTINGS = Settings(samples=8, seed=0, timeout=60.0, backends=("sympy",))
DOCUMENT = {
    "source": {"document": "test", "chapter": 1, "problem": "1", "page": 1},
    "symbols": {"x": "real", "a": {"positive": True}},
    "claims": [
        {"id": "square", "kind": "identity", "text": "the square of a sum",
         "lhs": "(x + a)**2", "rhs": "x**2 + 2*a*x + a**2"},
        {"id": "square-wrong", "kind": "identity", "text": "the same without the cross term",
         "lhs": "(x + a)**2", "rhs": "x**2 + a**2", "expect": False, "erratum": "the cross term is lost", "consequence": "result",
         "corrects": "square"},
    ],
}


def _claims(document=DOCUMENT, path="one.yaml"):
    return build_problem(copy.deepcopy(document), path).claims


def _key(document=DOCUMENT, settings=SETTINGS, index=0):
    return claim_key(_claims(document)[index], run_context(settings))


def _changed(edit):
    document = copy.deepcopy(DOCUMENT)
    edit(document)
    return document


@pytest.mark.parametrize("edit", [
    lambda d: d["claims"][0].update(rhs="a**2 + 2*a*x + x**2"),        # a claim field, even an equivalent one
    lambda d: d["claims"][0].update(where=["x > 0"]),
    lambda d: d["symbols"].update(x="positive"),                       # a declaration of the file
    lambda d: d["symbols"].update(b="real"),
    lambda d: d.update(coordinates=["x"]),
], ids=["field", "where", "declaration", "new-symbol", "coordinates"])
def test_changing_what_a_claim_says_or_declares_misses_the_cache(edit):
    assert _key(_changed(edit)) != _key()


@pytest.mark.parametrize("edit", [
    lambda d: d["claims"][0].update(text="the square of a binomial"),
    lambda d: d["claims"][0].update(note="expanded by hand"),
    lambda d: d["claims"][1].update(erratum="the cross term is lost", consequence="result"),
    lambda d: d["claims"][0].update(survivors="none", line=3),
], ids=["text", "note", "erratum", "survivors-line"])
def test_what_a_claim_says_in_words_is_not_in_the_key(edit):
    """No verdict reads them (schema.PROSE_FIELDS); a cached record takes them from the claim at hand."""
    changed = _changed(edit)
    for index in (0, 1):
        assert _key(changed, index=index) == _key(index=index)


def test_the_folder_source_and_title_are_not_in_the_key_but_the_global_id_is():
    """The id (file stem/claim id) seeds the sampler, so it is in the key; where the file is, its source
    and its title are not (a cached record takes them from the claim at hand)."""
    moved = _changed(lambda d: d.update(source={**d["source"], "page": 2}, title="elsewhere"))
    assert claim_key(_claims(moved, "elsewhere/one.yaml")[0], run_context(SETTINGS)) == _key()
    assert claim_key(_claims(DOCUMENT, "problems/two.yaml")[0], run_context(SETTINGS)) != _key()


@pytest.mark.parametrize("change", [
    dict(seed=1), dict(samples=9), dict(timeout=61.0), dict(backends=("sympy", "maxima")),
], ids=["seed", "samples", "timeout", "backends"])
def test_changing_a_setting_misses_the_cache(change):
    assert _key(settings=Settings(**{**SETTINGS.__dict__, **change})) != _key()


@pytest.mark.parametrize("package", ["sympy", "mpmath", "hypothesis", "lark", "python", "maxima"])
def test_changing_a_version_misses_the_cache(package, monkeypatch):
    chosen = ("sympy", "maxima")
    settings = Settings(**{**SETTINGS.__dict__, "backends": chosen})
    before = _key(settings=settings)
    real = backends.versions

    def other(names=()):
        found = real(names)
        return {**found, package: f"{found.get(package)}+1"}
    monkeypatch.setattr(backends, "versions", other)
    assert real(chosen).get(package) is not None or package == "maxima", "the key must hold this version"
    assert _key(settings=settings) != before


def test_changing_the_harness_code_misses_the_cache(monkeypatch):
    before = _key()
    monkeypatch.setattr(cache, "code_fingerprint", lambda: "another harness")
    assert _key() != before


def test_the_code_fingerprint_covers_every_file_of_the_harness_and_the_kinds(tmp_path, monkeypatch):
    import shutil
    for package in cache.CODE_PACKAGES:
        shutil.copytree(ROOT / package, tmp_path / package, ignore=shutil.ignore_patterns("__pycache__"))
    script = ("import sys; sys.path.insert(0, sys.argv[1]); from harness import cache; "
              "assert cache.__file__.startswith(sys.argv[1]); print(cache.code_fingerprint())")
    fingerprint = lambda: subprocess.run([sys.executable, "-c", script, str(tmp_path)], capture_output=True,
                                         text=True, check=True).stdout.strip()
    first = fingerprint()
    assert first == fingerprint() and len(first) == 64
    for touched in ("checks/identity.py", "harness/backends/maxima/prelude.mac", "harness/report/templates"):
        target = tmp_path / touched
        if target.is_dir():
            target = next(p for p in target.rglob("*") if p.is_file())
        target.write_bytes(target.read_bytes() + b"\n")
        assert fingerprint() != first, f"a change to {touched} must start cold"
        first = fingerprint()


def _without_timing(value):
    """The report without what may differ between two runs of the same claims: times and the cache flag
    (two claims with the same key share one stored result, timed in whichever run stored it)."""
    if isinstance(value, dict):
        return {k: _without_timing(v) for k, v in value.items() if k not in ("seconds", "cached")}
    if isinstance(value, list):
        return [_without_timing(v) for v in value]
    return value


def test_a_warm_run_reuses_every_result_and_reports_as_the_cold_run(tmp_path):
    store = ResultCache(tmp_path / "cache")
    cold = run_claims(_claims(), SETTINGS, cache=store)
    assert [r["cached"] for r in cold] == [False, False] and len(store) == 2
    seen = []
    warm = run_claims(_claims(), SETTINGS, cache=store, on_done=seen.append)
    assert [r["cached"] for r in warm] == [True, True] and len(seen) == 2
    assert [r["verdict"] for r in warm] == ["proved", "refuted"]
    assert _without_timing(warm) == _without_timing(cold)
    assert [r["seconds"] for r in warm] == [r["seconds"] for r in cold]


def test_a_claim_moved_to_another_folder_reuses_its_result_and_a_renamed_one_does_not(tmp_path):
    """A cached record takes its file, title and source from the claim at hand; a renamed file gives its claims
    new ids, which seed the sampler: they are checked again, as a cold run would."""
    store = ResultCache(tmp_path / "cache")
    run_claims(_claims(), SETTINGS, cache=store)
    moved = _changed(lambda d: d.update(title="moved"))
    (warm, _) = run_claims(_claims(moved, "chapter/one.yaml"), SETTINGS, cache=store)
    assert warm["cached"] and warm["id"] == "one/square" and warm["file"] == "chapter/one.yaml"
    assert warm["title"] == "moved"
    (renamed, _) = run_claims(_claims(moved, "chapter/renamed.yaml"), SETTINGS, cache=store)
    assert not renamed["cached"] and renamed["id"] == "renamed/square"


@pytest.fixture
def failing_kinds():
    """Kinds whose check fails inside the worker (an error) or kills it (a dead worker)."""
    from harness.language import kinds

    def broken(claim, engine):
        raise ValueError("a bug in a kind")

    def dying(claim, engine):
        os._exit(3)
    kinds.KINDS["identity-broken"] = kinds.Kind("identity-broken", broken, {}, "fails")
    kinds.KINDS["identity-dying"] = kinds.Kind("identity-dying", dying, {}, "dies")
    yield
    del kinds.KINDS["identity-broken"], kinds.KINDS["identity-dying"]


def test_timeouts_dead_workers_and_errors_are_not_kept(tmp_path, failing_kinds):
    from harness.language.spec import load_problem
    store = ResultCache(tmp_path / "cache")
    slow, quick = run_claims(load_problem(ROOT / "tests" / "runs" / "hang.yaml").claims,
                             Settings(timeout=3.0, backends=("sympy",)), cache=store)
    assert slow["verdict"] == "inconclusive" and "timed out" in slow["detail"] and quick["verdict"] == "proved"
    assert len(store) == 1
    broken, dying = _claims()
    broken.kind, dying.kind = "identity-broken", "identity-dying"
    results = run_claims([broken, dying], SETTINGS, cache=store)
    assert [r["verdict"] for r in results] == ["error", "error"] and "worker died" in results[1]["detail"]
    assert len(store) == 1
    assert not any(r["cached"] for r in run_claims([broken, dying], SETTINGS, cache=store))


def test_the_cli_reruns_only_the_file_that_changed(tmp_path):
    import yaml
    library = tmp_path / "library"
    library.mkdir()
    (library / "one.yaml").write_text(yaml.safe_dump(DOCUMENT))
    (library / "two.yaml").write_text(yaml.safe_dump(_changed(lambda d: d.update(title="two"))))
    run = lambda name: subprocess.run(
        [sys.executable, "-m", "harness.cli", "run", str(library), "--backend", "sympy", "--samples", "8",
         "--cache-dir", str(tmp_path / "cache"), "--json", str(tmp_path / name)], capture_output=True, text=True,
        timeout=600, cwd=tmp_path)
    cold = run("cold.json")
    assert cold.returncode == 0, cold.stderr
    warm = run("warm.json")
    assert warm.returncode == 0 and "4 of the 4 results are from the verdict cache" in warm.stdout
    reports = {name: json.loads((tmp_path / name).read_text()) for name in ("cold.json", "warm.json")}
    assert _without_timing(reports["warm.json"]) == _without_timing(reports["cold.json"])
    (library / "two.yaml").write_text(yaml.safe_dump(_changed(lambda d: d["claims"][0].update(rhs="(a + x)**2"))))
    run("touched.json")
    touched = json.loads((tmp_path / "touched.json").read_text())["claims"]
    assert {c["id"]: c["cached"] for c in touched} == {
        "one/square": True, "one/square-wrong": True, "two/square": False, "two/square-wrong": True}
    # Words only (a note, a text): nothing is checked again, and the record says the new words.
    reworded = _changed(lambda d: d["claims"][0].update(rhs="(a + x)**2", note="as a square", text="reworded"))
    (library / "two.yaml").write_text(yaml.safe_dump(reworded))
    run("reworded.json")
    records = {c["id"]: c for c in json.loads((tmp_path / "reworded.json").read_text())["claims"]}
    assert all(c["cached"] for c in records.values())
    assert (records["two/square"]["note"], records["two/square"]["text"]) == ("as a square", "reworded")
    uncached = subprocess.run([sys.executable, "-m", "harness.cli", "run", str(library / "one.yaml"), "--backend",
                               "sympy", "--samples", "8", "--no-cache", "--cache-dir", str(tmp_path / "cache")],
                              capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert uncached.returncode == 0 and "verdict cache" not in uncached.stdout
    cleared = subprocess.run([sys.executable, "-m", "harness.cli", "cache", "clear", "--cache-dir",
                              str(tmp_path / "cache")], capture_output=True, text=True, timeout=600)
    # 5: one's two, two's two, and two's edited square (the id is in the key: it seeds the sampler)
    assert cleared.returncode == 0 and "cleared 5 result(s)" in cleared.stdout
    assert len(ResultCache(tmp_path / "cache")) == 0


def test_concurrent_runs_share_one_cache(tmp_path):
    """Two runs writing at once: SQLite's locking, not luck, keeps the store whole."""
    import yaml
    for name in ("a", "b"):
        document = _changed(lambda d: d.update(title=name))
        for claim in document["claims"]:
            claim["id"] += f"-{name}"
        for claim in document["claims"][1:]:
            claim["corrects"] += f"-{name}"
        (tmp_path / f"{name}.yaml").write_text(yaml.safe_dump(document))
    command = lambda name: [sys.executable, "-m", "harness.cli", "run", str(tmp_path / f"{name}.yaml"), "--backend",
                            "sympy", "--samples", "8", "--cache-dir", str(tmp_path / "cache")]
    runs = [subprocess.Popen(command(name), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for name in ("a", "b")]
    for process in runs:
        _, stderr = process.communicate(timeout=600)
        assert process.returncode == 0, stderr
    assert len(ResultCache(tmp_path / "cache")) == 4


def test_a_cache_folder_that_cannot_be_used_is_a_usage_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    result = subprocess.run([sys.executable, "-m", "harness.cli", "run", "tests/runs/mismatch.yaml",
                             "--cache-dir", str(blocker / "cache")], capture_output=True, text=True, cwd=ROOT,
                            timeout=600)
    assert result.returncode == 2 and "cannot use the cache" in result.stderr


def test_a_warm_rerun_parses_only_the_files_with_a_claim_the_cache_lacks(tmp_path, monkeypatch):
    """Issue 11: a file whose every claim is cached is read as its YAML only (a Claim's key is what it
    says as written); a file with one uncached claim is parsed, and its claim checked."""
    import yaml
    from click.testing import CliRunner

    from harness.cli import main
    from harness.language import spec
    library = tmp_path / "library"
    library.mkdir()
    (library / "one.yaml").write_text(yaml.safe_dump(DOCUMENT))
    (library / "two.yaml").write_text(yaml.safe_dump(_changed(lambda d: d.update(title="two"))))
    args = ["run", str(library), "--backend", "sympy", "--samples", "8", "--cache-dir", str(tmp_path / "cache")]
    assert CliRunner().invoke(main, [*args, "--json", str(tmp_path / "cold.json")]).exit_code == 0
    parsed = []
    build = spec._built  # what parses a file's claims, after its top level is read
    monkeypatch.setattr(spec, "_built", lambda document, path: parsed.append(Path(path).name) or build(document, path))
    warm = CliRunner().invoke(main, [*args, "--json", str(tmp_path / "warm.json")])
    assert warm.exit_code == 0 and parsed == [], "a warm rerun parses nothing"
    reports = [json.loads((tmp_path / name).read_text()) for name in ("cold.json", "warm.json")]
    assert _without_timing(reports[1]) == _without_timing(reports[0])
    (library / "two.yaml").write_text(yaml.safe_dump(_changed(lambda d: d["claims"][0].update(rhs="(a + x)**2"))))
    touched = CliRunner().invoke(main, [*args, "--json", str(tmp_path / "touched.json")])
    assert touched.exit_code == 0 and parsed == ["two.yaml"]
    records = json.loads((tmp_path / "touched.json").read_text())["claims"]
    assert {c["id"]: c["cached"] for c in records} == {
        "one/square": True, "one/square-wrong": True, "two/square": False, "two/square-wrong": True}


def test_a_claim_the_cache_lost_after_the_load_is_parsed_and_checked(tmp_path):
    """An outline's claim handed to the runner (another run cleared the cache meanwhile) is parsed, not lost."""
    import yaml

    from harness.language.spec import read_outline
    path = tmp_path / "one.yaml"
    path.write_text(yaml.safe_dump(DOCUMENT))
    outline = read_outline(path)
    results = run_claims(outline.claims, SETTINGS, cache=ResultCache(tmp_path / "empty-cache"))
    assert [r["verdict"] for r in results] == ["proved", "refuted"] and not any(r["cached"] for r in results)
