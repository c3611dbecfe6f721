"""Resource limits, memory readings and the periodic progress report of a search.

Memory is the resident set size read from /proc (Linux) or, elsewhere, the peak RSS from
`resource`; no tracemalloc, which would slow the search down several times. Searches run with
the cyclic garbage collector paused (`gc_paused`).
"""

from __future__ import annotations

import gc
import os
import resource
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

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

    The search calls `poll` every few hundred states; it returns the reason when a time or
    memory limit has been reached.
    """

    POLL_EVERY = 512  # states between polls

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

    def elapsed(self) -> float:
        return time.monotonic() - self.start

    def poll(self, states: int, transitions: int, queue: int, depth: int) -> str | None:
        now = time.monotonic()
        limits = self.limits
        if limits.time_limit is not None and now - self.start >= limits.time_limit:
            return f"time limit of {limits.time_limit:g} s reached"
        if now >= self._next_memory:
            self._next_memory = now + 0.2
            mb = current_rss_mb()
            self.peak_mb = max(self.peak_mb, mb)
            if limits.memory_limit_mb is not None and mb >= limits.memory_limit_mb:
                return f"memory limit of {limits.memory_limit_mb:g} MB reached ({mb:.0f} MB)"
        if self.progress is not None and now >= self._next_report:
            self._next_report = now + self.interval
            elapsed = now - self.start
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
        return None

    def finish(self) -> float:
        """Record a last memory reading; returns the peak seen during the search, in MB."""
        self.peak_mb = max(self.peak_mb, current_rss_mb())
        return self.peak_mb
