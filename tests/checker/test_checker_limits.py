"""Limits checked by time, not by a count of states (checker/monitor.py): a search whose
states are slow, or one of whose states takes very long, still stops at its time or memory
limit; memory sizes as written on the command line; the timer leaves signals as it found them.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from checker import check
from checker.monitor import (
    Limits,
    Monitor,
    current_rss_mb,
    default_memory_limit_mb,
    format_mb,
    parse_size,
)


class Slow:
    """An endless chain 0 -> 1 -> 2 ... whose state `slow_at` takes `pause` seconds to expand
    (and every other `step` seconds); `a` holds everywhere."""

    def __init__(self, step: float = 0.0, slow_at: int = -1, pause: float = 0.0) -> None:
        self.step = step
        self.slow_at = slow_at
        self.pause = pause
        self.expanded = 0

    def initial_states(self) -> list[int]:
        return [0]

    def successors(self, s: int) -> list[tuple[str, int]]:
        self.expanded += 1
        if s == self.slow_at:
            end = time.monotonic() + self.pause
            while time.monotonic() < end:  # busy, like a long reasoning cycle
                pass
        elif self.step:
            time.sleep(self.step)
        return [("next", s + 1)]

    def evaluator(self, atom: str) -> Callable[[int], bool]:
        return lambda s: True


@pytest.mark.parametrize("how", ["invariant", "ltl", "dfs", "fingerprint"])
def test_a_state_that_takes_long_is_stopped_at_the_time_limit(how: str) -> None:
    ts = Slow(slow_at=3, pause=30.0)
    kw: dict[str, Any] = {"invariant": "a"}
    if how == "ltl":
        kw = {"ltl": "G F a"}
    elif how == "dfs":
        kw["search"] = "dfs"
    elif how == "fingerprint":
        kw["store"] = "fingerprint"
    started = time.monotonic()
    r = check(ts, time_limit=0.5, progress=False, **kw)
    took = time.monotonic() - started
    assert r.incomplete and r.reason is not None
    assert r.reason.startswith("time limit of 0.5 s reached after"), r.reason
    assert took < 0.5 + Monitor.GRACE + 1.0, took


def test_slow_states_are_polled_by_time_not_every_512() -> None:
    ts = Slow(step=0.02)  # 50 states a second: 512 of them would take 10 s
    started = time.monotonic()
    r = check(ts, invariant="a", time_limit=0.4, progress=False)
    assert r.incomplete and "time limit" in (r.reason or "")
    assert time.monotonic() - started < 1.5
    assert ts.expanded < 40


def test_progress_lines_come_while_one_state_takes_long() -> None:
    seen: list[Any] = []
    ts = Slow(slow_at=2, pause=30.0)
    check(ts, invariant="a", time_limit=1.5, progress=seen.append, progress_interval=0.4)
    assert len(seen) >= 2
    assert "states" in seen[-1].line()


def test_memory_limit_stops_a_state_that_allocates_without_end() -> None:
    held: list[bytes] = []

    class Hungry(Slow):
        def successors(self, s: int) -> list[tuple[str, int]]:
            if s == 2:
                for _ in range(300):  # up to 300 MB, a MB each 5 ms
                    held.append(b"x" * (1 << 20))
                    time.sleep(0.005)
            return [("next", s + 1)]

    limit = current_rss_mb() + 60
    r = check(Hungry(), invariant="a", memory_limit_mb=limit, progress=False)
    allocated = len(held)
    held.clear()
    assert r.incomplete and r.reason is not None
    assert r.reason.startswith(f"memory limit of {format_mb(limit)} reached after"), r.reason
    assert allocated < 250


def test_without_the_timer_other_threads_still_poll_by_time() -> None:
    out: list[Any] = []
    ts = Slow(step=0.01)
    t = threading.Thread(target=lambda: out.append(check(ts, invariant="a", time_limit=0.3)))
    t.start()
    t.join(10)
    assert out and out[0].incomplete and "time limit" in (out[0].reason or "")


def test_the_timer_gives_back_the_previous_handler_and_timer() -> None:
    def mine(signum: int, frame: object) -> None:
        pass

    old = signal.signal(signal.SIGALRM, mine)
    try:
        signal.setitimer(signal.ITIMER_REAL, 100.0)
        check(Slow(step=0.001), invariant="a", max_states=50, progress=False)
        assert signal.getsignal(signal.SIGALRM) is mine
        remaining, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 90 < remaining <= 100
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def test_a_monitor_outside_watch_never_raises() -> None:
    m = Monitor(Limits(time_limit=0.0), None)
    m._tick(signal.SIGALRM, None)  # not armed: a late tick after the search did nothing
    assert m.poll(1, 1, 0, 0) == "time limit of 0 s reached"


@pytest.mark.parametrize(
    ("text", "mb"),
    [("8G", 8192.0), ("500M", 500.0), ("1.5GB", 1536.0), ("512", 512.0), ("2048k", 2.0),
     ("1 GiB", 1024.0), ("1t", 1024.0 * 1024)],
)  # fmt: skip
def test_memory_sizes(text: str, mb: float) -> None:
    assert parse_size(text) == mb


@pytest.mark.parametrize("text", ["", "G", "-1G", "0", "1.2.3M", "8X", "eight"])
def test_bad_memory_sizes(text: str) -> None:
    with pytest.raises(ValueError):
        parse_size(text)


def test_the_default_memory_limit_is_below_the_machine_s_memory() -> None:
    limit = default_memory_limit_mb()
    assert limit is not None and limit > current_rss_mb()
    assert format_mb(limit).endswith(("GB", "MB"))


def test_the_command_line_takes_a_memory_size(tmp_path: Path) -> None:
    graph = tmp_path / "chain.json"
    n = 3000
    graph.write_text(
        json.dumps(
            {
                "initial": ["s0"],
                "states": {f"s{i}": [] for i in range(n)},
                "edges": [[f"s{i}", f"s{i + 1}", "next"] for i in range(n - 1)],
            }
        )
    )
    r = subprocess.run(
        [sys.executable, "-m", "checker", str(graph), "--invariant", "true", "--quiet",
         "--memory-limit", "1M"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert r.returncode == 3, r.stdout + r.stderr
    assert "memory limit of 1 MB reached after" in r.stdout
    r = subprocess.run(
        [sys.executable, "-m", "checker", str(graph), "--invariant", "true", "--quiet"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr  # the default limit is far above this
    r = subprocess.run(
        [sys.executable, "-m", "checker", str(graph), "--memory-limit", "lots"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert r.returncode == 2 and "is not a memory size" in r.stderr
