"""The Dask executor (issue 12, item 1): on a LocalCluster of two workers, a claim keeps the guarantees
of the local runner: its timeout, a crash that costs that claim only, a dead Dask worker that costs its
claim and is replaced, one Maxima per worker for all its claims, and the verdicts of a local run."""

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import pytest

pytest.importorskip("distributed", reason="dask's distributed is not installed (pip install 'claimcheck[dask]')")
import cloudpickle  # noqa: E402  (distributed's)

from harness.backends import maxima  # noqa: E402
from harness.cache import ResultCache, code_fingerprint  # noqa: E402
from harness.dask_executor import ClaimNotChecked, DaskExecutor, Plugin  # noqa: E402
from harness.language.spec import load_problem  # noqa: E402
from harness.runner import run_claims  # noqa: E402
from harness.settings import Settings  # noqa: E402

HERE = Path(__file__).parent
ROOT = HERE.parent
SEEDED = Settings(samples=20, seed=7, timeout=60.0)
# The faults below are injected into the workers with client.run: sent by value, not imported there.
cloudpickle.register_pickle_by_value(sys.modules[__name__])


@pytest.fixture(scope="module")
def executor():
    code_fingerprint.cache_clear()  # the harness's files as they are now (others may edit a checkout)
    with DaskExecutor() as chosen:
        chosen.start(jobs=2).wait_for_workers(2, timeout=60)
        yield chosen


def _claims(name):
    return load_problem(HERE / "runs" / f"{name}.yaml").claims


def _by_id(results):
    return {r["id"]: r for r in results}


def _alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except ProcessLookupError:
        return False


def test_a_claim_past_its_timeout_is_inconclusive_and_the_others_get_their_verdicts(executor):
    slow, quick = run_claims(_claims("hang"), Settings(timeout=3.0), jobs=2, executor=executor)
    assert slow["verdict"] == "inconclusive" and "timed out after 3 s" in slow["detail"]
    assert slow["seconds"] < 30
    assert quick["verdict"] == "proved"


def _crash_on(global_id):
    """In a worker: the child forked for this claim exits at once (what a segfault in a CAS looks like)."""
    from harness import runner
    original = runner.check_claim

    def check(claim, settings):
        if claim.global_id == global_id:
            os._exit(3)
        return original(claim, settings)
    check.original = original
    runner.check_claim = check


def _undo_crash():
    from harness import runner
    runner.check_claim = getattr(runner.check_claim, "original", runner.check_claim)


def test_a_claim_whose_child_crashes_costs_that_claim_only(executor):
    workers = {address: w["pid"] for address, w in executor.workers().items()}
    executor.client.run(_crash_on, "seeded/trig-wrong")
    try:
        results = _by_id(run_claims(_claims("seeded"), SEEDED, jobs=2, executor=executor))
    finally:
        executor.client.run(_undo_crash)
    crashed = results.pop("seeded/trig-wrong")
    assert crashed["verdict"] == "error" and "worker died (exit code 3)" in crashed["detail"]
    assert {i: r["verdict"] for i, r in results.items()} == {
        "seeded/product-rule-wrong": "refuted", "seeded/integer-wrong": "refuted", "seeded/mixed-true": "proved"}
    assert {address: w["pid"] for address, w in executor.workers().items()} == workers  # no Dask worker died


def _die_on(claim_id):
    """In a worker: the Dask worker process itself dies when it is sent this claim."""
    from harness import dask_executor
    original = dask_executor.Plugin.check

    def check(self, task):
        if task["id"] == claim_id:
            os._exit(1)
        return original(self, task)
    check.original = original
    dask_executor.Plugin.check = check


def _undo_die():
    from harness import dask_executor
    dask_executor.Plugin.check = getattr(dask_executor.Plugin.check, "original", dask_executor.Plugin.check)


def test_a_dask_worker_that_dies_costs_its_claim_and_is_replaced(executor, tmp_path):
    before = {w["pid"] for w in executor.workers().values()}
    claims = _claims("seeded")
    cache = ResultCache(tmp_path / "cache")
    executor.client.run(_die_on, "integer-wrong")
    try:
        results = run_claims(claims, SEEDED, jobs=2, executor=executor, cache=cache)
    finally:
        executor.client.run(_undo_die)
    assert [r["id"] for r in results] == [c.global_id for c in claims]  # none lost, none twice
    results = _by_id(results)
    dead = results.pop("seeded/integer-wrong")
    assert dead["verdict"] == "error" and "the Dask worker" in dead["detail"] and "died" in dead["detail"]
    assert {i: r["verdict"] for i, r in results.items()} == {
        "seeded/product-rule-wrong": "refuted", "seeded/trig-wrong": "refuted", "seeded/mixed-true": "proved"}
    assert len(cache) == 3, "the dead worker's claim is not cached"
    executor.client.wait_for_workers(2, timeout=60)  # its nanny has started another
    (quick,) = run_claims(_claims("hang")[1:], SEEDED, jobs=2, executor=executor)
    assert quick["verdict"] == "proved"
    after = executor.workers()
    assert len(after) == 2 and {w["pid"] for w in after.values()} != before
    if maxima.available():
        assert all(w["maxima"] for w in after.values()), "the new worker has its Maxima"


def _log_maxima_starts(path):
    """In a worker: every Maxima process started from now on writes the pid of the process starting it."""
    from harness.backends.maxima import process
    original = process.MaximaSession._spawn

    def spawn(self):
        with open(path, "a") as log:
            log.write(f"{os.getpid()}\n")
        return original(self)
    spawn.original = original
    process.MaximaSession._spawn = spawn


def _undo_log():
    from harness.backends.maxima import process
    process.MaximaSession._spawn = getattr(process.MaximaSession._spawn, "original", process.MaximaSession._spawn)


@pytest.mark.skipif(not maxima.available(), reason="Maxima is not installed")
def test_each_dask_worker_uses_one_maxima_for_all_its_claims(executor, tmp_path):
    claims = _claims("seeded") + _claims("hang")[1:] + load_problem(
        ROOT / "problems/goldstein/ch09/9.31-oscillator-constant.yaml").claims
    log = tmp_path / "maxima-starts"
    executor.client.run(_log_maxima_starts, str(log))
    try:
        results = run_claims(claims, Settings(samples=20, seed=7, backends=("maxima",)), jobs=2, executor=executor)
        workers = executor.workers()
    finally:
        executor.client.run(_undo_log)
    proved = [r for r in results if r["verdict"] == "proved"]
    assert len(proved) >= 3 and all(r["proved_alone"] for r in proved), "Maxima proved them"
    assert sorted(int(pid) for pid in log.read_text().split()) == sorted(w["pid"] for w in workers.values()), \
        "one Maxima started per worker, by the worker itself: no claim's child started its own"
    assert all(w["maxima"] and _alive(w["maxima"]) for w in workers.values())
    assert sum(w["checked"] for w in workers.values()) == len(claims) and all(w["checked"] for w in workers.values())
    assert all(executor.client.run(_ready_to_fork).values()), "each worker warmed up once before its first fork"


def _ready_to_fork():
    """In a worker (client.run: its main thread): the warm-up ran here, and what it left is frozen."""
    import gc

    import hypothesis.core

    from harness import runner
    return (runner._ready_to_fork == [os.getpid()] and gc.get_freeze_count() > 0
            and hypothesis.core.threadlocal._hypothesis_global_random is not None)


@pytest.mark.skipif(not maxima.available(), reason="Maxima is not installed")
def test_the_workers_maxima_stop_when_the_run_ends(executor):
    """A second run on the same cluster, through its scheduler's address: at its end, its plugin is removed
    from the workers, which stops their Maxima; the workers go on."""
    with DaskExecutor(executor.cluster.scheduler_address) as other:
        run_claims(_claims("hang")[1:], Settings(samples=10, backends=("maxima",)), executor=other)
        theirs = other.workers()
    assert all(w["maxima"] for w in theirs.values())
    deadline = time.monotonic() + 20
    while any(_alive(w["maxima"]) for w in theirs.values()) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not any(_alive(w["maxima"]) for w in theirs.values())
    assert {w["pid"] for w in executor.workers().values()} == {w["pid"] for w in theirs.values()}


def test_a_file_changed_during_the_run_is_not_checked_from_its_new_text(executor, tmp_path):
    spec = tmp_path / "changed.yaml"
    spec.write_text((HERE / "runs" / "hang.yaml").read_text())
    claims = load_problem(spec).claims[1:]
    spec.write_text(spec.read_text().replace("lhs: x\n", "lhs: 2*x\n"))
    (result,) = run_claims(claims, SEEDED, executor=executor)
    assert result["verdict"] == "error" and "changed during the run" in result["detail"]


def test_a_worker_with_other_code_or_versions_is_refused():
    plugin = Plugin(("sympy",), {"code": "another claimcheck", "versions": {}})
    with pytest.raises(ClaimNotChecked, match="runs other code or versions than the client"):
        plugin.setup(SimpleNamespace(address="tcp://elsewhere:1234"))


def claimcheck(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "harness.cli", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def _verdicts(path):
    report = json.loads(Path(path).read_text())
    return [(c["id"], c["verdict"], c["counterexample"], c["steps"] and [s["verdict"] for s in c["steps"]])
            for c in report["claims"]]


def test_claimcheck_run_with_dask_gives_the_verdicts_of_a_local_run(tmp_path):
    runs = []
    for executor in ("local", "dask"):
        result = claimcheck("run", str(HERE / "runs" / "seeded.yaml"), "--seed", "7", "--samples", "40", "--jobs", "2",
                            "--no-cache", "--executor", executor, "--json", str(tmp_path / f"{executor}.json"))
        assert result.returncode == 0, result.stdout + result.stderr
        runs.append(_verdicts(tmp_path / f"{executor}.json"))
    assert runs[0] == runs[1]
    assert any(example for _, _, example, _ in runs[0]), "the comparison must include counterexamples"


def test_a_scheduler_that_cannot_be_reached_is_a_usage_error(tmp_path):
    start = time.monotonic()
    result = claimcheck("run", str(HERE / "runs" / "seeded.yaml"), "--executor", "dask",
                        "--scheduler", "tcp://127.0.0.1:1", "--json", str(tmp_path / "r.json"), timeout=120)
    assert result.returncode == 2, result.stdout + result.stderr
    assert "cannot reach the Dask scheduler at 'tcp://127.0.0.1:1'" in result.stderr
    assert "Traceback" not in result.stderr and not (tmp_path / "r.json").exists()
    assert time.monotonic() - start < 60
    malformed = claimcheck("run", str(HERE / "runs" / "seeded.yaml"), "--executor", "dask", "--scheduler", "tcp://h:x")
    assert malformed.returncode == 2 and "not a Dask scheduler's address" in malformed.stderr
    alone = claimcheck("run", str(HERE / "runs" / "seeded.yaml"), "--scheduler", "tcp://127.0.0.1:1")
    assert alone.returncode == 2 and "a scheduler is for --executor dask" in alone.stderr


def test_the_executor_and_the_scheduler_come_from_the_project_table(tmp_path):
    spec = str(HERE / "runs" / "hang.yaml")
    (tmp_path / "pyproject.toml").write_text('[tool.claimcheck]\nexecutor = "dask"\nscheduler = "tcp://h:x"\n')
    table = subprocess.run([sys.executable, "-m", "harness.cli", "run", spec, "-k", "quick"], capture_output=True,
                           text=True, timeout=120, cwd=tmp_path)
    assert table.returncode == 2 and "'tcp://h:x' is not a Dask scheduler's address" in table.stderr
    local = subprocess.run([sys.executable, "-m", "harness.cli", "run", spec, "-k", "quick", "--executor", "local",
                            "--samples", "10"], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert local.returncode == 0, local.stdout + local.stderr  # the table's scheduler is for the dask executor only
    (tmp_path / "pyproject.toml").write_text('[tool.claimcheck]\nexecutor = "remote"\n')
    bad = subprocess.run([sys.executable, "-m", "harness.cli", "run", spec], capture_output=True, text=True,
                         timeout=120, cwd=tmp_path)
    assert bad.returncode == 2 and "executor" in bad.stderr
