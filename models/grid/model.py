"""The grid world of the paper's first case study (§4.4.1, §5.1.1, §5.2).

A grid of named cells (rows listed from the top; x grows to the right, y downwards), with
obstacles, pedestrians, a charging station and a battery. The robot perceives its position,
the battery level (``resource(N)``), whether it is docked (``docked(true|false)``), and for
each direction whether the neighbouring cell is an obstacle or off the grid
(``obstacle(Dir)``), a pedestrian (``pedestrian(Dir)``) or on the grid (``map(Dir)``). It acts
with ``move(Dir)``, ``honk(horn)`` (adjacent pedestrians step away), ``station(dock)`` and
``station(undock)`` (at the station). Every action uses one unit of battery; docked, the
battery charges each round. Moving into an obstacle, a pedestrian or off the grid is refused
and counted as a collision; with an empty battery the robot cannot move.

A scenario (``scenarios/*.toml``) gives the grid, the world, the map the robot is given (the
true passable edges, plus any wrong ones), the battery and the mission. The checking face
(for ``agentbox check``) is :func:`checking_model`.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from collections.abc import Sequence

from agentbox.lang.ast import ListTerm, Number, Struct, Term, atom
from agentbox.lang.printer import format_term
from agentbox.runtime.environment import Environment

DIRECTIONS: dict[str, tuple[int, int]] = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}
HERE = Path(__file__).parent
default_scenario = "paper"


class ScenarioError(Exception):
    """A scenario file that is not right, with a one-line message."""


@dataclass(frozen=True)
class Scenario:
    """Everything a scenario file says."""

    name: str
    description: str
    cells: dict[str, tuple[int, int]]  # name -> (x, y)
    width: int
    height: int
    obstacles: frozenset[str]
    pedestrians: frozenset[str]
    walkers: tuple[tuple[str, ...], ...]  # pedestrians walking a round of cells, a cell a round
    charger: str | None
    edges: frozenset[tuple[str, str]]  # the map the robot is given (both directions listed)
    battery_start: int
    battery_drain: int
    battery_low: int
    battery_full: int
    battery_charge: int
    start: str
    destination: str
    check: dict[str, Any] = field(default_factory=dict)

    def at(self, x: int, y: int) -> str | None:
        for name, pos in self.cells.items():
            if pos == (x, y):
                return name
        return None

    def true_edges(self) -> frozenset[tuple[str, str]]:
        """The passable edges of the real world: neighbours that are both free of obstacles."""
        out = set()
        for a, (x, y) in self.cells.items():
            for dx, dy in DIRECTIONS.values():
                b = self.at(x + dx, y + dy)
                if b is not None and a not in self.obstacles and b not in self.obstacles:
                    out.add((a, b))
        return frozenset(out)


def load_scenario(path: Path) -> Scenario:
    """Read a scenario file."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ScenarioError(f"{path}: {e}") from None

    def need(table: str, key: str) -> Any:
        try:
            return data[table][key]
        except KeyError:
            raise ScenarioError(f"{path}: missing [{table}] {key}") from None

    rows = need("grid", "rows")
    cells: dict[str, tuple[int, int]] = {}
    for y, row in enumerate(rows):
        for x, name in enumerate(row.split()):
            if name in cells:
                raise ScenarioError(f"{path}: the cell name {name} is used twice")
            cells[name] = (x, y)
    width = max(len(r.split()) for r in rows)
    height = len(rows)
    world = data.get("world", {})

    def cell_list(names: list[str], what: str) -> frozenset[str]:
        for n in names:
            if n not in cells:
                raise ScenarioError(f"{path}: {what} names an unknown cell {n}")
        return frozenset(names)

    obstacles = cell_list(world.get("obstacles", []), "obstacles")
    pedestrians = cell_list(world.get("pedestrians", []), "pedestrians")
    walkers: tuple[tuple[str, ...], ...] = ()
    for w in world.get("walkers", []):
        cell_list(w, "a walker's round")
        if not w:
            raise ScenarioError(f"{path}: a walker needs at least one cell")
        walkers += (tuple(w),)
    charger = world.get("charger")
    if charger is not None and charger not in cells:
        raise ScenarioError(f"{path}: the charger is on an unknown cell {charger}")
    battery = data.get("battery", {})
    mission = data.get("mission", {})
    start = mission.get("start")
    destination = mission.get("destination")
    for what, c in (("start", start), ("destination", destination)):
        if c not in cells:
            raise ScenarioError(f"{path}: the mission {what} {c!r} is not a cell")
    scenario = Scenario(
        name=data.get("name", path.stem),
        description=data.get("description", ""),
        cells=cells,
        width=width,
        height=height,
        obstacles=obstacles,
        pedestrians=pedestrians,
        walkers=walkers,
        charger=charger,
        edges=frozenset(),
        battery_start=int(battery.get("start", 100)),
        battery_drain=int(battery.get("drain", 1)),
        battery_low=int(battery.get("low", 0)),
        battery_full=int(battery.get("full", 100)),
        battery_charge=int(battery.get("charge", 5)),
        start=start,
        destination=destination,
        check=data.get("check", {}),
    )
    given = data.get("map", {})
    if "edges" in given:
        edges = {tuple(e) for e in given["edges"]}
    else:
        edges = set(scenario.true_edges())
    for a, b in given.get("wrong_edges", []):
        if a not in cells or b not in cells:
            raise ScenarioError(f"{path}: the wrong edge {a}-{b} names an unknown cell")
        edges.add((a, b))
        edges.add((b, a))
    for a, b in given.get("missing_edges", []):
        edges.discard((a, b))
        edges.discard((b, a))
    return Scenario(**{**scenario.__dict__, "edges": frozenset(edges)})  # type: ignore[arg-type]


def scenarios() -> list[str]:
    """The scenarios shipped with the model."""
    return sorted(p.stem for p in (HERE / "scenarios").glob("*.toml"))


def beliefs(s: Scenario) -> list[Struct]:
    """What the robot is told: the map, the station and the resource bounds."""
    out: list[Struct] = []
    for name, (x, y) in sorted(s.cells.items(), key=lambda kv: (kv[1][1], kv[1][0])):
        out.append(Struct("locationName", (atom(name), ListTerm((Number(x), Number(y))))))
    for a, b in sorted(s.edges):
        out.append(Struct("possible", (atom(a), atom(b))))
    if s.charger is not None:
        out.append(Struct("stationLocation", (atom(s.charger),)))
    out.append(Struct("resourceMin", (Number(s.battery_low),)))
    out.append(Struct("resourceMax", (Number(s.battery_full),)))
    return out


def goals(s: Scenario) -> list[Struct]:
    return [Struct("mission", (atom("navigate"), ListTerm((atom(s.destination),))))]


class GridWorld(Environment):
    """The grid world as an environment for ``agentbox run`` (one robot)."""

    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        s = self.scenario
        self.position = s.cells[s.start]
        self.battery = s.battery_start
        self.docked = False
        self.standing = set(s.pedestrians)
        self.walking = dict.fromkeys(range(len(s.walkers)), 0)  # walker -> where in its round
        self.collisions = 0
        self.actions = 0
        self.recharges = 0
        self.lowest_battery = self.battery
        self.log: list[str] = []

    @property
    def pedestrians(self) -> set[str]:
        """The cells pedestrians stand on now."""
        walkers = self.scenario.walkers
        return self.standing | {walkers[w][i] for w, i in self.walking.items()}

    # ---- what the robot perceives -------------------------------------------------------

    def _cell(self, x: int, y: int) -> str | None:
        return self.scenario.at(x, y)

    def percepts(self, agent: str) -> list[Struct]:
        x, y = self.position
        out: list[Struct] = [
            Struct("position", (Number(x), Number(y))),
            Struct("resource", (Number(self.battery),)),
            Struct("docked", (atom("true" if self.docked else "false"),)),
        ]
        pedestrians = self.pedestrians
        for d, (dx, dy) in DIRECTIONS.items():
            cell = self._cell(x + dx, y + dy)
            if cell is None or cell in self.scenario.obstacles:
                out.append(Struct("obstacle", (atom(d),)))
            if cell is not None:
                out.append(Struct("map", (atom(d),)))
                if cell in pedestrians:
                    out.append(Struct("pedestrian", (atom(d),)))
        return out

    # ---- what the robot does ---------------------------------------------------------------

    def execute(self, agent: str, action: Struct) -> bool:
        self.actions += 1
        name = action.functor
        arg = action.args[0].functor if action.args and isinstance(action.args[0], Struct) else None
        if name == "station" and arg in ("dock", "undock"):
            return self._station(arg == "dock")
        if self.battery <= 0:
            self.log.append(f"{_show(action)}: the battery is empty")
            return False
        self.battery = max(self.battery - self.scenario.battery_drain, 0)
        self.lowest_battery = min(self.lowest_battery, self.battery)
        if name == "move" and arg in DIRECTIONS:
            if self.docked:
                self.log.append("move while docked: refused")
                return False
            dx, dy = DIRECTIONS[arg]
            x, y = self.position
            target = self._cell(x + dx, y + dy)
            if target is None or target in self.scenario.obstacles or target in self.pedestrians:
                self.collisions += 1
                what = "the edge of the grid" if target is None else "an obstacle" if target in self.scenario.obstacles else "a pedestrian"
                self.log.append(f"collision: move({arg}) into {what}")
                return False
            self.position = (x + dx, y + dy)
            return True
        if name == "honk":
            x, y = self.position
            near = {self._cell(x + dx, y + dy) for dx, dy in DIRECTIONS.values()}
            walkers = self.scenario.walkers
            for cell in sorted(self.standing & near):
                self.standing.discard(cell)
                self.log.append(f"the pedestrian at {cell} steps away")
            for w, i in list(self.walking.items()):
                if walkers[w][i] in near:
                    del self.walking[w]
                    self.log.append(f"the pedestrian at {walkers[w][i]} steps away")
            return True
        self.log.append(f"unknown action {_show(action)}")
        return False

    def _station(self, dock: bool) -> bool:
        here = self.scenario.at(*self.position)
        if here != self.scenario.charger:
            self.log.append("station: not at the charger")
            return False
        if dock:
            if not self.docked:
                self.docked = True
                self.recharges += 1
        else:
            self.docked = False
        return True

    def update(self) -> None:
        """A round passes: walkers take a step (not onto the robot), a docked battery charges."""
        here = self.location
        for w, i in self.walking.items():
            round_ = self.scenario.walkers[w]
            j = (i + 1) % len(round_)
            if round_[j] != here:
                self.walking[w] = j
        if self.docked:
            self.battery = min(self.battery + self.scenario.battery_charge, self.scenario.battery_full)

    def finished(self) -> bool:
        return True

    def outcome(self) -> tuple[bool, str]:
        """Whether the mission completed: the robot is at its destination."""
        here, there = self.location, self.scenario.destination
        if here == there:
            return True, ""
        why = " with an empty battery" if self.battery <= 0 else ""
        return False, f"the robot stopped at {here}{why}, not at {there}"

    def statistics(self) -> dict[str, int]:
        return {
            "actions": self.actions,
            "collisions": self.collisions,
            "recharges": self.recharges,
            "lowest battery": self.lowest_battery,
        }

    # ---- reporting ---------------------------------------------------------------------------

    @property
    def location(self) -> str | None:
        return self.scenario.at(*self.position)

    def render(self, beliefs: Sequence[Struct] | None = None) -> str:
        """The world as text: R robot, # obstacle the robot's map knows, ? obstacle its map
        misses (it still has an edge into it), P pedestrian, C charger, . free."""
        s = self.scenario
        edges = set(s.edges) if beliefs is None else _edges(beliefs)
        lines = []
        for y in range(s.height):
            row = []
            for x in range(s.width):
                name = s.at(x, y)
                if name is None:
                    row.append("   ")
                    continue
                if (x, y) == self.position:
                    mark = "R"
                elif name in s.obstacles:
                    mark = "?" if any(b == name for _, b in edges) else "#"
                elif name in self.pedestrians:
                    mark = "P"
                elif name == s.charger:
                    mark = "C"
                else:
                    mark = "."
                row.append(f"{mark}{name:<2}")
            lines.append(" ".join(row))
        state = "docked" if self.docked else "undocked"
        lines.append(f"battery {self.battery}/{s.battery_full} ({state}), collisions {self.collisions}")
        return "\n".join(lines)


def _edges(beliefs: Sequence[Struct]) -> set[tuple[str, str]]:
    """The robot's map: its possible(A, B) beliefs."""
    return {
        (format_term(b.args[0]), format_term(b.args[1]))
        for b in beliefs
        if b.functor == "possible" and len(b.args) == 2
    }


def _show(t: Term) -> str:
    return format_term(t)


def environment(scenario: Scenario) -> GridWorld:
    return GridWorld(scenario)
