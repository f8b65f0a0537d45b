"""A pytest plugin: `pytest problems/` checks every claim as a test item named <file>::<claim id>.

It is registered through the `pytest11` entry point, so it is active wherever
claimcheck is installed. An item passes when its claim is ok (it meets its
expectation: holds, or is refuted for an erratum). A failure shows the verdict,
the detail and the counterexample, not a traceback of the harness. Each claim
runs through the harness runner in its own forked worker, so a hanging claim is
cut at --claim-timeout like in `claimcheck run`. -k, -x, --lf and pytest-xdist
(-n) work as for any test.

What is collected, only where asked: the YAML files under the folders of the ini
option `claimcheck_paths` (relative to the configuration file: this project sets
`problems`; nothing by default, so that the plugin leaves alone the YAML of any
other project in an environment where claimcheck is installed), and a YAML file
named on the command line whose top level has `source:` and `claims:`. Other
YAML, such as the harness's own test data under tests/, is left alone.

Being active in every pytest session, the plugin imports nothing heavy at start-up:
the backends (SymPy, Maxima), the loader and the runner are imported when a claim
is collected or run.
"""

from __future__ import annotations

import os
from collections import Counter
from pathlib import Path

import pytest

from harness.settings import (
    BACKEND_CHOICES,
    CACHE_DIRECTORY,
    CACHE_DIRECTORY_ENV,
    DEFAULT_BACKEND,
    DEFAULTS,
    Settings,
)

SUFFIXES = (".yaml", ".yml")


def pytest_addoption(parser):
    group = parser.getgroup("claimcheck", "claimcheck claims (YAML specs collected as tests)")
    group.addoption("--claim-samples", type=int, metavar="N",
                    help=f"valid sample points per claim (default {DEFAULTS.samples})")
    group.addoption("--claim-seed", type=int, metavar="N",
                    help=f"seed of the sampler (default {DEFAULTS.seed}; the same seed gives the same verdicts)")
    group.addoption("--claim-timeout", type=float, metavar="S",
                    help=f"seconds per claim (default {DEFAULTS.timeout:g}); a claim that runs over is inconclusive")
    group.addoption("--claim-backend", choices=BACKEND_CHOICES,
                    help=f"the computer algebra (default {DEFAULT_BACKEND}: every installed backend)")
    group.addoption("--claim-cache-dir", metavar="DIR", default=os.environ.get(CACHE_DIRECTORY_ENV),
                    help=f"the verdict cache's folder (default: ${CACHE_DIRECTORY_ENV}, else {CACHE_DIRECTORY} in the rootdir)")
    group.addoption("--claim-no-cache", action="store_true",
                    help="check every claim again; neither read nor write the verdict cache")
    for key in SETTINGS:
        parser.addini(f"claimcheck_{key}", default="",
                      help=f"the default of --claim-{key.replace('_', '-')}; else [tool.claimcheck] {key}")
    parser.addini("claimcheck_paths", type="paths", default=[],
                  help="folders whose YAML specs are collected as claims, relative to the configuration file "
                       "(default none: only spec files named on the command line)")


# The settings of a claim's run: each is an option (--claim-samples), an ini option (claimcheck_samples) and a
# key of [tool.claimcheck] (harness.config), in that order of precedence, then the built-in default.
SETTINGS = {"samples": (int, DEFAULTS.samples), "seed": (int, DEFAULTS.seed), "timeout": (float, DEFAULTS.timeout),
            "backend": (str, DEFAULT_BACKEND), "cache_dir": (str, None)}
_TABLE = pytest.StashKey[dict]()


def setting(config, key):
    convert, default = SETTINGS[key]
    value = config.getoption(f"claim_{key}")
    source = f"--claim-{key.replace('_', '-')}"
    if value is None and config.getini(f"claimcheck_{key}") != "":
        value, source = config.getini(f"claimcheck_{key}"), f"the ini option claimcheck_{key}"
    if value is None:
        value, source = _table(config).get(key), f"[tool.claimcheck] {key}"
    if value is None:
        return default
    try:
        value = convert(value)
    except ValueError:
        raise pytest.UsageError(f"{source}: {value!r} is not a valid {convert.__name__}") from None
    if key == "backend" and value not in BACKEND_CHOICES:
        raise pytest.UsageError(f"{source}: {value!r} is not one of {', '.join(BACKEND_CHOICES)}")
    return value


def _table(config):
    """The project's [tool.claimcheck] table, found from the rootdir up (read once, when a claim needs it)."""
    if _TABLE not in config.stash:
        from harness import config as project_config
        try:
            config.stash[_TABLE] = project_config.load(Path(config.rootpath)).values
        except project_config.ConfigError as exc:
            raise pytest.UsageError(str(exc)) from None
    return config.stash[_TABLE]


_SLOTS, _BACKENDS, _FOLDERS = pytest.StashKey[object](), pytest.StashKey[tuple](), pytest.StashKey[list]()
_CACHE = pytest.StashKey[object]()


def pytest_configure(config):
    config.pluginmanager.register(VerdictTally(), "claimcheck-tally")


def _backends(config):
    """--claim-backend as backend names, chosen once a claim is collected (harness.backends imports SymPy)."""
    if _BACKENDS not in config.stash:
        from harness import backends
        try:  # a named backend that is not installed is a usage error
            config.stash[_BACKENDS] = backends.choose(setting(config, "backend"))
        except backends.BackendUnavailable as exc:
            raise pytest.UsageError(str(exc)) from None
    return config.stash[_BACKENDS]


def pytest_collection_modifyitems(config, items):
    if any(isinstance(item, ClaimItem) for item in items):
        _backends(config)  # a missing backend stops the session before any claim runs


def _slots(config, settings):
    """One Maxima for the whole session (per xdist worker), as `claimcheck run` keeps one per job slot."""
    if _SLOTS not in config.stash:
        from harness.backends import WorkerSlots
        config.stash[_SLOTS] = WorkerSlots(settings.backends, 1)
    return config.stash[_SLOTS]


def _cache(config):
    """The session's verdict cache (one connection per xdist worker: SQLite lets them share it), or None."""
    if config.getoption("claim_no_cache"):
        return None
    if _CACHE not in config.stash:
        from harness.cache import ResultCache
        folder = setting(config, "cache_dir") or config.rootpath / CACHE_DIRECTORY
        config.stash[_CACHE] = ResultCache(Path(folder))
    return config.stash[_CACHE]


def pytest_unconfigure(config):
    for key in (_SLOTS, _CACHE):
        held = config.stash.get(key, None)
        if held is not None:
            held.close()


def _explicit_paths(config):
    paths = set()
    for arg in config.args:
        path = Path(str(arg).split("::", 1)[0])
        if not path.is_absolute():
            path = Path(config.invocation_params.dir) / path
        paths.add(path.resolve())
    return paths


def _claim_folders(config):
    if _FOLDERS not in config.stash:
        config.stash[_FOLDERS] = [Path(folder).resolve() for folder in config.getini("claimcheck_paths")]
    return config.stash[_FOLDERS]


def _top_level(path):
    from harness.language.errors import SpecError
    from harness.language.spec import read_yaml

    try:  # the loader's own bounded reading: an alias bomb costs nothing here either
        document = read_yaml(path.read_text(encoding="utf-8"), path)
    except (SpecError, OSError, UnicodeDecodeError):  # the loader reports it properly
        return None
    return document if isinstance(document, dict) else {}


def is_claim_spec(file_path, config) -> bool:
    """Whether pytest should collect this file as claims (see the module docstring)."""
    file_path = Path(file_path)
    if file_path.suffix not in SUFFIXES:
        return False
    if any(file_path.resolve().is_relative_to(folder) for folder in _claim_folders(config)):
        document = _top_level(file_path)
        return document is None or "claims" in document or "source" in document
    if file_path.resolve() in _explicit_paths(config):
        document = _top_level(file_path)
        return document is not None and "source" in document and "claims" in document
    return False


def pytest_collect_file(file_path, parent):
    if is_claim_spec(file_path, parent.config):
        return ClaimFile.from_parent(parent, path=file_path)
    return None


class ClaimMismatch(Exception):
    """A claim whose verdict does not meet its expectation."""

    def __init__(self, result):
        super().__init__(result["id"])
        self.result = result


class ClaimFile(pytest.File):
    def collect(self):
        from harness.language.errors import SpecError
        from harness.language.spec import load_problem

        try:
            problem = load_problem(self.path)
        except SpecError as exc:
            raise self.CollectError(f"spec error: {exc}") from None
        for claim in problem.claims:
            yield ClaimItem.from_parent(self, name=claim.id, claim=claim)


class ClaimItem(pytest.Item):
    def __init__(self, *, claim, **kwargs):
        super().__init__(**kwargs)
        self.claim = claim
        self.result = None
        self.extra_keyword_matches.add(claim.kind)

    def runtest(self):
        from harness.runner import run_claims

        settings = Settings(samples=setting(self.config, "samples"), seed=setting(self.config, "seed"),
                            timeout=setting(self.config, "timeout"), backends=_backends(self.config))
        (result,) = run_claims([self.claim], settings, jobs=1, slots=_slots(self.config, settings),
                               cache=_cache(self.config))
        self.result = result
        self.user_properties.extend([("claim", result["id"]), ("kind", result["kind"]),
                                     ("verdict", result["verdict"]), ("ok", str(result["ok"]).lower()),
                                     ("samples", settings.samples), ("seed", settings.seed),
                                     ("timeout", settings.timeout), ("cached", str(result["cached"]).lower())])
        if not result["ok"]:
            raise ClaimMismatch(result)

    def repr_failure(self, excinfo, style=None):
        if isinstance(excinfo.value, ClaimMismatch):
            return failure_report(excinfo.value.result)
        return super().repr_failure(excinfo, style=style)

    def reportinfo(self):
        return self.path, None, f"{self.claim.global_id} [{self.claim.kind}]"


def failure_report(result):
    """The text pytest shows for a claim that does not meet its expectation."""
    from harness.language.verdicts import expectation
    from harness.report.json_report import failure_text

    expected = expectation(result["expect"]) + ("" if result["expect"] else " (an erratum)")
    lines = [f"expected: the claim {expected}; verdict: {result['verdict']}", failure_text(result)]
    steps = result.get("steps") or []
    if len(steps) > 1:
        lines.append("parts:")
        for index, part in enumerate(steps):
            mark = ">" if index == result.get("failing_step") else " "
            lines.append(f" {mark} {index + 1}. {part['label']}: {part['verdict']}: {part['detail']}")
    if result.get("corrects"):
        lines.append(f"corrects: {result['corrects']}")
    return "\n".join(lines)


class VerdictTally:
    """Counts the verdicts of the claims run, also from pytest-xdist workers, for the terminal summary."""

    def __init__(self):
        self.verdicts = Counter()

    @pytest.hookimpl
    def pytest_runtest_logreport(self, report):
        if report.when != "call":
            return
        verdict = dict(report.user_properties).get("verdict")
        if verdict:
            self.verdicts[verdict] += 1

    @pytest.hookimpl
    def pytest_terminal_summary(self, terminalreporter):
        if not self.verdicts:
            return
        from harness.language.verdicts import Verdict

        total = sum(self.verdicts.values())
        parts = ", ".join(f"{self.verdicts[str(v)]} {v}" for v in Verdict if self.verdicts[str(v)])
        terminalreporter.write_sep("-", f"claimcheck: {total} claims: {parts}")
