"""The port of the authors' grid world (``examples/authors/navigator_world.py``), tested on its
own: no third-party code, so CI runs it. Each expectation is read from their Java
(``NavigatorGridWorld.java``, ``NavMap.java``, github.com/NMAI-lab/jasonMobileAgent)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from agentbox.lang.printer import format_term
from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.environment import load_environment, percept

ROOT = Path(__file__).resolve().parents[2]
SPEC = f"{ROOT / 'examples' / 'authors' / 'navigator_world.py'}:NavigatorGridWorld"


@pytest.fixture
def world() -> Any:
    return load_environment(SPEC)


def texts(world: Any) -> list[str]:
    return [format_term(p) for p in world.percepts("navigator")]


def test_first_percepts_in_the_java_order(world: Any) -> None:
    """At the charger (0,3), after the first perception (battery 10 - 1)."""
    assert texts(world) == [
        "position(0,3)",
        "obstacle(down)",
        "obstacle(left)",
        "map(up)",
        "map(right)",
        "battery(9)",
        "charging(false)",
    ]


def test_each_action_takes_a_unit_of_battery_and_moves_never_fail(world: Any) -> None:
    """``move`` succeeds even when the robot cannot move (the Java ignores ``model.move``'s
    result): into an obstacle, off the grid."""
    assert world.execute("navigator", percept("move(right)"))  # a -> b
    assert world.execute("navigator", percept("move(right)"))  # into the obstacle at c
    assert world.execute("navigator", percept("move(down)"))  # off the grid
    assert world.model.robot == (1, 3)
    got = texts(world)
    assert got[0] == "position(1,3)" and "battery(6)" in got
    assert [t for t in got if t.startswith("obstacle")] == [
        "obstacle(up)",
        "obstacle(down)",
        "obstacle(right)",
    ]


def test_docking_charges_only_at_the_charger_and_blocks_moves(world: Any) -> None:
    world.execute("navigator", percept("station(dock)"))
    assert "battery(20)" in texts(world) and "charging(true)" in texts(world)
    world.execute("navigator", percept("move(up)"))  # refused while charging
    assert world.model.robot == (0, 3) and "battery(20)" in texts(world)
    world.execute("navigator", percept("station(undock)"))
    assert "battery(19)" in texts(world) and "charging(false)" in texts(world)
    world.execute("navigator", percept("move(right)"))
    world.execute("navigator", percept("station(dock)"))  # not at the charger
    assert "charging(false)" in texts(world)


def test_pedestrians_are_perceived_with_their_priority_and_honked_away(world: Any) -> None:
    world.model.robot = (0, 1)  # i, below the pedestrian at m
    world.execute("navigator", percept("honk(horn)"))
    assert (0, 0) not in world.model.pedestrians and (3, 2) in world.model.pedestrians
    world.model.robot = (3, 1)  # l, above the pedestrian at h
    world.execute("navigator", percept("move(up)"))  # into the obstacle at p: stays
    assert "pedestrian(down)[priority(1)]" in texts(world)


def test_other_actions_fail(world: Any) -> None:
    """``getPath``/``setObstacle`` (the environment-assisted variant) are not ported."""
    assert not world.execute("navigator", percept("getPath(a,d)"))
    assert not world.execute("navigator", percept("move(north)"))
    assert not world.execute("navigator", percept("honk(loud)"))


AGENT = """
!go.
+!go <- move(up); move(up); !look.
+!look : position(0,1) & pedestrian(up)[priority(1)] & battery(7) <- honk(horn); !after.
+!after : not pedestrian(_) & battery(6) & map(up) & obstacle(left) & obstacle(right)
   <- move(up); .print(done).
"""


def test_a_small_agent_drives_the_world(world: Any) -> None:
    """a -> e -> i, honk at the pedestrian at m, then into m: battery 9, 8, 7, 6, 5."""
    agent = Agent.from_source(AGENT, "navigator")
    result = Runner([agent], world, RunOptions(max_cycles=200)).run()
    assert (result.reason, result.errors) == ("idle", 0)
    assert world.actions == ["move(up)", "move(up)", "honk(horn)", "move(up)"]
    assert world.model.robot == (0, 0) and world.model.battery == 5
