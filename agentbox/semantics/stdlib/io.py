"""Console output: ``.print``, ``.println``, ``.printf``."""

from __future__ import annotations

from agentbox.lang.ast import String, Term
from agentbox.lang.printer import format_term
from agentbox.semantics.calls import Call
from agentbox.semantics.stdlib.registry import body_action

__all__ = ["text_of"]


def text_of(t: Term) -> str:
    """How ``.print`` shows a term: strings without quotes, other terms as Jason writes them."""
    if type(t) is String:
        return t.value  # type: ignore[attr-defined,no-any-return]
    return format_term(t)


@body_action(".print", ".println")
def print_(call: Call) -> bool:
    """``.print(T1, ..., Tn)``: the terms' text, run together, as one line of the agent's
    console output (``[agent] text``)."""
    call.output("".join(text_of(a) for a in call.args))
    return True
