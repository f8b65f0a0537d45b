"""Running claims: each in a forked worker process, with a timeout, a few at a time.

A worker that crashes, hangs or runs out of memory costs its own claim only:
the claim is reported as an error or as inconclusive and the run goes on.

The runner consults the verdict cache, then hands the claims it does not have to an executor
(`Executor`): `LocalExecutor`, the default, forks the workers on this machine; another executor
(harness.dask_executor) sends the claims elsewhere and, there, checks each with a LocalExecutor.
"""

from __future__ import annotations

import dataclasses
import gc
import multiprocessing
import os
import resource
import threading
import time
import traceback
from collections import deque
from multiprocessing.connection import wait
from typing import Any, Callable, Protocol

from harness.backends import WorkerSlots, resolve
from harness.cache import ResultCache, claim_key, run_context, worth_keeping
from harness.engine import Engine
from harness.language.errors import SpecError
from harness.language.jet import evaluate_all
from harness.language.kinds import all_kinds
from harness.language.spec import Claim, build_problem
from harness.language import dimensions
from harness.language.verdicts import Outcome, Part, Verdict, is_ok
from harness.report.mathml import claim_math
from harness.settings import Settings

MEMORY_LIMIT = 6 * 1024 ** 3  # bytes of address space per worker
ORPHAN_CPU_FACTOR = 2  # CPU seconds a worker may spend, in timeouts (plus 30 s)
MAX_RESULT_TEXT = 10_000  # characters of each text a worker reports (a printed expression can be huge)


def check_claim(claim: Claim, settings: Settings) -> Outcome:
    """The dimension check, then the claim's kind decides it; any failure becomes an `error` verdict."""
    dims = _guarded(dimensions.check_claim, claim)
    if isinstance(dims, Outcome):
        return dims
    if dims is not None and not dims["consistent"]:  # refuted whatever the calculus would say
        outcome = Outcome(Verdict.REFUTED, f"dimensions: {dims['detail']}",
                          parts=[Part("dimensions", Verdict.REFUTED, dims["detail"])], failing_part=0)
    else:
        outcome = _guarded(_decide, claim, settings)
    outcome.dimensions = dims
    return outcome


def _decide(claim: Claim, settings: Settings) -> Outcome:
    # The parser leaves derivatives unevaluated (so that loading is cheap): carry them out here.
    claim = dataclasses.replace(claim, fields=evaluate_all(claim.fields), where=evaluate_all(claim.where))
    return all_kinds()[claim.kind].check(claim, Engine(claim, settings))


def _guarded(function, *args):
    """function(*args), or the error Outcome of what it raised."""
    try:
        return function(*args)
    except SpecError as exc:
        return Outcome.error(exc.problem + (f" (field {exc.field!r})" if exc.field else "")
                             + (f" (hint: {exc.hint})" if exc.hint else ""))
    except MemoryError:
        return Outcome.error("out of memory")
    except RecursionError:
        return Outcome.error("expression too deeply nested (recursion limit)")
    except Exception as exc:  # a failure inside SymPy or mpmath: report it, keep the run going
        frame = traceback.extract_tb(exc.__traceback__)[-1]
        return Outcome.error(f"{type(exc).__name__}: {exc} (at {os.path.basename(frame.filename)}:{frame.lineno})")


def record(claim: Claim, outcome: Outcome, seconds: float, backends: tuple[str, ...] | None = ()) -> dict:
    """One claim's entry in the JSON report."""
    return {
        **_file_fields(claim),
        "kind": claim.kind,
        "expect": claim.expect,
        "verdict": str(outcome.verdict),
        "ok": is_ok(claim.expect, outcome.verdict),
        "steps": _cut_texts([p.as_dict() for p in outcome.parts]) if outcome.parts else None,
        "failing_step": outcome.failing_part,
        "proved_alone": outcome.proved_alone(backends),
        "counterexample": _cut_texts(outcome.counterexample),
        "detail": _cut_texts(outcome.detail),
        "seconds": round(seconds, 3),
        "math": claim_math(claim),
        "dimensions": outcome.dimensions,
        "cached": False,
    }


def _file_fields(claim: Claim) -> dict:
    """The fields of a record that come from where the claim is and from what it says in words (not what
    it claims): the verdict cache's key does not cover them, so a cached record takes them from the claim
    at hand (a Claim, or the ClaimOutline of one in a file that was not parsed)."""
    return {"id": claim.global_id, "file": claim.file, "source": claim.problem.source, "title": claim.problem.title,
            "corrects": f"{claim.problem.stem}/{claim.corrects}" if claim.corrects else None,
            **{name: claim.raw.get(name) for name in ("text", "note", "erratum", "consequence")}}


def _reused(stored: dict, claim: Claim) -> dict:
    return {**stored, **_file_fields(claim), "cached": True}


def _cut_texts(value):
    """The value with each string cut to MAX_RESULT_TEXT: the parent receives, stores and writes it."""
    if isinstance(value, str) and len(value) > MAX_RESULT_TEXT:
        return value[:MAX_RESULT_TEXT] + f" ... ({len(value) - MAX_RESULT_TEXT} more characters)"
    if isinstance(value, dict):
        return {k: _cut_texts(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_cut_texts(v) for v in value]
    return value


def _cpu_backstop(timeout):
    """A CPU-time limit the parent's wall-clock timeout never lets a worker reach (one thread spends no more
    CPU than wall time), so that a worker whose parent is killed outright (a Dask worker, a run killed by CI)
    stops there instead of running on."""
    try:
        cpu = int(timeout * ORPHAN_CPU_FACTOR) + 30
        hard = resource.getrlimit(resource.RLIMIT_CPU)[1]
        cpu = cpu if hard == resource.RLIM_INFINITY else min(cpu, hard)
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu))
    except (ValueError, OverflowError, OSError):  # an infinite timeout, a limit this process may not set
        pass


def _worker(connection, claim, settings):
    # What the parent made since its own freeze (the records of the claims done so far) is out of reach of
    # this child's collections too: the claim's first hypothesis search makes and registers a Random for its
    # thread (this thread is new) with a gc.collect(), which otherwise walks that state, a cost that grew
    # with the claims done (a median claim's 0.07 s became 1.1 s beside 2 million objects).
    gc.freeze()
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    _cpu_backstop(settings.timeout)
    start = time.perf_counter()
    try:
        result = record(claim, check_claim(claim, settings), time.perf_counter() - start, settings.backends)
    except BaseException as exc:  # even a failure to build the record must reach the parent
        result = record(claim, Outcome.error(f"{type(exc).__name__}: {exc}"), time.perf_counter() - start)
    connection.send(result)
    connection.close()


# Claims checked once in a process that forks workers (with SymPy alone: a Maxima belongs to a job slot), so
# that what a process does on its first claim its children inherit done: hypothesis makes its global Random on
# its first search, with a gc.collect() over the whole parsed library (which also writes to every object's
# header, so that the child copies the parent's memory), lambdify imports its printers. Over the library the
# median claim's worker time falls from 0.57 to 0.19 s, the worker time from 1035 to 629 s.
WARM_UP = {
    "source": {"document": "claimcheck warm-up", "chapter": 0, "problem": "warm-up", "page": 1},
    "symbols": {"x": "real", "y": "positive", "f": {"function": ["x"]}},
    "claims": [
        {"id": "product-rule", "text": "warm-up", "kind": "identity",
         "lhs": "diff(f(x)*sin(x), x)", "rhs": "diff(f(x), x)*sin(x) + f(x)*cos(x)"},
        {"id": "square-slip", "text": "warm-up", "kind": "identity", "lhs": "(x + y)**2", "rhs": "x**2 + y**2"},
    ],
}
_ready_to_fork: list[int] = []  # the pid of this process once it is ready (a child inherits it: ready too)
_forked = [0]  # the workers this process has forked


def prepare_to_fork() -> None:
    """Once per process: the warm-up claims, then gc.freeze(), so that a child's garbage collections never
    walk (nor copy) the objects it inherits. No verdict changes: each claim's search is seeded afresh."""
    if _ready_to_fork:
        return
    _ready_to_fork.append(os.getpid())
    if threading.current_thread() is threading.main_thread():  # the time limits are signals: main thread only
        try:
            settings = Settings(samples=10, backends=("sympy",))
            for claim in build_problem(WARM_UP, "<warm-up>").claims:
                check_claim(claim.parse(), settings)
        except Exception:  # it only warms: whatever failed here, each real claim meets and reports on its own
            pass
    gc.freeze()


def _before_fork() -> None:
    """A process that forks a second worker will fork more (a run, pytest's items, a Dask worker's tasks):
    it gets ready before that one, so that a run of one claim never pays for the warm-up."""
    if _forked[0] == 1:
        prepare_to_fork()
    _forked[0] += 1


Report = Callable[[int, dict, bool], None]  # (index of the claim, its record, clean: the record may be kept)


class Executor(Protocol):
    """Where the claims the verdict cache does not have are checked.

    check() checks each (index, claim) pair and calls report(index, record, clean) once per pair, in any
    order, in the calling thread, and returns when every pair has been reported. The record is `record()`'s;
    clean says that the claim's worker ended by itself (not timed out, not dead), so that the cache may
    keep it. A claim that cannot be checked (its worker died, its machine is gone) is reported too, as
    an error that is not clean: no claim is lost, none is reported twice. The verdicts must not depend
    on the executor: a claim is decided by check_claim(claim, settings), seeded by its global id and the
    run's seed, in a forked worker with the timeout and MEMORY_LIMIT.
    """

    def check(self, claims: list[tuple[int, Claim]], settings: Settings, jobs: int, report: Report) -> None: ...


class LocalExecutor:
    """Forked workers on this machine, at most `jobs` at a time, each lent the long-lived backend
    processes (a Maxima) of its job slot. slots: kept by the caller across runs (at least `jobs` of them);
    by default each check() starts its own and stops them at the end."""

    def __init__(self, slots: WorkerSlots | None = None):
        self.slots = slots

    def check(self, claims: list[tuple[int, Claim]], settings: Settings, jobs: int, report: Report) -> None:
        owned = self.slots is None
        slots = WorkerSlots(settings.backends, max(1, jobs)) if self.slots is None else self.slots
        pool = _Pool(settings, max(1, jobs), slots, report)
        try:
            pool.run(claims)
        finally:
            pool.stop(owned)


def run_claims(claims: list[Claim], settings: Settings, jobs: int = 1, on_done: Callable[[dict], Any] | None = None,
               slots: WorkerSlots | None = None, cache: ResultCache | None = None,
               executor: Executor | None = None) -> list[dict]:
    """Results in the order of `claims`. on_done(result) is called as each claim finishes.

    slots: backend processes kept by the caller across calls (at least `jobs` of them), for the default
    executor; by default the run starts its own and stops them at the end. cache: results are reused from
    it and kept in it; what it has is never handed to the executor. executor: LocalExecutor by default.
    """
    settings = resolve(settings)
    results = _Results(claims, settings, cache, on_done)
    # A claim the cache was thought to hold (an outline of its file) and no longer does is parsed now.
    to_check = [(i, c.parse()) for i, c in enumerate(claims) if results.items[i] is None]
    if to_check:
        (executor or LocalExecutor(slots)).check(to_check, settings, max(1, jobs), results.add)
    done = [r for r in results.items if r is not None]
    assert len(done) == len(claims), "the executor reports every claim it is given"
    return done


class _Results:
    """The results of a run, in the order of its claims: those the cache has at once, the others as they end."""

    def __init__(self, claims, settings, cache, on_done):
        self.cache, self.on_done = cache, on_done
        self.items: list[dict | None] = [None] * len(claims)
        self.keys: list[str | None] = [None] * len(claims)
        if cache is not None:
            context = run_context(settings)
            for index, claim in enumerate(claims):
                self.keys[index] = claim_key(claim, context)
                stored = cache.get(self.keys[index])
                if stored is not None:
                    self.add(index, _reused(stored, claim), clean=False)

    def add(self, index, result, clean):
        """clean: the worker ended by itself, so the result may be kept."""
        assert self.items[index] is None, "each claim is reported once"
        self.items[index] = result
        if clean and self.cache is not None and worth_keeping(result):
            self.cache.put(self.keys[index], result)
        if self.on_done:
            self.on_done(result)


def _fork_from_a_fresh_stack(process):
    """Start the worker from a new thread, so that it inherits a shallow Python stack whatever the caller.

    CPython 3.11 keeps frames in 16 kB chunks and unmaps a chunk as soon as the stack leaves it: a hot
    loop whose depth straddles a chunk boundary pays an mmap and a munmap per call. Where the boundary
    falls depends on the depth the worker was forked at, so under pytest's deep stack one claim ran five
    times slower (its time in the kernel) than from the CLI. The forking thread becomes the child's main
    thread, so the child's signals (the time limits) work as before.
    """
    starter = threading.Thread(target=process.start)
    starter.start()
    starter.join()


@dataclasses.dataclass
class _Running:
    index: int
    claim: object
    process: multiprocessing.process.BaseProcess
    started: float
    slot: int


class _Pool:
    """At most `jobs` forked workers, each lent the backend processes of its slot."""

    def __init__(self, settings, jobs, slots, report):
        self.settings, self.slots, self.report = settings, slots, report
        self.context = multiprocessing.get_context("fork")
        self.free_slots = list(range(jobs))
        self.running = {}  # connection -> _Running

    def run(self, claims):
        """claims: (index of the result, claim) pairs."""
        pending = deque(claims)
        while pending or self.running:
            while pending and self.free_slots:
                self.start(*pending.popleft())
            deadline = min(r.started + self.settings.timeout for r in self.running.values())
            for connection in wait(list(self.running), timeout=max(0.0, deadline - time.perf_counter())):
                self.collect(connection)
            self.stop_overdue()

    def start(self, index, claim):
        slot = self.free_slots.pop()
        receiver, sender = self.context.Pipe(duplex=False)
        self.slots.lend(slot)
        process = self.context.Process(target=_worker, args=(sender, claim, self.settings), daemon=True)
        _before_fork()
        _fork_from_a_fresh_stack(process)
        sender.close()
        self.running[receiver] = _Running(index, claim, process, time.perf_counter(), slot)

    def collect(self, connection):
        """The result of a worker that has ended, or an error if it died without one."""
        r = self.running.pop(connection)
        try:
            result, clean = connection.recv(), True
        except (EOFError, OSError):
            r.process.join()
            result = record(r.claim, Outcome.error(f"the worker died (exit code {r.process.exitcode})"),
                            time.perf_counter() - r.started)
            clean = False
        connection.close()
        r.process.join()
        self.finish(r, result, clean)

    def stop_overdue(self):
        now = time.perf_counter()
        for connection, r in list(self.running.items()):
            if now - r.started >= self.settings.timeout:
                r.process.kill()
                r.process.join()
                connection.close()
                del self.running[connection]
                outcome = Outcome(Verdict.INCONCLUSIVE, f"timed out after {self.settings.timeout:g} s")
                self.finish(r, record(r.claim, outcome, now - r.started), clean=False)

    def finish(self, r, result, clean):
        self.slots.returned(r.slot, clean)
        self.free_slots.append(r.slot)
        self.report(r.index, result, clean)

    def stop(self, owned):
        """Kill what still runs (an interrupted run); close the slots if the run started them."""
        for r in self.running.values():
            r.process.kill()
            if not owned:  # the caller's slots outlive this run: make them whole again
                self.slots.returned(r.slot, clean=False)
        if owned:
            self.slots.close()
