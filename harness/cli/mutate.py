"""`claimcheck mutate`: mutation analysis of the library (harness/audit/mutation.py)."""

from harness.cli import main  # noqa: F401
