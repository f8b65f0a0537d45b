# error: claim 'n'
# error: field 'lhs'
# error: too large
source: {document: tests, chapter: 0, problem: x, page: 1}
coordinates: [x, y]
claims:
  - {id: n, kind: identity, text: nested total derivatives, lhs: "Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(Dt(x))))))))))))))))))))))))))))))", rhs: "0"}
