"""Random sample points from the declarations, searched and shrunk by hypothesis.

Each declared domain maps to one strategy; a claim's sampler is their
composition. Generic functions are replaced by a parametric family of smooth
functions whose coefficients are sampled like any other variable, so that a
claim "for every f" is tested on many different concrete f.
"""

from __future__ import annotations

import contextlib
import functools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from itertools import combinations_with_replacement
from typing import Any

import sympy as sp
from hypothesis import HealthCheck, Phase, Verbosity, given, reject, seed, settings
from hypothesis import strategies as st
from hypothesis.errors import HypothesisException

from harness.language.symbols import Declaration

try:  # hypothesis >= 6.131 draws, now and then, the literal constants of the "local" modules a process has loaded
    from hypothesis.internal.conjecture import providers as _providers
    from hypothesis.internal.constants_ast import Constants
except ImportError:  # an older hypothesis
    _providers = None
else:  # none for our searches, and our own cache of the constants allowed per kind of draw (its own holds them)
    _NO_CONSTANTS, _POOLS = Constants(), type(_providers.CONSTANTS_CACHE)(1024)


@contextlib.contextmanager
def _points_from_the_seed_alone():
    """The same seed must give the same points in every process. hypothesis also draws the constants of the
    local modules loaded when a search starts: ours when installed editable (not from site-packages), and
    whatever else the process imported. So a Dask worker, which imports other modules of the harness than
    `claimcheck run`, drew other points for the same claim and seed (and shrank a counterexample to another
    point), and an edit of any number in the harness moved the points of every claim. Turned off during
    our searches only, so that a project's own hypothesis tests beside the pytest plugin keep them."""
    if _providers is None:
        yield
        return
    kept = _providers._get_local_constants, _providers.CONSTANTS_CACHE
    _providers._get_local_constants, _providers.CONSTANTS_CACHE = (lambda: _NO_CONSTANTS), _POOLS
    try:
        yield
    finally:
        _providers._get_local_constants, _providers.CONSTANTS_CACHE = kept


EXAMPLES = 3   # valid points a search keeps, to show what was tried
GRID = 10_000  # reals are drawn on a grid of 1e-4: no subnormal trouble, exact in decimal
# Values a counterexample shrinks to first, so that it reads "a = 1, b = 2", not "a = 0.0001".
SIMPLE = [Fraction(v) for v in (1, 2, "1/2", -1, 3, -2, "3/2", "-1/2", 0, 4, -3, 5, "1/4", -4, -5)]


def real_strategy(lo, hi, exclude_zero=False):
    """Reals in [lo, hi]: a quarter simple values, the rest on the grid; shrinking prefers the simple ones."""
    step = GRID
    while (Fraction(hi) - Fraction(lo)) * step < GRID:  # a narrow range (an hbar's): a grid as fine as it needs
        step *= 10
    grid = st.integers(math.ceil(Fraction(lo) * step), math.floor(Fraction(hi) * step)).map(lambda k: Fraction(k, step))
    simple = [v for v in SIMPLE if lo <= v <= hi and not (exclude_zero and v == 0)]
    strategy = st.one_of(st.sampled_from(simple), grid, grid, grid) if simple else grid
    return strategy.filter(lambda v: v != 0) if exclude_zero else strategy


WIDE_EXPONENTS = (-9, 6)  # magnitudes 1e-9 .. 1e7 beyond the default ranges
WIDE_INTEGERS = 3         # integers up to 10**3 in size: a Sum or a factorial of one stays cheap
NEAR = 9                  # points down to 1e-9 from a singular point


def bounds(declaration: Declaration):
    """The hard bounds of a declaration's domain: its explicit range, else the whole domain."""
    if declaration.range is not None:
        lo, hi = declaration.range
    else:
        lo, hi = -math.inf, math.inf
    flags = declaration.flags
    if "positive" in flags:
        lo = max(lo, 1 if declaration.domain == "integer" else 0)
    if "nonnegative" in flags:
        lo = max(lo, 0)
    return lo, hi


def within(lo, hi, exclude_zero=False):
    """Whether a value keeps to the hard bounds (lo excluded only where it is the 0 of a positive)."""
    return lambda v: lo <= v <= hi and not (exclude_zero and v == 0)


def wide_strategy(lo, hi, exclude_zero=False):
    """Exact values on a log scale, both signs where the bounds allow: large, small and tiny magnitudes."""
    top = WIDE_EXPONENTS[1] if math.isinf(max(abs(lo), abs(hi))) else math.floor(math.log10(max(abs(lo), abs(hi))))
    bottom = WIDE_EXPONENTS[0]
    if lo > 0 or hi < 0:  # a range away from 0: its own decades only
        bottom = max(bottom, math.floor(math.log10(min(abs(lo), abs(hi)))))
    exponents = st.integers(min(bottom, top), max(bottom, top))
    signs = [s for s in (1, -1) if (hi > 0 if s > 0 else lo < 0)] or [1]
    value = st.builds(lambda sign, m, e: sign * Fraction(m, 1000) * Fraction(10) ** e,
                      st.sampled_from(signs), st.integers(1000, 9999), exponents)
    return value.filter(within(lo, hi, exclude_zero))


def near_strategy(points, lo, hi, exclude_zero=False):
    """Points at 10^-1 .. 10^-NEAR on either side of the expression's singular points."""
    value = st.builds(lambda c, sign, k: c + sign * Fraction(1, 10 ** k),
                      st.sampled_from(points), st.sampled_from((1, -1)), st.integers(1, NEAR))
    return value.filter(within(lo, hi, exclude_zero))


def integer_strategy(declaration: Declaration):
    """The default range, then integers beyond it on a log scale, within the hard bounds."""
    lo, hi = bounds(declaration)
    default_lo, default_hi = declaration.sampling_range
    keep = within(lo, hi, exclude_zero="nonzero" in declaration.flags)
    core = st.integers(math.ceil(max(lo, default_lo)), math.floor(min(hi, default_hi))).filter(keep)
    if declaration.range is not None:
        return core
    wide = st.integers(1, WIDE_INTEGERS).flatmap(lambda k: st.integers(-10 ** k, 10 ** k))
    return st.one_of(core, wide.filter(keep))


def strategy_for(declaration: Declaration, special=()):
    """The one strategy a declaration maps to: mostly its sampling range (simple values first, for
    shrinking), a fifth over the whole domain on a log scale, and points near the singular points."""
    return _strategy(declaration.flags, declaration.range, tuple(special))


@functools.lru_cache(maxsize=1024)
def _strategy(flags, range_, special):
    """Built once per distinct declaration (its name plays no part): a strategy is an immutable value that
    hypothesis validates once, and a claim's generic functions alone have dozens of coefficients alike."""
    declaration = Declaration("_", flags, range_)
    lo, hi = declaration.sampling_range
    domain = declaration.domain
    if domain == "integer":
        return integer_strategy(declaration)
    if domain == "positive":
        lo = max(lo, 0)
    elif domain == "nonnegative":
        lo = max(lo, 0)
    exclude_zero = domain in ("positive", "nonzero")
    core = real_strategy(lo, hi, exclude_zero=exclude_zero)
    hard_lo, hard_hi = bounds(declaration)
    wide = [wide_strategy(hard_lo, hard_hi, exclude_zero)]
    if special and domain != "complex":
        wide.append(near_strategy(list(special), hard_lo, hard_hi, exclude_zero))
    if domain == "complex":
        part = st.one_of(core, *wide)
        return st.tuples(part, part)
    return st.one_of(core, *wide)


def domain_size(declarations):
    """How many distinct points there are, when every variable is an integer; else None."""
    size = 1
    for d in declarations:
        if d.domain != "integer":
            return None
        lo, hi = bounds(d)
        if math.isinf(lo) or math.isinf(hi):
            return None
        size *= max(0, math.floor(hi) - math.ceil(lo) + 1)
    return size


MAX_SINGULAR_BASES = 40


def singular_points(exprs, symbols):
    """symbol -> the real points where a denominator, a log's or a root's argument of one variable
    vanishes (a pole or a branch point): where claims that hold elsewhere tend to break."""
    bases = set()
    for e in exprs:
        for node in sp.preorder_traversal(e):
            if isinstance(node, sp.Pow) and node.exp.is_number and not (node.exp.is_integer and node.exp > 0):
                bases.add(node.base)
            elif isinstance(node, sp.log):
                bases.add(node.args[0])
            if len(bases) > MAX_SINGULAR_BASES:
                break
    points = {}
    for base in bases:
        while isinstance(base, (sp.Abs, sp.sign)):  # 1/|x - c|: the pole is still at x = c
            base = base.args[0]
        free = base.free_symbols
        if len(free) != 1 or next(iter(free)) not in symbols:
            continue
        (s,) = free
        try:
            poly = sp.Poly(base, s)
            roots = poly.real_roots() if poly.degree() <= 4 and poly.is_univariate else []
        except (sp.PolynomialError, sp.GeneratorsNeeded, NotImplementedError, ValueError):
            continue
        for r in roots:
            exact = Fraction(str(r)) if r.is_Rational else Fraction(str(sp.Float(r, 20))).limit_denominator(10 ** 15)
            points.setdefault(s, set()).add(exact)
    return {s: sorted(p) for s, p in points.items()}


@dataclass
class FunctionFamily:
    """f(u1..un) = a0 + sum a_i u_i + sum b_ij u_i u_j + c sin(sum k_i u_i + phi) + d exp(sum g_i u_i)."""

    template: sp.Lambda
    coefficients: dict  # coefficient symbol -> Declaration

    @classmethod
    def for_function(cls, generic):
        name, n = generic.name, len(generic.args)
        u = sp.symbols(f"_u0:{n}", real=True)
        coeffs = {}
        # A function declared complex takes complex values: its coefficients are complex.
        domain = {"complex"} if generic.declaration.domain == "complex" else {"real"}

        def coefficient(label, rng=(-2.0, 2.0)):
            symbol = sp.Symbol(f"{name}.{label}", **({"real": True} if domain == {"real"} else {}))
            coeffs[symbol] = Declaration(symbol.name, flags=frozenset(domain), range=rng)
            return symbol

        body = coefficient("a0")
        body += sum(coefficient(f"a{i + 1}") * u[i] for i in range(n))
        body += sum(coefficient(f"b{i + 1}{j + 1}", (-1.0, 1.0)) * u[i] * u[j]
                    for i, j in combinations_with_replacement(range(n), 2))
        phase = sum((coefficient(f"k{i + 1}") * u[i] for i in range(n)), coefficient("phi", (-3.0, 3.0)))
        body += coefficient("c") * sp.sin(phase)
        growth = sum(coefficient(f"g{i + 1}", (-0.5, 0.5)) * u[i] for i in range(n))
        body += coefficient("d", (-1.0, 1.0)) * sp.exp(growth)
        return cls(sp.Lambda(u, body), coeffs)

    def describe(self, generic, point):
        """The concrete function at a sample point, for a counterexample.

        Coefficients that are not in the point did not matter (they dropped out): they show as 0.
        """
        exact = lambda v: sp.Rational(v[0]) + sp.I * sp.Rational(v[1]) if isinstance(v, tuple) else sp.Rational(v)
        values = {s: exact(point.get(s, 0)) for s in self.coefficients}
        args = list(generic.args)
        body = self.template.expr.xreplace(values).xreplace(dict(zip(self.template.signature, args)))
        return f"{generic.name}({', '.join(map(str, args))}) = {body}"


def concretize(exprs, table):
    """Replace every generic function by its family; return the new expressions and the families used."""
    families = {}
    for generic in table.functions.values():
        if any(e.has(generic.function) for e in exprs):
            families[generic.name] = FunctionFamily.for_function(generic)
    if not families:
        return list(exprs), families
    replaced = []
    for e in exprs:
        for name, family in families.items():
            e = e.replace(table.functions[name].function, family.template)
        replaced.append(e.doit(deep=True) if e.has(sp.Derivative, sp.Subs) else e)
    return replaced, families


class _Found(Exception):
    def __init__(self, point, info):
        self.point, self.info = point, info


class _Enough(BaseException):
    """Enough points agree: not an Exception, so that hypothesis stops at once instead of shrinking it."""


@dataclass
class SearchResult:
    valid: int
    point: dict | None = None   # the shrunk counterexample, symbol -> value
    info: Any = None            # what the probe said of it
    error: str | None = None
    needed: int = 0             # valid points the engine asks for (fewer when the domain is small)
    counterexample: dict | None = None  # the point as the report shows it
    rests_on_integral: bool = False     # the values came from quadratures: a counterexample may be a missed peak
    examples: list = field(default_factory=list)  # the first valid points, for `claimcheck explain`
    stopped: bool = False  # it stopped at `enough` valid points: a search of all its samples may go on
    failures: list = field(default_factory=list)  # (point, info) of each failure met, the first found to the shrunk


def search(probe, declarations: dict, *, samples: int, seed_value: int, shrink: bool = True,
           special=None, enough: int | None = None) -> SearchResult:
    """Look for a point where probe(point) returns a failure.

    probe returns None (invalid point: rejected), True (agrees) or a truthy
    non-True object describing a confirmed failure. Deterministic for a seed.
    special: symbol -> singular points to sample near.
    enough: stop once that many valid points agree. The points tried are the first ones of the whole
    search of `samples` (the same seed), so that a later whole search meets them again first.
    """
    symbols = list(declarations)
    special = special or {}
    strategy = (st.tuples(*[strategy_for(declarations[s], special.get(s, ())) for s in symbols])
                if symbols else st.just(()))
    counted, examples, failures = {"valid": 0}, [], []

    def check(values):
        point = dict(zip(symbols, values))
        outcome = probe(point)
        if outcome is None:
            reject()
        if outcome is not True:
            if not failures or failures[-1][0] != point:  # hypothesis runs the shrunk one once more at the end
                failures.append((point, outcome))
            raise _Found(point, outcome)
        counted["valid"] += 1
        if len(examples) < EXAMPLES:
            examples.append(point)
        if enough is not None and counted["valid"] >= enough and not failures:  # never cut a shrink
            raise _Enough

    runner = settings(max_examples=max(1, samples), database=None, deadline=None, derandomize=False,
                      suppress_health_check=list(HealthCheck), verbosity=Verbosity.quiet,
                      phases=(Phase.generate, Phase.shrink) if shrink else (Phase.generate,),
                      report_multiple_bugs=False, print_blob=False)(
        seed(seed_value)(given(strategy)(check)))
    try:
        with _points_from_the_seed_alone():
            runner()
    except _Found as found:
        return SearchResult(counted["valid"], found.point, found.info, examples=examples, failures=failures)
    except _Enough:
        return SearchResult(counted["valid"], examples=examples, stopped=True)
    except HypothesisException as exc:  # Unsatisfiable: nothing valid at all
        return SearchResult(counted["valid"], error=type(exc).__name__, examples=examples)
    return SearchResult(counted["valid"], examples=examples)
