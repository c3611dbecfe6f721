"""The paper's grid-agent plans (Listings 4–12) on the reasoning engine, cycle by cycle, with the
percepts fed by the test: navigation with A*, the mission note, pedestrian avoidance preempting
movement, the map update re-planning the mission, and recharging before the mission resumes.

The listings are read from ``tests/lang/listings`` as printed, with the repairs SEMANTICS.md lists
(Listing 8's trigger line, Listing 12's ``+``) already in those files, and these changes here:

- Listing 8's misspelt ``lowRersource`` is read as ``lowResource``, as the text describes it;
- the parts the paper elides: the rest of the 2×2 map (Listing 9 shows two cells), the other three
  directions of ``suc`` (Listing 10 shows ``up``), a ``!waypoint`` plan for the cell the robot is
  already in (A*'s solution starts with it), and the resource bounds and station;
- Listings 4 and 11 read ``position(X,Y)`` and Listing 7 ``position(Location)``: a rule bridges
  the two.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_program, parse_term
from agentbox.lang.printer import format_term
from agentbox.semantics.cycle import run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import JasonSelection, PrioritySelection, Selection
from agentbox.semantics.state import AgentState

LISTINGS = Path(__file__).resolve().parents[1] / "lang" / "listings"
FILES = [
    "listing04_navigation.asl",
    "listing05_mission.asl",
    "listing06_obstacle_avoidance.asl",
    "listing07_map_update.asl",
    "listing08_resource.asl",
    "listing09_grid_map.asl",
    "listing10_grid_successor.asl",
    "listing11_grid_movement.asl",
    "listing12_grid_pedestrian.asl",
]

# The 2×2 grid, y growing downward:   a b
#                                      c d
DOMAIN = """
locationName(c,[0,1]).
locationName(d,[1,1]).
possible(b,a). possible(b,d). possible(a,c). possible(c,a). possible(c,d). possible(d,c).

suc(Current,Next,1,down) :- ([X2,Y2] = [X1,Y1+1])
   & possible(Current,Next) & nameMatch(Current,[X1,Y1],Next,[X2,Y2]).
suc(Current,Next,1,left) :- ([X2,Y2] = [X1-1,Y1])
   & possible(Current,Next) & nameMatch(Current,[X1,Y1],Next,[X2,Y2]).
suc(Current,Next,1,right) :- ([X2,Y2] = [X1+1,Y1])
   & possible(Current,Next) & nameMatch(Current,[X1,Y1],Next,[X2,Y2]).

+!waypoint(Next) : position(X,Y) & locationName(Next,[X,Y]).

position([X,Y]) :- position(X,Y).

resourceMin(2).
resourceMax(5).
stationLocation(a).
"""

MOVES = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}
CELLS = {(0, 0): "a", (1, 0): "b", (0, 1): "c", (1, 1): "d"}


def program_text(goal: str) -> str:
    text = "\n".join((LISTINGS / f).read_text() for f in FILES)
    return text.replace("lowRersource", "lowResource") + DOMAIN + goal


class Robot:
    """The agent and a hand-fed world: where the robot is, its resource, whether it is docked,
    and the extra percepts the test puts in front of it."""

    def __init__(self, goal: str = "", at: str = "a", resource: int = 5) -> None:
        prog = parse_program(program_text(goal), str(LISTINGS / "listings_4_to_12.asl"))
        self.state: AgentState = load_agent(prog, "robot")
        self.selection = PrioritySelection()
        self.x, self.y = next(xy for xy, name in CELLS.items() if name == at)
        self.resource = resource
        self.docked = False
        self.extra: list[str] = []
        self.feedback: list[tuple[int, bool, str]] = []
        self.actions: list[str] = []

    @property
    def cell(self) -> str:
        return CELLS[self.x, self.y]

    def percepts(self) -> list[Struct]:
        texts = [
            f"position({self.x},{self.y})",
            f"resource({self.resource})",
            f"docked({'true' if self.docked else 'false'})",
            *self.extra,
        ]
        return [parse_term(t) for t in texts]  # type: ignore[misc]

    def cycle(self) -> list[str]:
        """One reasoning cycle: perceive, reason, act; the actions it chose, done at once."""
        tr, self.state = run_cycle(
            self.state, self.selection, percepts=self.percepts(), feedback=self.feedback
        )
        assert not [f for f in tr.failures if f.dropped], tr.failures
        self.feedback = []
        done = []
        for a in tr.actions:
            text = format_term(a)
            self.act(text)
            aid = next(p.aid for p in self.state.pending if p.action is a)
            self.feedback.append((aid, True, ""))
            done.append(text)
        self.actions.extend(done)
        return done

    def act(self, action: str) -> None:
        if action.startswith("move("):
            dx, dy = MOVES[action[5:-1]]
            self.x, self.y = self.x + dx, self.y + dy
        elif action == "station(dock)":
            self.docked = True
        elif action == "station(undock)":
            self.docked = False

    def until(self, done: Callable[[], bool], limit: int = 300) -> None:
        """Run cycles until ``done()`` holds."""
        for _ in range(limit):
            if done():
                return
            self.cycle()
        raise AssertionError(f"not done after {limit} cycles; actions {self.actions}")

    def idle(self) -> bool:
        return self.state.idle() and not self.feedback

    def believes(self, text: str) -> bool:
        return parse_term(text) in self.state.beliefs


MISSION = "!mission(navigate,[d])."
NOTE = "mission(navigate,[d])[source(self)]"


def test_the_mission_navigates_with_a_star_and_moves_waypoint_by_waypoint() -> None:
    r = Robot(MISSION)
    r.until(lambda: r.believes(NOTE))
    r.until(r.idle)
    # two shortest routes, a-b-d and a-c-d; A* takes one of them
    assert r.actions in (["move(right)", "move(down)"], ["move(down)", "move(right)"])
    assert r.cell == "d"
    # Listing 5 removes the mission note once the destination is reached
    assert not r.believes(NOTE)


def first_action_after_a_pedestrian(k: int, selection: Selection) -> str:
    """The first action the robot takes once a pedestrian appears at cycle ``k`` of the
    mission (the mission completes either way)."""
    r = Robot(MISSION)
    r.selection = selection
    for _ in range(k):
        r.cycle()
    before = len(r.actions)
    r.extra = ["pedestrian(left)"]
    r.until(r.idle)
    assert r.cell == "d"
    return r.actions[before]


def test_a_pedestrian_is_handled_before_the_next_move_whenever_it_appears() -> None:
    # the safety event outranks the movement goal, and its plan is atomic: the honk comes first
    for k in range(14):
        assert first_action_after_a_pedestrian(k, PrioritySelection()) == "honk(horn)", k


def test_with_jasons_selection_a_move_can_come_before_the_honk() -> None:
    # the same plans under Jason's first-in-first-out event selection: when the pedestrian
    # appears as the !waypoint event is queued, the robot moves first
    firsts = [first_action_after_a_pedestrian(k, JasonSelection()) for k in range(14)]
    assert any(a.startswith("move(") for a in firsts), firsts


def test_a_blocking_pedestrian_stops_the_robot_with_the_more_specific_plan() -> None:
    r = Robot()
    r.extra = ["pedestrian(blocking)"]
    r.until(lambda: r.actions != [])
    # Listing 6's plan for pedestrian(blocking) comes before Listing 12's pedestrian(_)
    assert r.actions == ["drive(stop)"]


def test_an_unmapped_obstacle_removes_the_edge_and_replans_the_mission() -> None:
    r = Robot(MISSION, at="b")
    r.until(lambda: r.believes(NOTE))
    assert r.actions == []
    # before the robot moves down to d, it perceives the obstacle there
    r.extra = ["obstacle(d)"]
    r.until(r.idle)
    assert not r.believes("possible(b,d)[source(self)]")
    # the mission was dropped and re-adopted: the long way round, b-a-c-d
    assert r.actions == ["move(left)", "move(down)", "move(right)"]
    assert r.cell == "d"
    assert not r.believes(NOTE)


def test_a_low_resource_interrupts_the_mission_which_resumes_after_recharging() -> None:
    r = Robot(MISSION)
    r.until(lambda: len(r.actions) == 1)
    away = r.cell
    assert away in ("b", "c")
    r.resource = 2  # resourceMin: low
    r.until(lambda: "station(dock)" in r.actions)
    assert r.cell == "a" and r.docked
    # while docked and not yet full, the robot keeps replenishing and does not move
    for _ in range(20):
        assert r.cycle() == []
    r.resource = 5  # resourceMax: full
    r.until(r.idle)
    back = {"b": "move(left)", "c": "move(up)"}[away]
    assert r.actions[:4] == [r.actions[0], back, "station(dock)", "station(undock)"]
    # the mission resumed from the station: two moves to d, and its note is gone at the end
    assert len(r.actions) == 6 and r.cell == "d"
    assert not r.believes(NOTE)
