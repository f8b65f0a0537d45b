"""The symbol table of a problem: declarations turned into SymPy objects.

Expressions live in "jet form": a coordinate x and each of its time derivatives
x_dot, x_ddot, ... are independent plain symbols, and the total time derivative
is the operator Dt = d/dt + sum over the jet of x^(n+1) d/dx^(n) (vocabulary.py).
Plain symbols carry assumptions, are sampled, and let SymPy differentiate
generic functions of velocities, such as T(q, q_dot, t), correctly; SymPy's own
functions of t do not (d/dt of dT/dq'(q(t), q'(t)) comes out wrong).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import sympy as sp

from harness.language import vocabulary
from harness.language.errors import SpecError

FLAGS = ("real", "positive", "nonnegative", "nonzero", "integer", "complex")
DEFAULT_RANGES = {
    "real": (-5.0, 5.0),
    "positive": (0.1, 5.0),
    "nonnegative": (0.0, 5.0),
    "nonzero": (-5.0, 5.0),
    "integer": (-5, 5),
    "complex": (-5.0, 5.0),
}
DERIVATIVE_SUFFIXES = {"_dot": 1, "_ddot": 2, "_dddot": 3}
MAX_RANGE = 1e300  # bounds of a declared range: finite, and far from overflow
IDENTIFIER = r"^[A-Za-z][A-Za-z0-9_]*$"  # every name a spec declares: symbols, functions, indices, ids
NAME = re.compile(IDENTIFIER)
NAME_SCHEMA = {"type": "string", "pattern": IDENTIFIER}


def derivative_name(name: str, order: int) -> str:
    """The spec name of the order-th time derivative of a coordinate."""
    if order == 0:
        return name
    for suffix, n in DERIVATIVE_SUFFIXES.items():
        if n == order:
            return name + suffix
    return f"{name}_d{order}"


@dataclass(frozen=True)
class Declaration:
    """What a spec says of one name: its flags, its sampling range, its arguments."""

    name: str
    flags: frozenset = frozenset({"real"})
    range: tuple | None = None
    function_args: tuple | None = None

    @property
    def domain(self) -> str:
        """The flag that decides how the name is sampled."""
        for flag in ("integer", "positive", "nonnegative", "nonzero", "complex"):
            if flag in self.flags:
                return flag
        return "real"

    @property
    def sampling_range(self) -> tuple:
        return self.range if self.range is not None else DEFAULT_RANGES[self.domain]

    def assumptions(self) -> dict:
        flags = set(self.flags) - {"complex"}  # every SymPy symbol may be complex already
        return {flag: True for flag in flags}

    @classmethod
    def parse(cls, name, spec, *, file):
        where = dict(file=file, field=f"symbols.{name}")
        if not NAME.match(name):
            raise SpecError(f"{name!r} is not a valid name", **where, hint="letters, digits and _, starting with a letter")
        if isinstance(spec, str):
            spec = {spec: True}
        flags = frozenset(k for k, v in spec.items() if k in FLAGS and v)
        if not flags & {"real", "positive", "nonnegative", "nonzero", "integer", "complex"}:
            flags |= {"real"}
        rng = spec.get("range")
        if rng is not None:
            lo, hi = rng
            if not all(math.isfinite(v) and abs(v) <= MAX_RANGE for v in (lo, hi)):
                raise SpecError(f"range [{lo}, {hi}] is not finite", **where,
                                hint=f"a range bounds the samples: finite numbers within ±{MAX_RANGE:g}; "
                                     "without a range the whole domain is sampled")
            if not lo < hi:
                raise SpecError(f"range [{lo}, {hi}] is empty", **where, hint="write [low, high] with low < high")
            rng = (lo, hi)
        args = spec.get("function")
        return cls(name, flags, rng, tuple(args) if args is not None else None)


@dataclass
class GenericFunction:
    """An undefined function of declared arguments: f(x, y), or bare f."""

    name: str
    function: sp.FunctionClass
    args: tuple  # SymPy objects it is applied to when written bare
    declaration: Declaration

    def __call__(self, *args):
        if len(args) != len(self.args):
            raise SpecError(f"{self.name} takes {len(self.args)} argument(s), got {len(args)}",
                            hint=f"it is declared as {self.name}({', '.join(map(str, self.declaration.function_args))})")
        return self.function(*args)

    @property
    def applied(self):
        return self.function(*self.args)


@dataclass
class SymbolTable:
    """Every name a problem's expressions may use, and how to sample it."""

    t: sp.Symbol
    names: dict = field(default_factory=dict)        # spec name -> SymPy expression
    functions: dict = field(default_factory=dict)    # spec name -> GenericFunction
    declarations: dict = field(default_factory=dict)  # symbol -> Declaration
    coordinates: dict = field(default_factory=dict)  # spec name -> the coordinate's symbol
    jet: dict = field(default_factory=dict)          # jet symbol -> (coordinate symbol, order)

    @classmethod
    def build(cls, symbols: dict, coordinates: list, *, file) -> "SymbolTable":
        t = sp.Symbol("t", real=True)
        table = cls(t=t)
        table.names["t"] = t
        table.declarations[t] = Declaration("t")
        decls = {name: Declaration.parse(name, spec, file=file) for name, spec in (symbols or {}).items()}
        for name in coordinates or []:
            if not NAME.match(str(name)):
                raise SpecError(f"{name!r} is not a valid coordinate name", file=file, field="coordinates")
            decl = decls.pop(name, Declaration(name))
            if decl.function_args is not None:
                raise SpecError(f"coordinate {name!r} cannot also be a generic function", file=file, field=f"symbols.{name}")
            table._add_coordinate(decl)
        # Plain symbols first: a generic function's arguments must be declared before it.
        for name, decl in decls.items():
            if decl.function_args is None:
                table._add(name, sp.Symbol(name, **decl.assumptions()), decl, file=file)
        for decl in decls.values():
            if decl.function_args is not None:
                table._add_function(decl, file=file)
        return table

    def _add(self, name, obj, decl, *, file):
        if name in self.names or name in self.functions:
            raise SpecError(f"{name!r} is declared twice (a derivative of a coordinate already has this name)",
                            file=file, field=f"symbols.{name}")
        self.names[name] = obj
        if isinstance(obj, sp.Symbol):
            self.declarations[obj] = decl

    def _add_coordinate(self, decl):
        symbol = sp.Symbol(decl.name, **decl.assumptions())
        self.coordinates[decl.name] = symbol
        self.names[decl.name] = symbol
        self.jet[symbol] = (symbol, 0)
        self.declarations[symbol] = decl
        for order in range(1, 4):
            self.names[derivative_name(decl.name, order)] = self.jet_symbol(symbol, order)

    def jet_symbol(self, coordinate, order):
        """The symbol of the order-th time derivative of a coordinate (made when first needed)."""
        name = derivative_name(coordinate.name, order)
        for symbol, (base, n) in self.jet.items():
            if base == coordinate and n == order:
                return symbol
        symbol = sp.Symbol(name, real=True)
        self.jet[symbol] = (coordinate, order)
        self.declarations[symbol] = Declaration(name)
        return symbol

    def next_derivative(self, symbol):
        """x -> x_dot, x_dot -> x_ddot, ...: what Dt turns a jet symbol into."""
        coordinate, order = self.jet[symbol]
        return self.jet_symbol(coordinate, order + 1)

    def _add_function(self, decl, *, file):
        args = []
        for arg in decl.function_args:
            if arg not in self.names:
                raise SpecError(f"argument {arg!r} of function {decl.name!r} is not declared",
                                file=file, field=f"symbols.{decl.name}.function")
            args.append(self.names[arg])
        if decl.name in self.names:
            raise SpecError(f"{decl.name!r} is declared twice", file=file, field=f"symbols.{decl.name}")
        flags = {k: True for k in decl.flags if k in ("real", "positive")}
        self.functions[decl.name] = GenericFunction(decl.name, sp.Function(decl.name, **flags), tuple(args), decl)

    def latex_context(self, local):
        """(is_declared, is_function) for a LaTeX formula of a claim with its own names local (latex.translate)."""
        declared = lambda name: name in local or self.lookup(name) is not None
        function = lambda name: (name in self.functions or name in vocabulary.FUNCTIONS) and name not in local
        return declared, function

    def lookup(self, name):
        """A plain name in an expression: a symbol, a coordinate, or a bare generic function."""
        if name in self.names:
            return self.names[name]
        if name in self.functions:
            return self.functions[name].applied
        return None

    def symbol_named(self, name):
        obj = self.names.get(name)
        return obj if isinstance(obj, sp.Symbol) else None
