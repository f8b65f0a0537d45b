"""Claims that check nothing: every equality a claim asserts has the same expression on both sides.

A claim can be proved and still check nothing: a `given` that substitutes the claimed result into
itself (given vy = vx y/(x - f), then vy/vx = y/(x - f)), a potential "checked from first principles"
by retyping the other side (-m g l cos theta = -m g (l cos theta)), a derivation whose steps are one
expression. `claimcheck lint` warns about such a claim, and `lint --strict` fails.

Each kind names the pairs of fields its claims assert equal, with its `equalities` hook (kinds.py):
an identity's two sides, each step of a derivation and the next, and so on. A claim checks nothing when
every pair is the same expression: the same as written, up to the order and grouping of sums and
products, signs and reciprocals (m g (l cos theta) is m g l cos theta), or the same only once each
`given` name is replaced by its definition and what cancels is cancelled (x - x, x/x). Nothing else:
x + x is not 2 x, 2*3 is not 6, (a b)^2 is not a^2 b^2, cos(0) is not 1. So a claim that rests on the
text's own arithmetic or algebra checks it and is not flagged, and a derivation with one step that
repeats the one before still checks its other steps.

SymPy's trees are not the test: its automatic evaluation does real, if small, work that a text can get
wrong (cos(0) = 1, det(M), (l/(m r^2))^2 m r = l^2/(m r^3)), and is no canonical form either
(-a (b - c) and a (c - b) are two trees). The forms here are read from the written expressions (their
`ast`, as the parser reads them); nothing is computed: no simplification, no expansion, no calculus.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from fractions import Fraction
from itertools import permutations

from harness.language import vocabulary
from harness.language.errors import SpecError
from harness.language.fields import written
from harness.language.kinds import all_kinds

# The forms whose variable is a new name in their body (parser.py): a given of that name is not meant there.
_BINDING = ("limit", "nsolve", "subs")  # form(body, x, ...)
_LIMITS = ("integrate", "Sum")          # form(body, (x, a, b), ...)
_MODES = {"given": (True, True), "plain": (False, True), "written": (False, False)}  # (substituted, cancel)


@dataclass(frozen=True)
class Finding:
    """A claim that checks nothing, and why."""

    claim: object
    detail: str


def library_findings(problems):
    """The claims of the loaded problems that check nothing, in file order."""
    found = []
    for claim in (c for p in problems for c in p.claims):
        detail = claim_finding(claim)
        if detail is not None:
            found.append(Finding(claim, detail))
    return found


def claim_finding(claim):
    """Why the claim checks nothing (every equality it asserts is the same expression), or None."""
    hook = all_kinds()[claim.kind].equalities
    pairs = hook(claim) if hook is not None else []
    if not pairs:
        return None
    try:
        reader = _Written(claim)
        details = [reader.same(a, b) for a, b in pairs]
    except (SpecError, RecursionError, SyntaxError, ValueError, TypeError, ZeroDivisionError):
        return None  # the loader read it; what this reading cannot, it does not judge (no finding, no crash)
    if None in details:
        return None
    if len(details) == 1:
        return details[0]
    if all(isinstance(a, tuple) and isinstance(b, tuple) and a[0] == b[0] for a, b in pairs):
        return f"every {label(pairs[0][0]).split()[0]} repeats the one before: " + "; ".join(details)
    return "; ".join(details)


def _value(fields, path):
    name, *index = path if isinstance(path, tuple) else (path,)
    value = fields[name]
    for i in index:
        value = value[i]
    return value


def label(path):
    """"lhs", or "step 2" for ("steps", 1): 1-based, as the report numbers steps."""
    if isinstance(path, tuple):
        name, index = path
        return f"{name.removesuffix('s')} {index + 1}"
    return path


class _Written:
    """The written expressions of one claim, read into normal forms that only regroup what is written."""

    def __init__(self, claim):
        self.claim = claim
        self.table = claim.problem.table
        self.local = set(claim.names)
        self.forms, self.used = {}, {}  # (field path, mode) -> normal form; path -> the given names it uses
        self.given = {}  # name -> normal form of its definition (the earlier givens substituted)
        for name, text in (claim.raw.get("given") or {}).items():
            self.given[name] = self.form(text, self.given, cancel=True)
            self.local.add(name)

    def same(self, a, b):
        """What makes the two the same expression, or None when they are not: as written (regrouped,
        nothing cancelled), or only once the given names are substituted and what cancels is cancelled."""
        if self.read(a, "given") != self.read(b, "given"):
            return None
        repeats = isinstance(a, tuple) and isinstance(b, tuple) and a[0] == b[0]
        what = f"{label(b)} repeats {label(a)}" if repeats else f"{label(a)} and {label(b)} are the same expression"
        if self.read(a, "written") == self.read(b, "written"):
            return f"{what} as written"
        if self.read(a, "plain") == self.read(b, "plain"):
            return None  # the sides cancel as written: the text's own algebra, which the claim checks
        given = self.claim.raw.get("given") or {}
        for (side, text), (other, _) in permutations(((a, _value(self.claim.raw, a)), (b, _value(self.claim.raw, b)))):
            name = text.strip() if isinstance(text, str) else None
            if name in given and self.form(given[name], {}, False) == self.read(other, "written"):
                return f"{label(side)} is given {name}, defined as {label(other)} itself"
        used = self.used[a] | self.used[b]
        return f"{what} after substituting given {', '.join(n for n in given if n in used)}"

    def read(self, path, mode):
        """The normal form of a field's written value, in a mode: "given" (the givens substituted, what cancels
        cancelled), "plain" (cancelled, the given names kept) or "written" (neither)."""
        key = (path, mode)
        if key not in self.forms:
            substituted, cancel = _MODES[mode]
            used = []
            self.forms[key] = self.form(_value(self.claim.raw, path), self.given if substituted else {}, cancel, used)
            if substituted:
                self.used[path] = set(used)
        return self.forms[key]

    def form(self, text, given, cancel, used=None):
        """The normal form of a written field value: an expression, a YAML list, or {tex: ...}."""
        if isinstance(text, list):
            return ("list", tuple(self.form(item, given, cancel, used) for item in text))
        if isinstance(text, dict):
            from harness.language import latex  # lark, loaded for the files that write LaTeX
            tree = latex.translate(written(text), *self.table.latex_context(self.local))[0]
        elif isinstance(text, (int, float)) and not isinstance(text, bool):
            tree = ast.Constant(value=text)
        else:
            tree = ast.parse(str(text).strip(), mode="eval").body
        algebra = _Algebra(cancel)
        return algebra.freeze(_Reader(algebra, given, [] if used is None else used).node(tree, frozenset()))


class _Reader:
    """An ast tree -> its normal form, with the given names replaced by their definitions."""

    def __init__(self, algebra, given, used):
        self.a, self.given, self.used = algebra, given, used

    def node(self, node, bound):
        method = getattr(self, f"_{type(node).__name__}", None)
        return self.a.atom(("ast", ast.dump(node))) if method is None else method(node, bound)

    def frozen(self, node, bound):
        return self.a.freeze(self.node(node, bound))

    def _Constant(self, node, bound):
        value = node.value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return self.a.atom(("constant", repr(value)))
        return self.a.number(Fraction(value) if isinstance(value, int) else Fraction(repr(value)))  # exact

    def _Name(self, node, bound):
        if node.id in self.given and node.id not in bound:
            self.used.append(node.id)
            return self.a.thaw(self.given[node.id])
        return self.a.atom(("name", node.id))

    def _UnaryOp(self, node, bound):
        operand = self.node(node.operand, bound)
        if isinstance(node.op, ast.USub):
            return self.a.scale(operand, -ONE)
        if isinstance(node.op, ast.UAdd):
            return operand
        return self.a.atom(("ast", ast.dump(node)))

    def _BinOp(self, node, bound):
        a, op = self.a, node.op
        left, right = self.node(node.left, bound), self.node(node.right, bound)
        if isinstance(op, ast.Add):
            return a.add(left, right)
        if isinstance(op, ast.Sub):
            return a.add(left, a.scale(right, -ONE))
        if isinstance(op, (ast.Mult, ast.MatMult)):
            return a.multiply(left, right)
        if isinstance(op, ast.Div):
            return a.multiply(left, a.power(right, a.number(-ONE)))
        if isinstance(op, ast.Pow):
            return a.power(left, right)
        return a.atom(("ast", ast.dump(node)))

    def _List(self, node, bound):
        return self.a.atom(("list", tuple(self.frozen(e, bound) for e in node.elts)))

    def _Tuple(self, node, bound):
        return self.a.atom(("tuple", tuple(self.frozen(e, bound) for e in node.elts)))

    def _Call(self, node, bound):
        if not isinstance(node.func, ast.Name) or node.keywords:
            return self.a.atom(("ast", ast.dump(node)))
        name, args = node.func.id, node.args
        if name == "Matrix" and len(args) == 1:
            return self.node(args[0], bound)
        if name == "sqrt" and len(args) == 1:
            return self.a.power(self.node(args[0], bound), self.a.number(Fraction(1, 2)))
        inner = bound  # a bound variable is a new name in the body: a given of that name is not meant there
        if name in _LIMITS:
            inner = bound | {limit.elts[0].id for limit in args[1:]
                             if isinstance(limit, ast.Tuple) and limit.elts and isinstance(limit.elts[0], ast.Name)}
        elif name in _BINDING and len(args) > 1 and isinstance(args[1], ast.Name):
            inner = bound | {args[1].id}
        forms = [self.frozen(arg, inner if i == 0 or name in _LIMITS else bound) for i, arg in enumerate(args)]
        return self.a.atom(("call", name, tuple(forms)))


ONE = Fraction(1)


class _Algebra:
    """Normal forms that only regroup. A term is (sign, factors): 1, -1 or 0, and a sorted tuple of
    (base, exponent), each base a frozen form (a number is a base too: 2 x/2 is x only once 2 and 1/2
    cancel); a sum is a sorted tuple of terms (sorted by hash: the order need only be the same within a
    run, for two forms to compare equal). Sums and products are flattened and sorted, a sign and a
    reciprocal are carried through (-(a - b) = b - a, 1/(x y) = x^-1 y^-1); with cancel, a term and its
    opposite, a factor and its reciprocal, cancel (x - x, x/x). Nothing else: numbers are not multiplied
    out (2*3 is not 6), like terms do not combine (x + x is not 2 x; x + 0 is not x), powers are not
    spread over products ((a b)^2 is not a^2 b^2), nothing is expanded."""

    def __init__(self, cancel):
        self.cancel = cancel

    def number(self, value):
        value = Fraction(value)
        if not value:
            return ((Fraction(0), ()),)
        factors = [(("number", n), e) for n, e in ((abs(value.numerator), ONE), (value.denominator, -ONE)) if n != 1]
        return ((ONE if value > 0 else -ONE, tuple(sorted(factors, key=hash))),)

    def atom(self, key):
        return ((ONE, ((key, ONE),)),)

    def rational(self, s):
        """The value of a sum that is a number as written (an exponent: 2, -1, 1/2), else None."""
        if len(s) != 1:
            return None
        sign, factors = s[0]
        value = Fraction(sign)
        for base, e in factors:
            if not (isinstance(base, tuple) and base[0] == "number" and e.denominator == 1 and abs(e) <= 64):
                return None
            value *= Fraction(base[1]) ** int(e)
        return value

    def _cancelled(self, items, opposite):
        kept = []
        for item in items:
            other = opposite(item)
            if self.cancel and other in kept:
                kept.remove(other)
            else:
                kept.append(item)
        return tuple(sorted(kept, key=hash))

    def add(self, a, b):
        return self._cancelled(a + b, lambda term: (-term[0], term[1]) if term[0] else None)

    def scale(self, s, sign):
        return tuple(sorted(((k * sign, f) for k, f in s), key=hash))

    def _term(self, s):
        """A sum as one term: a term as it is, a sum of several as a factor (its sign taken out)."""
        if len(s) == 1:
            return s[0]
        if not s:
            return (Fraction(0), ())
        sign = -ONE if min(s, key=lambda t: hash(t[1]))[0] < 0 else ONE
        return (sign, ((self.freeze(self.scale(s, sign)), ONE),))

    def multiply(self, a, b):
        if not a or not b:
            return ()  # a factor that cancelled to zero
        for x, y in ((a, b), (b, a)):
            if len(x) == 1 and not x[0][1] and x[0][0]:  # a sign is carried through a sum
                return self.scale(y, x[0][0])
        if _matrix(a) and _matrix(b):  # A B is not B A: a product of matrices keeps its order
            return self.atom(("matmul", self.freeze(a), self.freeze(b)))
        (ka, fa), (kb, fb) = self._term(a), self._term(b)
        return self._single(ka * kb, self._cancelled(fa + fb, lambda f: (f[0], -f[1])))

    def _single(self, sign, factors):
        """One term; a lone sum to the first power is that sum again."""
        if len(factors) == 1 and factors[0][1] == 1 and _is_sum(factors[0][0]):
            return self.scale(factors[0][0][1], sign)
        return ((sign, factors),)

    def power(self, base, exponent):
        e = self.rational(exponent)
        if e is None:
            return self.atom(("pow", self.freeze(base), self.freeze(exponent)))
        if e == 1:
            return base
        sign, factors = self._term(base)
        if e == -1 and sign:  # a reciprocal: of each factor of a product
            return self._single(sign, tuple(sorted(((b, -x) for b, x in factors), key=hash)))
        if sign and len(factors) == 1 and factors[0][1] == 1 and (sign == 1 or e.denominator == 1):
            return self._single(sign ** int(e) if sign != 1 else ONE, ((factors[0][0], e),))
        return self._single(ONE, ((self.freeze(base), e),))

    def freeze(self, s):
        """A hashable form: 0 for zero, the base for a lone factor, else ("+", terms)."""
        if not s or (len(s) == 1 and not s[0][0] and not s[0][1]):
            return Fraction(0)
        if len(s) == 1:
            sign, factors = s[0]
            if sign == 1 and len(factors) == 1 and factors[0][1] == 1:
                return factors[0][0]
        return ("+", s)

    def thaw(self, form):
        """The sum of a frozen form."""
        if isinstance(form, Fraction):
            return self.number(form)
        if _is_sum(form):
            return form[1]
        return self.atom(form)


MATRIX_CALLS = ("transpose", "inv", "eye", "cross", "exp")  # the vocabulary's matrices (exp: of a matrix)


def _matrix(value):
    """Whether a sum, or a frozen form, may be a matrix (or a vector): a list, a matrix function of one,
    a product of them, or a sum with such a term. A product with at most one such factor commutes."""
    if isinstance(value, tuple) and value and isinstance(value[0], str):
        head = value[0]
        if head in ("list", "matmul"):
            return True
        if head == "call":
            return value[1] in MATRIX_CALLS and (value[1] != "exp" or any(_matrix(arg) for arg in value[2]))
        if head == "pow":
            return _matrix(value[1])
        if head == "+":
            return _matrix(value[1])
        return False
    if isinstance(value, tuple):  # a sum: its terms (sign, factors)
        return any(_matrix(base) for _, factors in value for base, _ in factors)
    return False


def _is_sum(form):
    return isinstance(form, tuple) and form[:1] == ("+",)
