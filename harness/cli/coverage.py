"""`claimcheck coverage`: how much of a source text the claims cover (harness/audit/coverage.py)."""

from harness.cli import main  # noqa: F401
