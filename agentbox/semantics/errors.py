"""Errors raised while reasoning: each becomes a failure of the intention that caused it.

Jason turns them into the ``-!g`` failure event with ``error(...)`` and ``error_msg(...)``
annotations; ``error`` names the error class (``ia_failed``, ``arith_error``...).
"""

from __future__ import annotations

from typing import Any

__all__ = ["ReasoningError", "RecursionLimit"]


class ReasoningError(Exception):
    """A body formula could not be executed: ``kind`` is Jason's error atom; ``annots`` are
    more annotations for the failure event (the arguments of ``.fail``)."""

    def __init__(self, kind: str, message: str, annots: tuple[Any, ...] = ()) -> None:
        super().__init__(message)
        self.kind = kind
        self.message = message
        self.annots = annots


class RecursionLimit(ReasoningError):
    """A query went deeper than the limit through rules (runaway recursion)."""

    def __init__(self, rule: str, depth: int) -> None:
        super().__init__(
            "recursion_limit",
            f"query went deeper than {depth} rule calls (last rule: {rule}); "
            "is a rule recursing without end?",
        )
        self.rule = rule
