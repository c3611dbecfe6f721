"""The standard order of terms, used to keep annotation sets sorted and by ``.sort``.

Variables < numbers < atoms < strings < structures < lists < other terms; structures compare
by arity, then functor, then arguments left to right, then annotations — the order Jason's
``.sort`` documents (``[5,10,b,c,casa,g,f(4),f(10),[3,4],[3,10]]``).
"""

from __future__ import annotations

from collections.abc import Iterable

from agentbox.lang.ast import ListTerm, Number, String, Struct, Term, Var

__all__ = ["order_key", "sorted_annots"]

# A key is a nested tuple whose first element ranks the kind of term.
Key = tuple[object, ...]


def order_key(t: Term) -> Key:
    """A sort key realising the standard order of terms."""
    tt = type(t)
    if tt is Number:
        return (1, t.value)  # type: ignore[attr-defined]
    if tt is Struct:
        s: Struct = t  # type: ignore[assignment]
        if not s.args and not s.annots and not s.negated and s.ns is None:
            return (2, s.functor)
        return (
            4,
            len(s.args),
            s.functor,
            tuple(order_key(a) for a in s.args),
            s.negated,
            tuple(order_key(a) for a in s.annots),
        )
    if tt is String:
        return (3, t.value)  # type: ignore[attr-defined]
    if tt is ListTerm:
        lt: ListTerm = t  # type: ignore[assignment]
        tail = () if lt.tail is None else (order_key(lt.tail),)
        return (5, tuple(order_key(i) for i in lt.items), tail)
    if tt is Var:
        return (0, t.name)  # type: ignore[attr-defined]
    return (6, type(t).__name__, repr(t))


def sorted_annots(annots: Iterable[Term]) -> tuple[Term, ...]:
    """``annots`` as Jason keeps them: sorted in the standard order, without duplicates."""
    unique = list(dict.fromkeys(annots))
    if len(unique) < 2:
        return tuple(unique)
    unique.sort(key=order_key)
    return tuple(unique)
