# Issue 10 item 9: limit(f, x, x0) is two-sided; a limit that does not exist is not equal to anything.
# `test` is what the harness must conclude (popped before loading).
source: {document: tests, chapter: 0, problem: hostile-limits, page: 1}
symbols:
  x: real
  a: positive
claims:
  - id: abs-over-x
    kind: identity
    text: "|x|/x tends to 1 at 0 (false: from below it tends to -1)"
    lhs: "limit(Abs(x)/x, x, 0)"
    rhs: 1
    test: {verdict: not-proved}
  - id: two-limits-that-do-not-exist
    kind: identity
    text: "two limits that do not exist are equal (false: neither is a number)"
    lhs: "limit(Abs(x)/x, x, 0)"
    rhs: "limit(sign(x), x, 0)"
    test: {verdict: not-proved}
  - id: oscillating
    kind: identity
    text: "sin(1/x) and sin(1/x**3) have equal limits at 0 (false: neither has one)"
    lhs: "limit(sin(1/x), x, 0)"
    rhs: "limit(sin(1/x**3), x, 0)"
    test: {verdict: not-proved}
  - id: pole
    kind: identity
    text: "1/x at 0 minus 1/x**3 at 0 is 0 (false: neither limit is a number)"
    lhs: "limit(1/x, x, 0) - limit(1/x**3, x, 0)"
    rhs: 0
    test: {verdict: not-proved}
  - id: infinity-minus-infinity
    kind: identity
    text: "x at infinity minus x**2 at infinity is 0 (false: oo - oo is no number)"
    lhs: "limit(x, x, oo) - limit(x**2, x, oo)"
    rhs: 0
    test: {verdict: not-proved}
  - id: from-below-wrong
    kind: identity
    text: "|x|/x tends to 1 from below (false: to -1)"
    lhs: 'limit(Abs(x)/x, x, 0, "-")'
    rhs: 1
    test: {verdict: refuted}
  - id: from-above-wrong
    kind: identity
    text: "a*|x|/x tends to -a from above (false: to a)"
    lhs: 'limit(a*Abs(x)/x, x, 0, "+")'
    rhs: "-a"
    test: {verdict: refuted}
