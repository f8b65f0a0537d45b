"""LaTeX input: a formula such as \\frac{1}{2} m \\dot{x}^2 -> the Python `ast` tree of m*x_dot**2/2.

The formula is parsed by the lark grammar `latex.lark` (LALR: one tree or an error, never a guess) and its
tree is translated node by node into the `ast` expression that the whitelist parser visits, so that LaTeX
gets every check SymPy syntax gets (declared names, the vocabulary, the size bounds). This module builds no
SymPy object and evaluates nothing. Names: a digit subscript joins the name (m_1 is m1, \\theta_{12}
theta12), any other subscript is kept after an underscore (p_x is p_x); \\dot, \\ddot and \\dddot add
_dot, _ddot, _dddot after the subscript (\\ddot{\\theta}_1 and \\ddot{\\theta_1} are theta1_ddot).
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import lark

from harness.language.errors import SpecError, cut, printable

MAX_DEPTH = 60  # nesting of groups ({...}, (...), \frac, ...): the whitelist parser's visitor recurses
MAX_DIGITS = 4000  # Python's int() reads at most 4300 digits; the whitelist parser's own bound is lower still
SHOWN = 120     # characters of the formula quoted in an error
HINT = "LaTeX input: see the README's section 'LaTeX input' for the notation"
FUNCTIONS = {"arcsin": "asin", "arccos": "acos", "arctan": "atan", "ln": "log"}  # else the name itself
GREEK = {"varepsilon": "epsilon", "vartheta": "theta", "varrho": "rho", "varphi": "phi"}  # one name each
# e and i, unless the claim declares them: exp(1) and sqrt(-1), which no declared E or I can shadow
CONSTANT_LETTERS = {"e": lambda: _call("exp", ast.Constant(value=1)),
                    "i": lambda: _call("sqrt", ast.Constant(value=-1))}
ACCENTS = {"dot": "_dot", "ddot": "_ddot", "dddot": "_dddot"}
TENSORS = {"epsilon": "eps", "delta": "delta"}  # the Levi-Civita symbol and Kronecker's delta, of tensor indices
HEADS = ("FUNC", "SUM", "INT", "LIM")
BINARY = {"add": ast.Add, "sub": ast.Sub, "mul": ast.Mult, "div": ast.Div}


@functools.lru_cache(maxsize=1)
def _grammar():  # cache=True: lark keeps its LALR tables in a temporary file, so only a first process builds them
    text = Path(__file__).with_name("latex.lark").read_text(encoding="utf-8")
    return lark.Lark(text, parser="lalr", propagate_positions=True, maybe_placeholders=False, cache=True)


def translate(text, is_declared, is_function):
    """The `ast` trees of a formula: [expr], or [lhs, rhs] for 'lhs = rhs'. is_declared(name) and
    is_function(name) say what the claim's context knows: f(x) is a call only for a declared function
    (else a product), and e is Euler's number only when no e is declared."""
    if not isinstance(text, str) or not text.strip():
        raise SpecError(f"'tex' must be a non-empty string, got {text!r}", hint=HINT)
    tree = _parsed(text)
    try:
        return [_Translator(text, is_declared, is_function).expr(side) for side in tree.children]
    except RecursionError:  # MAX_DEPTH counts groups; this catches any other nesting (\dot{\dot{...}})
        raise SpecError(_located(text, None, "nested too deeply"), hint=HINT) from None


@functools.lru_cache(maxsize=4096)
def _parsed(text):
    """The parse tree of a formula, kept for the vacuity lint, which reads it again (translating keeps it)."""
    try:
        return _grammar().parse(text)
    except lark.exceptions.UnexpectedInput as exc:
        ended = isinstance(exc, lark.exceptions.UnexpectedEOF) or getattr(getattr(exc, "token", None), "type", "") == "$END"
        raise SpecError(_located(text, len(text) + 1 if ended else exc.column, _unexpected(text, exc, ended)),
                        hint=HINT) from None


def _located(text, column, problem):
    """The message of an error at a column (1-based) of the formula, quoting the formula, cut."""
    where = ""
    if isinstance(column, int) and column > 0:  # the quoted formula may be cut there: show that place too
        where = f" at column {column} (at {_quoted(text[column - 1:column + 19])})" if column <= len(text) else " at its end"
    return f"cannot read the LaTeX {_quoted(cut(text, SHOWN))}{where}: {problem}"


def _quoted(text):
    """LaTeX in quotes as written (repr would double every backslash), control characters escaped."""
    return "'" + printable(text, keep="") + "'"


def _unexpected(text, exc, ended):
    if isinstance(exc, lark.exceptions.UnexpectedCharacters):
        rest = text[exc.pos_in_stream:]
        command = rest[:1] + "".join(c for c in _letters(rest[1:]))
        if rest.startswith("\\") and len(command) > 1:
            return f"unknown control sequence {command}"
        return f"unexpected character {rest[:1]!r}"
    if ended:
        return "the formula ends too early (an unclosed brace or a missing operand?)"
    return f"unexpected {str(exc.token)!r}"


def _letters(text):
    for char in text[:40]:
        if not char.isalpha():
            return
        yield char


def _name(identifier):
    return ast.Name(id=identifier, ctx=ast.Load())


def _call(function, *args):
    return ast.Call(func=_name(function), args=list(args), keywords=[])


def _binop(left, op, right):
    return ast.BinOp(left=left, op=op, right=right)


def _product(factors):
    return functools.reduce(lambda a, b: _binop(a, ast.Mult(), b), factors)


def _is_token(node, *types):
    return isinstance(node, lark.Token) and node.type in types


class _Translator:
    """One formula's lark tree -> ast, with the column of every refusal."""

    def __init__(self, text, is_declared, is_function):
        self.text, self.is_declared, self.is_function = text, is_declared, is_function
        self.depth = 0

    def fail(self, node, problem):
        column = getattr(node, "column", None) or getattr(getattr(node, "meta", None), "column", None)
        raise SpecError(_located(self.text, column, problem), hint=HINT)

    # expressions ---------------------------------------------------------------

    def expr(self, tree):
        self.depth += 1
        if self.depth > MAX_DEPTH:
            self.fail(tree, f"nested more than {MAX_DEPTH} levels deep")
        try:
            return self._expr(tree)
        finally:
            self.depth -= 1

    def _expr(self, tree):
        if tree.data == "implicit":
            return self.sequence(tree.children)
        if tree.data == "neg":
            return ast.UnaryOp(op=ast.USub(), operand=self.expr(tree.children[0]))
        spine = []  # a + b + c is left-recursive: walked in a loop, so a long sum is not deep nesting
        while isinstance(tree, lark.Tree) and tree.data in BINARY:
            spine.append(tree)
            tree = tree.children[0]
        value = self.expr(tree)
        for node in reversed(spine):
            value = _binop(value, BINARY[node.data](), self.expr(node.children[-1]))
        return value

    def sequence(self, elements):
        """An implicit product. A function's argument is, in parentheses, the group right after it; else see
        argument_end. A sum, a limit and d/dt take the rest of the product; an integral runs to its dx."""
        factors, i = [], 0
        while i < len(elements):
            element, head = elements[i], self.head(elements[i])
            after = elements[i + 1] if i + 1 < len(elements) else None
            if head is None:
                if self.call_of(element, after):
                    factors.append(_call(self.plain_name(element), *self.arguments(after.children[0])))
                    i += 2
                else:
                    factors.append(self.factor(element))
                    i += 1
                continue
            if head == "INT":
                factor, i = self.integral(elements, i)
            elif head == "FUNC" and after is not None and self.is_paren(after, scripted=True):
                self.fail(after, f"{element.children[0]}(x)^n is ambiguous: write {element.children[0]}^n(x) "
                                 f"or {element.children[0]}(x^n)")
            elif head == "FUNC" and after is not None and self.is_paren(after):
                factor, i = self.function(element, self.arguments(after.children[0], 1)[0]), i + 2
            else:
                end = self.argument_end(elements, i + 1) if head == "FUNC" else len(elements)
                if end == i + 1:
                    self.fail(element, "a function or operator without its argument")
                factor, i = self.apply(element, head, self.sequence(elements[i + 1:end])), end
            factors.append(factor)
        return _product(factors)

    def argument_end(self, elements, start):
        """Where an unbraced argument ends: at the next function or operator, or at a fraction or a root past
        its first element (\\sin\\frac{x}{2} is sin(x/2), \\cos\\theta\\frac{a}{b} is cos(theta) a/b)."""
        end = start
        while end < len(elements) and self.head(elements[end]) is None and not (
                end > start and isinstance(elements[end].children[0], lark.Tree)
                and elements[end].children[0].data in ("frac", "sqrt", "root")):
            end += 1
        return end

    def head(self, element):
        """FUNC, SUM, INT, LIM, or OPERATOR (d/dt, a partial derivative) for an element that takes the
        elements after it as its argument; None for a factor."""
        core = element.children[0]
        if _is_token(core, *HEADS):
            return core.type
        if isinstance(core, lark.Tree) and core.data == "frac" and self.derivative(core, operator=True):
            return "OPERATOR"
        return None

    def apply(self, element, head, argument):
        if head == "FUNC":
            return self.function(element, argument)
        if head == "OPERATOR":
            return self.derivative(element.children[0], operator=True)(argument)
        scripts = self.scripts(element)
        if head == "SUM":
            variable, low = self.binding(scripts.get("sub"), element, "=", r"\sum_{n=1}^{N}")
            if "sup" not in scripts:
                self.fail(element, r"a sum needs its upper limit: \sum_{n=1}^{N}")
            return _call("Sum", argument, ast.Tuple(elts=[variable, low, self.script(scripts["sup"])], ctx=ast.Load()))
        variable, point = self.binding(scripts.get("sub"), element, "TO", r"\lim_{x \to 0}")
        return _call("limit", argument, variable, point)

    def binding(self, sub, element, relation, usage):
        """(variable, value) of a subscript such as n=1 or x \\to 0."""
        if not (isinstance(sub, lark.Tree) and sub.data == "relation" and len(sub.children) >= 2
                and (relation == "=" or _is_token(sub.children[1], "TO"))):
            self.fail(element, f"expected a subscript like {usage}")
        variable = self.expr(sub.children[0])
        if not isinstance(variable, ast.Name):
            self.fail(element, f"the variable of {usage} must be a name")
        return variable, self.expr(sub.children[-1])

    def function(self, element, argument):
        core, scripts = element.children[0], self.scripts(element)
        if "sub" in scripts:
            self.fail(element, f"{core} takes no subscript")
        name = core[1:]
        result = _call(FUNCTIONS.get(name, name), argument)
        if "sup" in scripts:
            power = self.script(scripts["sup"])
            if isinstance(power, ast.UnaryOp):
                self.fail(element, f"{core}^{{-n}} is ambiguous (an inverse or a reciprocal): write the inverse "
                                   f"function, or 1/{core}")
            result = _binop(result, ast.Pow(), power)
        return result

    def integral(self, elements, i):
        """\\int_a^b f\\,dx: (the integral, the index after dx). Without limits, integrate(f, x)."""
        element, end, inner = elements[i], None, 0
        for j in range(i + 1, len(elements) - 1):  # the dx of each inner integral comes first
            if self.head(elements[j]) == "INT":
                inner += 1
            elif self.is_letter(elements[j], "d") and self.plain_name(elements[j + 1]):
                if not inner:
                    end = j
                    break
                inner -= 1
        if end is None or end == i + 1:
            self.fail(element, r"an integral needs its integrand and its dx: \int_a^b f\,dx")
        body, variable = self.sequence(elements[i + 1:end]), _name(self.plain_name(elements[end + 1]))
        scripts = self.scripts(element)
        if not scripts:
            return _call("integrate", body, variable), end + 2
        if set(scripts) != {"sub", "sup"}:
            self.fail(element, r"an integral has both limits or none: \int_a^b")
        limits = [variable, self.script(scripts["sub"]), self.script(scripts["sup"])]
        return _call("integrate", body, ast.Tuple(elts=limits, ctx=ast.Load())), end + 2

    # factors -------------------------------------------------------------------

    def factor(self, element):
        """One element: its core, raised to its superscript; a subscript belongs to a name."""
        core, scripts = element.children[0], self.scripts(element)
        name = self.plain_name(element, powered=True)
        tensor = self.tensor(element, name)
        if tensor is not None:
            value = tensor
        elif name in CONSTANT_LETTERS and not self.is_declared(name):
            value = CONSTANT_LETTERS[name]()
        elif name is not None:
            value = _name(name)
        elif "sub" in scripts:
            self.fail(element, "only a name takes a subscript")
        else:
            value = self.core(core)
        if "sup" in scripts:
            value = _binop(value, ast.Pow(), self.script(scripts["sup"]))
        return value

    def tensor(self, element, name):
        """eps(i, j, k) for \\varepsilon_{ijk}, delta(i, j) for \\delta_{ij}: the Greek letter with a subscript of
        two or more declared one-letter names (a claim's tensor indices), unless the whole name is declared."""
        core, scripts = element.children[0], self.scripts(element)
        if not _is_token(core, "GREEK") or GREEK.get(core[1:], core[1:]) not in TENSORS or "sub" not in scripts:
            return None
        indices = self.subscript(scripts["sub"]).removeprefix("_")
        if len(indices) < 2 or not all(self.is_declared(i) for i in indices) or self.is_declared(name):
            return None
        return _call(TENSORS[GREEK.get(core[1:], core[1:])], *map(_name, indices))

    def core(self, core):
        if isinstance(core, lark.Token):
            if core.type == "NUMBER":
                return self.number(core)
            if core.type == "INFTY":
                return _name("oo")
            self.fail(core, f"{core} needs an argument")
        rule = core.data
        if rule == "group":  # {x}, [x], \left[ x \right]
            return self.expr(next(c for c in core.children if isinstance(c, lark.Tree)))
        if rule == "paren":
            return self.arguments(core, 1)[0]
        if rule == "abs":
            return _call("Abs", self.expr(core.children[1]))
        if rule == "poisson":
            return _call("PB", self.expr(core.children[1]), self.expr(core.children[2]))
        if rule == "sqrt":
            return _call("sqrt", self.expr(core.children[1]))
        if rule == "root":
            index = _binop(ast.Constant(value=1), ast.Div(), self.expr(core.children[1]))
            return _binop(self.expr(core.children[2]), ast.Pow(), index)
        if rule == "frac":
            derivative = self.derivative(core, operator=False)
            if derivative is not None:
                return derivative
            return _binop(self.expr(core.children[1]), ast.Div(), self.expr(core.children[2]))
        if rule == "matrix":
            return self.matrix(core)
        self.fail(core, "a name is expected here")  # accent and word cores that are not names

    def number(self, token):
        """An integer, or a decimal kept exact (9.8 is 98/10), as SymPy syntax does."""
        whole, _, decimals = str(token).partition(".")
        if len(whole + decimals) > MAX_DIGITS:
            self.fail(token, f"a number of more than {MAX_DIGITS} digits is too large")
        if not decimals:
            return ast.Constant(value=int(whole))
        return _binop(ast.Constant(value=int(whole + decimals)), ast.Div(), ast.Constant(value=10 ** len(decimals)))

    def matrix(self, core):
        begin, rows, end = core.children
        if begin.split("{")[1] != end.split("{")[1]:
            self.fail(end, f"{end} closes {begin}")
        cells = [[self.expr(cell) for cell in row.children] for row in rows.children if isinstance(row, lark.Tree)]
        return _call("Matrix", ast.List(elts=[ast.List(elts=row, ctx=ast.Load()) for row in cells], ctx=ast.Load()))

    def arguments(self, paren, count=None):
        """The expressions inside a parenthesized group (a paren core): (x), or f's (x, y)."""
        args = next(c for c in paren.children if isinstance(c, lark.Tree))
        if count is not None and len(args.children) != count:
            self.fail(paren, "a list in parentheses is only the arguments of a declared function")
        return [self.expr(arg) for arg in args.children]

    def is_paren(self, element, scripted=False):
        """A parenthesized group: bare, or (scripted) with a script, as in (x)^2."""
        core = element.children[0]
        return isinstance(core, lark.Tree) and core.data == "paren" and (len(element.children) > 1) == scripted

    def call_of(self, element, after):
        """f(x, y) is a call when f is a declared function (not a product f*(x, y))."""
        name = self.plain_name(element)
        return after is not None and name is not None and self.is_paren(after) and self.is_function(name)

    # names and scripts ---------------------------------------------------------

    def scripts(self, element):
        """{'sub': ..., 'sup': ...} of an element; at most one of each."""
        found = {}
        for script in element.children[1:]:
            if script.data in found:
                self.fail(script, f"two {'subscripts' if script.data == 'sub' else 'superscripts'} on one element")
            found[script.data] = script.children[0]
        return found

    def script(self, sarg):
        """A superscript (or a limit) as an expression: x^2, x^{n+1}; x^23 would mean x^2 3, so it is refused."""
        if isinstance(sarg, lark.Token):
            if sarg.type == "NUMBER" and len(sarg) > 1:
                self.fail(sarg, f"write ^{{{sarg}}} or _{{{sarg}}}: an unbraced script is one character")
            return self.factor(lark.Tree("element", [sarg]))
        if len(sarg.children) != 1:
            self.fail(sarg, "a relation (=, \\to) is only allowed under \\sum and \\lim")
        return self.expr(sarg.children[0])

    def is_letter(self, element, letter):
        core = element.children[0]
        return len(element.children) == 1 and _is_token(core, "LETTER") and core == letter

    def plain_name(self, element, powered=False):
        """The identifier an element names (m_1 -> m1, p_x -> p_x, \\dot{x}_1 -> x1_dot), or None."""
        if not isinstance(element, lark.Tree) or element.data != "element":
            return None
        core, scripts = element.children[0], self.scripts(element)
        if "sup" in scripts and not powered:
            return None
        suffix = ""
        if isinstance(core, lark.Tree) and core.data == "accent":
            suffix, core = ACCENTS[core.children[0][1:]], core.children[1]
            if isinstance(core, lark.Tree):  # \dot{...}: one name inside
                inner = core.children if core.data == "implicit" else []
                name = self.plain_name(inner[0]) if len(inner) == 1 else None
                if name is None:
                    self.fail(element, "\\dot, \\ddot and \\dddot apply to a name")
                if "sub" in scripts and "sub" in self.scripts(inner[0]):
                    self.fail(element, "two subscripts on one name")
                return name + self.subscript(scripts.get("sub")) + suffix
        base = self.base_name(core, bare="sub" not in scripts and not suffix)
        return None if base is None else base + self.subscript(scripts.get("sub")) + suffix

    def base_name(self, core, bare):
        if _is_token(core, "LETTER"):
            return self.letter(core, bare)
        if _is_token(core, "GREEK", "NAMED"):
            return GREEK.get(core[1:], core[1:])
        if isinstance(core, lark.Tree) and core.data == "word":
            word = "".join(map(str, core.children[1:]))
            if not word.isalnum() or not word[0].isalpha():
                self.fail(core, f"\\mathrm{{{word}}} is not a name")
            return word
        return None

    def letter(self, token, bare):
        """A letter's name; E and I are names in LaTeX, never SymPy syntax's constants E and I."""
        name = str(token)
        if bare and name in ("E", "I") and not self.is_declared(name):
            self.fail(token, f"undeclared name {name!r} (in LaTeX, Euler's number is e and the imaginary unit i)")
        return name

    def subscript(self, sarg):
        """'' for none; digits join the name (m_1 -> m1); anything else follows an underscore (p_x)."""
        if sarg is None:
            return ""
        if isinstance(sarg, lark.Token):
            parts = [sarg]
            if sarg.type == "NUMBER" and len(sarg) > 1:
                self.fail(sarg, f"write _{{{sarg}}}: an unbraced subscript is one character")
        else:
            implicit = sarg.children[0] if len(sarg.children) == 1 else None
            elements = implicit.children if isinstance(implicit, lark.Tree) and implicit.data == "implicit" else []
            parts = [e.children[0] for e in elements if len(e.children) == 1]
            if not elements or len(parts) != len(elements):
                self.fail(sarg, "a subscript of a name is letters and digits, such as m_1, p_x or x_{cm}")
        if not all(_is_token(p, "LETTER", "NUMBER", "GREEK") and "." not in p for p in parts):
            self.fail(sarg, "a subscript of a name is letters and digits, such as m_1, p_x or x_{cm}")
        text = "".join(GREEK.get(p[1:], p[1:]) if p.type == "GREEK" else str(p) for p in parts)
        return text if text.isdigit() else "_" + text

    # derivatives ---------------------------------------------------------------

    def derivative(self, frac, operator):
        """\\frac{d}{dt} (an operator: a function of its argument's ast), \\frac{dx}{dt} = Dt(x),
        \\frac{d f}{d x} = diff(f, x), \\frac{\\partial^2 f}{\\partial x \\partial y} = diff(f, x, y);
        None for a fraction that is not one (operator: None unless the numerator is a bare d)."""
        numerator, denominator = frac.children[1], frac.children[2]
        top = numerator.children if numerator.data == "implicit" else []
        if not top or self.differential(top[0]) is None or (len(top) == 1) != operator:
            return None
        kind, order = self.differential(top[0])
        variables = self.variables(denominator, kind)
        if variables is None:
            return None
        if sum(n for _, n in variables) != order:
            self.fail(frac, f"the order of the numerator ({order}) is not that of the denominator")

        def build(f):
            if kind == "d" and variables[0][0] == "t":
                for _ in range(order):
                    f = _call("Dt", f)
                return f
            args = [f]
            for name, n in variables:
                args += [_name(name)] + ([ast.Constant(value=n)] if n > 1 else [])
            return _call("diff", *args)
        return build if operator else build(self.sequence(top[1:]))

    def differential(self, element):
        """('d' or 'partial', order) for d, d^2, \\partial, \\partial^2; else None."""
        core, scripts = element.children[0], self.scripts(element)
        if "sub" in scripts or not (self.is_letter(lark.Tree("element", [core]), "d") or _is_token(core, "PARTIAL")):
            return None
        order = scripts.get("sup", "1")
        if not (_is_token(order, "NUMBER") and order.isdigit() and 1 <= int(order) <= 9) and order != "1":
            self.fail(element, "the order of a derivative is a digit: d^2, \\partial^2")
        return ("partial" if _is_token(core, "PARTIAL") else "d"), int(order)

    def variables(self, denominator, kind):
        """[(name, order)] of a denominator such as dt, dt^2, \\partial x \\partial y; None if it is not one."""
        elements = denominator.children if denominator.data == "implicit" else []
        if not elements or len(elements) % 2:
            return None
        found = []
        for mark, variable in zip(elements[::2], elements[1::2]):
            if self.differential(mark) != (kind, 1):
                return None
            name = self.plain_name(variable)
            power = self.scripts(variable).get("sup", "1")
            if name is None and self.plain_name(variable, powered=True) is not None:
                name = self.plain_name(lark.Tree("element", [variable.children[0]]
                                                 + [s for s in variable.children[1:] if s.data == "sub"]))
            if name is None or not (_is_token(power, "NUMBER") or power == "1") or not str(power).isdigit():
                return None
            found.append((name, int(power)))
        if kind == "d" and len(found) != 1:
            return None
        return found
