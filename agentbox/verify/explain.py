"""Counterexamples in AgentSpeak terms.

The checker's trace is a path of states; each step is replayed through the system to recover
the reasoning cycle that made it — the environment outcome, the percepts gained and lost, the
event selected and its category, the plan chosen, the intention run, the actions, the belief
changes — and written in the schema of ``agentbox run --trace`` (``docs/traces.md``), with the
world drawn and the property's atoms at each step.
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.printer import format_term
from agentbox.runtime.trace import step_record, trace_document
from agentbox.semantics.beliefs import SOURCE_PERCEPT
from agentbox.semantics.step import Transition
from agentbox.verify.system import AgentSystem, State, Successor
from checker import Trace

__all__ = ["CounterexampleError", "explain", "format_steps"]

_NOTHING_DONE = Transition(0, None, None, None, None, (), (), (), (), (), (), False)


class CounterexampleError(Exception):
    """A trace that is not a path of the system (a bug, or a fingerprint collision)."""


def successor_matching(
    system: AgentSystem, before: State, label: str | None, after: State
) -> Successor:
    """The transition from ``before`` to ``after`` by ``label``, with its reasoning step."""
    for succ in system.expand(before):
        if succ.state == after and (label is None or succ.label == label):
            return succ
    raise CounterexampleError(f"no transition {label} leads to the next state of the trace")


def explain(
    system: AgentSystem,
    trace: Trace,
    *,
    target: str,
    scenario: str | None,
    property_name: str | None = None,
    formula: str | None = None,
    result: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The trace document of a counterexample (or of any path of ``system``)."""
    records = []
    steps = trace.steps
    model = system.model
    for index, step in enumerate(steps):
        state: State = step.state
        if index == 0:
            rec = step_record(0, system.name, 0, _NOTHING_DONE, state.agent, environment=None)
        else:
            before: State = steps[index - 1].state
            succ = successor_matching(system, before, step.label, state)
            gained, lost = _percept_changes(before, succ)
            rec = step_record(
                index,
                system.name,
                index,
                succ.step.transition(),
                state.agent,
                environment=succ.outcome,
                percepts_added=gained,
                percepts_removed=lost,
                feedback=[(str(aid), ok) for aid, ok, _ in before.feedback],
            )
            rec["label"] = succ.label
            rec["category"] = _category(system, succ)
        rec["world"] = model.render(state.world, list(state.agent.beliefs.beliefs()))
        rec["world_summary"] = model.describe(state.world)
        rec["atoms"] = list(step.atoms)
        records.append(rec)
    doc = trace_document(
        "counterexample",
        target,
        [system.name],
        records,
        scenario=scenario,
        loop_start=trace.loop_start,
        result=result,
    )
    doc["property"] = property_name
    doc["formula"] = formula
    doc["loop_label"] = trace.loop_label
    doc["intentions"] = "any" if system.intentions_any else "selection"
    return doc


def _percept_changes(before: State, succ: Successor) -> tuple[list[Any], list[Any]]:
    """Percepts gained and lost, as the runner's traces give them (annotated, sorted)."""
    old = {(b.functor, b.args): b for b in before.agent.beliefs.percepts()}
    new = {(p.functor, p.args): p for p in succ.percepts}
    gained = [p.with_annots((SOURCE_PERCEPT,)) for k, p in new.items() if k not in old]
    lost = [b for k, b in old.items() if k not in new]
    return sorted(gained, key=format_term), sorted(lost, key=format_term)


def _category(system: AgentSystem, succ: Successor) -> str | None:
    event = succ.step.event
    if event is None:
        return None
    return system.categories.of(event.trigger)


def _bare(percept: str) -> str:
    return percept.removesuffix("[source(percept)]")


def format_steps(doc: dict[str, Any], *, world: bool = True) -> str:
    """A counterexample as text, TLC-like: numbered steps, the loop marked. Percepts show as
    what the agent perceives, other belief changes as what it believes and forgets; the world
    is drawn at the start and whenever it changes."""
    lines: list[str] = []
    loop = doc.get("loop_start")
    drawn = None
    for rec in doc["steps"]:
        i = rec["index"]
        head = f"step {i}" if i else "step 0 (initial state)"
        if rec.get("environment"):
            head += f": environment {rec['environment']}"
        if loop is not None and i == loop:
            head += "   <- the loop starts here"
        lines.append(head)
        if rec["percepts_added"] or rec["percepts_removed"]:
            changes = [f"+{_bare(p)}" for p in rec["percepts_added"]] + [
                f"-{_bare(p)}" for p in rec["percepts_removed"]
            ]
            lines.append("  perceives  " + ", ".join(changes))
        if rec.get("event"):
            category = f" [{rec['category']}]" if rec.get("category") else ""
            lines.append(f"  event      {rec['event']}{category}")
        if rec.get("plan"):
            lines.append(f"  plan       {rec['plan']['label']} ({rec['plan']['location']})")
        if rec.get("intention") is not None and rec.get("formula"):
            lines.append(f"  intention  {rec['intention']}: {rec['formula']}")
        for a in rec["actions"]:
            lines.append(f"  action     {a}")
        for b in rec["beliefs_added"]:
            if not b.endswith("[source(percept)]"):
                lines.append(f"  believes   {b}")
        for b in rec["beliefs_removed"]:
            if not b.endswith("[source(percept)]"):
                lines.append(f"  forgets    {b}")
        for f in rec["failures"]:
            lines.append(
                f"  failure    {f['goal']}: {f['message']}"
                + ("; its intention is dropped" if f["dropped"] else "")
            )
        if rec.get("atoms"):
            lines.append("  atoms      " + ", ".join(rec["atoms"]))
        if world and rec.get("world") and rec["world"] != drawn:
            lines.extend("  | " + row.rstrip() for row in rec["world"].splitlines())
            drawn = rec["world"]
    if loop is not None:
        lines.append(f"then back to step {loop}, forever")
    return "\n".join(lines)
