"""Traces: a run (``agentbox run --trace``) or a counterexample (``agentbox check --trace``)
as JSON, in one schema (documented in ``docs/traces.md``).

A trace is a list of steps; each step is one reasoning cycle of one agent, with what the
environment did just before it (its outcome label, the percepts gained and lost, the messages
read, the results of the agent's earlier actions), what the cycle did (rules fired, the event selected and its
behaviour category, the plan chosen with its location, the intention run, the formula
executed, actions, belief changes, messages, printed lines, failures) and, optionally, the
agent's mind afterwards (beliefs, events, intentions). Counterexamples add the property's atoms
at each step and, for a lasso, the step the loop goes back to.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from agentbox.lang.ast import Deed, Struct, Term
from agentbox.lang.printer import format_term, print_body, print_trigger
from agentbox.semantics.selection import category_of
from agentbox.semantics.state import AgentState, Intention, Message
from agentbox.semantics.step import Transition

__all__ = ["FORMAT", "VERSION", "mind", "step_record", "write_trace"]

FORMAT = "agentbox-trace"
VERSION = 1


def _t(t: Term) -> str:
    return format_term(t)


def _formula(f: Any) -> str | None:
    if f is None:
        return None
    if isinstance(f, Deed):
        return print_body((f,))
    stmt = getattr(f, "stmt", None)  # a loop in progress
    if stmt is not None:
        f = stmt
    try:
        return print_body((f,)).split("\n")[0]
    except TypeError:
        return type(f).__name__


def intention_record(i: Intention) -> dict[str, Any]:
    return {
        "id": i.iid,
        "atomic": i.atomic,
        "stack": [
            {
                "trigger": print_trigger(im.trigger),
                "plan": im.plan.name,
                "location": im.plan.location,
                "next": _formula(im.body.formula) if im.body is not None else None,
            }
            for im in reversed(i.ims)
        ],
    }


def mind(state: AgentState) -> dict[str, Any]:
    """The agent's beliefs, events and intentions, as text."""
    beliefs = sorted(_t(b) for b in state.beliefs.beliefs())
    return {
        "beliefs": beliefs,
        "events": [print_trigger(e.trigger) for e in state.events],
        "intentions": [intention_record(i) for i in state.intentions()],
        "clock": state.clock,
    }


def step_record(
    index: int,
    agent: str,
    cycle: int,
    t: Transition,
    state: AgentState | None = None,
    *,
    environment: str | None = None,
    percepts_added: Sequence[Struct] = (),
    percepts_removed: Sequence[Struct] = (),
    feedback: Sequence[tuple[str, bool]] = (),
    received: Sequence[Message] = (),
    with_mind: bool = True,
) -> dict[str, Any]:
    """One step of a trace."""
    plan = t.plan
    event = t.event
    category = None
    if event is not None and state is not None:
        category = category_of(state.beliefs, event.trigger)
    rec: dict[str, Any] = {
        "index": index,
        "agent": agent,
        "cycle": cycle,
        "environment": environment,
        "percepts_added": [_t(p) for p in percepts_added],
        "percepts_removed": [_t(p) for p in percepts_removed],
        "messages_received": [
            {"from": m.sender, "performative": m.ilf, "content": _t(m.content), "id": m.msg_id}
            for m in received
        ],
        "feedback": [{"action": a, "ok": ok} for a, ok in feedback],
        "rules": list(t.rules),
        "event": print_trigger(event.trigger) if event is not None else None,
        "category": category,
        "plan": {"label": plan.name, "location": plan.location} if plan is not None else None,
        "intention": t.intention,
        "formula": _formula(t.formula),
        "actions": [_t(a) for a in t.actions],
        "beliefs_added": [_t(b) for b in t.added],
        "beliefs_removed": [_t(b) for b in t.removed],
        "messages_sent": [
            {"to": m.receiver, "performative": m.ilf, "content": _t(m.content), "id": m.msg_id}
            for m in t.sent
        ],
        "outputs": list(t.outputs),
        "failures": [
            {
                "error": f.kind,
                "message": f.message,
                "location": f.location,
                "goal": f.trigger,
                "dropped": f.dropped,
            }
            for f in t.failures
        ],
    }
    if with_mind and state is not None:
        rec["mind"] = mind(state)
    return rec


def write_trace(path: str | Path, trace: dict[str, Any]) -> None:
    """Write a trace (see :func:`trace_document`) as JSON."""
    Path(path).write_text(json.dumps(trace, indent=1) + "\n", encoding="utf-8")


def trace_document(
    kind: str,
    target: str,
    agents: Sequence[str],
    steps: list[dict[str, Any]],
    *,
    scenario: str | None = None,
    loop_start: int | None = None,
    result: dict[str, Any] | None = None,
    world: list[dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """The whole trace document."""
    doc: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "kind": kind,
        "target": target,
        "scenario": scenario,
        "agents": list(agents),
        "steps": steps,
        "loop_start": loop_start,
    }
    if result is not None:
        doc["result"] = result
    if world is not None:
        doc["world"] = world
    return doc
