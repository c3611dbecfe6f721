"""The authors' own car agent (github.com/NMAI-lab/AirSimNavigatingCar,
``asl/AgentInABox/carController.asl`` and the files it includes by absolute Windows paths) runs
unchanged on models/car, found with the include path (``-I``), and reaches its destination.

Their code is not in this repository. Bring the repository's ``asl/`` folder (with the ``fetch``
tool or ``git clone``) into ``$AGENTBOX_AUTHORS_SOURCES/AirSimNavigatingCar/asl/`` (default:
``third_party/`` at the project's root); without it these tests are skipped.

What it does (their map, their one-way roads, their plans):

- The agent brings its own map (``AgentInABox/map.asl``: post1 … post5, ``possible`` one way
  only, post5 4.6 m east of where ``asl/map.asl`` puts it), so it is given the scenario's goal
  and none of its beliefs. Their ``navigation.range``/``bearing`` are called by their Java
  package's name, which models/car/actions.py registers too.
- ``mission`` (post1 to post3): it arrives, by post2 and post5, as our agent does.
- ``paper``: it hits the parked car. carController.asl includes ``obstacleAvoidStopper.asl``,
  whose plan needs a belief ``obstacleStop`` nothing gives it (the steering plan of Listing 15
  is commented out there): the version on GitHub does not avoid obstacles.
- ``lane-keep`` (post4 to post1): it never moves. Their ``nearestLocation`` rule takes a post
  nearer than *some* other post: from post4 that is post1, the first post listed, 177 m away. So
  A* plans from post1 to post1, a route with no ``drive`` step, and ``!navigate`` adopts itself
  again, for ever (the run ends at its cycle limit). Their map, with ``possible(post2, post4)``
  but no ``possible(post4, post2)``, would have had no route from post4 either.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

import pytest

from agentbox.lang.parser import parse_file
from agentbox.lang.printer import format_term
from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.models import ModelEnvironment, load_model
from agentbox.semantics.loader import load_agent
from agentbox.semantics.step import Transition

ROOT = Path(__file__).resolve().parents[3]
SOURCES = Path(os.environ.get("AGENTBOX_AUTHORS_SOURCES", ROOT / "third_party"))
AIB = SOURCES / "AirSimNavigatingCar" / "asl" / "AgentInABox"


def drive(name: str) -> tuple[Any, list[str]]:
    if not (AIB / "carController.asl").is_file():
        pytest.skip(
            f"the authors' sources are not in {AIB} (NMAI-lab/AirSimNavigatingCar; see this "
            "module's docstring, or set AGENTBOX_AUTHORS_SOURCES)"
        )
    model = load_model(ROOT / "models" / "car")
    scenario = model.scenario(name)
    program = parse_file(AIB / "carController.asl", [AIB])  # their includes: D:/Local Documents/…
    state = load_agent(program, "car", extra_beliefs=(), extra_goals=model.world.goals(scenario))
    agent = Agent(state)
    env = ModelEnvironment(model.world, scenario)
    actions: list[str] = []

    def observe(a: Agent, t: Transition) -> None:
        actions.extend(format_term(x) for x in t.actions)

    runner = Runner([agent], env, RunOptions(max_cycles=1500), io.StringIO(), io.StringIO())
    runner.observers.append(observe)
    runner.run()
    return env, actions


def test_their_agent_drives_the_mission_to_post3() -> None:
    env, actions = drive("mission")
    assert env.outcome().complete, env.outcome().summary
    assert actions[:2] == ["steering(-0.003045767944143463)", "setSpeed(8)"]
    assert actions.count("setSpeed(0)") == 3  # at post2, post5 and post3


def test_their_agent_does_not_avoid_the_parked_car() -> None:
    env, actions = drive("paper")
    assert env.world.collided and "steering(-0.3)" not in actions


def test_their_nearest_post_rule_plans_from_the_wrong_post() -> None:
    env, actions = drive("lane-keep")
    assert actions == [] and not env.outcome().complete
