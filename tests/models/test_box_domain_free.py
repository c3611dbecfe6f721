"""The Agent in a Box library assumes no grid: a warehouse robot on a 6x6 floor with other cell
names, other percepts and other actions runs on the same box files, unchanged."""

from __future__ import annotations

import io
from pathlib import Path

from agentbox.lang.ast import ListTerm, Number, Struct, atom
from agentbox.lang.parser import parse_file
from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import Environment
from agentbox.runtime.runner import Runner, RunOptions
from agentbox.semantics.loader import load_agent

AGENT = Path(__file__).parent / "warehouse" / "agent.asl"
AISLES = "abcdef"


def cell(x: int, y: int) -> str:
    return f"{AISLES[x]}{y + 1}"


def position(name: str) -> tuple[int, int]:
    return AISLES.index(name[0]), int(name[1:]) - 1


def neighbours(name: str) -> list[str]:
    x, y = position(name)
    return [
        cell(x + dx, y + dy)
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
        if 0 <= x + dx < 6 and 0 <= y + dy < 6
    ]


class Warehouse(Environment):
    """Shelves block cells; a pallet the robot's map does not know blocks d1; a person stands
    at f4; the charger is at a1."""

    shelves = frozenset({"b2", "b3", "b4", "d3", "d4", "d5"})
    unmapped = "d1"

    def __init__(self, charge: int) -> None:
        self.at = "a1"
        self.people = {"f4"}
        self.charge = charge
        self.docked = False
        self.collisions = 0
        self.actions: list[tuple[str, str]] = []

    def percepts(self, agent: str) -> list[Struct]:
        out = [
            Struct("at", (atom(self.at),)),
            Struct("resource", (Number(self.charge),)),
            Struct("docked", (atom("true" if self.docked else "false"),)),
        ]
        for n in neighbours(self.at):
            if n in self.shelves or n == self.unmapped:
                out.append(Struct("obstacle", (atom(n),)))
            if n in self.people:
                out.append(Struct("person", (atom(n),)))
        return out

    def execute(self, agent: str, action: Struct) -> bool:
        self.actions.append((self.at, str(action.functor)))
        if action.functor == "station":
            self.docked = action.args[0] == atom("dock") and self.at == "a1"
            return self.at == "a1"
        self.charge -= 1
        if action.functor == "beep":
            self.people -= set(neighbours(self.at))
            return True
        target = str(action.args[0].functor)  # type: ignore[union-attr]
        if (
            target not in neighbours(self.at)
            or target in self.shelves | self.people | {self.unmapped}
            or self.docked
        ):
            self.collisions += 1
            return False
        self.at = target
        return True

    def update(self) -> None:
        if self.docked:
            self.charge = min(self.charge + 4, 24)

    def finished(self) -> bool:
        return True


def robot(charge_low: int) -> Agent:
    free = [cell(x, y) for x in range(6) for y in range(6) if cell(x, y) not in Warehouse.shelves]
    beliefs = [
        Struct(
            "locationName", (atom(c), ListTerm((Number(position(c)[0]), Number(position(c)[1]))))
        )
        for c in free
    ]
    for c in free:
        for n in neighbours(c):
            if n in free:  # d1 is free as far as the map knows
                beliefs.append(Struct("possible", (atom(c), atom(n))))
    beliefs += [
        Struct("stationLocation", (atom("a1"),)),
        Struct("resourceMin", (Number(charge_low),)),
        Struct("resourceMax", (Number(24),)),
    ]
    goal = Struct("mission", (atom("navigate"), ListTerm((atom("f6"),))))
    state = load_agent(parse_file(AGENT), "warehouse", extra_beliefs=beliefs, extra_goals=[goal])
    return Agent(state)


def run(charge: int, low: int) -> tuple[Warehouse, Agent, str]:
    env = Warehouse(charge)
    agent = robot(low)
    out = io.StringIO()
    result = Runner([agent], env, RunOptions(max_cycles=5_000), out, out).run()
    assert result.reason == "idle", out.getvalue()
    return env, agent, out.getvalue()


def test_the_box_drives_a_robot_that_knows_no_grid() -> None:
    env, agent, out = run(charge=30, low=3)
    assert env.at == "f6", out
    assert env.collisions == 0
    beep = env.actions.index(("f3", "beep"))  # next to the person at f4, before going there
    assert env.actions[beep + 1] == ("f3", "go")
    assert not agent.believes("mission(navigate,[f6])")  # the mission ended and cleared its note


def test_the_box_updates_the_map_for_a_robot_naming_cells_in_its_percepts() -> None:
    env, agent, _ = run(charge=30, low=3)
    assert env.at == "f6"
    # the robot saw d1 from c1 and from d2: those edges left its map; e1, where it never was,
    # keeps its own
    assert not agent.believes("possible(c1,d1)") and not agent.believes("possible(d2,d1)")
    assert agent.believes("possible(e1,d1)")
    assert ("c1", "go") in env.actions and ("d1", "go") not in env.actions


def test_the_box_recharges_a_robot_that_knows_no_grid() -> None:
    env, _agent, out = run(charge=9, low=4)
    assert env.at == "f6", out
    names = [a for _, a in env.actions]
    assert names.count("station") == 2  # dock, undock
    assert env.collisions == 0
    assert env.charge >= 0


def test_the_box_files_are_the_ones_the_grid_robot_uses() -> None:
    program = parse_file(AGENT)
    sources = {Path(p.loc.file).name for p in program.plans if p.loc is not None}
    assert {
        "mission.asl",
        "navigation.asl",
        "map_update.asl",
        "resource.asl",
        "agent.asl",
    } <= sources
