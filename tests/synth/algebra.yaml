source: {document: synthetic, chapter: 2, problem: "S.2", page: 2}
title: A fixture of bench/synth.py, algebra without dimensions
symbols:
  a: positive
  b: positive
  u: real
  w: real
  f: {function: [u]}
claims:
  - id: square
    kind: identity
    text: "(a + b)^2 = a^2 + 2ab + b^2"
    lhs: "(a + b)**2"
    rhs: "a**2 + 2*a*b + b**2"
  - id: difference
    kind: identity
    text: "(u - w)(u + w) = u^2 - w^2"
    lhs: "(u - w)*(u + w)"
    rhs: "u**2 - w**2"
  - id: tex-names
    kind: identity
    text: "a written in TeX: a (b + 1) = a b + a"
    lhs: {tex: 'a (b + 1)'}
    rhs: "a*b + a"
  - id: chain-rule
    kind: identity
    text: "d/du (f(u) + u^2 w) = f'(u) + 2 u w"
    lhs: "diff(f(u) + u**2*w, u)"
    rhs: "diff(f(u), u) + 2*u*w"
  - id: vector
    kind: identity
    text: "[a + b, u] = [b + a, u]"
    lhs: "[a + b, u - w + w]"
    rhs: "[b + a, u]"
  - id: log-sum
    kind: identity
    text: "log(a) + log(b) = log(a b) for positive a, b"
    lhs: "log(a) + log(b)"
    rhs: "log(a*b)"
