"""The car's four scenarios, end to end (paper Fig. 15, 16 and 20, and all at once): each run
completes, and its steps show what the figure shows."""

from __future__ import annotations

import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from agentbox.lang.printer import format_term, print_trigger
from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.models import ModelEnvironment, load_model, run_model
from agentbox.semantics.step import Transition

CAR = Path(__file__).resolve().parents[3] / "models" / "car"
AGENT = (CAR / "agent.asl").read_text(encoding="utf-8").splitlines()
LKA_PLAN = f"models/car/agent.asl:{AGENT.index('+!controlSteering(_, lkaOn) : lkaSteering(Steering) <- steering(Steering).') + 1}"


@dataclass
class Drive:
    """What a run did: each plan chosen (trigger, label, location, category) and action, by
    round, and the worlds it went through."""

    env: ModelEnvironment
    reason: str = ""
    chosen: list[tuple[int, str, str, str]] = field(default_factory=list)
    actions: list[tuple[int, str]] = field(default_factory=list)

    def waypoints(self) -> list[str]:
        out: list[str] = []
        for _, trigger, _, _ in self.chosen:
            if trigger.startswith("+!waypoint(") and (not out or out[-1] != trigger):
                out.append(trigger)
        return [t[len("+!waypoint(") : t.index(")")] for t in dict.fromkeys(out)]

    def worlds(self) -> list[Any]:
        return list(self.env.history().worlds())


def drive(name: str) -> Drive:
    model = load_model(CAR)
    scenario = model.scenario(name)
    agent = model.agent(scenario)
    env = ModelEnvironment(model.world, scenario)
    out = Drive(env)

    def observe(a: Agent, t: Transition) -> None:
        if t.event is not None and t.plan is not None:
            trigger = print_trigger(t.event.trigger).split("[")[0]
            where = f"models/car/agent.asl:{t.plan.location.split(':')[-1]}"
            if "models/car" not in str(t.plan.location):
                where = str(t.plan.location)
            out.chosen.append((a.cycles, trigger, t.plan.name, where))
        out.actions += [(a.cycles, format_term(x)) for x in t.actions]

    runner = Runner([agent], env, RunOptions(max_cycles=3000), io.StringIO(), io.StringIO())
    runner.observers.append(observe)
    out.reason = runner.run().reason
    return out


@pytest.fixture(scope="module")
def runs() -> dict[str, Drive]:
    return {name: drive(name) for name in ("mission", "lane-keep", "parked-car", "paper")}


@pytest.mark.parametrize("name", ["mission", "lane-keep", "parked-car", "paper"])
def test_every_scenario_completes_without_a_scratch(runs: dict[str, Drive], name: str) -> None:
    run = runs[name]
    outcome = run.env.outcome()
    assert run.reason == "idle" and outcome.complete, outcome.summary
    stats = run.env.statistics()
    assert stats["arrived"] == "yes" and stats["collisions"] == 0 and "off the road" not in stats
    last = run.worlds()[-1]
    assert last.speed == 0.0  # it stopped there


def test_mission_plans_a_route_and_turns_the_corner(runs: dict[str, Drive]) -> None:
    """Fig. 15: A* on latitude and longitude gives post1, post2, post5, post3; the car turns
    right at post2 (its heading goes from north to east)."""
    run = runs["mission"]
    assert run.waypoints() == ["post1", "post2", "post5", "post3"]
    worlds = run.worlds()
    assert abs(worlds[50].heading) < 3  # up the street
    assert 85 < next(w for w in worlds if w.x > 70).heading < 95  # along the eastern arm
    assert not any(label == "obstacleAvoidance" for _, _, label, _ in run.chosen)


def test_lane_keep_brings_the_car_to_the_centre_of_its_lane(runs: dict[str, Drive]) -> None:
    """Fig. 16: from 0.6 m off the lane's centre, turned 4 degrees, the lane-keep assist steers
    the car (its plan is chosen again and again) until it follows the lane's centre."""
    run = runs["lane-keep"]
    assert run.waypoints() == ["post4", "post2", "post1"]
    assert sum(1 for *_, where in run.chosen if where == LKA_PLAN) > 10
    s = run.env.scenario
    (x4, y4), (x2, y2) = s.where("post4"), s.where("post2")
    start, middle = run.worlds()[0], next(w for w in run.worlds() if w.x > (x4 + x2) / 2)

    def off_centre(w: Any) -> float:  # metres right of the eastbound lane's centre
        axis = y4 + (y2 - y4) * (w.x - x4) / (x2 - x4)
        return float(axis - w.y - s.width / 4)

    assert abs(off_centre(start)) > 0.5 and abs(off_centre(middle)) < 0.25


def test_parked_car_is_avoided_within_5_m_then_the_car_recovers(runs: dict[str, Drive]) -> None:
    """Fig. 20: lane following up to the parked car; within 5 m the safety plan steers away
    (steering(-0.3)); past it, the compass and then the lane-keep assist take over again."""
    run = runs["parked-car"]
    avoid = [(c, t) for c, t, label, _ in run.chosen if label == "obstacleAvoidance"]
    assert avoid, "the avoidance plan was never chosen"
    first, trigger = avoid[0]
    assert float(trigger[len("+obstacle(") : -1]) < 5
    assert (first, "steering(-0.3)") in run.actions
    assert any(c < first and where == LKA_PLAN for c, _, _, where in run.chosen)
    assert any(c > avoid[-1][0] and where == LKA_PLAN for c, _, _, where in run.chosen)
    gap = run.env.statistics()["closest obstacle"]
    assert isinstance(gap, str) and 0.1 < float(gap.split()[0]) < 1.0


def test_paper_is_all_of_it(runs: dict[str, Drive]) -> None:
    run = runs["paper"]
    assert run.waypoints() == ["post1", "post2", "post5", "post3"]
    assert any(label == "obstacleAvoidance" for _, _, label, _ in run.chosen)


def test_agentbox_run_draws_the_map_and_closes_with_the_summary() -> None:
    out, err = io.StringIO(), io.StringIO()
    status = run_model(CAR, scenario="parked-car", out=out, err=err)
    text = out.getvalue()
    assert status == 0 and err.getvalue() == ""
    assert " 4###############2####5#######3\n" in text  # the T, post4 to post3
    assert "P" in text and "car 2.0 m E 0.0 m N, heading 0.0" in text
    lines = text.rstrip().splitlines()
    assert lines[-2] == "mission complete: the car arrived at post2"
    assert lines[-1].startswith("cycles ") and "arrived yes, time " in lines[-1]
    assert lines[-1].endswith("collisions 0") and "closest obstacle 0." in lines[-1]
    assert math.isfinite(float(lines[-1].split("time ")[1].split(" s")[0]))
