"""The car's own internal actions: range and bearing between two points given by latitude and
longitude (the authors' ``navigation.range`` and ``navigation.bearing``, paper §4.4.2).

- ``navigation.range(Lat1, Lon1, Lat2, Lon2, Range)``: the great-circle distance in metres
  (haversine formula, on a sphere of radius 6,371 km);
- ``navigation.bearing(Lat1, Lon1, Lat2, Lon2, Bearing)``: the initial bearing from the first
  point to the second, in degrees clockwise from true north, in -180..180 (0 when the points are
  less than a metre apart, as the authors' action does).

Both are query actions, usable in rules and contexts; an argument that is not a number makes
the action fail (no answer). They are also registered under the names the authors' agent calls
them by (``savi_ros_java.savi_ros_bdi.navigation.range``…), so that their code runs unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

from agentbox import internal_action
from agentbox.lang.ast import Number, Term
from agentbox.semantics.terms import resolve, unify

EARTH_RADIUS = 6_371_000.0  # metres
AUTHORS = "savi_ros_java.savi_ros_bdi.navigation"  # the package of the authors' Java actions


def haversine(lat1: float, lon1: float, lat2: float, lon2: float) -> float:
    """The great-circle distance between two points, in metres."""
    p1, p2 = math.radians(lat1), math.radians(lat2)
    dp, dl = p2 - p1, math.radians(lon2 - lon1)
    a = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * EARTH_RADIUS * math.asin(min(1.0, math.sqrt(a)))


def initial_bearing(lat1: float, lon1: float, lat2: float, lon2: float) -> float:
    """The initial bearing from the first point to the second, degrees in (-180, 180]."""
    if haversine(lat1, lon1, lat2, lon2) < 1.0:
        return 0.0
    p1, p2 = math.radians(lat1), math.radians(lat2)
    dl = math.radians(lon2 - lon1)
    y = math.sin(dl) * math.cos(p2)
    x = math.cos(p1) * math.sin(p2) - math.sin(p1) * math.cos(p2) * math.cos(dl)
    return math.degrees(math.atan2(y, x))


def _answer(
    fn: Any, args: tuple[Term, ...], s: dict[str, Term], q: Any
) -> Iterator[dict[str, Term]]:
    values = [resolve(a, s, q) for a in args[:4]]
    if len(args) != 5 or any(type(v) is not Number for v in values):
        return iter(())
    lat1, lon1, lat2, lon2 = (float(v.value) for v in values)  # type: ignore[attr-defined]
    s1 = unify(args[4], Number(fn(lat1, lon1, lat2, lon2)), s, q)
    return iter(()) if s1 is None else iter((s1,))


@internal_action("navigation.range", f"{AUTHORS}.range")
def navigation_range(
    args: tuple[Term, ...], s: dict[str, Term], q: Any
) -> Iterator[dict[str, Term]]:
    """``navigation.range(+Lat1, +Lon1, +Lat2, +Lon2, -Range)``: metres between the points."""
    return _answer(haversine, args, s, q)


@internal_action("navigation.bearing", f"{AUTHORS}.bearing")
def navigation_bearing(
    args: tuple[Term, ...], s: dict[str, Term], q: Any
) -> Iterator[dict[str, Term]]:
    """``navigation.bearing(+Lat1, +Lon1, +Lat2, +Lon2, -Bearing)``: degrees from true north."""
    return _answer(initial_bearing, args, s, q)
