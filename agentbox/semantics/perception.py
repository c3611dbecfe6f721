"""BUF, the belief update function: the environment's percepts become beliefs with
``source(percept)``, and each change an event (Jason's ``Agent.buf``)."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from agentbox.lang.ast import Struct, Trigger, TriggerOp, TriggerType
from agentbox.lang.order import order_key, sorted_annots
from agentbox.semantics.beliefs import SOURCE_PERCEPT, BeliefBase
from agentbox.semantics.state import Event
from agentbox.semantics.step import PERCEIVE, Step

__all__ = ["perceive", "perceives_change"]


def perceive(step: Step, percepts: Iterable[Struct]) -> None:
    """BUF (belief update function): percepts no longer perceived lose their
    ``source(percept)``, new percepts are added with ``source(percept)``; each change is an
    event (``-p[source(percept)]``, ``+p[source(percept)]``) when some plan could handle it.
    (Jason 3 queues the others too and discards them when it selects them, as Jason 2 did not;
    nothing differs but the queue's contents between cycles.)

    Jason visits the old percepts in hash order; agentbox takes them in the standard order of
    terms and the new ones in the order the environment gives, so runs are reproducible.
    """
    bb = step.beliefs
    if bb.sensed is percepts:  # the same percepts as last time (an environment that caches them)
        return
    if isinstance(percepts, tuple):
        # the update is a function of the base and the percepts: a base remembers the updates
        # it has had (the checker perceives the same percepts from the same beliefs often)
        known = bb.perceived.get(percepts) if bb.perceived is not None else None
        if known is None:
            known = _updated(bb, percepts)
            if bb.perceived is None:
                bb.perceived = {}
            bb.perceived[percepts] = known
            known[0].sensed = percepts
    else:
        known = _updated(bb, percepts)
    after, removed, added = known
    if after is bb:
        return
    for r in removed:
        step.removed += (r,)
        if step.plans.has_candidate(TriggerOp.DEL, TriggerType.BELIEF, r):
            step.events += (Event(Trigger(TriggerOp.DEL, TriggerType.BELIEF, r)),)
    for a in added:
        step.added += (a,)
        if step.plans.has_candidate(TriggerOp.ADD, TriggerType.BELIEF, a):
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, a)),)
    step.set_beliefs(after)
    step.fired |= PERCEIVE


def perceives_change(bb: BeliefBase, percepts: Iterable[Struct]) -> bool:
    """Whether BUF would change the base ``bb`` on ``percepts`` (a belief added or removed):
    while it would not, a runner may leave an agent with nothing else to do asleep."""
    if bb.sensed is percepts:
        return False
    if isinstance(percepts, tuple) and bb.perceived is not None:
        known = bb.perceived.get(percepts)
        if known is not None:
            return known[0] is not bb
    return _updated(bb, percepts)[0] is not bb


def _updated(
    bb: BeliefBase, percepts: Iterable[Struct]
) -> tuple[BeliefBase, list[Struct], list[Struct]]:
    """The base after perceiving ``percepts``, and the literals it removed and added."""
    wanted: dict[tuple[Any, ...], Struct] = {}
    for p in percepts:
        wanted.setdefault((p.functor, p.args, p.negated, p.ns), p)
    vanished = [
        old
        for old in bb.percepts()
        if wanted.pop((old.functor, old.args, old.negated, old.ns), None) is None
    ]
    if len(vanished) > 1:
        vanished.sort(key=order_key)
    gone = [old.with_annots((SOURCE_PERCEPT,)) for old in vanished]
    new = [
        p
        if SOURCE_PERCEPT in p.annots
        else p.with_annots(sorted_annots((*p.annots, SOURCE_PERCEPT)))
        for p in wanted.values()
    ]
    if not gone and not new:
        return bb, [], []
    return bb.perceive(gone, new)
