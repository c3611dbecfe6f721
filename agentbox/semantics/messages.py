"""Receiving messages (the ProcMsg rule) and sending them, with Jason's performatives.

As in Jason (``TransitionSystem.applyProcMsg``), a literal told, to achieve or signalled is
handled in ProcMsg itself; any other message becomes the goal
``!kqml_received(Sender, Performative, Content, MsgId)``, which plans handle — the agent's
own, then the default plans of :mod:`agentbox.semantics.kqml` (Jason's ``kqmlPlans.asl``),
taking reasoning cycles as Jason's do. An agent with plans of its own for
``+!kqml_received`` gets every message that way. The default plans give these effects:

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
without one is handled as any other message: a ``tell`` is believed. The answer to ``askOne
c`` is the first belief matching ``c``, with its annotations but ``source(self)``; without one,
the test goal ``?c[source(Sender)]`` (which ``+?c`` plans may answer). The asker sees it with
the answerer as source, nested: ``v(1)[source(listener)[source(sender)]]``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from agentbox.lang.ast import (
    CodeTerm,
    Deed,
    ListTerm,
    String,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    Var,
    atom,
)
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.order import sorted_annots
from agentbox.lang.parser import parse_term
from agentbox.semantics.failure import generate_goal_deletion
from agentbox.semantics.kernel import advance, proceed
from agentbox.semantics.literals import fresh_names, name_anonymous
from agentbox.semantics.state import Event, Intention, Message, Waiting
from agentbox.semantics.terms import free_vars, resolve, substitute, unify

if TYPE_CHECKING:
    from agentbox.semantics.step import Step

__all__ = [
    "KQML_RECEIVED",
    "PERFORMATIVES",
    "handle_message",
    "has_user_kqml_plans",
    "nested_source",
    "send",
    "trigger_in",
]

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


def nested_source(content: Term, src: Term) -> Term:
    """Jason's ``.add_nested_source``: a literal's ``source`` annotations become those of a new
    ``source(src)`` (``v(1)[source(bob)]`` from alice is ``v(1)[source(alice)[source(bob)]]``);
    a list, each member; anything else as it is."""
    if type(content) is ListTerm:
        return ListTerm(tuple(nested_source(t, src) for t in content.items))
    if type(content) is Struct:
        lit: Struct = content
        if not lit.annots:  # the usual message: just the new source
            return lit.with_annots((Struct("source", (src,)),))
        old = tuple(a for a in lit.annots if type(a) is Struct and a.functor == "source")
        rest = tuple(a for a in lit.annots if not (type(a) is Struct and a.functor == "source"))
        return lit.with_annots(sorted_annots((*rest, Struct("source", (src,), sorted_annots(old)))))
    return content


def _with_source(content: Term, sender: str) -> Term:
    return nested_source(content, atom(sender))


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
    if type(content) is Struct and not has_user_kqml_plans(step):
        # Jason's shortcut past its kqmlPlans (TransitionSystem.applyProcMsg): a literal told,
        # asked to be achieved or signalled is handled at once
        if ilf == "tell":
            bb, added = step.beliefs.add(_with_source(content, sender))  # type: ignore[arg-type]
            step.set_beliefs(bb)
            if added is not None:
                step.added += (added,)
                step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, added)),)
            return
        if ilf == "achieve":
            lit = _with_source(content, sender)
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit)),)
            return
        if ilf == "signal":
            lit = _with_source(content, sender)
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, lit)),)
            return
    # anything else is the goal !kqml_received(Sender, Performative, Content, MsgId), which
    # the agent's plans handle — its own first, then the default ones (agentbox.semantics.kqml)
    if not content.ground:
        # Jason's anonymous variables are variables: an answer binds them (``askOne t2(_)``
        # answered by a plan for ``+?t2(X)`` gives ``t2(20)``); here they are named, #1...
        named = name_anonymous(content, {})
        content = substitute(named, fresh_names(free_vars(named)))
    received = Struct(KQML_RECEIVED, (atom(sender), atom(ilf), content, atom(msg.msg_id)))
    step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, received)),)


KQML_RECEIVED = "kqml_received"


def has_user_kqml_plans(step: Step) -> bool:
    """The agent has plans of its own for ``+!kqml_received(...)`` (then, as in Jason, every
    message goes through them)."""
    return step.plans.has_own_candidate(TriggerOp.ADD, TriggerType.ACHIEVE, _KQML_EVENT)


_KQML_EVENT = Struct(KQML_RECEIVED, (Var("S"), Var("P"), Var("C"), Var("M")))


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
    im = intention.top
    f = _asking(intention)
    if f is None:
        proceed(step, intention, advance(im))
        return
    content = answers if answers is not None else _answer(step, intention, msg, sender)
    s = unify(f.args[3], content, im.subst, step.query)
    if s is None:
        generate_goal_deletion(
            step,
            intention,
            "ask_failed",
            "the answer does not unify with the fourth argument of .send",
            im.body.formula if im.body is not None else None,
        )
        return
    proceed(step, intention, advance(im, s))


def trigger_in(content: Term) -> Trigger | None:
    """The trigger a term names: a trigger term (``{+!g}``, ``{+b}``) or its text (``"+!g"``);
    None when it names none."""
    if type(content) is CodeTerm:
        return content.as_trigger()
    if type(content) is String:
        try:
            parsed = parse_term("{" + content.value + "}")
        except AgentSpeakSyntaxError:
            return None
        return trigger_in(parsed)
    return None
