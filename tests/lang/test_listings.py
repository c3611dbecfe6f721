"""The paper's listings (3-25) parse, and contain the plans and rules they show."""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.lang.ast import DeedKind, For, If, Plan, Program, TriggerType
from agentbox.lang.parser import parse_program
from agentbox.lang.printer import format_term, print_trigger

LISTINGS = Path(__file__).with_name("listings")


def load(name: str) -> Program:
    path = next(LISTINGS.glob(f"listing{name}_*.asl"))
    return parse_program(path.read_text(), str(path), resolve_includes=False)


def triggers(p: Program) -> list[str]:
    return [print_trigger(plan.trigger) for plan in p.plans]


def heads(p: Program) -> list[str]:
    return [format_term(r.head) for r in p.rules]


def beliefs(p: Program) -> list[str]:
    return [format_term(b) for b in p.beliefs]


def test_all_listings_are_present() -> None:
    numbers = sorted(int(f.name[7:9]) for f in LISTINGS.glob("listing*.asl"))
    assert numbers == list(range(3, 26))


def test_listing03_priority_beliefs() -> None:
    assert beliefs(load("03")) == [
        "safety(pedestrian)",
        "health(resource)",
        "map(mapUpdate)",
        "map(obstacle)",
        "mission(mission)",
        "navigation(navigate)",
        "movement(waypoint)",
    ]


def test_listing04_navigation_uses_a_star_and_a_for_loop() -> None:
    p = load("04")
    assert p.items[0].name == "include"  # type: ignore[union-attr]
    (plan,) = p.plans
    assert print_trigger(plan.trigger) == "+!navigate(Destination)"
    assert plan.body[0].kind is DeedKind.TEST  # type: ignore[union-attr]
    assert isinstance(plan.body[1], For)


def test_listing05_mission_sets_and_clears_the_mental_note() -> None:
    (plan,) = load("05").plans
    kinds = [f.kind for f in plan.body]  # type: ignore[union-attr]
    assert kinds == [DeedKind.ADD_BEL, DeedKind.ACHIEVE, DeedKind.DEL_BEL]


def test_listing06_and_12_safety_plans_are_atomic() -> None:
    for n in ("06", "12"):
        (plan,) = load(n).plans
        assert "atomic" in [format_term(a) for a in plan.annots]
        assert plan.trigger.type is TriggerType.BELIEF and plan.trigger.is_addition


def test_listing07_map_update_drops_intentions_inside_if() -> None:
    (plan,) = load("07").plans
    assert print_trigger(plan.trigger) == "+obstacle(Next)"
    assert isinstance(plan.body[1], If)
    inner = plan.body[1].branches[0][1]
    assert format_term(inner[0].term) == ".drop_all_intentions"  # type: ignore[union-attr]


def test_listing08_resource_management() -> None:
    p = load("08")
    assert triggers(p) == [
        "+resource(State)",
        "+!replenishResource",
        "+!replenishResource",
        "+!replenishResource",
    ]
    assert heads(p) == ["lowResource(State)", "fullResource(State)"]
    first = p.plans[0].body[0]
    assert isinstance(first, If) and first.else_body is not None


def test_listing09_to_11_grid_domain() -> None:
    assert beliefs(load("09")) == [
        "locationName(a,[0,0])",
        "locationName(b,[1,0])",
        "possible(a,b)",
    ]
    assert heads(load("10")) == [
        "suc(Current,Next,1,up)",
        "nameMatch(Current,CurrentPosition,Next,NextPosition)",
        "h(Current,Goal,H)",
    ]
    p11 = load("11")
    assert triggers(p11) == ["+!waypoint(Next)"]
    assert heads(p11) == [f"direction(Current,Next,{d})" for d in ("up", "down", "left", "right")]


def test_listing13_to_19_car() -> None:
    assert len(load("13").beliefs) == 3
    assert heads(load("14")) == ["suc(Current,Next,Range,drive)", "h(Current,Goal,Range)"]
    (avoid,) = load("15").plans
    assert format_term(avoid.context) == "Distance < 5"  # type: ignore[arg-type]
    assert triggers(load("16")) == ["+!waypoint(Location)"] * 4
    assert len(load("17").rules) == 5
    assert triggers(load("18")) == [
        "+!controlSpeed(Speed)",
        "+!controlSpeed(Speed)",
        "+!controlSpeed(_)",
    ]
    p19 = load("19")
    assert len(p19.rules) == 5 and len(p19.plans) == 3


def test_listing20_to_25_mail_robot() -> None:
    assert triggers(load("20")) == [
        "+!mission(Goal,Parameters)",
        "+!collectAndDeliverMail(Sender,Receiver)",
        "+!collectMail(Sender)",
        "+!collectMail(Sender)",
        "+!deliverMail(Receiver)",
        "+!deliverMail(Receiver)",
    ]
    assert heads(load("21")) == [
        "suc(Current,Next,Range,drive)",
        "h(Current,Goal,Range)",
        "range(X1,Y1,X2,Y2,Range)",
        "atLocation(Location,0)",
    ]
    assert len(load("22").plans) == 3
    assert heads(load("23")) == ["directionToNext(Next,e)", "face(OldDirection,NewDirection,left)"]
    assert len(load("24").plans) == 7
    (bumper,) = load("25").plans
    assert bumper.label == "bumper"


@pytest.mark.parametrize("path", sorted(LISTINGS.glob("*.asl")), ids=lambda p: p.stem)
def test_every_listing_has_content(path: Path) -> None:
    p = parse_program(path.read_text(), str(path), resolve_includes=False)
    assert p.items
    assert all(isinstance(i, Plan) or i is not None for i in p.items)
