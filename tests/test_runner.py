"""The runner: timeouts, isolation of a crashing claim, reproducibility."""

import gc
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import load_case_file

from harness.language import kinds
from harness.language.kinds import Kind
from harness.language.spec import load_problem
from harness.language.verdicts import Outcome
from harness.runner import run_claims
from harness.settings import Settings

HERE = Path(__file__).parent


def claimcheck(*args):
    return subprocess.run([sys.executable, "-m", "harness.cli", *args], capture_output=True, text=True, timeout=300)


def test_a_hanging_claim_is_cut_at_the_timeout_and_the_run_goes_on():
    problem = load_problem(HERE / "runs" / "hang.yaml")
    slow, quick = run_claims(problem.claims, Settings(timeout=3.0), jobs=1)
    assert slow["verdict"] == "inconclusive" and "timed out after 3 s" in slow["detail"]
    assert slow["seconds"] < 30
    assert quick["verdict"] == "proved"


def _registered(name, check, description):
    """A kind of the test's own, registered while the test runs."""
    kinds.KINDS[name] = Kind(name, check, {}, description)
    yield
    del kinds.KINDS[name]


@pytest.fixture
def crashing_kind():
    def check(claim, engine):
        os._exit(3)  # what a segfault in a CAS looks like from outside

    yield from _registered("identity-crash", check, "crashes")


def test_a_crashing_claim_costs_that_claim_only(crashing_kind):
    problem, _ = load_case_file(HERE / "cases" / "derivation.yaml")
    first, second = problem.claims
    first.kind = "identity-crash"
    crashed, fine = run_claims([first, second], Settings(samples=20), jobs=2)
    assert crashed["verdict"] == "error" and "worker died (exit code 3)" in crashed["detail"]
    assert fine["verdict"] == "refuted"


@pytest.fixture
def counting_kind():
    def check(claim, engine):  # what a hypothesis search's gc.collect() would walk in this worker
        return Outcome.error(f"{len(gc.get_objects())} objects")

    yield from _registered("identity-count", check, "counts")


def test_a_worker_collects_none_of_what_its_parent_made(counting_kind):
    problem, _ = load_case_file(HERE / "cases" / "derivation.yaml")
    claims = problem.claims[:2]
    for claim in claims:
        claim.kind = "identity-count"
    run_claims(claims, Settings(samples=20), jobs=1)  # the parent is ready to fork: frozen once
    made_since = [[n] for n in range(300_000)]  # what a long run keeps: its records
    counted = run_claims(claims, Settings(samples=20), jobs=1)
    del made_since  # kept alive while the workers ran
    for result in counted:
        assert int(result["detail"].split()[0]) < 100_000, result["detail"]


def _verdicts(path):
    report = json.loads(Path(path).read_text())
    return [(c["id"], c["verdict"], c["counterexample"], c["steps"] and [s["verdict"] for s in c["steps"]])
            for c in report["claims"]]


def test_the_same_seed_gives_the_same_verdicts(tmp_path):
    runs = []
    for name in ("a.json", "b.json"):
        result = claimcheck("run", str(HERE / "runs" / "seeded.yaml"), "--seed", "7", "--samples", "40", "--jobs", "2",
                            "--json", str(tmp_path / name))
        assert result.returncode == 0, result.stdout
        runs.append(_verdicts(tmp_path / name))
    assert runs[0] == runs[1]
    assert any(example for _, _, example, _ in runs[0]), "the comparison must include counterexamples"


def test_the_warm_up_claims_take_the_paths_they_warm():
    """A warm-up claim that errored would warm nothing, and no verdict would say so."""
    from harness import runner
    from harness.language.spec import build_problem
    settings = Settings(samples=10, backends=("sympy",))
    claims = build_problem(runner.WARM_UP, "warm-up.yaml").claims
    verdicts = {c.id: runner.check_claim(c.parse(), settings).verdict for c in claims}
    assert verdicts == {"product-rule": "proved", "square-slip": "refuted"}


_FRESH_RUN = """
import json, sys
from harness import runner
from harness.language.spec import load_problem
from harness.settings import Settings
if sys.argv[2] == "cold":
    runner._ready_to_fork.append(0)  # as if already done: no warm-up, no freeze
claims = load_problem(sys.argv[1]).claims
results = runner.run_claims(claims, Settings(samples=40, seed=3), jobs=2)
untimed = lambda v: ({k: untimed(x) for k, x in v.items() if k != "seconds"} if isinstance(v, dict)
                     else [untimed(x) for x in v] if isinstance(v, list) else v)
print(json.dumps(untimed(results)))
print(runner._ready_to_fork == [0], file=sys.stderr)
"""


def test_the_warm_up_before_a_run_forks_changes_no_record():
    runs = {}
    for mode in ("cold", "warm"):
        done = subprocess.run([sys.executable, "-c", _FRESH_RUN, str(HERE / "runs" / "seeded.yaml"), mode],
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        assert done.stderr.split()[-1] == str(mode == "cold"), "the warm-up ran only where it was not disabled"
        runs[mode] = json.loads(done.stdout)
    assert runs["cold"] == runs["warm"]
    assert any(r["counterexample"] for r in runs["warm"]), "the comparison must include counterexamples"


def test_a_time_limit_holds_even_when_python_swallows_the_alarm(monkeypatch):
    """An alarm raised inside a gc callback (hypothesis installs one) is ignored by Python: the limit
    must fire again, or a strategy would run on unbounded until the claim's timeout."""
    import gc
    import sys
    import time

    from harness import limits as symbolic

    # gc.collect() also runs finalizers, where an alarm is dropped to sys.unraisablehook; pytest's hook
    # is Python code a repeated alarm can land in, which pytest then reports as a failure of its own.
    monkeypatch.setattr(sys, "unraisablehook", lambda unraisable: None)

    def callback(phase, info):  # every exception raised while it runs is printed and dropped
        sum(range(200))

    gc.callbacks.append(callback)
    start = time.process_time()
    try:
        with pytest.raises(symbolic.StrategyTimeout):
            with symbolic.time_limit(0.2):
                while time.process_time() - start < 30:
                    [object() for _ in range(2000)]
                    gc.collect()
    finally:
        gc.callbacks.remove(callback)
    assert time.process_time() - start < 10


def test_a_time_limit_holds_when_the_alarm_lands_in_a_finalizer(monkeypatch):
    """An alarm raised in a __del__ is dropped and handed to sys.unraisablehook: the limit must fire
    again until one lands where it counts."""
    import sys
    import time

    from harness import limits as symbolic

    dropped = []
    monkeypatch.setattr(sys, "unraisablehook", lambda unraisable: dropped.append(unraisable.exc_type))

    class Finalized:
        def __del__(self):  # until an alarm has been dropped, nearly all of the time goes here
            if not dropped:
                sum(range(20000))

    for attempt in range(5):  # the first alarm may, rarely, land outside the finalizer: try again
        start = time.process_time()
        with pytest.raises(symbolic.StrategyTimeout):
            with symbolic.time_limit(0.2):
                while time.process_time() - start < 30:
                    Finalized()
                    sum(range(200))
        assert time.process_time() - start < 10
        if dropped:
            break
    assert symbolic.StrategyTimeout in dropped


def test_an_interrupted_run_exits_130_and_leaves_no_worker_behind(tmp_path):
    """The README's exit code 130 (Ctrl-C) and "an interrupted run stops the claims in flight": a run in the
    middle of a claim that outlasts every patience, interrupted, ends at once, its workers and its Maxima gone,
    and writes no report."""
    import signal
    import time

    import psutil
    run = subprocess.Popen([sys.executable, "-m", "harness.cli", "run", str(HERE / "runs" / "hang.yaml"),
                            "--timeout", "600", "--no-cache", "--json", str(tmp_path / "r.json")],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # as from a terminal
    tree, deadline = psutil.Process(run.pid), time.monotonic() + 120
    while time.monotonic() < deadline and not any("python" in c.name() for c in tree.children()):
        time.sleep(0.2)  # until the slow claim's worker (a forked Python beside the Maxima of its slot) runs
    workers = tree.children(recursive=True)
    assert any("python" in c.name() for c in workers), "the run started no worker"
    time.sleep(1.0)
    run.send_signal(signal.SIGINT)
    try:
        _, stderr = run.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        for process in [tree, *tree.children(recursive=True)]:
            process.kill()
        pytest.fail("the interrupted run went on")
    assert run.returncode == 130 and "interrupted" in stderr and "Traceback" not in stderr, stderr
    assert not (tmp_path / "r.json").exists()
    _, alive = psutil.wait_procs(workers, timeout=5)
    assert not [p for p in alive if p.status() != psutil.STATUS_ZOMBIE], alive
