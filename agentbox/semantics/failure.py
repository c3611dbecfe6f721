"""Goal failure as Jason generates it: the ``-!g`` event with its error annotations, found
from the top of the intention down, or the intention dropped when no plan handles it
(``TransitionSystem.generateGoalDeletion``, ``Intention.findEventForFailure``).
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import Deed, Number, String, Struct, Term, Trigger, TriggerOp, atom
from agentbox.lang.order import sorted_annots
from agentbox.lang.printer import print_trigger
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.fork import drop_other_branches, fork_point
from agentbox.semantics.goal_states import goal_finished, goal_state
from agentbox.semantics.literals import loc_of, show
from agentbox.semantics.state import Event, Intention
from agentbox.semantics.step import FAIL, Failure, Step
from agentbox.semantics.terms import resolve, unify

__all__ = [
    "NO_CODE",
    "error_annots",
    "find_event_for_failure",
    "generate_goal_deletion",
    "goal_deletion_from_event",
]


NO_CODE = atom("no_code")


HAS_FAILURE_PLAN = atom("has_failure_plan")


def goal_failed(step: Step, i: Intention, im: Any, handled: bool) -> None:
    """Jason's generateGoalDeletion tells the goal listeners: ``im``'s goal failed; it goes on
    in a failure plan (``executing``), or it and every goal below it are finished."""
    goal_state(step, im.trigger, "failed", None, im.subst)
    if handled:
        goal_state(step, im.trigger, "executing", HAS_FAILURE_PLAN, im.subst)
        return
    goal_finished(step, im.trigger, None, im.subst)
    for other in i.ims:
        if other is not im:
            goal_finished(step, other.trigger, "failed", other.subst)


def error_annots(
    kind: str, message: str, code: Term | None, loc: Any, step: Step
) -> tuple[Term, ...]:
    """Jason's setDefaultFailureAnnots: ``error``, ``error_msg``, ``code``, ``code_src`` and
    ``code_line``, the last three ``no_code`` where there is no formula or no location;
    ``code_src`` names the file as Jason does (``AgentConfig.src``)."""
    return (
        Struct("error", (atom(kind),)),
        Struct("error_msg", (String(message),)),
        Struct("code", (code if code is not None else NO_CODE,)),
        Struct("code_src", (String(step.config.src(loc.file)) if loc is not None else NO_CODE,)),
        Struct("code_line", (Number(loc.line) if loc is not None else NO_CODE,)),
    )


def with_given_annots(
    annots: tuple[Term, ...], extra: tuple[Term, ...], own: tuple[Term, ...]
) -> tuple[Term, ...]:
    """The annotations of an exception (``.fail``'s arguments) with the default ones, as
    Jason's setDefaultFailureAnnots: ``error`` and ``error_msg`` are always added, ``code``,
    ``code_src`` and ``code_line`` only when neither these annotations nor the goal's
    literal already have one of that name."""
    given = {a.functor for a in (*extra, *own) if type(a) is Struct}
    defaults = ("code", "code_src", "code_line")
    kept = (
        a
        for a in annots
        if type(a) is not Struct or a.functor not in defaults or a.functor not in given
    )
    return (*kept, *extra)


def find_event_for_failure(
    step: Step, i: Intention, trigger: Trigger
) -> tuple[Trigger, Intention, int] | None:
    """Jason's findEventForFailure: from the top of the intention down, the first goal that has
    a ``-!g`` plan (by functor and arity); the fail event carries the whole intention. For a
    failure inside a failure plan ``-!g`` the search starts below the plans for ``g`` (the
    plans above ``g``, then ``g``'s own, are skipped)."""
    ims = i.ims
    last = len(ims) - 1  # positions count from the top: 0 is ims[-1], last the bottom
    pos = 0
    t = trigger
    if t.is_goal and not t.is_addition:
        q = step.query
        found = False
        while pos < last and not found:
            pos += 1
            while (
                pos < last and unify(ims[last - pos].trigger.literal, t.literal, {}, q) is not None
            ):
                pos += 1
                found = True
        t = ims[last - pos].trigger
    plans = step.plans
    while not plans.has_candidate(TriggerOp.DEL, t.type, t.literal) and pos < last:
        pos += 1
        t = ims[last - pos].trigger
    if t.is_goal and plans.has_candidate(TriggerOp.DEL, t.type, t.literal):
        return Trigger(TriggerOp.DEL, t.type, t.literal), i, last - pos
    return None


def fork_failure(step: Step, i: Intention, handled_at: int | None) -> bool:
    """A failure in a branch of a fork (``jason/stdlib/fork.java``, ForkIntention): handled at
    or below the plan holding the fork (or not at all), it ends the other branches of a
    ``|&|``; a branch of a ``|||`` just ends, the others go on. True: no failure event."""

    fp = fork_point(i)
    if fp is None:
        return False
    k, join = fp
    if handled_at is not None and handled_at > k:
        return False  # handled inside the branch
    if join.every:
        drop_other_branches(step, join.fid, i.iid)
        return False
    return True


def generate_goal_deletion(
    step: Step,
    i: Intention,
    kind: str,
    message: str,
    formula: Any = None,
    extra: tuple[Term, ...] = (),
    annotate: bool = True,
) -> None:
    """Goal failure: the goal of the failing plan (or the nearest below it that has one) gets a
    ``-!g`` event with ``error``, ``error_msg``, ``code``, ``code_src`` and ``code_line``
    annotations (none when not ``annotate``: ``.fail_goal``); without such a plan the whole
    intention is dropped (Jason warns "No failure event was generated")."""
    im = i.top
    found = find_event_for_failure(step, i, im.trigger)
    ended = fork_failure(step, i, found[2] if found is not None else None)
    if im.trigger.is_goal:
        goal_failed(step, i, im, found is not None)
    code = None
    loc = None
    if isinstance(formula, Deed):
        try:
            code = resolve(formula.term, im.subst, step.query)
        except ReasoningError:  # the formula's own error (``X = math.floor(a)``): not evaluated
            try:
                code = resolve(formula.term, im.subst)
            except ReasoningError:  # its arithmetic is the error (``X = 1 div 0``): as written
                code = formula.term
        loc = formula.loc
    elif formula is not None:
        loc = getattr(formula, "loc", None)
    where = f"{loc.file}:{loc.line}" if loc is not None else None
    # the text for people: Jason's error_msg, or what failed when it has none (.fail)
    shown = message or (f"{show(code)} failed" if code is not None else kind)
    step.fired |= FAIL
    if found is None or ended:
        step.failures += (Failure(kind, shown, where, print_trigger(im.trigger), not ended),)
        return
    fail, intention, _ = found
    lit = fail.literal
    annots = error_annots(kind, message, code, loc, step) if annotate else ()
    if extra and type(lit) is Struct:
        annots = with_given_annots(annots, extra, lit.annots)
    if type(lit) is Struct:
        lit = lit.with_annots(sorted_annots((*lit.annots, *annots)))
    step.failures += (Failure(kind, shown, where, print_trigger(im.trigger), False),)
    step.events += (Event(Trigger(fail.op, fail.type, lit), intention),)


def goal_deletion_from_event(step: Step, e: Event, kind: str, message: str) -> None:
    """A goal with no (applicable) plan fails: Jason's generateGoalDeletionFromEvent."""
    t = e.trigger
    found: tuple[Trigger, Intention | None, int] | None = None
    i = e.intention
    if t.is_goal and t.is_addition and step.plans.has_candidate(TriggerOp.DEL, t.type, t.literal):
        found = (Trigger(TriggerOp.DEL, t.type, t.literal), i, len(i.ims) if i else 0)
    elif i is not None:
        # Jason's Intention.findEventForFailure: after the event's own goal, the goals of the
        # intention that posted it, from its top down (a -!g event starts below g's plans)
        start = t if not t.is_addition else i.top.trigger
        found = find_event_for_failure(step, i, start)
    ended = i is not None and fork_failure(step, i, found[2] if found is not None else None)
    if t.is_goal:  # Jason's generateGoalDeletionFromEvent tells the goal listeners
        goal_state(step, t, "failed")
        if found is not None:
            goal_state(step, t, "executing", HAS_FAILURE_PLAN)
        else:
            goal_finished(step, t, None)
            for other in i.ims if i is not None else ():
                goal_finished(step, other.trigger, "failed", other.subst)
    where = loc_of(t.literal)
    if found is None or ended:
        step.failures += (Failure(kind, message, where, print_trigger(t), not ended),)
        return
    fail, intention, _ = found
    lit = fail.literal
    if type(lit) is Struct:
        lit = lit.with_annots(
            sorted_annots(
                (*lit.annots, *error_annots(kind, message, t.literal, t.literal.loc, step))
            )
        )
    step.failures += (Failure(kind, message, where, print_trigger(t), False),)
    step.events += (Event(Trigger(fail.op, fail.type, lit), intention),)
