"""The car's world as pure functions (models/car/model.py): the kinematics, each percept, the
crashes, the quantisation and the check's parked cars."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.models import Action, ScenarioError
from agentbox.runtime.models import load_model

CAR = Path(__file__).resolve().parents[3] / "models" / "car"


@pytest.fixture(scope="module")
def car() -> Any:
    return load_model(CAR)


def scenario(car: Any, name: str) -> Any:
    return car.scenario(name)


def texts(car: Any, s: Any, w: Any) -> dict[str, str]:
    return {p.functor: format_term(p) for p in car.world.percepts(s, w, "car")}


def do(car: Any, s: Any, w: Any, text: str) -> Any:
    term = parse_term(text)
    assert isinstance(term, Struct)
    return car.world.execute(s, w, "car", Action.of(term))


def rounds(car: Any, s: Any, w: Any, n: int) -> Any:
    for _ in range(n):
        w = car.world.advance(s, w)
    return w


def test_the_map_is_the_authors_posts_in_metres(car: Any) -> None:
    """post1 is the origin; post2 127 m north of it, post4 125 m west of post2 (map.toml)."""
    s = scenario(car, "mission")
    assert s.where("post1") == (0.0, 0.0)
    x2, y2 = s.where("post2")
    assert abs(x2 - 0.79) < 0.01 and abs(y2 - 126.98) < 0.01
    assert abs(s.where("post4")[0] + 125.4) < 0.1
    beliefs = [format_term(b) for b in car.world.beliefs(s)]
    assert "locationName(post1,[47.6414823712,-122.140364991])" in beliefs
    assert "possible(post1,post2)" in beliefs and "possible(post2,post1)" in beliefs


def test_an_agent_with_its_own_map_is_told_only_its_goal(car: Any, tmp_path: Path) -> None:
    """``[agent] map = false``: no map beliefs (an agent such as the authors' brings its own),
    the same goal and the same world."""
    text = (CAR / "scenarios" / "mission.toml").read_text(encoding="utf-8")
    path = tmp_path / "mission.toml"
    path.write_text(text + "\n[agent]\nmap = false\n", encoding="utf-8")
    ours, theirs = scenario(car, "mission"), car.world.load_scenario(path)
    assert car.world.beliefs(ours) and car.world.beliefs(theirs) == []
    assert car.world.goals(theirs) == car.world.goals(ours)
    assert car.world.initial(theirs) == car.world.initial(ours)


def test_the_car_starts_in_the_right_hand_lane_at_rest(car: Any) -> None:
    s = scenario(car, "mission")
    w = car.world.initial(s)
    assert (w.x, w.y, w.heading, w.speed) == (2.0, 0.0, 0.0, 0.0)
    got = texts(car, s, w)
    assert got["speed"] == "speed(0)"
    assert got["compass"] == "compass(-7.5)"  # magnetic: the true heading less 7.5 degrees
    assert got["gps"] == "gps(47.6414824,-122.1403383)"  # 2 m east of post1
    assert "obstacle" not in got and "lane" not in got  # no parked car; too near post1


def test_speed_follows_the_set_speed_within_the_acceleration(car: Any) -> None:
    s = scenario(car, "mission")
    w = do(car, s, car.world.initial(s), "setSpeed(8)").world
    w = rounds(car, s, w, 10)  # a second at 1.5 m/s²
    assert w.speed == 1.5 and w.heading == 0.0 and w.x == 2.0
    assert abs(w.y - 0.75) < 0.01
    w = rounds(car, s, w, 60)
    assert w.speed == 8.0
    w = do(car, s, w, "setSpeed(0)").world
    assert rounds(car, s, w, 1).speed == 7.4  # braking at 6 m/s²
    assert rounds(car, s, w, 20).speed == 0.0


def test_steering_turns_the_car_with_its_speed_and_grip(car: Any) -> None:
    s = scenario(car, "mission")
    w = replace(car.world.initial(s), speed=3.0, target=3.0)
    still = rounds(car, s, w, 5)
    assert still.heading == 0.0
    right = rounds(car, s, do(car, s, w, "steering(1)").world, 5)
    left = rounds(car, s, do(car, s, w, "steering(-1)").world, 5)
    assert right.heading > 20 and left.heading == -right.heading and right.x > 2.0 > left.x
    # at speed, the turn is bounded by the tyres' grip: 4 m/s² sideways at 8 m/s is 0.5 rad/s
    fast = replace(w, speed=8.0, target=8.0, steering=1.0)
    assert abs(rounds(car, s, fast, 1).heading - math.degrees(0.05)) < 0.01
    assert do(car, s, w, "steering(3)").world.steering == 1.0  # clamped
    assert not do(car, s, w, "honk").ok


def test_the_lane_keep_assist_sees_the_lane_only_along_a_road(car: Any) -> None:
    """It recommends steering towards the centre of the right-hand lane; near a post, or
    heading across the road, it sees no lane."""
    s = scenario(car, "mission")
    on_lane = replace(car.world.initial(s), x=2.4, y=60.0, heading=0.4)
    got = texts(car, s, on_lane)["lane"]
    assert got == "lane(-0.01,0,6,0,2)"  # all but straight on; curbs 6 m left, 2 m right
    off_centre = replace(on_lane, x=3.4)  # a metre right of the lane's centre: steer left
    assert texts(car, s, off_centre)["lane"].startswith("lane(-0.")
    assert "lane" not in texts(car, s, replace(on_lane, heading=25.0))
    assert "lane" not in texts(car, s, replace(on_lane, y=3.0))


def test_the_distance_sensor_sees_a_parked_car_in_the_cars_path(car: Any) -> None:
    s = scenario(car, "parked-car")  # a car parked 60 m up the street, 3.4 m right of its middle
    w = replace(car.world.initial(s), y=40.0)
    assert texts(car, s, w)["obstacle"] == "obstacle(15.6)"  # bumper to bumper
    assert "obstacle" not in texts(car, s, replace(w, y=20.0))  # beyond its 30 m
    assert "obstacle" not in texts(car, s, replace(w, x=-1.0))  # out of its path


def test_touching_a_parked_car_or_leaving_the_road_stops_the_car_for_good(car: Any) -> None:
    s = scenario(car, "parked-car")
    w = replace(car.world.initial(s), y=54.0, speed=8.0, target=8.0)
    hit = rounds(car, s, w, 3)
    assert hit.collided and hit.speed == 0.0
    assert rounds(car, s, hit, 5) == hit
    assert car.world.propositions()["collision"].test(s, hit)
    out = rounds(car, s, replace(w, y=20.0, heading=60.0), 10)
    assert out.off_road and not out.collided and out.speed == 0.0


def test_values_are_quantised_to_the_scenarios_resolution(car: Any) -> None:
    s = scenario(car, "mission")
    w = do(car, s, car.world.initial(s), "steering(0.123456789)").world
    assert w.steering == 0.123
    w = rounds(car, s, replace(w, speed=7.777), 3)
    for value, step in ((w.x, 0.01), (w.y, 0.01), (w.heading, 0.01), (w.speed, 0.01)):
        assert abs(value / step - round(value / step)) < 1e-6


def test_a_check_may_park_a_car_at_a_spot_once_when_it_comes_into_view(car: Any) -> None:
    s = scenario(car, "paper")  # spots: start (9 m ahead), street (100 m), east; budget 1
    model = car.world
    w = model.advance(s, model.initial(s))
    assert [label for label, _ in model.disturbances(s, w)] == ["parked(start)"]
    w = model.advance(s, w)
    assert model.disturbances(s, w) == []  # decided: the chance has passed
    far = model.advance(s, replace(w, y=71.0))
    labels = [label for label, _ in model.disturbances(s, far)]
    assert labels == ["parked(street)"]
    filled = model.disturbances(s, far)[0][1]
    assert filled.budget == 0 and model.disturbances(s, model.advance(s, filled)) == []


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            '[mission]\nstart = "post9"\ndestination = "post1"',
            "the mission start 'post9' is not a post",
        ),
        (
            '[mission]\nstart = "post1"\ndestination = "post2"\n[physics]\nfriction = 1',
            "[physics] has no setting friction",
        ),
        (
            '[mission]\nstart = "post1"\ndestination = "post2"\n[check]\ncars = 1',
            "[check] has no setting cars",
        ),
        (
            '[mission]\nstart = "post1"\ndestination = "post2"\n[world]\nparked = [{ road = ["post1", "post3"], at = 5.0 }]',
            "parked car 1 is on no road",
        ),
        (
            '[mission]\nstart = "post1"\ndestination = "post2"\n[world]\nparked = [{ at = 5.0 }]',
            "a setting has the wrong type or shape",
        ),
        (
            '[mission]\nstart = "post1"\ndestination = "post2"\n[agent]\nroads = false',
            "[agent] has no setting roads",
        ),
        (
            '[mission]\nstart = "post1"\ndestination = "post2"\n[agent]\nmap = "no"',
            "[agent] map must be true or false",
        ),
        ("[mission", "scenarios/bad.toml"),
    ],
)
def test_a_bad_scenario_is_refused_in_one_line(
    car: Any, tmp_path: Path, text: str, message: str
) -> None:
    folder = tmp_path / "scenarios"
    folder.mkdir()
    (folder / "bad.toml").write_text(text, encoding="utf-8")
    with pytest.raises(ScenarioError) as e:
        car.world.load_scenario(folder / "bad.toml")
    assert message in str(e.value) and "\n" not in str(e.value)
