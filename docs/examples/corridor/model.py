"""A 1-D corridor: a robot walks from cell 0 to the last cell; a door on the way may close.

The example model of docs/models.md. The robot perceives ``pos(X)`` and, when the door just
ahead of it is shut, ``door(closed)``; it acts with ``move(forward)``. A scenario scripts the
rounds in which the door is shut in a run; a check may shut it besides, at any round, as many
times as the scenario's ``[check] closes`` says (the door opens again at the next round).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, replace
from pathlib import Path

from agentbox.lang.ast import Number, Struct, atom
from agentbox.models import Action, Effect, Outcome, Proposition, ScenarioError, WorldModel


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    length: int  # cells 0 .. length-1; the robot starts at 0 and must reach length-1
    door: int  # the door's cell
    shut: frozenset[int]  # the rounds in which the door is shut in a run
    closes: int  # how many more times a check may shut it


@dataclass(frozen=True)
class World:
    position: int
    closed: bool
    round: int  # bounded: it stops counting after the last scripted round
    closes_left: int  # the check's budget of extra closures
    bumped: bool = False  # the last move ran into the closed door


class Corridor(WorldModel):
    default_scenario = "door"

    def load_scenario(self, path: Path) -> Scenario:
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
            length, door = int(data["length"]), int(data["door"])
            shut = frozenset(int(r) for r in data.get("shut", []))
            closes = int(data.get("check", {}).get("closes", 0))
        except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as e:
            raise ScenarioError(f"{path}: {type(e).__name__}: {e}") from None
        if not 0 < door < length - 1:
            raise ScenarioError(f"{path}: the door must be inside the corridor (1..{length - 2})")
        return Scenario(data.get("name", path.stem), data.get("description", ""),
                        length, door, shut, closes)  # fmt: skip

    def beliefs(self, scenario: Scenario) -> list[Struct]:
        return [Struct("end", (Number(scenario.length - 1),))]

    def goals(self, scenario: Scenario) -> list[Struct]:
        return [atom("reach")]

    def initial(self, scenario: Scenario) -> World:
        return World(0, 0 in scenario.shut, 0, scenario.closes)

    def percepts(self, scenario: Scenario, world: World, agent: str) -> tuple[Struct, ...]:
        out = [Struct("pos", (Number(world.position),))]
        if world.closed and world.position == scenario.door - 1:
            out.append(Struct("door", (atom("closed"),)))
        return tuple(out)

    def execute(self, scenario: Scenario, world: World, agent: str, action: Action) -> Effect:
        if action.name != "move" or action.args != ("forward",):
            return Effect(world, False, f"unknown action {action}")
        ahead = world.position + 1
        if ahead >= scenario.length:
            return Effect(world, False, "the end of the corridor")
        if world.closed and ahead == scenario.door:
            return Effect(replace(world, bumped=True), False, "bumped into the closed door")
        return Effect(replace(world, position=ahead, bumped=False))

    def advance(self, scenario: Scenario, world: World) -> World:
        # the round counter stops past the last scripted round: a check's states stay finite
        last = max(scenario.shut, default=0) + 1
        next_round = min(world.round + 1, last)
        return replace(world, round=next_round, closed=next_round in scenario.shut, bumped=False)

    def disturbances(self, scenario: Scenario, world: World) -> list[tuple[str, World]]:
        if world.closes_left and not world.closed:
            return [("close", replace(world, closed=True, closes_left=world.closes_left - 1))]
        return []

    def propositions(self) -> dict[str, Proposition]:
        return {
            "at_end": Proposition(lambda s, w: w.position == s.length - 1, "at the last cell"),
            "at": Proposition(lambda s, w, x: w.position == x, "at cell X", ("X",)),
            "door_closed": Proposition(lambda s, w: w.closed, "the door is shut"),
            "bumped": Proposition(lambda s, w: w.bumped, "the last move hit the closed door"),
        }

    def render(self, scenario: Scenario, world: World, beliefs: object) -> str:
        cells = []
        for x in range(scenario.length):
            door = "|" if x == scenario.door and world.closed else " "
            cells.append(door + ("R" if x == world.position else "."))
        return "".join(cells)

    def describe(self, scenario: Scenario, world: World) -> str:
        return f"robot at {world.position}, door {'closed' if world.closed else 'open'}"

    def outcome(self, scenario: Scenario, world: World) -> Outcome:
        if world.position == scenario.length - 1:
            return Outcome(True, "the robot reached the end")
        return Outcome(False, f"the robot stopped at {world.position}")
