"""Receiving messages (the ProcMsg rule) and sending them, with Jason's performatives.

Jason implements most performatives in AgentSpeak (its ``kqmlPlans.asl``); agentbox handles
them directly with the same effects:

| performative | effect on the receiver |
| --- | --- |
| ``tell`` | believes the content, annotated ``source(Sender)`` (event ``+c``); a list, each member |
| ``untell`` | stops believing it from that source (event ``-c``) |
| ``achieve`` | adopts the goal ``!c[source(Sender)]`` (a new intention); a list, each member |
| ``unachieve`` | drops the goal ``c`` (events and intentions) |
| ``askOne`` | answers ``tell`` with the first answer to the query ``c``, else ``untell c`` |
| ``askAll`` | answers ``tell`` with the list of all answers |
| ``tellHow`` | adds the plan(s) given (plan terms or their text) |
| ``untellHow`` | removes the plan with the given label |
| ``askHow`` | answers ``tellHow`` with the plans relevant to the given trigger |

A reply to a question asked with a fourth argument resumes the intention that asked, binding
that argument (a late reply, after the timeout, is ignored); the reply to a question asked
without one is handled as any other message: a ``tell`` is believed. Anonymous variables of a
question are answered like named ones (``askOne price(pear,_)`` gets ``price(pear,5)``). One
difference: Jason answers ``askOne`` through a test goal, so its ``+?c`` plans could answer;
agentbox answers from beliefs and rules only.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from agentbox.lang.ast import (
    CodeTerm,
    Deed,
    ListTerm,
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
from agentbox.semantics.beliefs import source
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import solve, solve_first
from agentbox.semantics.state import Event, Intention, Message, Waiting
from agentbox.semantics.terms import free_vars, resolve, substitute, unify

if TYPE_CHECKING:
    from agentbox.semantics.step import Step

__all__ = ["PERFORMATIVES", "handle_message", "send", "trigger_in"]

PERFORMATIVES = frozenset(
    {
        "tell",
        "untell",
        "achieve",
        "unachieve",
        "askOne",
        "askAll",
        "tellHow",
        "untellHow",
        "askHow",
        "signal",
    }
)


# Jason's prefix for the identifier of a question whose asker waits for the reply
SYNC_ASK = "samid"


def send(
    step: Step,
    receiver: str,
    ilf: str,
    content: Term,
    in_reply_to: str | None = None,
    sync: bool = False,
) -> str:
    """Queue a message for delivery; its identifier (``samid<n>`` for a question whose asker
    waits for the answer, ``mid<n>`` otherwise)."""
    step.msg_seq += 1
    msg_id = f"{SYNC_ASK if sync else 'mid'}{step.msg_seq}"
    step.sent += (Message(step.config.name, receiver, ilf, content, msg_id, in_reply_to),)
    return msg_id


def _with_source(content: Term, sender: str) -> Term:
    if type(content) is Struct:
        lit: Struct = content
        return lit.with_annots(sorted_annots((*lit.annots, source(sender))))
    return content


class Answers:
    """What a question sent to a list of receivers waits for: the answers still to come (the
    ids of the questions) and those received, in order. Jason collects them in the list that
    the asker's fourth argument gets once every receiver has answered (or at the timeout)."""

    __slots__ = ("got", "ids")

    def __init__(self, ids: tuple[str, ...], got: tuple[Term, ...] = ()) -> None:
        self.ids = ids
        self.got = got

    def __eq__(self, other: object) -> bool:
        return type(other) is Answers and self.ids == other.ids and self.got == other.got

    def __hash__(self) -> int:
        return hash((self.ids, self.got))


def handle_message(step: Step, msg: Message) -> None:
    """ProcMsg for one message (see the table above)."""
    sender = "self" if msg.sender == step.config.name else msg.sender
    reply_to = msg.in_reply_to
    if reply_to is not None:
        for idx, w in enumerate(step.waiting):
            if w.reason != "answer":
                continue
            key = w.key
            if key == reply_to:
                step.waiting = step.waiting[:idx] + step.waiting[idx + 1 :]
                _resume_asker(step, w.intention, msg, sender)
                return
            if type(key) is Answers and reply_to in key.ids:
                rest = step.waiting[:idx] + step.waiting[idx + 1 :]
                reply = _answer(step, w.intention, msg, sender)
                left = tuple(k for k in key.ids if k != reply_to)
                got = (*key.got, reply)
                if left:
                    step.waiting = (
                        *rest,
                        Waiting(w.intention, "answer", w.until, Answers(left, got)),
                    )
                else:
                    step.waiting = rest
                    _resume_asker(step, w.intention, msg, sender, ListTerm(got))
                return
        if reply_to.startswith(SYNC_ASK):
            return  # the asker no longer waits (timeout): Jason ignores the reply
        # the reply to an asynchronous question: an ordinary message
    ilf = msg.ilf
    content = msg.content
    q = step.query
    if ilf == "tell":
        # a list is told member by member (Jason's kqmlReceivedTellList)
        for told in content.items if type(content) is ListTerm else (content,):
            if type(told) is Struct:
                bb, added = step.beliefs.add(_with_source(told, sender))  # type: ignore[arg-type]
                step.set_beliefs(bb)
                if added is not None:
                    step.added += (added,)
                    step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, added)),)
    elif ilf == "untell":
        if type(content) is Struct:
            bb, removed = step.beliefs.remove(_with_source(content, sender))  # type: ignore[arg-type]
            step.set_beliefs(bb)
            if removed is not None:
                step.removed += (removed,)
                step.events += (Event(Trigger(TriggerOp.DEL, TriggerType.BELIEF, removed)),)
    elif ilf == "achieve":
        # a list is a goal per member (Jason's kqmlReceivedAchieveList)
        for goal in content.items if type(content) is ListTerm else (content,):
            if type(goal) is Struct:
                lit = _with_source(goal, sender)
                step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit)),)
    elif ilf == "unachieve":
        from agentbox.semantics.stdlib.intentions import drop_desire

        drop_desire(step, content, None)
    elif ilf == "askOne" or ilf == "askAll":
        query, back = _named(content)
        try:
            if ilf == "askOne":
                answer = solve_first(query, {}, q)
                if answer is None:
                    send(step, msg.sender, "untell", content, msg.msg_id)
                else:
                    send(
                        step,
                        msg.sender,
                        "tell",
                        _unnamed(resolve(query, answer, q), back),
                        msg.msg_id,
                    )
            else:
                every = tuple(_unnamed(resolve(query, a, q), back) for a in solve(query, {}, q))
                send(step, msg.sender, "tell", ListTerm(every), msg.msg_id)
        except ReasoningError as err:
            # Jason's kqmlError plan: the question is not answered
            step.outputs += (f"Communication error -- {err.kind}: {err.message}",)
    elif ilf == "tellHow":
        for plan in _plans_in(content):
            step.plans = step.plans.add(plan)
    elif ilf == "untellHow":
        label = content.value if type(content) is String else getattr(content, "functor", None)
        if isinstance(label, str):
            step.plans = step.plans.remove(label)
    elif ilf == "askHow":
        trigger = trigger_in(content)
        found: list[Term] = []
        if trigger is not None:
            for p in step.plans.candidates(trigger.op, trigger.type, trigger.literal):
                if unify(p.literal, trigger.literal, {}, q) is not None:
                    found.append(CodeTerm(p.plan))
        send(step, msg.sender, "tellHow", ListTerm(tuple(found)), msg.msg_id)
    elif ilf == "signal" and type(content) is Struct:
        step.events += (
            Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, _with_source(content, sender))),
        )


def _named(content: Term) -> tuple[Term, dict[str, Term]]:
    """The question with each anonymous variable (``_``, ``_X``: every occurrence distinct)
    made a named one, so that the answer binds it as Jason's does; and the renaming back, for
    what stays unbound."""
    if content.ground:
        return content, {}
    back: dict[str, Term] = {}
    return _name_anonymous(content, back), back


def _name_anonymous(t: Term, back: dict[str, Term]) -> Term:
    if t.ground:
        return t
    if type(t) is Var:
        if t.name[0] != "_":
            return t
        new = Var(f"#ask{len(back) + 1}", t.annots, t.negated, t.ns, t.loc)
        back[new.name] = Var("_")
        return new
    if type(t) is Struct:
        return Struct(
            t.functor,
            tuple(_name_anonymous(a, back) for a in t.args),
            sorted_annots(_name_anonymous(a, back) for a in t.annots) if t.annots else (),
            t.negated,
            t.ns,
            t.loc,
        )
    if type(t) is ListTerm:
        return ListTerm(
            tuple(_name_anonymous(i, back) for i in t.items),
            _name_anonymous(t.tail, back) if t.tail is not None else None,
            t.loc,
        )
    return t  # a formula (a & b...) keeps its anonymous variables


def _unnamed(t: Term, back: dict[str, Term]) -> Term:
    if not back or t.ground:
        return t
    left = {n: back[n] for n in free_vars(t) if n in back}
    return substitute(t, left) if left else t


def _asking(intention: Intention) -> Struct | None:
    """The ``.send(..., Answer)`` the intention waits at (None: it has no answer variable)."""
    im = intention.top
    f = im.body.formula if im.body is not None else None
    if not isinstance(f, Deed) or type(f.term) is not Struct or len(f.term.args) < 4:
        return None
    return f.term


def _answer(step: Step, intention: Intention, msg: Message, sender: str) -> Term:
    """The answer a reply gives the asker: ``false`` for an askOne nobody could answer, the
    content with the answerer as its source otherwise."""
    f = _asking(intention)
    question = resolve(f.args[1], intention.top.subst, step.query) if f is not None else None
    content = msg.content
    if msg.ilf == "untell" and question == atom("askOne"):
        return atom("false")
    if type(content) is Struct:
        return _with_source(content, sender)
    if type(content) is ListTerm and question == atom("askAll"):
        return ListTerm(tuple(_with_source(t, sender) for t in content.items))
    return content


def _resume_asker(
    step: Step, intention: Intention, msg: Message, sender: str, answers: Term | None = None
) -> None:
    """The asker goes on with the answer (or, asked of several, the list of ``answers``) in
    its ``.send``'s fourth argument."""
    from agentbox.semantics.rules import _advance, _continue

    im = intention.top
    f = _asking(intention)
    if f is None:
        _continue(step, intention, _advance(im))
        return
    content = answers if answers is not None else _answer(step, intention, msg, sender)
    s = unify(f.args[3], content, im.subst, step.query)
    if s is None:
        from agentbox.semantics.rules import generate_goal_deletion

        generate_goal_deletion(
            step,
            intention,
            "ask_failed",
            "the answer does not unify with the fourth argument of .send",
            im.body.formula if im.body is not None else None,
        )
        return
    _continue(step, intention, _advance(im, s))


def _plans_in(content: Term) -> list[Plan]:
    """The plans told by ``tellHow``: plan terms, or their text (text that is not a plan is
    left out, as Jason's kqmlPlans only log it)."""
    from agentbox.lang.errors import AgentSpeakSyntaxError
    from agentbox.lang.parser import parse_plan

    items = content.items if type(content) is ListTerm else (content,)
    plans: list[Plan] = []
    for t in items:
        if type(t) is CodeTerm and isinstance(t.code, Plan):
            plans.append(t.code)
        elif type(t) is String:
            try:
                plans.append(parse_plan(t.value, "<tellHow>"))
            except AgentSpeakSyntaxError:
                continue
    return plans


def trigger_in(content: Term) -> Trigger | None:
    """The trigger a term names: a trigger term (``{+!g}``, ``{+b}``) or its text (``"+!g"``);
    None when it names none."""
    if type(content) is CodeTerm:
        return content.as_trigger()
    if type(content) is String:
        from agentbox.lang.errors import AgentSpeakSyntaxError
        from agentbox.lang.parser import parse_term

        try:
            parsed = parse_term("{" + content.value + "}")
        except AgentSpeakSyntaxError:
            return None
        return trigger_in(parsed)
    return None
