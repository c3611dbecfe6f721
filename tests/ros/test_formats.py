"""SAVI ROS BDI's text formats (github NMAI-lab/savi_ros_bdi: agent_state/LiteralManager.java
reads a snapshot of literals written one after another; MessageManager.java reads messages with
Jason's Message.parseMsg, jason-interpreter asSemantics/Message.java)."""

from __future__ import annotations

from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.ros.formats import (
    Problems,
    format_message,
    format_perceptions,
    parse_action,
    parse_message,
    parse_perceptions,
    split_literals,
)
from agentbox.semantics.state import Message


def test_a_snapshot_is_literals_one_after_another() -> None:
    assert split_literals("position(1,2)battery(50)") == ["position(1,2)", "battery(50)"]
    assert split_literals("a(1), b(2) c") == ["a(1)", "b(2)", "c"]
    assert split_literals('a(1)[x]b("y)z")') == ["a(1)[x]", 'b("y)z")']


def test_percepts_round_trip() -> None:
    percepts = parse_perceptions("position(1,-2) map([a,b]) docked(true)")
    assert [format_term(p) for p in percepts] == ["position(1,-2)", "map([a,b])", "docked(true)"]
    assert parse_perceptions(format_perceptions(percepts)) == percepts


def test_malformed_percepts_are_counted_and_logged_once() -> None:
    logged: list[str] = []
    problems = Problems(logged.append)
    assert [format_term(p) for p in parse_perceptions("a(1) c(X) b(", problems)] == ["a(1)"]
    parse_perceptions("d(", problems)
    assert problems.counts["percept"] == 3  # "c(X)" (not ground), "b(", "d("
    assert len(logged) == 1


def test_messages_in_jason_format() -> None:
    m = parse_message("<mid7,bob,tell,robot,at(1, 2)>")
    assert m is not None
    assert (m.msg_id, m.sender, m.ilf, m.receiver) == ("mid7", "bob", "tell", "robot")
    assert format_term(m.content) == "at(1,2)"
    reply = Message("robot", "bob", "tell", parse_term("X > 3"), "mid8", "mid7")
    assert format_message(reply) == "<mid8->mid7,robot,tell,bob,X > 3>"
    back = parse_message(format_message(reply))
    assert back is not None and back.in_reply_to == "mid7" and back.content == reply.content


def test_bad_messages_are_skipped_by_kind() -> None:
    problems = Problems()
    assert parse_message("<m1,bob,shout,robot,hi>", problems) is None
    assert parse_message("hello", problems) is None
    assert parse_message("<m1,bob,tell,robot,a(>", problems) is None
    assert parse_action("move(", problems) is None
    assert dict(problems.counts) == {
        "performative": 1,
        "message": 1,
        "message content": 1,
        "action": 1,
    }
