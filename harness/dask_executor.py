"""The Dask executor: `claimcheck run --executor dask [--scheduler ADDRESS]` checks the claims on a Dask
distributed cluster, a `LocalCluster` of `jobs` workers on this machine when no scheduler is named.

What a claim is sent as: its file's path and YAML text, its id, the key that covers what its verdict
depends on (harness.cache.claim_key, without the run's context), and the run's Settings. The worker
rebuilds the claim with harness.language.spec (a safe YAML loader and the whitelist parser: nothing of a
spec is evaluated as Python, and no SymPy object crosses the network), refuses it if its key differs (the
file changed during the run), and checks it with harness.runner.LocalExecutor: in a child forked from the
worker, with the run's timeout and MEMORY_LIMIT, so that a claim that crashes or hangs costs that claim
only, and with the same seed (its global id and the run's) as a local run. Records come back as plain
dicts; the verdict cache, the progress and the reports stay on the client, as with the local executor.

Each worker holds one long-lived Maxima for the run (the `Plugin`, a WorkerPlugin registered by each run
under a name of its own: started when it is set up, lent to the claim's child as a job slot's is, checked
or restarted after each claim, stopped when the run ends, the worker closes or the plugin is removed) and
checks one claim at a time. Setting up refuses a worker whose claimcheck code or versions (Python, SymPy,
..., Maxima) differ from the client's: its verdicts could differ, and the cache would keep them under the
client's key.

A worker that dies costs the claim it held: the client keeps at most one claim per worker in flight.
Whether the scheduler tries that claim again on another worker is its
`distributed.scheduler.allowed-failures`: the LocalCluster started here sets it to 0, so the claim is
reported as an error ("the Dask worker ... died") and not cached, as the local runner reports the claim of
a dead worker; a scheduler of your own tries it again that many times (3 by default) first. claimcheck
itself never sends a claim twice, and each claim gets one record. A worker that closes mid-claim (an
interrupted run) kills the claim's child; the child of a worker killed outright stops at the runner's
CPU backstop (ORPHAN_CPU_FACTOR).
"""

from __future__ import annotations

import functools
import logging
import multiprocessing
import os
import tempfile
import threading
import uuid
import warnings
from collections import deque
from pathlib import Path
from typing import Any

import click
import dask
from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker
from distributed.comm import get_address_host_port, normalize_address
from distributed.scheduler import KilledWorker

from harness.backends import WorkerSlots, versions
from harness.cache import claim_key, code_fingerprint
from harness.language.errors import printable
from harness.language.spec import Claim, build_problem, read_yaml
from harness.language.verdicts import Outcome
from harness.runner import LocalExecutor, Report, prepare_to_fork, record
from harness.settings import Settings

PLUGIN_PREFIX = "claimcheck-"  # a plugin per executor: two runs sharing a cluster keep apart
CONNECT_TIMEOUT = 10.0  # seconds to reach a scheduler, and for its first worker to join
PROBLEMS_KEPT = 32      # problem files a worker keeps parsed (the claims of a file are sent one by one)


class DaskUnavailable(click.UsageError):
    """The cluster cannot be used: a scheduler that cannot be reached, no worker, or workers unfit to
    check claims. A click.UsageError, so that `claimcheck run` reports it as a usage error (exit 2)."""

    def __init__(self, message: str):
        super().__init__(printable(message, keep=""))  # it quotes addresses and messages from the cluster


class ClaimNotChecked(Exception):
    """Raised on a worker for a claim it cannot check; the client reports the claim as an error."""


class DaskExecutor:
    """A harness.runner.Executor on a Dask cluster. scheduler: its address (tcp://host:8786); None:
    a LocalCluster of `jobs` single-threaded workers, started at the first check() (a run whose claims
    are all cached starts none). Use as a context manager, or call open() and close()."""

    def __init__(self, scheduler: str | None = None, connect_timeout: float = CONNECT_TIMEOUT):
        self.scheduler, self.connect_timeout = scheduler, connect_timeout
        self.client: Client | None = None
        self.cluster: LocalCluster | None = None
        self.plugin_name = f"{PLUGIN_PREFIX}{uuid.uuid4().hex}"
        self._registered = False

    def __enter__(self) -> DaskExecutor:
        return self.open()

    def __exit__(self, *exc_info) -> None:
        self.close()

    def open(self) -> DaskExecutor:
        """Connect to the scheduler now, so that a bad address fails before the run; a LocalCluster waits
        for the first check()."""
        if self.client is None and self.scheduler is not None:
            self.client = self._connect(self.scheduler)
        return self

    def _connect(self, address: str) -> Client:
        try:  # checked first: a Client made from a malformed address hangs at exit
            _host, port = get_address_host_port(normalize_address(address))
            if not 0 < port < 65536:
                raise ValueError(f"port {port} out of range")
        except (ValueError, TypeError) as exc:
            raise DaskUnavailable(f"{address!r} is not a Dask scheduler's address (tcp://host:8786): {exc}") from None
        try:
            client = Client(address, timeout=self.connect_timeout, set_as_default=False)
        except (OSError, ValueError, TypeError, TimeoutError) as exc:
            raise DaskUnavailable(f"cannot reach the Dask scheduler at {address!r}: {exc}") from None
        try:
            client.wait_for_workers(1, timeout=self.connect_timeout)
        except (OSError, TimeoutError) as exc:
            client.close()
            raise DaskUnavailable(f"no Dask worker joined the scheduler at {address!r} "
                                  f"within {self.connect_timeout:g} s ({exc})") from None
        return client

    def start(self, jobs: int = 1) -> Client:
        """The client: connected to the scheduler, or to a LocalCluster of `jobs` workers started now."""
        if self.client is None and self.scheduler is None:
            try:
                self.cluster = _local_cluster(jobs)
            except Exception as exc:  # a nanny that fails to start its worker, no free port, ...
                raise DaskUnavailable(f"cannot start a Dask LocalCluster: {type(exc).__name__}: {exc}") from None
            self.client = Client(self.cluster, set_as_default=False)
        self.open()
        assert self.client is not None
        return self.client

    def close(self) -> None:
        """Stop the workers' Maxima (a scheduler of your own keeps its workers), then disconnect."""
        client, cluster, self.client, self.cluster = self.client, self.cluster, None, None
        if client is not None:
            if self._registered and cluster is None:
                try:
                    client.unregister_worker_plugin(self.plugin_name)
                except Exception:  # a worker gone, a scheduler gone: nothing left to stop
                    pass
            client.close()
        if cluster is not None:
            cluster.close()
        self._registered = False

    def check(self, claims: list[tuple[int, Claim]], settings: Settings, jobs: int, report: Report) -> None:
        client = self.start(jobs)
        self._register(client, settings)
        texts = _texts()
        tasks = deque(_task(index, claim, settings, texts, self.plugin_name) for index, claim in claims)
        held: dict[str, tuple[int, Claim, Any]] = {}  # key -> (index, claim, future) of the claims in flight
        running = as_completed(loop=client.loop)
        try:
            self._send(client, tasks, held, running, report)
            for future in running:
                index, claim, _ = held.pop(future.key)
                report(index, *_outcome(future, claim))
                future.release()
                self._send(client, tasks, held, running, report)
        finally:
            if held:  # interrupted: the claims in flight are let go (each ends within its timeout)
                client.cancel([future for _, _, future in held.values()])

    def _send(self, client, tasks, held, running, report) -> None:
        """Submit claims until each worker has one in flight; a claim whose file cannot be read is reported."""
        while tasks and len(held) < max(1, len(client.nthreads())):
            index, claim, payload = tasks.popleft()
            if isinstance(payload, str):
                report(index, record(claim, Outcome.error(payload), 0.0), False)
                continue
            future = client.submit(_check_on_worker, payload, key=f"claimcheck-{uuid.uuid4().hex}", pure=False)
            held[future.key] = (index, claim, future)
            running.add(future)

    def _register(self, client: Client, settings: Settings) -> None:
        """The plugin of the run's backends on every worker, and on each that joins later (a worker that
        replaces a dead one): registered again at each check(), which replaces the previous one."""
        plugin = Plugin(settings.backends or (), {"code": code_fingerprint(), "versions": versions(settings.backends)})
        self._registered = True
        try:
            client.register_plugin(plugin, name=self.plugin_name)
        except Exception as exc:  # raised by a worker's setup
            raise DaskUnavailable(f"a Dask worker cannot check claims: {exc}") from None

    def workers(self) -> dict[str, dict]:
        """Each worker's process id, Maxima process id and number of claims checked (tests, diagnosis)."""
        assert self.client is not None, "started"
        return self.client.run(_state, name=self.plugin_name)


def _local_cluster(jobs: int) -> LocalCluster:
    """`jobs` worker processes, one thread each, restarted by their nanny when they die; a claim whose
    worker died is not tried again (allowed_failures=0), and a worker is sent one claim at a time. Its
    warnings are not shown (a dead worker's claim says so in the report), nor is a dashboard started."""
    with dask.config.set({"distributed.scheduler.worker-saturation": 1.0}):
        return LocalCluster(n_workers=max(1, jobs), threads_per_worker=1, processes=True, dashboard_address=None,
                            memory_limit=0, scheduler_kwargs={"allowed_failures": 0}, silence_logs=logging.ERROR)


def _texts():
    """A reader of problem files that reads each once: path -> text, or the message of why it cannot."""
    @functools.cache
    def text(path: str) -> str | tuple[str]:
        try:
            return Path(path).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            return (f"cannot read the file to send it to a Dask worker: {exc}",)
    return text


def _task(index: int, claim: Claim, settings: Settings, texts, plugin: str) -> tuple[int, Claim, dict | str]:
    text = texts(claim.file)
    if isinstance(text, tuple):
        return index, claim, text[0]
    return index, claim, {"path": claim.file, "text": text, "id": claim.id, "key": claim_key(claim, {}),
                          "settings": settings, "plugin": plugin}


def _outcome(future, claim: Claim) -> tuple[dict, bool]:
    """(record, clean) of a finished task: the worker's, or an error that is never cached."""
    try:
        result, clean = future.result()
        return result, bool(clean)
    except KilledWorker as exc:
        worker = getattr(exc.last_worker, "address", "?")
        detail = f"the Dask worker {worker} died (after {exc.allowed_failures + 1} attempt(s) at the claim)"
    except ClaimNotChecked as exc:
        detail = str(exc)
    except Exception as exc:  # cancelled by the scheduler, lost with it, ...
        detail = f"the Dask cluster did not check the claim: {type(exc).__name__}: {exc}"
    return record(claim, Outcome.error(detail), 0.0), False


# On the workers ----------------------------------------------------------------------------------------


class Plugin(WorkerPlugin):
    """What a worker keeps across the claims of a run: one Maxima (a WorkerSlots of one slot, lent to one
    child at a time), set up when the plugin is registered and stopped when the worker closes or the
    plugin is removed."""

    def __init__(self, backends: tuple[str, ...], expected: dict):
        self.backends, self.expected = tuple(backends), expected
        self.unfit: str | None = "the plugin is not set up"
        self.slots: WorkerSlots | None = None
        self.checked = 0
        self.running = False

    def setup(self, worker) -> None:
        code, found = code_fingerprint(), versions(self.backends)
        if {"code": code, "versions": found} != self.expected:
            differ = sorted(k for k in found if found[k] != self.expected["versions"].get(k))
            self.unfit = (f"the Dask worker {worker.address} runs other code or versions than the client "
                          f"({', '.join(differ) or 'claimcheck code'} differ: install the same claimcheck, "
                          f"packages and Maxima on every machine, and restart the workers after a change)")
            raise ClaimNotChecked(self.unfit)
        _prepare(worker)
        self.slots = WorkerSlots(self.backends, 1)
        self.unfit = None

    def teardown(self, worker) -> None:
        if self.running:  # the worker closes mid-claim (an interrupted run): its child goes first
            for child in multiprocessing.active_children():
                child.kill()
        if self.slots is not None:
            self.slots.close()
            self.slots = None
        self.unfit = "the plugin is closed"

    def maxima_pid(self) -> int | None:
        """The worker's Maxima process (for tests and diagnosis)."""
        return self.slots.sessions[0].pid if self.slots is not None and self.slots.sessions else None

    def check(self, task: dict) -> tuple[dict, bool]:
        claim = _rebuilt(task["path"], task["text"], task["id"])
        if claim_key(claim, {}) != task["key"]:
            raise ClaimNotChecked(f"the claim is not the one the client loaded ({claim.file} changed during the run)")
        results: list[tuple[dict, bool]] = []

        def report(index: int, result: dict, clean: bool) -> None:
            results.append((result, clean))
        with _ONE_AT_A_TIME:  # the slot's Maxima is lent through a global of this process (maxima.use_session)
            self.running = True  # so, the only child of this process is this claim's
            try:
                LocalExecutor(self.slots).check([(0, claim)], task["settings"], 1, report)
            finally:
                self.running = False
            self.checked += 1
        (result,) = results
        return result


_ONE_AT_A_TIME = threading.Lock()  # a worker with several threads still checks one claim at a time


_PREPARED: list = []  # the worker processes (here: this one) made ready to fork


def _prepare(worker) -> None:
    """Once per worker process, so that it can fork the claims' children as the local runner does."""
    if _PREPARED:
        return
    _PREPARED.append(os.getpid())
    # A nanny starts its worker as a daemonic process, which multiprocessing forbids to have children;
    # the children are daemonic themselves, and die with the worker.
    multiprocessing.current_process().daemon = False
    warnings.filterwarnings("ignore", message=r".*use of fork\(\) may lead to deadlocks", category=DeprecationWarning)
    from hypothesis.configuration import set_hypothesis_home_dir
    # hypothesis's files: in the worker's scratch folder (removed with the worker), never its current folder
    set_hypothesis_home_dir(tempfile.mkdtemp(prefix="claimcheck-hypothesis-", dir=worker.local_directory))
    prepare_to_fork()  # in the worker's main thread (its event loop): each task then forks a warm child


def _check_on_worker(task: dict) -> tuple[dict, bool]:
    """The task sent per claim: (its record, clean)."""
    plugin: Any = get_worker().plugins.get(task["plugin"])
    if not isinstance(plugin, Plugin):
        raise ClaimNotChecked("the Dask worker has no claimcheck plugin (it was removed: the run has ended)")
    if plugin.unfit:
        raise ClaimNotChecked(plugin.unfit)
    try:
        return plugin.check(task)
    except ClaimNotChecked:
        raise
    except Exception as exc:  # a spec error (the file cannot be read the same way there), a bug: that claim only
        raise ClaimNotChecked(f"the Dask worker could not check the claim: {type(exc).__name__}: {exc}") from None


def _state(dask_worker, name: str) -> dict:
    plugin = dask_worker.plugins.get(name)
    return {"pid": os.getpid(), "maxima": plugin.maxima_pid() if isinstance(plugin, Plugin) else None,
            "checked": plugin.checked if isinstance(plugin, Plugin) else 0}


@functools.lru_cache(maxsize=PROBLEMS_KEPT)
def _problem(path: str, text: str):
    return build_problem(read_yaml(text, path), path)


def _rebuilt(path: str, text: str, claim_id: str) -> Claim:
    for claim in _problem(path, text).claims:
        if claim.id == claim_id:
            return claim
    raise ClaimNotChecked(f"no claim {claim_id!r} in {path}")
