"""StartRC for intentions set aside: ``.wait`` wake-up (time, event, condition, timeout) and
Jason's ``canSleep`` — when nothing can happen before a deadline, the clock may jump to it.
"""

from __future__ import annotations

from agentbox.lang.ast import (
    Deed,
    ListTerm,
    Number,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    atom,
)
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.failure import generate_goal_deletion
from agentbox.semantics.kernel import advance
from agentbox.semantics.logic import solve_first
from agentbox.semantics.program import JAG_AWAKING, JAG_SLEEPING
from agentbox.semantics.state import Event, Intention, Waiting
from agentbox.semantics.step import WAKE, Step
from agentbox.semantics.terms import Subst, resolve, settle, unify
from agentbox.semantics.timers import AT, fire

__all__ = [
    "atomic_blocked",
    "can_sleep",
    "jag_events",
    "jason_can_sleep",
    "sleep_pending",
    "start_cycle",
    "wake",
]


def start_cycle(step: Step, jump: bool = True) -> None:
    """StartRC, for an agent with intentions set aside: wake those whose ``.wait`` is over.

    The clock advances ``config.tick`` per cycle (the caller has done that); when nothing but
    waiting intentions is left and ``jump`` allows it, it jumps to the earliest deadline, so
    that waits cost no cycles and keep their order. (A runner of several agents jumps their
    clocks itself, together, and a real-time runner never jumps: they pass ``jump=False``.)
    """
    if step.waiting:
        if jump and can_sleep(step):
            timed = [w.until for w in step.waiting if w.until > 0]
            if timed and min(timed) > step.clock:
                step.clock = min(timed)
        wake(step)


def wake(step: Step) -> None:
    """Intentions whose ``.wait`` is over go back to the queue: the time has come, the awaited
    event has happened or the condition holds (binding its variables), or the timeout passed
    (an unanswered question then gets the answer ``timeout``; a ``.wait`` for an event or a
    condition fails with ``error(wait_timeout)``, unless it has a third argument, which gets the
    time waited — as it does when the event or the condition comes)."""
    keep: list[Waiting] = []
    woke = False
    q = step.query
    for w in step.waiting:
        i = w.intention
        reason = w.reason
        if reason == AT:  # a timer of .at: its event, when the time has come
            if w.until <= step.clock:
                step.events += (fire(w),)
                woke = True
            else:
                keep.append(w)
            continue
        s: Subst | None = None
        try:
            if reason == "event":
                t: Trigger = w.key
                for e in step.events:
                    et = e.trigger
                    if et.op is t.op and et.type is t.type:
                        s = unify(t.literal, et.literal, i.top.subst, q)
                        if s is not None:
                            break
            elif reason == "condition":
                s = solve_first(w.key, i.top.subst, q)
        except ReasoningError:
            s = None  # as Jason's believes(): an error is no answer
        timed_out = False
        if s is None and w.until > 0 and w.until <= step.clock:
            s = i.top.subst
            timed_out = True
            if reason == "answer":
                f = i.top.body.formula if i.top.body is not None else None
                if isinstance(f, Deed) and type(f.term) is Struct and len(f.term.args) >= 4:
                    # asked of several, the answers received so far (jason/stdlib/send.java)
                    got = getattr(w.key, "got", None)
                    late = ListTerm(got) if got is not None else atom("timeout")
                    s = unify(f.term.args[3], late, s, q) or s
        if s is None:
            keep.append(w)
            continue
        woke = True
        if reason == "event" or reason == "condition":
            wait_args = _wait_args(i)
            if len(wait_args) >= 3:
                s = _bind_elapsed(wait_args, w.until, s, step) or s
            elif timed_out:
                f = i.top.body.formula if i.top.body is not None else None
                generate_goal_deletion(step, i, "wait_timeout", "timeout in .wait", f)
                continue
        step.running += (i.replace_top(advance(i.top, settle(s, q))),)
    if woke:
        step.waiting = tuple(keep)
        step.fired |= WAKE


def _wait_args(i: Intention) -> tuple[Term, ...]:
    """The arguments, as written, of the ``.wait`` an intention is waiting at."""
    body = i.top.body
    f = body.formula if body is not None else None
    if isinstance(f, Deed) and type(f.term) is Struct:
        return f.term.args
    return ()


def _bind_elapsed(args: tuple[Term, ...], until: int, s: Subst, step: Step) -> Subst | None:
    """``.wait(E, Timeout, Elapsed)``: Elapsed is the time waited, in milliseconds."""
    q = step.query
    timeout = resolve(args[1], s, q)
    if type(timeout) is not Number:
        return None
    started = until - int(timeout.value)
    return unify(args[2], Number(step.clock - started), s, q)


def atomic_blocked(step: Step) -> bool:
    """An atomic intention waits (for an action or an answer): nothing else may run."""
    for p in step.pending:
        if p.intention.atomic:
            return True
    return any(w.intention.atomic for w in step.waiting)


def can_sleep(step: Step) -> bool:
    """Jason's canSleep (:func:`jason_can_sleep`), unless the agent has still to announce that
    it falls asleep (:func:`sleep_pending`): that takes one more cycle."""
    return jason_can_sleep(step) and not (step.plans.jag and not step.sleeping)


def sleep_pending(step: Step) -> bool:
    """The agent has plans for ``+jag_sleeping``/``+jag_awaking`` and could sleep, but has not
    announced it yet: its next cycle posts ``+jag_sleeping``, so it is not idle."""
    return step.plans.jag and not step.sleeping and jason_can_sleep(step)


def jag_events(step: Step) -> None:
    """Jason's sleep events (``TransitionSystem.sense``, after the percepts and the mail are
    in, before a message is handled): for an agent with plans for them, ``+jag_sleeping`` when
    it can sleep and has not said so, ``+jag_awaking`` when it cannot and had said it slept;
    each an external event."""
    if not step.plans.jag:
        return
    if jason_can_sleep(step):
        if not step.sleeping:
            step.sleeping = True
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, JAG_SLEEPING)),)
    elif step.sleeping:
        step.sleeping = False
        step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, JAG_AWAKING)),)


def jason_can_sleep(step: Step) -> bool:
    """Jason's canSleep: nothing can happen before a deadline — no messages or action results
    to take, and either an ``[atomic]`` intention waits in ``.wait`` (so nothing else may run)
    or there is no event and no running intention. A pending action keeps the agent awake
    (its result is on the way)."""
    if step.mailbox or step.feedback or step.pending:
        return False
    if not (step.events or step.running):
        return True
    waiting = step.waiting
    return bool(waiting) and any(w.intention.atomic for w in waiting)
