"""Console output: ``.print``, ``.println``, ``.printf``."""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import String, Term
from agentbox.lang.printer import jason_text
from agentbox.semantics.calls import Call
from agentbox.semantics.stdlib.collections import format_with_heap
from agentbox.semantics.stdlib.registry import body_action

__all__ = ["text_of"]


def text_of(t: Term, heap: Any = None) -> str:
    """How ``.print`` shows a term: strings without quotes, other terms as Jason's
    ``toString`` writes them (``(5 > 10)``), and the sets, queues and maps of ``heap`` (the
    agent's objects) by their contents as Jason shows them (``{a,b}``, ``[a, b]``,
    ``{k->v}``)."""
    if type(t) is String:
        return t.value
    if heap:
        return format_with_heap(t, heap, jason_text)
    return jason_text(t)


@body_action(".print", ".println")
def print_(call: Call) -> bool:
    """``.print(T1, ..., Tn)``: the terms' text, run together, as one line of the agent's
    console output (``[agent] text``)."""
    heap = call.step.heap
    call.output("".join(text_of(a, heap) for a in call.args))
    return True
