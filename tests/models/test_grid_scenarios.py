"""The grid world's five scenarios, end to end: each run's trace shows what the paper's figure
shows (Fig. 14, 18, 19, 22 and the authors' whole world)."""

from __future__ import annotations

import io
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from agentbox.runtime.models import run_model
from agentbox.semantics.selection import JasonSelection, PrioritySelection, Selection

GRID = Path(__file__).resolve().parents[2] / "models" / "grid"
NAMES = {
    (x, y): n
    for y, row in enumerate(["m n o p", "i j k l", "e f g h", "a b c d"])
    for x, n in enumerate(row.split())
}


@dataclass
class Run:
    status: int
    out: str
    trace: dict[str, Any]

    @property
    def steps(self) -> list[dict[str, Any]]:
        return list(self.trace["steps"])

    @property
    def result(self) -> dict[str, Any]:
        return dict(self.trace["result"])

    def actions(self) -> list[tuple[str, str]]:
        """Every action with the cell the robot was in when it chose it."""
        out = []
        here = None
        for step in self.steps:
            for p in step["percepts_added"]:
                m = re.fullmatch(r"position\((\d+),(\d+)\)\[source\(percept\)\]", p)
                if m:
                    here = NAMES[int(m.group(1)), int(m.group(2))]
            for a in step["actions"]:
                out.append((here or "?", a))
        return out

    def cells(self) -> list[str]:
        """The cells the robot was in, in order, without repeats."""
        path: list[str] = []
        for step in self.steps:
            for p in step["percepts_added"]:
                m = re.fullmatch(r"position\((\d+),(\d+)\)\[source\(percept\)\]", p)
                if m:
                    cell = NAMES[int(m.group(1)), int(m.group(2))]
                    if not path or path[-1] != cell:
                        path.append(cell)
        return path

    def batteries(self) -> list[int]:
        out = []
        for step in self.steps:
            for p in step["percepts_added"]:
                m = re.fullmatch(r"resource\((-?\d+)\)\[source\(percept\)\]", p)
                if m:
                    out.append(int(m.group(1)))
        return out

    def removed_beliefs(self) -> list[str]:
        return [b for step in self.steps for b in step["beliefs_removed"]]

    def dropped(self) -> list[dict[str, Any]]:
        return [f for step in self.steps for f in step["failures"] if f["dropped"]]


def run(tmp_path: Path, scenario: str, selection: Selection | None = None) -> Run:
    out, err = io.StringIO(), io.StringIO()
    trace = tmp_path / f"{scenario}.json"
    status = run_model(
        GRID, scenario=scenario, selection=selection, trace_file=str(trace), out=out, err=err
    )
    return Run(status, out.getvalue() + err.getvalue(), json.loads(trace.read_text()))


def test_mission_drives_from_a_to_d(tmp_path: Path) -> None:
    r = run(tmp_path, "mission")
    assert r.status == 0
    assert r.result["complete"] is True and r.result["collisions"] == 0
    assert r.cells() == ["a", "b", "c", "d"]
    assert [a for _, a in r.actions()] == ["move(right)"] * 3
    assert "mission complete" in r.out


def test_map_error_removes_the_edge_and_replans_around_the_obstacle(tmp_path: Path) -> None:
    r = run(tmp_path, "map-error")
    assert r.status == 0 and r.result["complete"] is True
    assert r.result["collisions"] == 0
    assert "possible(b,c)[source(self)]" in r.removed_beliefs()
    # it reached b by the wrong route, never tried to move into c, and went round by f, g, h
    cells = r.cells()
    assert cells[:2] == ["a", "b"] and "c" not in cells and cells[-1] == "d"
    assert ("b", "move(right)") not in r.actions()
    assert r.dropped() == []  # the interrupted route was dropped, not failed


def test_pedestrian_gets_a_honk_before_the_robot_moves_toward_it(tmp_path: Path) -> None:
    r = run(tmp_path, "pedestrian")
    assert r.status == 0 and r.result["complete"] is True
    assert r.result["collisions"] == 0
    actions = r.actions()
    honk = actions.index(("b", "honk(horn)"))
    move_to_c = actions.index(("b", "move(right)"))
    assert honk < move_to_c
    assert r.cells() == ["a", "b", "c", "d"]


def test_recharge_interrupts_docks_until_full_and_resumes(tmp_path: Path) -> None:
    r = run(tmp_path, "recharge")
    assert r.status == 0 and r.result["complete"] is True
    assert r.result["recharges"] == 1 and r.result["collisions"] == 0
    assert min(r.batteries()) >= 0 and r.result["lowest battery"] >= 0
    actions = [a for _, a in r.actions()]
    dock, undock = actions.index("station(dock)"), actions.index("station(undock)")
    assert dock < undock and actions.count("station(dock)") == 1
    assert actions[undock + 1].startswith("move(")  # the mission's next waypoint
    # low at c, back to the charger at a, then the mission again from a to d
    assert r.cells() == ["a", "b", "c", "b", "a", "b", "c", "d"]
    battery_at_undock = [b for b in r.batteries()]
    assert 10 in battery_at_undock  # charged to full before undocking


def test_paper_world_does_everything_at_once(tmp_path: Path) -> None:
    r = run(tmp_path, "paper")
    assert r.status == 0 and r.result["complete"] is True
    assert r.result["collisions"] == 0 and r.result["recharges"] == 1
    assert min(r.batteries()) >= 0
    assert "possible(b,c)[source(self)]" in r.removed_beliefs()
    actions = r.actions()
    assert [a for _, a in actions].count("honk(horn)") == 2
    assert ("i", "honk(horn)") in actions  # at m
    assert ("g", "honk(horn)") in actions  # at h
    names = [a for _, a in actions]
    assert names.index("station(dock)") < names.index("station(undock)")
    assert r.cells()[-1] == "d"


def test_run_prints_the_grid_category_changes_and_summary(tmp_path: Path) -> None:
    out, err = io.StringIO(), io.StringIO()
    status = run_model(GRID, scenario="paper", out=out, err=err)
    text = out.getvalue()
    assert status == 0 and err.getvalue() == ""
    assert "Pm  .n  .o  #p" in text  # pedestrian, free, obstacle the map knows
    assert "Ra  .b  ?c  .d" in text  # the robot on the charger, the obstacle the map misses
    for category in ("safety", "health", "map", "mission", "navigation", "movement"):
        assert f"[grid] {category}: " in text
    assert text.rstrip().splitlines()[-2] == "mission complete"
    assert re.search(r"cycles \d+, actions 19, collisions 0, recharges 1", text)


def test_no_world_prints_logs_only() -> None:
    out, err = io.StringIO(), io.StringIO()
    run_model(GRID, scenario="mission", world=False, out=out, err=err)
    assert "battery" not in out.getvalue().split("mission complete")[0]
    assert "[grid] movement: +!waypoint(a)" in out.getvalue()


def test_jason_default_selection_runs_into_the_pedestrian(tmp_path: Path) -> None:
    """The prioritisation is what keeps the robot safe: with Jason's first-event selection the
    !waypoint(c) event queued before the pedestrian's percept wins, the robot moves into the
    pedestrian, the move fails and the mission with it."""
    jason = run(tmp_path, "pedestrian", JasonSelection())
    assert jason.result["collisions"] == 1
    assert jason.result["complete"] is False and jason.status == 1
    actions = jason.actions()
    assert actions.index(("b", "move(right)")) < actions.index(("b", "honk(horn)"))
    assert [f["goal"] for f in jason.dropped()] == ["+!waypoint(c)[source(self)]"]
    prioritised = run(tmp_path, "pedestrian", PrioritySelection())
    assert prioritised.result["collisions"] == 0 and prioritised.result["complete"] is True


@pytest.mark.parametrize("scenario", ["mission", "map-error", "recharge", "paper"])
def test_asynchronous_runs_complete_too(scenario: str) -> None:
    out, err = io.StringIO(), io.StringIO()
    status = run_model(GRID, scenario=scenario, asynchronous=True, world=False, out=out, err=err)
    assert status == 0, out.getvalue() + err.getvalue()
    assert "mission complete" in out.getvalue()
