"""The directory facilitator: ``.df_register``, ``.df_deregister``, ``.df_search``,
``.df_subscribe`` (Jason's ``jason/stdlib/df_*.java``).

The directory is the multi-agent run's (:mod:`agentbox.runtime.directory`), reached through
the reasoning step; without one (a lone agent, the checker) these actions fail with
``internal_action``. A service is a term, optionally with a type (``.df_register(sell(book), shop)``),
kept as its text as Jason keeps it; searches answer with the providers in name order.
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import ListTerm, String, Term, atom
from agentbox.lang.printer import jason_text
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.registry import body_action
from agentbox.semantics.stdlib.terms import check_arity

__all__: list[str] = []


def _directory(call: Call, name: str) -> Any:
    d = call.step.services
    if d is None:
        raise ReasoningError(
            INTERNAL_ACTION,
            f"{name}: there is no directory facilitator (it needs a multi-agent run)",
        )
    return d


def _service(args: tuple[Term, ...]) -> str:
    """The service the arguments name, as its text (with its type after a ``/`` when given):
    Jason's directory keeps services as text, so ``initiator`` and ``"initiator"`` agree."""
    return "/".join(a.value if type(a) is String else jason_text(a) for a in args)


@body_action(".df_register")
def df_register(call: Call) -> bool:
    """``.df_register(S)``, ``.df_register(S, T)``: the agent provides the service S."""
    check_arity(".df_register", call.args, 1, 2)
    _directory(call, ".df_register").register(call.step.config.name, _service(call.args))
    return True


@body_action(".df_deregister")
def df_deregister(call: Call) -> bool:
    """``.df_deregister(S)``, ``.df_deregister(S, T)``: the agent no longer provides S."""
    check_arity(".df_deregister", call.args, 1, 2)
    _directory(call, ".df_deregister").deregister(call.step.config.name, _service(call.args))
    return True


@body_action(".df_search")
def df_search(call: Call) -> bool:
    """``.df_search(S, L)``, ``.df_search(S, T, L)``: L is the list of the providers of S."""
    args = call.args
    check_arity(".df_search", args, 2, 3)
    found = _directory(call, ".df_search").search(_service(args[:-1]))
    return call.bind(len(args) - 1, ListTerm(tuple(atom(a) for a in found)))


@body_action(".df_subscribe")
def df_subscribe(call: Call) -> bool:
    """``.df_subscribe(S)``, ``.df_subscribe(S, T)``: the agent is told ``provider(A, S)`` by
    ``df`` for each provider of S, those there now and those to come."""
    check_arity(".df_subscribe", call.args, 1, 2)
    _directory(call, ".df_subscribe").subscribe(call.step.config.name, _service(call.args))
    return True
