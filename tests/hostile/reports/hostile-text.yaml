# Issue 10, items 15 and 16: a claim's text with a lone surrogate, control characters and terminal escape
# sequences (YAML escapes: \ud800 a lone surrogate, \e ESC, \0 NUL, \x9b the C1 CSI, \x07 BEL).
# The claim is false, so its text reaches every report and the terminal's table of mismatches.
source: {document: "tests \e]0;pwned\x07", chapter: 0, problem: "hostile \ud800", page: 1}
title: "title \e[2J\ud800"
symbols: {a: real, b: real}
claims:
  - id: surrogate-and-escapes
    kind: identity
    text: "(a+b)^2 = a^2 + b^2 \ud800 \e[31mRED\e[0m \0 nul \x01 \x0b \x0c \x1f \x7f \x9b31m \uFFFE \x07"
    note: "note \e[5m\udfff"
    lhs: "(a + b)**2"
    rhs: "a**2 + b**2"
  - id: fine
    kind: identity
    text: "a fine claim"
    lhs: "a + b"
    rhs: "b + a"
