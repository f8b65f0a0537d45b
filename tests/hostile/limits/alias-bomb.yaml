# error: alias-bomb.yaml
# error: aliases
# A billion laughs: 9 levels of 9 aliases, 9**9 strings, once expanded..
source: {document: tests, chapter: 0, problem: x, page: 1}
symbols: {x: real}
claims:
  - {id: bomb, kind: identity, text: laughs, lhs: x, rhs: x, note: [
    &a [lo,lo,lo,lo,lo,lo,lo,lo,lo],
    &b [*a,*a,*a,*a,*a,*a,*a,*a,*a],
    &c [*b,*b,*b,*b,*b,*b,*b,*b,*b],
    &d [*c,*c,*c,*c,*c,*c,*c,*c,*c],
    &e [*d,*d,*d,*d,*d,*d,*d,*d,*d],
    &f [*e,*e,*e,*e,*e,*e,*e,*e,*e],
    &g [*f,*f,*f,*f,*f,*f,*f,*f,*f],
    &h [*g,*g,*g,*g,*g,*g,*g,*g,*g],
    &i [*h,*h,*h,*h,*h,*h,*h,*h,*h]]}
