"""Operations on intentions that the rules, the internal actions and message handling share:
move a plan past its formula, put an intention back in the queue, and ClrInt — pop finished
plans, giving a subgoal's results to the plan that posted it.
"""

from __future__ import annotations

from agentbox.lang.ast import Deed, DeedKind, Term, Trigger, TriggerOp, TriggerType, Var
from agentbox.semantics.goal_states import goal_finished
from agentbox.semantics.logic import Query
from agentbox.semantics.state import IM, Frames, Intention
from agentbox.semantics.step import CLR_INT, Step
from agentbox.semantics.terms import FRESH, Subst, free_vars, resolve, substitute, unify

__all__ = ["advance", "call_names", "clr_int", "join_values", "proceed", "requeue"]


def advance(im: IM, s: Subst | None = None) -> IM:
    """``im`` past its current formula."""
    return im.with_body(im.body.next if im.body is not None else None, s)


def proceed(step: Step, i: Intention, top: IM) -> None:
    """The intention goes on with ``top`` as its top plan: back in the queue, cleared."""
    requeue(step, i.replace_top(top))


def requeue(step: Step, i: Intention) -> None:
    cleared = clr_int(step, i)
    if cleared is not None:
        step.running += (cleared,)


def clr_int(step: Step, i: Intention) -> Intention | None:
    """ClrInt: pop finished plans off the intention. A finished subgoal gives its results to
    the plan that called it, whose goal formula is then done; a finished ``-!g`` plan stands for
    the goal that failed (the plans above that goal are discarded). None when the whole
    intention is done. Each pop is O(1) (the stack is a persistent chain)."""
    node = i.frames
    if node is not None and node.im.body is not None:  # the usual case: nothing finished
        return i
    q = step.query
    cleared = False
    while node is not None:
        top = node.im
        if top.body is not None:
            break
        node = node.below
        cleared = True
        t = top.trigger
        if t.type is not TriggerType.BELIEF and t.op is not TriggerOp.GOAL_STATE:
            goal_finished(step, t, "achieved", top.subst)  # ^!g[state(achieved)]
        if node is None:
            break
        if t.is_goal and not t.is_addition:
            node = unwind_failure(node, t, q)
            if node is None:
                break
        caller = node.im
        if caller.body is not None:
            node = Frames(
                caller.with_body(caller.body.next, join_values(caller, top, q)), node.below
            )
    if cleared:
        step.fired |= CLR_INT
    if node is None:
        return None
    if not cleared:
        return i
    # an intention that was atomic keeps the atomic slot until SelInt next takes it (Jason)
    return Intention.on(i.iid, node, i.atomic)  # popping adds no atomic plan


def _posts(im: IM, lit: Term, q: Query) -> bool:
    """``im``'s current formula is the goal ``!g`` that unifies with ``lit``."""
    body = im.body
    if body is None:
        return False
    f = body.formula
    return (
        isinstance(f, Deed)
        and f.kind is DeedKind.ACHIEVE
        and unify(resolve(f.term, im.subst, q), lit, {}, q) is not None
    )


def unwind_failure(node: Frames, fail: Trigger, q: Query) -> Frames | None:
    """After a ``-!g`` plan: drop the plans above the failed goal ``g`` and ``g``'s own
    (``node`` is the stack under the ``-!g`` plan; the result what is left)."""
    lit = fail.literal
    if not _posts(node.im, lit, q):
        im = node.im
        below = node.below
        while (
            below is not None
            and not (im.trigger.is_goal and unify(im.trigger.literal, lit, {}, q) is not None)
            and not _posts(below.im, lit, q)
        ):
            im = below.im
            below = below.below
        return below
    return node


def join_values(caller: IM, callee: IM | None, q: Query) -> Subst:
    """Jason's joinRenamedVarsIntoIntentionUnifier: the caller's variables that its goal left
    unbound get the values the subgoal's plan gave them."""
    names = call_names(caller, q)
    if not names or callee is None:
        return caller.subst
    s = dict(caller.subst)
    ret = callee.ret
    changed = False
    for k, name in enumerate(names, 1):
        source_term = ret[k - 1] if ret is not None else Var(f"{FRESH}{k}")
        value = resolve(source_term, callee.subst, q)
        if type(value) is Var and value.name[0] == FRESH:
            continue  # still unbound in the subgoal
        if not value.ground:
            # variables of the subgoal's plan stay free: rename them apart for the caller
            inner = [n for n in free_vars(value) if n not in caller.plan.var_names]
            if inner:
                used = [int(x[1:]) for x in s if x[0] == FRESH and x[1:].isdigit()]
                start = max(used, default=0) + 1
                value = substitute(
                    value, {n: Var(f"{FRESH}{start + j}") for j, n in enumerate(inner)}
                )
        s[name] = value
        changed = True
    return s if changed else caller.subst


_NONE: tuple[str, ...] = ()


def call_names(caller: IM, q: Query) -> tuple[str, ...]:
    """The caller's variables that its current goal left unbound: ``#1``, ``#2``... in the event.

    Computed once per intended means (AchvGl records them as it posts the goal), since the
    goal and the substitution of an intended means never change."""
    names = caller.calls
    if names is not None:
        return names
    names = _NONE
    if caller.body is not None:
        f = caller.body.formula
        if isinstance(f, Deed):
            names = tuple(free_vars(resolve(f.term, caller.subst, q)))
    caller.calls = names
    return names
