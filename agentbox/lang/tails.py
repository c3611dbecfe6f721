"""Annotation lists with a tail: ``p[a, b | R]``.

Jason keeps a literal's annotations as a list that may end in a variable; unification by the
subset rule binds that variable to the annotations left over (``Pred.hasSubsetAnnot``). Here a
literal's ``annots`` tuple stays a sorted set of terms, and a tail, when written, is one more
element at its end: the marker ``Struct("|", (R,))``, whose functor no source text can spell.
"""

from __future__ import annotations

from collections.abc import Iterable

from agentbox.lang.ast import ListTerm, Struct, Term
from agentbox.lang.order import sorted_annots

__all__ = ["TAIL", "is_tail", "join_annots", "split_tail"]

TAIL = "|"


def is_tail(t: Term) -> bool:
    """Whether ``t`` is the tail marker of an annotation list."""
    return type(t) is Struct and t.functor == TAIL


def split_tail(annots: tuple[Term, ...]) -> tuple[tuple[Term, ...], Term | None]:
    """The annotations proper and the tail (None when the list has none)."""
    if annots and is_tail(annots[-1]):
        return annots[:-1], annots[-1].args[0]  # type: ignore[attr-defined]
    return annots, None


def join_annots(items: Iterable[Term], tail: Term | None) -> tuple[Term, ...]:
    """A sorted annotation set from ``items`` and a tail: a tail that is a list (the tail
    variable once bound) is spliced in, a variable one is kept as the marker."""
    extra: list[Term] = []
    while type(tail) is ListTerm:
        extra.extend(tail.items)
        tail = tail.tail
    annots = sorted_annots([*items, *extra])
    if tail is None:
        return annots
    return (*annots, Struct(TAIL, (tail,)))
