"""Running claims: each in a forked worker process, with a timeout, a few at a time.

A worker that crashes, hangs or runs out of memory costs its own claim only:
the claim is reported as an error or as inconclusive and the run goes on.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import os
import resource
import time
import traceback
from collections import deque
from multiprocessing.connection import wait

from checks import all_kinds
from harness.backends import WorkerSlots
from harness.engine import Engine, Settings
from harness.errors import SpecError
from harness.jet import evaluate_all
from harness.math_render import claim_math
from harness.verdicts import Outcome, Verdict, is_ok

MEMORY_LIMIT = 6 * 1024 ** 3  # bytes of address space per worker
MAX_RESULT_TEXT = 10_000  # characters of each text a worker reports (a printed expression can be huge)


def check_claim(claim, settings: Settings) -> Outcome:
    """The claim's kind decides it; any failure of the check becomes an `error` verdict."""
    check = all_kinds()[claim.kind].check
    try:
        # The parser leaves derivatives unevaluated (so that loading is cheap): carry them out here.
        claim = dataclasses.replace(claim, fields=evaluate_all(claim.fields), where=evaluate_all(claim.where))
        return check(claim, Engine(claim, settings))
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


def record(claim, outcome: Outcome, seconds: float, backends=()) -> dict:
    """One claim's entry in the JSON report."""
    return {
        "id": claim.global_id,
        "file": claim.file,
        "kind": claim.kind,
        "expect": claim.expect,
        "verdict": str(outcome.verdict),
        "ok": is_ok(claim.expect, outcome.verdict),
        "source": claim.problem.source,
        "title": claim.problem.title,
        "text": claim.text,
        "note": claim.note,
        "erratum": claim.erratum,
        "corrects": f"{claim.problem.stem}/{claim.corrects}" if claim.corrects else None,
        "steps": _cut_texts([p.as_dict() for p in outcome.parts]) if outcome.parts else None,
        "failing_step": outcome.failing_part,
        "proved_alone": outcome.proved_alone(backends),
        "counterexample": _cut_texts(outcome.counterexample),
        "detail": _cut_texts(outcome.detail),
        "seconds": round(seconds, 3),
        "math": claim_math(claim),
    }


def _cut_texts(value):
    """The value with each string cut to MAX_RESULT_TEXT: the parent receives, stores and writes it."""
    if isinstance(value, str) and len(value) > MAX_RESULT_TEXT:
        return value[:MAX_RESULT_TEXT] + f" ... ({len(value) - MAX_RESULT_TEXT} more characters)"
    if isinstance(value, dict):
        return {k: _cut_texts(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_cut_texts(v) for v in value]
    return value


def _worker(connection, claim, settings):
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    start = time.perf_counter()
    try:
        result = record(claim, check_claim(claim, settings), time.perf_counter() - start, settings.backends)
    except BaseException as exc:  # even a failure to build the record must reach the parent
        result = record(claim, Outcome.error(f"{type(exc).__name__}: {exc}"), time.perf_counter() - start)
    connection.send(result)
    connection.close()


def run_claims(claims, settings: Settings, jobs: int = 1, on_done=None, slots: WorkerSlots | None = None) -> list[dict]:
    """Results in the order of `claims`. on_done(result) is called as each claim finishes.

    slots: backend processes kept by the caller across calls (at least `jobs` of them); by default
    the run starts its own and stops them at the end.
    """
    context = multiprocessing.get_context("fork")
    pending = deque(enumerate(claims))
    jobs = max(1, jobs)
    free_slots = list(range(jobs))
    running = {}  # connection -> (index, claim, process, started, slot)
    results = [None] * len(claims)
    owned = slots is None
    slots = WorkerSlots(settings.backends, jobs) if owned else slots

    def finish(index, result):
        results[index] = result
        if on_done:
            on_done(result)

    def release(slot, clean):
        slots.returned(slot, clean)
        free_slots.append(slot)

    try:
        while pending or running:
            while pending and free_slots:
                index, claim = pending.popleft()
                slot = free_slots.pop()
                receiver, sender = context.Pipe(duplex=False)
                slots.lend(slot)
                process = context.Process(target=_worker, args=(sender, claim, settings), daemon=True)
                process.start()
                sender.close()
                running[receiver] = (index, claim, process, time.perf_counter(), slot)
            now = time.perf_counter()
            next_deadline = min(started + settings.timeout for _, _, _, started, _ in running.values())
            for connection in wait(list(running), timeout=max(0.0, next_deadline - now)):
                index, claim, process, started, slot = running.pop(connection)
                try:
                    result = connection.recv()
                    clean = True
                except (EOFError, OSError):
                    process.join()
                    result = record(claim, Outcome.error(f"the worker died (exit code {process.exitcode})"),
                                    time.perf_counter() - started)
                    clean = False
                connection.close()
                process.join()
                release(slot, clean)
                finish(index, result)
            now = time.perf_counter()
            for connection, (index, claim, process, started, slot) in list(running.items()):
                if now - started >= settings.timeout:
                    process.kill()
                    process.join()
                    connection.close()
                    del running[connection]
                    release(slot, clean=False)
                    outcome = Outcome(Verdict.INCONCLUSIVE, f"timed out after {settings.timeout:g} s")
                    finish(index, record(claim, outcome, now - started))
    finally:
        for _, _, process, _, slot in running.values():
            process.kill()
            if not owned:  # the caller's slots outlive this run: make them whole again
                slots.returned(slot, clean=False)
        if owned:
            slots.close()
    return results
