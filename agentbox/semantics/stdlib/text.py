"""The text of a term as ``.print`` and ``.printf``'s ``%s`` show it (shared by
:mod:`~agentbox.semantics.stdlib.io` and :mod:`~agentbox.semantics.stdlib.formatting`)."""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import String, Term
from agentbox.lang.printer import jason_text
from agentbox.semantics.stdlib.collections import format_with_heap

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
