"""The reasoning profile (agentbox/runtime/profile.py, ``run --profile``): every cycle's time
is split into sensing, deliberating and acting (agentbox/semantics/cycle.py reason_timed, the
phases of Jason's TransitionSystem.reasoningCycle: sense, deliberate, act), summed per agent,
shown as a table and an SVG plot; profiling leaves the run's output unchanged."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET
from pathlib import Path

from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.commands import run_command
from agentbox.runtime.profile import Profile

ROOT = Path(__file__).resolve().parents[2]
SOURCE = "!count(0). +!count(N) : N < 20 <- .print(N); !count(N + 1). +!count(_)."


def test_profiled_cycles_are_timed_and_the_output_unchanged() -> None:
    outputs = []
    profile = Profile("count")
    for p in (None, profile):
        out = io.StringIO()
        agent = Agent.from_source(SOURCE, "counter")
        Runner([agent], None, RunOptions(profile=p), out, io.StringIO()).run()
        outputs.append(out.getvalue())
    assert outputs[0] == outputs[1]
    ((name, cycles, times),) = profile.rows()
    assert name == "counter" and cycles == agent.cycles
    assert all(t > 0 for t in times)
    table = profile.table().splitlines()
    assert table[0].split()[:2] == ["agent", "cycles"]
    assert table[1].split()[:2] == ["counter", str(cycles)]
    svg = ET.fromstring(profile.svg())
    assert svg.tag.endswith("svg")
    assert len([e for e in svg.iter() if e.tag.endswith("rect")]) == 3 + 3  # legend + one bar


def test_run_profile_writes_the_table_and_the_plot(tmp_path: Path) -> None:
    plot = tmp_path / "grid.svg"
    err = io.StringIO()
    code = run_command(
        [str(ROOT / "models/grid")],
        scenario="paper",
        world=False,
        profile_file=str(plot),
        out=io.StringIO(),
        err=err,
    )
    assert code == 0
    assert "reasoning profile (per cycle):" in err.getvalue()
    assert "\ngrid " in err.getvalue()
    assert ET.parse(plot).getroot().tag.endswith("svg")
