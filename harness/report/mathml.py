"""The math of a claim as presentation MathML, for the HTML report.

`claim_math(claim)` turns a parsed claim's fields into a list of entries
{"field", "label", "index", "mathml"} (or "text" instead of "mathml" where an
expression is too large to typeset or fails to print). It is generic over the
kinds: it looks only at the shapes of the parsed values (SymPy expressions,
matrices, lists, dicts of them, (lhs, rhs) tuples for equations), in the order
the kind declares its fields, and never at the kind's name. A kind that has
both an `lhs` and an `rhs` field is shown as one equation lhs = rhs.

The printer is SymPy's presentation MathML printer with a few notational
changes that make physics texts readable: the jet symbols x_dot, x_ddot of a
coordinate x are printed with dots (ẋ, ẍ), so is the time derivative of a
generic function of t (ḟ(t)), eps(i, j, k) as ε_ijk and delta(i, j) as δ_ij. Its output is ASCII with numeric character references only, so that it
is well-formed XML and can be embedded as is in HTML.
"""

from __future__ import annotations

import html.entities
import re
import xml.etree.ElementTree as ET

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.conventions import split_super_sub
from sympy.printing.mathml import MathMLPresentationPrinter

MAX_MATHML = 40_000  # characters of MathML per entry; beyond that the entry is plain text
MAX_TEXT = 2_000     # characters of the plain-text fallback
# Printing is linear in the expression written out as a tree, which can be exponential in the objects
# held (a given used twice in the next one): the parent renders a timed-out claim, so both are bounded.
MAX_TYPESET_NODES = 5_000  # beyond, the MathML would be too large anyway; the entry is plain text
MAX_TEXT_NODES = 20_000    # beyond, not even the plain text is printed
MATHML_NS = "http://www.w3.org/1998/Math/MathML"
DOTS = {1: "\u02d9", 2: "\u00a8", 3: "\u20db"}  # ˙ ¨ ⃛


class PhysicsMathMLPrinter(MathMLPresentationPrinter):
    """Presentation MathML with dots for time derivatives."""

    def __init__(self, settings=None, *, time=None, jet=None):
        super().__init__(settings or {})
        self._time = time
        self._jet = {s: (str(base), order) for s, (base, order) in (jet or {}).items() if order in DOTS}

    def _is_time_function(self, expr):
        if not (isinstance(expr, AppliedUndef) and len(expr.args) == 1 and isinstance(expr.args[0], sp.Symbol)):
            return False
        return expr.args[0] == self._time if self._time is not None else expr.args[0].name == "t"

    def _dotted(self, e):
        """Whether a derivative is a time derivative of a function of t, printed with dots."""
        return (isinstance(e, sp.Derivative) and self._is_time_function(e.expr)
                and {v for v, _ in e.variable_count} == set(e.expr.args) and e.derivative_count in DOTS)

    def _print_Derivative(self, e):
        if self._dotted(e):  # a generic function of t keeps its argument: ḟ(t)
            row = self.dom.createElement("mrow")
            row.appendChild(self._dotted_name(e.expr.func.__name__, e.derivative_count))
            row.appendChild(self._paren(e.expr.args))
            return row
        return super()._print_Derivative(e)

    def _print_Integral(self, e):
        # SymPy writes the differentials outermost first; the innermost comes first, next to the
        # integrand: the integral over y from 0 to a - x, inside x from 0 to a, ends "dy dx".
        row = super()._print_Integral(e)
        differentials = list(row.childNodes)[-2 * len(e.limits):]
        for node in differentials:
            row.removeChild(node)
        for k in reversed(range(0, len(differentials), 2)):
            row.appendChild(differentials[k])
            row.appendChild(differentials[k + 1])
        return row

    def _print_Symbol(self, sym, style="plain"):
        if sym in self._jet:  # a jet symbol x_dot stands for the time derivative of the coordinate x
            return self._dotted_name(*self._jet[sym])
        return super()._print_Symbol(sym, style=style)

    def _dotted_name(self, name, order):
        """x with `order` dots over it; x1 -> ẋ_1, p_phi -> ṗ_φ."""
        base, sup, sub = split_super_sub(name)
        over = self.dom.createElement("mover")  # no accent="true": browsers then set the dot on the letter
        over.appendChild(self._print(sp.Symbol(base)))  # psi -> ψ
        dot = self.dom.createElement("mo")
        dot.appendChild(self.dom.createTextNode(DOTS[order]))
        over.appendChild(dot)
        if not sub:
            return over
        dotted = self.dom.createElement("msub")
        dotted.appendChild(over)
        dotted.appendChild(self._number("".join(sub)) if all(s.isdigit() for s in sub)
                           else self._print(sp.Symbol("_".join(sub))))
        return dotted

    def _number(self, text):
        mn = self.dom.createElement("mn")
        mn.appendChild(self.dom.createTextNode(text))
        return mn

    def _paren(self, args):
        row = self.dom.createElement("mrow")
        for i, piece in enumerate(["("] + [None] * len(args) + [")"]):
            if piece is None:
                if i > 1:
                    comma = self.dom.createElement("mo")
                    comma.appendChild(self.dom.createTextNode(","))
                    row.appendChild(comma)
                row.appendChild(self._print(args[i - 1]))
            else:
                mo = self.dom.createElement("mo")
                mo.appendChild(self.dom.createTextNode(piece))
                row.appendChild(mo)
        return row

    def _indexed(self, letter, indices):
        sub = self.dom.createElement("msub")
        mi = self.dom.createElement("mi")
        mi.appendChild(self.dom.createTextNode(letter))
        row = self.dom.createElement("mrow")
        for index in indices:
            row.appendChild(self._print(index))
        sub.appendChild(mi)
        sub.appendChild(row)
        return sub

    def _print_LeviCivita(self, e):
        return self._indexed("\u03b5", e.args)

    def _print_KroneckerDelta(self, e):
        return self._indexed("\u03b4", e.args)


_MROW = "{http://www.w3.org/1998/Math/MathML}mrow"
_INVISIBLE_TIMES = "<mo>&#x2062;</mo>"  # zero width: dropped, it only doubles the size of products
_ENTITY = re.compile(r"&([A-Za-z][A-Za-z0-9]*);")
_XML_ENTITIES = {"lt", "gt", "amp", "quot", "apos"}


def _numeric_entities(markup):
    """Named character references (&InvisibleTimes;) as numeric ones, so that the markup is plain XML."""

    def replace(match):
        name = match.group(1)
        if name in _XML_ENTITIES:
            return match.group(0)
        chars = html.entities.html5.get(name + ";")
        return "".join(f"&#x{ord(c):X};" for c in chars) if chars else match.group(0)

    return _ENTITY.sub(replace, markup)


def _compact(markup):
    """The same formula in fewer bytes: no invisible times, no <mrow> around a single element."""
    root = ET.fromstring(markup.replace(_INVISIBLE_TIMES, ""))

    def collapse(element):
        for index, child in enumerate(list(element)):
            collapse(child)
            while child.tag == _MROW and len(child) == 1 and not (child.text or "").strip() and not child.attrib:
                inner = child[0]
                inner.tail = child.tail
                element[index] = inner
                child = inner

    collapse(root)
    return ET.tostring(root, encoding="us-ascii", xml_declaration=False).decode("ascii").replace(
        "<ns0:", "<").replace("</ns0:", "</").replace("xmlns:ns0=", "xmlns=")


class Renderer:
    """Prints the expressions of one problem (its coordinates print bare)."""

    def __init__(self, time=None, jet=None):
        self.printer = PhysicsMathMLPrinter(time=time, jet=jet)

    def row(self, *pieces):
        """An <mrow> of expressions and operators: a str piece is an operator (=, ↦, ,)."""
        parts = []
        for piece in pieces:
            if isinstance(piece, str):
                parts.append(f"<mo>{piece}</mo>")
            else:
                parts.append(self.expression(piece))
        return "<mrow>" + "".join(parts) + "</mrow>"

    def expression(self, expr):
        if isinstance(expr, tuple) and len(expr) == 2:  # an equation (lhs, rhs)
            return self.row(expr[0], "=", expr[1])
        if isinstance(expr, (list, tuple)):
            return self.expression(sp.Matrix(expr)) if _is_array(expr) else self.row(*_commas(expr))
        if isinstance(expr, str):
            return self.printer.doprint(sp.Symbol(expr))
        return self.printer.doprint(expr)

    def name(self, name):
        return self.printer.doprint(sp.Symbol(str(name))) if not isinstance(name, sp.Basic) else self.expression(name)


def _singular(name):
    """steps -> step, equations -> equation: the label of one item of a list field."""
    return name[:-1] if name.endswith("s") and not name.endswith("ss") and len(name) > 2 else name


def _commas(items):
    out = []
    for i, item in enumerate(items):
        if i:
            out.append(",")
        out.append(item)
    return out


def _is_array(value):
    return all(isinstance(v, (sp.Expr, int, float)) for v in value)


def _is_math(value):
    return isinstance(value, (sp.Basic, sp.MatrixBase)) and not isinstance(value, sp.logic.boolalg.BooleanAtom)


def _is_equation(value):
    return isinstance(value, tuple) and len(value) == 2 and all(_is_math(v) or isinstance(v, (int, float)) for v in value)


def _entry(field, label, build, index=None, source=None):
    entry = {"field": field, "label": label}
    if index is not None:
        entry["index"] = index
    nodes = tree_size(source, MAX_TYPESET_NODES)
    if nodes > MAX_TYPESET_NODES:
        entry["text"] = _text(source)
        entry["error"] = f"too large to typeset (more than {MAX_TYPESET_NODES} nodes)"
        return entry
    try:
        body = build()
    except Exception as exc:  # a printer failure must not cost the claim its record
        entry["text"] = _text(source)
        entry["error"] = f"{type(exc).__name__}: {exc}"[:200]
        return entry
    markup = _compact(_numeric_entities(f'<math xmlns="{MATHML_NS}" display="block">{body}</math>'))
    if len(markup) > MAX_MATHML:
        entry["text"] = _text(source)
        entry["error"] = f"too large to typeset ({len(markup)} characters of MathML)"
    else:
        entry["mathml"] = markup
    return entry


def tree_size(value, limit):
    """Nodes of the value written out as a tree, counted up to limit + 1 only (so the cost is bounded)."""
    count, stack = 0, [value]
    while stack and count <= limit:
        item = stack.pop()
        count += 1
        if isinstance(item, dict):
            stack.extend(item.values())
        elif isinstance(item, (list, tuple, sp.MatrixBase)):
            stack.extend(item)
        else:
            stack.extend(getattr(item, "args", ()))
    return count


def _text(value):
    if tree_size(value, MAX_TEXT_NODES) > MAX_TEXT_NODES:
        return f"(an expression of more than {MAX_TEXT_NODES} nodes)"
    try:
        text = str(value)
    except Exception:  # pragma: no cover - str of a SymPy object does not fail in practice
        text = repr(value)
    return text if len(text) <= MAX_TEXT else text[:MAX_TEXT] + " …"


def field_entries(renderer, name, value):
    """The entries of one parsed field, by the shape of its value."""
    if value is None or isinstance(value, (bool, str)) or (isinstance(value, (int, float)) and not _is_math(value)):
        return []
    if _is_math(value):
        return [_entry(name, name, lambda: renderer.expression(value), source=value)]
    if _is_equation(value):
        return [_entry(name, name, lambda: renderer.row(value[0], "=", value[1]), source=value)]
    if isinstance(value, dict):
        return _mapping_entries(renderer, name, value)
    if isinstance(value, (list, tuple)):
        items = list(value)
        if not any(_is_math(v) or _is_equation(v) or isinstance(v, (dict, list, tuple)) for v in items):
            return []  # a list of names or numbers: not math
        entries = []
        for i, item in enumerate(items):
            label = f"{_singular(name)} {i + 1}" if len(items) > 1 else name
            if isinstance(item, dict):
                entries.append(_entry(name, label, lambda item=item: _mapping(renderer, item), i, item))
            elif _is_equation(item):
                entries.append(_entry(name, label, lambda item=item: renderer.row(item[0], "=", item[1]), i, item))
            else:
                entries.append(_entry(name, label, lambda item=item: renderer.expression(item), i, item))
        return entries
    return []


def _mapping_entries(renderer, name, value):
    """name -> expression: one entry 'key = expression' per item (or 'key ↦ ...' for symbol keys)."""
    entries = []
    for i, (key, item) in enumerate(value.items()):
        label = f"{name} {key}"
        if _is_equation(item):
            build = lambda key=key, item=item: renderer.row(item[0], "=", item[1])
        elif isinstance(key, str):
            build = lambda key=key, item=item: "<mrow>" + renderer.name(key) + "<mo>=</mo>" + renderer.expression(item) + "</mrow>"
        else:
            build = lambda key=key, item=item: renderer.row(key, "\u21a6", item)
        entry = _entry(name, label, build, i, item)
        entry["key"] = str(key)
        entries.append(entry)
    return entries


def _mapping(renderer, mapping):
    """A dict of symbol -> expression in one line: (x ↦ y, y ↦ x − f)."""
    pieces = []
    for key, item in mapping.items():
        if pieces:
            pieces.append("<mo>,</mo>")
        pieces.append(renderer.row(key, "\u21a6", item) if not isinstance(key, str)
                      else "<mrow>" + renderer.name(key) + "<mo>=</mo>" + renderer.expression(item) + "</mrow>")
    return "<mrow>" + "".join(pieces) + "</mrow>"


def _jet_symbols(table):
    """{x_dot: ("x", 1), ...}: the derivative symbols of the table's coordinates."""
    return {symbol: (base.name, order) for symbol, (base, order) in table.jet.items() if order}


def _tex(value):
    return value["tex"] if isinstance(value, dict) and isinstance(value.get("tex"), str) else None


def _tex_source(raw, entry):
    """The LaTeX an entry was written in ({tex: ...} in the spec), shown beside its MathML; else None."""
    if entry["field"] == "lhs = rhs":
        sides = [raw.get("lhs"), raw.get("rhs")]
        if not any(_tex(side) for side in sides):
            return None
        return " = ".join(_tex(side) or str(side) for side in sides)
    value = raw.get(entry["field"])
    if "key" in entry and isinstance(value, dict):
        value = value.get(entry["key"])
    elif "index" in entry and isinstance(value, list) and entry["index"] < len(value):
        value = value[entry["index"]]
    return _tex(value)


def claim_math(claim) -> list[dict]:
    """Every expression of a parsed claim as MathML entries, in the order of the kind's fields.

    Never raises: a failure becomes an entry with an "error".
    """
    try:
        table = claim.problem.table
        renderer = Renderer(time=table.t, jet=_jet_symbols(table))
        fields = dict(claim.fields)
        entries = []
        if _is_math(fields.get("lhs")) and _is_math(fields.get("rhs")):
            lhs, rhs = fields.pop("lhs"), fields.pop("rhs")
            entries.append(_entry("lhs = rhs", "lhs = rhs", lambda: renderer.row(lhs, "=", rhs),
                                  source=(lhs, rhs)))
        for name, value in fields.items():
            entries.extend(field_entries(renderer, name, value))
        if claim.where:
            entries.append(_entry("where", "where", lambda: renderer.row(*_commas(claim.where)),
                                  source=claim.where))
        for entry in entries:
            tex = _tex_source(claim.raw, entry)
            if tex is not None:
                entry["tex"] = tex
        return entries
    except Exception as exc:  # the report must never lose a claim over its math
        return [{"field": "", "label": "math", "text": "", "error": f"{type(exc).__name__}: {exc}"[:200]}]
