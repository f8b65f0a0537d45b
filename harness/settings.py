"""The settings of a run, and their defaults: the one place the CLI, the pytest plugin and the
engine take them from."""

from __future__ import annotations

from dataclasses import dataclass

BACKEND_TITLES = {"sympy": "SymPy", "maxima": "Maxima"}  # harness.backends implements each, in this order
BACKEND_NAMES = tuple(BACKEND_TITLES)
BACKEND_CHOICES = (*BACKEND_NAMES, "both")             # `both`: every installed backend


def backend_title(name: str) -> str:
    """A backend as reports name it."""
    return BACKEND_TITLES.get(name, name)


@dataclass(frozen=True)
class Settings:
    samples: int = 100      # valid sample points per claim
    seed: int = 0           # the same seed gives the same verdicts and counterexamples
    timeout: float = 60.0   # seconds per claim; a claim that runs over is inconclusive
    backends: tuple[str, ...] | None = None  # None: every installed backend (harness.backends.resolve)
    shrink: bool = True     # shrink a counterexample to simple values; mutation analysis needs the verdict only

    @property
    def symbolic_budget(self) -> float:
        """Seconds of symbolic work per claim and backend, whatever other backends run, so that a
        backend proves the same claims alone as beside another. The rest of the timeout is sampling's."""
        return self.timeout * 0.35

    @property
    def sanity_samples(self) -> int:
        """Valid sample points for a part a backend has reduced to zero: they are a check on the backends
        (a CAS that wrongly cancels a false claim meets a counterexample: a conflict), not the evidence, and
        a false identity is false at almost every point. Every other part's search stops at as many before
        the backends' full ladders (refutation first) and goes on to all its samples only if none proves it."""
        return max(1, self.samples // 5)

    @property
    def per_strategy(self) -> float:
        return max(1.0, self.timeout * 0.2)


DEFAULTS = Settings()
CACHE_DIRECTORY = ".claimcheck_cache"      # the verdict cache, at the project root (as pytest keeps .pytest_cache)
CACHE_DIRECTORY_ENV = "CLAIMCHECK_CACHE_DIR"  # names another folder, for the CLI and the pytest plugin
DEFAULT_JOBS = 1
DEFAULT_BACKEND = "both"
EXECUTOR_CHOICES = ("local", "dask")  # where `run` checks the claims (the first, the default): here, or on Dask
