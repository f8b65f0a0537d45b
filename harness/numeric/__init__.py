"""The numeric side: evaluating expressions at points with mpmath (evaluation), quadrature, and the
hypothesis search for counterexamples (sampling)."""
