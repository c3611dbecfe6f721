"""Errors raised while reasoning: each becomes a failure of the intention that caused it.

Jason turns them into the ``-!g`` failure event with ``error(...)`` and ``error_msg(...)``
annotations; ``error`` names the error class. For internal actions the rule is Jason's
(``TransitionSystem`` and ``JasonException``): an action that answers false, or no answer, fails
with ``ia_failed`` and an empty message; one that throws a ``JasonException`` fails with that
exception's error, ``internal_action`` unless it names another (``wrong_arguments``), and its
message; any other exception with ``unknown``.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "IA_FAILED",
    "INTERNAL_ACTION",
    "UNKNOWN",
    "WRONG_ARGUMENTS",
    "ReasoningError",
    "RecursionLimit",
]

# an internal action answered false (or gave no answer)
IA_FAILED = "ia_failed"
# an internal action threw a JasonException (the exception's default error)
INTERNAL_ACTION = "internal_action"
# an internal action's arguments are wrong (JasonException.createWrongArgument...)
WRONG_ARGUMENTS = "wrong_arguments"
# an internal action threw something other than a JasonException
UNKNOWN = "unknown"


class ReasoningError(Exception):
    """A body formula could not be executed: ``kind`` is Jason's error atom; ``annots`` are
    more annotations for the failure event (the arguments of ``.fail``)."""

    def __init__(self, kind: str, message: str, annots: tuple[Any, ...] = ()) -> None:
        super().__init__(message)
        self.kind = kind
        self.message = message
        self.annots = annots


class RecursionLimit(ReasoningError):
    """A query went deeper than the limit through rules (runaway recursion): ``rule`` is the
    predicate indicator of the rule it was entering (``p/1``)."""

    def __init__(self, rule: str, depth: int) -> None:
        super().__init__(
            "recursion_limit",
            f"a query went deeper than {depth} nested rule calls, calling {rule}: "
            "is the rule recursing without end? (the limit is AgentConfig.max_depth)",
        )
        self.rule = rule
