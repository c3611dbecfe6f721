"""Resource limits, memory readings and the periodic progress report of a search.

Memory is the resident set size read from /proc (Linux) or, elsewhere, the peak RSS from
`resource`; no tracemalloc, which would slow the search down several times. Searches run with
the cyclic garbage collector paused (`gc_paused`).

Limits are checked by time, not by a count of states: while a search runs (`Monitor.watch`),
an interval timer ticks every `Monitor.TICK` seconds (in the main thread, where signals can
be handled) and reads the clock and the resident memory. A tick that finds a limit reached, or
a progress line due, raises the monitor's `due` flag, which the search tests after each state;
if the search does not come back to it within `Monitor.GRACE` seconds (one state whose
expansion takes very long), the tick stops the search itself by raising `LimitReached`.
Without the timer (another thread, or no `setitimer`) the search polls at a cadence adapted
to the time its states take (`Monitor.stride`).
"""

from __future__ import annotations

import gc
import os
import re
import resource
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from dataclasses import dataclass
from types import FrameType

from rich.console import Console

_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


def peak_rss_mb() -> float:
    """Peak resident memory of this process so far, in MB."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


def current_rss_mb() -> float:
    """Current resident memory of this process in MB (the peak where /proc is unavailable)."""
    try:
        with open("/proc/self/statm", "rb") as fh:
            return int(fh.read().split()[1]) * _PAGE / (1024 * 1024)
    except (OSError, ValueError, IndexError):
        return peak_rss_mb()


#: the share of the memory available at start that the command lines allow by default
DEFAULT_MEMORY_SHARE = 0.75

_SIZE = re.compile(r"\s*(\d+(?:\.\d*)?|\.\d+)\s*([kmgt]?)i?b?\s*", re.IGNORECASE)
_UNIT_MB = {"": 1.0, "k": 1 / 1024, "m": 1.0, "g": 1024.0, "t": 1024.0 * 1024}


def parse_size(text: str) -> float:
    """A memory size such as ``8G``, ``500M``, ``1.5GB`` or ``512`` (MB), in MB.

    Raises ValueError for anything else, zero included."""
    m = _SIZE.fullmatch(text)
    if m is None:
        raise ValueError(f"{text!r} is not a memory size (e.g. 8G, 500M, 1.5GB)")
    mb = float(m.group(1)) * _UNIT_MB[m.group(2).lower()]
    if mb <= 0:
        raise ValueError(f"{text!r}: the memory size must be more than 0")
    return mb


def format_mb(mb: float) -> str:
    """A size in MB for people: ``8.0 GB``, ``500 MB``."""
    return f"{mb / 1024:.1f} GB" if mb >= 1024 else f"{mb:.0f} MB"


def available_memory_mb() -> float | None:
    """The memory available to new work now (MemAvailable of /proc/meminfo, else the free
    physical pages), in MB; None when the system does not say."""
    try:
        with open("/proc/meminfo", "rb") as fh:
            for line in fh:
                if line.startswith(b"MemAvailable:"):
                    return int(line.split()[1]) / 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * _PAGE / (1024 * 1024)
    except (AttributeError, OSError, ValueError):
        return None


def default_memory_limit_mb() -> float | None:
    """The default memory limit of the command lines: `DEFAULT_MEMORY_SHARE` of the memory
    available at start, on top of what this process already holds (None if unknown)."""
    free = available_memory_mb()
    if free is None:
        return None
    return current_rss_mb() + DEFAULT_MEMORY_SHARE * free


def after_states(reason: str, states: int) -> str:
    """A limit's reason with the number of states found before it."""
    return f"{reason} after {states:,} state{'' if states == 1 else 's'}"


class LimitReached(BaseException):
    """Raised by the monitor's timer inside a search that did not stop when a limit was due.

    A BaseException, like KeyboardInterrupt, so that no ``except Exception`` of the code that
    computes successors (an agent's internal actions) can take it for an error of its own."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@contextmanager
def gc_paused() -> Iterator[None]:
    """Suspend Python's cyclic garbage collector for the duration of a search.

    A search allocates millions of tuples that stay alive; each full collection would walk all
    of them, which made product searches several times slower. The search creates no cycles,
    so nothing is lost; the collector is restored afterwards if it was on.
    """
    was_on = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_on:
            gc.enable()


@dataclass(frozen=True)
class Limits:
    """Bounds on a search; reaching any of them makes the result incomplete."""

    max_states: int | None = None
    max_depth: int | None = None
    time_limit: float | None = None
    memory_limit_mb: float | None = None

    def __post_init__(self) -> None:
        for name in ("max_states", "max_depth", "time_limit", "memory_limit_mb"):
            value = getattr(self, name)
            if value is not None and value < 0:
                raise ValueError(f"{name} must not be negative")


@dataclass(frozen=True)
class ProgressInfo:
    """A snapshot of a running search, handed to progress callbacks."""

    phase: str
    seconds: float
    states: int
    transitions: int
    queue: int
    depth: int
    states_per_second: float
    memory_mb: float

    def line(self) -> str:
        return (
            f"{self.phase}: {self.states:,} states, {self.transitions:,} transitions, "
            f"queue {self.queue:,}, depth {self.depth:,}, {self.states_per_second:,.0f} states/s, "
            f"{self.memory_mb:,.0f} MB, {self.seconds:.0f} s"
        )


ProgressCallback = Callable[[ProgressInfo], None]


class StderrProgress:
    """Prints progress lines on stderr: styled on a terminal, plain text otherwise."""

    def __init__(self) -> None:
        self.console = Console(stderr=True, highlight=False)

    def __call__(self, info: ProgressInfo) -> None:
        if self.console.is_terminal:
            self.console.print(f"[dim]{info.line()}[/dim]")
        else:
            self.console.file.write(info.line() + "\n")
            self.console.file.flush()


class Monitor:
    """Tracks elapsed time and memory, enforces limits, and emits progress every `interval` s.

    The search calls `poll` when `due` is set or every `stride` states; it returns the reason
    when a time or memory limit has been reached. Run the search inside `watch()` so that
    limits are checked by time (see the module's docstring).
    """

    POLL_EVERY = 32  # states between polls at first (then adapted: `stride`)
    TICK = 0.1  # seconds between the timer's readings of the clock and the memory
    GRACE = 0.3  # seconds a search may take after a limit before the timer stops it
    POLL_SECONDS = 0.05  # aim of the adapted stride: a poll about this often
    MAX_STRIDE = 1024

    def __init__(
        self,
        limits: Limits,
        progress: ProgressCallback | None,
        interval: float = 2.0,
        phase: str = "search",
    ) -> None:
        self.limits = limits
        self.progress = progress
        self.interval = interval
        self.phase = phase
        self.start = time.monotonic()
        self.base_mb = current_rss_mb()
        self.peak_mb = self.base_mb
        self._next_report = self.start + interval
        self._next_memory = self.start  # the first poll reads the memory
        self.stride = self.POLL_EVERY
        self.due = False  # set by the timer: the search should poll now
        self._reason: str | None = None  # a limit the timer found reached
        self._reason_at = 0.0
        self._armed = False
        self._last_poll = self.start
        self._counts = (0, 0, 0, 0)  # states, transitions, queue, depth at the last poll
        self._reporting = False

    def elapsed(self) -> float:
        return time.monotonic() - self.start

    def _limit_reached(self, now: float, read_memory: bool) -> str | None:
        limits = self.limits
        if limits.time_limit is not None and now - self.start >= limits.time_limit:
            return f"time limit of {limits.time_limit:g} s reached"
        if read_memory:
            mb = current_rss_mb()
            if mb > self.peak_mb:
                self.peak_mb = mb
            if limits.memory_limit_mb is not None and mb >= limits.memory_limit_mb:
                return f"memory limit of {format_mb(limits.memory_limit_mb)} reached"
        return None

    def poll(self, states: int, transitions: int, queue: int, depth: int) -> str | None:
        now = time.monotonic()
        self.due = False
        if self._reason is not None:
            return self._reason
        read_memory = now >= self._next_memory
        if read_memory:
            self._next_memory = now + self.TICK
        reason = self._limit_reached(now, read_memory)
        if reason is not None:
            return reason
        # the next poll after about POLL_SECONDS at the pace of the last `stride` states
        spent = now - self._last_poll
        stride = self.stride
        want = int(stride * self.POLL_SECONDS / spent) if spent > 0 else 4 * stride
        self.stride = max(1, min(self.MAX_STRIDE, 4 * stride, want))
        self._last_poll = now
        self._counts = (states, transitions, queue, depth)
        if self.progress is not None and now >= self._next_report:
            self._report(now)
        return None

    def _report(self, now: float) -> None:
        assert self.progress is not None
        self._next_report = now + self.interval
        elapsed = now - self.start
        states, transitions, queue, depth = self._counts
        self._reporting = True
        try:
            self.progress(
                ProgressInfo(
                    phase=self.phase,
                    seconds=elapsed,
                    states=states,
                    transitions=transitions,
                    queue=queue,
                    depth=depth,
                    states_per_second=states / elapsed if elapsed > 0 else 0.0,
                    memory_mb=self.peak_mb,
                )
            )
        finally:
            self._reporting = False

    def _tick(self, signum: int, frame: FrameType | None) -> None:
        """The timer's handler: note a reached limit or a due progress line; stop a search
        that has not polled for `GRACE` seconds after a limit."""
        if not self._armed:
            return
        now = time.monotonic()
        if self._reason is None:
            self._reason = self._limit_reached(now, True)
            if self._reason is not None:
                self._reason_at = now
                self.due = True
            elif self.progress is not None and now >= self._next_report:
                self.due = True
                if now - self._last_poll >= self.interval and not self._reporting:
                    # one state is taking long: report from here, with the counts so far
                    with suppress(RuntimeError):  # the stream was busy (a reentrant write)
                        self._report(now)
        elif now - self._reason_at >= self.GRACE:
            raise LimitReached(self._reason)

    @contextmanager
    def watch(self) -> Iterator[None]:
        """Check the limits by time while the block runs (a timer; only in the main thread).

        The block may end with `LimitReached` when a limit was reached and the search did not
        poll in time; the caller turns it into an incomplete outcome."""
        if threading.current_thread() is not threading.main_thread() or not hasattr(
            signal, "setitimer"
        ):
            yield
            return
        previous = signal.signal(signal.SIGALRM, self._tick)
        self._armed = True
        old_timer = signal.setitimer(signal.ITIMER_REAL, self.TICK, self.TICK)
        try:
            yield
        finally:
            self._armed = False
            signal.setitimer(signal.ITIMER_REAL, 0, 0)
            # a tick may be pending still: ignoring the signal discards it (restored to the
            # default at once, it would end the process: "Alarm clock", seen on a slow run)
            signal.signal(signal.SIGALRM, signal.SIG_IGN)
            signal.signal(signal.SIGALRM, previous if previous is not None else signal.SIG_DFL)
            if old_timer[0] > 0:  # someone else's timer (e.g. a test's timeout): give it back
                signal.setitimer(signal.ITIMER_REAL, *old_timer)

    def finish(self) -> float:
        """Record a last memory reading; returns the peak seen during the search, in MB."""
        self.peak_mb = max(self.peak_mb, current_rss_mb())
        return self.peak_mb
