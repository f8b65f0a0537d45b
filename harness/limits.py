"""CPU-time limits on a block of code, for the work a worker does under its claim's timeout."""

from __future__ import annotations

import gc
import signal
from contextlib import contextmanager


class StrategyTimeout(BaseException):
    """Raised inside SymPy by the alarm; a BaseException so that SymPy's own
    `except Exception` blocks cannot swallow it."""


RETRY = 0.05  # CPU seconds between alarms once the limit has passed


@contextmanager
def time_limit(seconds):
    """Interrupt the block after `seconds` of CPU time (main thread of a worker process only).

    CPU time, not wall time: on a loaded machine a strategy gets the same work done before its
    limit, so verdicts do not depend on what else runs. The runner's wall-clock timeout still
    bounds the whole claim.
    """
    if seconds <= 0:
        raise StrategyTimeout()

    def on_alarm(signum, frame):
        raise StrategyTimeout()

    # Python drops an exception raised inside a gc callback, and a pending alarm is delivered in the
    # first Python code that runs after a long C-level collection: the callback. So no callbacks run
    # inside the block (hypothesis's only measures gc time). An exception can still be lost in a
    # __del__, so the alarm repeats every RETRY seconds until the block has ended.
    callbacks = gc.callbacks[:]
    gc.callbacks.clear()
    previous = signal.signal(signal.SIGPROF, on_alarm)
    signal.setitimer(signal.ITIMER_PROF, seconds, RETRY)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, previous)
        gc.callbacks[:0] = callbacks
