"""The symbolic backends by name, and how a run chooses them.

A backend proves one difference zero within a budget (`prove`); this module
proves groups of differences with any of them and knows which are installed.
Each backend keeps its budget in its own clock, CPU time in both, so that load
does not change verdicts: SymPy's is the worker's CPU time; Maxima's is the CPU
time of its process (at least half the wall time of each request, so that one
which waits without computing is cut too).
"""

from __future__ import annotations

import dataclasses
import platform
import time
from dataclasses import dataclass
from typing import Callable

from harness import __version__
from harness.backends import maxima, sympy_ladder
from harness.backends.result import SymbolicResult
from harness.settings import BACKEND_CHOICES, BACKEND_NAMES, BACKEND_TITLES, Settings


@dataclass(frozen=True)
class Backend:
    name: str
    title: str                  # as the report names it
    prove: Callable             # (difference, where, *, budget, per_strategy, quick) -> SymbolicResult
    clock: Callable[[], float]  # the clock its budget is kept in
    strategies: tuple           # names, cheapest first: a group is reported with its costliest
    available: Callable[[], bool]
    version: Callable[[], str | None]
    wall_per_second: float = 1.0  # wall seconds one second of its clock may take, at most (when it is not starved)

    def rank(self, strategy: str | None) -> int:
        order = ("trivial", "as written", "doit", "nouns") + self.strategies
        return order.index(strategy) if strategy in order else len(order)


BACKENDS = {
    "sympy": Backend("sympy", BACKEND_TITLES["sympy"], sympy_ladder.prove, time.process_time,
                     tuple(n for n, _ in sympy_ladder.STRATEGIES), lambda: True, lambda: sympy_ladder.sp.__version__),
    "maxima": Backend("maxima", BACKEND_TITLES["maxima"], maxima.prove, lambda: maxima.session().charged, tuple(n for n, _ in maxima.STRATEGIES),
                      maxima.available, maxima.version, maxima.WALL_PER_CPU),
}
CHOICES = BACKEND_CHOICES
assert tuple(BACKENDS) == BACKEND_NAMES, "harness.settings names the backends this table implements"


class BackendUnavailable(Exception):
    pass


def choose(choice: str | None = None) -> tuple[str, ...]:
    """The backends of `--backend CHOICE`. The default, and `both`, are every installed backend; asking
    for a backend by name that is not installed is an error."""
    if choice in (None, "both"):
        return tuple(name for name, b in BACKENDS.items() if b.available())
    if choice not in BACKENDS:
        raise BackendUnavailable(f"unknown backend {choice!r}: choose one of {', '.join(CHOICES)}")
    if not BACKENDS[choice].available():
        raise BackendUnavailable(f"the {BACKENDS[choice].title} backend is not installed"
                                 + (" (apt-get install -y maxima)" if choice == "maxima" else ""))
    return (choice,)


def resolve(settings: Settings) -> Settings:
    """The settings with their backends named: the default (None) is every installed backend."""
    return settings if settings.backends is not None else dataclasses.replace(settings, backends=choose())


def notice(chosen: tuple[str, ...]) -> str | None:
    """The one line a run prints, and its report shows, when a backend is missing from the default."""
    missing = [b.title for name, b in BACKENDS.items() if name not in chosen and not b.available()]
    if missing and len(chosen) == 1:
        return (f"{', '.join(missing)} is not installed: the claims were checked with "
                f"{BACKENDS[chosen[0]].title} alone")
    return None


def versions(chosen: tuple[str, ...] | None = ()) -> dict:
    """The versions a run's verdicts depend on: the reports show them, the verdict cache keys by them."""
    import hypothesis
    import lark
    import mpmath
    found = {"claimcheck": __version__, "sympy": sympy_ladder.sp.__version__, "mpmath": mpmath.__version__,
             "hypothesis": hypothesis.__version__, "lark": lark.__version__, "python": platform.python_version()}
    for name in chosen or ():
        if name != "sympy":
            found[name] = BACKENDS[name].version()
    return found


def prove_group(backend: Backend, differences: list, where: list, *, budget: float, per_strategy: float,
                quick: bool = False) -> SymbolicResult:
    """Are all the differences zero? One result for the group, within `budget` seconds of the backend's clock."""
    start = backend.clock()
    used = []
    for difference in differences:
        left = max(0.0, budget - (backend.clock() - start))
        result = backend.prove(difference, where, budget=left, per_strategy=per_strategy, quick=quick)
        if result.result != "zero":
            result.seconds = backend.clock() - start
            return result
        used.append(result.strategy)
    strategy = max(used, key=backend.rank) if used else "trivial"
    return SymbolicResult("zero", strategy, backend.clock() - start, backend=backend.name)


class WorkerSlots:
    """Long-lived backend processes for the runner: one Maxima per job slot, started once and lent to
    the slot's workers one at a time, instead of a process per claim. After each worker the process is
    checked, and replaced if the worker was killed or left it out of step."""

    def __init__(self, chosen: tuple[str, ...] | None, jobs: int):
        self.sessions = [maxima.MaximaSession(lend=True) for _ in range(jobs)] if "maxima" in (chosen or ()) else []
        self._previous: tuple[maxima.MaximaSession | None] | None = None  # the session before the first lend
        for s in self.sessions:
            try:
                s.start()
            except maxima.MaximaError:
                pass  # the workers will try again on their own

    def lend(self, slot: int) -> None:
        """Call just before forking the worker of `slot`."""
        if self.sessions:
            previous = maxima.use_session(self.sessions[slot])
            if self._previous is None:
                self._previous = (previous,)

    def returned(self, slot: int, clean: bool) -> None:
        """Call when the worker of `slot` has ended; clean: it ended by itself."""
        if self.sessions:
            if clean:
                self.sessions[slot].settle()
            else:
                self.sessions[slot].restart_quietly()

    def close(self) -> None:
        for s in self.sessions:
            s.close()
        if self._previous is not None:
            maxima.use_session(self._previous[0])
