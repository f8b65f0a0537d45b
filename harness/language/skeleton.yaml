# Declare every name the claims use: a flag (real, positive, nonnegative, nonzero, integer, complex), or a
# mapping with a sampling range, or a generic function of some arguments.
symbols:
  x: real
  m: positive
  # k: {positive: true, range: [0.5, 2]}
  # f: {function: [x]}
# coordinates: [q]            # for equations of motion, Hamiltonians, Poisson brackets (q_dot, q_ddot follow)
# canonical: {q: [q], p: [p]}
claims:
  # Replace this example with the problem's first claim: its text as printed, then the formula.
  - id: example
    kind: identity
    text: "TODO: quote the claim as the text prints it"
    lhs: "m*(x**2 - 1)"
    rhs: "m*(x - 1)*(x + 1)"

  # A chain of equalities, each step equal to the next:
  # - id: chain
  #   kind: derivation
  #   text: "..."
  #   steps:
  #     - "(x + 1)**2 - 1"
  #     - "x**2 + 2*x"
  #     - "x*(x + 2)"

  # Equations of motion from a Lagrangian (needs coordinates):
  # - id: motion
  #   kind: equations-of-motion
  #   text: "..."
  #   lagrangian: "m*q_dot**2/2 - k*q**2/2"
  #   equations: ["m*q_ddot = -k*q"]

  # A number the text gives, with the tolerance its printed digits justify:
  # - id: number
  #   kind: value
  #   text: "..."
  #   expr: "sqrt(2)"
  #   value: 1.414
  #   tolerance: 0.001           # relative

  # A claim the text gets wrong: the printed version with expect: false and the erratum, next to the
  # corrected claim (which says `corrects:` which one it corrects).
  #   expect: false
  #   erratum: "the text drops the factor 1/2"

# Statements of the text that are not checked, each with the reason:
# unchecked:
#   - text: "..."
#     reason: "..."
