"""A whitelist parser: spec text -> SymPy expression, evaluating nothing else.

The text is parsed by Python's `ast` (never eval'd) and each node is translated
by a `_node_<Type>` method; a node type without a method is refused. Names
resolve through bound variables, the claim's `given`, the problem's symbol
table and the vocabulary, in that order; anything else is a spec error.
"""

from __future__ import annotations

import ast
import re

import sympy as sp

from harness.language import vocabulary
from harness.language.errors import SpecError

MAX_LENGTH = 20_000
MAX_EXPONENT = 1000
# Loading computes nothing costly (issue 10 item 11): every value the parser builds is bounded, so that
# lint, and the calculus the worker starts from, stay small. The library needs far less than each bound.
MAX_NUMBER_BITS = 10_000  # about 3000 digits; factorial(1000) has 2568, and Python prints at most 4300
MAX_NODES = 100_000       # nodes of an expression written out as a tree: given names and Dt repeat subtrees
MAX_MATRIX_SIZE = 12      # rows and columns of a matrix (eye(n) goes to 12 too)
MAX_MATRIX_POWER = 16     # |n| of M**n, an integer: sympy's own M**n simplifies, or diagonalizes for non-integers
HINT = "expressions use SymPy syntax: * for products, ** for powers, f(x) for calls"
EQUALS = re.compile(r"(?<![<>=!])=(?!=)")


def _number_bits(expr):
    """A bound on the bits of the numbers in expr**1, as SymPy spreads a power over them ((2*x)**n)."""
    if isinstance(expr, sp.Rational):
        return max((abs(expr.p) - 1).bit_length(), (expr.q - 1).bit_length())
    if isinstance(expr, sp.Mul):
        return sum(_number_bits(a) for a in expr.args)
    if isinstance(expr, sp.Pow) and isinstance(expr.exp, sp.Rational):
        return _number_bits(expr.base) * abs(expr.exp)
    return 0


class BoundVariable(sp.Symbol):
    """The variable of an integral, sum, limit or nsolve: a symbol of its own class, so that it is never
    the problem's symbol of the same name (nor takes its assumptions, nor its `where` conditions), and
    the same on both sides of a claim (two equal integrals cancel)."""


class ExpressionParser:
    """Parses the expressions of one claim against its problem's symbols."""

    def __init__(self, table, canonical=None, local=None, texts=None):
        self.table = table
        self.mechanics = vocabulary.Mechanics(table, canonical)
        self.local = dict(local or {})  # given definitions, indices, multipliers
        self.texts = dict(texts or {})   # given name -> (its spec text, the local names it could use)
        self.bound = []                  # stack of {name: symbol} for integration variables
        self.reparsed = {}               # (given name, bound scopes) -> its value there
        self.text = ""
        self.sizes = {}                  # id -> (object, tree size), for _tree_size

    def with_local(self, extra, texts=None):
        visible = frozenset(self.local)
        return ExpressionParser(self.table, self.mechanics.canonical, {**self.local, **extra},
                                {**self.texts, **{name: (text, visible) for name, text in (texts or {}).items()}})

    # entry points ------------------------------------------------------------

    def expression(self, text):
        """A scalar, a matrix, or (for YAML lists) a nested list of expressions."""
        if isinstance(text, list):
            return self._yaml_matrix(text)
        if isinstance(text, dict):
            return self._visit_tree(self._latex(text, sides=1)[0], text["tex"], "expression")
        if isinstance(text, bool) or not isinstance(text, (str, int, float)):
            raise SpecError(f"expected an expression, got {type(text).__name__} {text!r}", hint=HINT)
        return self._parse(str(text), mode="expression")

    def _yaml_matrix(self, rows):
        """A YAML list: [a, b, c] is a column, [[a, b], [c, d]] a matrix of rows of equal length."""
        nested = [isinstance(row, list) for row in rows]
        if any(nested) and not all(nested):
            raise SpecError("a matrix mixes rows (lists) and single entries", hint="write [a, b, c] or [[a, b], [c, d]]")
        lengths = [len(row) for row in rows] if rows and all(nested) else [1] * len(rows)
        if not rows or 0 in lengths:
            raise SpecError("an empty matrix (or matrix row)")
        if len(set(lengths)) > 1:
            raise SpecError(f"the rows of a matrix have different lengths: {', '.join(map(str, lengths))}")
        if max(len(rows), lengths[0]) > MAX_MATRIX_SIZE:
            raise SpecError(f"a matrix is too large (at most {MAX_MATRIX_SIZE} rows and columns)")
        if any(isinstance(x, list) for row in rows if isinstance(row, list) for x in row):
            raise SpecError("a matrix entry must be an expression, not a list", hint="write [[a, b], [c, d]]")
        try:
            if not all(nested):  # a column, or matrices stacked (sp.Matrix stacks [M1, M2])
                items = [self.expression(item) for item in rows]
                if len({isinstance(item, sp.MatrixBase) for item in items}) > 1:
                    raise SpecError("a list mixes matrices and scalar entries", hint="write a matrix entry as a scalar")
                return self._bounded(sp.Matrix(items))
            return self._bounded(sp.Matrix([[self._scalar_entry(x) for x in row] for row in rows]))
        except (ValueError, TypeError, sp.ShapeError) as exc:
            raise SpecError(f"cannot build the matrix: {exc}") from None

    def _scalar_entry(self, text):
        value = self.expression(text)
        if isinstance(value, sp.MatrixBase):
            raise SpecError(f"a matrix entry must be a scalar, got the {value.rows}x{value.cols} matrix {text!r}")
        return value

    def equation(self, text):
        """'lhs = rhs' -> (lhs, rhs); a bare expression means expr = 0."""
        if isinstance(text, dict):
            trees = self._latex(text, sides=2)
            values = [self._visit_tree(tree, text["tex"], "expression") for tree in trees]
            return values[0], values[1] if len(values) == 2 else sp.Integer(0)
        if not isinstance(text, str):
            return self.expression(text), sp.Integer(0)
        parts = EQUALS.split(text)
        if len(parts) > 2:
            raise SpecError(f"{text!r} has more than one '='", hint="write one equation 'lhs = rhs'")
        if len(parts) == 2:
            return self.expression(parts[0]), self.expression(parts[1])
        return self.expression(text), sp.Integer(0)

    def condition(self, text):
        """A `where` condition such as 'x > 0' or 'b**2 - a*c != 0'."""
        if not isinstance(text, str):
            raise SpecError(f"a condition must be a string such as 'x > 0', got {text!r}")
        result = self._parse(text, mode="condition")
        if not isinstance(result, sp.logic.boolalg.Boolean):
            raise SpecError(f"{text!r} is not a condition", hint="use a comparison: <, <=, >, >=, ==, !=")
        return result

    # machinery -------------------------------------------------------------

    def _latex(self, value, sides):
        """The ast trees of {tex: formula} (latex.py): one, or two for an equation where sides is 2."""
        text = value.get("tex")
        if set(value) != {"tex"} or not isinstance(text, str):
            raise SpecError(f"a mapping in place of an expression is {{tex: '...'}}, got {value!r}")
        if len(text) > MAX_LENGTH:
            raise SpecError(f"expression longer than {MAX_LENGTH} characters")
        from harness.language import latex  # lark, loaded for the files that write LaTeX
        trees = latex.translate(text, *self.table.latex_context(self.local))
        if len(trees) > sides:
            raise SpecError(f"an '=' in the expression {text!r}", hint="an equation belongs in a list of equations")
        return trees

    def _parse(self, text, mode):
        if len(text) > MAX_LENGTH:
            raise SpecError(f"expression longer than {MAX_LENGTH} characters")
        self.text = text
        try:
            tree = ast.parse(text.strip(), mode="eval")
        except SyntaxError as exc:
            raise SpecError(f"cannot parse {text!r}: {exc.msg}", hint=HINT) from None
        except (RecursionError, MemoryError, ValueError):
            raise SpecError(f"cannot parse {text!r}: nested too deeply", hint=HINT) from None
        return self._visit_tree(tree.body, text, mode)

    def _visit_tree(self, tree, text, mode):
        """The value of an ast expression tree, from SymPy syntax or from LaTeX."""
        self.text, self.mode, self.sizes = text, mode, {}
        try:
            return self.visit(tree)
        except SpecError:
            raise
        except RecursionError:
            raise SpecError(f"cannot parse {text!r}: nested too deeply") from None
        except (TypeError, ValueError, AttributeError, sp.SympifyError, sp.ShapeError, sp.NonSquareMatrixError) as exc:
            raise SpecError(f"cannot build {text!r}: {exc}", hint=HINT) from None

    def visit(self, node):
        method = getattr(self, f"_node_{type(node).__name__}", None)
        if method is None:
            raise SpecError(f"{type(node).__name__} is not allowed in an expression: {self._segment(node)!r}",
                            hint="only numbers, names, + - * / **, comparisons in conditions, and vocabulary calls")
        return self._bounded(method(node))

    def _bounded(self, value):
        """The value, if its matrix shape, its tree size and its numbers are within the bounds."""
        if isinstance(value, sp.MatrixBase) and 0 in value.shape:
            raise SpecError("an empty matrix")
        if isinstance(value, sp.MatrixBase) and max(value.shape) > MAX_MATRIX_SIZE:
            raise SpecError(f"a {value.rows}x{value.cols} matrix is too large (at most {MAX_MATRIX_SIZE} rows and columns)")
        if self._tree_size(value) > MAX_NODES:
            raise SpecError(f"the expression is too large: more than {MAX_NODES} nodes once its names are written out",
                            hint="a chain of given definitions each using the previous ones grows exponentially")
        return value

    def _tree_size(self, value):
        """Nodes of the value written out as a tree, each shared subexpression counted where it occurs.

        Counted once per distinct object (self.sizes lasts one parse), so the cost is that of the
        objects built, however large the tree. Checks each new number's size on the way."""
        known = self.sizes.get(id(value))
        if known is not None:
            return known[1]
        if isinstance(value, sp.Rational) and max(abs(value.p), value.q).bit_length() > MAX_NUMBER_BITS:
            raise SpecError(f"a number of more than {MAX_NUMBER_BITS} bits is too large in {self.text!r}")
        parts = list(value) if isinstance(value, sp.MatrixBase) else getattr(value, "args", ())
        size = 1
        for part in parts:
            size += self._tree_size(part)
            if size > MAX_NODES:
                break
        self.sizes[id(value)] = (value, size)  # keeps the object alive, so its id is not reused
        return size

    def _segment(self, node):
        return ast.get_source_segment(self.text.strip(), node) or self.text

    def _node_Constant(self, node):
        value = node.value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SpecError(f"{value!r} is not a number", hint=HINT)
        if isinstance(value, int):
            return sp.Integer(value)
        segment = self._segment(node)
        exponent = re.search(r"[eE]([-+]?[0-9_]+)$", segment)
        if exponent and (len(exponent.group(1)) > 6 or abs(int(exponent.group(1))) > MAX_NUMBER_BITS // 3):
            raise SpecError(f"the number {segment} is too large (at most {MAX_NUMBER_BITS // 3} in its exponent)")
        return sp.Rational(segment)  # decimals are kept exact: 9.8 is 49/5

    def _node_Name(self, node):
        name = node.id
        for scope in reversed(self.bound):
            if name in scope:
                return scope[name]
        if name in self.local:
            if self.bound and name in self.texts:  # a definition inside a binding form: see the bound variables
                return self._reparse(name)
            return self.local[name]
        if self.bound and name in self.table.functions:  # bare f(x): x may be bound here
            function = self.table.functions[name]
            return function(*[self._node_Name(ast.Name(arg)) for arg in function.declaration.function_args])
        found = self.table.lookup(name)
        if found is not None:
            return found
        if name in vocabulary.CONSTANTS:
            return vocabulary.CONSTANTS[name]
        if name in vocabulary.FUNCTIONS or name in vocabulary.SPECIAL_FORMS or name in vocabulary.MECHANICS:
            raise SpecError(f"{name!r} is a function: call it, as in {name}(...)")
        raise SpecError(f"undeclared name {name!r} in {self.text!r}",
                        hint=f"declare it under 'symbols' (e.g. {name}: real) or list it under 'coordinates'")

    def _node_BinOp(self, node):
        left, right = self.visit(node.left), self.visit(node.right)
        op = type(node.op).__name__
        if op == "Add":
            return left + right
        if op == "Sub":
            return left - right
        if op == "Mult":
            return left * right
        if op == "Div":
            if isinstance(right, sp.MatrixBase):
                raise SpecError("cannot divide by a matrix", hint="use inv(M)")
            return left / right
        if op == "Pow":
            if getattr(right, "is_Number", False) and abs(right) > MAX_EXPONENT and getattr(left, "is_Number", False):
                raise SpecError(f"exponent {right} is too large in {self.text!r}")
            if isinstance(left, sp.MatrixBase):
                return self._matrix_power(left, right)
            if getattr(right, "is_Rational", False) and _number_bits(left) * abs(right) > MAX_NUMBER_BITS:
                raise SpecError(f"the power {self._segment(node)!r} is too large "
                                f"(a number of more than {MAX_NUMBER_BITS} bits)")
            return left ** right
        if op == "MatMult":
            return left * right
        if op == "BitXor":
            raise SpecError(f"'^' in {self.text!r}", hint="use ** for powers")
        raise SpecError(f"operator {op} is not allowed in {self.text!r}", hint=HINT)

    def _matrix_power(self, m, n):
        """M**n by repeated products: sympy's M**n simplifies at every step, or diagonalizes M."""
        if not (getattr(n, "is_Integer", False) and abs(n) <= MAX_MATRIX_POWER):
            raise SpecError(f"a matrix power takes an integer exponent between -{MAX_MATRIX_POWER} and "
                            f"{MAX_MATRIX_POWER}, got {n} in {self.text!r}", hint="exp(M) is the matrix exponential")
        if not m.is_square:
            raise SpecError(f"a matrix power needs a square matrix, got {m.rows}x{m.cols}")
        if n < 0:
            m, n = vocabulary.FUNCTIONS["inv"][0](m), -n
        result = sp.eye(m.rows)
        for _ in range(int(n)):
            result = self._bounded(result * m)
        return result

    def _node_UnaryOp(self, node):
        operand = self.visit(node.operand)
        op = type(node.op).__name__
        if op == "USub":
            return -operand
        if op == "UAdd":
            return operand
        if op == "Not" and self.mode == "condition":
            return sp.Not(operand)
        raise SpecError(f"operator {op} is not allowed in {self.text!r}", hint=HINT)

    def _node_List(self, node):
        items = [self.visit(e) for e in node.elts]
        if items and all(isinstance(i, sp.MatrixBase) for i in items):
            return sp.Matrix([list(i) for i in items])
        if any(isinstance(i, sp.MatrixBase) for i in items):
            raise SpecError(f"a matrix row mixes numbers and lists in {self.text!r}")
        return sp.Matrix(items)

    _RELATIONS = {"Lt": sp.Lt, "LtE": sp.Le, "Gt": sp.Gt, "GtE": sp.Ge, "Eq": sp.Eq, "NotEq": sp.Ne}

    def _node_Compare(self, node):
        if self.mode != "condition":
            raise SpecError(f"a comparison is only allowed in 'where' and in nsolve(): {self.text!r}")
        terms = [self.visit(node.left)] + [self.visit(c) for c in node.comparators]
        relations = [self._RELATIONS[type(op).__name__](a, b, evaluate=False)
                     for op, a, b in zip(node.ops, terms, terms[1:])]
        return sp.And(*relations) if len(relations) > 1 else relations[0]

    def _node_BoolOp(self, node):
        if self.mode != "condition":
            raise SpecError(f"'and'/'or' are only allowed in 'where': {self.text!r}")
        values = [self.visit(v) for v in node.values]
        return sp.And(*values) if isinstance(node.op, ast.And) else sp.Or(*values)

    def _node_Call(self, node):
        if not isinstance(node.func, ast.Name):
            raise SpecError(f"only named functions may be called: {self._segment(node)!r}", hint=HINT)
        if node.keywords:
            raise SpecError(f"keyword arguments are not allowed: {self._segment(node)!r}")
        name = node.func.id
        if name in vocabulary.SPECIAL_FORMS:
            return getattr(self, f"_form_{name}")(node)
        args = [self.visit(a) for a in node.args]
        if name in self.table.functions and name not in self.local:
            return self.table.functions[name](*args)
        if name in vocabulary.MECHANICS:
            arity = {"PB": 2, "Dt": 1, "EL": 2}[name]
            self._arity(name, args, {arity})
            return getattr(self.mechanics, name)(*args)
        if name in vocabulary.FUNCTIONS:
            function, arities = vocabulary.FUNCTIONS[name]
            self._arity(name, args, arities)
            return function(*args)
        raise SpecError(f"unknown function {name!r} in {self.text!r}",
                        hint="declare a generic function under symbols (f: {function: [x]}) or see the vocabulary")

    def _reparse(self, name):
        """A given definition parsed again where it is used: a bound variable of that name is meant there,
        not the problem's symbol with its assumptions. Once per scope: givens that use each other stay linear."""
        key = (name, tuple(tuple(scope.items()) for scope in self.bound))
        if key not in self.reparsed:
            text, visible = self.texts[name]
            saved = self.text, self.mode, self.local
            self.local = {k: v for k, v in self.local.items() if k in visible}  # not the givens after it
            try:
                self.reparsed[key] = self.expression(text)
            finally:
                self.text, self.mode, self.local = saved
        return self.reparsed[key]

    def _arity(self, name, args, arities):
        if len(args) not in arities:
            expected = " or ".join(map(str, sorted(arities)))
            raise SpecError(f"{name}() takes {expected} argument(s), got {len(args)} in {self.text!r}")

    # special forms: they bind variables or need literal arguments ------------

    def _bound_variable(self, node, integer=False, bounds=()):
        """A fresh variable: real (integer for a sum), of one sign when every bound has it; never the
        declared symbol of that name, whose assumptions (x: positive) would not hold over the range."""
        if not isinstance(node, ast.Name):
            raise SpecError(f"expected a variable name, got {self._segment(node)!r}")
        assumptions = {"integer" if integer else "real": True}
        for sign in ("positive", "negative", "nonnegative", "nonpositive"):
            if bounds and all(getattr(b, f"is_extended_{sign}", None) is True for b in bounds):
                assumptions[sign] = True
                break
        return node.id, BoundVariable(node.id, **assumptions)

    def _limits(self, nodes, integer=False):
        """Parse (x, a, b) tuples, binding each x for what follows."""
        limits, scope = [], {}
        self.bound.append(scope)
        for limit in nodes:
            if isinstance(limit, ast.Tuple) and len(limit.elts) == 3:
                lo, hi = self.visit(limit.elts[1]), self.visit(limit.elts[2])
                name, var = self._bound_variable(limit.elts[0], integer, (lo, hi))
                scope[name] = var
                limits.append((var, lo, hi))
            elif isinstance(limit, ast.Name) and not integer:  # any antiderivative: no value to compare
                raise SpecError(f"an indefinite integral is not a value, but any antiderivative: {self.text!r}",
                                hint="integrate over (x, a, b), or state that F is an antiderivative: diff(F, x) = f")
            else:
                raise SpecError(f"a limit must be (variable, low, high): {self._segment(limit)!r}")
        return limits

    def _form_integrate(self, node):
        if len(node.args) < 2:
            raise SpecError(f"integrate(f, (x, a, b)) needs the integrand and its limits: {self.text!r}")
        limits = self._limits(node.args[1:])
        try:
            return sp.Integral(self.visit(node.args[0]), *limits)
        finally:
            self.bound.pop()

    def _form_Sum(self, node):
        if len(node.args) < 2:
            raise SpecError(f"Sum(f, (n, a, b)) needs the summand and its limits: {self.text!r}")
        limits = self._limits(node.args[1:], integer=True)
        try:
            vocabulary.check_sum_range(limits, is_outer=lambda s: isinstance(s, BoundVariable))
            return sp.Sum(self.visit(node.args[0]), *limits)
        finally:
            self.bound.pop()

    def _bound_form(self, node, usage, mode=None, variable=None):
        """A call form(body, x, other): other is parsed as it stands, body with x bound.

        Returns (x, other, body); limit, nsolve and subs share this shape. variable(node) makes x.
        """
        if len(node.args) != 3:
            raise SpecError(f"{usage} takes 3 arguments: {self.text!r}")
        name, var = (variable or self._bound_variable)(node.args[1])
        other = self.visit(node.args[2])
        self.bound.append({name: var})
        saved, self.mode = self.mode, mode or self.mode
        try:
            return var, other, self.visit(node.args[0])
        finally:
            self.mode = saved
            self.bound.pop()

    DIRECTIONS = ("+", "-")  # from above, from below

    def _form_limit(self, node):
        """limit(f, x, x0) is two-sided (it exists only if both one-sided limits agree);
        limit(f, x, x0, "+") and limit(f, x, x0, "-") are one-sided, from above and from below."""
        direction = "+-"
        if len(node.args) == 4:
            last = node.args[3]
            if not (isinstance(last, ast.Constant) and last.value in self.DIRECTIONS):
                raise SpecError(f"the direction of limit(f, x, x0, dir) is \"+\" or \"-\": {self.text!r}")
            direction = last.value
            node = ast.Call(node.func, node.args[:3], [])
        var, point, body = self._bound_form(node, 'limit(f, x, x0) or limit(f, x, x0, "+")')
        if point in (sp.oo, -sp.oo):  # a limit at infinity has one side
            direction = "-" if point == sp.oo else "+"
        return sp.Limit(body, var, point, direction)

    def _form_nsolve(self, node):
        var, guess, equation = self._bound_form(node, "nsolve(equation, x, guess)", mode="condition")
        if isinstance(equation, sp.Eq):
            equation = equation.lhs - equation.rhs
        elif isinstance(equation, sp.logic.boolalg.Boolean):
            raise SpecError(f"nsolve() needs an equation 'lhs == rhs' or an expression = 0: {self.text!r}")
        return vocabulary.NSolve(sp.Lambda(var, equation), guess)

    def _form_subs(self, node):
        """subs(f, s, value): f with s replaced by value; subs(diff(V(s), s), s, r) is V'(r).

        s is the problem's symbol of that name (f may reach it through a given, Dt or EL), so f was
        simplified under s's assumptions: a value that may break them is refused.
        """
        var, value, f = self._bound_form(node, "subs(f, s, value)", variable=self._substituted_symbol)
        self._check_substitution(var, value)
        return f.subs(var, value)

    def _substituted_symbol(self, node):
        if not isinstance(node, ast.Name):
            raise SpecError(f"expected a variable name, got {self._segment(node)!r}")
        declared = self.table.symbol_named(node.id)
        return node.id, declared if declared is not None else sp.Symbol(node.id, real=True)

    _KEPT_BY_VALUE = ("integer", "positive", "negative", "nonnegative", "nonpositive", "nonzero")

    def _check_substitution(self, var, value):
        if isinstance(value, sp.MatrixBase):
            raise SpecError(f"subs() puts a number or an expression for {var}, not a matrix: {self.text!r}")
        for flag in self._KEPT_BY_VALUE:
            if var.assumptions0.get(flag) and getattr(value, f"is_{flag}") is not True:
                raise SpecError(f"subs() puts {value} for {var}, which is declared {flag}, and {value} is not "
                                f"known to be {flag}: {self.text!r}",
                                hint=f"substitute a value known to be {flag}, or declare {var} real")

    def _form_diff(self, node):
        """diff(f, x), diff(f, x, n), diff(f, x, y), diff(f, x, 2, y): SymPy's forms."""
        if len(node.args) < 2:
            raise SpecError(f"diff(f, x[, n]) needs a function and a variable: {self.text!r}")
        f = self.visit(node.args[0])
        spec = []
        for arg in node.args[1:]:
            value = self.visit(arg)
            if value.is_Integer:
                if not spec or not 0 <= value <= 10:
                    raise SpecError(f"the order of diff() must follow a variable and be 0..10: {self.text!r}")
                spec[-1] = (spec[-1][0], int(value))
            elif value.is_Symbol or isinstance(value, (sp.Derivative, sp.core.function.AppliedUndef)):
                spec.append((value, 1))
            else:
                raise SpecError(f"diff() differentiates with respect to a variable, got {value} in {self.text!r}")
        for variable, order in spec:
            f = vocabulary.lazy_diff(f, variable, order)  # diff(f, t) is explicit: coordinates are symbols
        return f
