"""The slips of mutation analysis (mutation.py), on the `ast` tree of one written expression: each operator
takes one slot of the tree (a node and where it stands) and returns the nodes a slip would write there,
[(what the slip is, new node)]. Nothing is evaluated: the trees are those the whitelist parser reads."""

from __future__ import annotations

import ast
import copy
import dataclasses
from decimal import Decimal

PAIRS = {"sin": "cos", "tan": "cot", "sec": "csc", "sinh": "cosh", "tanh": "coth", "asin": "acos", "asinh": "acosh"}
PAIRS.update({b: a for a, b in list(PAIRS.items())})
_BINDING, _LIMITS = ("limit", "nsolve", "subs"), ("integrate", "Sum")

# ---- reading a tree: its slots, each node with where it stands -------------------------------------------

@dataclasses.dataclass
class Slot:
    node: ast.expr
    role: str          # root, arg, sum-left, sum-right, product-left, product-right, base, exponent, other
    in_exponent: bool
    parent: ast.AST | None = None
    field: str | None = None
    index: int | None = None


def slots(tree):
    """Every expression node of a tree with its role, in a fixed (preorder) order; a call's name is no slot."""
    found = []

    def visit(node, role, in_exponent, parent, field, index):
        found.append(Slot(node, role, in_exponent, parent, field, index))
        if isinstance(node, ast.BinOp):
            kind = "sum" if isinstance(node.op, (ast.Add, ast.Sub)) else "product" if isinstance(
                node.op, (ast.Mult, ast.Div)) else None
            if isinstance(node.op, ast.Pow):
                visit(node.left, "base", in_exponent, node, "left", None)
                visit(node.right, "exponent", True, node, "right", None)
                return
            visit(node.left, f"{kind}-left" if kind else "other", in_exponent, node, "left", None)
            visit(node.right, f"{kind}-right" if kind else "other", in_exponent, node, "right", None)
        elif isinstance(node, ast.UnaryOp):
            visit(node.operand, "other", in_exponent, node, "operand", None)
        elif isinstance(node, ast.Call):
            for i, arg in enumerate(node.args):
                visit(arg, "arg", in_exponent, node, "args", i)
        elif isinstance(node, (ast.List, ast.Tuple)):
            for i, item in enumerate(node.elts):
                visit(item, "other", in_exponent, node, "elts", i)

    visit(tree, "root", False, None, None, None)
    return found


def bound_names(tree):
    """Names a binding form of the tree binds (integrate's, Sum's, limit's variable): never swapped."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            if node.func.id in _LIMITS:
                names |= {a.elts[0].id for a in node.args[1:] if isinstance(a, ast.Tuple) and a.elts
                          and isinstance(a.elts[0], ast.Name)}
            elif node.func.id in _BINDING and len(node.args) > 1 and isinstance(node.args[1], ast.Name):
                names.add(node.args[1].id)
    return names


def _chain(node, ops):
    """The terms of a sum (ops Add, Sub) or the factors of a product (Mult, Div): [(inverse?, node)]."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ops):
        return _chain(node.left, ops) + [(not isinstance(node.op, ops[0]), node.right)]
    return [(False, node)]


def _terms(node):
    """A sum's terms as (negative?, node), a leading minus read as the term's sign."""
    out = []
    for negative, term in _chain(node, (ast.Add, ast.Sub)):
        while isinstance(term, ast.UnaryOp) and isinstance(term.op, ast.USub):
            negative, term = not negative, term.operand
        out.append((negative, term))
    return out


def _sum(terms):
    first, *rest = terms
    tree = ast.UnaryOp(ast.USub(), first[1]) if first[0] else first[1]
    for negative, term in rest:
        tree = ast.BinOp(tree, ast.Sub() if negative else ast.Add(), term)
    return tree


def _product(factors):
    first, *rest = factors
    tree = ast.BinOp(ast.Constant(1), ast.Div(), first[1]) if first[0] else first[1]
    for divisor, factor in rest:
        tree = ast.BinOp(tree, ast.Div() if divisor else ast.Mult(), factor)
    return tree


def _is(node, *ops):
    return isinstance(node, ast.BinOp) and isinstance(node.op, ops)


def _sum_root(slot):
    return slot.role in ("root", "arg") or (_is(slot.node, ast.Add, ast.Sub) and slot.role != "sum-left")


# ---- the operators: (slot, env) -> [(what, new node)] -----------------------------------------------------

def op_sign(slot, env):
    if not _sum_root(slot):
        return []
    terms = _terms(slot.node)
    out = []
    for k, (negative, term) in enumerate(terms):
        flipped = terms[:k] + [(not negative, term)] + terms[k + 1:]
        out.append((f"sign of term {k + 1}" if len(terms) > 1 else "sign", _sum(flipped)))
    return out


def op_drop_term(slot, env):
    if not _is(slot.node, ast.Add, ast.Sub) or slot.role == "sum-left":
        return []
    terms = _terms(slot.node)
    return [(f"term {k + 1} dropped", _sum(terms[:k] + terms[k + 1:])) for k in range(len(terms))]


def op_drop_factor(slot, env):
    if not _is(slot.node, ast.Mult, ast.Div) or slot.role == "product-left":
        return []
    factors = _chain(slot.node, (ast.Mult, ast.Div))
    return [(f"{'divisor' if factors[k][0] else 'factor'} {k + 1} dropped", _product(factors[:k] + factors[k + 1:]))
            for k in range(len(factors))]


def _integer(node):
    return isinstance(node, ast.Constant) and type(node.value) is int


def op_coefficient(slot, env):
    if not _integer(slot.node) or slot.in_exponent:
        return []
    n = slot.node.value
    return [(f"{n} -> {m}", ast.Constant(m)) for m in (n + 1, n - 1) if m >= 1]


def op_exponent(slot, env):
    node = slot.node
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "sqrt" and len(node.args) == 1:
        return [("square root taken away", node.args[0])]
    if not _is(node, ast.Pow):
        return []
    base, e = node.left, node.right
    negative = isinstance(e, ast.UnaryOp) and isinstance(e.op, ast.USub) and _integer(e.operand)
    if _integer(e) or negative:
        n = -e.operand.value if negative else e.value
        made = [m for m in (n + 1, n - 1) if m != 0]
        return [(f"exponent {n} -> {m}", ast.BinOp(base, ast.Pow(), ast.Constant(m) if m > 0 else
                                                   ast.UnaryOp(ast.USub(), ast.Constant(-m)))) for m in made]
    flipped = e.operand if isinstance(e, ast.UnaryOp) and isinstance(e.op, ast.USub) else ast.UnaryOp(ast.USub(), e)
    return [("exponent negated", ast.BinOp(base, ast.Pow(), flipped))]


def op_swap_symbol(slot, env):
    node = slot.node
    if not isinstance(node, ast.Name) or node.id in env.bound or node.id not in env.table.names:
        return []
    partner = env.partner(node.id)
    return [(f"{node.id} -> {partner}", ast.Name(partner))] if partner else []


def op_sin_cos(slot, env):
    node = slot.node
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in PAIRS:
        other = PAIRS[node.func.id]
        return [(f"{node.func.id} -> {other}", ast.Call(ast.Name(other), node.args, []))]
    return []


def op_last_digit(slot, env):
    node = slot.node
    if not (isinstance(node, ast.Constant) and type(node.value) in (float, Printed)):
        return []
    # The digits as the source prints them; a YAML number has lost them: its shortest form
    printed = Decimal(node.value.text) if isinstance(node.value, Printed) else Decimal(repr(node.value)).normalize()
    unit = Decimal(1).scaleb(printed.as_tuple().exponent)
    return [(f"{_shown(printed)} -> {_shown(new)}", ast.Constant(Printed(new))) for new in (printed + unit, printed - unit)
            if new > 0]


class Printed(float):
    """A decimal that keeps its digits when written back (1.40 stays 1.40, which a value reads to 0.005)."""

    def __new__(cls, decimal, text=None):
        number = super().__new__(cls, decimal)
        number.text = text or _shown(decimal)
        return number

    def __repr__(self):
        return self.text

    __str__ = __repr__

    def __deepcopy__(self, memo):
        return self


def _shown(d):
    """A decimal as printed: its digits, in scientific notation when the last one is left of the point."""
    if d.as_tuple().exponent > 0 or not -6 < d.adjusted() < 9:
        return str(d).replace("E+", "e").replace("E", "e")
    return format(d, "f")


ELEMENTARY = {"sign": op_sign, "drop-term": op_drop_term, "drop-factor": op_drop_factor,
              "coefficient": op_coefficient, "exponent": op_exponent, "swap-symbol": op_swap_symbol,
              "sin-cos": op_sin_cos, "last-digit": op_last_digit}


def replaced(tree, index, new):
    """A copy of the tree whose index-th slot holds a copy of new."""
    tree = copy.deepcopy(tree)
    slot, new = slots(tree)[index], copy.deepcopy(new)
    if slot.parent is None:
        return new
    if slot.index is None:
        setattr(slot.parent, slot.field, new)
    else:
        getattr(slot.parent, slot.field)[slot.index] = new
    return tree
