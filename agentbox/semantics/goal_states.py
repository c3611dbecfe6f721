"""Goal meta events: ``^!g[state(S)[reason(R)]]`` as a goal ``g`` changes state (Jason 3's
``GoalListenerForMetaEvents``, driven by ``TransitionSystem``, ``Circumstance`` listeners and
``.suspend``/``.resume``).

The states: ``pending`` (the goal's event is posted), ``executing`` (a plan is adopted for it),
``waiting`` (its intention waits: ``.wait``), ``suspended``/``resumed`` (``.suspend``,
``.resume``), ``achieved`` (its plan finished), ``failed`` (its plan failed), ``dropped``, and
``finished`` after achieved, failed or dropped. A meta event is made only when some plan
could handle it (Jason's ``hasCandidatePlan``), and goes into the event queue after the meta
events already there but before any other event (``Circumstance.insertMetaEvent``), so a
program without ``^!`` plans pays a dictionary lookup per finished goal and nothing more.
"""

from __future__ import annotations

from agentbox.lang.ast import String, Struct, Term, Trigger, TriggerOp, TriggerType, atom
from agentbox.lang.order import sorted_annots
from agentbox.semantics.state import Event
from agentbox.semantics.step import Step
from agentbox.semantics.terms import Subst, resolve

__all__ = ["goal_finished", "goal_state"]

_EMPTY_REASON = String("")


def goal_state(
    step: Step,
    trigger: Trigger,
    state: str,
    reason: Term | None = None,
    subst: Subst | None = None,
) -> None:
    """The goal of ``trigger`` (a goal's event, instantiated by ``subst``) is now in ``state``:
    the meta event ``^!g[state(state)[reason(R)]]`` when a plan could handle it."""
    if not step.plans.meta:  # no ``^!`` plan at all (the usual case): nothing to look up
        return
    if trigger.type is TriggerType.BELIEF or trigger.op is TriggerOp.GOAL_STATE:
        return
    literal = trigger.literal
    plans = step.plans
    if not plans.has_candidate(TriggerOp.GOAL_STATE, trigger.type, literal):
        return
    if subst:
        literal = resolve(literal, subst, step.query)
    if type(literal) is not Struct:
        return
    annot = Struct(
        "state",
        (atom(state),),
        (Struct("reason", (reason if reason is not None else _EMPTY_REASON,)),),
    )
    lit = literal.with_annots(sorted_annots((*literal.annots, annot)))
    event = Event(Trigger(TriggerOp.GOAL_STATE, trigger.type, lit), None)
    events = step.events
    pos = 0
    while pos < len(events) and events[pos].trigger.op is TriggerOp.GOAL_STATE:
        pos += 1
    step.events = (*events[:pos], event, *events[pos:])


def goal_finished(
    step: Step, trigger: Trigger, result: str | None, subst: Subst | None = None
) -> None:
    """Jason's ``goalFinished``: ``result`` (achieved, failed, dropped; None: none), then
    ``finished``."""
    if not step.plans.meta:
        return
    if result is not None:
        goal_state(step, trigger, result, None, subst)
    goal_state(step, trigger, "finished", None, subst)
