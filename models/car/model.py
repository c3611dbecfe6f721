"""The car of the paper's second case study (§4.4.2, §5.1.2, §5.2.2): a car in a neighbourhood.

The neighbourhood is a road map of posts given by latitude and longitude (``map.toml``: the
authors' T of five posts, extended by two), roads of a given width between posts, and parked
cars at the side of the roads. The car is kinematic: its speed follows the speed set with
``setSpeed(S)`` within bounded acceleration and braking; its heading turns with ``steering(S)``
(-1 full left … 1 full right) and its speed (a bicycle model); its position is integrated once a
round. It perceives ``gps(Lat, Lon)``, ``compass(Bearing)`` (magnetic: the true heading less the
declination, in -180..180), ``speed(S)``, ``obstacle(Distance)`` (a forward distance sensor: the
gap to the nearest parked car in its path, within range) and, when the lane-keep assist sees the
lane, ``lane(Steering, A, B, C, D)`` (its recommended steering; the slope and distance of the
left curb, A and B, and of the right curb, C and D). A car that comes too close to a parked car
has collided; one that leaves the road is off the road; either way it stops for good.

Every quantity is kept at a fixed resolution (the scenario's ``[resolution]``), so that a world
is a finite, hashable value and the same functions give the checking abstraction (docs/car.md).
In a check, parked cars may also appear at the scenario's candidate spots (``[check]``): each
spot is decided once, on the round it first comes within the sensor's range, within a budget.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import cached_property, lru_cache
from itertools import pairwise
from pathlib import Path
from typing import Any

from agentbox.lang.ast import ListTerm, Number, Struct, atom
from agentbox.models import (
    Action,
    Effect,
    History,
    Outcome,
    Proposition,
    ScenarioError,
    WorldModel,
)

HERE = Path(__file__).resolve().parent
EARTH_RADIUS = 6_371_000.0  # metres, as navigation.range (actions.py)

# [physics] settings and their defaults
PHYSICS: dict[str, float] = {
    "dt": 0.1,  # seconds a round lasts
    "accel": 1.5,  # m/s² the speed rises by at most
    "brake": 6.0,  # m/s² it falls by at most
    "max_speed": 15.0,  # m/s
    "wheelbase": 2.7,  # m
    "max_wheel": 35.0,  # degrees the front wheels turn at steering 1
    "max_lateral": 4.0,  # m/s² of sideways acceleration the tyres hold: it bounds the turn
    "length": 4.4,  # m, of every car
    "car_width": 1.8,  # m
    "sensor_range": 30.0,  # m, of the forward distance sensor
    "sensor_margin": 0.3,  # m beyond the car's sides that the sensor's band covers
    "declination": 7.5,  # degrees: the compass reads the true heading less this
    "lane_margin": 8.0,  # m from a post within which the lane-keep assist sees no lane
    "lane_angle": 10.0,  # degrees off the road beyond which it sees no lane
    "lane_gain": 0.15,  # its steering per metre off the lane's centre
    "heading_gain": 0.8,  # its steering per radian off the road's direction
}
# [resolution] settings and their defaults: each quantity is rounded to a multiple of these
RESOLUTION: dict[str, float] = {
    "position": 0.01,  # m
    "heading": 0.01,  # degrees
    "speed": 0.01,  # m/s
    "steering": 0.001,
    "gps": 1e-7,  # degrees of latitude and longitude in gps/2
    "compass": 0.1,  # degrees in compass/1
    "sensor": 0.1,  # m in obstacle/1, speed/1 and lane/5
}


def _q(value: float, step: float) -> float:
    """``value`` rounded to a multiple of ``step`` (a float with no noise digits)."""
    digits = max(0, -math.floor(math.log10(step)) + 1)
    return round(round(value / step) * step, digits)


def wrap(angle: float) -> float:
    """An angle in degrees, in (-180, 180]."""
    a = math.fmod(angle, 360.0)
    if a > 180.0:
        a -= 360.0
    elif a <= -180.0:
        a += 360.0
    return a


# ---- the scenario ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Parked:
    """A parked car: its centre (metres east and north of the map's origin) and the bearing of
    the road it is parked along."""

    name: str
    x: float
    y: float
    bearing: float


@dataclass(frozen=True)
class Scenario:
    """Everything a scenario file (and the map it uses) says."""

    name: str
    description: str
    posts: tuple[tuple[str, float, float], ...]  # name, latitude, longitude
    local: tuple[tuple[str, float, float], ...]  # name, metres east, metres north of the origin
    roads: tuple[tuple[str, str], ...]
    width: float
    origin: tuple[float, float]  # latitude, longitude of (0, 0)
    start: str
    start_pose: tuple[float, float, float]  # x, y, true heading
    destination: str
    arrive: float  # metres from the destination that count as arrived
    parked: tuple[Parked, ...]
    spots: tuple[Parked, ...]  # where a check may park a car
    budget: int  # how many of the spots a check may fill
    tell_map: bool  # whether the agent is told the map (an agent with its own map is not)
    physics: tuple[tuple[str, float], ...]
    resolution: tuple[tuple[str, float], ...]

    @cached_property
    def settings(self) -> dict[str, float]:
        """The physics settings and the resolutions, by name (resolutions as ``res.NAME``)."""
        return {**dict(self.physics), **{f"res.{k}": v for k, v in self.resolution}}

    def p(self, key: str) -> float:
        """A physics setting."""
        return self.settings[key]

    def r(self, key: str) -> float:
        """A resolution."""
        return self.settings[f"res.{key}"]

    def where(self, post: str) -> tuple[float, float]:
        """A post's place in metres."""
        for name, x, y in self.local:
            if name == post:
                return x, y
        raise KeyError(post)

    def segments(self) -> tuple[tuple[float, float, float, float], ...]:
        """The roads as segments (x1, y1, x2, y2)."""
        return tuple((*self.where(a), *self.where(b)) for a, b in self.roads)


def _local(origin: tuple[float, float], lat: float, lon: float) -> tuple[float, float]:
    """Metres east and north of ``origin`` (an equirectangular projection: exact to well under
    a millimetre over a neighbourhood)."""
    lat0, lon0 = origin
    x = math.radians(lon - lon0) * math.cos(math.radians(lat0)) * EARTH_RADIUS
    y = math.radians(lat - lat0) * EARTH_RADIUS
    return x, y


def _gps(origin: tuple[float, float], x: float, y: float) -> tuple[float, float]:
    """The latitude and longitude of the point ``x`` m east, ``y`` m north of ``origin``."""
    lat0, lon0 = origin
    lat = lat0 + math.degrees(y / EARTH_RADIUS)
    lon = lon0 + math.degrees(x / (EARTH_RADIUS * math.cos(math.radians(lat0))))
    return lat, lon


def load_scenario(path: Path) -> Scenario:
    """Read a scenario file; its map is its own ``[map]`` table or the model's ``map.toml``."""
    data = _read(path)
    try:
        return _scenario(path, data)
    except (TypeError, ValueError, AttributeError, KeyError, IndexError) as e:
        raise ScenarioError(f"{path}: a setting has the wrong type or shape ({e})") from None


def _read(path: Path) -> dict[str, Any]:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise ScenarioError(f"{path}: {e}") from None


def _scenario(path: Path, data: dict[str, Any]) -> Scenario:
    given = data.get("map")
    map_path = path
    if given is None:
        map_path = HERE / "map.toml"
        given = _read(map_path)
    posts_table = given.get("posts")
    if not isinstance(posts_table, dict) or not posts_table:
        raise ScenarioError(f"{map_path}: the map needs a [posts] table (name = [lat, lon])")
    posts = tuple((str(n), float(v[0]), float(v[1])) for n, v in posts_table.items())
    names = {n for n, _, _ in posts}
    origin = (posts[0][1], posts[0][2])
    local = tuple((n, *_local(origin, lat, lon)) for n, lat, lon in posts)
    roads_table = given.get("roads", {})
    roads = tuple((str(a), str(b)) for a, b in roads_table.get("between", []))
    for a, b in roads:
        if a not in names or b not in names:
            raise ScenarioError(f"{map_path}: the road {a}-{b} names an unknown post")
    width = float(given.get("width", 8.0))
    physics = dict(PHYSICS)
    for k, v in data.get("physics", {}).items():
        if k not in PHYSICS:
            raise ScenarioError(f"{path}: [physics] has no setting {k} ({', '.join(PHYSICS)})")
        physics[k] = float(v)
    resolution = dict(RESOLUTION)
    for k, v in data.get("resolution", {}).items():
        if k not in RESOLUTION:
            raise ScenarioError(
                f"{path}: [resolution] has no setting {k} ({', '.join(RESOLUTION)})"
            )
        if float(v) <= 0:
            raise ScenarioError(f"{path}: [resolution] {k} must be more than 0")
        resolution[k] = float(v)
    mission = data.get("mission", {})
    start, destination = mission.get("start"), mission.get("destination")
    for what, post in (("start", start), ("destination", destination)):
        if post not in names:
            raise ScenarioError(f"{path}: the mission {what} {post!r} is not a post of the map")
    where = {n: (x, y) for n, x, y in local}
    heading = float(mission.get("heading", 0.0))
    right = float(mission.get("right", width / 4))  # of the post, across the heading
    ahead = float(mission.get("ahead", 0.0))
    h = math.radians(heading)
    sx = where[start][0] + ahead * math.sin(h) + right * math.cos(h)
    sy = where[start][1] + ahead * math.cos(h) - right * math.sin(h)

    def placed(items: Any, what: str) -> tuple[Parked, ...]:
        out = []
        for i, item in enumerate(items):
            a, b = item["road"]
            if (a, b) not in roads and (b, a) not in roads:
                raise ScenarioError(f"{path}: {what} {i + 1} is on no road ({a}-{b})")
            (x1, y1), (x2, y2) = where[a], where[b]
            length = math.hypot(x2 - x1, y2 - y1)
            ux, uy = (x2 - x1) / length, (y2 - y1) / length
            at, side = float(item["at"]), float(item.get("side", width / 2 - 0.8))
            x = x1 + ux * at + uy * side
            y = y1 + uy * at - ux * side
            bearing = math.degrees(math.atan2(ux, uy))
            out.append(Parked(str(item.get("name", f"{what}{i + 1}")), x, y, bearing))
        return tuple(out)

    parked = placed(data.get("world", {}).get("parked", []), "parked car")
    check = data.get("check", {})
    unknown = set(check) - {"parked", "spots"}
    if unknown:
        raise ScenarioError(
            f"{path}: [check] has no setting {sorted(unknown)[0]} (the settings: parked, spots)"
        )
    budget = check.get("parked", 0)
    if not isinstance(budget, int) or budget < 0:
        raise ScenarioError(f"{path}: [check] parked must be a whole number, 0 or more")
    agent = data.get("agent", {})
    unknown = set(agent) - {"map"}
    if unknown:
        raise ScenarioError(
            f"{path}: [agent] has no setting {sorted(unknown)[0]} (the settings: map)"
        )
    tell_map = agent.get("map", True)
    if not isinstance(tell_map, bool):
        raise ScenarioError(f"{path}: [agent] map must be true or false")
    return Scenario(
        name=str(data.get("name", path.stem)),
        description=str(data.get("description", "")),
        posts=posts,
        local=local,
        roads=roads,
        width=width,
        origin=origin,
        start=start,
        start_pose=(sx, sy, wrap(heading)),
        destination=destination,
        arrive=float(mission.get("arrive", 7.0)),
        parked=parked,
        spots=placed(check.get("spots", []), "spot"),
        budget=budget,
        tell_map=tell_map,
        physics=tuple(physics.items()),
        resolution=tuple(resolution.items()),
    )


# ---- the world, as pure functions ------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class World:
    """The world between two rounds: the car's pose and controls, whether it crashed, and the
    check's parked cars (the spots filled, the spots decided, the budget left)."""

    x: float
    y: float
    heading: float  # true, degrees clockwise from north, in (-180, 180]
    speed: float
    target: float  # the speed set with setSpeed
    steering: float
    collided: bool = False
    off_road: bool = False
    filled: frozenset[int] = frozenset()
    decided: frozenset[int] = frozenset()
    fresh: frozenset[int] = frozenset()  # the spots decided this round
    budget: int = 0


def start(s: Scenario) -> World:
    x, y, h = s.start_pose
    pos, hr = s.r("position"), s.r("heading")
    return World(_q(x, pos), _q(y, pos), _q(h, hr), 0.0, 0.0, 0.0, budget=s.budget)


def obstacles(s: Scenario, w: World) -> tuple[Parked, ...]:
    """The parked cars there are."""
    if not w.filled:
        return s.parked
    return s.parked + tuple(s.spots[i] for i in sorted(w.filled))


def _in_frame(px: float, py: float, bearing: float, x: float, y: float) -> tuple[float, float]:
    """The point (x, y) seen from (px, py) facing ``bearing``: metres ahead, metres right."""
    dx, dy = x - px, y - py
    b = math.radians(bearing)
    return dx * math.sin(b) + dy * math.cos(b), dx * math.cos(b) - dy * math.sin(b)


def gap(s: Scenario, w: World, o: Parked) -> float:
    """The clearance between the car and a parked car (negative: they overlap), in the parked
    car's frame, both cars taken as rectangles along it."""
    ahead, right = _in_frame(o.x, o.y, o.bearing, w.x, w.y)
    return max(abs(ahead) - s.p("length"), abs(right) - s.p("car_width"))


def clearance(s: Scenario, w: World) -> float | None:
    """The least gap to any parked car (None: there is none)."""
    gaps = [gap(s, w, o) for o in obstacles(s, w)]
    return min(gaps) if gaps else None


def outline(s: Scenario, o: Parked) -> tuple[tuple[float, float], ...]:
    """Points on a parked car's outline: its corners and the middles of its sides."""
    half_l, half_w = s.p("length") / 2, s.p("car_width") / 2
    b = math.radians(o.bearing)
    fx, fy, rx, ry = math.sin(b), math.cos(b), math.cos(b), -math.sin(b)
    return tuple(
        (o.x + a * half_l * fx + c * half_w * rx, o.y + a * half_l * fy + c * half_w * ry)
        for a in (-1, 0, 1)
        for c in (-1, 0, 1)
        if a or c
    )


def sensed(s: Scenario, w: World) -> float | None:
    """What the forward distance sensor reads: the gap from the car's front to the nearest
    point of a parked car in the band it sweeps (its width and a margin), within range."""
    best: float | None = None
    band = s.p("car_width") / 2 + s.p("sensor_margin")
    half_l = s.p("length") / 2
    for o in obstacles(s, w):
        for px, py in outline(s, o):
            ahead, right = _in_frame(w.x, w.y, w.heading, px, py)
            if ahead <= 0 or abs(right) >= band:
                continue
            d = max(ahead - half_l, 0.0)
            if d <= s.p("sensor_range") and (best is None or d < best):
                best = d
    return best


def _to_segment(x: float, y: float, seg: tuple[float, float, float, float]) -> tuple[float, float]:
    """Where (x, y) projects on a road: metres along it from its first post (clamped to the
    road), and the distance to that point."""
    x1, y1, x2, y2 = seg
    length = math.hypot(x2 - x1, y2 - y1)
    ux, uy = (x2 - x1) / length, (y2 - y1) / length
    t = max(0.0, min(length, (x - x1) * ux + (y - y1) * uy))
    return t, math.hypot(x - (x1 + ux * t), y - (y1 + uy * t))


def on_road(s: Scenario, x: float, y: float) -> bool:
    """Whether the point is on a road (within half the width of one; posts join roads)."""
    half = s.width / 2
    return any(_to_segment(x, y, seg)[1] <= half for seg in s.segments())


def lane(s: Scenario, w: World) -> tuple[float, float, float, float, float] | None:
    """What the lane-keep assist sees: (steering, left slope, left distance, right slope, right
    distance), or None when it sees no lane — near a post, off a road, or heading across it.
    It steers towards the centre of the right-hand lane, along the road."""
    best: tuple[float, float, float, float, float] | None = None
    best_off = math.inf
    half, margin = s.width / 2, s.p("lane_margin")
    for x1, y1, x2, y2 in s.segments():
        length = math.hypot(x2 - x1, y2 - y1)
        for ax, ay, bx, by in ((x1, y1, x2, y2), (x2, y2, x1, y1)):
            bearing = math.degrees(math.atan2(bx - ax, by - ay))
            off = wrap(w.heading - bearing)
            if abs(off) > s.p("lane_angle"):
                continue
            along, right = _in_frame(ax, ay, bearing, w.x, w.y)
            if not margin <= along <= length - margin or abs(right) > half:
                continue
            error = right - half / 2  # metres right of the lane's centre
            steer = -(s.p("lane_gain") * error + s.p("heading_gain") * math.radians(off))
            steer = max(-1.0, min(1.0, steer))
            slope = math.tan(math.radians(off))
            found = (steer, slope, half + right, slope, half - right)
            if abs(error) < best_off:
                best, best_off = found, abs(error)
    return best


def step(s: Scenario, w: World) -> World:
    """One round of driving: the speed moves towards the set speed, the heading turns with the
    steering, the car moves; then a car that touches a parked one has collided, one off the
    road is off the road, and either stops for good."""
    if w.collided or w.off_road:
        return w if w.speed == 0.0 else replace(w, speed=0.0)
    dt = s.p("dt")
    change = max(-s.p("brake") * dt, min(s.p("accel") * dt, w.target - w.speed))
    speed = max(0.0, w.speed + change)
    mean = (w.speed + speed) / 2
    if mean == 0.0:
        return w if speed == w.speed else replace(w, speed=_q(speed, s.r("speed")))
    turn = mean / s.p("wheelbase") * math.tan(math.radians(w.steering * s.p("max_wheel")))
    grip = s.p("max_lateral") / mean
    turn = max(-grip, min(grip, turn))
    heading = w.heading + math.degrees(turn * dt)
    middle = math.radians((w.heading + heading) / 2)
    pos = s.r("position")
    x = _q(w.x + mean * dt * math.sin(middle), pos)
    y = _q(w.y + mean * dt * math.cos(middle), pos)
    moved = replace(
        w, x=x, y=y, heading=_q(wrap(heading), s.r("heading")), speed=_q(speed, s.r("speed"))
    )
    if any(gap(s, moved, o) < 0 for o in obstacles(s, moved)):
        return replace(moved, speed=0.0, collided=True)
    if not on_road(s, x, y):
        return replace(moved, speed=0.0, off_road=True)
    return moved


def in_view(s: Scenario, w: World, spot: Parked) -> bool:
    """Whether a spot is within the sensor's range of the car."""
    return math.hypot(spot.x - w.x, spot.y - w.y) <= s.p("sensor_range")


def next_round(s: Scenario, w: World) -> World:
    """A round passes: the car drives; the spots that come into view are decided (a check may
    fill them this round, and only this round)."""
    w = step(s, w)
    if w.budget and s.spots:
        seen = frozenset(i for i, spot in enumerate(s.spots) if in_view(s, w, spot))
        fresh = seen - w.decided
        if fresh != w.fresh:
            w = replace(w, decided=w.decided | fresh, fresh=fresh)
    return w


@lru_cache(maxsize=1 << 16)
def sense(s: Scenario, w: World) -> tuple[Struct, ...]:
    """What the car perceives."""
    lat, lon = _gps(s.origin, w.x, w.y)
    g, c, d = s.r("gps"), s.r("compass"), s.r("sensor")
    out = [
        Struct("gps", (Number(_q(lat, g)), Number(_q(lon, g)))),
        Struct("compass", (Number(_q(wrap(w.heading - s.p("declination")), c)),)),
        Struct("speed", (Number(_q(w.speed, d)),)),
    ]
    seen = sensed(s, w)
    if seen is not None:
        out.append(Struct("obstacle", (Number(_q(seen, d)),)))
    found = lane(s, w)
    if found is not None:
        steer, a, b, cc, dd = found
        out.append(
            Struct(
                "lane",
                (
                    Number(_q(steer, 0.01)),
                    Number(_q(a, 0.01)),
                    Number(_q(b, d)),
                    Number(_q(cc, 0.01)),
                    Number(_q(dd, d)),
                ),
            )
        )
    return tuple(out)


def act(s: Scenario, w: World, action: Action) -> Effect:
    """The car's actions: ``setSpeed(S)`` (metres a second, 0 up to the top speed) and
    ``steering(S)`` (-1 … 1)."""
    if len(action.args) == 1 and isinstance(action.args[0], (int, float)):
        value = float(action.args[0])
        if action.name == "setSpeed":
            target = _q(max(0.0, min(s.p("max_speed"), value)), s.r("speed"))
            return Effect(w if target == w.target else replace(w, target=target))
        if action.name == "steering":
            steering = _q(max(-1.0, min(1.0, value)), s.r("steering"))
            return Effect(w if steering == w.steering else replace(w, steering=steering))
    return Effect(w, False, f"unknown action {action}")


def distance_to(s: Scenario, w: World, post: str) -> float:
    x, y = s.where(post)
    return math.hypot(x - w.x, y - w.y)


def arrived(s: Scenario, w: World) -> bool:
    """The car is stopped within the arrival distance of its destination, unharmed."""
    return (
        w.speed == 0.0
        and not (w.collided or w.off_road)
        and distance_to(s, w, s.destination) < s.arrive
    )


# ---- drawing -------------------------------------------------------------------------------

CELL_X, CELL_Y = 8.0, 16.0  # metres a character covers across and a line down


def render(s: Scenario, w: World) -> str:
    """The map as text, north up: ``#`` road, a digit a post (post1 is 1…), ``P`` a parked car,
    ``?`` a spot a check may still fill, the car an arrow of its heading (``^ > v <``), ``X``
    a crashed car; then a line of figures."""
    xs = [x for _, x, _ in s.local]
    ys = [y for _, _, y in s.local]
    x0, x1 = min(xs) - CELL_X, max(xs) + CELL_X
    y0, y1 = min(ys) - CELL_Y, max(ys) + CELL_Y
    cols = int((x1 - x0) / CELL_X) + 1
    rows = int((y1 - y0) / CELL_Y) + 1

    def cell(x: float, y: float) -> tuple[int, int]:
        return round((y1 - y) / CELL_Y), round((x - x0) / CELL_X)

    grid = [[" "] * cols for _ in range(rows)]
    for ax, ay, bx, by in s.segments():
        n = int(math.hypot(bx - ax, by - ay)) + 1
        for k in range(n + 1):
            r, c = cell(ax + (bx - ax) * k / n, ay + (by - ay) * k / n)
            grid[r][c] = "#"
    for name, x, y in s.local:
        r, c = cell(x, y)
        grid[r][c] = name[-1] if name[-1].isdigit() else "o"
    for i, spot in enumerate(s.spots):
        if i not in w.decided and w.budget:
            r, c = cell(spot.x, spot.y)
            grid[r][c] = "?"
    for o in obstacles(s, w):
        r, c = cell(o.x, o.y)
        grid[r][c] = "P"
    r, c = cell(w.x, w.y)
    if 0 <= r < rows and 0 <= c < cols:
        arrow = "^>v<"[int(((w.heading + 45) % 360) // 90)]
        grid[r][c] = "X" if w.collided or w.off_road else arrow
    lines = ["".join(row).rstrip() for row in grid]
    return "\n".join(line for line in lines) + "\n" + describe(s, w)


def describe(s: Scenario, w: World) -> str:
    seen = sensed(s, w)
    parts = [
        f"car {w.x:.1f} m E {w.y:.1f} m N",
        f"heading {w.heading:.1f}",
        f"speed {w.speed:.2f} (set {w.target:g})",
        f"steering {w.steering:g}",
        f"{distance_to(s, w, s.destination):.1f} m from {s.destination}",
    ]
    if seen is not None:
        parts.append(f"obstacle {seen:.1f} m ahead")
    if w.filled:
        parts.append("parked at " + ",".join(s.spots[i].name for i in sorted(w.filled)))
    if w.collided:
        parts.append("COLLIDED")
    if w.off_road:
        parts.append("OFF THE ROAD")
    return ", ".join(parts)


# ---- the model -------------------------------------------------------------------------------


class CarModel(WorldModel):
    """The car for ``agentbox run`` and ``agentbox check``. In a check, a parked car may appear
    at each of the scenario's candidate spots when it first comes into view (``parked(Spot)``),
    as many as the [check] budget allows."""

    percept_signatures = ("gps/2", "compass/1", "speed/1", "obstacle/1", "lane/5")

    default_scenario = "paper"

    def load_scenario(self, path: Path) -> Scenario:
        return load_scenario(path)

    def beliefs(self, scenario: Scenario) -> list[Struct]:
        """The map: ``locationName(Post, [Lat, Lon])`` and ``possible(A, B)`` both ways; nothing
        when the scenario says ``[agent] map = false`` (an agent that brings its own map, as the
        authors' does: told ours too, it would hold two places for a post)."""
        if not scenario.tell_map:
            return []
        out: list[Struct] = [
            Struct("locationName", (atom(n), ListTerm((Number(lat), Number(lon)))))
            for n, lat, lon in scenario.posts
        ]
        for a, b in scenario.roads:
            out.append(Struct("possible", (atom(a), atom(b))))
            out.append(Struct("possible", (atom(b), atom(a))))
        return out

    def goals(self, scenario: Scenario) -> list[Struct]:
        return [Struct("mission", (atom("navigate"), ListTerm((atom(scenario.destination),))))]

    def initial(self, scenario: Scenario) -> World:
        return start(scenario)

    def percepts(self, scenario: Scenario, world: World, agent: str) -> tuple[Struct, ...]:
        return sense(scenario, world)

    def execute(self, scenario: Scenario, world: World, agent: str, action: Action) -> Effect:
        return act(scenario, world, action)

    def advance(self, scenario: Scenario, world: World) -> World:
        return next_round(scenario, world)

    def disturbances(self, scenario: Scenario, world: World) -> list[tuple[str, World]]:
        """A car parks at a spot that has just come into view (each spot once, within budget)."""
        s, w = scenario, world
        if not w.budget:
            return []
        out = []
        for i in sorted(w.fresh):
            spot = s.spots[i]
            filled = replace(w, filled=w.filled | {i}, budget=w.budget - 1)
            if gap(s, filled, spot) >= 0:
                out.append((f"parked({spot.name})", filled))
        return out

    def propositions(self) -> Mapping[str, Proposition]:
        return PROPOSITIONS

    def render(self, scenario: Scenario, world: World, beliefs: Sequence[Struct] | None) -> str:
        return render(scenario, world)

    def describe(self, scenario: Scenario, world: World) -> str:
        return describe(scenario, world)

    def outcome(self, scenario: Scenario, world: World) -> Outcome:
        s, w = scenario, world
        where = f"{distance_to(s, w, s.destination):.1f} m from {s.destination}"
        if w.collided:
            return Outcome(False, f"mission failed: the car hit a parked car, {where}")
        if w.off_road:
            return Outcome(False, f"mission failed: the car left the road, {where}")
        if distance_to(s, w, s.destination) < s.arrive:
            moving = "" if w.speed == 0 else f", still rolling at {w.speed:.1f} m/s"
            return Outcome(True, f"mission complete: the car arrived at {s.destination}{moving}")
        return Outcome(False, f"mission failed: the car stopped {where}")

    def statistics(self, scenario: Scenario, history: History) -> dict[str, object]:
        """Whether the car arrived, the time driven, the least clearance to a parked car, the
        collisions (and whether it left the road)."""
        s = scenario
        worlds: list[World] = history.worlds()  # type: ignore[assignment]
        rounds = sum(1 for m in history.moments if m.action is None)
        gaps = [g for g in (clearance(s, w) for w in worlds) if g is not None]
        last = worlds[-1]
        out: dict[str, object] = {
            "arrived": "yes" if distance_to(s, last, s.destination) < s.arrive else "no",
            "time": f"{rounds * s.p('dt'):.1f} s",
            "closest obstacle": f"{min(gaps):.2f} m" if gaps else "none",
            "collisions": sum(1 for a, b in pairwise(worlds) if b.collided and not a.collided),
        }
        if last.off_road:
            out["off the road"] = "yes"
        return out


PROPOSITIONS: dict[str, Proposition] = {
    "collision": Proposition(lambda s, w: w.collided, "the car has hit a parked car"),
    "off_road": Proposition(lambda s, w: w.off_road, "the car has left the road"),
    "stopped": Proposition(lambda s, w: w.speed == 0.0, "the car is not moving"),
    "at_destination": Proposition(
        lambda s, w: distance_to(s, w, s.destination) < s.arrive,
        "the car is within the arrival distance of its destination",
    ),
    "arrived": Proposition(
        arrived, "the car is stopped, unharmed, within the arrival distance of its destination"
    ),
    "at": Proposition(
        lambda s, w, post: distance_to(s, w, post) < s.arrive,
        "the car is within the arrival distance of the post",
        ("Post",),
        accepts=lambda s, post: any(n == post for n, _, _ in s.local),
    ),
    "obstacle_ahead": Proposition(
        lambda s, w: sensed(s, w) is not None, "the distance sensor sees a parked car"
    ),
}
