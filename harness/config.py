"""A project's defaults: the `[tool.claimcheck]` table of its pyproject.toml, read by the CLI and the pytest plugin.

The table is found as pytest finds its configuration: the first pyproject.toml with such a table in the current
folder or above it. Its paths are relative to that file. Every key is optional; an option given on the command
line wins over the table, and the table over the built-in defaults (harness.settings).

    [tool.claimcheck]
    paths = ["problems"]     # what `run` and `lint` check when no path is given
    jobs = "auto"            # claims checked at once: a number, or "auto" for one per CPU
    timeout = 60             # seconds per claim
    samples = 100            # valid sample points per claim
    seed = 0
    backend = "both"         # sympy, maxima or both
    executor = "local"       # or "dask" (harness.dask_executor)
    scheduler = "tcp://scheduler.example:8786"   # with executor = "dask": a Dask scheduler, else a LocalCluster
    json = "reports/results.json"    # reports `run` writes without being asked
    junit = "reports/junit.xml"
    html = "reports/html"
    cache_dir = ".claimcheck_cache"
    source = "../shared/seed/goldstein-solutions.txt"   # the source text: the HTML report's source view
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import jsonschema

from harness.settings import BACKEND_CHOICES, EXECUTOR_CHOICES

FILE_NAME = "pyproject.toml"
PATH_KEYS = ("json", "junit", "html", "cache_dir", "source")  # one path each, relative to the pyproject.toml
_PATH = {"type": "string", "minLength": 1}
SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "paths": {"type": "array", "items": _PATH, "minItems": 1},
        "jobs": {"anyOf": [{"type": "integer", "minimum": 1, "maximum": 64}, {"const": "auto"}]},
        "timeout": {"type": "number", "minimum": 0.5},
        "samples": {"type": "integer", "minimum": 1, "maximum": 100_000},
        "seed": {"type": "integer"},
        "backend": {"enum": list(BACKEND_CHOICES)},
        "executor": {"enum": list(EXECUTOR_CHOICES)},
        "scheduler": {"type": "string", "minLength": 1},
        **{key: _PATH for key in PATH_KEYS},
    },
}


class ConfigError(Exception):
    """A [tool.claimcheck] table that cannot be used; the message names the file and the key."""


@dataclass(frozen=True)
class Config:
    """The table's values, validated, with its paths made absolute. An empty Config: no table."""

    values: dict = field(default_factory=dict)
    source: Path | None = None

    def get(self, key, default=None):
        return self.values.get(key, default)


def jobs(value) -> int:
    """A number of jobs: "auto" is one per CPU this process may use."""
    if value == "auto":
        return max(1, len(os.sched_getaffinity(0)))
    return int(value)


def find(start: Path | None = None) -> Path | None:
    """The first pyproject.toml with a [tool.claimcheck] table, from start (the current folder) upwards."""
    folder = (start or Path.cwd()).resolve()
    for candidate in (folder, *folder.parents):
        path = candidate / FILE_NAME
        if path.is_file() and "claimcheck" in _read(path).get("tool", {}):
            return path
    return None


def load(start: Path | None = None) -> Config:
    """The project's [tool.claimcheck] table, or an empty Config when there is none."""
    path = find(start)
    if path is None:
        return Config()
    table = _read(path)["tool"]["claimcheck"]
    errors = sorted(jsonschema.Draft7Validator(SCHEMA).iter_errors(table), key=lambda e: list(e.path))
    if errors:
        where = ".".join(str(p) for p in errors[0].path)
        problem = f"{where}: {errors[0].message[:200]}" if where else _unknown_key(table) or errors[0].message[:200]
        raise ConfigError(f"{path}: [tool.claimcheck] {problem}")
    values = dict(table)
    base = path.parent
    if "paths" in values:
        values["paths"] = [str(base / p) for p in values["paths"]]
    for key in PATH_KEYS:
        if key in values:
            values[key] = str(base / values[key])
    return Config(values, path)


def _read(path: Path) -> dict:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ConfigError(f"{path}: cannot read it: {exc}") from None


def _unknown_key(table) -> str | None:
    unknown = sorted(set(table) - set(SCHEMA["properties"]))
    return f"{unknown[0]!r} is not a setting (known: {', '.join(SCHEMA['properties'])})" if unknown else None
