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
    Plan,
    String,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    Var,
    atom,
)
from agentbox.lang.order import sorted_annots
from agentbox.lang.printer import format_term, jason_text
from agentbox.semantics.calls import Call
from agentbox.semantics.code import code_terms
from agentbox.semantics.errors import IA_FAILED, INTERNAL_ACTION, WRONG_ARGUMENTS, ReasoningError
from agentbox.semantics.failure import generate_goal_deletion
from agentbox.semantics.goal_states import goal_finished, goal_state
from agentbox.semantics.kernel import advance, clr_int
from agentbox.semantics.literals import name_anonymous
from agentbox.semantics.logic import Query, solve_first
from agentbox.semantics.registry import body_action, internal_action
from agentbox.semantics.state import IM, Event, Intention, Waiting
from agentbox.semantics.step import Step
from agentbox.semantics.terms import (
    Subst,
    free_vars,
    resolve,
    resolve_code,
    substitute,
    substitute_code,
    unify,
)
from agentbox.semantics.timers import TIMER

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


def _topmost_goal(i: Intention, goal: Term, s: Subst, q: Query) -> Subst | None:
    """``s`` unified with the topmost achievement goal of ``i`` that unifies with ``goal``, as
    Jason's ``Intention.hasTrigger`` finds it (None: ``i`` has no such goal)."""
    for im in reversed(i.ims):
        t = im.trigger
        if t.type is TriggerType.ACHIEVE and t.is_addition:
            s1 = unify(goal, t.literal, s, q)
            if s1 is not None:
                return s1
    return None


def _suspended_event(w: Waiting) -> Event | None:
    """The event set aside by ``.suspend`` in ``w`` (None: ``w`` holds no event)."""
    return w.key if w.reason == "suspended" and type(w.key) is Event else None


def shown_id(i: Intention) -> int:
    """The identifier the agent sees for ``i``: Jason numbers intentions from 1, agentbox from
    0 (the smallest number free, so that states stay canonical; see docs/semantics.md)."""
    return i.iid + 1


_ACT = atom("act")
_SUSPEND_IA = atom("suspend_ia")
_WAITING_ASK = atom("waiting_ask")


def suspended_reason(w: Waiting, q: Query) -> Term:
    """Why ``w``'s intention is set aside, as Jason's ``Intention.getSuspendedReason``: a
    ``.wait`` gives ``wait(Id)`` annotated with what it waits for (``time(Ms)``, the event's
    literal or the condition: jason/stdlib/wait.java), a question ``waiting_ask``, ``.suspend``
    ``suspend_ia`` — except for an intention that was already waiting, which keeps its reason
    (suspend.java leaves the pending intentions' reasons as they are)."""
    reason = w.reason
    if reason == "suspended":
        inner = w.key
        return suspended_reason(inner, q) if type(inner) is Waiting else _SUSPEND_IA
    if reason == "answer":
        return _WAITING_ASK
    i = w.intention
    what: Term | None = None
    if reason == "event" and type(w.key) is Trigger:
        what = resolve(w.key.literal, i.top.subst, q)
    elif reason == "condition" and isinstance(w.key, Term):
        what = resolve(w.key, i.top.subst, q)
    else:
        args = i.top.body.formula.term.args if _at_wait(i) else ()  # type: ignore[union-attr]
        ms = resolve(args[0], i.top.subst, q) if args else None
        if type(ms) is Number:
            what = Struct("time", (Number(int(ms.value)),))
    return Struct("wait", (Number(shown_id(i)),), (what,) if what is not None else ())


def _at_wait(i: Intention) -> bool:
    """Whether ``i``'s current formula is a call of ``.wait``."""
    body = i.top.body
    f = body.formula if body is not None else None
    term = getattr(f, "term", None)
    return type(term) is Struct and term.functor == ".wait"


def drop_intentions_with(step: Step, goal: Term) -> None:
    """Drop every running, waiting or pending intention that has ``goal``."""
    q = step.query
    step.running = tuple(i for i in step.running if _goal_index(i, goal, q) is None)
    step.waiting = tuple(w for w in step.waiting if _goal_index(w.intention, goal, q) is None)
    step.pending = tuple(p for p in step.pending if _goal_index(p.intention, goal, q) is None)
    step.events = tuple(
        e for e in step.events if e.intention is None or _goal_index(e.intention, goal, q) is None
    )


def _drop_goal_events(step: Step, goal: Term) -> None:
    """Remove the events ``+!goal``, also those set aside by ``.suspend`` (Jason's
    ``drop_desire.dropEvt``: E and PE)."""
    q = step.query
    step.events = tuple(e for e in step.events if not _event_is_goal(e, goal, q))
    step.waiting = tuple(
        w
        for w in step.waiting
        if (e := _suspended_event(w)) is None or not _event_is_goal(e, goal, q)
    )


def drop_desire(step: Step, goal: Term, call: Call | None) -> None:
    """``.drop_desire(G)``: the events for ``+!G`` and the intentions having ``G`` are dropped."""
    q = step.query
    _drop_goal_events(step, goal)
    drop_intentions_with(step, goal)
    if call is not None and _goal_index(call.intention, goal, q) is not None:
        call.done = True


def _one_goal(call: Call) -> Term:
    if len(call.args) != 1:
        raise ReasoningError(WRONG_ARGUMENTS, "expected one argument, the goal")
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
    _drop_goal_events(call.step, _one_goal(call))
    return True


@body_action(".drop_all_events")
def drop_all_events(call: Call) -> bool:
    """Remove every event that has no intention waiting on it."""
    call.step.events = tuple(e for e in call.step.events if e.intention is not None)
    return True


@body_action(".succeed_goal")
def succeed_goal(call: Call) -> bool:
    """``.succeed_goal(G)``: ``G`` is taken as achieved wherever it is pursued: its plans (and
    the subgoals above them) are removed and the plan that posted ``G`` goes on past it. As in
    Jason's ``succeed_goal``, this holds for the intentions in events, running, waiting for an
    action, a ``.wait``, an answer or a ``.resume`` (those go back to the queue) and the current
    one; an event ``+!G`` not yet handled is removed (its intention goes on past ``!G``)."""
    step = call.step
    goal = _one_goal(call)
    q = call.query

    def succeeded(i: Intention) -> Intention | None:
        """``i`` with its caller past ``!G`` (None: nothing is left of it)."""
        k = _goal_index(i, goal, q)
        assert k is not None
        done = i.ims[k]
        goal_finished(step, done.trigger, "achieved", done.subst)
        ims = i.ims[:k]
        if not ims:
            return None
        return clr_int(step, Intention(i.iid, (*ims[:-1], advance(ims[-1]))))

    def past_event(i: Intention) -> Intention | None:
        """``i``, which posted ``!G``, past it."""
        return clr_int(step, i.replace_top(advance(i.top)))

    resumed: list[Intention | None] = []
    events: list[Event] = []
    original = step.events
    step.events = ()  # gets the meta events ^!G[state(achieved)] made meanwhile
    for e in original:
        ei = e.intention
        if ei is not None and _goal_index(ei, goal, q) is not None:
            resumed.append(succeeded(ei))
        elif _event_is_goal(e, goal, q):
            goal_finished(step, e.trigger, "achieved")
            if ei is not None:
                resumed.append(past_event(ei))
        else:
            events.append(e)
    running: list[Intention | None] = [
        succeeded(i) if _goal_index(i, goal, q) is not None else i for i in step.running
    ]
    pending = []
    for p in step.pending:
        if _goal_index(p.intention, goal, q) is not None:
            resumed.append(succeeded(p.intention))
        else:
            pending.append(p)
    waiting = []
    for w in step.waiting:
        se = _suspended_event(w)
        if _goal_index(w.intention, goal, q) is not None:
            resumed.append(succeeded(w.intention))
        elif se is not None and _event_is_goal(se, goal, q):
            resumed.append(past_event(w.intention))
        else:
            waiting.append(w)
    step.events = (*step.events, *events)
    step.running = tuple(i for i in (*running, *resumed) if i is not None)
    step.pending = tuple(pending)
    step.waiting = tuple(waiting)
    if _goal_index(call.intention, goal, q) is not None:
        r = succeeded(call.intention)
        if r is not None:
            step.running += (r,)
        call.done = True
    return True


_DROP_BY_FAIL_GOAL = atom("drop_by_fail_goal")


@body_action(".fail_goal")
def fail_goal(call: Call) -> bool:
    """``.fail_goal(G)``: the plans pursuing ``G`` fail: the subgoals above ``G`` are removed and
    ``G`` fails as if its plan had failed, wherever it is pursued (as ``.succeed_goal``); an
    event ``+!G`` not yet handled becomes ``-!G`` (Jason's ``fail_goal.dropInEvent``). As in
    Jason the ``-!G`` event has no ``error`` annotations (``addAnnotsToFailEvent`` adds none)."""

    step = call.step
    goal = _one_goal(call)
    q = call.query
    message = f".fail_goal({format_term(call.value(goal))})"

    def failed(i: Intention) -> bool:
        k = _goal_index(i, goal, q)
        if k is None:
            return False
        generate_goal_deletion(
            step, Intention(i.iid, i.ims[: k + 1]), IA_FAILED, message, annotate=False
        )
        return True

    def failure_event(e: Event) -> Event:
        """The event ``+!G`` turned into ``-!G`` (as it is: Jason's dropInEvent only changes
        the trigger's operator)."""
        return Event(Trigger(TriggerOp.DEL, TriggerType.ACHIEVE, e.trigger.literal), e.intention)

    # Jason's order: the events, the running intentions, the current one, PA, PI
    events = list(step.events)
    step.events = ()
    kept: list[Event] = []
    for e in events:
        if e.intention is not None and failed(e.intention):
            continue
        if _event_is_goal(e, goal, q):
            goal_state(step, e.trigger, "failed", _DROP_BY_FAIL_GOAL)
            kept.append(failure_event(e))
        else:
            kept.append(e)
    step.events = (*kept, *step.events)
    step.running = tuple(i for i in step.running if not failed(i))
    if _goal_index(call.intention, goal, q) is not None:
        failed(call.intention)
        call.done = True
    step.pending = tuple(p for p in step.pending if not failed(p.intention))
    waiting = []
    for w in step.waiting:
        if failed(w.intention):
            continue
        se = _suspended_event(w)
        if se is not None and _event_is_goal(se, goal, q):
            w = Waiting(w.intention, w.reason, w.until, failure_event(se))
        waiting.append(w)
    step.waiting = tuple(waiting)
    return True


@body_action(".fail")
def fail(call: Call) -> bool:
    """``.fail``: the current plan fails. Without arguments the action answers false
    (``error(ia_failed)``, an empty ``error_msg``); with arguments it throws, as Jason's
    ``fail.java``: ``error(internal_action)``, the message of an ``error_msg(M)`` argument
    (default "fail"), and every other argument an annotation of the failure event too (an
    ``error(E)`` argument is one more ``error`` annotation). In a context it has no answer."""
    if call.im is None or not call.args:
        return False
    message = "fail"
    extra: list[Term] = []
    given_msg = False
    for a in call.args:
        if not given_msg and type(a) is Struct and a.functor == "error_msg" and a.args:
            m = a.args[0]
            message = m.value if type(m) is String else jason_text(m)
            given_msg = True
        else:
            extra.append(a)
    raise ReasoningError(INTERNAL_ACTION, message, tuple(extra))


@body_action(".wait", context=False)
def wait(call: Call) -> bool:
    """``.wait(Ms)``: the intention waits ``Ms`` milliseconds of the agent's clock (logical by
    default, so runs are reproducible). ``.wait({+e})`` waits for an event unifying with
    ``+e``, ``.wait(Condition)`` until a formula holds; both take an optional timeout, after
    which the ``.wait`` fails (``error(wait_timeout)``), and with a third argument they do not
    fail but bind it to the time waited in milliseconds (see ``wake.wake``)."""
    args = call.args
    if not args or len(args) > 3:
        raise ReasoningError(
            WRONG_ARGUMENTS,
            ".wait needs a time, an event or a condition (and a timeout and a variable)",
        )
    first = args[0]
    timeout = 0
    if len(args) > 1:
        t = args[1]
        if type(t) is not Number:
            raise ReasoningError(
                INTERNAL_ACTION, ".wait's timeout must be a number of milliseconds"
            )
        timeout = int(t.value)
    if type(first) is Number:
        ms = int(first.value)
        call.suspend("wait", call.clock + max(ms, 0))
        if call.im is not None:  # ^!g[state(waiting)] (Jason's intentionWaiting)
            goal_state(call.step, call.im.trigger, "waiting", None, call.im.subst)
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


# the waits that .suspend(G) sets aside (an intention waiting for an answer is not suspended:
# the answer would be lost; in Jason the answer resumes it, suspended or not)
_SUSPENDABLE = frozenset({"wait", "event", "condition"})


class _FirstMatch:
    """Jason's ``Intention.hasTrigger(g, un)`` as ``.suspend`` and ``.resume`` call it: with the
    internal action's own unifier, so the first intention (or event) that has the goal binds
    its variables — anonymous ones too, as Jason's ``_`` is a variable — and the later ones
    must have the same goal: ``.resume(g(_))`` resumes the intentions of one ``g(N)``, and
    ``.resume(g(X))`` binds ``X``. The goal's variables are renamed apart from the other
    intentions' (canonical ``#k`` names are shared by unrelated intentions)."""

    __slots__ = ("b", "goal", "names", "q", "renamed")

    def __init__(self, goal: Term, q: Query) -> None:
        back: dict[str, Term] = {}
        named = name_anonymous(goal, back)
        names = free_vars(named)
        self.renamed = q.fresh(names)
        self.goal = substitute(named, self.renamed)
        self.names = [n for n in names if n not in back]  # the caller's own variables
        self.q = q
        self.b: Subst = {}

    def literal(self, lit: Term) -> bool:
        """The goal unifies with ``lit`` (an achievement goal's literal); if so its variables
        keep the values found (those that are ground: the rest of ``lit`` is another plan's)."""
        b1 = unify(self.goal, lit, self.b, self.q)
        if b1 is None:
            return False
        for v in self.renamed.values():
            name = v.name  # type: ignore[attr-defined]
            if name not in self.b:
                value = resolve(v, b1, self.q)
                if value.ground:
                    self.b[name] = value
        return True

    def event(self, e: Event) -> bool:
        t = e.trigger
        return t.type is TriggerType.ACHIEVE and t.is_addition and self.literal(t.literal)

    def intention(self, i: Intention) -> bool:
        """``i`` has the goal: its intended means from the top down (``hasTrigger``)."""
        for im in reversed(i.ims):
            t = im.trigger
            if t.type is TriggerType.ACHIEVE and t.is_addition and self.literal(t.literal):
                return True
        return False

    def bind(self, call: Call) -> None:
        """The caller's variables get the values the matches gave them."""
        s = call.subst
        for name in self.names:
            value = self.b.get(self.renamed[name].name)  # type: ignore[attr-defined]
            if value is not None:
                s1 = unify(Var(name), value, s, self.q)
                if s1 is not None:
                    s = s1
        call.subst = s


@body_action(".suspend", context=False)
def suspend(call: Call) -> bool:
    """``.suspend(G)``: the intentions that have ``G`` wait until ``.resume(G)``; without
    argument, the current intention. As Jason's ``suspend``: running intentions, those in a
    ``.wait`` (resumed, they wait again for what is left of it), those in an event (the event
    waits too) and the current one, which goes on past its ``.suspend`` when resumed; the
    first one found binds ``G``'s variables (:class:`_FirstMatch`), in Jason's order: waiting,
    running, the current one, events. Intentions waiting for an action's result or an answer
    are not suspended (see docs/stdlib.md)."""
    step = call.step
    if not call.args:
        call.suspend("suspended", 0, None)
        return True
    goal = _one_goal(call)
    q = call.query
    m = _FirstMatch(goal, q)
    waiting = [
        Waiting(w.intention, "suspended", 0, w)
        if w.reason in _SUSPENDABLE and w.intention is not TIMER and m.intention(w.intention)
        else w
        for w in step.waiting
    ]
    keep: list[Intention] = []
    for i in step.running:
        if m.intention(i):
            waiting.append(Waiting(i, "suspended", 0, goal))
        else:
            keep.append(i)
    step.running = tuple(keep)
    current = call.intention is not None and m.intention(call.intention)
    events: list[Event] = []
    for e in step.events:
        ei = e.intention
        if ei is not None and (m.event(e) or m.intention(ei)):
            waiting.append(Waiting(ei, "suspended", 0, e))
        elif ei is None and m.event(e):  # !!G not yet handled: it waits too
            waiting.append(Waiting(TIMER, "suspended", 0, e))
        else:
            events.append(e)
    step.events = tuple(events)
    for w in waiting:
        if w.intention is TIMER and type(w.key) is Event and w.key.trigger.is_goal:
            goal_state(step, w.key.trigger, "suspended")
    step.waiting = tuple(waiting)
    m.bind(call)
    goal = resolve(goal, call.subst, q)
    for w in waiting:  # ^!g[state(suspended)] for the goal in each intention set aside
        if w.reason == "suspended" and (w.key is goal or type(w.key) is Waiting):
            _goal_state_of(step, w.intention, goal, "suspended")
    if current:
        _goal_state_of(step, call.intention, goal, "suspended")
        call.suspend("suspended", 0, None)  # resumed past this .suspend
    return True


def _goal_state_of(step: Step, i: Intention, goal: Term, state: str) -> None:
    """The meta event of ``state`` for the intended means of ``goal`` in ``i``."""
    k = _goal_index(i, goal, step.query)
    if k is not None:
        im = i.ims[k]
        goal_state(step, im.trigger, state, None, im.subst)


@body_action(".resume")
def resume(call: Call) -> bool:
    """``.resume(G)``: suspended intentions that have ``G`` go on: back to the queue, to what
    they were waiting for, or their event back to the queue of events. As Jason's, the
    suspended intentions are looked at first, then the suspended events, and the first one
    found binds ``G``'s variables (:class:`_FirstMatch`)."""
    goal = _one_goal(call)
    step = call.step
    q = call.query
    m = _FirstMatch(goal, q)
    chosen: set[int] = set()
    for k, w in enumerate(step.waiting):  # Jason's PI
        if w.reason == "suspended" and _suspended_event(w) is None and m.intention(w.intention):
            chosen.add(k)
    for k, w in enumerate(step.waiting):  # Jason's PE
        e = _suspended_event(w)
        if e is not None and (
            m.event(e) or (w.intention is not TIMER and m.intention(w.intention))
        ):
            chosen.add(k)
    m.bind(call)
    keep: list[Waiting] = []
    for k, w in enumerate(step.waiting):
        if k not in chosen:
            keep.append(w)
            continue
        e = _suspended_event(w)
        i = w.intention
        key = w.key
        if i is TIMER and e is not None:  # a suspended !!G event
            goal_state(step, e.trigger, "resumed")
        else:
            _goal_state_of(step, i, resolve(goal, call.subst, q), "resumed")
        if key is None:  # suspended at its own .suspend: it goes on past it
            step.running += (i.replace_top(advance(i.top)),)
        elif e is not None:
            step.events += (e,)
        elif type(key) is Waiting:  # it was waiting: it waits again, unless its time is over
            if key.reason == "wait" and 0 < key.until <= step.clock:
                step.running += (i.replace_top(advance(i.top)),)
            else:
                keep.append(key)
        else:
            step.running += (i,)
    step.waiting = tuple(keep)
    return True


def _all_intentions(step: Step) -> list[Intention]:
    """Every intention, once, in the order of Jason's ``Circumstance.getAllIntentions``: that
    of the event being handled, the selected one, those in events, waiting for an action,
    waiting otherwise, running."""
    live = [step.selected] if step.selected is not None else []
    live.extend(e.intention for e in step.events if e.intention is not None)
    live.extend(p.intention for p in step.pending)
    live.extend(w.intention for w in step.waiting if w.intention is not TIMER)
    live.extend(step.running)
    event_i = step.event.intention if step.event is not None else None
    if event_i is not None:  # its current version, if it already has the plan for the event
        live.insert(0, next((i for i in live if i.iid == event_i.iid), event_i))
    out: list[Intention] = []
    seen: set[int] = set()
    for i in live:
        if i.iid not in seen:
            seen.add(i.iid)
            out.append(i)
    return out


def _current(q: Query) -> list[Intention]:
    step = q.step
    return _all_intentions(step) if step is not None else []


@internal_action(".desire")
def desire(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.desire(G[, I])``: ``G`` is a desire — the event being handled, an event waiting or
    one set aside by ``.suspend`` is ``+!G``, or an intention (suspended ones too) has ``G``
    (Jason's ``desire.allDesires``); ``I``: the intention's number (an event without an
    intention answers whatever ``I`` is, as Jason's ``testEvent``)."""
    if not 1 <= len(args) <= 2:
        raise ReasoningError(WRONG_ARGUMENTS, ".desire takes one or two arguments")
    goal = args[0]
    ident = args[1] if len(args) == 2 else None
    step = q.step
    if step is None:
        return
    events = list(step.events)
    if step.event is not None:
        events.insert(0, step.event)
    # and the events set aside by .suspend (Jason's pending events)
    events.extend(w.key for w in step.waiting if _suspended_event(w) is not None)
    for e in events:
        t = e.trigger
        if t.type is TriggerType.ACHIEVE and t.is_addition:
            s1 = unify(goal, t.literal, s, q)
            if s1 is not None and ident is not None and e.intention is not None:
                s1 = unify(ident, Number(shown_id(e.intention)), s1, q)
            if s1 is not None:
                yield s1
    yield from _intended(goal, ident, s, q, suspended=True)


@internal_action(".intend")
def intend(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.intend(G[, I])``: an intention that is not suspended has a plan for the goal ``G``;
    one answer per such plan, each intention's from the top down (Jason 3's
    ``intend.allIntentions``, which leaves out suspended intentions); ``I``: the intention's
    number."""
    if not 1 <= len(args) <= 2:
        raise ReasoningError(WRONG_ARGUMENTS, ".intend takes one or two arguments")
    return _intended(args[0], args[1] if len(args) == 2 else None, s, q, suspended=False)


def _suspended_ids(step: Step) -> set[int]:
    """The intentions set aside by ``.suspend`` (Jason's ``Intention.isSuspended``)."""
    return {
        w.intention.iid
        for w in step.waiting
        if w.reason == "suspended" and w.intention is not TIMER
    }


def _intended(
    goal: Term, ident: Term | None, s: Subst, q: Query, *, suspended: bool
) -> Iterator[Subst]:
    step = q.step
    if step is None:
        return
    skip = set() if suspended else _suspended_ids(step)
    for i in _all_intentions(step):
        if i.iid in skip:
            continue
        for im in reversed(i.ims):
            t = im.trigger
            if t.type is TriggerType.ACHIEVE and t.is_addition:
                s1 = unify(goal, t.literal, s, q)
                if s1 is not None and ident is not None:
                    s1 = unify(ident, Number(shown_id(i)), s1, q)
                if s1 is not None:
                    yield s1


@internal_action(".suspended")
def suspended(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.suspended(G, R)``: an intention with the goal ``G`` is set aside: waiting for an action
    (``R`` is the atom ``act``, as in Jason) or for another reason (``R`` as
    :func:`suspended_reason`: ``wait(2)[time(50)]``, ``suspend_ia``, ``waiting_ask``). One
    answer: the first such intention, as Jason's ``suspended`` (intentions waiting for an
    action first, then the others)."""
    step = q.step
    if step is None:
        return
    found: list[tuple[Intention, Term]] = [(p.intention, _ACT) for p in step.pending]
    found.extend(
        (w.intention, suspended_reason(w, q)) for w in step.waiting if _suspended_event(w) is None
    )
    for i, reason in found:
        s1 = _topmost_goal(i, args[0], s, q)
        if s1 is not None:
            if len(args) > 1:
                s1 = unify(args[1], reason, s1, q)
            if s1 is not None:
                yield s1
            return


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
            reason = suspended_reason(w, step.query)
            return Struct("waiting", annots=(Struct("reason", (reason,)),))
    return atom("running")


def _im_term(im: IM, q: Query) -> Term:
    """``im(Label, {Trigger}, {RestOfBody}, [map(Var, Value), ...])`` as Jason describes an
    intended means (``IntendedMeans.getAsTerm``); loops in progress show as the loop itself.

    The rest of the body is the plan's code as written, without the intention's bindings (they
    are in the map), its variables renamed to fresh anonymous ones (``_5X`` for ``X``), as
    Jason's ``makeVarsAnnon``: they belong to another plan and must not bind the asker's, and
    two answers never share one. The map names each variable with a fresh anonymous variable
    too (Jason's ``Unifier.getAsTerm``), its value with the variables still free in it made
    anonymous. The trigger shows the intention's bindings, its free variables anonymous (in
    Jason they are the event's, already renamed apart)."""
    rest = tuple(getattr(f, "stmt", f) for f in im.body) if im.body is not None else ()
    # (nothing is evaluated: Jason clones the trigger and the values, a function call in them
    # — math.random in a plan term — is not called again)
    trigger = resolve_code(CodeTerm(im.trigger), im.subst, None)
    body = CodeTerm(rest)
    bindings = tuple(
        Struct(
            "map",
            (_fresh_anonymous(name, q), _anonymous(resolve(Var(name), im.subst, None))),
        )
        for name in sorted(im.subst)
        if name[:1].isupper()
    )
    return Struct(
        "im",
        (
            im_label(im.plan.name, im.plan.plan, q),
            substitute_code(trigger, _anonymous_names(code_terms(trigger))),
            substitute_code(body, _fresh_names(code_terms(body), q)),
            ListTerm(bindings),
        ),
    )


def _fresh_anonymous(name: str, q: Query) -> Var:
    """A fresh anonymous variable named after ``name``, as Jason's ``UnnamedVar.create``
    (``_5X``): numbered by the query, so two made in one reasoning step differ."""
    q.counter += 1
    return Var(f"_{q.counter}{name.lstrip('#')}")


def _fresh_names(terms: Iterable[Term], q: Query) -> dict[str, Term]:
    """A renaming of the free variables of ``terms`` to fresh anonymous ones."""
    names: list[str] = []
    for t in terms:
        free_vars(t, None, names)
    return {n: _fresh_anonymous(n, q) for n in names if n[0] != "_"}


def im_label(name: str, plan: Plan, q: Query) -> Struct:
    """A plan's label as Jason's ``.intention`` shows it: its annotations and where the plan is
    written, ``code_src("file")`` (the file as Jason names it: ``AgentConfig.src``) and
    ``code_line(N)`` (``IntendedMeans.getAsTerm``, ``Literal.addSourceInfoAsAnnots``;
    ``no_code`` when unknown)."""
    annots = list(plan.annots)
    loc = plan.loc
    if not any(type(a) is Struct and a.functor == "code_src" for a in annots):
        src: Term = (
            String(q.step.config.src(loc.file) if q.step is not None else loc.file)
            if loc is not None and loc.file
            else atom("no_code")
        )
        annots.append(Struct("code_src", (src,)))
    if not any(type(a) is Struct and a.functor == "code_line" for a in annots):
        line: Term = Number(loc.line) if loc is not None else atom("no_code")
        annots.append(Struct("code_line", (line,)))
    return Struct(name, (), sorted_annots(annots))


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
        s1 = unify(args[0], Number(shown_id(i)), s, q)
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
    its stack of intended means from the top down, each ``im(Label, {Trigger}, {Body}, Map)`` as
    for ``.intention`` (Jason's ``Intention.getAsTerm``)."""
    i = call.intention
    stack = ListTerm(tuple(_im_term(im, call.query) for im in reversed(i.ims)))
    return call.bind(0, Struct("intention", (Number(shown_id(i)), stack)))


@body_action(".stopMAS")
def stop_mas(call: Call) -> bool:
    """Stop the whole multi-agent system once this cycle is over."""
    call.step.stopped = True
    return True
