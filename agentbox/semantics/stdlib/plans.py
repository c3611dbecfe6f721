"""Plans and beliefs at run time: ``.add_plan``, ``.remove_plan``, ``.relevant_plans``,
``.plan_label``, ``.abolish``."""

from __future__ import annotations

from agentbox.lang.ast import CodeTerm, ListTerm, Plan, String, Struct, Term, Trigger, atom
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.stdlib.registry import body_action
from agentbox.semantics.terms import unify

__all__: list[str] = []


def _plans_of(t: Term) -> list[Plan]:
    if type(t) is ListTerm:
        return [p for item in t.items for p in _plans_of(item)]
    if type(t) is CodeTerm and isinstance(t.code, Plan):
        return [t.code]
    if type(t) is String:
        from agentbox.lang.errors import AgentSpeakSyntaxError
        from agentbox.lang.parser import parse_plan

        try:
            return [parse_plan(t.value, "<.add_plan>")]
        except AgentSpeakSyntaxError as e:
            raise ReasoningError("ia_failed", f".add_plan: {e.message}") from None
    from agentbox.lang.printer import format_term

    raise ReasoningError("ia_failed", f".add_plan: {format_term(t)} is not a plan")


@body_action(".add_plan")
def add_plan(call: Call) -> bool:
    """``.add_plan(P)``, ``.add_plan(P, Source, Position)``: add a plan (a plan term, its text,
    or a list of them) at the end of the plan library, or at the beginning with ``begin``."""
    if not call.args:
        raise ReasoningError("ia_failed", ".add_plan needs a plan")
    at_end = not (len(call.args) >= 3 and call.args[2] == atom("begin"))
    step = call.step
    plans = _plans_of(call.args[0])
    for p in plans if at_end else reversed(plans):
        step.plans = step.plans.add(p, at_end)
    return True


@body_action(".remove_plan")
def remove_plan(call: Call) -> bool:
    """``.remove_plan(Label)`` (or a list of labels, or a plan term): remove those plans."""
    if not call.args:
        raise ReasoningError("ia_failed", ".remove_plan needs a plan label")
    step = call.step
    target = call.args[0]
    items = target.items if type(target) is ListTerm else (target,)
    for t in items:
        if type(t) is Struct:
            step.plans = step.plans.remove(t.functor)
        elif type(t) is CodeTerm and isinstance(t.code, Plan) and isinstance(t.code.label, str):
            step.plans = step.plans.remove(t.code.label)
    return True


@body_action(".relevant_plans")
def relevant_plans(call: Call) -> bool:
    """``.relevant_plans({+!g}, L)``: ``L`` is the list of plans (as plan terms) whose trigger
    unifies with ``+!g``; an optional third argument gets their labels."""
    t = call.args[0] if call.args else None
    if not (type(t) is CodeTerm and isinstance(t.code, Trigger)):
        raise ReasoningError("ia_failed", ".relevant_plans needs a trigger term such as {+!g}")
    trig: Trigger = t.code
    found = [
        p
        for p in call.step.plans.candidates(trig.op, trig.type, trig.literal)
        if unify(p.literal, trig.literal, {}, call.query) is not None
    ]
    ok = call.bind(1, ListTerm(tuple(CodeTerm(p.plan) for p in found)))
    if ok and len(call.args) > 2:
        ok = call.bind(2, ListTerm(tuple(atom(p.name) for p in found)))
    return ok


@body_action(".plan_label")
def plan_label(call: Call) -> bool:
    """``.plan_label(P, L)``: ``P`` is the plan (as a plan term) labelled ``L``."""
    label = call.args[1] if len(call.args) > 1 else None
    if type(label) is not Struct:
        raise ReasoningError("ia_failed", ".plan_label needs a label as its second argument")
    p = call.step.plans.by_label(label.functor)
    if p is None:
        return False
    return call.bind(0, CodeTerm(p.plan))


@body_action(".abolish")
def abolish(call: Call) -> bool:
    """``.abolish(b(_))``: remove every belief that unifies with the argument (each removal an
    event ``-b``, as Jason's ``delBel``)."""
    from agentbox.lang.ast import TriggerOp, TriggerType
    from agentbox.semantics.state import Event

    pattern = call.args[0] if call.args else None
    if type(pattern) is not Struct:
        raise ReasoningError("ia_failed", ".abolish needs a literal")
    step = call.step
    bb = step.beliefs
    for item in bb.predicate(pattern.functor, len(pattern.args), pattern.negated, pattern.ns):
        if type(item) is Struct and unify(pattern, item, {}, call.query) is not None:
            bb, removed = bb.remove(item)
            if removed is not None:
                step.removed += (removed,)
                step.events += (Event(Trigger(TriggerOp.DEL, TriggerType.BELIEF, removed)),)
    step.set_beliefs(bb)
    return True
