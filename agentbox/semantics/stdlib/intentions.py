"""Goals and intentions: ``.drop_*``, ``.succeed_goal``, ``.fail_goal``, ``.fail``, ``.wait``,
``.suspend``/``.resume``, ``.desire``/``.intend``, ``.intention``, ``.current_intention``,
``.stopMAS``.

They change the circumstance of the reasoning step directly (the running queue, the events,
the intentions waiting), as Jason's do on its ``Circumstance``.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from agentbox.lang.ast import (
    CodeTerm,
    ListTerm,
    Number,
    String,
    Struct,
    Term,
    Trigger,
    TriggerType,
    Var,
    atom,
)
from agentbox.semantics.calls import Call
from agentbox.semantics.code import code_terms, resolve_code, substitute_code
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import Query, solve_first
from agentbox.semantics.state import IM, Event, Intention, Waiting
from agentbox.semantics.stdlib.registry import body_action, internal_action
from agentbox.semantics.step import Step
from agentbox.semantics.terms import Subst, free_vars, resolve, substitute, unify

__all__ = ["drop_desire", "drop_intentions_with"]


def _goal_index(i: Intention, goal: Term, q: Query) -> int | None:
    """The lowest intended means of ``i`` for the achievement goal ``goal`` (None: none)."""
    for k, im in enumerate(i.ims):
        t = im.trigger
        if (
            t.type is TriggerType.ACHIEVE
            and t.is_addition
            and unify(goal, t.literal, {}, q) is not None
        ):
            return k
    return None


def _event_is_goal(e: Event, goal: Term, q: Query) -> bool:
    t = e.trigger
    return (
        t.type is TriggerType.ACHIEVE
        and t.is_addition
        and unify(goal, t.literal, {}, q) is not None
    )


def drop_intentions_with(step: Step, goal: Term) -> None:
    """Drop every running, waiting or pending intention that has ``goal``."""
    q = step.query
    step.running = tuple(i for i in step.running if _goal_index(i, goal, q) is None)
    step.waiting = tuple(w for w in step.waiting if _goal_index(w.intention, goal, q) is None)
    step.pending = tuple(p for p in step.pending if _goal_index(p.intention, goal, q) is None)
    step.events = tuple(
        e for e in step.events if e.intention is None or _goal_index(e.intention, goal, q) is None
    )


def drop_desire(step: Step, goal: Term, call: Call | None) -> None:
    """``.drop_desire(G)``: the events for ``+!G`` and the intentions having ``G`` are dropped."""
    q = step.query
    step.events = tuple(e for e in step.events if not _event_is_goal(e, goal, q))
    drop_intentions_with(step, goal)
    if call is not None and _goal_index(call.intention, goal, q) is not None:
        call.done = True


def _one_goal(call: Call) -> Term:
    if len(call.args) != 1:
        raise ReasoningError("ia_failed", "expected one argument, the goal")
    g = call.args[0]
    if type(g) is CodeTerm and isinstance(g.code, Trigger):
        return g.code.literal
    return g


@body_action(".drop_all_intentions")
def drop_all_intentions(call: Call) -> bool:
    """Drop every intention (running, waiting for an action, ``.wait``ing, suspended, waiting
    in an event) except the one running this action, which goes on with its next formula."""
    step = call.step
    step.running = ()
    step.pending = ()
    step.waiting = ()
    step.events = tuple(e for e in step.events if e.intention is None)
    return True


@body_action(".drop_intention", context=False)
def drop_intention(call: Call) -> bool:
    """``.drop_intention(G)``: drop the intentions that have the goal ``G`` (without argument:
    the current intention)."""
    if not call.args:
        call.done = True
        return True
    goal = _one_goal(call)
    drop_intentions_with(call.step, goal)
    if _goal_index(call.intention, goal, call.query) is not None:
        call.done = True
    return True


@body_action(".drop_desire")
def drop_desire_action(call: Call) -> bool:
    """``.drop_desire(G)``: drop the events ``+!G`` and the intentions that have ``G``."""
    drop_desire(call.step, _one_goal(call), call)
    return True


@body_action(".drop_all_desires")
def drop_all_desires(call: Call) -> bool:
    """Drop every goal event and every intention but the current one."""
    step = call.step
    step.events = tuple(e for e in step.events if not e.trigger.is_goal and e.intention is None)
    step.running = ()
    step.pending = ()
    step.waiting = ()
    return True


@body_action(".drop_event")
def drop_event(call: Call) -> bool:
    """``.drop_event(G)``: remove the events ``+!G`` (their intentions, if any, go too)."""
    goal = _one_goal(call)
    q = call.query
    call.step.events = tuple(e for e in call.step.events if not _event_is_goal(e, goal, q))
    return True


@body_action(".drop_all_events")
def drop_all_events(call: Call) -> bool:
    """Remove every event that has no intention waiting on it."""
    call.step.events = tuple(e for e in call.step.events if e.intention is not None)
    return True


@body_action(".succeed_goal")
def succeed_goal(call: Call) -> bool:
    """``.succeed_goal(G)``: ``G`` is taken as achieved wherever it is pursued: its plans (and
    the subgoals above them) are removed and the plan that posted ``G`` goes on past it."""
    from agentbox.semantics.rules import _advance, clr_int

    step = call.step
    goal = _one_goal(call)
    q = call.query

    def succeeded(i: Intention) -> Intention | None:
        k = _goal_index(i, goal, q)
        if k is None:
            return i
        ims = i.ims[:k]
        if not ims:
            return None
        done = Intention(i.iid, (*ims[:-1], _advance(ims[-1])))
        return clr_int(step, done)

    running: list[Intention] = []
    for i in step.running:
        r = succeeded(i)
        if r is not None:
            running.append(r)
    events: list[Event] = []
    for e in step.events:
        if _event_is_goal(e, goal, q):
            if e.intention is not None:
                r = clr_int(step, e.intention.replace_top(_advance(e.intention.top)))
                if r is not None:
                    running.append(r)
            continue
        events.append(e)
    step.running = tuple(running)
    step.events = tuple(events)
    if _goal_index(call.intention, goal, q) is not None:
        r = succeeded(call.intention)
        if r is not None:
            step.running += (r,)
        call.done = True
    return True


@body_action(".fail_goal")
def fail_goal(call: Call) -> bool:
    """``.fail_goal(G)``: the plans pursuing ``G`` fail: the subgoals above ``G`` are removed and
    ``G`` fails as if its plan had failed (``-!G`` with ``error(ia_failed)``)."""
    from agentbox.semantics.rules import generate_goal_deletion

    step = call.step
    goal = _one_goal(call)
    q = call.query
    message = f".fail_goal({call.value(goal)!r})"

    def failed(i: Intention) -> bool:
        k = _goal_index(i, goal, q)
        if k is None:
            return False
        generate_goal_deletion(step, Intention(i.iid, i.ims[: k + 1]), "ia_failed", message)
        return True

    step.running = tuple(i for i in step.running if not failed(i))
    step.waiting = tuple(w for w in step.waiting if not failed(w.intention))
    step.pending = tuple(p for p in step.pending if not failed(p.intention))
    if _goal_index(call.intention, goal, q) is not None:
        failed(call.intention)
        call.done = True
    return True


@body_action(".fail")
def fail(call: Call) -> bool:
    """``.fail``: the current plan fails (``error(ia_failed)`` and, as Jason's, an empty
    ``error_msg``); ``.fail(error(E), ...)`` names the error. In a context it has no answer."""
    if call.im is None:
        return False
    kind = "ia_failed"
    for a in call.args:
        if type(a) is Struct and a.functor == "error" and len(a.args) == 1:
            err = a.args[0]
            kind = getattr(err, "functor", kind)
            break
    raise ReasoningError(kind, "")


@body_action(".wait", context=False)
def wait(call: Call) -> bool:
    """``.wait(Ms)``: the intention waits ``Ms`` milliseconds of the agent's clock (logical by
    default, so runs are reproducible). ``.wait({+e})`` waits for an event unifying with
    ``+e``, ``.wait(Condition)`` until a formula holds; both take an optional timeout, after
    which the ``.wait`` fails (``error(wait_timeout)``), and with a third argument they do not
    fail but bind it to the time waited in milliseconds (see ``rules._wake``)."""
    args = call.args
    if not args or len(args) > 3:
        raise ReasoningError(
            "ia_failed",
            ".wait needs a time, an event or a condition (and a timeout and a variable)",
        )
    first = args[0]
    timeout = 0
    if len(args) > 1:
        t = args[1]
        if type(t) is not Number:
            raise ReasoningError("ia_failed", ".wait's timeout must be a number of milliseconds")
        timeout = int(t.value)
    if type(first) is Number:
        ms = int(first.value)
        call.suspend("wait", call.clock + max(ms, 0))
        return True
    until = call.clock + timeout if timeout else 0
    event = first.as_trigger() if type(first) is CodeTerm else None
    if event is not None:
        call.suspend("event", until, event)
        return True
    answer = solve_first(first, call.subst, call.query)
    if answer is not None:  # it holds already: go on with its bindings
        call.subst = answer
        return True
    call.suspend("condition", until, first)
    return True


@body_action(".suspend", context=False)
def suspend(call: Call) -> bool:
    """``.suspend(G)``: the intentions that have ``G`` wait until ``.resume(G)``; without
    argument, the current intention."""
    step = call.step
    if not call.args:
        call.suspend("suspended", 0, None)
        return True
    goal = _one_goal(call)
    q = call.query
    keep: list[Intention] = []
    for i in step.running:
        if _goal_index(i, goal, q) is not None:
            step.waiting += (Waiting(i, "suspended", 0, goal),)
        else:
            keep.append(i)
    step.running = tuple(keep)
    if _goal_index(call.intention, goal, q) is not None:
        call.suspend("suspended", 0, goal)
    return True


@body_action(".resume")
def resume(call: Call) -> bool:
    """``.resume(G)``: suspended intentions that have ``G`` run again."""
    goal = _one_goal(call)
    step = call.step
    q = call.query
    keep: list[Waiting] = []
    for w in step.waiting:
        if w.reason == "suspended" and _goal_index(w.intention, goal, q) is not None:
            i = w.intention
            if w.key is None:  # suspended by a plain .suspend: it was at that formula
                from agentbox.semantics.rules import _advance

                i = i.replace_top(_advance(i.top))
            step.running += (i,)
        else:
            keep.append(w)
    step.waiting = tuple(keep)
    return True


def _all_intentions(step: Step) -> list[Intention]:
    out = list(step.running)
    out.extend(e.intention for e in step.events if e.intention is not None)
    out.extend(p.intention for p in step.pending)
    out.extend(w.intention for w in step.waiting)
    if step.selected is not None:
        out.append(step.selected)
    return out


def _current(q: Query) -> list[Intention]:
    step = q.step
    return _all_intentions(step) if step is not None else []


@internal_action(".desire")
def desire(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.desire(G)``: ``G`` is a desire — an event ``+!G`` waits, or an intention has ``G``."""
    goal = args[0]
    step = q.step
    if step is None:
        return
    for e in step.events:
        t = e.trigger
        if t.type is TriggerType.ACHIEVE and t.is_addition:
            s1 = unify(goal, t.literal, s, q)
            if s1 is not None:
                yield s1
    yield from intend(args, s, q)


@internal_action(".intend")
def intend(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.intend(G)``: some intention has a plan for the goal ``G``."""
    goal = args[0]
    for i in _current(q):
        for im in i.ims:
            t = im.trigger
            if t.type is TriggerType.ACHIEVE and t.is_addition:
                s1 = unify(goal, t.literal, s, q)
                if s1 is not None:
                    yield s1


@internal_action(".suspended")
def suspended(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.suspended(G, R)``: an intention with the goal ``G`` is set aside for reason ``R``."""
    step = q.step
    if step is None:
        return
    for w in step.waiting:
        for im in w.intention.ims:
            s1 = unify(args[0], im.trigger.literal, s, q)
            if s1 is not None and len(args) > 1:
                s1 = unify(args[1], atom(w.reason), s1, q)
            if s1 is not None:
                yield s1


def _state_of(i: Intention, step: Step) -> Term:
    """The state Jason's ``.intention`` gives ``i``: ``running`` (runnable, or waiting on a
    subgoal's event), ``waiting[action(A)]`` for an action's feedback, ``waiting[reason(R)]``
    for a ``.wait`` or an answer, ``suspended`` after ``.suspend``."""
    for p in step.pending:
        if p.intention.iid == i.iid:
            return Struct("waiting", annots=(Struct("action", (p.action,)),))
    for w in step.waiting:
        if w.intention.iid == i.iid:
            if w.reason == "suspended":
                return atom("suspended")
            return Struct("waiting", annots=(Struct("reason", (atom(w.reason),)),))
    return atom("running")


def _im_term(im: IM, q: Query) -> Term:
    """``im(Label, {Trigger}, {RestOfBody}, [map("Var", Value), ...])`` as Jason describes an
    intended means (``IntendedMeans.getAsTerm``); loops in progress show as the loop itself.

    Trigger and body show the intention's bindings applied, and the variables still free in
    them, or in the values, are made anonymous (``_X``), as Jason makes them in the body: they
    belong to another plan, so they must not bind the asker's. For the same reason the map
    names the variables with strings."""
    rest = tuple(getattr(f, "stmt", f) for f in im.body) if im.body is not None else ()
    trigger = resolve_code(CodeTerm(im.trigger), im.subst, q)
    body = resolve_code(CodeTerm(rest), im.subst, q)
    bindings = tuple(
        Struct("map", (String(name), _anonymous(resolve(Var(name), im.subst, q))))
        for name in sorted(im.subst)
        if name[:1].isupper()
    )
    return Struct(
        "im",
        (
            atom(im.plan.name),
            substitute_code(trigger, _anonymous_names(code_terms(trigger))),
            substitute_code(body, _anonymous_names(code_terms(body))),
            ListTerm(bindings),
        ),
    )


def _anonymous_names(terms: Iterable[Term]) -> dict[str, Term]:
    """A renaming of the free variables of ``terms`` to anonymous ones of similar names."""
    names: list[str] = []
    for t in terms:
        free_vars(t, None, names)
    return {n: Var("_" + n.lstrip("#")) for n in names if n[0] != "_"}


def _anonymous(t: Term) -> Term:
    return t if t.ground else substitute(t, _anonymous_names((t,)))


@internal_action(".intention")
def intention(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.intention(Id, State[, Stack[, current]])``: each intention's number, state and stack
    of intended means from the top down; with ``current``, only the intention running this
    formula (in a context: the one that posted the event being handled)."""
    if not 2 <= len(args) <= 4:
        raise ReasoningError("wrong_arguments", ".intention takes 2 to 4 arguments")
    step = q.step
    if step is None:
        return
    candidates = _all_intentions(step)
    if len(args) == 4 and args[3] == atom("current"):
        current = step.selected
        if current is None and step.event is not None:
            current = step.event.intention
        candidates = [current] if current is not None else []
    seen: set[int] = set()
    for i in candidates:
        if i.iid in seen:
            continue
        seen.add(i.iid)
        s1 = unify(args[0], Number(i.iid), s, q)
        if s1 is not None:
            s1 = unify(args[1], _state_of(i, step), s1, q)
        if s1 is not None and len(args) > 2:
            stack = ListTerm(tuple(_im_term(im, q) for im in reversed(i.ims)))
            s1 = unify(args[2], stack, s1, q)
        if s1 is not None:
            yield s1


@body_action(".current_intention", context=False)
def current_intention(call: Call) -> bool:
    """``.current_intention(intention(Id, Stack))``: the running intention, its identifier and
    its stack of ``im(Label, Trigger)`` from the top down."""
    i = call.intention
    stack = ListTerm(
        tuple(
            Struct("im", (atom(im.plan.name), _trigger_term(im.trigger))) for im in reversed(i.ims)
        )
    )
    return call.bind(0, Struct("intention", (Number(i.iid), stack)))


def _trigger_term(t: Trigger) -> Term:
    return CodeTerm(t)


@body_action(".stopMAS")
def stop_mas(call: Call) -> bool:
    """Stop the whole multi-agent system once this cycle is over."""
    call.step.stopped = True
    return True
