"""The verdict cache: a claim's result, kept under a key that covers everything its verdict depends on.

A rerun checks only the claims whose key it has not seen. The key is a SHA-256 of, in canonical JSON:
the claim's own fields as written; its file's declarations (`Problem.declared`); the source of the harness and of the kinds (any change starts cold); the versions of
Python, SymPy, mpmath, hypothesis and of each chosen backend; and the run's settings (seed, samples,
timeout, backends). What a key cannot vouch for is never stored: a claim that timed out or whose worker
died (they depend on the machine's load), and errors.

The store is SQLite from the standard library, in write-ahead mode with a busy timeout, so that
concurrent runs may share one cache. The results stored are the JSON records of the report; a hit
takes the file-level fields (id, file, source, title) from the current claim.
"""

from __future__ import annotations

import functools
import hashlib
import json
import sqlite3
from importlib import resources
from pathlib import Path

from harness import backends
from harness.language.schema import PROSE_FIELDS
from harness.language.spec import Claim
from harness.language.verdicts import Verdict
from harness.settings import CACHE_DIRECTORY, Settings

DATABASE_NAME = "results.sqlite"
ROOT_MARKERS = ("pyproject.toml", "setup.cfg", ".git")
CODE_PACKAGES = ("harness", "checks")
BUSY_SECONDS = 30.0  # how long a run waits for another run's write to end


def project_root(start: Path | None = None) -> Path:
    """The nearest folder at or above `start` (the current folder) with a pyproject.toml, setup.cfg or .git."""
    start = (start or Path.cwd()).resolve()
    for folder in (start, *start.parents):
        if any((folder / marker).exists() for marker in ROOT_MARKERS):
            return folder
    return start


def default_directory() -> Path:
    return project_root() / CACHE_DIRECTORY


@functools.cache
def code_fingerprint() -> str:
    """A hash of every file of the harness and kind packages (code, prelude, schema, templates)."""
    digest = hashlib.sha256()
    for package in CODE_PACKAGES:
        root = resources.files(package)
        files = sorted((p for p in Path(str(root)).rglob("*") if p.is_file() and "__pycache__" not in p.parts),
                       key=lambda p: p.relative_to(str(root)).as_posix())
        for path in files:
            digest.update(f"{package}/{path.relative_to(str(root)).as_posix()}\0".encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()


def run_context(settings: Settings) -> dict:
    """What every key of a run shares: the code, the versions and the settings."""
    settings = backends.resolve(settings)
    return {"code": code_fingerprint(), "versions": backends.versions(settings.backends),
            "settings": {"seed": settings.seed, "samples": settings.samples, "timeout": settings.timeout,
                         "backends": list(settings.backends or ()), "shrink": settings.shrink}}


def claim_key(claim: Claim, context: dict) -> str:
    # The global id too: the sampler's seed is derived from it, so that the same claim in two files is sampled
    # at different points (and a cached record must equal what a cold run would write for this claim).
    said = {k: v for k, v in claim.raw.items() if k not in PROSE_FIELDS}
    content = {"id": claim.global_id, "claim": said, "declarations": claim.problem.declared, "run": context}
    text = json.dumps(_plain(content), sort_keys=True, ensure_ascii=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def _plain(value):
    """The value as JSON can write it: YAML also gives keys that are not strings, dates and the like,
    which are keyed by their type and text (so that 1 and "1" stay apart)."""
    if isinstance(value, dict):
        return {k if isinstance(k, str) else f"{type(k).__name__}:{k}": _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if value is None or isinstance(value, (str, int, float, bool)):
        return value
    return f"{type(value).__name__}:{value}"


def worth_keeping(result: dict) -> bool:
    """Of the results of workers that ended by themselves (not timed out, not dead): those the key fully
    determines. An error may come from the machine (out of memory), and costs little to check again."""
    return result["verdict"] != str(Verdict.ERROR)


class ResultCache:
    """A store of report records by key, safe to share between concurrent runs."""

    def __init__(self, directory: Path):
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        ignore = self.directory / ".gitignore"
        if not ignore.exists():  # as pytest marks its cache: never committed by accident
            ignore.write_text("# created by claimcheck\n*\n")
        self.connection = sqlite3.connect(self.directory / DATABASE_NAME, timeout=BUSY_SECONDS)
        self.connection.execute("PRAGMA journal_mode=WAL")
        self.connection.execute("CREATE TABLE IF NOT EXISTS results (key TEXT PRIMARY KEY, record TEXT NOT NULL)")
        self.connection.commit()

    def get(self, key: str) -> dict | None:
        row = self.connection.execute("SELECT record FROM results WHERE key = ?", (key,)).fetchone()
        return json.loads(row[0]) if row else None

    def __contains__(self, key: str) -> bool:
        return self.connection.execute("SELECT 1 FROM results WHERE key = ?", (key,)).fetchone() is not None

    def holds_every_claim(self, outline, context: dict) -> bool:
        """Whether every claim of a problem file (an Outline, unparsed) has its result here (context: run_context).
        A file of no claim has none here, and is parsed: its declarations are checked all the same."""
        return bool(outline.claims) and all(claim_key(claim, context) in self for claim in outline.claims)

    def put(self, key: str, record: dict) -> None:
        with self.connection:  # one transaction: a run stopped half-way keeps what it finished
            self.connection.execute("INSERT OR REPLACE INTO results (key, record) VALUES (?, ?)",
                                    (key, json.dumps(record)))  # ASCII: a lone surrogate is escaped

    def __len__(self) -> int:
        return self.connection.execute("SELECT COUNT(*) FROM results").fetchone()[0]

    def clear(self) -> int:
        """Forget every result; how many there were."""
        count = len(self)
        with self.connection:
            self.connection.execute("DELETE FROM results")
        self.connection.execute("VACUUM")
        return count

    def close(self) -> None:
        self.connection.close()
