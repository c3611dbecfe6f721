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
true passable edges, plus any wrong ones), the battery and the mission. :class:`GridModel` is
the model (agentbox.models contract, docs/models.md): besides what the scenario scripts, a check
lets a pedestrian step next to the robot and the battery drain, within its [check] table.
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from agentbox.lang.ast import ListTerm, Number, Struct, atom
from agentbox.lang.printer import format_term
from agentbox.models import (
    Action,
    Effect,
    History,
    Outcome,
    Proposition,
    ScenarioError,
    WorldModel,
)

DIRECTIONS: dict[str, tuple[int, int]] = {
    "up": (0, -1),
    "down": (0, 1),
    "left": (-1, 0),
    "right": (1, 0),
}

# The [check] table: how much the checking face's environment may do, at most, in a run.
CHECK_BOUNDS = {
    "pedestrians": "how many times a pedestrian may step next to the robot (default 0)",
    "pedestrian_cells": "the cells where they may step in (default: any free cell)",
    "drains": "how many times the battery may lose a unit more than the robot's actions use (default 0)",
}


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
    _names: dict[tuple[int, int], str] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_names", {pos: name for name, pos in self.cells.items()})

    def at(self, x: int, y: int) -> str | None:
        return self._names.get((x, y))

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
    try:
        return _scenario(path, data)
    except (TypeError, ValueError, AttributeError) as e:
        # a setting of the wrong kind (a number where a list of cells goes, ...)
        raise ScenarioError(f"{path}: a setting has the wrong type ({e})") from None


def _scenario(path: Path, data: dict[str, Any]) -> Scenario:
    """The scenario a parsed scenario file describes, its names checked."""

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
        if not isinstance(names, list):
            raise ScenarioError(f"{path}: {what} must be a list of cell names")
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
    )
    given = data.get("map", {})
    edges = {tuple(e) for e in given["edges"]} if "edges" in given else set(scenario.true_edges())
    for a, b in given.get("wrong_edges", []):
        if a not in cells or b not in cells:
            raise ScenarioError(f"{path}: the wrong edge {a}-{b} names an unknown cell")
        edges.add((a, b))
        edges.add((b, a))
    for a, b in given.get("missing_edges", []):
        edges.discard((a, b))
        edges.discard((b, a))
    check = dict(data.get("check", {}))
    unknown = set(check) - set(CHECK_BOUNDS)
    if unknown:
        raise ScenarioError(
            f"{path}: [check] has no setting {sorted(unknown)[0]} (the settings are: {', '.join(CHECK_BOUNDS)})"
        )
    for key in ("pedestrians", "drains"):
        if not isinstance(check.get(key, 0), int) or check.get(key, 0) < 0:
            raise ScenarioError(f"{path}: [check] {key} must be a whole number, 0 or more")
    cell_list(check.get("pedestrian_cells", []), "[check] pedestrian_cells")
    fields = {k: v for k, v in scenario.__dict__.items() if k != "_names"}
    fields.update(edges=frozenset(edges), check=check)
    return Scenario(**fields)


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


# ---- the world, as pure functions ------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class World:
    """The world between two rounds. The counters of what the environment may still do are the
    checking face's bounds (always 0 when running)."""

    position: tuple[int, int]
    battery: int
    docked: bool
    standing: frozenset[str]  # pedestrians standing still
    walking: tuple[int, ...]  # each walker's place in its round; -1 once it stepped away
    collided: bool = False  # the last action ran into something
    pedestrians_left: int = 0
    drains_left: int = 0


def start(s: Scenario, pedestrians_left: int = 0, drains_left: int = 0) -> World:
    """The world before the first round."""
    return World(
        s.cells[s.start],
        s.battery_start,
        False,
        s.pedestrians,
        tuple(0 for _ in s.walkers),
        False,
        pedestrians_left,
        drains_left,
    )


def pedestrians_at(s: Scenario, w: World) -> frozenset[str]:
    """The cells pedestrians stand on."""
    if not w.walking:
        return w.standing
    return w.standing | {s.walkers[k][i] for k, i in enumerate(w.walking) if i >= 0}


def next_round(s: Scenario, w: World) -> World:
    """A round passes: walkers take a step (never onto the robot), a docked battery charges."""
    walking = w.walking
    if walking:
        here = s.at(*w.position)
        steps = []
        for k, i in enumerate(walking):
            if i < 0:
                steps.append(i)
                continue
            j = (i + 1) % len(s.walkers[k])
            steps.append(j if s.walkers[k][j] != here else i)
        walking = tuple(steps)
    battery = min(w.battery + s.battery_charge, s.battery_full) if w.docked else w.battery
    if walking == w.walking and battery == w.battery and not w.collided:
        return w
    return World(
        w.position, battery, w.docked, w.standing, walking, False, w.pedestrians_left, w.drains_left
    )


_PERCEPTS: dict[tuple[object, ...], tuple[Struct, ...]] = {}


def sense(s: Scenario, w: World) -> tuple[Struct, ...]:
    """What the robot perceives."""
    pedestrians = pedestrians_at(s, w)
    key = (id(s), w.position, w.battery, w.docked, pedestrians)
    got = _PERCEPTS.get(key)
    if got is not None:
        return got
    x, y = w.position
    out: list[Struct] = [
        Struct("position", (Number(x), Number(y))),
        Struct("resource", (Number(w.battery),)),
        Struct("docked", (atom("true" if w.docked else "false"),)),
    ]
    for d, (dx, dy) in DIRECTIONS.items():
        cell = s.at(x + dx, y + dy)
        if cell is None or cell in s.obstacles:
            out.append(Struct("obstacle", (atom(d),)))
        if cell is not None:
            out.append(Struct("map", (atom(d),)))
            if cell in pedestrians:
                out.append(Struct("pedestrian", (atom(d),)))
    got = _PERCEPTS[key] = tuple(out)
    return got


def act(s: Scenario, w: World, action: Action) -> tuple[World, bool, str]:
    """The robot's action: the new world, whether it succeeded, and what happened (for logs)."""
    name = action.name
    arg = action.args[0] if len(action.args) == 1 and type(action.args[0]) is str else None
    if name == "station" and arg in ("dock", "undock"):
        if s.at(*w.position) != s.charger:
            return w, False, "station: not at the charger"
        return _with(w, docked=arg == "dock"), True, ""
    if w.battery <= 0:
        return w, False, f"{format_term(action.term)}: the battery is empty"
    w = _with(w, battery=max(w.battery - s.battery_drain, 0))
    if name == "move" and arg in DIRECTIONS:
        if w.docked:
            return w, False, "move while docked: refused"
        dx, dy = DIRECTIONS[arg]
        x, y = w.position
        target = s.at(x + dx, y + dy)
        if target is None or target in s.obstacles or target in pedestrians_at(s, w):
            what = (
                "the edge of the grid"
                if target is None
                else "an obstacle"
                if target in s.obstacles
                else "a pedestrian"
            )
            return _with(w, collided=True), False, f"collision: move({arg}) into {what}"
        return _with(w, position=(x + dx, y + dy)), True, ""
    if name == "honk" and arg == "horn":
        x, y = w.position
        near = {s.at(x + dx, y + dy) for dx, dy in DIRECTIONS.values()}
        gone = sorted(
            (w.standing & near)
            | {
                s.walkers[k][i]
                for k, i in enumerate(w.walking)
                if i >= 0 and s.walkers[k][i] in near
            }
        )
        walking = tuple(
            -1 if i >= 0 and s.walkers[k][i] in near else i for k, i in enumerate(w.walking)
        )
        note = "; ".join(f"the pedestrian at {c} steps away" for c in gone)
        return _with(w, standing=w.standing - near, walking=walking), True, note
    return w, False, f"unknown action {format_term(action.term)}"


def _with(w: World, **changes: Any) -> World:
    return replace(w, **changes)


def render(s: Scenario, w: World, beliefs: Sequence[Struct] | None = None) -> str:
    """The world as text: R robot, # obstacle the robot's map knows, ? obstacle its map still
    has an edge into, P pedestrian, C charger, . free."""
    edges = set(s.edges) if beliefs is None else _edges(beliefs)
    pedestrians = pedestrians_at(s, w)
    lines = []
    for y in range(s.height):
        row = []
        for x in range(s.width):
            name = s.at(x, y)
            if name is None:
                row.append("   ")
                continue
            if (x, y) == w.position:
                mark = "R"
            elif name in s.obstacles:
                mark = "?" if any(b == name for _, b in edges) else "#"
            elif name in pedestrians:
                mark = "P"
            elif name == s.charger:
                mark = "C"
            else:
                mark = "."
            row.append(f"{mark}{name:<2}")
        lines.append(" ".join(row))
    state = "docked" if w.docked else "undocked"
    lines.append(f"battery {w.battery}/{s.battery_full} ({state})")
    return "\n".join(lines)


def _edges(beliefs: Sequence[Struct]) -> set[tuple[str, str]]:
    """The robot's map: its possible(A, B) beliefs."""
    return {
        (format_term(b.args[0]), format_term(b.args[1]))
        for b in beliefs
        if b.functor == "possible" and len(b.args) == 2
    }


# ---- the model ---------------------------------------------------------------------------------


class GridModel(WorldModel):
    """The grid world for ``agentbox run`` and ``agentbox check``. In a check, within the bounds
    of the scenario's [check] table, at any round a pedestrian may step next to the robot
    (``pedestrian(C)``) and the battery may lose a unit (``drain``)."""

    percept_signatures = (
        "position/2",
        "resource/1",
        "docked/1",
        "obstacle/1",
        "map/1",
        "pedestrian/1",
    )

    default_scenario = "paper"

    legend = (
        ("R", "the robot"),
        ("#", "an obstacle the robot's map knows"),
        ("?", "an obstacle its map still has an edge into"),
        ("P", "a pedestrian"),
        ("C", "the charger"),
        (".", "a free cell"),
        ("Ra", "a mark, then the name of its cell: the robot at cell a"),
    )

    def load_scenario(self, path: Path) -> Scenario:
        return load_scenario(path)

    def beliefs(self, scenario: Scenario) -> list[Struct]:
        return beliefs(scenario)

    def goals(self, scenario: Scenario) -> list[Struct]:
        return goals(scenario)

    def initial(self, scenario: Scenario) -> World:
        """The world before the first round, with the check's budgets (a run never spends
        them: it takes no disturbances)."""
        bounds = scenario.check
        return start(scenario, int(bounds.get("pedestrians", 0)), int(bounds.get("drains", 0)))

    def percepts(self, scenario: Scenario, world: World, agent: str) -> tuple[Struct, ...]:
        return sense(scenario, world)

    def execute(self, scenario: Scenario, world: World, agent: str, action: Action) -> Effect:
        after, ok, note = act(scenario, world, action)
        return Effect(after, ok, note)

    def advance(self, scenario: Scenario, world: World) -> World:
        return next_round(scenario, world)

    def disturbances(self, scenario: Scenario, world: World) -> list[tuple[str, World]]:
        s, w = scenario, world
        out: list[tuple[str, World]] = []
        if w.pedestrians_left:
            cells = s.check.get("pedestrian_cells")
            allowed = frozenset(cells) if cells else None
            x, y = w.position
            taken = pedestrians_at(s, w)
            for dx, dy in DIRECTIONS.values():
                cell = s.at(x + dx, y + dy)
                if cell is None or cell in s.obstacles or cell in taken:
                    continue
                if allowed is not None and cell not in allowed:
                    continue
                stepped = _with(
                    w, standing=w.standing | {cell}, pedestrians_left=w.pedestrians_left - 1
                )
                out.append((f"pedestrian({cell})", stepped))
        if w.drains_left and w.battery > 0:
            out.append(("drain", _with(w, battery=w.battery - 1, drains_left=w.drains_left - 1)))
        return out

    def propositions(self) -> Mapping[str, Proposition]:
        return PROPOSITIONS

    def render(self, scenario: Scenario, world: World, beliefs: Sequence[Struct] | None) -> str:
        return render(scenario, world, beliefs)

    def describe(self, scenario: Scenario, world: World) -> str:
        s, w = scenario, world
        peds = ",".join(sorted(pedestrians_at(s, w))) or "none"
        docked = ", docked" if w.docked else ""
        return f"robot at {s.at(*w.position)}, battery {w.battery}{docked}, pedestrians {peds}"

    def outcome(self, scenario: Scenario, world: World) -> Outcome:
        """The mission is complete when the robot is at its destination."""
        here, there = scenario.at(*world.position), scenario.destination
        if here == there:
            return Outcome(True, "mission complete")
        why = " with an empty battery" if world.battery <= 0 else ""
        return Outcome(False, f"mission failed: the robot stopped at {here}{why}, not at {there}")

    def statistics(self, scenario: Scenario, history: History) -> dict[str, int]:
        """Actions, collisions, recharges (dockings) and the lowest battery of a run."""
        steps: list[tuple[World, World]] = [(m.before, m.after) for m in history.actions()]  # type: ignore[misc]
        worlds: list[World] = history.worlds()  # type: ignore[assignment]
        return {
            "actions": len(steps),
            "collisions": sum(1 for _, after in steps if after.collided),
            "recharges": sum(1 for before, after in steps if after.docked and not before.docked),
            "lowest battery": min(w.battery for w in worlds),
        }


def _pedestrian_near(s: Scenario, w: World) -> bool:
    x, y = w.position
    near = pedestrians_at(s, w)
    return any(s.at(x + dx, y + dy) in near for dx, dy in DIRECTIONS.values())


PROPOSITIONS: dict[str, Proposition] = {
    "at": Proposition(
        lambda s, w, cell: w.position == s.cells[cell],
        "the robot is at the cell",
        ("Cell",),
        accepts=lambda s, cell: cell in s.cells,
    ),
    "at_destination": Proposition(
        lambda s, w: w.position == s.cells[s.destination], "the robot is at its destination"
    ),
    "collision": Proposition(lambda s, w: w.collided, "the last action ran into something"),
    "docked": Proposition(lambda s, w: w.docked, "the robot is docked at the charger"),
    "battery_empty": Proposition(lambda s, w: w.battery <= 0, "the battery is empty"),
    "battery_low": Proposition(
        lambda s, w: w.battery <= s.battery_low, "the battery is at or below the robot's low mark"
    ),
    "pedestrian_near": Proposition(_pedestrian_near, "a pedestrian is next to the robot"),
}
