# Issue 10 item 10: a derivation of one step compared that step with itself and was proved.
# error: field 'steps'
# error: at least two steps
source: {document: tests, chapter: 0, problem: hostile-one-step, page: 1}
symbols:
  x: real
claims:
  - id: one-step
    kind: derivation
    text: "x = x + 1 (false; one step claims nothing)"
    steps: ["x + 1"]
