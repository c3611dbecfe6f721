"""A wall the robot can never pass: every move fails. The world stays finite, but an agent
that retries by a failure plan not in tail position grows its intention stack without end,
which makes the state space infinite (tests/verify/test_check_limits.py)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from agentbox.lang.ast import Struct, atom
from agentbox.models import Action, Effect, Outcome, WorldModel


@dataclass(frozen=True)
class Scenario:
    name: str


@dataclass(frozen=True)
class World:
    tries: int = 0  # counts up to 3, then stays: only the agent grows


class Wall(WorldModel):
    default_scenario = "wall"

    def load_scenario(self, path: Path) -> Scenario:
        return Scenario(path.stem)

    def beliefs(self, scenario: Scenario) -> list[Struct]:
        return []

    def goals(self, scenario: Scenario) -> list[Struct]:
        return [atom("reach")]

    def initial(self, scenario: Scenario) -> World:
        return World()

    def percepts(self, scenario: Scenario, world: World, agent: str) -> tuple[Struct, ...]:
        return ()

    def execute(self, scenario: Scenario, world: World, agent: str, action: Action) -> Effect:
        return Effect(World(min(world.tries + 1, 3)), False, "the wall")

    def render(self, scenario: Scenario, world: World, beliefs: object) -> str:
        return "|R"

    def describe(self, scenario: Scenario, world: World) -> str:
        return f"{world.tries} tries"

    def outcome(self, scenario: Scenario, world: World) -> Outcome:
        return Outcome(False, "the wall stands")
