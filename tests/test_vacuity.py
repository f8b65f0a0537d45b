"""Claims that check nothing (issue 13, item 2): each pattern flagged, real checks left alone, and lint's
warnings and --strict; the equations of motion's report of a factor that admits spurious solutions."""

import pytest
from click.testing import CliRunner

from harness.cli import main
from harness.language.kinds import all_kinds
from harness.language.spec import load_problem
from harness.language.vacuity import claim_finding, library_findings

HEADER = """\
source: {document: tests, chapter: 0, problem: vacuity, page: 1}
symbols: {m: positive, g: positive, l: positive, h: positive, k: positive, a: real, b: real, c: real,
          x: real, y: real, f: real, vx: real, r: positive, w: positive, U0: real, p: real, theta: real}
claims:
"""
# id -> (claim body, a fragment the finding's detail must contain)
VACUOUS = {
    "retyped-potential": ("""\
    kind: identity
    text: "V = -m g y, checked by retyping -m g l cos theta"
    lhs: "-m*g*l*cos(theta)"
    rhs: "-m*g*(l*cos(theta))"
""", "lhs and rhs are the same expression as written"),
    "given-is-other-side": ("""\
    kind: identity
    text: "V = m g h, with V defined as m g h"
    given: {V: "m*g*h"}
    lhs: V
    rhs: "g*h*m"
""", "lhs is given V, defined as rhs itself"),
    "given-is-the-result": ("""\
    kind: identity
    text: "vy/vx = y/(x - f), with vy = vx y/(x - f)"
    given: {vy: "vx*y/(x - f)"}
    lhs: "vy/vx"
    rhs: "y/(x - f)"
""", "lhs and rhs are the same expression after substituting given vy"),
    "result-into-its-equation": ("""\
    kind: identity
    text: "m g = k v at terminal velocity, v = m g/k"
    given: {v: "m*g/k"}
    lhs: "m*g - k*v"
    rhs: 0
""", "after substituting given v"),
    "energy-minus-its-part": ("""\
    kind: identity
    text: "E = p^2/2m + U0 + k a^2/2; eps = E - U0 = p^2/2m + k a^2/2"
    given: {E: "p**2/(2*m) + U0 + k*a**2/2"}
    lhs: "E - U0"
    rhs: "p**2/(2*m) + k*a**2/2"
""", "after substituting given E"),
    "steps-all-repeat": ("""\
    kind: derivation
    text: "a b = b a = (b)(a)"
    steps: ["a*b", "b*a", "(b)*(a)"]
""", "every step repeats the one before: step 2 repeats step 1 as written; step 3 repeats step 2 as written"),
    "steps-by-definition": ("""\
    kind: derivation
    text: "beta = y0/h = a cosh(rho)/h, with y0 = a cosh(rho)"
    given: {y0: "a*cosh(c)", beta: "y0/h"}
    steps: ["beta", "y0/h", "a*cosh(c)/h"]
""", "step 1 is given beta, defined as step 2 itself; step 3 repeats step 2 after substituting given y0"),
    "value-of-its-given": ("""\
    kind: value
    text: "x = 3"
    given: {x: 3}
    expr: x
    value: 3
""", "expr is given x, defined as value itself"),
    "latex-retyped": ("""\
    kind: identity
    text: "T = m v^2/2"
    lhs: {tex: '\\frac{1}{2} m w^2'}
    rhs: "m*w**2/2"
""", "as written"),
    "vector-retyped": ("""\
    kind: identity
    text: "(a, b) = (a, b)"
    lhs: [a, "b*c"]
    rhs: "[a, c*b]"
""", "as written"),
    "scalar-times-matrix": ("""\
    kind: identity
    text: "a M = M a"
    given: {M: "Matrix([[a, b], [0, c]])"}
    lhs: "a*M"
    rhs: "M*a"
""", "as written"),
}
# Claims that check what a text asserts (or would catch its slip), though some are one SymPy tree.
REAL = {
    "evaluated-at-a-point": """\
    kind: identity
    text: "V(theta = pi/2) = l"
    given: {theta: "pi/2"}
    lhs: "l*sin(theta)"
    rhs: l
""",
    "a-function-value": """\
    kind: identity
    text: "m g l cos 0 = m g l"
    lhs: "m*g*l*cos(0)"
    rhs: "m*g*l"
""",
    "a-substitution-worked-out": """\
    kind: identity
    text: "m r (l/(m r^2))^2 = l^2/(m r^3)"
    lhs: "m*r*(l/(m*r**2))**2"
    rhs: "l**2/(m*r**3)"
""",
    "like-terms": """\
    kind: identity
    text: "x + x = 2 x"
    lhs: "x + x"
    rhs: "2*x"
""",
    "the-texts-own-cancellation": """\
    kind: identity
    text: "(2 pi/w)/(2 pi/w) a = a"
    lhs: "(2*pi/w)/(2*pi/w)*a"
    rhs: a
""",
    "one-real-step": """\
    kind: derivation
    text: "(x + 1)^2 = x^2 + 2x + 1 = 1 + 2x + x^2"
    steps: ["(x + 1)**2", "x**2 + 2*x + 1", "1 + 2*x + x**2"]
""",
    "a-zero-added": """\
    kind: identity
    text: "m g (h - r) at r = 0 is m g h"
    given: {r: 0}
    lhs: "m*g*(h - r)"
    rhs: "m*g*h"
""",
    "a-true-identity": """\
    kind: identity
    text: "sin^2 + cos^2 = 1"
    lhs: "sin(x)**2 + cos(x)**2"
    rhs: 1
""",
    "matrices-do-not-commute": """\
    kind: identity
    text: "A B = B A (false: matrices do not commute)"
    given: {A: "Matrix([[a, b], [0, c]])", B: "Matrix([[c, 0], [b, a]])"}
    lhs: "A*B"
    rhs: "B*A"
    expect: false
    consequence: step
    erratum: matrices do not commute
""",
    "numbers-differ": """\
    kind: value
    text: "1.118e4 m/s is 11.2 km/s"
    expr: "1.118e4/1000"
    value: 11.2
    abs_tolerance: 0.05
""",
    "a-value": """\
    kind: value
    text: "2 g h at g = 9.8, h = 2"
    given: {g: 9.8, h: 2}
    expr: "2*g*h"
    value: 39.2
""",
}


def _spec(tmp_path, claims, name="vacuity.yaml"):
    body = "".join(f"  - id: {cid}\n" + text for cid, text in claims.items())
    path = tmp_path / name
    path.write_text(HEADER + body, encoding="utf-8")
    return path


@pytest.fixture
def vacuous_file(tmp_path):
    return _spec(tmp_path, {cid: body for cid, (body, _) in VACUOUS.items()}, "vacuous.yaml")


@pytest.fixture
def real_file(tmp_path):
    return _spec(tmp_path, REAL, "real.yaml")


def test_each_pattern_that_checks_nothing_is_found_and_said(vacuous_file):
    problem = load_problem(vacuous_file)
    for claim in problem.claims:
        detail = claim_finding(claim)
        assert detail is not None, f"{claim.id} is not found vacuous"
        assert VACUOUS[claim.id][1] in detail, f"{claim.id}: {detail!r}"


def test_a_claim_that_checks_something_is_not_flagged(real_file):
    problem = load_problem(real_file)
    for claim in problem.claims:
        assert claim_finding(claim) is None, f"{claim.id} is flagged: {claim_finding(claim)}"
    assert library_findings([problem]) == []


def test_a_false_claim_is_not_vacuous(tmp_path):
    """A given that defines a name, and a claim that does not follow from it."""
    problem = load_problem(_spec(tmp_path, {"false-claim": """\
    kind: identity
    text: "a b = a + b (false)"
    given: {v: "a*b"}
    lhs: v
    rhs: "a + b"
    expect: false
    consequence: step
    erratum: a product is not a sum
"""}))
    assert claim_finding(problem.claims[0]) is None


def test_kinds_declare_the_fields_they_assert_equal():
    kinds = all_kinds()
    for name in ("identity", "derivation", "value", "tensor-identity", "approximation"):
        assert kinds[name].equalities is not None, name
    assert kinds["equations-of-motion"].equalities is None  # its factor needs calculus: the check reports it


def test_a_tensor_identity_retyped_is_found(tmp_path):
    path = tmp_path / "tensor.yaml"
    path.write_text("""\
source: {document: tests, chapter: 0, problem: tensor, page: 1}
claims:
  - id: eps-retyped
    kind: tensor-identity
    text: "eps_ijk delta_jk = delta_kj eps_ijk"
    indices: [i, j, k]
    lhs: "eps(i, j, k)*delta(j, k)"
    rhs: "delta(j, k)*eps(i, j, k)"
""", encoding="utf-8")
    assert "as written" in claim_finding(load_problem(path).claims[0])


def test_lint_warns_and_exits_0_and_strict_exits_1(vacuous_file):
    result = CliRunner().invoke(main, ["lint", str(vacuous_file)])
    assert result.exit_code == 0, result.output
    output = " ".join(result.output.split())
    assert output.count("vacuous claim ") == len(VACUOUS)
    assert f"{vacuous_file}: given-is-the-result: lhs and rhs are the same expression after substituting given vy" \
        in output
    assert "all valid" in output and f"{len(VACUOUS)} claim(s) check nothing" in output

    strict = CliRunner().invoke(main, ["lint", "--strict", str(vacuous_file)])
    assert strict.exit_code == 1, strict.output
    assert "vacuous claim " in strict.output and "check nothing (--strict)" in " ".join(strict.output.split())


def test_strict_lint_passes_a_file_that_checks_something(real_file):
    result = CliRunner().invoke(main, ["lint", "--strict", str(real_file)])
    assert result.exit_code == 0, result.output
    assert "vacuous" not in result.output and "check nothing" not in result.output


def test_equations_of_motion_factor_with_a_coordinate_is_accepted_and_said(tmp_path):
    """x (m x'' + k x) = 0 holds at x = 0 for any x'': accepted (the library's r and sin theta factors),
    with the spurious solution named in the part's detail; a constant factor is reported plainly."""
    from harness.runner import run_claims
    from harness.settings import Settings
    path = tmp_path / "eom.yaml"
    path.write_text("""\
source: {document: tests, chapter: 0, problem: eom, page: 1}
symbols: {m: positive, k: positive, g: positive, l: positive}
coordinates: [x, theta]
claims:
  - id: times-x
    kind: equations-of-motion
    text: x (m x'' + k x) = 0, and the pendulum's equation times m l^2
    lagrangian: "m*x_dot**2/2 - k*x**2/2 + m*l**2*theta_dot**2/2 + m*g*l*cos(theta)"
    equations: ["x*(m*x_ddot + k*x) = 0", "m*l**2*theta_ddot + m*g*l*sin(theta) = 0"]
""", encoding="utf-8")
    result, = run_claims(load_problem(path).claims, Settings(samples=20, timeout=60.0, backends=("sympy",)))
    assert result["verdict"] == "proved", result["detail"]
    x_part, theta_part = result["steps"]
    assert "factor x, which depends on x" in x_part["detail"]
    assert "spurious solution" in x_part["detail"]
    assert "factor 1" in theta_part["detail"] and "spurious" not in theta_part["detail"]
