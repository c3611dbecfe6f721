"""Receiving messages (the ProcMsg rule) and sending them, with Jason's performatives.

Jason implements most performatives in AgentSpeak (its ``kqmlPlans.asl``); agentbox handles
them directly with the same effects:

| performative | effect on the receiver |
| --- | --- |
| ``tell`` | believes the content, annotated ``source(Sender)`` (event ``+c``) |
| ``untell`` | stops believing it from that source (event ``-c``) |
| ``achieve`` | adopts the goal ``!c[source(Sender)]`` (a new intention) |
| ``unachieve`` | drops the goal ``c`` (events and intentions) |
| ``askOne`` | answers ``tell`` with the first answer to the query ``c``, else ``untell c`` |
| ``askAll`` | answers ``tell`` with the list of all answers |
| ``tellHow`` | adds the plan(s) given (plan terms or their text) |
| ``untellHow`` | removes the plan with the given label |
| ``askHow`` | answers ``tellHow`` with the plans relevant to the given trigger |

A reply to a question (``in_reply_to`` set) resumes the intention that asked, binding the
fourth argument of its ``.send``. One difference: Jason answers ``askOne`` through a test goal,
so its ``+?c`` plans could answer; agentbox answers from beliefs and rules only.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from agentbox.lang.ast import CodeTerm, Deed, ListTerm, Plan, String, Struct, Term, Trigger, TriggerOp, TriggerType, atom
from agentbox.lang.order import sorted_annots
from agentbox.semantics.beliefs import source
from agentbox.semantics.logic import solve, solve_first
from agentbox.semantics.state import Event, Message
from agentbox.semantics.terms import resolve, unify

if TYPE_CHECKING:
    from agentbox.semantics.step import Step

__all__ = ["PERFORMATIVES", "handle_message", "send"]

PERFORMATIVES = frozenset(
    {"tell", "untell", "achieve", "unachieve", "askOne", "askAll", "tellHow", "untellHow", "askHow", "signal"}
)


def send(step: Step, receiver: str, ilf: str, content: Term, in_reply_to: str | None = None) -> str:
    """Queue a message for delivery; its identifier."""
    step.msg_seq += 1
    msg_id = f"mid{step.msg_seq}"
    step.sent += (Message(step.config.name, receiver, ilf, content, msg_id, in_reply_to),)
    return msg_id


def _with_source(content: Term, sender: str) -> Term:
    if type(content) is Struct:
        lit: Struct = content  # type: ignore[assignment]
        return lit.with_annots(sorted_annots((*lit.annots, source(sender))))
    return content


def handle_message(step: Step, msg: Message) -> None:
    """ProcMsg for one message (see the table above)."""
    sender = "self" if msg.sender == step.config.name else msg.sender
    if msg.in_reply_to is not None:
        for idx, w in enumerate(step.waiting):
            if w.reason == "answer" and w.key == msg.in_reply_to:
                step.waiting = step.waiting[:idx] + step.waiting[idx + 1 :]
                _resume_asker(step, w.intention, msg, sender)
                return
        return  # an answer nobody waits for (any more)
    ilf = msg.ilf
    content = msg.content
    q = step.query
    if ilf == "tell":
        if type(content) is Struct:
            bb, added = step.beliefs.add(_with_source(content, sender))  # type: ignore[arg-type]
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
        if type(content) is Struct:
            lit = _with_source(content, sender)
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit)),)
    elif ilf == "unachieve":
        from agentbox.semantics.stdlib.intentions import drop_desire

        drop_desire(step, content, None)
    elif ilf == "askOne":
        answer = solve_first(content, {}, q)
        if answer is None:
            send(step, msg.sender, "untell", content, msg.msg_id)
        else:
            send(step, msg.sender, "tell", resolve(content, answer, q), msg.msg_id)
    elif ilf == "askAll":
        answers = ListTerm(tuple(resolve(content, a, q) for a in solve(content, {}, q)))
        send(step, msg.sender, "tell", answers, msg.msg_id)
    elif ilf == "tellHow":
        for plan in _plans_in(content):
            step.plans = step.plans.add(plan)
    elif ilf == "untellHow":
        label = content.value if type(content) is String else getattr(content, "functor", None)  # type: ignore[attr-defined]
        if isinstance(label, str):
            step.plans = step.plans.remove(label)
    elif ilf == "askHow":
        trigger = _trigger_in(content)
        found: list[Term] = []
        if trigger is not None:
            for p in step.plans.candidates(trigger.op, trigger.type, trigger.literal):
                if unify(p.literal, trigger.literal, {}, q) is not None:
                    found.append(CodeTerm(p.plan))
        send(step, msg.sender, "tellHow", ListTerm(tuple(found)), msg.msg_id)
    elif ilf == "signal":
        if type(content) is Struct:
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, _with_source(content, sender))),)  # type: ignore[arg-type]


def _resume_asker(step: Step, intention: object, msg: Message, sender: str) -> None:
    from agentbox.semantics.rules import _advance, _continue
    from agentbox.semantics.state import Intention

    assert isinstance(intention, Intention)
    im = intention.top
    f = im.body.formula if im.body is not None else None
    if not isinstance(f, Deed) or type(f.term) is not Struct or len(f.term.args) < 4:
        _continue(step, intention, _advance(im))
        return
    question = resolve(f.term.args[1], im.subst, step.query)
    content = msg.content
    if msg.ilf == "untell" and question == atom("askOne"):
        content = atom("false")
    elif type(content) is Struct:
        content = _with_source(content, sender)
    elif type(content) is ListTerm and question == atom("askAll"):
        content = ListTerm(tuple(_with_source(t, sender) for t in content.items))  # type: ignore[attr-defined]
    s = unify(f.term.args[3], content, im.subst, step.query)
    if s is None:
        from agentbox.semantics.rules import generate_goal_deletion

        generate_goal_deletion(step, intention, "ask_failed", "the answer does not unify with the fourth argument of .send", f)
        return
    _continue(step, intention, _advance(im, s))


def _plans_in(content: Term) -> list[Plan]:
    items = content.items if type(content) is ListTerm else (content,)  # type: ignore[attr-defined]
    plans: list[Plan] = []
    for t in items:
        if type(t) is CodeTerm and isinstance(t.code, Plan):
            plans.append(t.code)
        elif type(t) is String:
            from agentbox.lang.parser import parse_plan

            plans.append(parse_plan(t.value, "<tellHow>"))
    return plans


def _trigger_in(content: Term) -> Trigger | None:
    if type(content) is CodeTerm:
        code = content.code
        if isinstance(code, Trigger):
            return code
        if isinstance(code, tuple) and len(code) == 1 and isinstance(code[0], Deed):
            from agentbox.lang.ast import DeedKind

            d = code[0]
            if d.kind is DeedKind.ADD_BEL:
                return Trigger(TriggerOp.ADD, TriggerType.BELIEF, d.term)
            if d.kind is DeedKind.DEL_BEL:
                return Trigger(TriggerOp.DEL, TriggerType.BELIEF, d.term)
    if type(content) is String:
        from agentbox.lang.parser import parse_term

        parsed = parse_term("{" + content.value + "}")
        return _trigger_in(parsed)
    return None
