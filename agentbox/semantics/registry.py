"""The registry of internal actions and arithmetic functions.

Three tables, filled by the modules of :mod:`agentbox.semantics.stdlib` and by users:

- ``QUERY_ACTIONS``: internal actions that only answer (``.member``, ``.length``...): usable in
  plan contexts, rules and bodies; ``fn(args, subst, query) -> iterator of substitutions``,
  ``args`` as written (not yet instantiated).
- ``BODY_ACTIONS``: internal actions with effects (``.print``, ``.send``, ``.wait``...), usable
  in plan bodies; ``fn(call) -> True | False | iterator of substitutions`` (see
  :class:`agentbox.semantics.calls.Call`). As in Jason they also run in plan contexts and
  rules, except those registered with ``context=False`` (listed in ``NOT_IN_CONTEXT``: the
  ones that suspend or change the current intention, like Jason's whose
  ``canBeUsedInContext`` is false).
- ``FUNCTIONS``: arithmetic functions (``math.sqrt``, ``.length``...);
  ``fn(args, query) -> term``, called with ground arguments, or as soon as they are used for
  those registered with ``unground=True`` (Jason's ``allowUngroundTerms``: ``.count(b(_))``;
  see :func:`takes_unground`).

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
from agentbox.semantics.errors import UNKNOWN, ReasoningError

__all__ = [
    "BODY_ACTIONS",
    "EAGER_ANSWERS",
    "FUNCTIONS",
    "NOT_IN_CONTEXT",
    "QUERY_ACTIONS",
    "body_action",
    "function",
    "internal_action",
    "mark_unground",
    "takes_unground",
]

QUERY_ACTIONS: dict[str, Callable[..., Iterator[Any]]] = {}
BODY_ACTIONS: dict[str, Callable[..., Any]] = {}
FUNCTIONS: dict[tuple[str, int], Callable[[tuple[Term, ...], Any], Term]] = {}
NOT_IN_CONTEXT: set[str] = set()

_UNGROUND = "agentbox_unground"  # the attribute marking a function of unground arguments

F = TypeVar("F", bound=Callable[..., Any])


def internal_action(*names: str) -> Callable[[F], F]:
    """Register a query internal action (no side effects) under ``names``."""

    def register(fn: F) -> F:
        for name in names:
            QUERY_ACTIONS[name] = _guarded_query(name, fn)
        return fn

    return register


def _as_reasoning_error(name: str, e: Exception) -> ReasoningError:
    """An action's unexpected exception as the failure Jason makes of it (its TransitionSystem
    gives an exception other than a JasonException ``error(unknown)``): too few arguments as
    Jason's ``wrong_arguments``."""
    if isinstance(e, IndexError):
        return ReasoningError(
            "wrong_arguments",
            f"The internal action '{name}' has not received the required number of argument(s).",
        )
    return ReasoningError(UNKNOWN, f"{name}: {type(e).__name__}: {e}")


# the iterators of answers computed at once (``iter((s,))``): nothing can fail while reading them
EAGER_ANSWERS: tuple[type, ...] = (type(iter(())), type(iter([])))


def _guarded_query(name: str, fn: Callable[..., Iterator[Any]]) -> Callable[..., Iterator[Any]]:
    def guarded(args: Any, s: Any, q: Any) -> Iterator[Any]:
        try:
            answers = fn(args, s, q)
        except ReasoningError:
            raise
        except Exception as e:
            raise _as_reasoning_error(name, e) from e
        if type(answers) in EAGER_ANSWERS:  # answers computed already: no wrapper needed
            return answers
        return _guarded_answers(name, answers)

    guarded.__wrapped__ = fn  # type: ignore[attr-defined]
    guarded.__doc__ = fn.__doc__
    return guarded


def _guarded_answers(name: str, answers: Iterator[Any]) -> Iterator[Any]:
    """The answers of a lazy internal action, its unexpected exceptions made failures."""
    try:
        yield from answers
    except ReasoningError:
        raise
    except Exception as e:
        raise _as_reasoning_error(name, e) from e


def _guarded_body(name: str, fn: Callable[..., Any]) -> Callable[..., Any]:
    def guarded(call: Any) -> Any:
        try:
            result = fn(call)
        except ReasoningError:
            raise
        except Exception as e:
            raise _as_reasoning_error(name, e) from e
        if result is True or result is False or result is None:
            return result
        return _guarded_query(name, lambda *_: result)(None, None, None)

    guarded.__wrapped__ = fn  # type: ignore[attr-defined]
    guarded.__doc__ = fn.__doc__
    return guarded


def body_action(*names: str, context: bool = True) -> Callable[[F], F]:
    """Register an internal action with effects, usable in plan bodies, under ``names``;
    ``context=False``: not in plan contexts and rules."""

    def register(fn: F) -> F:
        for name in names:
            BODY_ACTIONS[name] = _guarded_body(name, fn)
            if context:
                NOT_IN_CONTEXT.discard(name)
            else:
                NOT_IN_CONTEXT.add(name)
        return fn

    return register


def function(name: str, *arities: int, unground: bool = False) -> Callable[[F], F]:
    """Register an arithmetic function ``name`` taking each of ``arities`` arguments;
    ``unground=True``: called even when its arguments have free variables."""

    def register(fn: F) -> F:
        for arity in arities:
            FUNCTIONS[(name, arity)] = fn
        if unground:
            mark_unground(fn)
        return fn

    return register


def mark_unground(fn: F) -> F:
    """Mark the function ``fn`` as taking unground arguments (see :func:`function`)."""
    setattr(fn, _UNGROUND, True)
    return fn


def takes_unground(fn: object) -> bool:
    """Whether the function ``fn`` is called even when its arguments have free variables."""
    return getattr(fn, _UNGROUND, False) is True
