"""The whitelist parser: what it builds, and what it refuses without evaluating anything."""

import pytest
import sympy as sp

from harness.language.errors import SpecError
from harness.language.jet import evaluate_derivatives
from harness.language.parser import ExpressionParser
from harness.language.symbols import SymbolTable


@pytest.fixture
def parser():
    table = SymbolTable.build({"x": "real", "m": "positive", "f": {"function": ["x"]}, "V": {"function": ["r"]}},
                              ["r", "theta"], file="test.yaml")
    return ExpressionParser(table)


ATTACKS = [
    "__import__('os').system('touch /tmp/claimcheck-parser-pwned')",
    "x.__class__.__bases__",
    "(lambda: 1)()",
    "[c for c in ()]",
    "x[0]",
    "'a string'",
    "eval('1')",
    "exec('import os')",
    "open('/etc/passwd')",
    "getattr(x, 'y')",
    "sympify('x')",
    "Symbol('y')",
    "f(x=1)",
    "x if x else x",
    "{1: 2}",
    "*x",
    "x := 1",
    "9**9**9**9",
    "factorial(10**6)",
]


@pytest.mark.parametrize("text", ATTACKS)
def test_refuses_anything_outside_the_vocabulary(parser, text, tmp_path):
    with pytest.raises(SpecError):
        parser.expression(text)


def test_nothing_ran():
    import os
    assert not os.path.exists("/tmp/claimcheck-parser-pwned")


def test_decimals_are_exact(parser):
    assert parser.expression("9.8") == sp.Rational(49, 5)
    assert parser.expression("1e-3") == sp.Rational(1, 1000)


def test_a_delta_keeps_its_square_and_its_name():
    indices = ExpressionParser(SymbolTable.build({"i": "integer", "j": "integer"}, [], file="test.yaml"))
    square = indices.expression("delta(i, j)*delta(i, j)")
    assert isinstance(square, sp.Pow) and square.exp == 2  # Einstein's rule still sees i and j twice
    assert str(square) == "delta(i, j)**2"  # as messages show it


def test_coordinates_and_their_derivatives_are_symbols(parser):
    names = parser.table.names
    r = parser.table.coordinates["r"]
    assert names["r_dot"].name == "r_dot" and names["theta_ddot"].name == "theta_ddot"
    assert parser.table.next_derivative(names["r_dot"]) == names["r_ddot"]
    assert evaluate_derivatives(parser.expression("Dt(r**2)")) == 2 * r * names["r_dot"]
    third = evaluate_derivatives(parser.expression("Dt(Dt(r_dot))"))
    assert third.name == "r_dddot"


def test_generic_functions_bare_and_applied(parser):
    x = parser.table.names["x"]
    assert parser.expression("f") == parser.expression("f(x)")
    assert parser.expression("f(2*x)").args == (2 * x,)
    with pytest.raises(SpecError, match="takes 1 argument"):
        parser.expression("f(x, x)")


def test_bound_variables_need_no_declaration(parser):
    integral = parser.expression("integrate(exp(-u**2), (u, 0, 1))")
    assert integral.free_symbols == set()
    with pytest.raises(SpecError, match="undeclared name 'u'"):
        parser.expression("u + integrate(u, (u, 0, 1))")


def test_equations_and_conditions(parser):
    lhs, rhs = parser.equation("m*r_ddot = -x")
    assert rhs == -parser.table.names["x"]
    assert isinstance(parser.condition("x > 0"), sp.StrictGreaterThan)
    assert isinstance(parser.condition("x > 0 and m < 2"), sp.And)
    with pytest.raises(SpecError, match="more than one '='"):
        parser.equation("a = b = c")


def test_euler_lagrange_operator(parser):
    names = parser.table.names
    r = parser.table.coordinates["r"]
    el = evaluate_derivatives(parser.expression("EL(m*r_dot**2/2 - V, r)"))
    assert sp.simplify(el - (names["m"] * names["r_ddot"] + sp.Derivative(parser.table.functions["V"].function(r), r))) == 0


def test_generic_functions_of_velocities_differentiate_correctly(parser):
    # SymPy's functions of t get d/dt dT/dq'(q(t), q'(t)) wrong; in jet form it is the plain chain rule.
    table = parser.table
    T = sp.Function("T")
    r, v, a = (table.names[n] for n in ("r", "r_dot", "r_ddot"))
    dT = sp.Derivative(T(r, v, table.t), v)
    got = evaluate_derivatives(parser.mechanics.Dt(dT))
    expected = (sp.Derivative(T(r, v, table.t), v, table.t) + sp.Derivative(T(r, v, table.t), v, r) * v
                + sp.Derivative(T(r, v, table.t), v, v) * a)
    assert sp.simplify(got.doit() - expected.doit()) == 0


def test_undeclared_names_are_errors(parser):
    with pytest.raises(SpecError, match="undeclared name 'y'"):
        parser.expression("x + y")
    with pytest.raises(SpecError, match="unknown function 'g'"):
        parser.expression("g(x)")


def test_diff_by_t_is_explicit_and_Dt_is_total(parser):
    t = parser.table.t
    r, r_dot = parser.table.names["r"], parser.table.names["r_dot"]
    assert evaluate_derivatives(parser.expression("diff(r*t**2, t)")) == 2 * r * t
    assert evaluate_derivatives(parser.expression("Dt(r*t**2)")) == 2 * r * t + t**2 * r_dot


def test_calculus_waits_for_the_worker(parser):
    # Loading must stay cheap: derivatives are built unevaluated, and carried out when checked.
    assert isinstance(parser.expression("diff(x**3, x)"), sp.Derivative)
    assert evaluate_derivatives(parser.expression("diff(x**3, x)")) == 3 * parser.table.names["x"] ** 2


def test_a_matrix_exponential_waits_for_the_worker(parser):
    # The exponential of a symbolic 3x3 matrix takes SymPy minutes: parsing builds it unevaluated.
    from harness.language.vocabulary import MatrixExpEntry

    x, m = parser.table.names["x"], parser.table.names["m"]
    a = parser.expression("exp(Matrix([[0, -x, m], [x, 0, -m*x], [-m, m*x, x]]))")
    assert a.shape == (3, 3) and all(isinstance(e, MatrixExpEntry) for e in a)
    rotation = parser.expression("exp(Matrix([[0, -x], [x, 0]]))").applyfunc(lambda e: e.doit())
    assert rotation == sp.Matrix([[sp.cos(x), -sp.sin(x)], [sp.sin(x), sp.cos(x)]])
    with pytest.raises(SpecError, match="square"):
        parser.expression("exp(Matrix([[x, m]]))")
