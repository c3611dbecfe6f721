"""The Agent in a Box prioritised selection: category order, its overrides, the two readings of
category beliefs, and the option rule."""

from __future__ import annotations

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_term
from agentbox.semantics.selection import PrioritySelection

from .harness import run

# Three events pending at once, one of each category; each plan prints its category.
THREE = """
    safety(pedestrian). health(resource). movement(waypoint).
    !waypoint(b).
    +!waypoint(_) <- .print(movement).
    +pedestrian(_) <- .print(safety).
    +resource(_) <- .print(health).
"""


def percepts(n: int) -> list[Struct] | None:
    if n == 0:
        return [parse_term("resource(1)"), parse_term("pedestrian(left)")]  # type: ignore[list-item]
    return None


def test_the_paper_order_takes_safety_then_health_then_movement() -> None:
    r = run(THREE, selection=PrioritySelection(), percepts=percepts)
    assert r.outputs == ["safety", "health", "movement"]


def test_jason_default_takes_events_in_queue_order() -> None:
    r = run(THREE, percepts=percepts)
    assert r.outputs == ["movement", "health", "safety"]


def test_a_behaviour_priority_belief_overrides_the_order() -> None:
    src = THREE + "behaviour_priority([movement, health, safety])."
    r = run(src, selection=PrioritySelection(), percepts=percepts)
    assert r.outputs == ["movement", "health", "safety"]


def test_python_order_applies_when_the_agent_states_none() -> None:
    r = run(
        THREE,
        selection=PrioritySelection(order=["health", "safety", "movement"]),
        percepts=percepts,
    )
    assert r.outputs == ["health", "safety", "movement"]


def test_the_agents_belief_wins_over_the_python_order() -> None:
    src = THREE + "behaviour_priority([safety, movement, health])."
    sel = PrioritySelection(order=["health", "safety", "movement"])
    r = run(src, selection=sel, percepts=percepts)
    assert r.outputs == ["safety", "movement", "health"]


def test_a_trigger_term_category_names_one_precise_trigger() -> None:
    src = """
        safety({+pedestrian(blocking)}).
        !waypoint(b).
        movement(waypoint).
        +!waypoint(_) <- .print(movement).
        +pedestrian(D) <- .print(D).
    """

    def two(n: int) -> list[Struct] | None:
        if n == 0:
            return [parse_term("pedestrian(passing)"), parse_term("pedestrian(blocking)")]  # type: ignore[list-item]
        return None

    r = run(src, selection=PrioritySelection(), percepts=two)
    assert r.outputs[0] == "blocking"  # the precise trigger is safety; passing is uncategorised


# The mission note mission(navigate,[d]) is named like the mission category.
NOTE = """
    mission(mission). navigation(navigate). movement(waypoint).
    mission(navigate, [d]).
    !waypoint(a).
    !navigate(d).
    +!waypoint(_) <- .print(movement).
    +!navigate(_) <- .print(navigation).
"""


def test_priority_reads_only_one_argument_category_beliefs() -> None:
    # !navigate is navigation, above movement, whatever the mission note says
    r = run(NOTE, selection=PrioritySelection())
    assert r.outputs == ["navigation", "movement"]


def test_the_authors_reading_lets_the_mission_note_lift_navigate() -> None:
    authors = PrioritySelection(functor_only=True)
    assert authors.name == "authors"
    src = NOTE.replace(
        "movement(waypoint).",
        "movement(waypoint). behaviour_priority([mission, movement, navigation]).",
    )
    r = run(src, selection=authors)
    # mission(navigate,[d]) makes !navigate a mission event, above movement
    assert r.outputs == ["navigation", "movement"]
    r = run(src, selection=PrioritySelection())
    # by trigger, !navigate is navigation, below movement in this order
    assert r.outputs == ["movement", "navigation"]


def test_options_prefer_a_plan_with_a_context_over_a_default_plan() -> None:
    src = """
        ready.
        !g.
        +!g <- .print(default).
        +!g : true <- .print(also_default).
        +!g : ready <- .print(specific).
    """
    assert run(src, selection=PrioritySelection()).outputs == ["specific"]
    assert run(src).outputs == ["default"]
    only_defaults = "!g. +!g <- .print(first). +!g : true <- .print(second)."
    assert run(only_defaults, selection=PrioritySelection()).outputs == ["first"]
