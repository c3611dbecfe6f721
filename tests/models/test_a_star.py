"""Route search: the box's ?a_star (the fast box.a_star internal action) against A* written in
AgentSpeak (queues, sets and a registered function, as Jason's own a_star.asl uses them), on
random maps. With a Jason checkout named by JASON_SOURCES, Jason's demos/search/a_star.asl
itself is compared too."""

from __future__ import annotations

import itertools
import math
import os
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agentbox.lang.parser import parse_program
from agentbox.runtime.agent import Agent
from agentbox.semantics.loader import load_agent

FIXTURE = Path(__file__).parent / "fixtures" / "route_in_agentspeak.asl"
SIZE = 4

COMMON = """
suc(S, N, 1, go(N)) :- possible(S, N).
h(S, G, H) :- locationName(S, [X1, Y1]) & locationName(G, [X2, Y2])
   & H = math.sqrt((X2 - X1) * (X2 - X1) + (Y2 - Y1) * (Y2 - Y1)).
"""


def cell(x: int, y: int) -> str:
    return f"c{x}{y}"


def program(edges: set[tuple[str, str]], start: str, goal: str, query: str, include: str) -> str:
    lines = [f'{{ include("{include}") }}', COMMON]
    for x in range(SIZE):
        for y in range(SIZE):
            lines.append(f"locationName({cell(x, y)}, [{x}, {y}]).")
    lines += [f"possible({a}, {b})." for a, b in sorted(edges)]
    lines.append("!go.")
    lines.append(f'+!go <- ?{query}({start}, {goal}, Path, Cost); .print(Cost, " ", Path).')
    lines.append('-!go <- .print("none").')
    return "\n".join(lines)


def answer(text: str) -> tuple[float, list[str]] | None:
    agent = Agent(load_agent(parse_program(text, "<route>"), "route"))
    outputs: list[str] = []
    for _ in range(100_000):
        if agent.idle:
            break
        outputs.extend(agent.step().outputs)
    assert len(outputs) == 1, outputs
    if outputs[0] == "none":
        return None
    cost, path = outputs[0].split(" ", 1)
    cells = [part.split(",")[-1].rstrip(")") for part in path.strip("[]").split("),op(")]
    return float(cost), cells


def check_route(
    edges: set[tuple[str, str]], start: str, goal: str, found: tuple[float, list[str]]
) -> None:
    cost, cells = found
    assert cells[0] == start and cells[-1] == goal
    assert all((a, b) in edges for a, b in itertools.pairwise(cells))
    assert cost == len(cells) - 1


def shortest(edges: set[tuple[str, str]], start: str, goal: str) -> int | None:
    """Breadth-first distance, the reference answer."""
    frontier, seen, dist = [start], {start}, 0
    while frontier:
        if goal in frontier:
            return dist
        nxt = []
        for a in frontier:
            for x, b in edges:
                if x == a and b not in seen:
                    seen.add(b)
                    nxt.append(b)
        frontier, dist = nxt, dist + 1
    return None


CELLS = [cell(x, y) for x in range(SIZE) for y in range(SIZE)]
NEIGHBOURS = [
    (cell(x, y), cell(x + dx, y + dy))
    for x in range(SIZE)
    for y in range(SIZE)
    for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
    if 0 <= x + dx < SIZE and 0 <= y + dy < SIZE
]


@settings(max_examples=25, deadline=None)
@given(
    kept=st.lists(st.booleans(), min_size=len(NEIGHBOURS), max_size=len(NEIGHBOURS)),
    start=st.sampled_from(CELLS),
    goal=st.sampled_from(CELLS),
)
def test_box_a_star_and_agentspeak_a_star_find_equally_short_routes(
    kept: list[bool], start: str, goal: str
) -> None:
    edges = {e for e, k in zip(NEIGHBOURS, kept, strict=True) if k}
    fast = answer(program(edges, start, goal, "a_star", "box/a_star.asl"))
    slow = answer(program(edges, start, goal, "route", str(FIXTURE)))
    expected = shortest(edges, start, goal)
    if expected is None:
        assert fast is None and slow is None
        return
    assert fast is not None and slow is not None
    check_route(edges, start, goal, fast)
    check_route(edges, start, goal, slow)
    assert fast[0] == slow[0] == expected


def test_the_solution_has_jasons_shape() -> None:
    edges = {("c00", "c10"), ("c10", "c20"), ("c20", "c21")}
    text = program(edges, "c00", "c21", "a_star", "box/a_star.asl")
    agent = Agent(load_agent(parse_program(text, "<route>"), "route"))
    outputs = []
    while not agent.idle:
        outputs.extend(agent.step().outputs)
    assert outputs == ["3 [op(initial,c00),op(go(c10),c10),op(go(c20),c20),op(go(c21),c21)]"]


def test_the_heuristic_must_be_a_number() -> None:
    text = program({("c00", "c10")}, "c00", "c10", "a_star", "box/a_star.asl").replace(
        "& H = math.sqrt", "& H = far & Ignored = math.sqrt"
    )
    assert answer(text) is None  # the query fails: box.a_star reports the non-number and fails


JASON = os.environ.get("JASON_SOURCES")


@pytest.mark.skipif(
    JASON is None, reason="set JASON_SOURCES to a Jason checkout to compare with its a_star.asl"
)
@settings(max_examples=10, deadline=None)
@given(
    kept=st.lists(st.booleans(), min_size=len(NEIGHBOURS), max_size=len(NEIGHBOURS)),
    start=st.sampled_from(CELLS),
    goal=st.sampled_from(CELLS),
)
def test_jasons_own_a_star_asl_runs_and_agrees(kept: list[bool], start: str, goal: str) -> None:
    assert JASON is not None
    source = next(Path(JASON).rglob("demos/search/a_star.asl"))
    edges = {e for e, k in zip(NEIGHBOURS, kept, strict=True) if k}
    found = answer(program(edges, start, goal, "a_star", str(source)))
    expected = shortest(edges, start, goal)
    if expected is None or start == goal:
        return  # Jason's a_star.asl needs h for the goal itself; its unreachable case fails
    assert found is not None
    check_route(edges, start, goal, found)
    assert math.isclose(found[0], expected)
