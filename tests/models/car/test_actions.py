"""The car's internal actions (models/car/actions.py): navigation.range/5 (haversine metres)
and navigation.bearing/5 (initial bearing, degrees in -180..180), as the authors' Java
``range.java`` and ``bearing.java`` compute them, called from AgentSpeak."""

from __future__ import annotations

import io
from pathlib import Path

from agentbox.lang.parser import parse_program
from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.environment import Environment
from agentbox.runtime.models import load_model
from agentbox.semantics.loader import load_agent

CAR = Path(__file__).resolve().parents[3] / "models" / "car"
POST1 = "47.6414823712, -122.140364991"
POST2 = "47.6426242556, -122.140354517"
POST4 = "47.642634517703016, -122.14203898419318"


def run(source: str) -> list[str]:
    load_model(CAR)  # registers the folder's actions
    agent = Agent(load_agent(parse_program(source), "t"))
    out = io.StringIO()
    Runner([agent], Environment(), RunOptions(max_cycles=20), out, io.StringIO()).run()
    return out.getvalue().splitlines()


def test_range_and_bearing_between_the_authors_posts() -> None:
    got = run(
        f"""
        !go.
        +!go <- navigation.range({POST1}, {POST2}, R); .print(math.round(R * 100));
                navigation.bearing({POST1}, {POST2}, B); .print(math.round(B * 100));
                navigation.bearing({POST2}, {POST4}, W); .print(math.round(W * 100));
                navigation.bearing({POST2}, {POST2}, Z); .print(Z).
        """
    )
    assert got == ["[t] 12697", "[t] 35", "[t] -8948", "[t] 0"]  # 126.97 m; 0.35° and -89.48°


def test_usable_in_rules_and_failing_on_non_numbers() -> None:
    got = run(
        f"""
        near(R) :- navigation.range({POST1}, {POST2}, R) & R < 200.
        !go.
        +!go : near(R) <- .print(ok); !bad.
        +!bad : navigation.range(a, 1, 2, 3, R) <- .print(R).
        +!bad <- .print(no_answer).
        """
    )
    assert got == ["[t] ok", "[t] no_answer"]


def test_the_authors_names_are_registered_too() -> None:
    got = run(
        f"""
        !go.
        +!go <- savi_ros_java.savi_ros_bdi.navigation.range({POST1}, {POST2}, R);
                .print(math.round(R)).
        """
    )
    assert got == ["[t] 127"]
