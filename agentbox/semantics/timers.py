"""Timed events: ``.at("now +2 s", {+!g})`` adds the event ``+!g`` when the agent's clock
reaches the deadline (Jason's ``jason/stdlib/at.java``, which schedules the event on a timer).

A timer is kept with the intentions set aside (``Waiting`` with reason ``at``, the event as its
key and :data:`TIMER` — no intention — as its intention), so the clock's jumps, the runner's
alarms and the end of a run (an agent with a timer is not idle) treat it as a ``.wait``; the
listings of intentions leave it out, as it is none.
"""

from __future__ import annotations

from agentbox.lang.ast import Trigger
from agentbox.semantics.state import Event, Intention, Waiting

__all__ = ["AT", "TIMER", "fire", "is_timer", "schedule"]

AT = "at"  # the reason of a timer's Waiting
TIMER = Intention(-1, ())  # the "intention" of a timer (and of a suspended !!g event): none


def schedule(trigger: Trigger, until: int) -> Waiting:
    """A timer adding the external event ``trigger`` at the time ``until`` (ms)."""
    return Waiting(TIMER, AT, until, Event(trigger, None))


def is_timer(w: Waiting) -> bool:
    return w.reason == AT


def fire(w: Waiting) -> Event:
    """The event a timer adds when its time comes."""
    event: Event = w.key
    return event
