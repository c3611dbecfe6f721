"""One reasoning cycle as a pure function: a state and its inputs to its successor states.

``cycle`` runs Jason's cycle — sense (StartRC, BUF, ProcMsg), deliberate (SelEv, RelPl,
ApplPl, SelAppl, AddIM) and act (ProcAct, SelInt, ExecInt, ClrInt) — over an immutable
:class:`AgentState`, and returns each successor with the :class:`Transition` that records the
rules fired, the event, plan and intention chosen, the actions emitted, the beliefs added and
removed, the messages sent and the text printed. With a deterministic selection there is one
successor; with :class:`~agentbox.semantics.selection.AllChoices` there is one per choice.

The same function runs agents (:mod:`agentbox.runtime`) and is explored by the checker
(:mod:`agentbox.verify`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from time import perf_counter

from agentbox.lang.ast import Struct
from agentbox.semantics.kernel import requeue
from agentbox.semantics.perception import perceive
from agentbox.semantics.rules import (
    add_im,
    appl_pl,
    exec_int,
    no_applicable_plan,
    proc_act,
    proc_msg,
    rel_pl,
    sel_appl,
    sel_ev,
    sel_int,
)
from agentbox.semantics.selection import JasonSelection, Selection
from agentbox.semantics.state import AgentState, Message
from agentbox.semantics.step import Step, Transition
from agentbox.semantics.wake import can_sleep, jag_events, start_cycle, wake

__all__ = ["JASON", "can_sleep", "cycle", "reason", "reason_timed", "run_cycle", "sense"]

JASON = JasonSelection()


def cycle(
    state: AgentState,
    selection: Selection = JASON,
    percepts: Iterable[Struct] | None = None,
    messages: Sequence[Message] = (),
    feedback: Iterable[tuple[int, bool, str]] = (),
    *,
    jump_clock: bool = True,
) -> list[tuple[Transition, AgentState]]:
    """Every successor of ``state`` after one reasoning cycle.

    ``percepts``: the environment's current percepts (None: do not perceive this cycle);
    ``messages``: newly delivered messages; ``feedback``: results ``(action id, succeeded,
    reason)`` of actions the state had sent; ``jump_clock``: see :func:`reason`.
    """
    step = Step.start(state, tuple(feedback))
    steps = reason(step, selection, percepts, messages, jump_clock=jump_clock)
    return [(s.transition(), s.state()) for s in steps]


def run_cycle(
    state: AgentState,
    selection: Selection = JASON,
    percepts: Iterable[Struct] | None = None,
    messages: Sequence[Message] = (),
    feedback: Iterable[tuple[int, bool, str]] = (),
    *,
    jump_clock: bool = True,
) -> tuple[Transition, AgentState]:
    """The successor under a deterministic selection."""
    (only,) = cycle(state, selection, percepts, messages, feedback, jump_clock=jump_clock)
    return only


def reason(
    step: Step,
    selection: Selection,
    percepts: Iterable[Struct] | None = None,
    messages: Sequence[Message] = (),
    *,
    jump_clock: bool = True,
) -> list[Step]:
    """One reasoning cycle on a working step: the finished steps, one per choice.

    With a deterministic selection the result is ``[step]`` itself, so a runner can keep one
    working step for a whole run (:meth:`Step.next_cycle` between cycles) and build states
    only when it needs them. ``jump_clock=False``: the clock does not jump to the next
    deadline when only waiting intentions are left (the caller keeps the time).
    """
    if percepts is not None or messages or step.waiting or step.mailbox:
        sense(step, percepts, messages, jump_clock)
    else:  # nothing to sense but the time (the usual cycle of a busy agent)
        step.clock += step.config.tick
        if step.plans.jag:
            jag_events(step)
    if selection.first_only:  # one choice each time: deliberate and act on this one step
        if step.events:
            step.event = None
            _deliberate_first(step, selection)
        _act_first(step, selection)
        return [step]
    steps = deliberate(step, selection) if step.events else [step]
    return act(steps, selection)


def reason_timed(
    step: Step,
    selection: Selection,
    percepts: Iterable[Struct] | None,
    messages: Sequence[Message],
    times: list[float],
    *,
    jump_clock: bool = True,
) -> list[Step]:
    """:func:`reason`, adding to ``times`` the seconds spent sensing (clock, percepts,
    messages, woken intentions), deliberating (event and plan selection) and acting
    (an intention's step): the reasoning profile (``agentbox run --profile``)."""
    t0 = perf_counter()
    sense(step, percepts, messages, jump_clock)
    t1 = perf_counter()
    steps = deliberate(step, selection) if step.events else [step]
    t2 = perf_counter()
    done = act(steps, selection)
    t3 = perf_counter()
    times[0] += t1 - t0
    times[1] += t2 - t1
    times[2] += t3 - t2
    return done


def sense(
    step: Step,
    percepts: Iterable[Struct] | None,
    messages: Sequence[Message],
    jump_clock: bool,
) -> None:
    """The sensing part of a cycle: the clock, percepts (BUF), messages, woken intentions."""
    step.clock += step.config.tick
    if messages:  # before the clock may jump: a delivered answer is not past its timeout
        step.mailbox += tuple(messages)
    if step.waiting:
        start_cycle(step, jump_clock)
    if percepts is not None:
        perceive(step, percepts)
    if step.plans.jag:
        jag_events(step)
    if step.mailbox:
        proc_msg(step)
    if step.waiting and (step.events or step.added or step.removed):
        wake(step)


def deliberate(step: Step, selection: Selection) -> list[Step]:
    """SelEv → RelPl → ApplPl → SelAppl → AddIM, for each choice the selection offers (one,
    with a deterministic selection); after an external event nobody handles is discarded,
    the event is selected again (Jason goes back to SelEv within the same cycle)."""
    step.event = None
    if selection.first_only:
        return [_deliberate_first(step, selection)]
    out: list[Step] = []
    todo = sel_ev(step, selection)
    while todo:
        s = todo.pop()
        if s.event is None:
            out.append(s)
            continue
        candidates = rel_pl(s)
        chosen = (
            sel_appl(s, selection, appl_pl(s, candidates, selection.wanted)) if candidates else []
        )
        if not chosen:
            if no_applicable_plan(s, relevant=bool(candidates)):
                s.event = None
                todo.extend(sel_ev(s, selection))
            else:
                out.append(s)
            continue
        for c in chosen:
            add_im(c)
            out.append(c)
    return out


def _deliberate_first(step: Step, selection: Selection) -> Step:
    """:func:`deliberate` under a selection that takes the first of everything (Jason's):
    the same rules on the one step, without the lists of choices."""
    while True:
        sel_ev(step, selection)
        if step.event is None:
            return step
        candidates = rel_pl(step)
        if candidates:
            options = appl_pl(step, candidates, selection.wanted)
            if options:
                sel_appl(step, selection, options)
                add_im(step)
                return step
        if not no_applicable_plan(step, relevant=bool(candidates)):
            return step
        step.event = None


def _act_first(s: Step, selection: Selection) -> None:
    """:func:`act` on one step under a selection that takes the first intention."""
    if s.feedback:
        cleared = proc_act(s)
        if cleared is not None:
            requeue(s, cleared)
    if s.running:
        sel_int(s, selection)
    exec_int(s)


def act(steps: list[Step], selection: Selection) -> list[Step]:
    """ProcAct → SelInt → ExecInt (and ClrInt) on each deliberated step: an action result
    first, then the intention the selection chooses runs one formula."""
    if selection.first_only and len(steps) == 1:  # one step, one choice of intention
        _act_first(steps[0], selection)
        return steps
    out: list[Step] = []
    for s in steps:
        if s.feedback:
            cleared = proc_act(s)
            if cleared is not None:
                requeue(s, cleared)
        if s.running:
            out.extend(sel_int(s, selection))
        else:
            out.append(s)
    for s in out:
        exec_int(s)
    return out
