# Claims that make tests/fake_maxima.py crash, hang or print garbage, each followed by a plain one.
# SymPy proves every one; Maxima must prove the plain ones, whatever happened in the claim before.
source: {document: tests, chapter: 0, problem: maxima-failures, page: 1}
symbols: {x: real, crash_maxima: real, hang_maxima: real, garbage_maxima: real}
claims:
  - id: crash
    kind: identity
    text: (c + 1)^2 = c^2 + 2c + 1, where Maxima crashes on c
    lhs: "(crash_maxima + 1)**2"
    rhs: "crash_maxima**2 + 2*crash_maxima + 1"
  - id: after-crash
    kind: identity
    text: sin^2 + cos^2 = 1
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: 1
  - id: hang
    kind: identity
    text: (h + 1)^2 = h^2 + 2h + 1, where Maxima hangs on h
    lhs: "(hang_maxima + 1)**2"
    rhs: "hang_maxima**2 + 2*hang_maxima + 1"
  - id: after-hang
    kind: identity
    text: cosh^2 - sinh^2 = 1
    lhs: "cosh(x)**2 - sinh(x)**2"
    rhs: 1
  - id: garbage
    kind: identity
    text: (g + 1)^2 = g^2 + 2g + 1, where Maxima prints garbage on g
    lhs: "(garbage_maxima + 1)**2"
    rhs: "garbage_maxima**2 + 2*garbage_maxima + 1"
  - id: after-garbage
    kind: identity
    text: 2 sin cos = sin 2x
    lhs: "2*sin(x)*cos(x)"
    rhs: "sin(2*x)"
