"""The Agent API: creating agents, stepping them, reading and changing their minds."""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.lang.ast import Struct, TriggerOp
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.runtime import Agent
from agentbox.semantics.selection import JasonSelection, PrioritySelection
from agentbox.semantics.state import AgentState, Message

COUNTER = """
!start.
+!start <- .print(hi); !count(0).
+!count(N) : N < 3 <- .print(N); !count(N + 1).
+!count(N) <- .print(done).
+hot <- .print(hot).
"""


def run_to_idle(agent: Agent, limit: int = 10_000) -> list[str]:
    out: list[str] = []
    for _ in range(limit):
        if agent.idle:
            return out
        out.extend(agent.step().outputs)
    raise AssertionError("the agent did not become idle")


def test_step_until_idle() -> None:
    agent = Agent.from_source(COUNTER, "api")
    assert (agent.name, agent.idle, agent.cycles) == ("api", False, 0)
    assert run_to_idle(agent) == ["hi", "0", "1", "2", "done"]
    # 9 cycles: +!start is selected and .print(hi) runs in cycle 1; each !count(N) is posted in
    # one cycle, selected (and its .print run) in the next, as in Jason's reasoning cycle.
    assert agent.cycles == 9
    assert agent.idle and not agent.runnable and not agent.stopped


def test_advance_returns_the_working_step() -> None:
    agent = Agent.from_source("!g. +!g <- .print(a); act(1); .print(b).", "ag")
    step = agent.advance()
    assert step.outputs == ("a",)
    step = agent.advance()
    assert [format_term(a) for a in step.actions] == ["act(1)"]
    (pending,) = agent.state.pending
    assert agent.pending_action_id(step.actions[0]) == pending.aid
    with pytest.raises(KeyError):
        agent.pending_action_id(parse_term("other"))  # type: ignore[arg-type]
    # the result comes back with the next cycle; the intention goes on past the action
    step = agent.advance(feedback=[(pending.aid, True, "")])
    assert step.outputs == ("b",)
    assert agent.idle


def test_failed_action_result_fails_the_goal() -> None:
    agent = Agent.from_source("!g. +!g <- act; .print(no). -!g[error(E)] <- .print(E).", "ag")
    step = agent.advance()
    aid = agent.pending_action_id(step.actions[0])
    outputs: list[str] = list(agent.step(feedback=[(aid, False, "blocked")]).outputs)
    outputs += run_to_idle(agent)
    assert outputs == ["action_failed"]


def test_transition_records_the_cycle() -> None:
    agent = Agent.from_source("!g.\n+!g <- +b(1); .print(x).\n", "ag")
    t = agent.step()
    assert t.rules == ("SelEv", "SelAppl", "AddIM", "SelInt", "ExecInt")
    assert t.trigger is not None and format_term(t.trigger.literal) == "g[source(self)]"
    assert t.plan is not None and t.plan.location.endswith(":2")
    assert [format_term(b) for b in t.added] == ["b(1)[source(self)]"]


def test_from_file_with_name_beliefs_goals_and_include_path(tmp_path: Path) -> None:
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "greet.asl").write_text('+!greet(W) <- .print("hello ", W).\n')
    src = tmp_path / "bot.asl"
    src.write_text('{ include("greet.asl") }\n')
    agent = Agent.from_file(src, include_path=[lib], beliefs=["who(ann)"], goals=["greet(bob)"])
    assert agent.name == "bot"
    assert agent.believes("who(ann)")
    assert run_to_idle(agent) == ["hello bob"]
    named = Agent.from_file(src, name="other", include_path=[lib])
    assert named.name == "other" and named.idle


def test_reading_the_mind() -> None:
    agent = Agent.from_source("b(1). b(2). r(X) :- b(X). !g. +!g <- .wait(100).", "ag")
    assert [format_term(b) for b in agent.beliefs] == ["b(1)[source(self)]", "b(2)[source(self)]"]
    assert len(agent.rules) == 1 and len(agent.plans) == 1
    assert [format_term(e.trigger.literal) for e in agent.events][-1] == "g[source(self)]"
    agent.step()  # +b(1) and +b(2) have no plans: discarded; +!g adopted, .wait runs
    state = agent.state
    assert isinstance(state, AgentState)
    assert len(agent.intentions) == 1 and len(state.waiting) == 1
    assert not agent.idle and agent.runnable  # a .wait with a deadline


def test_add_and_remove_beliefs_make_events() -> None:
    agent = Agent.from_source(COUNTER, "api")
    run_to_idle(agent)
    agent.add_belief("hot")
    assert agent.believes("hot") and agent.believes("hot[source(self)]")
    assert not agent.believes("hot[source(percept)]") and not agent.believes("cold")
    assert [format_term(e.trigger.literal) for e in agent.events] == ["hot[source(self)]"]
    assert run_to_idle(agent) == ["hot"]
    agent.add_belief("hot")  # already believed: no event
    assert agent.events == []
    agent.remove_belief("hot")
    assert not agent.believes("hot")
    (removal,) = agent.events
    assert removal.trigger.op is TriggerOp.DEL
    run_to_idle(agent)
    agent.add_belief("hot[source(bob)]")
    assert agent.believes("hot[source(bob)]") and not agent.believes("hot[source(self)]")
    lit = parse_term("t(1)")
    assert isinstance(lit, Struct)
    agent.add_belief(lit)
    assert agent.believes(lit)
    with pytest.raises(ValueError):
        agent.add_belief("X")


def test_post_goal_and_deliver() -> None:
    agent = Agent.from_source(COUNTER, "api")
    run_to_idle(agent)
    agent.post_goal("count(2)")
    assert run_to_idle(agent) == ["2", "done"]
    agent.deliver(Message("bob", "api", "tell", parse_term("hot"), "m1"))
    assert run_to_idle(agent) == ["hot"]
    assert [format_term(b) for b in agent.beliefs] == ["hot[source(bob)]"]
    agent.deliver(Message("bob", "api", "achieve", parse_term("count(7)"), "m2"))
    assert run_to_idle(agent) == ["done"]


def test_setting_the_state_restarts_from_it() -> None:
    agent = Agent.from_source(COUNTER, "api")
    start = agent.state
    first = run_to_idle(agent)
    agent.state = start
    assert run_to_idle(agent) == first


def test_selection_default_and_explicit() -> None:
    assert isinstance(Agent.from_source("!g.", "a").selection, JasonSelection)
    assert isinstance(Agent.from_source("safety(p). !g.", "a").selection, PrioritySelection)
    assert isinstance(
        Agent.from_source("safety(p).", "a", JasonSelection()).selection, JasonSelection
    )
    assert repr(Agent.from_source("!g.", "a")) == "Agent(a, 0 cycles)"


def test_stop_mas_marks_the_agent_stopped() -> None:
    agent = Agent.from_source("!g. +!g <- .stopMAS; .print(never).", "a")
    agent.step()
    assert agent.stopped


def test_the_runner_reads_an_agent_through_public_accessors() -> None:
    """busy / acting / deadlines / clock / config / belief_base: what a runner needs, without
    reaching into the working step."""
    agent = Agent.from_source("!g. +!g <- move; .wait(50); .print(done).", "ag")
    assert agent.busy and not agent.acting and agent.deadlines() == []
    assert agent.config.name == "ag" and agent.config.tick >= 1
    t = agent.step()
    while not t.actions:
        t = agent.step()
    assert agent.acting and agent.busy  # the action's result is not back
    feedback = [(agent.pending_action_id(a), True, "") for a in t.actions]
    agent.clock = 1000
    agent.step(feedback=feedback)
    while not agent.deadlines():
        agent.step()
    assert not agent.acting and not agent.busy and not agent.idle  # only waiting on time
    assert agent.deadlines()[0] > 1000 and agent.runnable
    agent.add_belief("hot")
    assert any(b.functor == "hot" for b in agent.belief_base.beliefs())
