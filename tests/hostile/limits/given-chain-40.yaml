# error: claim 'c'
# error: field 'given.a
# error: too large
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - id: c
    kind: identity
    text: a chain of given definitions
    given:
      a0: x + 1
      a1: a0 * x + a0
      a2: a1 * x + a1
      a3: a2 * x + a2
      a4: a3 * x + a3
      a5: a4 * x + a4
      a6: a5 * x + a5
      a7: a6 * x + a6
      a8: a7 * x + a7
      a9: a8 * x + a8
      a10: a9 * x + a9
      a11: a10 * x + a10
      a12: a11 * x + a11
      a13: a12 * x + a12
      a14: a13 * x + a13
      a15: a14 * x + a14
      a16: a15 * x + a15
      a17: a16 * x + a16
      a18: a17 * x + a17
      a19: a18 * x + a18
      a20: a19 * x + a19
      a21: a20 * x + a20
      a22: a21 * x + a21
      a23: a22 * x + a22
      a24: a23 * x + a23
      a25: a24 * x + a24
      a26: a25 * x + a25
      a27: a26 * x + a26
      a28: a27 * x + a27
      a29: a28 * x + a28
      a30: a29 * x + a29
      a31: a30 * x + a30
      a32: a31 * x + a31
      a33: a32 * x + a32
      a34: a33 * x + a33
      a35: a34 * x + a34
      a36: a35 * x + a35
      a37: a36 * x + a36
      a38: a37 * x + a37
      a39: a38 * x + a38
      a40: a39 * x + a39
    lhs: a40
    rhs: x
