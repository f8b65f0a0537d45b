# error: the sum over k from 5 to 1 runs backwards
# error: claim 'backwards'
# error: field 'expr'
source: {document: tests, chapter: 0, problem: invalid, page: 1}
claims:
  - id: backwards
    kind: value
    text: "a sum from 5 down to 1"
    expr: "Sum(k, (k, 5, 1))"
    value: 15
