"""LaTeX input (issue 14 item 1): each notation against its SymPy-syntax twin, through the same parser;
errors with their column; hostile formulas refused with nothing run."""

import ast
import os

import jsonschema
import pytest
import sympy as sp

from harness.language import latex, schema
from harness.language.errors import SpecError
from harness.language.jet import evaluate_derivatives
from harness.language.parser import MAX_LENGTH, ExpressionParser
from harness.language.symbols import SymbolTable


@pytest.fixture
def parser():
    table = SymbolTable.build({"x": "real", "y": "real", "a": "real", "b": "real", "m": "positive", "g": "positive",
                               "h": "real", "m1": "positive", "p_x": "real", "omega": "positive", "L": "real",
                               "N": {"integer": True, "positive": True}, "hbar": "positive",
                               "f": {"function": ["x"]}, "V": {"function": ["x", "y"]}},
                              ["q", "theta", "theta1"], file="test.yaml")
    return ExpressionParser(table)


def tex(parser, formula):
    return parser.expression({"tex": formula})


TWINS = [
    (r"\frac{1}{2} m \dot{q}^2", "m*q_dot**2/2"),
    (r"\dot q + \ddot q + \dddot q", "q_dot + q_ddot + q_dddot"),
    (r"\ddot{\theta}_1", "theta1_ddot"),
    (r"\ddot{\theta_1}", "theta1_ddot"),
    (r"\dot\theta", "theta_dot"),
    (r"m_1 g h", "m1*g*h"),
    (r"mgh", "m*g*h"),
    (r"p_x", "p_x"),
    (r"\theta_1 + \omega", "theta1 + omega"),
    (r"\hbar \omega", "hbar*omega"),
    (r"\sin^2\theta", "sin(theta)**2"),
    (r"\sin^2 x + \cos^2 x", "sin(x)**2 + cos(x)**2"),
    (r"\sin 2\theta", "sin(2*theta)"),
    (r"\sin x \cos y", "sin(x)*cos(y)"),
    (r"\sin(x) y", "sin(x)*y"),
    (r"\arctan x + \ln y + \exp(x)", "atan(x) + log(y) + exp(x)"),
    (r"\frac{a}{b}", "a/b"),
    (r"\dfrac{a + 1}{b}", "(a + 1)/b"),
    (r"\sqrt{x^2 + y^2}", "sqrt(x**2 + y**2)"),
    (r"\sqrt[3]{x}", "x**(1/3)"),
    (r"\frac{\partial L}{\partial \dot q}", "diff(L, q_dot)"),
    (r"\frac{\partial}{\partial q}\left(m q^2 \dot q\right)", "diff(m*q**2*q_dot, q)"),
    (r"\frac{\partial^2 V}{\partial x \partial y}", "diff(V, x, y)"),
    (r"\frac{\partial^2 f}{\partial x^2}", "diff(f, x, 2)"),
    (r"\frac{d f}{d x}", "diff(f, x)"),
    (r"\frac{d}{dt}\left(m \dot q\right)", "Dt(m*q_dot)"),
    (r"\frac{d}{dt} m \dot q", "Dt(m*q_dot)"),
    (r"\frac{dq}{dt}", "Dt(q)"),
    (r"\frac{d^2 \theta}{dt^2}", "Dt(Dt(theta))"),
    (r"\sum_{n=1}^{N} \frac{1}{n^2}", "Sum(1/n**2, (n, 1, N))"),
    (r"\int_0^{\pi} \sin u \, du", "integrate(sin(u), (u, 0, pi))"),
    (r"\int_a^b f\,dx + 1", "integrate(f, (x, a, b)) + 1"),
    (r"\int_0^1 \int_0^u x u \, dx \, du", "integrate(integrate(x*u, (x, 0, u)), (u, 0, 1))"),
    (r"\lim_{u \to 0} \frac{\sin u}{u}", "limit(sin(u)/u, u, 0)"),
    (r"a \cdot b \times x", "a*b*x"),
    (r"\left( a + b \right)^2 - (a - b)", "(a + b)**2 - (a - b)"),
    (r"\left[ a + b \right] \left| x \right|", "(a + b)*Abs(x)"),
    (r"e^{x} + e^{-x}", "exp(x) + exp(-x)"),
    (r"2\pi + \infty", "2*pi + oo"),
    (r"\begin{pmatrix} a & b \\ x & y \end{pmatrix}", "Matrix([[a, b], [x, y]])"),
    (r"\begin{bmatrix} a \\ b \\ \end{bmatrix}", "[a, b]"),
    (r"f(x) + a(b + x) + V(x, y)", "f(x) + a*(b + x) + V(x, y)"),
    (r"\operatorname{erf}(x) + \mathrm{hbar}", "erf(x) + hbar"),
    (r"3.5 x - \frac{x}{4}", "7*x/2 - x/4"),
    (r"-x^{2} / 2", "-x**2/2"),
    (r"a\,b\;x\quad y", "a*b*x*y"),
]


@pytest.mark.parametrize("formula, sympy_syntax", TWINS, ids=[t[0] for t in TWINS])
def test_latex_is_its_sympy_syntax_twin(parser, formula, sympy_syntax):
    got, expected = tex(parser, formula), parser.expression(sympy_syntax)
    assert evaluate_derivatives(got) == evaluate_derivatives(expected)
    assert type(got) is type(expected)


def test_an_indefinite_integral_is_refused_as_in_sympy_syntax(parser):
    """Any antiderivative, not a value: every claim with one was an error verdict (no sample point has a value)."""
    for text in ("integrate(x, x)", {"tex": r"\int x\,dx"}):
        with pytest.raises(SpecError, match="an indefinite integral is not a value"):
            parser.expression(text)


def test_sums_and_integrals_bind_their_variables(parser):
    assert tex(parser, r"\sum_{n=1}^{N} n").free_symbols == {parser.table.names["N"]}
    assert tex(parser, r"\int_0^1 u^2\,du").free_symbols == set()
    with pytest.raises(SpecError, match="undeclared name 'u'"):
        tex(parser, r"u + \int_0^1 u\,du")


def test_e_is_eulers_number_only_when_undeclared():
    table = SymbolTable.build({"e": "real", "x": "real"}, [], file="t.yaml")
    e, x = table.names["e"], table.names["x"]
    assert ExpressionParser(table).expression({"tex": "e^x"}) == e ** x


def test_poisson_brackets_and_equations():
    table = SymbolTable.build({"p": "real", "m": "positive", "k": "positive"}, ["x"], file="t.yaml")
    parser = ExpressionParser(table, ([table.names["x"]], [table.names["p"]]))
    assert parser.expression({"tex": r"\{x, p\}"}) == parser.expression("PB(x, p)")
    assert parser.equation({"tex": r"m \ddot x + k x = 0"}) == parser.equation("m*x_ddot + k*x = 0")
    assert parser.equation({"tex": r"m \ddot x = -k x"}) == parser.equation("m*x_ddot = -k*x")
    with pytest.raises(SpecError, match="an '=' in the expression"):
        parser.expression({"tex": "x = p"})


def test_given_definitions_in_latex_are_used_inside_binding_forms(parser):
    local = parser.with_local({"w": parser.expression({"tex": r"x^2"})}, texts={"w": {"tex": r"x^2"}})
    assert local.expression({"tex": r"\int_0^1 w \, dx"}) == local.expression("integrate(x**2, (x, 0, 1))")


def test_the_front_end_builds_python_ast_only():
    trees = latex.translate(r"\frac{1}{2} m \dot{x}^2", lambda name: False, lambda name: False)
    assert len(trees) == 1 and isinstance(trees[0], ast.BinOp)
    assert ast.unparse(trees[0]) == "1 / 2 * m * x_dot ** 2"
    lhs, rhs = latex.translate("a = b", lambda name: False, lambda name: False)
    assert (lhs.id, rhs.id) == ("a", "b")


ERRORS = [
    (r"x + ", "at its end", "ends too early"),
    (r"\frac{x}{", "at its end", "ends too early"),
    (r"x + \foo y", "at column 5", r"unknown control sequence \foo"),
    (r"x + } y", "at column 5", "unexpected '}'"),
    (r"x^23", "at column 3", "write ^{23}"),
    (r"m_12", "at column 3", "write _{12}"),
    (r"x_{1.5}", "at column 4", "letters and digits"),
    (r"y + \sin", "at column 5", "without its argument"),
    (r"\sin^{-1} x", "at column 1", "an inverse or a reciprocal"),
    (r"\frac{d^2 q}{dt}", "at column 1", "the order of the numerator"),
    (r"\int_0^1 x", "at column 1", "its dx"),
    (r"\begin{pmatrix} x \end{bmatrix}", "at column 19", "closes"),
    (r"(x, y)", "at column 1", "arguments of a declared function"),
    (r"\sum_{n} n", "at column 1", r"\sum_{n=1}^{N}"),
]


@pytest.mark.parametrize("formula, where, what", ERRORS, ids=[e[0] for e in ERRORS])
def test_errors_name_the_column_and_quote_the_formula(parser, formula, where, what):
    with pytest.raises(SpecError) as error:
        tex(parser, formula)
    message = str(error.value)
    assert where in message and what in message and f"LaTeX '{formula}'" in message


def test_a_long_formula_is_quoted_cut_with_the_place_of_the_error(parser):
    formula = "x + " * 200 + r"\bad"
    with pytest.raises(SpecError) as error:
        tex(parser, formula)
    message = str(error.value)
    assert f"at column {len(formula) - 3}" in message and r"(at '\bad')" in message
    assert len(message) < 600 and "characters)..." in message


HOSTILE = [
    r"\def\x{1} x",
    r"\newcommand{\evil}{x} \evil",
    r"\input{/etc/passwd}",
    r"\include{/etc/passwd}",
    r"\immediate\write18{touch /tmp/claimcheck-latex-pwned}",
    r"\catcode`\^=13 x",
    r"\csname sin\endcsname x",
    r"x + \unknown",
    r"\mathrm{__import__}(os)",
    r"z + x",
    r"\frac{" * 200 + "x" + "}{2}" * 200,
    r"\sqrt{" * 5000 + "x" + "}" * 5000,
    "x" * (MAX_LENGTH + 1),
    r"\sum_{n=1}^{10^{9}} n!",
    r"9^{9^{9^{9}}}",
    "1" * 5000,
    r"\dot{" * 3000 + "x" + "}" * 3000,
    "0." + "1" * 5000,
    "1" * 4000,
]


@pytest.mark.parametrize("formula", HOSTILE, ids=[h[:30] for h in HOSTILE])
def test_hostile_latex_is_a_spec_error_and_runs_nothing(parser, formula):
    with pytest.raises(SpecError):
        tex(parser, formula)
    assert not os.path.exists("/tmp/claimcheck-latex-pwned")


def test_the_tex_mapping_has_one_string_key(parser):
    for bad in ({"tex": "x", "other": 1}, {"tex": 3}, {"latex": "x"}):
        with pytest.raises(SpecError, match="tex"):
            parser.expression(bad)


def test_the_schema_accepts_tex_in_every_expression_field():
    claim = {"id": "c", "kind": "identity", "text": "t", "lhs": {"tex": r"\frac{a}{b}"},
             "rhs": [[{"tex": "a"}, 1], ["b", {"tex": "b"}]], "given": {"w": {"tex": "x^2"}}}
    validator = jsonschema.Draft7Validator(schema.kind_schema(schema.all_kinds()["identity"]))
    assert list(validator.iter_errors(claim)) == []
    for bad in ({"tex": 1}, {"tex": "x", "sympy": "x"}, {}):
        assert list(validator.iter_errors({**claim, "lhs": bad})), bad
    shipped = schema.SHIPPED.read_text(encoding="utf-8")
    assert '"tex"' in shipped


def test_the_report_shows_the_latex_beside_the_mathml(tmp_path):
    from harness.language.spec import build_problem
    from harness.report import html
    from harness.report.mathml import claim_math

    document = {"source": {"document": "t", "chapter": 1, "problem": "1", "page": 1},
                "symbols": {"a": "real", "b": "real"},
                "claims": [{"id": "c", "kind": "derivation", "text": "t", "steps": [{"tex": r"\frac{a}{b}"}, "a/b"]},
                           {"id": "d", "kind": "identity", "text": "t", "lhs": {"tex": r"a \cdot b"}, "rhs": "a*b"}]}
    steps, identity = build_problem(document, tmp_path / "t.yaml").claims
    entries = claim_math(steps)
    assert [e.get("tex") for e in entries] == [r"\frac{a}{b}", None] and all(e["mathml"] for e in entries)
    assert claim_math(identity)[0]["tex"] == r"a \cdot b = a*b"
    assert [e["tex"] for e in html._math_entries({"math": entries})] == [r"\frac{a}{b}", None]


def test_e_and_i_are_constants_and_E_and_I_names():
    table = SymbolTable.build({"x": "real", "E": "positive"}, [], file="t.yaml")
    parser = ExpressionParser(table)
    assert parser.expression({"tex": r"e^{i x} + E"}) == parser.expression("exp(I*x) + E")
    assert parser.expression({"tex": "E"}) == table.names["E"]
    with pytest.raises(SpecError, match="undeclared name 'I'"):
        parser.expression({"tex": "I x"})


def test_a_power_of_a_parenthesized_argument_is_ambiguous(parser):
    assert tex(parser, r"\sin^2(x)") == parser.expression("sin(x)**2")
    with pytest.raises(SpecError, match="ambiguous"):
        tex(parser, r"\sin(x)^2")


def test_a_latex_error_in_a_spec_names_the_file_the_claim_and_the_field(tmp_path):
    from harness.language.spec import build_problem

    source = {"document": "t", "chapter": 1, "problem": "1", "page": 1}
    for field, value, expected in [("lhs", {"tex": r"\frac{g}{l} \sinn\theta"}, "field 'lhs'"),
                                   ("given", {"w": {"tex": r"\def\w{1}"}}, "field 'given.w'")]:
        claim = {"id": "c", "kind": "identity", "text": "t", "lhs": "g", "rhs": "l", field: value}
        document = {"source": source, "symbols": {"g": "positive", "l": "positive", "theta": "real"}, "claims": [claim]}
        with pytest.raises(SpecError) as error:
            build_problem(document, tmp_path / "spec.yaml")
        message = str(error.value)
        assert "spec.yaml" in message and "claim 'c'" in message and expected in message and "at column" in message


def test_a_long_sum_is_not_deep_nesting(parser):
    terms = [f"x^{{{n}}}" for n in range(1, 121)]
    assert tex(parser, " + ".join(terms)) == parser.expression(" + ".join(f"x**{n}" for n in range(1, 121)))


def test_the_grammar_has_no_conflict():
    """LALR with no shift/reduce conflict (lark would resolve one silently as a shift): one tree or an error."""
    import logging

    import lark

    records = []
    handler = logging.Handler()
    handler.emit = records.append
    lark.logger.addHandler(handler)
    level, lark.logger.level = lark.logger.level, logging.DEBUG
    try:
        grammar = (latex.Path(latex.__file__).with_name("latex.lark")).read_text(encoding="utf-8")
        lark.Lark(grammar, parser="lalr", debug=True)
        lark.Lark("start: e\ne: e \"+\" e | \"a\"\n", parser="lalr", debug=True)  # the check sees a conflict
    finally:
        lark.logger.removeHandler(handler)
        lark.logger.setLevel(level)
    conflicts = [r.getMessage() for r in records if "conflict" in r.getMessage()]
    assert len(conflicts) == 1 and "PLUS" in conflicts[0], conflicts


def test_a_latex_step_or_equation_is_labelled_as_written():
    """The label of a derivation's step and of an equation of motion is the LaTeX the spec wrote, not the
    mapping {'tex': ...} it is stored in."""
    from checks import derivation
    from harness.language.fields import written
    assert written({"tex": r"\frac{1}{2} m \dot{x}^2"}) == r"\frac{1}{2} m \dot{x}^2"
    assert written("m*x_dot**2/2") == "m*x_dot**2/2" and written(3) == "3"
    assert derivation._short({"tex": r"\frac{1}{2} m v^2"}) == r"\frac{1}{2} m v^2"


def test_levi_civita_and_kronecker_delta_of_tensor_indices(parser):
    """\\varepsilon_{ijk} and \\delta_{ij} are eps and delta when their subscript letters are the claim's indices;
    otherwise a subscripted Greek letter is a name like any other."""
    import sympy as sp
    indexed = parser.with_local({n: sp.Symbol(n, integer=True) for n in "ijk"})
    assert tex(indexed, r"\varepsilon_{ijk} \delta_{ij}") == indexed.expression("eps(i, j, k)*delta(i, j)")
    with pytest.raises(SpecError, match="delta_ij"):
        tex(parser, r"\delta_{ij}")  # no indices: an undeclared name


def test_a_fraction_after_an_unbraced_argument_ends_it(parser):
    """\\cos\\theta\\frac{a}{b} is cos(theta) a/b, not cos(theta a/b) (a silent change of meaning before); a
    fraction that is the argument's first element is the argument: \\sin\\frac{x}{2} is sin(x/2)."""
    assert tex(parser, r"\cos\theta \frac{a}{b}") == parser.expression("cos(theta)*a/b")
    assert tex(parser, r"\cos\theta \frac{\partial V}{\partial x}") == parser.expression("cos(theta)*diff(V, x)")
    assert tex(parser, r"\sin\frac{x}{2}") == parser.expression("sin(x/2)")
    assert tex(parser, r"\sin x \sqrt{y}") == parser.expression("sin(x)*sqrt(y)")
