"""The authors' grid agent (github.com/NMAI-lab/jasonMobileAgent) runs unmodified on agentbox,
on the port of their environment (``examples/authors/navigator_world.py``), and acts as on Jason.

Their code is not in this repository. Bring it with the ``fetch`` tool (or ``git clone``) into
``$AGENTBOX_AUTHORS_SOURCES`` (default: ``third_party/`` at the project's root)::

    third_party/jasonMobileAgent/          the repository at its newest commit (2010b65)
    third_party/jasonMobileAgent-abe54c3/  the same at abe54c3, the version their logs ran

(``git --git-dir=MIRROR archive COMMIT | tar -x -C DIR``; the one file that does not come,
``lib/aima-core.jar``, is not needed). Without them these tests are skipped.

What Jason does is known two ways:

- **Their logs.** ``ResultLogs/AgentSpeak/asl1.txt`` … ``asl10.txt`` are ten Jason 2.6.2 runs of
  ``navigator.asl`` as it was at abe54c3 (before the battery, the pedestrians and the wrong map
  were added), logged by their ``TestAgentArch``: each broadcast and each action, between the
  lines ``Reasoning Cycle: N`` that end each cycle. All ten are the same, to the cycle; agentbox
  reproduces every action, every broadcast and the cycle of each.
- **Derivation**, for the newest version (no log of it was published), from reading their
  code: see :data:`NEWEST_ACTIONS`.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from agentbox.lang.printer import format_term
from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.environment import load_environment
from agentbox.semantics.selection import JasonSelection, PrioritySelection, selection_named
from agentbox.semantics.step import Transition

ROOT = Path(__file__).resolve().parents[2]
SOURCES = Path(os.environ.get("AGENTBOX_AUTHORS_SOURCES", ROOT / "third_party"))
NEWEST = SOURCES / "jasonMobileAgent"
LOGGED = SOURCES / "jasonMobileAgent-abe54c3"
WORLD = f"{ROOT / 'examples' / 'authors' / 'navigator_world.py'}:NavigatorGridWorld"


def need(folder: Path) -> Path:
    if not (folder / "navigator.asl").is_file():
        pytest.skip(
            f"the authors' sources are not in {folder} (NMAI-lab/jasonMobileAgent; see this "
            "module's docstring, or set AGENTBOX_AUTHORS_SOURCES)"
        )
    return folder


@dataclass
class Run:
    """What a run did: the actions and broadcasts, each with the cycle it happened in."""

    env: Any
    reason: str = ""
    errors: int = 0
    cycles: int = 0
    actions: list[tuple[int, str]] = field(default_factory=list)
    told: list[tuple[int, str]] = field(default_factory=list)


def run(source: Path, selection: Any, max_cycles: int = 20000) -> Run:
    env = load_environment(WORLD)
    agent = Agent.from_file(source, "navigator", selection=selection)
    out = Run(env)

    def observe(a: Agent, t: Transition) -> None:
        out.actions += [(a.cycles, format_term(x)) for x in t.actions]
        out.told += [(a.cycles, format_term(m.content)) for m in t.sent]

    runner = Runner([agent], env, RunOptions(max_cycles=max_cycles))
    runner.observers.append(observe)
    result = runner.run()
    out.reason, out.errors, out.cycles = result.reason, result.errors, agent.cycles
    return out


def no_time(text: str) -> str:
    """A broadcast without its ``elapsed(ms)`` (wall-clock time in Jason)."""
    return re.sub(r"elapsed\(\d+\),?", "", text)


# ---- the newest version: navigator.asl with its includes, derived -----------------------------

#: The actions Jason takes, derived from their code. The mission is a -> d (``map.asl`` says
#: b -> c -> d is open; it is not: c is an obstacle). A* plans a, b, c, d; at b the robot
#: perceives ``obstacle(right)``, the map handler (``obstacleHandler.asl``) forgets b -> c,
#: drops the navigation and restarts the mission from b, whose only way is back through a, up
#: the left column, along the top and down the right (A* breaks the tie at k for l, by the
#: standard order of the paths: ``op(down,h)`` before ``op(right,h)``; their logs show the same
#: route). At i a pedestrian stands at m: the safety plan (atomic) honks before the robot moves
#: on. The battery (10, minus one at every perception: start and after each action) is 2 at n:
#: ``batteryManager.asl`` drops everything, goes back to the charger at a, docks (battery 20),
#: undocks and restarts the mission from a; at l it honks at the pedestrian at h; it arrives.
NEWEST_ACTIONS = [
    "move(right)",  # a -> b, battery 8; obstacle(right): forget b -> c, re-plan from b
    "move(left)",  # b -> a, 7
    "move(up)",  # a -> e, 6
    "move(up)",  # e -> i, 5; pedestrian(up) at m
    "honk(horn)",  # 4
    "move(up)",  # i -> m, 3
    "move(right)",  # m -> n, 2: low battery, back to the charger
    "move(left)",  # n -> m
    "move(down)",  # m -> i
    "move(down)",  # i -> e
    "move(down)",  # e -> a
    "station(dock)",  # charging: battery 20
    "station(undock)",  # 19; the mission again, from a
    "move(up)",  # a -> e
    "move(up)",  # e -> i
    "move(up)",  # i -> m (the pedestrian there is gone)
    "move(right)",  # m -> n
    "move(right)",  # n -> o
    "move(down)",  # o -> k
    "move(right)",  # k -> l; pedestrian(down) at h
    "honk(horn)",
    "move(down)",  # l -> h
    "move(down)",  # h -> d: arrived
]

ROUTE_FROM_A = "[op(initial,a),op(up,e),op(up,i),op(up,m),op(right,n),op(right,o),op(down,k),op(right,l),op(down,h),op(down,d)]"

#: The broadcasts that tell the story (route plans, battery and safety), in order.
NEWEST_STORY = [
    "navigate(gettingRoute(d))",
    "navigate(current(a))",
    "navigate(route([op(initial,a),op(right,b),op(right,c),op(right,d)]))",
    "navigate(gettingRoute(d))",
    "navigate(current(b))",
    "navigate(route([op(initial,b),op(left,a)," + ROUTE_FROM_A[len("[op(initial,a),") :] + "))",
    "pedestrian(honk(horn))",
    "battery(chargingNeeded)",
    "chargeBattery(chargingNeeded)",
    "navigate(gettingRoute(a))",
    "navigate(current(n))",
    "navigate(route([op(initial,n),op(left,m),op(down,i),op(down,e),op(down,a)]))",
    "navigate(arrived(a))",
    "chargeBattery(atDock)",
    "chargeBattery(docked)",
    "chargeBattery(charged)",
    "chargeBattery(unDocked)",
    "battery(chargingFinished)",
    "navigate(gettingRoute(d))",
    "navigate(current(a))",
    f"navigate(route({ROUTE_FROM_A}))",
    "pedestrian(honk(horn))",
    "navigate(arrived(d))",
]


@pytest.mark.parametrize("selection", ["authors", "priority", "jason"])
def test_the_newest_navigator_takes_the_actions_jason_takes(selection: str) -> None:
    """Their project runs the agent with ``agentClass AgentBrain`` — their prioritised event
    and option selection, which is agentbox's ``authors`` selection; the actions are the same
    with the ``priority`` reading and with Jason's default selection."""
    source = need(NEWEST) / "navigator.asl"
    r = run(source, selection_named(selection))
    assert (r.reason, r.errors) == ("idle", 0)
    assert [a for _, a in r.actions] == NEWEST_ACTIONS
    assert r.env.model.robot == (3, 3)  # d
    story = [no_time(t) for _, t in r.told if not t.startswith("waypoint(")]
    assert story == NEWEST_STORY


def test_the_newest_navigator_from_the_command_line() -> None:
    """The way a user runs it: ``agentbox run navigator.asl --env ...:NavigatorGridWorld``."""
    source = need(NEWEST) / "navigator.asl"
    args = ["run", str(source), "--selection", "authors", "--env", WORLD, "--log-actions"]
    done = subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert [x.split("ACTION: ")[1] for x in lines if "ACTION: " in x] == NEWEST_ACTIONS


# ---- the logged version (abe54c3): their Jason logs, cycle by cycle ---------------------------


def jason_log(path: Path) -> tuple[list[tuple[int, str]], list[tuple[int, str]]]:
    """The actions and broadcasts of one log, each with the number of the cycle whose end line
    (``Reasoning Cycle: N``) comes next — the cycle running when it was logged."""
    actions: list[tuple[int, str]] = []
    told: list[tuple[int, str]] = []
    ended = 0
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        if "] Reasoning Cycle: " in line:
            ended = int(line.rsplit(" ", 1)[1])
        elif line.startswith("[NavigatorGridWorld] navigator doing: "):
            actions.append((ended + 1, line.split("doing: ", 1)[1].strip()))
        elif line.startswith("[AgentArch] ") and "Reasoning Period" not in line:
            told.append((ended + 1, line[len("[AgentArch] ") :].strip()))
    return actions, told


def logged_program(tmp_path: Path) -> Path:
    """A copy of the logged version with one fix: a ';' the file lacks (``navigator.asl`` line
    71, after ``-possible(PositionName,NextName)``). Jason 3.3's grammar, which agentbox
    follows, rejects the file without it; their logs show Jason 2.6.2 ran it. The plan it is
    in (a map update) never runs on this route."""
    folder = need(LOGGED)
    for f in folder.glob("*.asl"):
        shutil.copy(f, tmp_path / f.name)
    main = tmp_path / "navigator.asl"
    text = main.read_text(encoding="utf-8")
    fixed = re.sub(
        r"(<-\s*-possible\(PositionName,NextName\))(\s*\n\s*\.broadcast)", r"\1;\2", text
    )
    assert fixed != text
    main.write_text(fixed, encoding="utf-8")
    return main


def test_the_logged_navigator_does_what_their_jason_logs_show(tmp_path: Path) -> None:
    """Same actions, same broadcasts (but for the milliseconds), in the same cycles: a
    broadcast in the cycle Jason logged it; an action in the cycle before the one its
    ``doing:`` line falls in (the environment's thread logs it after the cycle that issued
    it has ended)."""
    logs = sorted((need(NEWEST) / "ResultLogs" / "AgentSpeak").glob("asl*.txt"))
    assert len(logs) == 10
    r = run(logged_program(tmp_path), JasonSelection())
    assert (r.reason, r.errors) == ("stopMAS", 0)
    for log in logs:
        actions, told = jason_log(log)
        assert [(c + 1, a) for c, a in r.actions] == actions, log.name
        assert [(c, no_time(t)) for c, t in r.told] == [(c, no_time(t)) for c, t in told], log.name


def test_the_authors_selection_is_their_agent_brain() -> None:
    """``AgentBrain.java`` ranks events by any category belief naming the trigger's functor
    among its arguments (``mission(navigate,[d])`` too), and prefers an option with a context."""
    sel = selection_named("authors")
    assert isinstance(sel, PrioritySelection) and sel.functor_only
