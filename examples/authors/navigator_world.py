"""The authors' grid world, ported: ``NavigatorGridWorld`` and its model ``NavMap``.

A port (written from reading the Java, not translated line by line) of the environment of the
paper authors' grid agent, github.com/NMAI-lab/jasonMobileAgent: ``NavigatorGridWorld.java``
(a ``jason.environment.Environment``) and ``NavMap.java`` (a ``GridWorldModel``), so that
their ``navigator.asl`` runs unmodified on agentbox::

    agentbox run navigator.asl --selection authors \\
        --env examples/authors/navigator_world.py:NavigatorGridWorld --log-actions

What it reproduces:

- the 4x4 grid (x to the right, y downwards; cells a..p as in their ``map.asl``), obstacles at
  (2,3), (1,2), (1,1), (3,0), pedestrians at (0,0) and (3,2), the charger at (0,3) and the
  robot starting there;
- the percepts, in the Java's order: ``position(X,Y)``; ``obstacle(D)`` for each direction
  (up, down, left, right) whose cell is an obstacle or off the grid; ``map(D)`` for each one on
  the grid; ``battery(N)``, ``charging(true|false)``; ``pedestrian(D)[priority(1)]`` for each
  adjacent pedestrian;
- the battery: it starts at 10 and every perception (once when the world starts, once after
  each action) takes one unit, or sets it to 20 while charging — so it counts actions, not
  time, and may go below zero (nothing in the world stops at an empty battery);
- the actions, matched exactly: ``move(up|down|left|right)`` moves the robot when the target
  cell is on the grid and free of obstacles and the robot is not charging, and otherwise
  leaves it where it is — succeeding either way, as the Java returns true for any move;
  ``station(dock)`` starts charging at the charger (anywhere else it stops charging);
  ``station(undock)`` stops charging; ``honk(horn)`` removes the adjacent pedestrians. Any
  other action fails.

Deliberate simplifications: no Swing view (``NavMapView``); the ``getPath(...)`` and
``setObstacle(...)`` actions of the environment-assisted variant (``MapSearchFunctions``, an
A* over AIMA's search library) are not ported, so they fail here — ``navigator.asl`` plans
its routes itself, in AgentSpeak, and needs neither; the 200 ms the Java sleeps after each
action is not slept (agentbox's logical clock makes it irrelevant to what the agent does);
the Java's console output (each perception, ``HORN!!!``) is not printed, but every executed
action is recorded in ``actions`` (as the Java logs ``navigator doing: move(up)``).
"""

from __future__ import annotations

from collections.abc import Sequence

from agentbox.lang.ast import Struct
from agentbox.lang.printer import format_term
from agentbox.runtime.environment import Environment, percept

__all__ = ["NavMap", "NavigatorGridWorld"]

#: the directions, in the order the Java perceives them, and their offsets
DIRECTIONS: tuple[tuple[str, int, int], ...] = (
    ("up", 0, -1),
    ("down", 0, 1),
    ("left", -1, 0),
    ("right", 1, 0),
)


class NavMap:
    """The world's state and rules, as ``NavMap.java`` keeps them."""

    WIDTH = 4
    HEIGHT = 4
    BATTERY_START = 10
    BATTERY_MAX = 20

    def __init__(self) -> None:
        self.obstacles: set[tuple[int, int]] = {(2, 3), (1, 2), (1, 1), (3, 0)}
        self.pedestrians: set[tuple[int, int]] = {(0, 0), (3, 2)}
        self.charger = (0, 3)
        self.robot = (0, 3)
        self.battery = self.BATTERY_START
        self.charging = False

    def in_grid(self, x: int, y: int) -> bool:
        return 0 <= x < self.WIDTH and 0 <= y < self.HEIGHT

    def free_of_obstacle(self, x: int, y: int) -> bool:
        """On the grid and not an obstacle (``GridWorldModel.isFreeOfObstacle``)."""
        return self.in_grid(x, y) and (x, y) not in self.obstacles

    def perceive(self) -> list[str]:
        """The percepts as text, in the Java's order; updates the battery first, as the Java
        does on every perception."""
        self.battery = self.BATTERY_MAX if self.charging else self.battery - 1
        x, y = self.robot
        out = [f"position({x},{y})"]
        out += [
            f"obstacle({d})"
            for d, dx, dy in DIRECTIONS
            if not self.free_of_obstacle(x + dx, y + dy)
        ]
        out += [f"map({d})" for d, dx, dy in DIRECTIONS if self.in_grid(x + dx, y + dy)]
        out.append(f"battery({self.battery})")
        out.append(f"charging({'true' if self.charging else 'false'})")
        out += [
            f"pedestrian({d})[priority(1)]"
            for d, dx, dy in DIRECTIONS
            if (x + dx, y + dy) in self.pedestrians
        ]
        return out

    def move(self, direction: str) -> bool:
        """Move one cell when not charging and the cell is on the grid without an obstacle
        (pedestrians do not block, as in the Java, whose ``isFree`` ignores them)."""
        if self.charging:
            return False
        for d, dx, dy in DIRECTIONS:
            if d == direction:
                x, y = self.robot[0] + dx, self.robot[1] + dy
                if self.free_of_obstacle(x, y):
                    self.robot = (x, y)
                    return True
        return False

    def connect_charger(self) -> None:
        self.charging = self.robot == self.charger

    def disconnect_charger(self) -> None:
        self.charging = False

    def honk(self) -> None:
        """Adjacent pedestrians go away for good."""
        x, y = self.robot
        for _d, dx, dy in DIRECTIONS:
            self.pedestrians.discard((x + dx, y + dy))


class NavigatorGridWorld(Environment):
    """The environment of ``jasonMobileAgent.mas2j`` (``NavigatorGridWorld.java``): percepts
    are computed when the world starts and after each action, and every agent sees them."""

    def __init__(self) -> None:
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.model = NavMap()
        self.actions: list[str] = []
        self._percepts: list[Struct] = self._perceive()

    def _perceive(self) -> list[Struct]:
        return [percept(text) for text in self.model.perceive()]

    def percepts(self, agent: str) -> Sequence[Struct]:
        return self._percepts

    def execute(self, agent: str, action: Struct) -> bool:
        text = format_term(action)
        self.actions.append(text)
        model = self.model
        acted = True
        if action.functor == "move" and text in {f"move({d})" for d, _, _ in DIRECTIONS}:
            model.move(text[5:-1])  # its result is ignored, as in the Java
        elif text == "station(dock)":
            model.connect_charger()
        elif text == "station(undock)":
            model.disconnect_charger()
        elif text == "honk(horn)":
            model.honk()
        else:
            acted = False
        self._percepts = self._perceive()
        return acted

    def finished(self) -> bool:
        """Nothing in this world moves on its own: a run may end when the agents are idle."""
        return True
