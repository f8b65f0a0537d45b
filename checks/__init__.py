"""The claim kinds: one module per kind, each registering itself with harness.language.kinds.kind.

The contract a kind keeps (what it declares, what its check receives and returns) is written in
harness/language/kinds.py.
"""
