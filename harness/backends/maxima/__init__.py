"""The Maxima backend: a second computer algebra system that cross-checks SymPy.

Three parts:

- translator: SymPy expressions in jet form (plain symbols, generic functions and their
  derivatives, integrals, sums, limits) printed as Maxima syntax, one _print_<Node> method per
  node type, and the declarations of what SymPy knows of each symbol.
- process: one long-lived Maxima process per worker process, started lazily and fed many requests
  over pipes; the prelude it runs at start is prelude.mac.
- ladder: prove_zero(), a ladder of Maxima strategies, each under its own time limit.

Semantics. Maxima is run with domain:complex and logexpand:false so that powers and logarithms
keep SymPy's principal branches, and the prelude guards two rewrites of Maxima's simplifier that
ignore them (abs(u)^(2/3) -> u^(2/3), log(1/u) -> -log(u)); radcan and logcontract, which silently
pick branches (radcan(sqrt(x*y) - sqrt(x)*sqrt(y)) = 0), are only tried when every factor of every
radicand and log argument is known to be positive. A symbol or generic function that SymPy does not
know to be real is declared complex in Maxima (Maxima's default is real). Questions Maxima would ask ("Is x positive?") are turned into errors,
so a request never waits for an answer.
"""

from harness.backends.maxima.errors import (
                                            MaximaCrashed,
                                            MaximaError,
                                            MaximaTimeout,
                                            MaximaTranslationError,
                                            MaximaUnavailable,
)
from harness.backends.maxima.ladder import QUICK_STRATEGIES, STRATEGIES, prove, prove_zero
from harness.backends.maxima.process import (
                                            WALL_PER_CPU,
                                            MaximaSession,
                                            available,
                                            result_statement,
                                            session,
                                            use_session,
                                            version,
)
from harness.backends.maxima.translator import MaximaPrinter, NameTable, assumption_code, to_maxima

__all__ = ["MaximaCrashed", "MaximaError", "MaximaTimeout", "MaximaTranslationError", "MaximaUnavailable",
           "QUICK_STRATEGIES", "STRATEGIES", "prove", "prove_zero", "WALL_PER_CPU", "MaximaSession", "available",
           "result_statement", "session", "use_session", "version", "NameTable", "MaximaPrinter",
           "assumption_code", "to_maxima"]
