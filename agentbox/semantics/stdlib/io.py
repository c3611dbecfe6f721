"""Console output: ``.print``, ``.println``, ``.printf``."""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import String, Term, Var
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.registry import body_action
from agentbox.semantics.stdlib.formatting import FormatError, java_format
from agentbox.semantics.stdlib.terms import wrong_argument
from agentbox.semantics.stdlib.text import text_of


def _print_text(t: Term, heap: Any) -> str:
    # Jason's println.argsToString: a free variable shows as its name then "<no-value>"
    if type(t) is Var:
        return text_of(t, heap) + "<no-value>"
    return text_of(t, heap)


@body_action(".print", ".println")
def print_(call: Call) -> bool:
    """``.print(T1, ..., Tn)``: the terms' text, run together, as one line of the agent's
    console output (``[agent] text``)."""
    heap = call.step.heap
    call.output("".join(_print_text(a, heap) for a in call.args))
    return True


@body_action(".printf")
def printf(call: Call) -> bool:
    """``.printf(Format, A1, ..., An)``: the arguments formatted as Java's ``String.format``
    does (``%s %S %b %d %x %X %f %e %E %n %%``, flags, widths, precisions), as one output
    entry (a ``%n`` in it is a line break, as in Jason)."""
    args = call.args
    if not args:
        raise ReasoningError(
            "wrong_arguments",
            "The internal action '.printf' has not received the required number of argument(s). "
            "At least one argument is expected.",
        )
    if type(args[0]) is not String:
        raise wrong_argument(".printf", "first argument must be a string (the format)")
    try:
        text = java_format(args[0].value, args[1:], call.step.heap)
    except FormatError as e:
        raise ReasoningError(INTERNAL_ACTION, f".printf: {e}") from None
    call.output(text)
    return True
