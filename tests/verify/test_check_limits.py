"""`agentbox check` within bounds (issue 16): --memory-limit, the time limit on a world whose
states are slow, the warning for an agent whose states grow without end, rows printed as each
property is checked, and Ctrl-C keeping the verdicts found so far."""

from __future__ import annotations

import io
import json
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

import agentbox.verify.commands as commands
from agentbox.verify.checking import check_property
from agentbox.verify.commands import check_command

ROOT = Path(__file__).resolve().parents[2]
WALL = Path(__file__).resolve().parent / "wall"  # a retry plan not in tail position


def agentbox(*args: str, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def big_world(folder: Path, n: int = 60) -> Path:
    """A scenario of the grid on an n x n map (each state takes seconds to expand)."""
    rows = [" ".join(f"c{y}_{x}" for x in range(n)) for y in range(n)]
    path = folder / "big.toml"
    path.write_text(
        f"""name = "big"
description = "an {n} x {n} grid"
[grid]
rows = {json.dumps(rows)}
[world]
obstacles = []
pedestrians = []
charger = "c{n - 1}_0"
[battery]
start = 200
drain = 1
low = 3
full = 200
charge = 5
[mission]
start = "c{n - 1}_0"
destination = "c0_{n - 1}"
[check]
pedestrians = 2
drains = 2
""",
        encoding="utf-8",
    )
    return path


def test_time_limit_on_a_60_by_60_grid_stops_in_time(tmp_path: Path) -> None:
    """Before: time was looked at every 512 states, and this ran 43-60 s."""
    scenario = big_world(tmp_path)
    started = time.monotonic()
    r = agentbox(
        "check", "models/grid", "--scenario", str(scenario), "-p", "mission-completes",
        "--time-limit", "3", "--json", "-q",
    )  # fmt: skip
    wall = time.monotonic() - started
    assert r.returncode == 3, r.stdout + r.stderr
    result = json.loads(r.stdout)["results"][0]
    assert result["verdict"] == "incomplete"
    assert result["reason"].startswith("time limit of 3 s reached after")
    assert result["seconds"] < 3 + 1.0
    assert wall < 3 + 12  # loading a 3,600-cell world takes a second or two besides


def test_memory_limit_gives_incomplete_with_the_reason() -> None:
    r = agentbox("check", str(WALL), "-p", "forever", "--memory-limit", "1M", "-q")
    assert r.returncode == 3, r.stdout + r.stderr
    assert "(memory limit of 1 MB reached after" in r.stdout


@pytest.mark.parametrize("size", ["0", "lots", "-5G", "8X"])
def test_a_bad_memory_size_is_bad_input(size: str) -> None:
    r = agentbox("check", str(WALL), "-p", "forever", "--memory-limit", size, "-q")
    assert r.returncode == 2
    assert r.stderr.startswith("agentbox: --memory-limit: ") and len(r.stderr.splitlines()) == 1


def test_a_growing_intention_stack_is_warned_of_once() -> None:
    r = agentbox("check", str(WALL), "--all", "--max-states", "400", "-q")
    assert r.returncode == 1, r.stdout + r.stderr  # at-once is violated, forever incomplete
    warnings = [line for line in r.stderr.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 1, r.stderr
    assert warnings[0].startswith("warning: the agent's intention stack grows without bound (depth")
    assert "the state space may be infinite" in warnings[0]
    assert "not in tail position" in warnings[0]


def test_the_grid_scenarios_give_no_growth_warning() -> None:
    r = agentbox("check", "models/grid", "--scenario", "paper", "-p", "no-collision", "-q")
    assert r.returncode == 0 and "warning" not in r.stderr


def test_each_row_is_printed_and_flushed_before_the_next_property_is_checked(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    class Recording(io.StringIO):
        flushed = ""

        def flush(self) -> None:
            self.flushed = self.getvalue()

    out = Recording()
    seen: list[str] = []
    real = check_property

    def spy(*args: Any, **kw: Any) -> Any:
        seen.append(out.flushed)
        return real(*args, **kw)

    monkeypatch.setattr(commands, "check_property", spy)
    code = check_command(
        str(WALL), every=True, max_states=200, progress=False, out=out, err=io.StringIO()
    )
    assert code == 1
    assert len(seen) == 2
    assert "at-once" not in seen[0]
    assert any(line.startswith("at-once ") and "violated" in line for line in seen[1].splitlines())
    assert "\n2 properties: 1 violated, 1 incomplete\n" in out.getvalue()


def test_ctrl_c_keeps_the_verdicts_found_so_far_and_exits_130() -> None:
    p = subprocess.Popen(
        [sys.executable, "-m", "agentbox.cli", "check", str(WALL), "--all", "-q"],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert p.stdout is not None
    lines = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = p.stdout.readline()
            lines.append(line)
            if line.startswith("at-once") or not line:
                break
        time.sleep(0.5)  # now in `forever`, which never ends
        p.send_signal(signal.SIGINT)
        rest, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    text = "".join(lines) + rest
    assert p.returncode == 130, text + err
    row = next(line for line in text.splitlines() if line.startswith("at-once"))
    assert "violated" in row
    assert "interrupted after 1 of 2 properties: 1 violated" in text
    assert "at-once is violated" in text  # its counterexample is kept too
    assert "Traceback" not in err
