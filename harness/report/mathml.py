"""The math of a claim as written, in presentation MathML, for the HTML report.

`claim_math(claim)` gives the claim's expression fields, in the order of the kind's fields, then one entry
per `given` definition (name = its expression) and one for `where`: entries {"field", "label", "index",
"key", "mathml"} ("text" instead of "mathml" for a formula too large to typeset or that cannot be printed).
It follows the shape of each parsed field (expression, matrix, list, mapping, equations), never the kind's
name; an `lhs` and an `rhs` are one equation lhs = rhs.

Nothing is evaluated: the spec's text is parsed by Python's `ast`, as harness/language/parser.py parses it
(LaTeX is translated into the same `ast` by harness/language/latex.py), and each node is printed by a
`_print_<Node>` method of `WrittenPrinter`: EL(L, theta1) is shown as written, with L as a given, not the
chain rule it expands to. Names print as SymPy prints symbols (theta1 as θ₁), a coordinate's x_dot, x_ddot
with dots (ẋ, ẍ). The output is ASCII with numeric character references: well-formed XML, for HTML as is.
"""

from __future__ import annotations

import ast
import copy
import xml.etree.ElementTree as ET

import sympy as sp
from sympy.printing.conventions import split_super_sub
from sympy.printing.mathml import MathMLPresentationPrinter

from harness.language import latex, vocabulary
from harness.language.fields import written
from harness.language.parser import EQUALS

MAX_MATHML = 40_000  # characters of MathML per entry; beyond that the entry is plain text
MAX_TEXT = 2_000     # characters of the plain-text fallback
MATHML_NS = "http://www.w3.org/1998/Math/MathML"
DOTS = {1: "\u02d9", 2: "\u00a8", 3: "\u20db"}  # ˙ ¨ ⃛
MINUS, TIMES, PARTIAL = "\u2212", "\u00b7", "\u2202"
CONSTANTS = {"pi": "\u03c0", "E": "e", "I": "i", "oo": "\u221e"}  # unless a claim declares the name
# Vocabulary functions printed under their usual name (any other call prints the name as written).
KNOWN_FUNCTIONS = {"asin": "arcsin", "acos": "arccos", "atan": "arctan", "asinh": "arsinh", "acosh": "arcosh",
                   "atanh": "artanh"}
RELATIONS = {ast.Lt: "<", ast.LtE: "\u2264", ast.Gt: ">", ast.GtE: "\u2265", ast.Eq: "=", ast.NotEq: "\u2260"}
# Binding strength, for parentheses: a sum inside a product is parenthesised, a product inside a sum not.
OR, AND, NOT, RELATION, ADDITION, PRODUCT, SIGN, POWER, ATOM = 10, 11, 12, 15, 20, 30, 35, 40, 100
# Calls printed as operators: a big operator takes what follows it (Σ f g), so it binds as a sum does.
OPERATOR_FORMS = {"diff": PRODUCT, "Dt": PRODUCT, "subs": PRODUCT, "integrate": ADDITION, "Sum": ADDITION,
                  "limit": ADDITION}


def _element(tag, *children, text=None, **attributes):
    element = ET.Element(tag, attributes)
    element.text = text
    element.extend(children)
    return element


def _mo(text):
    return _element("mo", text=text)


def _row(*children):
    return _element("mrow", *children)


def _fenced(*children, open="(", close=")"):
    return _row(_mo(open), *children, _mo(close))


def _joined(elements, separator=","):
    """The elements in a row, with an operator between each two."""
    pieces = []
    for element in elements:
        if pieces:
            pieces.append(_mo(separator))
        pieces.append(element)
    return _row(*pieces)


class Names:
    """How the names of one claim print: its problem's symbols (coordinates' derivatives dotted), its own
    names (given definitions, indices), the vocabulary's constants."""

    def __init__(self, claim):
        self.table = claim.problem.table
        self.local = set(claim.names) | set(claim.raw.get("given") or {})
        self.jet = {s: (base.name, order) for s, (base, order) in self.table.jet.items() if order in DOTS}
        self.printer = MathMLPresentationPrinter()
        self.cache = {}

    def declared(self, name):
        return name in self.local or self.table.lookup(name) is not None

    def is_function(self, name):
        return (name in self.table.functions or name in vocabulary.FUNCTIONS) and name not in self.local

    def element(self, name):
        if name not in self.cache:
            symbol = self.table.symbol_named(name) if name not in self.local else None
            if symbol in self.jet:
                self.cache[name] = self._dotted(*self.jet[symbol])
            elif symbol is None and name in CONSTANTS and not self.declared(name):
                self.cache[name] = _element("mi", text=CONSTANTS[name])
            else:
                self.cache[name] = self._symbol(name)
        return copy.deepcopy(self.cache[name])  # an element has one parent

    def _symbol(self, name):
        return ET.fromstring(self.printer.doprint(sp.Symbol(name)))

    def _dotted(self, name, order):
        """x with `order` dots over it; x1 -> ẋ_1, p_phi -> ṗ_φ."""
        base, _, sub = split_super_sub(name)
        over = _element("mover", self._symbol(base), _mo(DOTS[order]))  # no accent: the dot sits on the letter
        return _element("msub", over, self._symbol("_".join(sub))) if sub else over

    def trees(self, value):
        """The ast trees of an expression as the spec writes it: [expr], or [lhs, rhs] for an equation."""
        if isinstance(value, dict):
            return latex.translate(value.get("tex"), self.declared, self.is_function)
        if isinstance(value, bool):
            raise ValueError(f"not an expression: {value!r}")
        if isinstance(value, (int, float)):
            return [ast.Constant(value=value)]
        if isinstance(value, list):  # YAML rows of a matrix, or a column
            return [ast.List(elts=[self.tree(item) for item in value], ctx=ast.Load())]
        return [ast.parse(EQUALS.sub("==", str(value).strip()), mode="eval").body]

    def tree(self, value):
        [tree] = self.trees(value)
        return tree

    def equation(self, value):
        """The trees (lhs, rhs) of an equation 'lhs = rhs'; a bare expression means expr = 0."""
        trees = self.trees(value)
        if len(trees) == 1 and isinstance(trees[0], ast.Compare) and isinstance(trees[0].ops[0], ast.Eq):
            trees = [trees[0].left, trees[0].comparators[0]]
        return trees if len(trees) == 2 else [trees[0], ast.Constant(value=0)]


def precedence(node):
    if isinstance(node, ast.BinOp):
        return ADDITION if isinstance(node.op, (ast.Add, ast.Sub)) else POWER if isinstance(node.op, ast.Pow) else PRODUCT
    if isinstance(node, ast.UnaryOp):
        return NOT if isinstance(node.op, ast.Not) else SIGN
    if isinstance(node, ast.Compare):
        return RELATION
    if isinstance(node, ast.BoolOp):
        return AND if isinstance(node.op, ast.And) else OR
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in OPERATOR_FORMS:
        return OPERATOR_FORMS[node.func.id]
    return ATOM


def _leftmost(node):
    """The first leaf of the node as printed: a product writes a dot before a factor that starts with a digit."""
    while isinstance(node, (ast.BinOp, ast.Compare)) and not isinstance(getattr(node, "op", None), ast.Div):
        node = node.left
    return node


class WrittenPrinter:
    """An expression's `ast` as presentation MathML, node by node; a node type it does not know is refused."""

    def __init__(self, names):
        self.names = names

    def print(self, node):
        method = getattr(self, f"_print_{type(node).__name__}", None)
        if method is None:
            raise ValueError(f"cannot typeset {type(node).__name__}")
        return method(node)

    def operand(self, node, weaker_than, right=False):
        """The node, in parentheses when it binds less tightly than `weaker_than`, or when it is a signed
        right operand (a + (−b), a (−b))."""
        printed = self.print(node)
        if precedence(node) < weaker_than or (right and isinstance(node, ast.UnaryOp)):
            return _fenced(printed)
        return printed

    def _print_Constant(self, node):
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
            raise ValueError(f"not a number: {node.value!r}")
        mantissa, _, exponent = repr(node.value).partition("e")  # 1e-05: 1 × 10^−5
        if not exponent:
            return _element("mn", text=mantissa)
        power = _element("mn", text=str(abs(int(exponent))))
        if int(exponent) < 0:
            power = _row(_mo(MINUS), power)
        return _row(_element("mn", text=mantissa), _mo("\u00d7"), _element("msup", _element("mn", text="10"), power))

    def _print_Name(self, node):
        return self.names.element(node.id)

    def _print_BinOp(self, node):
        if isinstance(node.op, ast.Div):
            return _element("mfrac", self.print(node.left), self.print(node.right))
        if isinstance(node.op, ast.Pow):
            return _element("msup", self.operand(node.left, POWER + 1), self.print(node.right))
        if isinstance(node.op, (ast.Add, ast.Sub)):
            sign = "+" if isinstance(node.op, ast.Add) else MINUS
            grouped = ADDITION + 1 if isinstance(node.op, ast.Sub) else ADDITION  # a − (b + c)
            return _row(self.operand(node.left, ADDITION), _mo(sign), self.operand(node.right, grouped, right=True))
        if isinstance(node.op, (ast.Mult, ast.MatMult)):
            return self._product(node)
        raise ValueError(f"cannot typeset the operator {type(node.op).__name__}")

    def _product(self, node):
        """a b; parentheses around a factor that is a sum, and around a product written in parentheses."""
        written_grouped = isinstance(node.right, ast.BinOp) and isinstance(node.right.op, (ast.Mult, ast.MatMult))
        left = self.operand(node.left, PRODUCT)
        right = self.operand(node.right, ATOM if written_grouped else PRODUCT, right=True)
        if isinstance(_leftmost(node.right), ast.Constant) and not written_grouped and precedence(node.right) >= PRODUCT:
            return _row(left, _mo(TIMES), right)  # 2·3, not 23
        return _row(left, right)

    def _print_UnaryOp(self, node):
        if isinstance(node.op, ast.Not):
            return _row(_mo("\u00ac"), self.operand(node.operand, NOT + 1))
        sign = MINUS if isinstance(node.op, ast.USub) else "+"
        return _row(_mo(sign), self.operand(node.operand, ADDITION + 1, right=True))

    def _print_Compare(self, node):
        pieces = [self.operand(node.left, RELATION + 1)]
        for op, term in zip(node.ops, node.comparators):
            pieces += [_mo(RELATIONS[type(op)]), self.operand(term, RELATION + 1)]
        return _row(*pieces)

    def _print_BoolOp(self, node):
        word = "and" if isinstance(node.op, ast.And) else "or"
        strength = precedence(node) + 1
        return _joined([self.operand(v, strength) for v in node.values], f"\u2003{word}\u2003")

    def _print_List(self, node):
        """[[a, b], [c, d]] is a matrix of rows, [a, b] a column."""
        rows = [item.elts if isinstance(item, ast.List) else [item] for item in node.elts]
        table = _element("mtable", *[_element("mtr", *[_element("mtd", self.print(x)) for x in row]) for row in rows])
        return _fenced(table)

    def _print_Tuple(self, node):
        return _fenced(_joined([self.print(x) for x in node.elts]))

    def _print_Call(self, node):
        if not isinstance(node.func, ast.Name):
            raise ValueError("only named functions are called")
        name = node.func.id
        if name in self.names.table.functions and name not in vocabulary.SPECIAL_FORMS:
            return _row(self.names.element(name), self.arguments(node.args))  # a generic function, f(x)
        method = getattr(self, f"_call_{name}", None)
        if method is not None:
            return method(*node.args)
        function = _element("mi", text=KNOWN_FUNCTIONS.get(name, name))
        return _row(function, self.arguments(node.args))

    def arguments(self, args):
        return _fenced(_joined([self.print(a) for a in args]))

    def argument(self, node):
        """The operand of an operator (∂/∂x, d/dt, ∫, Σ, lim): parenthesised unless it is a name or a call."""
        printed = self.print(node)
        return printed if precedence(node) == ATOM else _fenced(printed)

    # -- calls printed as the notation they stand for -------------------------------------------------

    def _derivative(self, d, f, variables):
        """d^n f / d x^a d y^b (f a name), else the operator d^n/(d x^a d y^b) before its operand."""
        mark = lambda: _element("mi", text=d, mathvariant="normal")
        power = lambda base, n: base if n == 1 else _element("msup", base, _element("mn", text=str(n)))
        top = [power(mark(), sum(n for _, n in variables))]
        below = [piece for variable, n in variables for piece in (mark(), power(self.print(variable), n))]
        if isinstance(f, ast.Name):
            return _element("mfrac", _row(*top, self.print(f)), _row(*below))
        return _row(_element("mfrac", _row(*top), _row(*below)), self.argument(f))

    def _call_diff(self, f, *spec):
        variables = []
        for arg in spec:
            if isinstance(arg, ast.Constant) and isinstance(arg.value, int) and variables:
                variables[-1] = (variables[-1][0], arg.value)
            else:
                variables.append((arg, 1))
        return self._derivative(PARTIAL, f, variables)

    def _call_Dt(self, f):
        return self._derivative("d", f, [(ast.Name(id="t"), 1)])

    def _call_PB(self, f, g):
        return _fenced(_joined([self.print(f), self.print(g)]), open="[", close="]")

    def _call_integrate(self, f, *limits):
        signs, differentials = [], []
        for limit in limits:  # the first limit is the innermost integral: its dx comes first
            variable = limit.elts[0] if isinstance(limit, ast.Tuple) else limit
            sign = _mo("\u222b")
            if isinstance(limit, ast.Tuple) and len(limit.elts) == 3:
                sign = _element("msubsup", sign, self.print(limit.elts[1]), self.print(limit.elts[2]))
            signs.insert(0, sign)
            differentials += [_element("mi", text="d", mathvariant="normal"), self.print(variable)]
        return _row(*signs, self.operand(f, PRODUCT), *differentials)

    def _call_Sum(self, f, *limits):
        signs = []
        for limit in limits:
            variable, low, high = limit.elts
            below = _row(self.print(variable), _mo("="), self.print(low))
            signs.insert(0, _element("munderover", _mo("\u2211"), below, self.print(high)))
        return _row(*signs, self.operand(f, PRODUCT))

    def _call_limit(self, f, variable, point, direction=None):
        target = self.print(point)
        if isinstance(direction, ast.Constant):
            target = _element("msup", target, _mo("+" if direction.value == "+" else MINUS))
        below = _row(self.print(variable), _mo("\u2192"), target)
        return _row(_element("munder", _element("mi", text="lim"), below), self.operand(f, PRODUCT))

    def _call_subs(self, f, variable, value):
        at = _row(self.print(variable), _mo("="), self.print(value))
        return _element("msub", _row(self.argument(f), _mo("|")), at)

    def _call_sqrt(self, x):
        return _element("msqrt", self.print(x))

    def _call_Abs(self, x):
        return _fenced(self.print(x), open="|", close="|")

    def _call_factorial(self, n):
        return _row(self.operand(n, ATOM), _mo("!"))

    def _call_conjugate(self, z):
        return _element("mover", self.operand(z, ATOM), _mo("\u00af"))

    def _call_transpose(self, m):
        return _element("msup", self.operand(m, ATOM), _element("mi", text="T", mathvariant="normal"))

    def _call_inv(self, m):
        return _element("msup", self.operand(m, ATOM), _row(_mo(MINUS), _element("mn", text="1")))

    def _call_Matrix(self, rows):
        return self.print(rows)

    def _call_dot(self, a, b):
        return _row(self.operand(a, PRODUCT + 1), _mo(TIMES), self.operand(b, PRODUCT + 1))

    def _call_cross(self, a, b):
        return _row(self.operand(a, PRODUCT + 1), _mo("\u00d7"), self.operand(b, PRODUCT + 1))

    def _call_eps(self, *indices):  # the Levi-Civita symbol ε_ijk
        return _element("msub", _element("mi", text="\u03b5"), _row(*map(self.print, indices)))

    def _call_delta(self, *indices):  # Kronecker's δ_ij
        return _element("msub", _element("mi", text="\u03b4"), _row(*map(self.print, indices)))


# -- the entries of a claim ------------------------------------------------------------------------------

def _markup(pieces):
    """<math> of the pieces (elements, or str for an operator between them), as ASCII XML."""
    root = _element("math", *[_mo(p) if isinstance(p, str) else p for p in pieces], xmlns=MATHML_NS,
                    display="block")
    return ET.tostring(root, encoding="us-ascii", xml_declaration=False).decode("ascii")


def _written(value):
    """An expression field as the spec writes it, in one line: [[a, b], [c, d]] for a matrix of them."""
    return "[" + ", ".join(map(_written, value)) + "]" if isinstance(value, list) else written(value)


def _text(value):
    text = _written(value)
    return text if len(text) <= MAX_TEXT else text[:MAX_TEXT] + " \u2026"


def _entry(field, label, build, written_as, index=None, key=None):
    """One entry: build() gives its pieces; what cannot be typeset, or is too large, is the text as written."""
    entry = {"field": field, "label": label, **({"index": index} if index is not None else {}),
             **({"key": str(key)} if key is not None else {})}
    try:
        markup = _markup(build())
    except Exception as exc:  # RecursionError, SyntaxError, a LaTeX SpecError: never cost the claim its record
        entry.update(text=_text(written_as), error=f"cannot typeset: {type(exc).__name__}: {exc}"[:200])
        return entry
    if len(markup) > MAX_MATHML:
        entry.update(text=_text(written_as), error=f"too large to typeset ({len(markup)} characters of MathML)")
    else:
        entry["mathml"] = markup
    return entry


def _listed(groups):
    """The pieces of each group, a comma between two groups."""
    return [piece for i, group in enumerate(groups) for piece in ([","] if i else []) + group]


def _is_math(value):
    return isinstance(value, (sp.Basic, sp.MatrixBase)) and not isinstance(value, sp.logic.boolalg.BooleanAtom)


def _is_equation(value):
    return isinstance(value, tuple) and len(value) == 2


def _singular(name):
    """steps -> step, equations -> equation: the label of one item of a list field."""
    return name[:-1] if name.endswith("s") and not name.endswith("ss") and len(name) > 2 else name


class ClaimMath:
    """The entries of one claim: its fields' text as written, shaped as the parsed fields are."""

    def __init__(self, claim):
        self.names = Names(claim)
        self.printer = WrittenPrinter(self.names)

    def expression(self, value):
        return [self.printer.print(self.names.tree(value))]

    def equation(self, value):
        lhs, rhs = self.names.equation(value)
        return [self.printer.print(lhs), "=", self.printer.print(rhs)]

    def definition(self, name, value, arrow="="):
        return [self.names.element(str(name)), arrow, *self.expression(value)]

    def mapping(self, raw):
        """{x: c, y: d} in one line: x ↦ c, y ↦ d."""
        return _listed([self.definition(name, value, "\u21a6") for name, value in raw.items()])

    def conditions(self, texts):
        return _listed([self.expression(text) for text in texts])

    def item(self, raw, parsed):
        if isinstance(parsed, dict):
            return lambda: self.mapping(raw)
        if _is_equation(parsed):
            return lambda: self.equation(raw)
        return lambda: self.expression(raw)

    def field(self, name, raw, parsed):
        """The entries of one field, by the shape of its parsed value."""
        if _is_math(parsed) or _is_equation(parsed):
            return [_entry(name, name, self.item(raw, parsed), raw)]
        if isinstance(parsed, dict) and isinstance(raw, dict):  # name -> expression, or name -> equation
            entries = []
            for i, (key, item) in enumerate(parsed.items()):
                build = self.item(raw[key], item) if _is_equation(item) else lambda key=key: self.definition(key, raw[key])
                entries.append(_entry(name, f"{name} {key}", build, raw[key], i, key))
            return entries
        if isinstance(parsed, list) and isinstance(raw, dict):  # one form {x: c} for a list of them
            raw = [raw]
        if isinstance(parsed, list) and isinstance(raw, list) and any(
                _is_math(v) or _is_equation(v) or isinstance(v, dict) for v in parsed):
            label = lambda i: f"{_singular(name)} {i + 1}" if len(raw) > 1 else name
            return [_entry(name, label(i), self.item(r, p), r, i) for i, (r, p) in enumerate(zip(raw, parsed))]
        return []  # not math: names, numbers, flags


def claim_math(claim) -> list[dict]:
    """The claim's expression fields as written, then its given definitions and its conditions, as entries.

    Never raises: a failure becomes an entry with an "error".
    """
    try:
        math, raw = ClaimMath(claim), claim.raw
        fields = {name: value for name, value in claim.fields.items() if name in raw}
        entries = []
        if _is_math(fields.get("lhs")) and _is_math(fields.get("rhs")):
            del fields["lhs"], fields["rhs"]
            sides = lambda: [*math.expression(raw["lhs"]), "=", *math.expression(raw["rhs"])]
            entries.append(_entry("lhs = rhs", "lhs = rhs", sides, f"{_text(raw['lhs'])} = {_text(raw['rhs'])}"))
        for name, value in fields.items():
            entries.extend(math.field(name, raw[name], value))
        for name, value in (raw.get("given") or {}).items():
            entries.append(_entry("given", "given", lambda name=name, value=value: math.definition(name, value),
                                  value, key=name))
        if raw.get("where"):
            entries.append(_entry("where", "where", lambda: math.conditions(raw["where"]), ", ".join(map(str, raw["where"]))))
        for entry in entries:
            tex = _tex_source(raw, entry)
            if tex is not None:
                entry["tex"] = tex
        return entries
    except Exception as exc:  # the report must never lose a claim over its math
        return [{"field": "", "label": "math", "text": "", "error": f"{type(exc).__name__}: {exc}"[:200]}]


def _tex(value):
    return value["tex"] if isinstance(value, dict) and isinstance(value.get("tex"), str) else None


def _tex_source(raw, entry):
    """The LaTeX an entry was written in ({tex: ...} in the spec), shown beside its MathML; else None."""
    if entry["field"] == "lhs = rhs":
        sides = [raw.get("lhs"), raw.get("rhs")]
        return " = ".join(map(_written, sides)) if any(map(_tex, sides)) else None
    value = raw.get(entry["field"])
    if "key" in entry and isinstance(value, dict):
        value = value.get(entry["key"])
    elif "index" in entry and isinstance(value, list) and entry["index"] < len(value):
        value = value[entry["index"]]
    return _tex(value)
