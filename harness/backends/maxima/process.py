"""One long-lived Maxima process per worker, fed many requests over pipes.

Each request ends with a sentinel line, has a deadline, and costs only itself when Maxima hangs,
crashes or prints garbage (the process is killed and restarted). Its time is kept in Maxima's CPU
time, so that load does not change verdicts.
"""

from __future__ import annotations

import atexit
import os
import selectors
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass, field
from importlib.resources import files

from harness.backends.maxima.errors import MaximaCrashed, MaximaError, MaximaTimeout, MaximaUnavailable

BINARY = os.environ.get("CLAIMCHECK_MAXIMA", "maxima")

PRELUDE = (files("harness.backends.maxima") / "prelude.mac").read_text(encoding="utf-8")

RESULT_TAG = "@@CC-RESULT@@"
WALL_PER_CPU = 2.0  # a request is cut at its limit in Maxima's CPU time, or at twice the limit in wall time
POLL = 0.1          # seconds between looks at Maxima's CPU time while it computes
MAX_OUTPUT = 64 << 20  # bytes one request may print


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
        assert popen.stdout is not None and popen.stdin is not None  # both are pipes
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
        if p is None:
            return
        try:
            p.selector.close()
        except Exception:
            pass
        for stream in (p.popen.stdin, p.popen.stdout):
            try:  # closes this process's copies of the pipes only; the parent keeps its own
                stream.close() if stream is not None else None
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
                stream.close() if stream is not None else None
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
        p = self._proc
        assert p is not None, "request() starts the process first"
        start, cpu_start = time.monotonic(), p.cpu()

        def charge():
            """Maxima's CPU time, so that load does not change verdicts; but at least half the wall
            time, so that a request which waits without computing is cut too."""
            return max(p.cpu() - cpu_start, (time.monotonic() - start) / WALL_PER_CPU)

        _send(p, f'printf(true, "~%{begin}~%")$\n{code}\nprintf(true, "~%{end}~%")$\n')
        try:
            raw = _read_until(p, end.encode(), charge, max(0.05, timeout))
        finally:
            seconds = charge()
            self.charged += seconds
        return _reply(raw.decode("utf-8", errors="replace"), begin, seconds, tagged)


def _send(p, text):
    try:
        p.popen.stdin.write(text.encode())
        p.popen.stdin.flush()
    except (BrokenPipeError, OSError) as exc:
        raise MaximaCrashed(f"cannot write to maxima: {exc}") from None


def _read_until(p, marker, charge, timeout):
    """Maxima's output up to `marker` (which is consumed), within `timeout` seconds of charge()."""
    while True:
        idx = p.buffer.find(marker)
        if idx >= 0:
            raw = bytes(p.buffer[:idx])
            del p.buffer[:idx + len(marker)]
            return raw
        if charge() >= timeout:
            raise MaximaTimeout(f"no answer within {timeout:.3g} s")
        if not p.selector.select(min(POLL, timeout * WALL_PER_CPU)):
            continue
        try:
            chunk = os.read(p.popen.stdout.fileno(), 1 << 16)
        except BlockingIOError:
            continue
        except OSError as exc:
            raise MaximaCrashed(f"cannot read from maxima: {exc}") from None
        if not chunk:
            p.popen.poll()
            raise MaximaCrashed(f"maxima exited (status {p.popen.returncode})")
        p.buffer.extend(chunk)
        if len(p.buffer) > MAX_OUTPUT:
            raise MaximaCrashed("maxima printed more than 64 MB")


def _reply(out, begin, seconds, tagged):
    """The Reply in a request's output: after its begin marker, one result line and the chatter."""
    b = out.find(begin)
    if b < 0:
        raise MaximaCrashed(f"garbage from maxima: {out[-300:]!r}")
    out = out[b + len(begin):]
    if not tagged:
        return Reply([], out, seconds)
    lines = [line for line in out.splitlines() if line.startswith(RESULT_TAG)]
    chatter = "\n".join(line for line in out.splitlines() if line.strip() and not line.startswith(RESULT_TAG)).strip()
    if len(lines) != 1:
        raise MaximaCrashed(f"garbage from maxima (no result line): {chatter[-300:]!r}")
    return Reply(lines[0][len(RESULT_TAG):].split(RESULT_TAG), chatter, seconds)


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
            out = subprocess.run([shutil.which(BINARY) or BINARY, "--version"], capture_output=True, text=True, timeout=30)
            _VERSION = out.stdout.strip().splitlines()[0] if out.stdout.strip() else None
        except (OSError, subprocess.TimeoutExpired):
            _VERSION = None
    return _VERSION
