"""The rules of Jason's reasoning cycle, one function each, named as in the Jason book.

Each function implements one rule of the operational semantics (Bordini, Hübner & Wooldridge,
*Programming Multi-Agent Systems in AgentSpeak using Jason*, ch. 10) as Jason 3.3 implements it
(``asSemantics/TransitionSystem.java``), on a :class:`~agentbox.semantics.step.Step`:

    Perceive (BUF) → ProcMsg → SelEv → RelPl → ApplPl → SelAppl → AddIM
                   → ProcAct → SelInt → ExecInt → ClrInt

ExecInt's sub-rules (AchvGl, TstGl, Action, IntAct, AddBel, DelBel, the control statements)
are looked up in :data:`DEED_RULES` and :data:`FORMULA_RULES`. What the rules share with the
internal actions and message handling sits below them: :mod:`~agentbox.semantics.kernel`
(advancing and requeueing intentions, ClrInt), :mod:`~agentbox.semantics.failure` (goal
deletion), :mod:`~agentbox.semantics.wake` (StartRC, ``.wait``), :mod:`~agentbox.semantics.control`
(``if``/``while``/``for``). :mod:`agentbox.semantics.cycle` composes the rules; choices (which
event, plan, intention) are a selection strategy's (:mod:`agentbox.semantics.selection`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from agentbox.lang.ast import (
    CodeTerm,
    Deed,
    DeedKind,
    For,
    Fork,
    If,
    Plan,
    Rule,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    Var,
    While,
)
from agentbox.lang.order import sorted_annots
from agentbox.lang.printer import print_trigger
from agentbox.semantics.beliefs import SOURCE_SELF, has_source
from agentbox.semantics.calls import Call
from agentbox.semantics.compile import ArgsBuilder, compile_args
from agentbox.semantics.control import ForEach, Loop, exec_for, exec_if, exec_while
from agentbox.semantics.errors import IA_FAILED, ReasoningError
from agentbox.semantics.failure import generate_goal_deletion, goal_deletion_from_event
from agentbox.semantics.fork import Join, exec_fork, exec_join
from agentbox.semantics.goal_states import goal_state
from agentbox.semantics.kernel import advance, call_names, clr_int, join_values, proceed, requeue
from agentbox.semantics.literals import (
    event_literal,
    fresh_names,
    fresh_var,
    goal_literal,
    is_canonical,
    loc_of,
    show,
)
from agentbox.semantics.logic import Query, solve, solve_first
from agentbox.semantics.messages import handle_message
from agentbox.semantics.program import PlanLibrary
from agentbox.semantics.rule_terms import change_rule
from agentbox.semantics.state import IM, Cont, Event, Frames, Intention, PendingAction
from agentbox.semantics.step import (
    ADD_IM,
    ADD_IM_TRO,
    APPL2,
    DISCARD,
    EXEC_INT,
    PROC_ACT,
    PROC_MSG,
    REL2,
    REL2_INT,
    SEL_APPL,
    SEL_EV,
    SEL_INT,
    Failure,
    Option,
    Step,
)
from agentbox.semantics.terms import (
    Subst,
    free_vars,
    has_variables,
    resolve,
    settle,
    substitute,
    unify,
)
from agentbox.semantics.wake import atomic_blocked

if TYPE_CHECKING:
    from agentbox.semantics.program import CompiledPlan
    from agentbox.semantics.selection import Selection

__all__ = [
    "DEED_RULES",
    "FORMULA_RULES",
    "achv_gl",
    "achv_gl_new_focus",
    "action",
    "add_bel",
    "add_im",
    "appl_pl",
    "clr_int",
    "constraint",
    "del_bel",
    "exec_int",
    "int_act",
    "no_applicable_plan",
    "proc_act",
    "proc_msg",
    "rel_pl",
    "sel_appl",
    "sel_ev",
    "sel_int",
    "tst_gl",
]


def proc_msg(step: Step) -> None:
    """ProcMsg: handle the first message of the mailbox (one per cycle, as Jason).

    An answer to a question resumes the intention that asked; otherwise the performative says
    what to do: ``tell``/``untell`` add or remove the content as a belief with
    ``source(Sender)``, ``achieve``/``unachieve`` post or drop a goal, ``askOne``/``askAll``
    answer from the belief base, ``tellHow``/``untellHow``/``askHow`` exchange plans.
    """
    if not step.mailbox:
        return
    msg = step.mailbox[0]
    step.mailbox = step.mailbox[1:]
    step.fired |= PROC_MSG
    handle_message(step, msg)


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
    if selection.first_only:
        events = step.events
        step.event = events[0]
        step.events = events[1:]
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
                    out.append(Option(plan, settle(answer, q)))
                if out and wanted == "first":
                    return out[:1]
                continue
            s1 = plan.test(s0, q)
        except ReasoningError as err:
            _context_error(step, plan, err)
            continue
        if s1 is None:
            continue
        opt = Option(plan, s1 if s1 is s0 else settle(s1, q))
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
    trigger = print_trigger(step.event.trigger)
    step.failures += (Failure(err.kind, err.message, plan.location, trigger, False, plan.name),)


def sel_appl(step: Step, selection: Selection, options: list[Option]) -> list[Step]:
    """SelAppl: the selection function chooses among the applicable options (Jason's: the
    first). No option: the event's goal fails, or the event is discarded."""
    chosen = options[:1] if selection.first_only else selection.select_option(step, options)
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
    if t.is_goal and t.op is not TriggerOp.GOAL_STATE:  # a meta event ^!g is discarded
        step.fired |= REL2 if not relevant else APPL2
        msg = f"found a goal for which there is no {kind} plan: {print_trigger(t)}"
        if t.is_addition:
            goal_deletion_from_event(step, e, f"no_{kind}", msg)
        else:
            step.failures += (
                Failure(f"no_{kind}", msg, loc_of(t.literal), print_trigger(t), True),
            )
        return False
    if e.intention is not None:
        i = e.intention
        top = i.top
        step.running += (i.replace_top(advance(top, join_values(top, None, step.query))),)
        step.fired |= REL2_INT
        return False
    step.fired |= DISCARD
    return True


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
    frames = i.frames
    assert frames is not None
    top = frames.im
    body = top.body
    if body is not None and body.next is None and t.op is _ADD and t.type is not _BELIEF:
        tt = top.trigger
        if tt.op is _ADD and tt.type is not _BELIEF:
            a, b = tt.literal, t.literal
            if (
                type(a) is Struct
                and type(b) is Struct
                and a.functor == b.functor
                and len(a.args) == len(b.args)
            ):
                below = frames.below
                if below is not None:
                    im = IM(plan, t, plan.body, opt.subst, _tro_ret(below.im, top, step.query))
                    step.running += (Intention.on(i.iid, Frames(im, below)),)
                else:
                    step.running += (
                        Intention.on(i.iid, Frames(IM(plan, t, plan.body, opt.subst), None)),
                    )
                step.fired |= ADD_IM_TRO
                return
    step.running += (i.push(IM(plan, t, plan.body, opt.subst)),)
    step.fired |= ADD_IM


# enumeration members read once (a class attribute of an Enum costs a lookup each time)
_ADD = TriggerOp.ADD
_BELIEF = TriggerType.BELIEF
_ACHIEVE = TriggerType.ACHIEVE


_FRESH_TUPLES: dict[int, tuple[Term, ...]] = {}


def _fresh_tuple(n: int) -> tuple[Term, ...]:
    """``(#1, ..., #n)``, shared."""
    t = _FRESH_TUPLES.get(n)
    if t is None:
        t = _FRESH_TUPLES[n] = tuple([fresh_var(k) for k in range(1, n + 1)])
    return t


def _tro_ret(base: IM, top: IM, q: Query) -> tuple[Term, ...] | None:
    """After tail-recursion optimisation removes ``top``, how ``base``'s ``#k`` read in the new
    intended means: ``top``'s value for each, renamed as ``top``'s last goal renamed them."""
    calls = base.calls  # recorded by AchvGl as the goal was posted (usually)
    n = len(calls if calls is not None else call_names(base, q))
    if n == 0:
        return None
    own = top.ret if top.ret is not None else _fresh_tuple(n)
    # the names ``top``'s goal renamed #1... (recorded by AchvGl as it posted the goal)
    names = top.calls
    if names is None:
        names = call_names(top, q)
    sub = top.subst
    if is_canonical(names):  # the goal passed its #k on as they were: nothing to rename
        for r in own:
            if type(r) is not Var or r.name in sub:
                return tuple([resolve(r, sub, q) for r in own])
        return own  # each still a free variable of ``top``: resolving changes nothing
    renaming = fresh_names(names)
    return tuple([substitute(resolve(r, sub, q), renaming) for r in own])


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
            return i.replace_top(advance(i.top))
        body = i.top.body
        generate_goal_deletion(
            step,
            i,
            "action_failed",
            reason or f"the action {show(pa.action)} failed",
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
            frames = i.frames
            step.selected = (
                i if frames is not None and frames.atomic else Intention.on(i.iid, frames)
            )
            step.running = step.running[:idx] + step.running[idx + 1 :]
            step.intention = step.selected.iid
            step.fired |= SEL_INT
            return [step]
    if selection.first_only:
        running = step.running
        i = step.selected = running[0]
        step.running = running[1:]
        step.intention = i.iid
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
    """ExecInt: run the next formula of the selected intention's top plan, by the sub-rule for
    its kind (:data:`DEED_RULES`, :data:`FORMULA_RULES`). Failures become ``-!g`` events (or
    drop the intention), as Jason."""
    i = step.selected
    if i is None:
        return
    im = i.top
    if im.body is None:  # an empty or finished plan: ClrInt will pop it
        step.selected = None
        step.fired |= EXEC_INT
        requeue(step, i)
        return
    f = im.body.formula
    step.formula = f
    step.fired |= EXEC_INT
    # ``selected`` stays set while the formula runs, so that internal actions asking about
    # intentions (.intend, .intention) see the one running them.
    try:
        if type(f) is Deed:
            DEED_RULES[f.kind](step, i, im, f)
        else:
            rule = FORMULA_RULES.get(type(f))
            if rule is None:
                raise ReasoningError("unknown_formula", f"cannot execute {f!r}")
            rule(step, i, im, f)
    except ReasoningError as err:
        step.selected = None
        generate_goal_deletion(step, i, err.kind, err.message, f, err.annots)
    finally:
        step.selected = None


def achv_gl(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """AchvGl: ``!g`` posts the goal as an event that carries the intention, which waits on it."""
    lit, im.calls = goal_literal(d.term, im.subst, step.query)
    trigger = Trigger(_ADD, _ACHIEVE, lit)
    step.events += (Event(trigger, i),)
    goal_state(step, trigger, "pending")


def achv_gl_new_focus(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """AchvGl with a new focus: ``!!g`` posts the goal as an external event (a new intention
    will pursue it) and the plan goes on."""
    lit = event_literal(d.term, im.subst, step.query)
    trigger = Trigger(_ADD, _ACHIEVE, lit)
    step.events += (Event(trigger),)
    goal_state(step, trigger, "pending")
    proceed(step, i, advance(im))


def action(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """Action: an environment action is sent out and the intention waits for its result (a
    variable bound to a plan body runs that body in place; a dotted name is an internal
    action)."""
    term = resolve(d.term, im.subst, step.query)
    if type(term) is Var:
        raise ReasoningError("body_var_without_value", f"the action {show(d.term)} has no value")
    if type(term) is CodeTerm and not isinstance(term.code, Plan | Trigger | Struct):
        proceed(step, i, im.with_body(Cont.of(term.code, im.body.next)))  # type: ignore[arg-type,union-attr]
        return
    if type(term) is not Struct:
        raise ReasoningError("body_var_not_literal", f"{show(term)} is not an action")
    if "." in term.functor:
        int_act(step, i, im, Deed(DeedKind.INTERNAL_ACTION, term, d.loc), compiled=False)
        return
    aid = step.free_action_id()
    step.pending += (PendingAction(aid, term, i),)
    step.actions += (term,)


# the compiled instantiation of an internal action's arguments, by the identity of the plan
# body's formula (kept in the entry, so that its id is not reused while the entry lives)
_ARGS: dict[int, tuple[Deed, ArgsBuilder]] = {}
_MAX_ARGS = 4096


def int_act(step: Step, i: Intention, im: IM, d: Deed, compiled: bool = True) -> None:
    """IntAct: run the internal action (a body action with a :class:`Call`, or a query
    action's first answer); it fails the plan when it answers false or nothing.
    ``compiled=False``: ``d`` was made for this call (its arguments are instantiated once,
    not compiled)."""
    term = d.term
    assert isinstance(term, Struct)
    name = term.functor
    q = step.query
    rest = im.body.next if im.body is not None else None
    body_action = step.config.body_actions.get(name)
    if body_action is None:
        query_fn = step.config.query_actions.get(name)
        if query_fn is None:
            raise ReasoningError("unknown_internal_action", f"there is no internal action {name}")
        answer = next(iter(query_fn(term.args, im.subst, q)), None)
        if answer is None:
            raise ReasoningError(IA_FAILED, "")  # Jason: error_msg("")
        proceed(step, i, im.with_body(rest, settle(answer, q)))
        return
    if compiled:
        entry = _ARGS.get(id(d))
        if entry is None or entry[0] is not d:
            if len(_ARGS) >= _MAX_ARGS:  # plans added at run time come and go
                _ARGS.clear()
            entry = _ARGS[id(d)] = (d, compile_args(term.args))
        call = Call(step, i, im, d, args=entry[1](im.subst, q))
    else:
        call = Call(step, i, im, d)
    result = body_action(call)
    if result is None or result is False:
        raise ReasoningError(IA_FAILED, "")  # Jason: error_msg("")
    if result is not True:
        answer = next(iter(result), None)
        if answer is None:
            raise ReasoningError(IA_FAILED, "")  # Jason: error_msg("")
        call.subst = answer
    if call.done:
        return
    if call.suspended is not None:
        step.waiting += (call.suspended,)
        return
    proceed(step, i, im.with_body(rest, settle(call.subst, q)))


def constraint(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """A relational expression in a body (``X > 3``, ``L = [H|T]``): its first answer binds
    the plan's variables, none fails the plan."""
    q = step.query
    answer = solve_first(d.term, im.subst, q)
    if answer is None:
        raise ReasoningError("constraint_failed", f"constraint {show(d.term)} was not satisfied")
    proceed(step, i, advance(im, settle(answer, q)))


def tst_gl(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """TstGl: ``?b`` binds from the first answer of the beliefs and rules (TstGl1); with none,
    a ``+?b`` plan may answer it (the intention waits on the event), else the plan fails
    (TstGl2)."""
    q = step.query
    answer = solve_first(d.term, im.subst, q)
    if answer is not None:
        proceed(step, i, advance(im, settle(answer, q)))
        return
    term = resolve(d.term, im.subst, q)
    if type(term) is Struct and step.plans.has_candidate(TriggerOp.ADD, TriggerType.TEST, term):
        lit = event_literal(term, {}, q)
        step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.TEST, lit), i),)
        return
    raise ReasoningError("test_goal_failed", f"failed to test '{show(term)}'")


_SAME_FOCUS = frozenset(
    {
        DeedKind.ADD_BEL,
        DeedKind.ADD_BEL_BEGIN,
        DeedKind.ADD_BEL_END,
        DeedKind.DEL_BEL,
        DeedKind.DEL_ADD_BEL,
    }
)


def add_bel(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """AddBel: ``+b`` (``+<b``, ``+>b``, ``-+b``) adds the belief, with its event the intention
    waits on (Jason's default "same focus", so a ``+b`` plan runs before the next formula);
    ``++b`` posts an external event instead. ``+{ plan }`` adds a plan."""
    _change_belief(step, i, im, d)


def del_bel(step: Step, i: Intention, im: IM, d: Deed) -> None:
    """DelBel: ``-b`` removes the belief's annotations (the belief when none is left), with
    its event as for AddBel; ``--b`` posts an external event. ``-{ plan }`` removes a plan."""
    _change_belief(step, i, im, d)


def _change_belief(step: Step, i: Intention, im: IM, d: Deed) -> None:
    kind = d.kind
    q = step.query
    s = im.subst
    term = resolve(d.term, s, q)
    if type(term) is CodeTerm:
        _change_plan(step, i, im, d, term)
        return
    if type(term) is not Struct:
        raise ReasoningError(
            "body_var_not_literal", f"{show(term)} is not a literal to add or remove"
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
        bb, added = bb.add(
            lit, at_end=kind is DeedKind.ADD_BEL_END, fresh=any(has_variables(a) for a in lit.args)
        )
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
    proceed(step, i, advance(im, s))


def _remove_belief(bb: Any, lit: Struct, s: Subst, q: Query) -> tuple[Any, Struct | None, Subst]:
    """Jason's brf for deletion: remove ``lit``'s annotations from the belief with its
    arguments when ``lit`` is ground; otherwise from the first belief that unifies with it
    (Jason renames the free variables apart first, so no belief is ever equal to it: the first
    one that unifies goes; and, as in Jason, the plan's own variables are not bound)."""
    if lit.ground:
        bb2, removed = bb.remove(lit)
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


def _change_plan(step: Step, i: Intention, im: IM, d: Deed, term: CodeTerm) -> None:
    """``+{ plan }`` adds a plan (``+>`` at the end), ``-{ plan }`` removes it, as Jason's
    parser turns them into ``.add_plan`` / ``.remove_plan``."""
    code = term.code
    if isinstance(code, Rule):  # +{ h :- b }: a rule in the belief base (-{ ... } removes it)
        change_rule(step, code, d.kind)
        proceed(step, i, advance(im))
        return
    if not isinstance(code, Plan):
        raise ReasoningError(
            "body_var_not_literal", "only a plan can be added or removed with + or -"
        )
    if d.kind in (
        DeedKind.ADD_BEL,
        DeedKind.ADD_BEL_BEGIN,
        DeedKind.ADD_BEL_END,
        DeedKind.ADD_BEL_NEW_FOCUS,
    ):
        step.plans = step.plans.add(code, at_end=d.kind is not DeedKind.ADD_BEL_BEGIN)
    elif isinstance(code.label, str):
        step.plans = step.plans.remove(code.label)
    else:
        kept = [p.plan for p in step.plans.plans if p.plan != code]
        step.plans = PlanLibrary.of(kept)
    proceed(step, i, advance(im))


def join_branches(step: Step, i: Intention, im: IM, f: Join) -> None:
    """The end of a fork's branch: the ``|&|``/``|||`` join decides whether the plan goes on."""
    if exec_join(step, i, im, f):
        proceed(step, i, advance(im))


ExecRule = Callable[[Step, Intention, IM, Any], None]

# ExecInt's sub-rules, by the kind of body formula (a new kind of formula goes here)
DEED_RULES: dict[DeedKind, ExecRule] = {
    DeedKind.ACHIEVE: achv_gl,
    DeedKind.ACHIEVE_NEW_FOCUS: achv_gl_new_focus,
    DeedKind.TEST: tst_gl,
    DeedKind.ACTION: action,
    DeedKind.INTERNAL_ACTION: int_act,
    DeedKind.CONSTRAINT: constraint,
    DeedKind.ADD_BEL: add_bel,
    DeedKind.ADD_BEL_BEGIN: add_bel,
    DeedKind.ADD_BEL_END: add_bel,
    DeedKind.ADD_BEL_NEW_FOCUS: add_bel,
    DeedKind.DEL_ADD_BEL: add_bel,
    DeedKind.DEL_BEL: del_bel,
    DeedKind.DEL_BEL_NEW_FOCUS: del_bel,
}
FORMULA_RULES: dict[type, ExecRule] = {
    If: exec_if,
    While: exec_while,
    Loop: exec_while,
    For: exec_for,
    ForEach: exec_for,
    Fork: exec_fork,
    Join: join_branches,
}
