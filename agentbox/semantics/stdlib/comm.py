"""Communication and identity: ``.send``, ``.broadcast``, ``.my_name``.

Messages leave the agent in the transition (``Transition.sent``); the runtime delivers them.
A broadcast is sent to ``"*"`` and the runtime gives it to every other agent. When the agent
knows the names of the agents of its system (``AgentConfig.agents``, set by the runner), a
``.send`` to any other name fails with ``error(receiver_not_found)``, as in Jason.
"""

from __future__ import annotations

from agentbox.lang.ast import ListTerm, Number, String, Struct, Term, atom
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.messages import PERFORMATIVES, send
from agentbox.semantics.stdlib.registry import body_action

__all__ = ["BROADCAST"]

BROADCAST = "*"
_ASKS = frozenset({"askOne", "askAll", "askHow"})


def _receivers(t: Term) -> list[str]:
    if type(t) is ListTerm:
        return [r for item in t.items for r in _receivers(item)]
    if type(t) is Struct and not t.args:
        return [t.functor]
    if type(t) is String:
        return [t.value]
    from agentbox.lang.printer import format_term

    raise ReasoningError(
        "ia_failed", f".send: {format_term(t)} is not an agent name (or a list of names)"
    )


def _performative(t: Term) -> str:
    if type(t) is Struct and not t.args and t.functor in PERFORMATIVES:
        return t.functor
    from agentbox.lang.printer import format_term

    raise ReasoningError(
        "ia_failed",
        f".send: unknown performative {format_term(t)} (use one of {', '.join(sorted(PERFORMATIVES))})",
    )


@body_action(".send", context=False)
def send_action(call: Call) -> bool:
    """``.send(Receiver, Performative, Content)``; with a fourth argument, a question
    (``askOne``, ``askAll``, ``askHow``) waits for the answer and binds it; a fifth is a timeout
    in milliseconds, after which the answer is ``timeout``. ``self`` is the agent itself."""
    args = call.args
    if len(args) < 3:
        raise ReasoningError("ia_failed", ".send needs a receiver, a performative and a content")
    step = call.step
    me = step.config.name
    known = step.config.agents
    receivers = [me if r == "self" else r for r in _receivers(args[0])]
    ilf = _performative(args[1])
    content = args[2]
    synchronous = len(args) >= 4 and ilf in _ASKS
    ids: list[str] = []
    for r in receivers:
        if known is not None and r not in known:
            # Jason's sendMsg throws ReceiverNotFoundException (the messages before it are sent)
            raise ReasoningError(
                "receiver_not_found", f"Receiver '{r}' does not exist! Could not send {ilf} to it"
            )
        ids.append(send(step, r, ilf, content, sync=synchronous))
    if synchronous and ids:
        until = 0
        if len(args) >= 5 and type(args[4]) is Number:
            until = call.clock + int(args[4].value)
        call.suspend("answer", until, ids[0])
    return True


@body_action(".broadcast", context=False)
def broadcast(call: Call) -> bool:
    """``.broadcast(Performative, Content)``: send to every other agent."""
    if len(call.args) != 2:
        raise ReasoningError("ia_failed", ".broadcast needs a performative and a content")
    send(call.step, BROADCAST, _performative(call.args[0]), call.args[1])
    return True


@body_action(".my_name")
def my_name(call: Call) -> bool:
    """``.my_name(N)``: ``N`` is this agent's name."""
    return call.bind(0, atom(call.name))
