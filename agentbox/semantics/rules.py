"""The rules of Jason's reasoning cycle, one function each, named as in the Jason book.

Each function implements one rule of the operational semantics (Bordini, Hübner & Wooldridge,
*Programming Multi-Agent Systems in AgentSpeak using Jason*, ch. 10) as Jason 3.3 implements it
(``asSemantics/TransitionSystem.java``), on a :class:`~agentbox.semantics.step.Step`:

    Perceive (BUF) → ProcMsg → SelEv → RelPl → ApplPl → SelAppl → AddIM
                   → ProcAct → SelInt → ExecInt → ClrInt

:mod:`agentbox.semantics.cycle` composes them. Choices (which event, which plan, which
intention) are delegated to a selection strategy (:mod:`agentbox.semantics.selection`).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

from agentbox.lang.ast import (
    CodeTerm,
    Deed,
    DeedKind,
    For,
    Fork,
    If,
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
    While,
    atom,
)
from agentbox.lang.order import order_key, sorted_annots
from agentbox.semantics.beliefs import SOURCE_PERCEPT, SOURCE_SELF, BeliefBase, has_source
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.fork import Join, exec_fork, exec_join
from agentbox.semantics.logic import Query, solve, solve_first
from agentbox.semantics.state import IM, Cont, Event, Intention, PendingAction, Waiting
from agentbox.semantics.step import (
    ADD_IM,
    ADD_IM_TRO,
    APPL2,
    CLR_INT,
    DISCARD,
    EXEC_INT,
    FAIL,
    PERCEIVE,
    PROC_ACT,
    PROC_MSG,
    REL2,
    REL2_INT,
    SEL_APPL,
    SEL_EV,
    SEL_INT,
    WAKE,
    Failure,
    Step,
)
from agentbox.semantics.terms import FRESH, Subst, free_vars, resolve, substitute, unify

if TYPE_CHECKING:
    from agentbox.semantics.program import CompiledPlan
    from agentbox.semantics.selection import Selection

_SELF_ONLY = (SOURCE_SELF,)

__all__ = [
    "Option",
    "add_im",
    "appl_pl",
    "can_sleep",
    "clr_int",
    "event_literal",
    "exec_int",
    "generate_goal_deletion",
    "no_applicable_plan",
    "perceive",
    "proc_act",
    "proc_msg",
    "rel_pl",
    "sel_appl",
    "sel_ev",
    "sel_int",
    "start_cycle",
]


class Option:
    """An applicable plan with the substitution that makes its trigger and context hold."""

    __slots__ = ("effects", "plan", "subst")

    def __init__(self, plan: CompiledPlan, subst: Subst) -> None:
        self.plan = plan
        self.subst = subst
        # with every option wanted: what testing the contexts up to this one left in the step
        self.effects: tuple[Any, ...] | None = None

    def __repr__(self) -> str:
        return f"Option({self.plan.name})"


# ---- helpers: literals for events --------------------------------------------------------------


def fresh_names(names: list[str]) -> dict[str, Term]:
    """The canonical renaming of an event's free variables: ``#1``, ``#2``... in order."""
    return {n: Var(f"{FRESH}{i}") for i, n in enumerate(names, 1)}


_BUILDERS: dict[int, tuple[Term, Any]] = {}


def _builder(term: Term) -> Any:
    """The compiled instantiation of a body formula's term as an event literal (cached by
    identity): a literal written without annotations gets ``source(self)`` as it is built."""
    entry = _BUILDERS.get(id(term))
    if entry is None or entry[0] is not term:
        from agentbox.semantics.compile import compile_builder

        plain = type(term) is Struct and not term.annots
        entry = _BUILDERS[id(term)] = (term, compile_builder(term, _SELF_ONLY if plain else ()))
    return entry[1]


def event_literal(term: Term, s: Subst, q: Query) -> Struct:
    """The literal of a goal or belief event posted by a body formula: instantiated, its free
    variables renamed ``#1``... so that they cannot clash with the plan that handles it, and
    annotated ``source(self)`` unless it names a source."""
    entry = _BUILDERS.get(id(term))
    lit = (entry[1] if entry is not None and entry[0] is term else _builder(term))(s, q)
    if type(lit) is not Struct:
        raise ReasoningError(
            "body_var_without_value" if type(lit) is Var else "body_var_not_literal",
            f"{_show(lit)} is not a literal",
        )
    if not lit.ground:
        names = free_vars(lit)
        if names:
            lit = substitute(lit, fresh_names(names))
    st: Struct = lit
    annots = st.annots
    if annots is _SELF_ONLY:  # attached by the builder
        return st
    if not annots:
        return Struct(st.functor, st.args, _SELF_ONLY, st.negated, st.ns, st.loc)
    if not has_source(st):
        st = st.with_annots(sorted_annots((*annots, SOURCE_SELF)))
    return st


def _show(t: Any) -> str:
    from agentbox.lang.printer import format_term

    return format_term(t) if not isinstance(t, str) else t


def settle(im_plan: CompiledPlan, s: Subst, q: Query) -> Subst:
    """Keep a plan's substitution canonical after a query: bindings of the query's own
    (renamed-apart) variables are folded into the plan's, and any such variable still unbound
    is renamed ``#n`` after the variables the plan already knows."""
    extra = [k for k in s if k[0] == FRESH and k[1] == "r"]
    if not extra:
        return s
    out: Subst = {}
    for k, v in s.items():
        if k[0] == FRESH and k[1] == "r":
            continue
        out[k] = resolve(v, s, q)
    leftovers: list[str] = []
    for k in sorted(out):
        v = out[k]
        if not v.ground:
            for name in free_vars(v):
                if name[0] == FRESH and name[1] == "r" and name not in leftovers:
                    leftovers.append(name)
    if leftovers:
        used = [int(k[1:]) for k in out if k[0] == FRESH and k[1:].isdigit()]
        start = max(used, default=0) + 1
        renaming: dict[str, Term] = {n: Var(f"{FRESH}{start + i}") for i, n in enumerate(leftovers)}
        out = {k: substitute(v, renaming) for k, v in out.items()}
    return out


# ---- start of a cycle -------------------------------------------------------------------------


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
        _wake(step)


def _wake(step: Step) -> None:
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
        step.running += (i.replace_top(_advance(i.top, settle(i.top.plan, s, q))),)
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


def _advance(im: IM, s: Subst | None = None) -> IM:
    """``im`` past its current formula."""
    return im.with_body(im.body.next if im.body is not None else None, s)


# ---- perception ---------------------------------------------------------------------------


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


# ---- messages ---------------------------------------------------------------------------------


def proc_msg(step: Step) -> None:
    """ProcMsg: handle the first message of the mailbox (one per cycle, as Jason).

    An answer to a question resumes the intention that asked; otherwise the performative says
    what to do: ``tell``/``untell`` add or remove the content as a belief with
    ``source(Sender)``, ``achieve``/``unachieve`` post or drop a goal, ``askOne``/``askAll``
    answer from the belief base, ``tellHow``/``untellHow``/``askHow`` exchange plans.
    """
    if not step.mailbox:
        return
    from agentbox.semantics.messages import handle_message

    msg = step.mailbox[0]
    step.mailbox = step.mailbox[1:]
    step.fired |= PROC_MSG
    handle_message(step, msg)


# ---- deliberation: events and plans -------------------------------------------------------------


def atomic_blocked(step: Step) -> bool:
    """An atomic intention waits (for an action or an answer): nothing else may run."""
    for p in step.pending:
        if p.intention.atomic:
            return True
    return any(w.intention.atomic for w in step.waiting)


def can_sleep(step: Step) -> bool:
    """Jason's canSleep: nothing can happen before a deadline — no messages or action results
    to take, and either an ``[atomic]`` intention waits in ``.wait`` (so nothing else may run)
    or there is no event and no running intention. A pending action keeps the agent awake
    (its result is on the way)."""
    if step.mailbox or step.feedback or step.pending:
        return False
    if not (step.events or step.running):
        return True
    return any(w.intention.atomic for w in step.waiting)


def sel_ev(step: Step, selection: Selection) -> list[Step]:
    """SelEv: choose the event to handle. An atomic intention that is running stops the agent
    from taking new events; an event of an atomic intention comes before all others; otherwise
    the selection function chooses (Jason's: the first)."""
    if not step.events:
        return [step]
    for i in step.running:
        if i.atomic:
            return [step]
    if (step.pending or step.waiting) and atomic_blocked(step):
        return [step]
    for idx, e in enumerate(step.events):
        ei = e.intention
        if ei is not None and ei.atomic:
            step.event = e
            step.events = step.events[:idx] + step.events[idx + 1 :]
            step.fired |= SEL_EV
            return [step]
    choices = selection.select_event(step)
    if len(choices) == 1:
        return [_take_event(step, choices[0])]
    return [_take_event(step.clone(), idx) for idx in choices[1:]] + [_take_event(step, choices[0])]


def _take_event(step: Step, idx: int) -> Step:
    events = step.events
    step.event = events[idx]
    step.events = events[1:] if idx == 0 else events[:idx] + events[idx + 1 :]
    step.fired |= SEL_EV
    return step


def rel_pl(step: Step) -> tuple[CompiledPlan, ...]:
    """RelPl: the plans whose trigger has the event's kind, functor and arity (whether each is
    really relevant — its trigger unifies — is checked with ApplPl, as Jason's FindOp does)."""
    assert step.event is not None
    t = step.event.trigger
    return step.plans.candidates(t.op, t.type, t.literal)


def appl_pl(
    step: Step, candidates: tuple[CompiledPlan, ...], wanted: str = "first"
) -> list[Option]:
    """ApplPl: the plans whose trigger unifies with the event and whose context then holds,
    each with its first answer (every answer for plans annotated ``[all_unifs]``).

    ``wanted`` says how many the selection needs, so that no more contexts are tested than
    necessary: ``first`` (Jason's FindOp: stop at the first applicable plan), ``specific``
    (stop at the first whose context is not empty, keeping the first default plan), ``all``.
    """
    assert step.event is not None
    lit = step.event.trigger.literal
    q = step.query
    out: list[Option] = []
    for plan in candidates:
        try:
            s0 = plan.match(lit, q)
            if s0 is None:
                continue
            if plan.all_unifs and plan.context is not None:
                for answer in solve(plan.context, s0, q):
                    out.append(Option(plan, settle(plan, answer, q)))
                if out and wanted == "first":
                    return out[:1]
                continue
            s1 = plan.test(s0, q)
        except ReasoningError as err:
            _context_error(step, plan, err)
            continue
        if s1 is None:
            continue
        opt = Option(plan, s1 if s1 is s0 else settle(plan, s1, q))
        if wanted == "first":
            return [opt]
        if wanted == "specific":
            if not plan.is_default:
                return [opt]
            if out:
                continue
        if wanted == "all":
            # a context may draw a random number or print: choosing this option is testing
            # the contexts in order up to it, as Jason's FindOp stops at the plan it takes
            opt.effects = _context_effects(step)
        out.append(opt)
    return out


def _context_effects(step: Step) -> tuple[Any, ...]:
    """What testing a context can change in the step (contexts may run internal actions)."""
    return (step.rng, step.heap, step.outputs, step.failures, step.beliefs)


def _restore_context_effects(step: Step, effects: tuple[Any, ...]) -> None:
    step.rng, step.heap, step.outputs, step.failures, beliefs = effects
    step.set_beliefs(beliefs)


def _context_error(step: Step, plan: CompiledPlan, err: ReasoningError) -> None:
    """An error while checking a plan (its trigger or context): as in Jason, the plan is not
    applicable and the error is reported (a failure that drops nothing)."""
    assert step.event is not None
    trigger = _trigger_text(step.event.trigger)
    step.failures += (Failure(err.kind, err.message, plan.location, trigger, False, plan.name),)


def sel_appl(step: Step, selection: Selection, options: list[Option]) -> list[Step]:
    """SelAppl: the selection function chooses among the applicable options (Jason's: the
    first). No option: the event's goal fails, or the event is discarded."""
    chosen = selection.select_option(step, options)
    if len(chosen) == 1:
        if chosen[0].effects is not None:
            _restore_context_effects(step, chosen[0].effects)
        step.option = chosen[0]
        step.fired |= SEL_APPL
        return [step]
    out = []
    for n, opt in enumerate(chosen):
        s = step if n == len(chosen) - 1 else step.clone()
        if opt.effects is not None:
            _restore_context_effects(s, opt.effects)
        s.option = opt
        s.fired |= SEL_APPL
        out.append(s)
    return out


def no_applicable_plan(step: Step, relevant: bool) -> bool:
    """Rel2/Appl2: no plan for the selected event. A goal fails (``-!g`` with
    ``error(no_relevant)`` or ``error(no_applicable)``); a belief event of an intention (a
    ``+b`` in a body) just lets the intention go on; an external event is discarded — then
    the result is True: another event may be selected in this cycle."""
    e = step.event
    assert e is not None
    t = e.trigger
    kind = "applicable" if relevant else "relevant"
    if t.is_goal:
        step.fired |= REL2 if not relevant else APPL2
        msg = f"found a goal for which there is no {kind} plan: {_trigger_text(t)}"
        if t.is_addition:
            _goal_deletion_from_event(step, e, f"no_{kind}", msg)
        else:
            step.failures += (
                Failure(f"no_{kind}", msg, _loc_of(t.literal), _trigger_text(t), True),
            )
        return False
    if e.intention is not None:
        i = e.intention
        top = i.top
        step.running += (i.replace_top(_advance(top, _join_values(top, None, step.query))),)
        step.fired |= REL2_INT
        return False
    step.fired |= DISCARD
    return True


def _trigger_text(t: Trigger) -> str:
    from agentbox.lang.printer import print_trigger

    return print_trigger(t)


def _loc_of(t: Any) -> str | None:
    loc = getattr(t, "loc", None)
    return f"{loc.file}:{loc.line}" if loc else None


def add_im(step: Step) -> None:
    """AddIM: the chosen plan becomes an intended means. For an external event it starts a new
    intention (ExtEv); for an internal one it goes on top of the intention that posted the goal
    (IntEv) — replacing the top when the goal was that plan's last formula and names the same
    goal (tail-recursion optimisation, as Jason does by default)."""
    e = step.event
    opt = step.option
    assert e is not None and opt is not None
    plan = opt.plan
    t = e.trigger
    i = e.intention
    if i is None:
        step.running += (Intention(step.free_intention_id(), (IM(plan, t, plan.body, opt.subst),)),)
        step.fired |= ADD_IM
        return
    ims = i.ims
    top = ims[-1]
    tt = top.trigger
    body = top.body
    if (
        t.op is _ADD
        and t.type is not _BELIEF
        and tt.op is _ADD
        and tt.type is not _BELIEF
        and body is not None
        and body.next is None
        and type(tt.literal) is Struct
        and type(t.literal) is Struct
        and tt.literal.functor == t.literal.functor
        and len(tt.literal.args) == len(t.literal.args)
    ):
        ret = _tro_ret(ims[-2], top, step.query) if len(ims) > 1 else None
        step.running += (Intention(i.iid, (*ims[:-1], IM(plan, t, plan.body, opt.subst, ret))),)
        step.fired |= ADD_IM_TRO
        return
    step.running += (Intention(i.iid, (*ims, IM(plan, t, plan.body, opt.subst))),)
    step.fired |= ADD_IM


_ADD = TriggerOp.ADD
_BELIEF = TriggerType.BELIEF


def _call_names(caller: IM, q: Query) -> list[str]:
    """The caller's variables that its current goal left unbound: ``#1``, ``#2``... in the event."""
    if caller.body is None:
        return []
    f = caller.body.formula
    if not isinstance(f, Deed):
        return []
    lit = resolve(f.term, caller.subst, q)
    return free_vars(lit)


def _tro_ret(base: IM, top: IM, q: Query) -> tuple[Term, ...] | None:
    """After tail-recursion optimisation removes ``top``, how ``base``'s ``#k`` read in the new
    intended means: ``top``'s value for each, renamed as ``top``'s last goal renamed them."""
    n = len(_call_names(base, q))
    if n == 0:
        return None
    own = top.ret if top.ret is not None else tuple(Var(f"{FRESH}{k}") for k in range(1, n + 1))
    assert top.body is not None
    f = top.body.formula
    lit = resolve(f.term, top.subst, q)  # type: ignore[union-attr]
    renaming = fresh_names(free_vars(lit))
    return tuple(substitute(resolve(r, top.subst, q), renaming) for r in own)


# ---- acting ---------------------------------------------------------------------------------------


def proc_act(step: Step) -> Intention | None:
    """ProcAct: take one action result; the intention that waited for it goes on (back in the
    queue, past the action) or, if the action failed, fails with ``error(action_failed)``.
    Returns the intention to clear (ClrInt runs on it at once, as in Jason)."""
    while step.feedback:
        aid, ok, reason = step.feedback[0]
        step.feedback = step.feedback[1:]
        idx = next((k for k, p in enumerate(step.pending) if p.aid == aid), None)
        if idx is None:
            continue  # its intention was dropped meanwhile
        pa = step.pending[idx]
        step.pending = step.pending[:idx] + step.pending[idx + 1 :]
        step.fired |= PROC_ACT
        i = pa.intention
        if ok:
            return i.replace_top(_advance(i.top))
        body = i.top.body
        generate_goal_deletion(
            step,
            i,
            "action_failed",
            reason or f"the action {_show(pa.action)} failed",
            body.formula if body is not None else None,
        )
        return None
    return None


def sel_int(step: Step, selection: Selection) -> list[Step]:
    """SelInt: choose the intention to run: an atomic one if there is one, nothing while an
    atomic intention waits, otherwise the selection function's choice (Jason's: the first in
    the queue, which is round robin since run intentions go to the back)."""
    if not step.running or ((step.pending or step.waiting) and atomic_blocked(step)):
        return [step]
    for idx, i in enumerate(step.running):
        if i.atomic:
            # taking it empties Jason's atomic slot: one that only held it is atomic no more
            step.selected = i if any(im.plan.atomic for im in i.ims) else Intention(i.iid, i.ims)
            step.running = step.running[:idx] + step.running[idx + 1 :]
            step.intention = step.selected.iid
            step.fired |= SEL_INT
            return [step]
    choices = selection.select_intention(step)
    if len(choices) == 1:
        return [_take_intention(step, choices[0])]
    return [_take_intention(step.clone(), idx) for idx in choices[1:]] + [
        _take_intention(step, choices[0])
    ]


def _take_intention(step: Step, idx: int) -> Step:
    running = step.running
    i = step.selected = running[idx]
    step.running = running[1:] if idx == 0 else running[:idx] + running[idx + 1 :]
    step.intention = i.iid
    step.fired |= SEL_INT
    return step


def exec_int(step: Step) -> None:
    """ExecInt: run the next formula of the selected intention's top plan; one branch per kind
    of formula. Failures become ``-!g`` events (or drop the intention), as Jason."""
    i = step.selected
    if i is None:
        return
    im = i.ims[-1]
    if im.body is None:  # an empty or finished plan: ClrInt will pop it
        step.selected = None
        step.fired |= EXEC_INT
        _requeue(step, i)
        return
    f = im.body.formula
    step.formula = f
    step.fired |= EXEC_INT
    # ``selected`` stays set while the formula runs, so that internal actions asking about
    # intentions (.intend, .intention) see the one running them.
    try:
        if type(f) is Deed:
            _exec_deed(step, i, im, f)
        elif type(f) is If:
            _exec_if(step, i, im, f)
        elif type(f) is While or type(f) is _Loop:
            _exec_while(step, i, im, f)
        elif type(f) is For or type(f) is _ForEach:
            _exec_for(step, i, im, f)
        elif type(f) is Fork:
            exec_fork(step, i, im, f)
        elif type(f) is Join:
            if exec_join(step, i, im, f):
                _continue(step, i, _advance(im))
        else:
            raise ReasoningError("unknown_formula", f"cannot execute {f!r}")
    except ReasoningError as err:
        step.selected = None
        generate_goal_deletion(step, i, err.kind, err.message, f, err.annots)
    finally:
        step.selected = None


def _requeue(step: Step, i: Intention) -> None:
    cleared = clr_int(step, i)
    if cleared is not None:
        step.running += (cleared,)


def _exec_deed(step: Step, i: Intention, im: IM, d: Deed) -> None:
    kind = d.kind
    s = im.subst
    q = step.query
    if kind is DeedKind.ACHIEVE:
        lit = event_literal(d.term, s, q)
        step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit), i),)
        return
    if kind is DeedKind.INTERNAL_ACTION:
        from agentbox.semantics.calls import run_internal_action

        run_internal_action(step, i, im, d)
        return
    if kind is DeedKind.ACTION:
        term = resolve(d.term, s, q)
        if type(term) is Var:
            raise ReasoningError(
                "body_var_without_value", f"the action {_show(d.term)} has no value"
            )
        if type(term) is CodeTerm and not isinstance(term.code, Plan | Trigger | Struct):
            # A variable bound to a plan body ({ a; b }): run it in place.
            _continue(step, i, im.with_body(Cont.of(term.code, im.body.next)))  # type: ignore[arg-type,union-attr]
            return
        if type(term) is not Struct:
            raise ReasoningError("body_var_not_literal", f"{_show(term)} is not an action")
        if "." in term.functor:
            _exec_deed(step, i, im, Deed(DeedKind.INTERNAL_ACTION, term, d.loc))
            return
        aid = step.free_action_id()
        step.pending += (PendingAction(aid, term, i),)
        step.actions += (term,)
        return
    if kind is DeedKind.CONSTRAINT:
        answer = solve_first(d.term, s, q)
        if answer is None:
            raise ReasoningError(
                "constraint_failed", f"constraint {_show(d.term)} was not satisfied"
            )
        _continue(step, i, _advance(im, settle(im.plan, answer, q)))
        return
    if kind is DeedKind.TEST:
        _exec_test(step, i, im, d)
        return
    if kind is DeedKind.ACHIEVE_NEW_FOCUS:
        lit = event_literal(d.term, s, q)
        step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit)),)
        _continue(step, i, _advance(im))
        return
    _exec_belief_change(step, i, im, d)


def _continue(step: Step, i: Intention, top: IM) -> None:
    """The intention goes on with ``top`` as its top plan: back in the queue, cleared."""
    _requeue(step, i.replace_top(top))


def _exec_test(step: Step, i: Intention, im: IM, d: Deed) -> None:
    q = step.query
    answer = solve_first(d.term, im.subst, q)
    if answer is not None:
        _continue(step, i, _advance(im, settle(im.plan, answer, q)))
        return
    term = resolve(d.term, im.subst, q)
    if type(term) is Struct and step.plans.has_candidate(TriggerOp.ADD, TriggerType.TEST, term):
        lit = event_literal(term, {}, q)
        step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.TEST, lit), i),)
        return
    raise ReasoningError("test_goal_failed", f"failed to test '{_show(term)}'")


_SAME_FOCUS = frozenset(
    {
        DeedKind.ADD_BEL,
        DeedKind.ADD_BEL_BEGIN,
        DeedKind.ADD_BEL_END,
        DeedKind.DEL_BEL,
        DeedKind.DEL_ADD_BEL,
    }
)


def _exec_belief_change(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """AddBel/DelBel: change the belief base; each change is an event. With ``+b``, ``-b`` and
    ``-+b`` the intention itself waits on the event (Jason's default "same focus"), so a plan
    for ``+b`` runs inside it before its next formula; ``++b`` and ``--b`` post external events."""
    kind = d.kind
    q = step.query
    s = im.subst
    term = resolve(d.term, s, q)
    if type(term) is CodeTerm:
        from agentbox.semantics.calls import plan_term_change

        plan_term_change(step, i, im, d, term)
        return
    if type(term) is not Struct:
        raise ReasoningError(
            "body_var_not_literal", f"{_show(term)} is not a literal to add or remove"
        )
    lit: Struct = term
    if not has_source(lit):
        lit = lit.with_annots(sorted_annots((*lit.annots, SOURCE_SELF)))
    if not lit.ground:
        lit = substitute(lit, fresh_names(free_vars(lit)))  # type: ignore[assignment]
    same_focus = kind in _SAME_FOCUS
    bb = step.beliefs
    changed_event = False
    if kind is DeedKind.DEL_ADD_BEL:
        anon = Struct(
            lit.functor, tuple(Var("_") for _ in lit.args), lit.annots, lit.negated, lit.ns
        )
        bb, removed, s = _remove_belief(bb, anon, s, q)
        if removed is not None:
            step.removed += (removed,)
            step.events += (Event(Trigger(TriggerOp.DEL, TriggerType.BELIEF, removed)),)
        kind = DeedKind.ADD_BEL
    if kind in (
        DeedKind.ADD_BEL,
        DeedKind.ADD_BEL_BEGIN,
        DeedKind.ADD_BEL_END,
        DeedKind.ADD_BEL_NEW_FOCUS,
    ):
        bb, added = bb.add(lit, at_end=kind is DeedKind.ADD_BEL_END)
        step.set_beliefs(bb)
        if added is not None:
            step.added += (added,)
            trigger = Trigger(TriggerOp.ADD, TriggerType.BELIEF, added)
            changed_event = True
    else:
        bb, removed, s = _remove_belief(bb, lit, s, q)
        step.set_beliefs(bb)
        if removed is not None:
            step.removed += (removed,)
            trigger = Trigger(TriggerOp.DEL, TriggerType.BELIEF, removed)
            changed_event = True
    step.set_beliefs(bb)
    if changed_event and same_focus:
        step.events += (Event(trigger, i.replace_top(im.with_body(im.body, s))),)
        return
    if changed_event:
        step.events += (Event(trigger),)
    _continue(step, i, _advance(im, s))


def _remove_belief(bb: Any, lit: Struct, s: Subst, q: Query) -> tuple[Any, Struct | None, Subst]:
    """Jason's brf for deletion: remove ``lit``'s annotations from the belief with its
    arguments; failing that, when ``lit`` has free variables, from the first belief that
    unifies with it. (The free variables were renamed for the event, so, as in Jason, the
    plan's own variables are not bound by a deletion.)"""
    bb2, removed = bb.remove(lit)
    if removed is not None or lit.ground:
        return bb2, removed, s
    bare = Struct(lit.functor, lit.args, (), lit.negated, lit.ns)
    for item in bb.predicate(lit.functor, len(lit.args), lit.negated, lit.ns):
        if type(item) is not Struct:
            continue
        s1 = unify(bare, item, {}, q)
        if s1 is None:
            continue
        # the belief found loses the deletion's annotations (Jason's delAnnots)
        annots = sorted_annots(resolve(a, s1, q) for a in lit.annots)
        bb3, removed3 = bb.remove(item.with_annots(annots))
        return (bb3, removed3, s) if removed3 is not None else (bb, None, s)
    return bb, None, s


# ---- control statements ---------------------------------------------------------------------


class _Loop:
    """A ``while`` in progress: the substitution from before the loop, which each test of the
    condition starts from again and the loop ends with (Jason's ``stdlib/loop.java`` keeps it
    as a backup unifier), so nothing an iteration binds is seen by the next one."""

    __slots__ = ("base", "stmt")

    def __init__(self, stmt: While, base: Subst) -> None:
        self.stmt = stmt
        self.base = base

    def _key(self) -> tuple[object, ...]:
        return (self.stmt, frozenset(self.base.items()))

    def __eq__(self, other: object) -> bool:
        return type(other) is _Loop and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(("loop", *self._key()))


class _ForEach:
    """A ``for`` in progress: the answers still to run the body with, and the substitution
    from before the loop (restored at the end)."""

    __slots__ = ("base", "remaining", "stmt")

    def __init__(self, stmt: For, remaining: tuple[Subst, ...], base: Subst) -> None:
        self.stmt = stmt
        self.remaining = remaining
        self.base = base

    def _key(self) -> tuple[object, ...]:
        return (
            self.stmt,
            tuple(frozenset(r.items()) for r in self.remaining),
            frozenset(self.base.items()),
        )

    def __eq__(self, other: object) -> bool:
        return type(other) is _ForEach and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(("for", *self._key()))


def _exec_if(step: Step, i: Intention, im: IM, f: If) -> None:
    """``if``: when the condition holds its branch runs next, with its bindings; otherwise an
    ``elif`` is the next step (Jason parses ``elif`` as an ``if`` inside the else branch, so
    each condition costs a step: ``stdlib/if_then_else.java``, ``AS2JavaParser.jj``)."""
    q = step.query
    rest = im.body.next if im.body is not None else None
    (cond, body), *others = f.branches
    answer = solve_first(cond, im.subst, q)
    if answer is not None:
        _continue(step, i, im.with_body(Cont.of(body, rest), settle(im.plan, answer, q)))
        return
    if others:
        _continue(step, i, im.with_body(Cont(If(tuple(others), f.else_body, f.loc), rest)))
        return
    if f.else_body is not None:
        _continue(step, i, im.with_body(Cont.of(f.else_body, rest)))
        return
    _continue(step, i, im.with_body(rest))


def _exec_while(step: Step, i: Intention, im: IM, f: While | _Loop) -> None:
    """``while``: test the condition from the substitution the loop started with; if it holds
    run the body (with the condition's bindings) then test again, otherwise go on with the
    substitution from before the loop — as Jason's ``stdlib/loop.java``, one step per test."""
    q = step.query
    rest = im.body.next if im.body is not None else None
    if type(f) is While:
        stmt, base = f, im.subst
    else:
        stmt, base = f.stmt, f.base  # type: ignore[union-attr]
    answer = solve_first(stmt.condition, base, q)
    if answer is None:
        _continue(step, i, im.with_body(rest, base))
        return
    again = Cont(_Loop(stmt, base), rest)
    _continue(step, i, im.with_body(Cont.of(stmt.body, again), settle(im.plan, answer, q)))


def _exec_for(step: Step, i: Intention, im: IM, f: For | _ForEach) -> None:
    """``for``: run the body once for each answer of the condition (all found first, as
    Jason's ``.foreach``); afterwards the substitution is the one from before the loop."""
    q = step.query
    rest = im.body.next if im.body is not None else None
    if type(f) is For:
        base = im.subst
        answers = tuple(settle(im.plan, a, q) for a in solve(f.condition, base, q))
        stmt = f
    else:
        base, answers, stmt = f.base, f.remaining, f.stmt  # type: ignore[union-attr]
    if not answers:
        _continue(step, i, im.with_body(rest, base))
        return
    first, later = answers[0], answers[1:]
    again = Cont(_ForEach(stmt, later, base), rest)
    _continue(step, i, im.with_body(Cont.of(stmt.body, again), first))


# ---- failure --------------------------------------------------------------------------------------


NO_CODE = atom("no_code")


def _error_annots(kind: str, message: str, code: Term | None, loc: Any) -> tuple[Term, ...]:
    """Jason's setDefaultFailureAnnots: ``error``, ``error_msg``, ``code``, ``code_src`` and
    ``code_line``, the last three ``no_code`` where there is no formula or no location."""
    return (
        Struct("error", (atom(kind),)),
        Struct("error_msg", (String(message),)),
        Struct("code", (code if code is not None else NO_CODE,)),
        Struct("code_src", (String(loc.file) if loc is not None else NO_CODE,)),
        Struct("code_line", (Number(loc.line) if loc is not None else NO_CODE,)),
    )


def _with_given_annots(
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


def _find_event_for_failure(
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


def _fork_failure(step: Step, i: Intention, handled_at: int | None) -> bool:
    """A failure in a branch of a fork (``jason/stdlib/fork.java``, ForkIntention): handled at
    or below the plan holding the fork (or not at all), it ends the other branches of a
    ``|&|``; a branch of a ``|||`` just ends, the others go on. True: no failure event."""
    from agentbox.semantics.fork import drop_other_branches, fork_point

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
    found = _find_event_for_failure(step, i, im.trigger)
    ended = _fork_failure(step, i, found[2] if found is not None else None)
    code = None
    loc = None
    if isinstance(formula, Deed):
        try:
            code = resolve(formula.term, im.subst, step.query)
        except ReasoningError:  # the formula's own error (``X = math.floor(a)``): not evaluated
            code = resolve(formula.term, im.subst)
        loc = formula.loc
    elif formula is not None:
        loc = getattr(formula, "loc", None)
    where = f"{loc.file}:{loc.line}" if loc is not None else None
    # the text for people: Jason's error_msg, or what failed when it has none (.fail)
    shown = message or (f"{_show(code)} failed" if code is not None else kind)
    step.fired |= FAIL
    if found is None or ended:
        step.failures += (Failure(kind, shown, where, _trigger_text(im.trigger), not ended),)
        return
    fail, intention, _ = found
    lit = fail.literal
    annots = _error_annots(kind, message, code, loc) if annotate else ()
    if extra and type(lit) is Struct:
        annots = _with_given_annots(annots, extra, lit.annots)
    if type(lit) is Struct:
        lit = lit.with_annots(sorted_annots((*lit.annots, *annots)))
    step.failures += (Failure(kind, shown, where, _trigger_text(im.trigger), False),)
    step.events += (Event(Trigger(fail.op, fail.type, lit), intention),)


def _goal_deletion_from_event(step: Step, e: Event, kind: str, message: str) -> None:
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
        found = _find_event_for_failure(step, i, start)
    ended = i is not None and _fork_failure(step, i, found[2] if found is not None else None)
    where = _loc_of(t.literal)
    if found is None or ended:
        step.failures += (Failure(kind, message, where, _trigger_text(t), not ended),)
        return
    fail, intention, _ = found
    lit = fail.literal
    if type(lit) is Struct:
        lit = lit.with_annots(
            sorted_annots((*lit.annots, *_error_annots(kind, message, t.literal, t.literal.loc)))
        )
    step.failures += (Failure(kind, message, where, _trigger_text(t), False),)
    step.events += (Event(Trigger(fail.op, fail.type, lit), intention),)


# ---- clearing ----------------------------------------------------------------------------------


def clr_int(step: Step, i: Intention) -> Intention | None:
    """ClrInt: pop finished plans off the intention. A finished subgoal gives its results to
    the plan that called it, whose goal formula is then done; a finished ``-!g`` plan stands for
    the goal that failed (the plans above that goal are discarded). None when the whole
    intention is done."""
    ims = list(i.ims)
    q = step.query
    cleared = False
    while ims:
        top = ims[-1]
        if top.body is not None:
            break
        ims.pop()
        cleared = True
        if not ims:
            break
        t = top.trigger
        if t.is_goal and not t.is_addition:
            _unwind_failure(ims, t, q)
            if not ims:
                break
        caller = ims[-1]
        if caller.body is not None:
            ims[-1] = caller.with_body(caller.body.next, _join_values(caller, top, q))
    if cleared:
        step.fired |= CLR_INT
    if not ims:
        return None
    if not cleared:
        return i
    # an intention that was atomic keeps the atomic slot until SelInt next takes it (Jason)
    return Intention(i.iid, tuple(ims), i.atomic)


def _unwind_failure(ims: list[IM], fail: Trigger, q: Query) -> None:
    """After a ``-!g`` plan: drop the plans above the failed goal ``g`` and ``g``'s own."""
    lit = fail.literal
    im = ims[-1]
    if im.body is None or not (
        isinstance(im.body.formula, Deed)
        and im.body.formula.kind is DeedKind.ACHIEVE
        and unify(resolve(im.body.formula.term, im.subst, q), lit, {}, q) is not None
    ):
        im = ims.pop()
        while (
            ims
            and not (im.trigger.is_goal and unify(im.trigger.literal, lit, {}, q) is not None)
            and not (
                ims[-1].body is not None
                and isinstance(ims[-1].body.formula, Deed)
                and ims[-1].body.formula.kind is DeedKind.ACHIEVE
                and unify(resolve(ims[-1].body.formula.term, ims[-1].subst, q), lit, {}, q)
                is not None
            )
        ):
            im = ims.pop()


def _join_values(caller: IM, callee: IM | None, q: Query) -> Subst:
    """Jason's joinRenamedVarsIntoIntentionUnifier: the caller's variables that its goal left
    unbound get the values the subgoal's plan gave them."""
    names = _call_names(caller, q)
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
