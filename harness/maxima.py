"""The Maxima backend: a second computer algebra system that cross-checks SymPy.

Three parts, usable on their own:

- MaximaPrinter / to_maxima(): SymPy expressions in jet form (plain symbols,
  generic functions and their derivatives, integrals, sums, limits) printed as
  Maxima syntax, one _print_<Node> method per node type. A node it does not
  know raises MaximaTranslationError: nothing is silently mistranslated.
- MaximaSession / session(): one long-lived Maxima process per worker process,
  started lazily and fed many requests over pipes. Each request ends with a
  sentinel line, has a deadline, and costs only itself when Maxima hangs,
  crashes or prints garbage (the process is killed and restarted).
- prove_zero(): a ladder of Maxima strategies (ratsimp, trigsimp, trigreduce,
  ...), each under its own time limit, returning harness.symbolic.SymbolicResult
  with backend="maxima".

Semantics. Maxima is run with domain:complex and logexpand:false so that powers
and logarithms keep SymPy's principal branches; radcan and logcontract, which
silently pick branches (radcan(sqrt(x*y) - sqrt(x)*sqrt(y)) = 0), are only
tried when SymPy knows every radicand and log argument to be positive. A
symbol that SymPy does not know to be real is declared complex in Maxima
(Maxima's default is real). Questions Maxima would ask ("Is x positive?")
are turned into errors, so a request never waits for an answer.
"""

from __future__ import annotations

import atexit
import os
import re
import selectors
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass, field

import mpmath
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.printer import Printer

from harness.symbolic import SymbolicResult

BINARY = os.environ.get("CLAIMCHECK_MAXIMA", "maxima")
BACKEND = "maxima"


class MaximaError(Exception):
    """Base class of the errors of this backend."""


class MaximaTranslationError(MaximaError):
    """A SymPy node that the printer does not know how to translate."""


class MaximaUnavailable(MaximaError):
    """No maxima binary."""


class MaximaTimeout(MaximaError):
    """A request ran over its time limit; the process was killed."""


class MaximaCrashed(MaximaError):
    """The process died, or its output could not be read."""


# --------------------------------------------------------------------------------------
# translation
# --------------------------------------------------------------------------------------

_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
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
        terms = list(expr.as_ordered_terms())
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
        head = f"{self._quote('cc_limit')}({self._print(e)}, {self._print(z)}, {self._print(z0)}"  # see PRELUDE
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


# --------------------------------------------------------------------------------------
# assumptions
# --------------------------------------------------------------------------------------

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
    for c in conditions:
        out.extend(_condition_code(c, printer))
    return out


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


# --------------------------------------------------------------------------------------
# the process
# --------------------------------------------------------------------------------------

# Run once when a process starts. The Lisp line makes any question Maxima would ask
# the user ("Is x positive, negative or zero?") an ordinary, catchable error.
PRELUDE = r"""
display2d: false$
linel: 100000$
ratprint: false$
domain: complex$
logexpand: false$
simpsum: true$
fpprec: 40$
:lisp (defun retrieve (msg flag) (declare (ignore msg flag)) (merror "claimcheck: maxima asked a question"))
cc_classify(r) := block([v],
  if r = 0 then return("zero"),
  if not freeof(nounify(integrate), nounify(sum), nounify(limit), nounify(cc_limit), nounify(product), nounify(diff),
                nounify(at), r)
    then return("unknown"),
  if listofvars(r) # [] then return("unknown"),
  v: errcatch(bfloat(cabs(rectform(r)))),
  if v # [] and bfloatp(first(v)) and first(v) > 1b-20 then "nonzero" else "unknown")$
/* A limit that does not exist (und, ind, infinity) or is infinite is no value: a fresh symbol, so that
   und - und, which Maxima simplifies to 0, cannot prove two such limits equal. */
cc_limit([a]) := block([v: apply(limit, a)],
  if freeof(und, ind, infinity, inf, minf, v) then v else gensym("cc_no_limit_"))$
cc_positive(b) := block([s: errcatch(is(b > 0))], s # [] and first(s) = true)$
cc_unsafe_ops: [asin, acos, atan, acot, asec, acsc, asinh, acosh, atanh, acoth, atan2, abs, signum, realpart,
  imagpart, conjugate, carg, cc_sign, floor, ceiling, unit_step, max, min]$
cc_safe(e) := block([inflag: true], cc_safe1(e))$
cc_safe1(e) := if mapatom(e) then not (symbolp(e) and featurep(e, complex))
  else if op(e) = "^" then
    (cc_safe1(part(e, 1)) and cc_safe1(part(e, 2))
     and (part(e, 1) = %e or integerp(part(e, 2)) or cc_positive(part(e, 1))))
  else if op(e) = log then (cc_safe1(part(e, 1)) and cc_positive(part(e, 1)))
  else if member(op(e), cc_unsafe_ops) then false
  else every(cc_safe1, args(e))$
cc_real(e) := block([inflag: true], cc_real1(e))$
cc_real1(e) := if mapatom(e) then (not symbolp(e) or constantp(e) or featurep(e, real) or featurep(e, integer))
  else if op(e) = "^" then
    (cc_real1(part(e, 1)) and cc_real1(part(e, 2)) and (integerp(part(e, 2)) or integerp(2*part(e, 2))))
  else if op(e) = log or (member(op(e), cc_unsafe_ops) and not member(op(e), [abs, signum])) then false
  else every(cc_real1, args(e))$
cc_sign(z) := if z = 0 then 0 else z/abs(z)$
cc_show(r) := block([s: string(r)], if slength(s) > 2000 then concat(substring(s, 1, 2000), " ...") else s)$
cc_ctx_n: 0$
cc_begin() := (cc_ctx_n: cc_ctx_n + 1, supcontext(concat(cc_ctx_, cc_ctx_n), initial))$
cc_end() := if member(concat(cc_ctx_, cc_ctx_n), contexts) then killcontext(concat(cc_ctx_, cc_ctx_n))$
"""

RESULT_TAG = "@@CC-RESULT@@"
WALL_PER_CPU = 2.0  # a request is cut at its limit in Maxima's CPU time, or at twice the limit in wall time
POLL = 0.1          # seconds between looks at Maxima's CPU time while it computes


@dataclass
class Reply:
    """What one request printed: the result line's fields, and everything else (warnings, errors)."""

    fields: list
    chatter: str
    seconds: float


@dataclass
class _Process:
    popen: subprocess.Popen
    owner: int                  # os.getpid() of the process that started it
    selector: selectors.BaseSelector
    buffer: bytearray = field(default_factory=bytearray)
    borrower: int | None = None  # the forked worker using a lent process, if not its owner
    pids: list = field(default_factory=list)  # the processes of its group, whose CPU time is its time

    def cpu(self):
        return sum(_cpu_of(pid) for pid in self.pids or [self.popen.pid])


_TICK = os.sysconf("SC_CLK_TCK")


def _stat(pid):
    with open(f"/proc/{pid}/stat", "rb") as f:
        return f.read().rsplit(b")", 1)[1].split()  # fields from the state on: the name may hold spaces


def _cpu_of(pid):
    """User + system CPU seconds of one process (0 once it is gone)."""
    try:
        fields = _stat(pid)
        return (int(fields[11]) + int(fields[12])) / _TICK
    except (OSError, IndexError, ValueError):
        return 0.0


def _group(pgid):
    """The processes of Maxima's process group: the Lisp image, and a wrapper script if there is one."""
    pids = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if int(_stat(entry)[2]) == pgid:
                    pids.append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    return pids


def _selector(popen):
    selector = selectors.DefaultSelector()
    selector.register(popen.stdout, selectors.EVENT_READ)
    return selector


class MaximaSession:
    """One Maxima process, started lazily, restarted after a crash, a timeout or garbage.

    request(code, timeout) runs Maxima statements and returns the fields of the
    line they print with cc_result(...). A forked child does not use its parent's
    process, unless the session is lent (lend=True): the runner keeps one lent
    session per job slot, so that one process serves the claims of that slot one
    worker at a time, and checks it with settle() after each worker.
    """

    def __init__(self, binary=None, start_timeout=30.0, lend=False):
        self.binary = binary or BINARY
        self.start_timeout = start_timeout
        self.lend = lend
        self._proc: _Process | None = None
        self._counter = 0
        self.generation = 0      # incremented at every (re)start: state kept in Maxima is gone
        self.restarts = 0
        self.last_error: str | None = None
        self.charged = 0.0       # seconds charged to requests so far: the clock of the backend's budgets

    # lifecycle -------------------------------------------------------------------------

    @property
    def pid(self):
        p = self._proc
        return p.popen.pid if p is not None and (p.owner == os.getpid() or self.lend) else None

    def alive(self):
        p = self._proc
        if p is None:
            return False
        if p.owner == os.getpid():
            return p.popen.poll() is None
        if not self.lend:
            return False
        try:  # not our child: poll() cannot see it, a signal 0 can
            os.kill(p.popen.pid, 0)
            return True
        except OSError:
            return False

    def start(self):
        """Start the process now (the runner does, before it lends the session to a worker)."""
        self._ensure()

    def _spawn(self):
        path = shutil.which(self.binary)
        if path is None:
            raise MaximaUnavailable(f"no {self.binary!r} binary on PATH")
        popen = subprocess.Popen([path, "--very-quiet", "--disable-readline"], stdin=subprocess.PIPE,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True,
                                 preexec_fn=_die_with_parent)
        os.set_blocking(popen.stdout.fileno(), False)
        self._proc = _Process(popen, os.getpid(), _selector(popen))
        self.generation += 1
        try:
            self._exchange(PRELUDE, self.start_timeout, tagged=False)
        except MaximaError:
            self._kill()
            raise
        self._proc.pids = _group(popen.pid)

    def _ensure(self):
        p = self._proc
        if p is not None and p.owner != os.getpid():
            if self.lend and p.borrower != os.getpid():
                # Borrowed through fork: our own selector (an inherited epoll is shared) and buffer.
                self._proc = _Process(p.popen, p.owner, _selector(p.popen), borrower=os.getpid(), pids=p.pids)
            elif not self.lend:
                self._forget()
        if self._proc is not None and not self.alive():
            self._kill()
        if self._proc is None:
            self._spawn()

    def _forget(self):
        """Drop an inherited process without waiting for it: it is the parent's child, not ours."""
        p, self._proc = self._proc, None
        try:
            p.selector.close()
        except Exception:
            pass
        for stream in (p.popen.stdin, p.popen.stdout):
            try:  # closes this process's copies of the pipes only; the parent keeps its own
                stream.close()
            except OSError:
                pass
        p.popen.returncode = 0  # never wait for or reap the parent's child from here

    def _kill(self):
        p = self._proc
        if p is None:
            return
        if p.owner != os.getpid():
            if self.lend:  # a borrowed process in an unknown state: stop it; its owner's settle() restarts it
                try:
                    os.killpg(p.popen.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
            self._forget()
            return
        self._proc = None
        try:
            os.killpg(p.popen.pid, signal.SIGKILL)  # its own session: the group is Maxima alone
        except (ProcessLookupError, PermissionError):
            pass
        try:
            p.popen.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass
        for stream in (p.popen.stdin, p.popen.stdout):
            try:
                stream.close()
            except Exception:
                pass
        try:
            p.selector.close()
        except Exception:
            pass

    def settle(self, timeout=5.0):
        """After a worker used this lent session: keep the process if it answers in step, else start a
        new one. Never raises: if Maxima cannot start, the next worker starts its own."""
        try:
            if self.alive():
                self.request(result_statement('"ready"'), timeout)
                return
        except MaximaError:
            pass
        self.restart_quietly()

    def restart_quietly(self):
        """A new process (the old one may be in the middle of a killed worker's request); never raises."""
        try:
            self.restart()
        except MaximaError:
            pass

    def close(self):
        """Stop the process if this process started it; a borrowed one is only let go."""
        if self._proc is not None and self._proc.owner != os.getpid():
            self._forget()
        else:
            self._kill()

    def restart(self):
        self._kill()
        self.restarts += 1
        self._ensure()

    # requests --------------------------------------------------------------------------

    def request(self, code: str, timeout: float) -> Reply:
        """Run Maxima statements (each ending in ; or $). They report with cc_result(...)."""
        self._ensure()
        try:
            return self._exchange(code, timeout, tagged=True)
        except MaximaError as exc:
            self.last_error = str(exc)
            self._kill()
            self.restarts += 1
            raise

    def _exchange(self, code, timeout, *, tagged):
        self._counter += 1  # with the pid: a lent process's markers never repeat across its workers
        end = f"@@CC-END-{os.getpid()}-{self._counter}@@"
        begin = f"@@CC-BEGIN-{os.getpid()}-{self._counter}@@"
        text = (f'printf(true, "~%{begin}~%")$\n{code}\n'
                f'printf(true, "~%{end}~%")$\n')
        p = self._proc
        start, cpu_start = time.monotonic(), p.cpu()
        timeout = max(0.05, timeout)

        def charge():
            """Maxima's CPU time, so that load does not change verdicts; but at least half the wall
            time, so that a request which waits without computing is cut too."""
            return max(p.cpu() - cpu_start, (time.monotonic() - start) / WALL_PER_CPU)

        try:
            p.popen.stdin.write(text.encode())
            p.popen.stdin.flush()
        except (BrokenPipeError, OSError) as exc:
            raise MaximaCrashed(f"cannot write to maxima: {exc}") from None
        marker = end.encode()
        while True:
            idx = p.buffer.find(marker)
            if idx >= 0:
                raw = bytes(p.buffer[:idx])
                del p.buffer[:idx + len(marker)]
                break
            if charge() >= timeout:
                self.charged += charge()
                raise MaximaTimeout(f"no answer within {timeout:.3g} s")
            events = p.selector.select(min(POLL, timeout * WALL_PER_CPU))
            if not events:
                continue
            try:
                chunk = os.read(p.popen.stdout.fileno(), 1 << 16)
            except BlockingIOError:
                continue
            except OSError as exc:
                self.charged += charge()
                raise MaximaCrashed(f"cannot read from maxima: {exc}") from None
            if not chunk:
                self.charged += charge()
                p.popen.poll()
                raise MaximaCrashed(f"maxima exited (status {p.popen.returncode})")
            p.buffer.extend(chunk)
            if len(p.buffer) > 64 << 20:
                raise MaximaCrashed("maxima printed more than 64 MB")
        seconds = charge()
        self.charged += seconds
        out = raw.decode("utf-8", errors="replace")
        b = out.find(begin)
        if b < 0:
            raise MaximaCrashed(f"garbage from maxima: {out[-300:]!r}")
        out = out[b + len(begin):]
        if not tagged:
            return Reply([], out, seconds)
        lines = [l for l in out.splitlines() if l.startswith(RESULT_TAG)]
        chatter = "\n".join(l for l in out.splitlines() if l.strip() and not l.startswith(RESULT_TAG)).strip()
        if len(lines) != 1:
            raise MaximaCrashed(f"garbage from maxima (no result line): {chatter[-300:]!r}")
        fields = lines[0][len(RESULT_TAG):].split(RESULT_TAG)
        return Reply(fields, chatter, seconds)


_RESULT_CALL = f'printf(true, "~%{RESULT_TAG}~{{~a~^{RESULT_TAG}~}}~%", ['  # printf of a list, tag-separated


def result_statement(*maxima_values):
    """A Maxima statement printing the result line: the values (strings or expressions) tag-separated."""
    return _RESULT_CALL + ", ".join(maxima_values) + "])$"


def _die_with_parent():
    """In the child before exec: get SIGKILL when the worker that started Maxima dies."""
    try:
        import ctypes
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:
        pass


_SESSION: MaximaSession | None = None


def session() -> MaximaSession:
    """This process's session (a forked child gets a fresh one, unless the session is lent)."""
    global _SESSION
    if _SESSION is None:
        _SESSION = MaximaSession()
    return _SESSION


def use_session(s: MaximaSession | None) -> MaximaSession | None:
    """Make `s` the session that session() returns here and in children forked from now on; the
    previous one is returned, to be put back."""
    global _SESSION
    previous, _SESSION = _SESSION, s
    return previous


@atexit.register
def shutdown():
    """Stop this process's Maxima, if it started one."""
    if _SESSION is not None:
        _SESSION.close()


def available() -> bool:
    """Is there a maxima binary? (CLAIMCHECK_MAXIMA names another one.)"""
    return shutil.which(BINARY) is not None


_VERSION = None


def version() -> str | None:
    """'Maxima 5.46.0 (GCL)', for the report; None when maxima is not installed."""
    global _VERSION
    if _VERSION is None and available():
        try:
            out = subprocess.run([shutil.which(BINARY), "--version"], capture_output=True, text=True, timeout=30)
            _VERSION = out.stdout.strip().splitlines()[0] if out.stdout.strip() else None
        except (OSError, subprocess.TimeoutExpired):
            _VERSION = None
    return _VERSION


# --------------------------------------------------------------------------------------
# prove_zero
# --------------------------------------------------------------------------------------

# (name, Maxima expression of cc_e); cc_skip means "not applicable here". The branch-choosing ones (radcan, logcontract) run
# only when cc_safe(cc_e) holds: every non-integer power has a base Maxima knows to be
# positive, every log a positive argument, no inverse function, no complex symbol;
# factor-real only when cc_real(cc_e) holds (see there).
STRATEGIES = (
    ("ratsimp", "ratsimp(cc_e)"),
    ("trigsimp", "trigsimp(ratsimp(cc_e))"),
    # trigreduce simplifies asin(sin(x)) to x (whatever triginverses says): not with inverse functions
    ("trigreduce", ("if freeof(asin, acos, atan, acot, asec, acsc, asinh, acosh, atanh, acoth, atan2, cc_e) "
                    "then ratsimp(trigreduce(cc_e)) else cc_skip")),
    ("trigexpand", "trigsimp(ratsimp(trigexpand(cc_e)))"),
    ("exponentialize", "ratsimp(rectform(exponentialize(cc_e)))"),
    ("fullratsimp", "fullratsimp(cc_e)"),
    ("algebraic", "ev(fullratsimp(cc_e), algebraic: true)"),
    ("rectform", "trigsimp(ratsimp(rectform(cc_e)))"),
    ("factor", "factor(cc_e)"),
    # sqrt(u^2) = abs(u), decided by the assumptions: sound only when every symbol is real and every
    # root a square root (domain: real would take (-8)^(1/3) as -2, SymPy's principal root is not)
    ("factor-real", "if cc_real(cc_e) then ratsimp(ev(scanmap(factor, cc_e), domain: real)) else cc_skip"),
    # and then radicands polynomial in sin and cos made canonical (cc_real excludes inverse functions)
    ("factor-real-trigreduce",
     "if cc_real(cc_e) then ratsimp(trigreduce(ev(scanmap(factor, cc_e), domain: real))) else cc_skip"),
    ("radcan", "if cc_safe(cc_e) then radcan(cc_e) else cc_skip"),
    ("logcontract", "if cc_safe(cc_e) then ratsimp(radcan(logcontract(cc_e))) else cc_skip"),
    ("exponentialize-radcan", "block([cc_x: exponentialize(cc_e)], if cc_safe(cc_x) then radcan(cc_x) else cc_skip)"),
)


QUICK_STRATEGIES = ("ratsimp", "trigsimp")


def prove(difference, where, *, budget, per_strategy, quick=False) -> SymbolicResult:
    """The backend's entry point (quick: the cheap strategies only, integrals unevaluated)."""
    return prove_zero(difference, budget=budget, per_strategy=per_strategy, assumptions=where,
                      strategies=QUICK_STRATEGIES if quick else None)


def prove_zero(difference, *, budget, per_strategy, assumptions=(), strategies=None,
               maxima: MaximaSession | None = None) -> SymbolicResult:
    """Reduce `difference` to 0 in Maxima with the first strategy that can, within `budget` seconds.

    `assumptions` are `where` conditions (SymPy relations); symbol assumptions
    (positive, integer, real, ...) come from the symbols themselves. The result
    is "zero" (strategy: the one that did it), "nonzero" (Maxima reduced it to a
    nonzero number) or "unknown"; the residue says why when nothing decided.
    strategies: names from STRATEGIES to try (default all); with a subset, integrals,
    sums and limits are not evaluated.
    """
    maxima = maxima or session()
    start = maxima.charged
    elapsed = lambda: maxima.charged - start  # the seconds charged to this proof's requests

    def result(verdict, strategy=None, residue=None):
        return SymbolicResult(verdict, strategy, elapsed(), backend=BACKEND, residue=residue)

    difference = sp.sympify(difference)
    if difference == 0:
        return result("zero", "as written")
    if not available():
        return result("unknown", residue="maxima is not installed")
    names = NameTable()
    try:
        expr_code = to_maxima(difference, names)
        setup = assumption_code([difference], assumptions, names)
    except MaximaTranslationError as exc:
        return result("unknown", residue=f"not translated: {exc}")
    except Exception as exc:  # a SymPy failure while inspecting the expression
        return result("unknown", residue=f"not translated: {type(exc).__name__}: {exc}")
    notes = []
    context = "cc_begin()$\n" + "".join(f"errcatch({s})$\n" for s in setup)

    # Step 0: load the expression, evaluate nouns (integrals, sums, limits) if any, classify.
    has_nouns = strategies is None and difference.has(sp.Integral, sp.Sum, sp.Limit, sp.Product)
    load = f"cc_e0: {expr_code}$\n"
    if has_nouns:
        load += "cc_ev: errcatch(ev(cc_e0, nouns))$\ncc_e0: if cc_ev = [] then cc_e0 else first(cc_ev)$\n"
    ladder = [("as written" if not has_nouns else "nouns", "cc_e0")]
    ladder += [(name, code) for name, code in STRATEGIES if strategies is None or name in strategies]
    generation, loaded_with_nouns = None, has_nouns
    last_residue = None
    for name, code in ladder:
        remaining = budget - elapsed()
        if remaining <= 0:
            notes.append("budget exhausted")
            break
        limit = min(per_strategy, remaining)
        try:
            if maxima.generation != generation or not maxima.alive():
                # A fresh process (first use or after a restart): set up the context and the expression.
                # After a timeout in the noun evaluation, load the expression as written.
                body = load if loaded_with_nouns else f"cc_e0: {expr_code}$\n"
                reply = maxima.request("kill(cc_e0, cc_e, cc_r)$\ncc_end()$\n" + context + body
                                       + result_statement('"loaded"'), limit)
                generation = maxima.generation
                limit = min(per_strategy, budget - elapsed())
                if limit <= 0:
                    break
            reply = maxima.request(
                f"cc_e: cc_e0$\ncc_r: errcatch({code})$\n"
                + result_statement('if cc_r = [] then "error" elseif first(cc_r) = cc_skip then "skipped" '
                                   'else cc_classify(first(cc_r))',
                                   'if cc_r = [] then "" else cc_show(first(cc_r))'), limit)
        except MaximaTimeout:
            notes.append(f"{name}: timeout")
            if name in ("nouns",):
                loaded_with_nouns = False
            continue
        except MaximaCrashed as exc:
            notes.append(f"{name}: {exc}")
            continue
        except MaximaUnavailable as exc:
            return result("unknown", residue=str(exc))
        verdict, shown = (reply.fields + ["", ""])[:2]
        if verdict in ("zero", "nonzero"):
            _cleanup(maxima)
            return result(verdict, name, residue=names.show(shown) if verdict == "nonzero" else None)
        if verdict == "error":
            notes.append(f"{name}: maxima error {names.show(reply.chatter)[-200:]!r}")
        elif verdict == "unknown":
            last_residue = names.show(shown)
        elif verdict == "skipped":
            pass  # a branch-choosing strategy on an expression where it is not known to be safe
        else:
            notes.append(f"{name}: garbage {verdict[:100]!r}")
    _cleanup(maxima)
    residue = "; ".join(([f"residue: {last_residue[:500]}"] if last_residue else []) + notes) or None
    return result("unknown", residue=residue)


def _cleanup(maxima):
    """Forget the claim's facts and values (the next request starts from a clean context)."""
    if maxima.alive():
        try:
            maxima.request("kill(cc_e0, cc_e, cc_r)$\ncc_end()$\n" + result_statement('"clean"'), 5.0)
        except MaximaError:
            pass


# --------------------------------------------------------------------------------------
# numeric values (for cross-checking the translation against mpmath)
# --------------------------------------------------------------------------------------

def _exact(value):
    """A sample value as an exact SymPy number."""
    from fractions import Fraction
    if isinstance(value, tuple):
        return _exact(value[0]) + sp.I * _exact(value[1])
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, (mpmath.mpf, float)):
        return sp.Rational(sp.Float(value, 60))
    if isinstance(value, mpmath.mpc):
        return _exact(value.real) + sp.I * _exact(value.imag)
    return sp.sympify(value)


def _bfloat_to_mpf(text):
    text = text.strip()
    if not re.fullmatch(r"-?[0-9.]+(b[-+]?[0-9]+)?|-?[0-9]+", text):
        raise MaximaCrashed(f"not a number: {text!r}")
    return mpmath.mpf(text.replace("b", "e"))


def evaluate(expr, point, *, dps=30, timeout=30.0, maxima: MaximaSession | None = None):
    """Maxima's value of expr at point (symbol -> number), as an mpmath number at `dps` digits.

    The point is substituted in Maxima (so that Maxima's own functions are what
    is evaluated); integrals, sums and limits are evaluated symbolically first.
    Raises MaximaError when there is no numeric value.
    """
    names = NameTable()
    expr = sp.sympify(expr)
    code = to_maxima(expr, names)
    declarations = "".join(f"errcatch({s})$\n" for s in assumption_code([expr], (), names))
    subs = ", ".join(f"{names.symbol(s)} = {to_maxima(_exact(v), names)}" for s, v in point.items())
    maxima = maxima or session()
    request = (
        "cc_end()$\ncc_begin()$\n" + declarations +
        f"cc_r: errcatch(block([fpprec: {dps + 15}, cc_v],\n"
        f"  cc_v: subst([{subs}], {code}),\n"
        f"  cc_v: ev(cc_v, nouns),\n"
        f"  cc_v: rectform(bfloat(cc_v)),\n"
        f"  [bfloat(realpart(cc_v)), bfloat(imagpart(cc_v))]))$\n"
        "cc_end()$\n"
        + result_statement('if cc_r = [] then "error" else "ok"',
                           'if cc_r = [] then "" else string(first(cc_r)[1])',
                           'if cc_r = [] then "" else string(first(cc_r)[2])'))
    reply = maxima.request(request, timeout)
    status, re_text, im_text = (reply.fields + ["", "", ""])[:3]
    if status != "ok":
        raise MaximaError(f"maxima could not evaluate it: {names.show(reply.chatter)[-300:]}")
    with mpmath.workdps(dps):
        re_v, im_v = _bfloat_to_mpf(re_text), _bfloat_to_mpf(im_text)
        return re_v if im_v == 0 else mpmath.mpc(re_v, im_v)
