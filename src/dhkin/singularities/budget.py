r"""The time limit and the progress messages of one singularity analysis.

:func:`dhkin.singularities.analyse` runs inside a :class:`Budget`: each step names its stage
(:meth:`Budget.stage`), the long loops (the cofactor expansion, the minors, the factors,
the numeric descents) call :meth:`Budget.check` (or :meth:`Budget.tick` with "k of m") as
they go, and when the limit is reached :class:`AnalysisTimeout` says what was done. A single
step of sympy (one factorisation of a large polynomial) cannot call back, so in the main
thread of a Unix process a real-time timer (``signal.setitimer``) raises the same exception
inside it; the previous ``SIGALRM`` handler and timer are restored on exit.

Progress messages go to the caller's ``progress(message)``: every stage, and the "k of m"
ticks at most once per :data:`TICK_SECONDS`.
"""

from __future__ import annotations

import math
import signal
import threading
import time
from collections.abc import Callable

__all__ = ["AnalysisTimeout", "Budget", "checked_time_limit", "TICK_SECONDS",
           "LONGEST_TIMER"]

#: Not a tolerance: the shortest interval (s) between two "k of m" progress messages.
TICK_SECONDS = 0.5
#: Not a tolerance: a time limit (s) above this arms no timer (it is no limit in practice).
LONGEST_TIMER = 1e6


class AnalysisTimeout(TimeoutError):
    """The time limit of an analysis was reached. ``limit`` (s), ``stage`` (the step that
    was running), ``done`` and ``total`` (k of m items of that step, or None) and
    ``finished`` (the stages completed before it); ``str()`` is one line with what to try.
    """

    def __init__(self, limit: float, stage: str, done: int | None = None,
                 total: int | None = None, finished: tuple[str, ...] = ()):
        self.limit, self.stage, self.done, self.total = limit, stage, done, total
        self.finished = tuple(finished)
        where = stage + (f" ({done} of {total})" if total is not None and done is not None
                         else "")
        before = f" after {', '.join(self.finished)}" if self.finished else ""
        super().__init__(
            f"time limit of {limit:g} s reached during {where}{before}; try a smaller task "
            "(--task position, or fewer joints), the sampled analysis --numeric, or a larger "
            "--time-limit")


def checked_time_limit(value) -> float | None:
    """``value`` as a time limit in seconds: None (no limit) or a number > 0 (``inf`` is no
    limit); anything else is a one-line ValueError."""
    if value is None:
        return None
    try:
        seconds = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"time limit {value!r} is not a number of seconds") from None
    if math.isnan(seconds) or seconds <= 0:
        raise ValueError(f"time limit {value!r} must be a number of seconds > 0")
    return None if math.isinf(seconds) else seconds


class Budget:
    """The clock of one analysis: ``time_limit`` seconds (None: no limit, see
    :func:`checked_time_limit`) from its creation, and ``progress(message)`` (optional).

    Used as a context manager, it also arms the timer of the module docstring (main thread
    only). Without a limit, :meth:`check` costs one clock reading.
    """

    def __init__(self, time_limit: float | None = None,
                 progress: Callable[[str], None] | None = None):
        self.limit = checked_time_limit(time_limit)
        self.started = time.perf_counter()
        self.deadline = math.inf if self.limit is None else self.started + self.limit
        self.progress = progress
        self.current, self.done, self.total = "setup", None, None
        self.finished: list[str] = []
        self._last_tick = -math.inf
        self._previous = None

    @property
    def seconds(self) -> float:
        """Seconds since the budget started."""
        return time.perf_counter() - self.started

    def timeout(self) -> AnalysisTimeout:
        """The exception that says where the analysis is now."""
        return AnalysisTimeout(self.limit, self.current, self.done, self.total,
                               tuple(self.finished))

    def check(self) -> None:
        """Raise :class:`AnalysisTimeout` when the limit is reached."""
        if time.perf_counter() > self.deadline:
            raise self.timeout()

    def stage(self, name: str) -> None:
        """Start the step ``name`` (the previous one is finished), say so and check."""
        if self.current != "setup" or self.finished:
            self.finished.append(self.current)
        self.current, self.done, self.total = name, None, None
        if self.progress:
            self.progress(name)
        self.check()

    def tick(self, done: int, total: int, what: str = "") -> None:
        """Item ``done`` of ``total`` of the current step is finished: say so (at most once
        per :data:`TICK_SECONDS`, and always for the last) and check."""
        self.done, self.total = done, total
        now = time.perf_counter()
        if self.progress and (now - self._last_tick >= TICK_SECONDS or done == total):
            self._last_tick = now
            self.progress(f"{self.current}: {done} of {total}" + (f" ({what})" if what else ""))
        self.check()

    def __enter__(self) -> Budget:
        usable = (self.limit is not None and self.limit < LONGEST_TIMER
                  and hasattr(signal, "setitimer")
                  and threading.current_thread() is threading.main_thread())
        if usable:
            def expired(signum, frame):
                raise self.timeout()

            handler = signal.signal(signal.SIGALRM, expired)
            timer = signal.setitimer(signal.ITIMER_REAL, self.limit)
            self._previous = (handler, timer, time.perf_counter())
        return self

    def __exit__(self, *exc) -> None:
        if self._previous is not None:
            handler, (delay, interval), armed = self._previous
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, handler)
            if delay > 0:  # someone else's timer: what is left of it
                left = delay - (time.perf_counter() - armed)
                signal.setitimer(signal.ITIMER_REAL, max(left, TICK_SECONDS / 100), interval)
            self._previous = None
