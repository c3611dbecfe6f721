"""Counterexamples in AgentSpeak terms.

The checker's trace is a path of states; each step is replayed through the system to recover
the reasoning cycle that made it — the environment outcome, the percepts gained and lost, the
event selected and its category, the plan chosen, the intention run, the actions, the belief
changes — and written in the schema of ``agentbox run --trace`` (``docs/traces.md``), with the
world drawn and the property's atoms at each step.
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import Deed, For, If, Term, Var, While
from agentbox.lang.printer import format_term, print_body
from agentbox.runtime.trace import step_record, trace_document
from agentbox.semantics.beliefs import SOURCE_PERCEPT
from agentbox.semantics.control import ForEach, Loop
from agentbox.semantics.state import AgentState
from agentbox.semantics.step import Step, Transition
from agentbox.semantics.terms import Subst, free_vars, resolve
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
                received=succ.messages,
            )
            rec["label"] = succ.label
            rec["category"] = _category(system, succ)
            rec["unifier"] = _unifier(succ.step)
            rec["formula_bound"] = _bound_formula(before.agent, succ.step)
        _bind_stacks(rec, state.agent)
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
    world_model = getattr(model, "model", None)  # a WorldChecking's world model, if any
    doc["legend"] = dict(getattr(world_model, "legend", ()))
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


_SHOWN = 60  # the longest value of a variable shown in a unifier


def _shown(t: Term) -> str:
    text = format_term(t)
    return text if len(text) <= _SHOWN else text[: _SHOWN - 1] + "…"


def _unifier(step: Step) -> dict[str, str] | None:
    """The bindings of the plan chosen, for the variables of its trigger and context (the
    unifier that made it applicable), as text; None when no plan was chosen."""
    option = step.option
    if option is None:
        return None
    plan = option.plan.plan
    names = free_vars(plan.trigger.literal)
    if plan.context is not None:
        free_vars(plan.context, None, names)
    out: dict[str, str] = {}
    for name in names:
        if name.startswith("_") or name in out or name not in option.subst:
            continue
        value = resolve(option.subst[name], option.subst)
        if type(value) is not Var:
            out[name] = _shown(value)
    return out


def _running_subst(before: AgentState, step: Step) -> Subst | None:
    """The bindings of the plan whose formula the step ran: the plan the step chose when it
    began that plan, otherwise the top of the intention as the step found it."""
    formula = step.formula
    option = step.option
    if option is not None:
        body = option.plan.body
        if body is not None and body.formula is formula:
            return option.subst
    for i in before.intentions():
        if i.iid == step.intention:
            top = i.top
            body = top.body
            # the formula run last may still be at the front (popped when the next one runs)
            for _ in range(2):
                if body is None:
                    break
                if body.formula is formula:
                    return top.subst
                body = body.next
    return None


def _bound(formula: object, subst: Subst) -> str | None:
    """``formula`` with ``subst`` applied, as the first line of its text reads (None for a
    formula with nothing to bind). A loop in progress is shown with the bindings it began
    with: what one iteration binds is not the next one's."""
    if type(formula) is Deed:
        return print_body((Deed(formula.kind, resolve(formula.term, subst), formula.loc),))
    if isinstance(formula, (Loop, ForEach)):
        subst = formula.base
        formula = formula.stmt
    shown: For | While | If
    if type(formula) is For or type(formula) is While:
        shown = type(formula)(resolve(formula.condition, subst), formula.body, formula.loc)
    elif type(formula) is If:
        branches = tuple((resolve(c, subst), b) for c, b in formula.branches)
        shown = If(branches, formula.else_body, formula.loc)
    else:
        return None
    return print_body((shown,)).split("\n")[0]


def _bound_formula(before: AgentState, step: Step) -> str | None:
    """The formula the step ran with its intention's bindings applied (``move(right)``)."""
    formula = step.formula
    if type(formula) is Loop or type(formula) is ForEach:
        return _bound(formula, {})  # a loop in progress carries its bindings
    subst = _running_subst(before, step)
    if subst is None:
        return None
    return _bound(formula, subst)


def _bind_stacks(rec: dict[str, Any], agent: AgentState) -> None:
    """Each intended means of the step's mind with its next formula bound (``next_bound``,
    beside ``next`` as written), so that the viewer shows the intentions as the run has them."""
    mind = rec.get("mind")
    if mind is None:
        return
    for shown, intention in zip(mind["intentions"], agent.intentions(), strict=True):
        for frame, im in zip(shown["stack"], reversed(intention.ims), strict=True):
            if im.body is not None:
                bound = _bound(im.body.formula, im.subst)
                if bound is not None and bound != frame["next"]:
                    frame["next_bound"] = bound


def _bare(percept: str) -> str:
    return percept.removesuffix("[source(percept)]")


def _quiet(rec: dict[str, Any], previous: dict[str, Any]) -> bool:
    """A step that only deliberates: no event, action, belief or percept change, failure,
    message or output, and the environment and the true atoms as in the step before (folded
    in text)."""
    return not (
        rec.get("event")
        or rec["actions"]
        or rec["beliefs_added"]
        or rec["beliefs_removed"]
        or rec["percepts_added"]
        or rec["percepts_removed"]
        or rec.get("messages_received")
        or rec["failures"]
        or rec["messages_sent"]
        or rec["outputs"]
        or rec.get("atoms") != previous.get("atoms")
        or rec.get("environment") != previous.get("environment")
    )


_LINE = 200  # the longest formula shown in a text counterexample

FOLD = 3  # the fewest quiet steps in a row that are folded into one line


def _folds(steps: list[dict[str, Any]], loop: int | None) -> dict[int, int]:
    """Runs of quiet steps to fold: first index -> length (never step 0, the loop's first
    step or the last step)."""
    folds: dict[int, int] = {}
    run: list[int] = []
    for k, rec in enumerate(steps):
        fold = 0 < k < len(steps) - 1 and rec["index"] != loop and _quiet(rec, steps[k - 1])
        if fold:
            run.append(k)
        if not fold or k == len(steps) - 1:
            if len(run) >= FOLD:
                folds[run[0]] = len(run)
            run = []
    return folds


def _self(belief: str) -> str:
    return belief.removesuffix("[source(self)]")


def format_steps(doc: dict[str, Any], *, world: bool = True, fold: bool = True) -> str:
    """A counterexample as text, TLC-like: numbered steps, the loop marked. Each step reads as
    the run: the event with its category, the plan with the unifier that chose it, the formula
    with the intention's bindings applied, the actions and the belief changes (``+b``, ``-b``;
    percepts as what the agent perceives). The world is drawn at the start and whenever it
    changes; with ``fold``, runs of steps that only deliberate become one line (the JSON
    trace keeps every step)."""
    lines: list[str] = []
    loop = doc.get("loop_start")
    drawn = None
    steps = doc["steps"]
    folds = _folds(steps, loop) if fold else {}
    skip_to = 0
    for k, rec in enumerate(steps):
        if k < skip_to:
            continue
        i = rec["index"]
        if k in folds:
            n = folds[k]
            last = steps[k + n - 1]["index"]
            lines.append(f"… {n} reasoning cycles without actions (steps {i}–{last})")
            skip_to = k + n
            continue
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
        for m in rec.get("messages_received", ()):
            lines.append(f"  receives   {m['performative']} {m['content']} from {m['from']}")
        if rec.get("event"):
            category = f" [{rec['category']}]" if rec.get("category") else ""
            unplanned = "" if rec.get("plan") else ", no applicable plan"
            lines.append(f"  event      {rec['event']}{category}{unplanned}")
        if rec.get("plan"):
            plan = f"  plan       {rec['plan']['label']} ({rec['plan']['location']})"
            unifier = rec.get("unifier")
            if unifier:
                plan += " with " + ", ".join(f"{k}={v}" for k, v in unifier.items())
            lines.append(plan)
        if rec.get("intention") is not None and rec.get("formula"):
            formula = rec.get("formula_bound") or rec["formula"]
            if len(formula) > _LINE:  # a loop over a long list, say (the JSON has it whole)
                formula = formula[: _LINE - 1] + "…"
            lines.append(f"  intention  {rec['intention']}: {formula}")
        for a in rec["actions"]:
            lines.append(f"  action     {a}")
        changes = [f"+{_self(b)}" for b in rec["beliefs_added"] if not _percept(b)] + [
            f"-{_self(b)}" for b in rec["beliefs_removed"] if not _percept(b)
        ]
        if changes:
            lines.append("  beliefs    " + ", ".join(changes))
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


def _percept(belief: str) -> bool:
    return belief.endswith("[source(percept)]")
