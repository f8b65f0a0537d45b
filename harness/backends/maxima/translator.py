"""SymPy (jet form) -> Maxima source text, one _print_<Node> method per node type, and the
Maxima statements that declare what SymPy knows of each symbol.

A node the printer does not know raises MaximaTranslationError: nothing is silently mistranslated.
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.printer import Printer

from harness.backends.maxima.errors import MaximaTranslationError

SYMBOL_PREFIX = "v_"      # every SymPy symbol becomes v_<name>: no clash with Maxima names
FUNCTION_PREFIX = "f_"    # every generic function becomes f_<name>


def _sanitize(name):
    """A valid Maxima identifier tail for any SymPy name (letters, digits, _; others as _xHH_)."""
    out = []
    for ch in name:
        if ch.isascii() and (ch.isalnum() or ch == "_"):
            out.append(ch)
        else:
            out.append(f"_x{ord(ch):x}_")
    return "".join(out) or "_"


class NameTable:
    """SymPy symbols and generic functions <-> safe Maxima identifiers, one-to-one."""

    def __init__(self):
        self.symbols = {}     # SymPy Symbol (or Dummy) -> Maxima name
        self.functions = {}   # function name -> Maxima name
        self._used = {}       # Maxima name -> the object that has it

    def _unique(self, base, owner):
        name, k = base, 1
        while name in self._used and self._used[name] != owner:
            k += 1
            name = f"{base}_{k}"
        self._used[name] = owner
        return name

    def symbol(self, s):
        if s not in self.symbols:
            self.symbols[s] = self._unique(SYMBOL_PREFIX + _sanitize(s.name), ("symbol", s))
        return self.symbols[s]

    def function(self, name):
        if name not in self.functions:
            self.functions[name] = self._unique(FUNCTION_PREFIX + _sanitize(name), ("function", name))
        return self.functions[name]

    def reverse(self):
        back = {m: s.name for s, m in self.symbols.items()}
        back.update({m: n for n, m in self.functions.items()})
        return back

    def show(self, maxima_text):
        """Maxima output with the original names back, for reports only."""
        back = self.reverse()
        return re.sub(r"\b[vf]_[A-Za-z0-9_]+", lambda m: back.get(m.group(0), m.group(0)), maxima_text)


def _call(maxima_name, nargs=None):
    """A _print_ method for a SymPy function that is one Maxima function of the same arguments."""

    def method(self, expr):
        if nargs is not None and len(expr.args) not in nargs:
            raise MaximaTranslationError(f"{type(expr).__name__} with {len(expr.args)} arguments has no Maxima translation")
        return f"{maxima_name}({', '.join(self._print(a) for a in expr.args)})"

    method.__name__ = f"_print_{maxima_name}"
    return method


class MaximaPrinter(Printer):
    """SymPy (jet form) -> Maxima source text. Unknown nodes raise MaximaTranslationError."""

    printmethod = "_maxima"
    _default_settings = {"nouns": True}

    def __init__(self, names: NameTable | None = None, **settings):
        super().__init__(settings)
        self.names = names if names is not None else NameTable()

    # anything without its own method is refused
    def emptyPrinter(self, expr):
        raise MaximaTranslationError(f"no Maxima translation for {type(expr).__name__}: {expr}")

    def _print(self, expr, **kwargs):
        # A generic function named like a SymPy class (f = "Symbol") must not reach that class's method.
        if isinstance(expr, AppliedUndef):
            return self._print_AppliedUndef(expr)
        if isinstance(expr, (bool, int)) and not isinstance(expr, sp.Basic):
            return self._print(sp.sympify(expr))
        return super()._print(expr, **kwargs)

    def _wrap(self, expr):
        """The printed expr, in parentheses unless it is an atom that needs none."""
        text = self._print(expr)
        if isinstance(expr, (sp.Symbol, AppliedUndef, sp.NumberSymbol, sp.core.numbers.ImaginaryUnit)):
            return text
        if isinstance(expr, sp.Integer) and expr >= 0:
            return text
        if isinstance(expr, sp.Function) and not isinstance(expr, AppliedUndef):
            return text
        return f"({text})"

    # numbers and constants ----------------------------------------------------------------

    def _print_Integer(self, expr):
        return str(int(expr))

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}"

    def _print_Float(self, expr):
        # The exact binary value of the float, as a rational: nothing is rounded.
        r = sp.Rational(expr)
        return self._print(r) if r.q != 1 else str(r.p)

    def _print_Zero(self, expr):
        return "0"

    def _print_One(self, expr):
        return "1"

    def _print_NegativeOne(self, expr):
        return "-1"

    def _print_Half(self, expr):
        return "1/2"

    def _print_Pi(self, expr):
        return "%pi"

    def _print_Exp1(self, expr):
        return "%e"

    def _print_ImaginaryUnit(self, expr):
        return "%i"

    def _print_EulerGamma(self, expr):
        return "%gamma"

    def _print_GoldenRatio(self, expr):
        return "%phi"

    def _print_Catalan(self, expr):
        return "%catalan"

    def _print_Infinity(self, expr):
        return "inf"

    def _print_NegativeInfinity(self, expr):
        return "minf"

    def _print_BooleanTrue(self, expr):
        return "true"

    def _print_BooleanFalse(self, expr):
        return "false"

    # names ------------------------------------------------------------------------------

    def _print_Symbol(self, expr):
        return self.names.symbol(expr)

    _print_Dummy = _print_Symbol

    def _print_AppliedUndef(self, expr):
        name = self.names.function(expr.func.__name__)
        return f"{name}({', '.join(self._print(a) for a in expr.args)})"

    # arithmetic -------------------------------------------------------------------------

    def _print_Add(self, expr):
        # In SymPy's own order: as_ordered_terms() evaluates every constant term to a complex number,
        # which for a number-valued integral is a quadrature (seconds each) outside any budget.
        terms = list(expr.args)
        return " + ".join(self._wrap(t) for t in terms)

    def _print_Mul(self, expr):
        factors = expr.as_ordered_factors()
        if factors and factors[0] == -1:
            rest = sp.Mul(*factors[1:], evaluate=False) if len(factors) > 2 else factors[1]
            return f"-{self._wrap(rest)}"
        return "*".join(self._wrap(f) for f in factors)

    def _print_Pow(self, expr):
        base, exp = expr.args
        if base == sp.E:
            return f"exp({self._print(exp)})"
        if exp == sp.S.Half:
            return f"sqrt({self._print(base)})"
        return f"{self._wrap(base)}^{self._wrap(exp)}"

    def _print_exp(self, expr):
        return f"exp({self._print(expr.args[0])})"

    # elementary and special functions of the vocabulary -------------------------------------

    _print_log = _call("log", {1})
    _print_sin = _call("sin", {1})
    _print_cos = _call("cos", {1})
    _print_tan = _call("tan", {1})
    _print_cot = _call("cot", {1})
    _print_sec = _call("sec", {1})
    _print_csc = _call("csc", {1})
    _print_asin = _call("asin", {1})
    _print_acos = _call("acos", {1})
    _print_atan = _call("atan", {1})
    _print_acot = _call("acot", {1})
    _print_asec = _call("asec", {1})
    _print_acsc = _call("acsc", {1})
    _print_atan2 = _call("atan2", {2})
    _print_sinh = _call("sinh", {1})
    _print_cosh = _call("cosh", {1})
    _print_tanh = _call("tanh", {1})
    _print_coth = _call("coth", {1})
    _print_sech = _call("sech", {1})
    _print_csch = _call("csch", {1})
    _print_asinh = _call("asinh", {1})
    _print_acosh = _call("acosh", {1})
    _print_atanh = _call("atanh", {1})
    _print_acoth = _call("acoth", {1})
    _print_Abs = _call("abs", {1})
    _print_re = _call("realpart", {1})
    _print_im = _call("imagpart", {1})
    _print_conjugate = _call("conjugate", {1})
    _print_arg = _call("carg", {1})
    _print_gamma = _call("gamma", {1})
    _print_loggamma = _call("log_gamma", {1})
    _print_factorial = _call("factorial", {1})
    _print_binomial = _call("binomial", {2})
    _print_erf = _call("erf", {1})
    _print_erfc = _call("erfc", {1})
    _print_KroneckerDelta = _call("kron_delta", {2})

    def _print_sign(self, expr):
        # SymPy: sign(z) = z/|z| (0 at 0), also for complex z. Maxima's signum leaves complex
        # arguments unevaluated, so a symbol that is not known real gets the formula.
        (z,) = expr.args
        if z.is_real:
            return f"signum({self._print(z)})"
        return f"cc_sign({self._print(z)})"

    def _print_elliptic_k(self, expr):
        # SymPy's elliptic_k(m) takes the parameter m = k^2, as Maxima's elliptic_kc(m) does.
        return f"elliptic_kc({self._print(expr.args[0])})"

    def _print_elliptic_e(self, expr):
        if len(expr.args) == 1:  # complete: E(m)
            return f"elliptic_ec({self._print(expr.args[0])})"
        phi, m = expr.args       # incomplete: E(phi | m), the same convention in both
        return f"elliptic_e({self._print(phi)}, {self._print(m)})"

    def _print_elliptic_f(self, expr):
        phi, m = expr.args
        return f"elliptic_f({self._print(phi)}, {self._print(m)})"

    def _print_LeviCivita(self, expr):
        # SymPy's value for integer arguments: prod_{i<j} (a_j - a_i) / (j - i).
        args = expr.args
        n = len(args)
        factors = [f"(({self._print(args[j])}) - ({self._print(args[i])}))/{j - i}"
                   for i in range(n) for j in range(i + 1, n)]
        return "(" + "*".join(factors) + ")" if factors else "1"

    def _print_Heaviside(self, expr):
        if len(expr.args) == 2 and expr.args[1] != sp.S.Half:
            raise MaximaTranslationError(f"Heaviside with H(0) = {expr.args[1]} has no Maxima translation")
        return f"unit_step({self._print(expr.args[0])})"

    def _print_Max(self, expr):
        return f"max({', '.join(self._print(a) for a in expr.args)})"

    def _print_Min(self, expr):
        return f"min({', '.join(self._print(a) for a in expr.args)})"

    # calculus ---------------------------------------------------------------------------

    def _print_Derivative(self, expr):
        spec = []
        for v, n in expr.variable_count:
            if not isinstance(v, sp.Symbol):
                raise MaximaTranslationError(f"derivative with respect to {v}, which is not a symbol")
            spec.append(f"{self._print(v)}, {int(n)}")
        return f"diff({self._print(expr.expr)}, {', '.join(spec)})"

    def _print_Subs(self, expr):
        inner, variables, points = expr.args
        eqs = ", ".join(f"{self._print(v)} = {self._print(p)}" for v, p in zip(variables, points))
        return f"at({self._print(inner)}, [{eqs}])"

    def _quote(self, name):
        return f"'{name}" if self._settings["nouns"] else name

    def _print_Integral(self, expr):
        body = self._print(expr.function)
        for limit in expr.limits:
            if len(limit) == 1:
                body = f"{self._quote('integrate')}({body}, {self._print(limit[0])})"
            elif len(limit) == 3:
                x, a, b = limit
                body = f"{self._quote('integrate')}({body}, {self._print(x)}, {self._print(a)}, {self._print(b)})"
            else:
                raise MaximaTranslationError(f"integral limit {limit} has no Maxima translation")
        return body

    def _print_Sum(self, expr):
        body = self._print(expr.function)
        for limit in expr.limits:
            if len(limit) != 3:
                raise MaximaTranslationError(f"sum limit {limit} has no Maxima translation")
            n, a, b = limit
            body = f"{self._quote('sum')}({body}, {self._print(n)}, {self._print(a)}, {self._print(b)})"
        return body

    def _print_Product(self, expr):
        body = self._print(expr.function)
        for n, a, b in expr.limits:
            body = f"{self._quote('product')}({body}, {self._print(n)}, {self._print(a)}, {self._print(b)})"
        return body

    def _print_Limit(self, expr):
        e, z, z0, direction = expr.args
        head = f"{self._quote('cc_limit')}({self._print(e)}, {self._print(z)}, {self._print(z0)}"  # see prelude.mac
        if z0 in (sp.oo, -sp.oo) or str(direction) == "+-":
            return head + ")"
        return head + (", plus)" if str(direction) == "+" else ", minus)")

    # relations (for `where` conditions) -----------------------------------------------------

    def _relation(self, expr, op):
        return f"{self._wrap(expr.lhs)} {op} {self._wrap(expr.rhs)}"

    def _print_StrictGreaterThan(self, expr):
        return self._relation(expr, ">")

    def _print_GreaterThan(self, expr):
        return self._relation(expr, ">=")

    def _print_StrictLessThan(self, expr):
        return self._relation(expr, "<")

    def _print_LessThan(self, expr):
        return self._relation(expr, "<=")

    def _print_Equality(self, expr):
        return f"equal({self._print(expr.lhs)}, {self._print(expr.rhs)})"

    def _print_Unequality(self, expr):
        return f"notequal({self._print(expr.lhs)}, {self._print(expr.rhs)})"

    # explicitly refused (so the reason is clear) ----------------------------------------------

    def _print_MatrixBase(self, expr):
        raise MaximaTranslationError("matrices are compared entry by entry; translate the entries")

    def _print_NaN(self, expr):
        raise MaximaTranslationError("nan has no Maxima translation")

    def _print_MatrixExpEntry(self, expr):  # matrixexp (linearalgebra) gives unusable radicals beyond 2x2
        raise MaximaTranslationError("the exponential of a matrix has no reliable Maxima translation")

    def _print_ComplexInfinity(self, expr):
        raise MaximaTranslationError("zoo (complex infinity) has no faithful Maxima translation")


def to_maxima(expr, names: NameTable | None = None, *, nouns=True) -> str:
    """Maxima source for a SymPy expression (integrals, sums and limits as nouns unless nouns=False)."""
    if isinstance(expr, sp.MatrixBase):
        raise MaximaTranslationError("matrices are compared entry by entry; translate the entries")
    return MaximaPrinter(names, nouns=nouns).doprint(sp.sympify(expr))




def _symbols_of(expr):
    found = set(expr.free_symbols)
    for node in sp.preorder_traversal(expr):  # bound variables get their own declarations too
        if isinstance(node, (sp.Integral, sp.Sum, sp.Product)):
            for limit in node.limits:
                found.add(limit[0])
    return {s for s in found if isinstance(s, sp.Symbol)}


def assumption_code(exprs, conditions=(), names: NameTable | None = None):
    """Maxima statements declaring what SymPy knows of each symbol, plus `where` conditions.

    Returns a list of statements; each is run under errcatch, so one that Maxima
    refuses (an inconsistent or unsupported fact) costs itself only.
    """
    names = names if names is not None else NameTable()
    printer = MaximaPrinter(names)
    symbols = set()
    for e in exprs:
        symbols |= _symbols_of(sp.sympify(e))
    for c in conditions:
        if isinstance(c, sp.Basic):
            symbols |= _symbols_of(c)
    out = []
    for s in sorted(symbols, key=lambda s: (s.name, str(type(s)))):
        m = names.symbol(s)
        if s.is_integer:
            out.append(f"declare({m}, integer)")
        elif s.is_real:
            out.append(f"declare({m}, real)")
        else:
            out.append(f"declare({m}, complex)")
        if s.is_positive:
            out.append(f"assume({m} > 0)")
        elif s.is_negative:
            out.append(f"assume({m} < 0)")
        elif s.is_nonnegative:
            out.append(f"assume({m} >= 0)")
        elif s.is_nonpositive:
            out.append(f"assume({m} <= 0)")
        elif s.is_nonzero and s.is_real:
            out.append(f"assume(notequal({m}, 0))")
    out.extend(_function_code(exprs, names))
    for c in conditions:
        out.extend(_condition_code(c, printer))
    return out


def _function_code(exprs, names):
    """declare(f, complex) for each generic function not known real: Maxima's strategies that assume
    real values (factor-real) then leave it, and its derivatives, alone."""
    complex_names = set()
    for e in exprs:
        complex_names |= {node.func.__name__ for node in sp.preorder_traversal(sp.sympify(e))
                          if isinstance(node, AppliedUndef) and not node.is_real}
    return [f"declare({names.function(name)}, complex)" for name in sorted(complex_names)]


def _condition_code(condition, printer):
    if isinstance(condition, sp.And):
        return [code for arg in condition.args for code in _condition_code(arg, printer)]
    if isinstance(condition, (sp.StrictGreaterThan, sp.GreaterThan, sp.StrictLessThan, sp.LessThan, sp.Unequality)):
        if isinstance(condition, sp.Unequality) and not (condition.lhs.is_real and condition.rhs.is_real):
            return []
        try:
            return [f"assume({printer.doprint(condition)})"]
        except MaximaTranslationError:
            return []
    return []  # Or, Not, Eq: a sampling filter only
