"""The mail delivery robot of the paper's third case study (§4.4.3, §5.1.3, §5.2.2-5.2.3).

An iRobot-Create-like robot in a lab given as a grid of named locations (``x`` to the east,
``y`` to the north, as the authors' ``map.asl``), with walls and furniture (cells without a
name), chairs or people that may stand in a corridor between two locations, and a docking
station. The robot is driven as Listings 23-24 drive it, by pulses ``drivexy(Linear, Rotation)``:

- a turn pulse ``drivexy(0, R)`` turns it by 45° per 4.1 of ``R`` (positive: to the left), so
  ``turnRate(0, 4.1)`` twice is a quarter turn; turning forgets any part of a cell driven;
- a drive pulse ``drivexy(L, 0)`` drives it a fifth of a cell per 0.5 of ``L`` (negative:
  backwards), so ``driveRate(0.5, 0)`` five times is one cell, and the fifth pulse moves it
  into the next cell along its heading; if a wall, a piece of furniture, the edge of the lab or
  a chair is in the way, it stays where it is (pressed against it) and the bumper is pressed;
- an arc pulse ``drivexy(L, R)`` (both non-zero) is a tenth of the half circle of Listing 25:
  after ten of them the robot has gone round whatever stood ahead of it, into the cell to the
  side ``R`` turns it to (to the right for ``R < 0``), facing back; its heading turns 45° after
  the 3rd, 5th, 8th and 10th pulse. Any other pulse in between abandons the arc.

``bumper(pressed)`` is perceived from a bump until the robot next turns or moves. The battery
is perceived as a charge ratio ``resource(R)``: it loses a unit each time the robot sets off
from a location (the motors' draw is highest as they start) and gains a unit a
round while docked (``station(dock)`` at the station, ``station(undock)``). ``drive(stop)``
stops the robot; when it stops at the sender of the next letter the sender hands the letter
over, at its receiver the receiver takes it (one hand-over a stop), so the world knows whether
the robot carries mail. A check may also drain the battery while the robot is between two
locations (``[check] drains``) and put a chair in a corridor next to it (``blockers``).
The user interface sends the robot the next mission as a message from ``user``, ``achieve
mission(collectAndDeliverMail, [Sender, Receiver])``, in the first round and once the previous
letter is delivered (the authors' UI sends ``achieve collectAndDeliverMail(Sender, Receiver)``).
The percept ``odometry(X, Y)`` is where the wheels' odometry puts the robot (the agent does
not use it; properties compare it with the agent's ``position`` note).
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from agentbox.lang.ast import ListTerm, Number, Struct, atom
from agentbox.models import (
    Action,
    Effect,
    Incoming,
    Outcome,
    Proposition,
    ScenarioError,
    WorldModel,
)

# headings in 45° steps, counter-clockwise from east (the authors' e, n, w, s are 0, 2, 4, 6)
HEADINGS: tuple[tuple[int, int], ...] = (
    (1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1),
)  # fmt: skip
ARROWS = ">/^\\<,v."  # how the robot is drawn facing each heading
COMPASS = {"e": 0, "n": 2, "w": 4, "s": 6}
TURN_UNIT = 4.1  # rotation of one 45° turn pulse
DRIVE_UNIT = 0.5  # linear speed of one fifth-of-a-cell pulse
FIFTHS = 5  # drive pulses to a cell
ARC_PULSES = 10  # arc pulses to the half circle
ARC_TURNS = (3, 5, 8, 10)  # the arc pulses after which the heading turns by 45°

# The [check] table: how much more the checking face's environment may do in a run.
CHECK_BOUNDS = {
    "blockers": "how many times a chair may appear between the robot and a neighbouring location (default 0)",
    "presses": "how many times someone may press the bumper (default 0)",
    "drains": "how many times the battery may lose a unit more than driving uses, while the robot is between two locations (default 0)",
}


def _edge(a: str, b: str) -> tuple[str, str]:
    return (a, b) if a <= b else (b, a)


@dataclass(frozen=True)
class Scenario:
    """Everything a scenario file says."""

    name: str
    description: str
    cells: Mapping[str, tuple[int, int]]  # location -> (x, y)
    width: int
    height: int
    edges: frozenset[tuple[str, str]]  # the corridors between neighbouring locations (a < b)
    chairs: frozenset[tuple[str, str]]  # corridors a chair stands in from the start
    station: str
    start: str
    heading: int
    battery_start: int
    battery_units: int  # units in a full battery: the ratio is units / battery_units
    battery_min: float
    battery_max: float
    missions: tuple[tuple[str, str], ...]  # (sender, receiver), in the order the user sends them
    direct: bool  # the authors' UI: it asks for !collectAndDeliverMail, not !mission
    presses: tuple[int, ...]  # rounds at which someone presses the bumper (Fig. 21)
    check: Mapping[str, int]
    origin: tuple[int, int] = (0, 0)  # the coordinates of the south-west corner of the rows
    authors: bool = False  # the authors' percepts and map (their mailAgent.asl, docs/mail.md)

    def at(self, x: int, y: int) -> str | None:
        for name, pos in self.cells.items():
            if pos == (x, y):
                return name
        return None


def load(path: Path) -> Scenario:
    """Read a scenario file (raising ScenarioError with a one-line message)."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ScenarioError(f"{path}: {e}") from None
    try:
        return _scenario(path, data)
    except (TypeError, ValueError, AttributeError, KeyError) as e:
        raise ScenarioError(f"{path}: a setting is missing or has the wrong type ({e})") from None


def _scenario(path: Path, data: dict[str, Any]) -> Scenario:
    rows = data["lab"]["rows"]
    ox, oy = (int(v) for v in data["lab"].get("origin", (0, 0)))
    height = len(rows)
    cells: dict[str, tuple[int, int]] = {}
    width = 0
    for i, row in enumerate(rows):
        names = row.split()
        width = max(width, len(names))
        for x, name in enumerate(names):
            if name == "#":
                continue
            if name in cells:
                raise ScenarioError(f"{path}: the location {name} is used twice")
            cells[name] = (ox + x, oy + height - 1 - i)

    def known(name: object, what: str) -> str:
        if not isinstance(name, str) or name not in cells:
            raise ScenarioError(f"{path}: {what} {name!r} is not a location of the lab")
        return name

    edges = set()
    for name, (x, y) in cells.items():
        for dx, dy in ((1, 0), (0, 1)):
            other = next((n for n, p in cells.items() if p == (x + dx, y + dy)), None)
            if other is not None:
                edges.add(_edge(name, other))
    lab = data["lab"]
    chairs = set()
    for pair in lab.get("chairs", []):
        a, b = known(pair[0], "a chair's"), known(pair[1], "a chair's")
        if _edge(a, b) not in edges:
            raise ScenarioError(f"{path}: no corridor between {a} and {b} for a chair")
        chairs.add(_edge(a, b))
    robot = data.get("robot", {})
    heading = robot.get("heading", "e")
    if heading not in COMPASS:
        raise ScenarioError(f"{path}: [robot] heading must be one of e, n, w, s")
    battery = data.get("battery", {})
    missions = tuple(
        (known(m[0], "a mission's sender"), known(m[1], "a mission's receiver"))
        for m in data.get("missions", {}).get("mail", [])
    )
    check = dict(data.get("check", {}))
    for key, value in check.items():
        if key not in CHECK_BOUNDS:
            raise ScenarioError(
                f"{path}: [check] has no setting {key} (the settings are: {', '.join(CHECK_BOUNDS)})"
            )
        if not isinstance(value, int) or value < 0:
            raise ScenarioError(f"{path}: [check] {key} must be a whole number, 0 or more")
    return Scenario(
        name=data.get("name", path.stem),
        description=data.get("description", ""),
        cells=cells,
        width=width,
        height=height,
        edges=frozenset(edges),
        chairs=frozenset(chairs),
        station=known(lab.get("station"), "the station"),
        start=known(robot.get("start", lab.get("station")), "the robot's start"),
        heading=COMPASS[heading],
        battery_start=int(battery.get("start", 20)),
        battery_units=int(battery.get("units", 20)),
        battery_min=float(battery.get("min", 0.5)),
        battery_max=float(battery.get("max", 0.95)),
        missions=missions,
        direct=bool(data.get("missions", {}).get("direct", False)),
        presses=tuple(int(r) for r in data.get("events", {}).get("presses", [])),
        check=check,
        origin=(ox, oy),
        authors=bool(data.get("agent", {}).get("authors", False)),
    )


# ---- the world, as pure functions ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class World:
    """The world between two rounds. ``carrying`` is the index of the mission whose letter the
    robot carries (-1: none), ``delivered`` how many letters have been delivered; the last three
    fields are what the checking face's environment may still do (always 0 in a run)."""

    cell: str
    heading: int
    fifths: int  # fifths of a cell driven along the heading (negative: backwards)
    arc: int  # arc pulses done of the half circle
    bumper: bool
    battery: int
    docked: bool
    carrying: int
    delivered: int
    chairs: frozenset[tuple[str, str]]
    sent: int = 0  # how many missions the user interface has sent
    outbox: Struct | None = None  # the mission it sends this round (none: it sends nothing)
    round: int = 0  # counted only while the scenario still scripts a bumper press
    bumps: int = 0  # how many times the robot bumped into something (for the run's summary)
    blockers_left: int = 0
    presses_left: int = 0
    drains_left: int = 0


def initial(s: Scenario) -> World:
    """The world before the first round (with the [check] budgets, which only a check uses)."""
    bounds = s.check
    return World(
        cell=s.start,
        heading=s.heading,
        fifths=0,
        arc=0,
        bumper=False,
        battery=s.battery_start,
        docked=False,
        carrying=-1,
        delivered=0,
        chairs=s.chairs,
        blockers_left=bounds.get("blockers", 0),
        presses_left=bounds.get("presses", 0),
        drains_left=bounds.get("drains", 0),
    )


def neighbour(s: Scenario, cell: str, heading: int) -> str | None:
    """The location next to ``cell`` along ``heading`` (None: a wall or the lab's edge)."""
    x, y = s.cells[cell]
    dx, dy = HEADINGS[heading % 8]
    return s.at(x + dx, y + dy)


def _passable(s: Scenario, w: World, a: str, b: str | None, heading: int) -> bool:
    """Whether the robot can go from ``a`` to ``b`` (diagonal headings: never)."""
    return (
        b is not None
        and heading % 2 == 0
        and _edge(a, b) in s.edges
        and _edge(a, b) not in w.chairs
    )


def _enter(s: Scenario, w: World, target: str | None, heading: int, **changes: Any) -> World:
    """The robot moves into ``target`` (a cell driven: a unit of battery), or bumps."""
    if not _passable(s, w, w.cell, target, heading):
        return replace(w, bumper=True, bumps=w.bumps + 1, **changes)
    assert target is not None
    return replace(w, cell=target, bumper=False, **changes)


def drivexy(s: Scenario, w: World, linear: float, rotation: float) -> World:
    """One pulse of the wheels (see the module's docstring for the mapping)."""
    if linear == 0 and rotation == 0:
        return replace(w, fifths=0, arc=0)
    if linear == 0:  # a turn pulse
        steps = round(rotation / TURN_UNIT)
        return replace(w, heading=(w.heading + steps) % 8, fifths=0, arc=0, bumper=False)
    if rotation == 0:  # a drive pulse
        fifths = w.fifths + round(linear / DRIVE_UNIT)
        if w.fifths == 0 and fifths != 0:  # setting off from a location: a unit of battery
            w = replace(w, battery=max(w.battery - 1, 0))
        if abs(fifths) < FIFTHS:
            return replace(w, fifths=fifths, arc=0, bumper=False)
        heading = w.heading if fifths > 0 else (w.heading + 4) % 8
        target = neighbour(s, w.cell, heading)
        if not _passable(s, w, w.cell, target, heading):
            return _enter(s, w, None, heading, fifths=fifths - (1 if fifths > 0 else -1), arc=0)
        return _enter(s, w, target, heading, fifths=0, arc=0)
    # an arc pulse, turning towards the side of ``rotation``
    side = 1 if rotation > 0 else -1
    arc = w.arc + 1
    if arc == 1:  # setting off on the arc: a unit of battery
        w = replace(w, battery=max(w.battery - 1, 0))
    heading = (w.heading + side) % 8 if arc in ARC_TURNS else w.heading
    if arc < ARC_PULSES:
        return replace(w, heading=heading, arc=arc, fifths=0, bumper=False)
    # the half circle is done: the robot is in the cell beside where it began, facing back
    target = neighbour(s, w.cell, heading - 2 * side)
    if target is None:
        return replace(w, heading=heading, arc=0, fifths=0, bumper=True, bumps=w.bumps + 1)
    return replace(w, cell=target, heading=heading, arc=0, fifths=0, bumper=False)


def stop(s: Scenario, w: World) -> World:
    """``drive(stop)``: the robot stands still; the people there hand over or take mail."""
    w = replace(w, fifths=0, arc=0)
    if w.carrying >= 0 and s.missions[w.carrying][1] == w.cell:
        # one hand-over a stop: the next letter, even if it waits here, comes at the next stop
        return replace(w, carrying=-1, delivered=w.delivered + 1)
    if w.carrying < 0 and w.delivered < len(s.missions) and s.missions[w.delivered][0] == w.cell:
        w = replace(w, carrying=w.delivered)
    return w


def act(s: Scenario, w: World, action: Action) -> Effect:
    """The robot's action: the new world and whether it succeeded."""
    name, args = action.name, action.args
    if name == "station" and args in (("dock",), ("undock",)):
        if w.cell != s.station:
            return Effect(w, False, "station: not at the docking station")
        return Effect(replace(w, docked=args == ("dock",)), True)
    if name == "drive" and args == ("stop",):
        return Effect(stop(s, w), True)
    if name == "drivexy" and len(args) == 2 and all(isinstance(a, int | float) for a in args):
        if w.docked:
            return Effect(w, False, "drivexy while docked: refused")
        if w.battery <= 0:
            return Effect(w, False, "drivexy: the battery is empty")
        after = drivexy(s, w, float(args[0]), float(args[1]))
        return Effect(after, True, "bump" if after.bumps > w.bumps else "")
    return Effect(w, False, f"unknown action {action}")


def advance(s: Scenario, w: World) -> World:
    """A round passes: a docked battery charges; a scripted bumper press happens; the user
    interface sends the next mission once the previous letter is delivered (a message is in
    the world for one round: the round it is delivered in)."""
    if w.outbox is not None:
        w = replace(w, outbox=None)
    elif w.sent == w.delivered and w.sent < len(s.missions):
        w = replace(w, outbox=request(s, w), sent=w.sent + 1)
    if w.docked and w.battery < s.battery_units:
        w = replace(w, battery=w.battery + 1)
    if s.presses and w.round <= max(s.presses):
        w = replace(w, round=w.round + 1)
        if w.round in s.presses:
            w = replace(w, bumper=True)
    return w


def disturbances(s: Scenario, w: World) -> list[tuple[str, World]]:
    """What else may happen in a check: a chair appears in a corridor next to the robot, someone
    presses the bumper, the battery loses a unit while the robot is between two locations."""
    out = []
    if w.blockers_left:
        for h in (0, 2, 4, 6):
            other = neighbour(s, w.cell, h)
            if other is not None and _passable(s, w, w.cell, other, h):
                chairs = w.chairs | {_edge(w.cell, other)}
                out.append(
                    (
                        f"chair({w.cell},{other})",
                        replace(w, chairs=chairs, blockers_left=w.blockers_left - 1),
                    )
                )
    if w.presses_left and not w.bumper:
        out.append(("press", replace(w, bumper=True, presses_left=w.presses_left - 1)))
    if w.drains_left and w.battery > 0 and (w.fifths != 0 or w.arc != 0):
        # only while the motors run: the robot is between two locations (docs/mail.md)
        out.append(("drain", replace(w, battery=w.battery - 1, drains_left=w.drains_left - 1)))
    return out


def ratio(s: Scenario, w: World) -> float:
    return w.battery / s.battery_units


def request(s: Scenario, w: World) -> Struct:
    """The next mission the user interface sends (the next letter's)."""
    sender, receiver = s.missions[w.sent]
    if s.direct or s.authors:  # the authors' UI asks for it directly (their userInterface.py)
        return Struct("collectAndDeliverMail", (atom(sender), atom(receiver)))
    people = ListTerm((atom(sender), atom(receiver)))
    return Struct("mission", (atom("collectAndDeliverMail"), people))


_PERCEPTS: dict[tuple[object, ...], tuple[Struct, ...]] = {}


def sense(s: Scenario, w: World) -> tuple[Struct, ...]:
    """What the robot perceives."""
    key = (id(s), w.cell, w.bumper, w.battery, w.docked)
    got = _PERCEPTS.get(key)
    if got is not None:
        return got
    x, y = s.cells[w.cell]
    released = "unpressed" if s.authors else "released"
    out = [
        Struct("odometry", (Number(x), Number(y))),
        Struct("bumper", (atom("pressed" if w.bumper else released),)),
        Struct("battery" if s.authors else "resource", (Number(ratio(s, w)),)),
        Struct("docked", (atom("true" if w.docked else "false"),)),
    ]
    got = _PERCEPTS[key] = tuple(out)
    return got


def beliefs(s: Scenario) -> list[Struct]:
    """What the robot is told: the lab's map, where it starts, the station and battery bounds."""
    names = "enws"
    out: list[Struct] = []
    if s.authors:  # their map.asl has the lab, the start and the heading; their UI tells the dock
        return [Struct("chargerLocation", (atom(s.station),))]
    for name, (x, y) in sorted(s.cells.items()):
        out.append(Struct("locationName", (atom(name), ListTerm((Number(x), Number(y))))))
    for a, b in sorted(s.edges):
        out.append(Struct("possible", (atom(a), atom(b))))
        out.append(Struct("possible", (atom(b), atom(a))))
    x, y = s.cells[s.start]
    out.append(Struct("position", (Number(x), Number(y))))
    out.append(Struct("direction", (atom(names[s.heading // 2]),)))
    out.append(Struct("stationLocation", (atom(s.station),)))
    out.append(Struct("resourceMin", (Number(s.battery_min),)))
    out.append(Struct("resourceMax", (Number(s.battery_max),)))
    return out


def render(s: Scenario, w: World, beliefs: Sequence[Struct] | None = None) -> str:
    """The lab as text: the robot as an arrow for its heading (with * when it carries mail), D
    the docking station, ## walls and furniture, x a chair in the corridor between two places."""
    lines = []
    ox, oy = s.origin
    for y in range(oy + s.height - 1, oy - 1, -1):
        row, below = [], []
        for x in range(ox, ox + s.width):
            name = s.at(x, y)
            if name is None:
                row.append("###")
            else:
                mark = "D" if name == s.station else "."
                if name == w.cell:
                    mark = ARROWS[w.heading] + ("*" if w.carrying >= 0 else "")
                row.append(f"{mark:<2}{name}"[:3] if len(mark) == 1 else f"{mark}{name}"[:3])
            east = s.at(x + 1, y)
            if x + 1 < ox + s.width:
                blocked = name is not None and east is not None and _edge(name, east) in w.chairs
                row.append("x" if blocked else " ")
            south = s.at(x, y - 1)
            blocked = name is not None and south is not None and _edge(name, south) in w.chairs
            below.append(" x " if blocked else "   ")
            below.append(" ")
        lines.append("".join(row).rstrip())
        if y > oy:
            lines.append("".join(below).rstrip())
    mail = (
        f"carrying the letter {s.missions[w.carrying][0]}->{s.missions[w.carrying][1]}"
        if w.carrying >= 0
        else "no mail"
    )
    dock = ", docked" if w.docked else ""
    lines.append(
        f"battery {ratio(s, w):.2f}{dock}; {mail}; delivered {w.delivered}/{len(s.missions)}"
        + ("; bumper pressed" if w.bumper else "")
    )
    return "\n".join(lines)


# ---- the model ----------------------------------------------------------------------------------


def _at(s: Scenario, w: World, location: str) -> bool:
    return w.cell == location


PROPOSITIONS: dict[str, Proposition] = {
    "at": Proposition(
        _at, "the robot is at the location", ("Location",), lambda s, loc: loc in s.cells
    ),
    "carrying": Proposition(lambda s, w: w.carrying >= 0, "the robot carries a letter"),
    "all_delivered": Proposition(
        lambda s, w: w.delivered >= len(s.missions), "every mission's letter has been delivered"
    ),
    "delivered": Proposition(
        lambda s, w, n: w.delivered >= n,
        "at least N letters have been delivered",
        ("N",),
        lambda s, n: isinstance(n, int),
    ),
    "bumper": Proposition(lambda s, w: w.bumper, "the bumper is pressed"),
    "docked": Proposition(lambda s, w: w.docked, "the robot is docked"),
    "battery_empty": Proposition(lambda s, w: w.battery <= 0, "the battery is empty"),
    "moving": Proposition(
        lambda s, w: w.fifths != 0 or w.arc != 0, "the robot is between two locations"
    ),
}


class MailModel(WorldModel):
    """The mail delivery robot's lab (see the module's docstring)."""

    default_scenario = "paper"
    # what sense() gives: battery/1 instead of resource/1 for the authors' own agent
    percept_signatures = ("odometry/2", "bumper/1", "resource/1", "battery/1", "docked/1")

    def load_scenario(self, path: Path) -> Scenario:
        return load(path)

    def beliefs(self, scenario: Scenario) -> Sequence[Struct]:
        return beliefs(scenario)

    def initial(self, scenario: Scenario) -> World:
        return initial(scenario)

    def percepts(self, scenario: Scenario, world: World, agent: str) -> Sequence[Struct]:
        return sense(scenario, world)

    def messages(self, scenario: Scenario, world: World, agent: str) -> Sequence[Incoming]:
        return () if world.outbox is None else (Incoming("user", "achieve", world.outbox),)

    def execute(self, scenario: Scenario, world: World, agent: str, action: Action) -> Effect:
        return act(scenario, world, action)

    def advance(self, scenario: Scenario, world: World) -> World:
        return advance(scenario, world)

    def disturbances(self, scenario: Scenario, world: World) -> Sequence[tuple[str, World]]:
        return disturbances(scenario, world)

    def propositions(self) -> Mapping[str, Proposition]:
        return PROPOSITIONS

    def render(self, scenario: Scenario, world: World, beliefs: Sequence[Struct] | None) -> str:
        return render(scenario, world, beliefs)

    def describe(self, scenario: Scenario, world: World) -> str:
        mail = f", letter {world.carrying + 1}" if world.carrying >= 0 else ""
        return (
            f"robot at {world.cell} facing {['e', 'ne', 'n', 'nw', 'w', 'sw', 's', 'se'][world.heading]}"
            f"{mail}, delivered {world.delivered}, battery {ratio(scenario, world):.2f}"
        )

    def outcome(self, scenario: Scenario, world: World) -> Outcome:
        n = len(scenario.missions)
        if world.delivered >= n:
            return Outcome(True, f"mission complete: {n} letter(s) delivered")
        where = f"the robot stopped at {world.cell}"
        return Outcome(False, f"{where} with {world.delivered} of {n} letters delivered")
