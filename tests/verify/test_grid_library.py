"""The shipped grid robot satisfies every library property on every shipped scenario, and a
deterministic run of each scenario is a path of the checker's state graph."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from agentbox.runtime.models import load_model, run_model
from agentbox.verify.checking import build_system, check_property
from agentbox.verify.properties import load_properties
from agentbox.verify.replay import replay_in_checker

ROOT = Path(__file__).resolve().parents[2]
GRID = ROOT / "models" / "grid"
MODEL = load_model(GRID)
LIBRARY = load_properties(ROOT / "models" / "grid" / "grid.props")
SCENARIOS = MODEL.scenario_names()


def test_the_library_and_the_scenarios_are_there() -> None:
    assert set(SCENARIOS) == {"mission", "map-error", "pedestrian", "recharge", "paper"}
    assert len(LIBRARY) == 7


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_every_library_property_holds(scenario: str) -> None:
    chosen = MODEL.scenario(scenario)
    failing = {}
    for prop in LIBRARY:
        r = check_property(MODEL, chosen, prop).result
        if not r.holds:
            failing[prop.name] = f"{r.verdict} {r.violation or r.reason}"
    assert failing == {}


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_a_run_is_a_path_of_the_state_graph(scenario: str, tmp_path: Path) -> None:
    trace = tmp_path / "run.json"
    out = io.StringIO()
    assert (
        run_model(GRID, scenario=scenario, trace_file=str(trace), world=False, out=out, err=out)
        == 0
    )
    doc = json.loads(trace.read_text())
    replay = replay_in_checker(doc)
    assert replay.ok, replay.mismatch
    assert replay.steps == len(doc["steps"]) > 10


def test_the_environment_bounds_widen_the_state_space() -> None:
    """Without the [check] bounds the checker sees just the scripted run."""
    chosen = MODEL.scenario("paper")
    bounded = check_property(MODEL, chosen, LIBRARY[0]).result.states
    from dataclasses import replace

    scripted = replace(chosen, check={})
    system = build_system(MODEL, scripted)
    from checker import check

    alone = check(system, progress=False).states
    assert alone < bounded
    assert alone == 110  # one state per round of the run, and the start
