"""How much of a text is checked, and how strongly: mutation analysis (mutation.py) and text coverage (coverage.py).
Above the runner: mutants are checked through the real pipeline; the reports only read what these produce."""
