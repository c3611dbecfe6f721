"""The trace schema (docs/traces.md): the document and its steps."""

from __future__ import annotations

import io
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from agentbox.lang.ast import Struct
from agentbox.runtime import Agent, Environment, Runner, RunOptions, percept
from agentbox.runtime.trace import FORMAT, VERSION, mind, trace_document, write_trace

STEP_FIELDS = [
    "index",
    "agent",
    "cycle",
    "environment",
    "percepts_added",
    "percepts_removed",
    "messages_received",
    "feedback",
    "rules",
    "event",
    "category",
    "plan",
    "intention",
    "formula",
    "actions",
    "beliefs_added",
    "beliefs_removed",
    "messages_sent",
    "outputs",
    "failures",
    "mind",
]


class Flicker(Environment):
    """pedestrian(left) in rounds 1-2 only."""

    def __init__(self) -> None:
        self.round = 0

    def update(self) -> None:
        self.round += 1

    def percepts(self, agent: str) -> Sequence[Struct]:
        return [percept("pedestrian(left)")] if self.round <= 2 else []

    def finished(self) -> bool:
        return self.round >= 4


def traced(agents: list[Agent], env: Environment | None = None) -> list[dict[str, Any]]:
    trace: list[dict[str, Any]] = []
    Runner(agents, env, RunOptions(trace=trace), io.StringIO(), io.StringIO()).run()
    return trace


def test_step_fields_in_order() -> None:
    steps = traced([Agent.from_source("!g. +!g <- .print(hi).", "a")])
    assert [list(s) for s in steps] == [STEP_FIELDS]


def test_percepts_categories_and_belief_changes() -> None:
    agent = Agent.from_source(
        """safety(pedestrian).
        +pedestrian(D) <- .print(stop, D); +seen(D).
        -pedestrian(D) <- -seen(D).""",
        "car",
    )
    steps = traced([agent], Flicker())
    first = steps[0]
    assert first["percepts_added"] == ["pedestrian(left)[source(percept)]"]
    assert first["event"] == "+pedestrian(left)[source(percept)]"
    assert first["category"] == "safety"
    assert first["plan"]["location"].endswith(":2")
    assert first["outputs"] == ["stopleft"]
    added = [b for s in steps for b in s["beliefs_added"]]
    assert "seen(left)[source(self)]" in added
    gone = next(s for s in steps if s["percepts_removed"])
    assert gone["percepts_removed"] == ["pedestrian(left)[source(percept)]"]
    assert gone["cycle"] == 3
    removed = [b for s in steps for b in s["beliefs_removed"]]
    assert "seen(left)[source(self)]" in removed
    assert all(s["category"] in (None, "safety") for s in steps)


def test_messages_failures_and_minds() -> None:
    a = Agent.from_source(
        """!g.
+!g <- .send(b, achieve, hello); .wait(5); !h.
+!h <- .fail.
-!h[error(E)] <- .print(handled, E).
""",
        "a",
    )
    b = Agent.from_source("+!hello[source(S)] <- .print(hi, S).", "b")
    steps = traced([a, b])
    (sent,) = [m for s in steps for m in s["messages_sent"]]
    assert sent["to"] == "b" and sent["performative"] == "achieve" and sent["content"] == "hello"
    assert isinstance(sent["id"], str) and sent["id"]
    (failure,) = [f for s in steps for f in s["failures"]]
    assert failure["error"] == "ia_failed" and failure["dropped"] is False
    assert failure["goal"] == "+!h[source(self)]" and failure["location"] == "<a>:3"
    assert set(failure) == {"error", "message", "location", "goal", "dropped"}
    # the mind after the cycle that ran .wait: a's intention waits, with its stack of plans
    waiting = next(s for s in steps if s["formula"] == ".wait(5)")
    (intention,) = waiting["mind"]["intentions"]
    assert set(intention) == {"id", "atomic", "stack"}
    (frame,) = intention["stack"]
    assert frame["trigger"] == "+!g[source(self)]" and frame["location"] == "<a>:2"
    assert frame["next"] == ".wait(5)"
    assert set(frame) == {"trigger", "plan", "location", "next"}
    clocks = [s["mind"]["clock"] for s in steps if s["agent"] == "a"]
    assert clocks == sorted(clocks)
    assert [s["index"] for s in steps] == list(range(len(steps)))


def test_mind_of_a_state() -> None:
    agent = Agent.from_source("b(2). b(1). !g. +!g <- .print(x).", "a")
    m = mind(agent.state)
    assert m == {
        "beliefs": ["b(1)[source(self)]", "b(2)[source(self)]"],
        "events": ["+b(1)[source(self)]", "+b(2)[source(self)]", "+!g[source(self)]"],
        "intentions": [],
        "clock": 0,
    }


def test_document_and_write(tmp_path: Path) -> None:
    steps = traced([Agent.from_source("!g. +!g <- .print(hi).", "a")])
    doc = trace_document("run", "a.asl", ["a"], steps)
    assert list(doc) == [
        "format",
        "version",
        "kind",
        "target",
        "scenario",
        "agents",
        "steps",
        "loop_start",
    ]
    assert (doc["format"], doc["version"]) == (FORMAT, VERSION) == ("agentbox-trace", 1)
    full = trace_document(
        "counterexample",
        "model",
        ["r"],
        steps,
        scenario="s1",
        loop_start=0,
        result={"property": "p"},
        world=[{"x": 1}],
    )
    assert (full["scenario"], full["loop_start"], full["result"], full["world"]) == (
        "s1",
        0,
        {"property": "p"},
        [{"x": 1}],
    )
    path = tmp_path / "t.json"
    write_trace(path, full)
    assert json.loads(path.read_text()) == full
    assert path.read_text().endswith("}\n")
