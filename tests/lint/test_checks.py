"""One test per lint check: a minimal agent that triggers it and one that does not.

The codes are those of agentbox/lint/registry.py; docs/lint.md shows the same examples.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.lang.parser import parse_program
from agentbox.lint.index import Source
from agentbox.lint.registry import CHECKS
from agentbox.lint.run import lint_sources

# code: (an agent that triggers it, a corrected agent that does not)
CASES: dict[str, tuple[str, str]] = {
    "AB101": (
        "lowResource(1).\n+!g : lowRersource(_) <- .print(x).\n+!g.\n",
        "lowResource(1).\n+!g : lowResource(_) <- .print(x).\n+!g.\n",
    ),
    "AB102": ("!start.\n+!strat <- .print(x).\n", "!start.\n+!start <- .print(x).\n"),
    "AB103": (
        "safety(pedestrian).\n@p[atomic] +pedestrain(_) <- honk(horn).\n",
        "safety(pedestrian).\n@p[atomic] +pedestrian(_) <- honk(horn).\n",
    ),
    "AB104": (
        "!go.\n+!go <- G = 'collect'; !G.\n+!collect.\n",
        "!go.\n+!go <- G = collect; !G.\n+!collect.\n",
    ),
    "AB105": (
        "+!g <- -seen(x).\n+seen(X) <- .print(X).\n",
        "+!g <- +seen(x); -seen(x).\n+seen(X) <- .print(X).\n",
    ),
    "AB106": (
        "@a +!g <- .remove_plan(b).\n+!h <- .succeed_goal(k).\n",
        "@a +!g <- .remove_plan(a).\n+!h <- .succeed_goal(h).\n",
    ),
    "AB201": (
        "b(1).\n+!g(X) : b(X) & X > 5 & X < 3 <- .print(X).\n+!g(_).\n",
        "b(1).\n+!g(X) : b(X) & X > 3 & X < 5 <- .print(X).\n+!g(_).\n",
    ),
    "AB202": (
        "+!g(X) : X > 1 <- .print(a).\n+!g(X) : X > 2 <- .print(b).\n+!g(_).\n",
        "+!g(X) : X > 2 <- .print(b).\n+!g(X) : X > 1 <- .print(a).\n+!g(_).\n",
    ),
    "AB203": (
        "health(g).\n+!g.\n+!g : b | c <- .print(a).\n+!g : b <- .print(b).\n",
        "health(g).\n+!g.\n+!g : c <- .print(a).\n+!g : b <- .print(b).\n",
    ),
    "AB204": (
        "+!act(X) : X > 5 <- .print(a).\n+!act(X) : X < 5 <- .print(b).\n",
        "+!act(X) : X >= 5 <- .print(a).\n+!act(X) : X < 5 <- .print(b).\n",
    ),
    "AB205": (
        "+!act(X) : X > 1 <- .print(a).\n+!act(X) : X < 5 <- .print(b).\n+!act(_).\n",
        "+!act(X) : X >= 5 <- .print(a).\n+!act(X) : X < 5 <- .print(b).\n+!act(_).\n",
    ),
    "AB301": (
        "safety(bump).\nmovement(move).\n@b[atomic] +bump <- !move.\n+!move <- go.\n",
        "safety(bump).\nmovement(move).\n@b[atomic] +bump <- !!move.\n+!move <- go.\n",
    ),
    "AB302": (
        "safety(bump).\n+bump <- stop.\n",
        "safety(bump).\n@b[atomic] +bump <- stop.\n",
    ),
    "AB303": (
        "safety(pedestrian).\nmovement(waypoint).\n@p[atomic] +pedestrian(_) <- honk.\n"
        "+!waypoint(D) : not pedestrian(D) <- move(D).\n+!waypoint(_).\n",
        "safety(pedestrian).\nmovement(waypoint).\n@p[atomic] +pedestrian(_) <- honk.\n"
        "+!waypoint(D) <- move(D).\n",
    ),
    "AB304": (
        "safety(obstacle).\nmap(obstacle).\n@o[atomic] +obstacle <- stop.\n",
        "safety(obstacle).\n@o[atomic] +obstacle <- stop.\n",
    ),
}


def codes(text: str, percepts: set[tuple[str, int, bool]] | None = None) -> list[str]:
    program = parse_program(text, "t.asl", resolve_includes=False)
    source = Source("t", program, "t.asl", [], percepts, percepts is not None)
    return [f.code for f in lint_sources([source], set(CHECKS))]


def test_every_check_has_a_case() -> None:
    # AB001 (a file that does not parse) and AB107 (about the box's own files) have tests below
    assert set(CASES) == set(CHECKS) - {"AB001", "AB107"}


BOX_AGENT = '{ include("box/box.asl") }\n'


def box_codes(percepts: set[tuple[str, int, bool]]) -> list[tuple[str, bool, str]]:
    """The findings on an agent that is only the box: code, whether in the box, message."""
    program = parse_program(BOX_AGENT, "t.asl")
    source = Source("t", program, "t.asl", [], percepts, True)
    found = lint_sources([source], set(CHECKS))
    return [(f.code, "agentbox/box/" in f.file, f.message) for f in found]


GRID_PERCEPTS = {
    (name, arity, False)
    for name, arity in [("position", 2), ("resource", 1), ("docked", 1), ("obstacle", 1)]
} | {("map", 1, False), ("pedestrian", 1, False), ("resourceMin", 1, False)}


def test_a_box_behaviour_the_model_feeds_nothing_is_inert_not_unknown() -> None:
    """The car has no battery: the box's resource behaviour tests docked/1, which the car
    never gives. That is AB107 (information), not AB101 (a warning)."""
    found = box_codes({("gps", 2, False), ("speed", 1, False)})
    assert any(c == "AB107" and box and m.startswith("docked/1") for c, box, m in found)
    assert not any(c == "AB101" and box for c, box, _ in found)


def test_a_box_behaviour_the_model_feeds_is_not_inert() -> None:
    found = box_codes(GRID_PERCEPTS)
    assert not any(m.startswith("docked/1") for _, _, m in found)


@pytest.mark.parametrize("code", sorted(CASES))
def test_the_check_fires_on_its_example(code: str) -> None:
    bad, _good = CASES[code]
    assert code in codes(bad)


@pytest.mark.parametrize("code", sorted(CASES))
def test_the_check_is_quiet_on_the_corrected_agent(code: str) -> None:
    _bad, good = CASES[code]
    assert code not in codes(good)


def test_unknown_predicates_without_a_near_name_need_declared_percepts() -> None:
    text = "+!g : battery(_) <- .print(x).\n+!g.\n"
    assert "AB101" not in codes(text)  # may be a percept of an unknown environment
    assert "AB101" in codes(text, percepts={("position", 2, False)})
    assert "AB101" not in codes(text, percepts={("battery", 1, False)})


def test_a_goal_handled_by_a_variable_trigger_is_handled() -> None:
    assert "AB102" not in codes("!start.\n+!G <- .print(G).\n")


def test_a_subgoal_of_an_atomic_safety_plan_needs_no_label() -> None:
    text = (
        "safety(pedestrian).\nsafety(giveWay).\n@p[atomic] +pedestrian(D) <- honk; !giveWay(D).\n"
        "+!giveWay(D) : pedestrian(D) <- honk; !giveWay(D).\n+!giveWay(_).\n"
    )
    assert "AB302" not in codes(text)


def test_what_cannot_be_encoded_is_never_claimed() -> None:
    # an internal action in a context is unknown: no dead plan, no gap, no overlap
    text = (
        "+!g(X) : .member(X, [1]) & X > 5 <- .print(X).\n+!g(X) : .member(X, [2]) <- .print(X).\n"
    )
    assert codes(text) == []


def test_rules_are_unfolded() -> None:
    text = "low(X) :- level(X) & X < 2.\n+!g : low(X) & X > 3 <- .print(X).\n+!g.\n"
    assert "AB201" in codes(text)


LISTINGS = Path(__file__).resolve().parent.parent / "lang" / "listings"
AS_PRINTED = Path(__file__).with_name("as_printed")


def test_the_papers_typos_are_found() -> None:
    """Listing 8's lowRersource and Listing 19's declanation."""
    for name, wrong in (
        ("listing08_resource.asl", "lowRersource"),
        ("listing19_car_steering.asl", "declanation"),
    ):
        text = (LISTINGS / name).read_text()
        program = parse_program(text, name, resolve_includes=False)
        found = lint_sources([Source("t", program, name)], {"AB101"})
        assert any(wrong in f.message for f in found)


def test_a_gap_counts_only_the_goals_the_program_adopts() -> None:
    """``!get(beer)`` is the only adoption: a plan for ``get(beer)`` leaves no gap."""
    text = "!get(beer).\n+!get(beer) : true <- .print(x).\n"
    assert "AB204" not in codes(text)
    assert "AB204" in codes("!get(beer).\n!get(wine).\n+!get(beer) : true <- .print(x).\n")
    assert "AB204" in codes("!get(beer).\n+!h(G) <- !G.\n+!get(beer) : true <- .print(x).\n")


def test_witnesses_are_readable() -> None:
    program = parse_program(
        "+!act(X) : X > 5 <- .print(a).\n+!act(X) : X < 5 <- .print(b).\n",
        "t.asl",
        resolve_includes=False,
    )
    (f,) = lint_sources([Source("t", program, "t.asl")], {"AB204"})
    assert "act(5)" in f.message


def test_a_goal_adopted_with_an_unbound_variable_matches_any_plan() -> None:
    """``!find(F)`` with F first met there unifies with ``+!find(cph1)``: no gap (Jason's
    airport example); with F bound by the trigger it may be any value, and ``find(2)`` fails."""
    assert "AB204" not in codes("!m.\n+!m <- !find(F); .print(F).\n+!find(cph1).\n")
    assert "AB204" not in codes("!find(F).\n+!find(cph1).\n")
    assert "AB204" not in codes("!m.\n+!m <- !find(_).\n+!find(cph1).\n")
    assert "AB204" in codes("!m(2).\n+!m(X) <- !find(X).\n+!find(cph1).\n")
    assert "AB204" in codes("!m.\n+!m <- ?at(F); !find(F).\n+!find(cph1).\n")


def test_an_initial_belief_nothing_removes_holds_in_every_state() -> None:
    """``ok(1)`` is never removed, so ``+!g : ok(_)`` always applies; once anything may remove
    it (``-ok(1)``, ``-+ok(2)``, ``.abolish``, ``-B``) the goal can fall through."""
    base = "ok(1).\n!g.\n+!g : ok(_) <- .print(x).\n"
    assert "AB204" not in codes(base)
    for removal in ("-ok(1)", "-+ok(2)", ".abolish(ok(_))", "B = ok(1); -B"):
        assert "AB204" in codes(base + f"+!h <- {removal}.\n"), removal
    # and a context that needs it absent is dead
    assert "AB201" in codes("ok(1).\n+!g : not ok(1) <- .print(x).\n+!g.\n")
    assert "AB201" not in codes("ok(1).\n+!g : not ok(2) <- .print(x).\n+!g.\n")


def test_plans_a_directive_rewrites_or_an_own_selection_are_not_called_shadowed() -> None:
    """Jason's declarative goal ``ebdg`` retries the next plan, and a ``select__option`` rule
    chooses the plan itself: the second plan is reachable there, not under Jason's default."""
    plans = "+!g : bel <- act1.\n+!g <- act2.\n"
    assert "AB202" in codes("bel.\n!g.\n" + plans)
    assert "AB202" not in codes("bel.\n!g.\n{ begin ebdg(g) }\n" + plans + "{ end }\n")
    assert "AB202" in codes("bel.\n!g.\n{ begin namespace(n) }\n" + plans + "{ end }\n")
    own = "select__option(E, I, P, U) :- P = U.\n"
    assert "AB202" not in codes(own + "bel.\n!g.\n" + plans)
