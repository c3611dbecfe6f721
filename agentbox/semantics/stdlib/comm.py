"""Communication and identity: ``.send``, ``.broadcast``, ``.my_name``.

Messages leave the agent in the transition (``Transition.sent``); the runtime delivers them.
A broadcast is sent to ``"*"`` and the runtime gives it to every other agent. When the agent
knows the names of the agents of its system (``AgentConfig.agents``, set by the runner), a
``.send`` to any other name fails with ``error(receiver_not_found)``, as in Jason.
"""

from __future__ import annotations

from agentbox.lang.ast import ListTerm, Number, String, Struct, Term, atom
from agentbox.lang.printer import jason_text
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.messages import PERFORMATIVES, Answers, send
from agentbox.semantics.registry import body_action
from agentbox.semantics.stdlib.terms import check_arity, wrong_argument

__all__ = ["BROADCAST"]

BROADCAST = "*"
_ASKS = frozenset({"askOne", "askAll", "askHow"})


def _receivers(t: Term) -> list[str]:
    # Jason's send.checkArguments and delegateSendToArch (jason/stdlib/send.java): an atom, a
    # string, or a list of them
    if type(t) is ListTerm:
        return [_receiver(item, t) for item in t.items]
    if (type(t) is Struct and not t.args) or type(t) is String:
        return [_receiver(t, t)]
    raise wrong_argument(
        ".send",
        f"TO parameter ('{jason_text(t)}') must be an atom, a string or a list of receivers!",
    )


def _receiver(t: Term, arg: Term) -> str:
    if type(t) is Struct and not t.args:
        return t.functor
    if type(t) is String:
        return t.value
    raise ReasoningError(
        INTERNAL_ACTION, f".send: the receiver {jason_text(t)} in {jason_text(arg)} is not an atom"
    )


def _performative(t: Term, name: str) -> str:
    if type(t) is not Struct or t.args:
        if name == ".send":
            reason = f"illocutionary force parameter ('{jason_text(t)}') must be an atom!"
        else:
            reason = "illocutionary force argument must be an atom"
        raise wrong_argument(name, reason)
    if t.functor in PERFORMATIVES:
        return t.functor
    # Jason sends a message with any performative (its receiver handles it with user
    # kqml_received plans, which agentbox does not have): agentbox rejects it
    raise ReasoningError(
        INTERNAL_ACTION,
        f"{name}: unknown performative {jason_text(t)} (use one of {', '.join(sorted(PERFORMATIVES))})",
    )


@body_action(".send", context=False)
def send_action(call: Call) -> bool:
    """``.send(Receiver, Performative, Content)``; with a fourth argument, a question
    (``askOne``, ``askAll``, ``askHow``) waits for the answer and binds it; a fifth is a timeout
    in milliseconds, after which the answer is ``timeout``. A ``tell`` or ``untell`` with a
    fourth argument (a message identifier) is the reply to that message. ``self`` is the agent
    itself."""
    args = call.args
    check_arity(".send", args, 3, 5)
    step = call.step
    me = step.config.name
    known = step.config.agents
    receivers = [me if r == "self" else r for r in _receivers(args[0])]
    ilf = _performative(args[1], ".send")
    content = args[2]
    synchronous = len(args) >= 4 and ilf in _ASKS
    in_reply_to: str | None = None
    if len(args) >= 4 and ilf.startswith(("tell", "untell")):
        # jason/stdlib/send.java: "(un)tell ... with 4 args is a reply to" the message args[3]
        # (tellHow too: Message.isTell is a prefix test)
        mid = args[3]
        if type(mid) is not Struct or mid.args:
            raise ReasoningError(
                INTERNAL_ACTION,
                f"The Message ID ('{jason_text(mid)}') parameter of .send is not an atom!",
            )
        in_reply_to = mid.functor
    until = 0
    if synchronous and len(args) == 5:
        timeout = args[4]
        if type(timeout) is not Number:
            raise ReasoningError(
                INTERNAL_ACTION,
                f"The 5th parameter of .send must be a number (timeout) and not '{jason_text(timeout)}'!",
            )
        # a deadline of 0 would mean none: a timeout of 0 ends at the next check
        until = max(call.clock + int(timeout.value), 1)
    ids: list[str] = []
    for r in receivers:
        if known is not None and r not in known:
            # Jason's sendMsg throws ReceiverNotFoundException (the messages before it are sent)
            raise ReasoningError(
                "receiver_not_found", f"Receiver '{r}' does not exist! Could not send {ilf} to it"
            )
        ids.append(send(step, r, ilf, content, in_reply_to, sync=synchronous))
    if synchronous and ids:
        if type(args[0]) is ListTerm:  # asked of several: the list of their answers
            call.suspend("answer", until, Answers(tuple(ids)))
        else:
            call.suspend("answer", until, ids[0])
    return True


@body_action(".broadcast", context=False)
def broadcast(call: Call) -> bool:
    """``.broadcast(Performative, Content)``: send to every other agent."""
    check_arity(".broadcast", call.args, 2)
    send(call.step, BROADCAST, _performative(call.args[0], ".broadcast"), call.args[1])
    return True


@body_action(".my_name")
def my_name(call: Call) -> bool:
    """``.my_name(N)``: ``N`` is this agent's name."""
    return call.bind(0, atom(call.name))
