"""What a backend answers about one difference."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class SymbolicResult:
    result: str              # zero | nonzero | unknown
    strategy: str | None
    seconds: float           # CPU seconds: the budgets are CPU time, so that load does not change verdicts
    backend: str = "sympy"
    residue: str | None = None

    def as_dict(self):
        return {"backend": self.backend, "result": self.result, "strategy": self.strategy,
                "seconds": round(self.seconds, 4), **({"residue": self.residue} if self.residue else {})}
