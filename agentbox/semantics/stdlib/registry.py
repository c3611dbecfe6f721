"""The registry of internal actions and arithmetic functions.

Three tables, filled by the modules of :mod:`agentbox.semantics.stdlib` and by users:

- ``QUERY_ACTIONS``: internal actions that only answer (``.member``, ``.length``...): usable in
  plan contexts, rules and bodies; ``fn(args, subst, query) -> iterator of substitutions``,
  ``args`` as written (not yet instantiated).
- ``BODY_ACTIONS``: internal actions with effects (``.print``, ``.send``, ``.wait``...), usable
  in plan bodies; ``fn(call) -> True | False | iterator of substitutions`` (see
  :class:`agentbox.semantics.calls.Call`).
- ``FUNCTIONS``: arithmetic functions (``math.sqrt``, ``.length``...);
  ``fn(args, query) -> term``, called with ground arguments.

Users add their own with the decorators, e.g.::

    from agentbox import internal_action

    @internal_action("nav.range")
    def nav_range(args, subst, query):
        ...  # yield substitutions
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, TypeVar

from agentbox.lang.ast import Term

__all__ = [
    "BODY_ACTIONS",
    "FUNCTIONS",
    "QUERY_ACTIONS",
    "body_action",
    "function",
    "internal_action",
]

QUERY_ACTIONS: dict[str, Callable[..., Iterator[Any]]] = {}
BODY_ACTIONS: dict[str, Callable[..., Any]] = {}
FUNCTIONS: dict[tuple[str, int], Callable[[tuple[Term, ...], Any], Term]] = {}

F = TypeVar("F", bound=Callable[..., Any])


def internal_action(*names: str) -> Callable[[F], F]:
    """Register a query internal action (no side effects) under ``names``."""

    def register(fn: F) -> F:
        for name in names:
            QUERY_ACTIONS[name] = fn
        return fn

    return register


def body_action(*names: str) -> Callable[[F], F]:
    """Register an internal action with effects, usable in plan bodies, under ``names``."""

    def register(fn: F) -> F:
        for name in names:
            BODY_ACTIONS[name] = fn
        return fn

    return register


def function(name: str, *arities: int) -> Callable[[F], F]:
    """Register an arithmetic function ``name`` taking each of ``arities`` arguments."""

    def register(fn: F) -> F:
        for arity in arities:
            FUNCTIONS[(name, arity)] = fn
        return fn

    return register
