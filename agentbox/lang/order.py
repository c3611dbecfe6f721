"""The standard order of terms (Jason's ``compareTo``): annotation sets, ``.sort``, ``.max``,
``.min``, sets, priority queues, and ``<`` between terms that are not numbers.

Numbers < strings < lists < atoms and structures < variables (``Atom.compareTo``,
``NumberTermImpl``, ``StringTermImpl``, ``ListTermImpl``, ``VarTerm`` in Jason 3.3). Numbers
compare by value; strings by their text as Jason prints them, quotes included (``DefaultTerm``
compares ``toString``); lists element by element, a list that is a prefix of another first and
a variable tail last; literals by namespace, then functor, then ``~`` (positive first), then
arguments left to right (a shorter argument list first), then annotations the same way;
named variables by name, then the unnamed ones (``_``, and the engine's fresh ``#n``).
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
        return (0, t.value)  # type: ignore[attr-defined]
    if tt is Struct:
        s: Struct = t  # type: ignore[assignment]
        return (
            3,
            _DEFAULT_NS if s.ns is None else _ns_key(s.ns),
            s.functor,
            s.negated,
            tuple(order_key(a) for a in s.args) if s.args else (),
            tuple(order_key(a) for a in s.annots) if s.annots else (),
        )
    if tt is String:
        return (1, t.value + '"')  # type: ignore[attr-defined]
    if tt is ListTerm:
        lt: ListTerm = t  # type: ignore[assignment]
        key = (2, *(order_key(i) for i in lt.items))
        return key if lt.tail is None else (*key, order_key(lt.tail))
    if tt is Var:
        name: str = t.name  # type: ignore[attr-defined]
        if name[0] == "#" and name[1:].isdigit():
            return (4, 1, int(name[1:]), name)
        return (4, 1, -1, name) if name[0] == "_" else (4, 0, name)
    # expressions, plan terms: Jason's are structures named by their operator
    return (3, _DEFAULT_NS, _OTHER_NAMES.get(type(t).__name__, "{"), False, (), (), _node_key(t))


# Jason's literals are in the namespace ``default`` unless one is written
_DEFAULT_NS: Key = (0, "default")
_OTHER_NAMES = {
    "BinOp": "(",
    "UnaryMinus": "(",
    "RelExpr": "(",
    "And": "&",
    "Or": "|",
    "Not": "not",
}


def _node_key(x: object) -> Key:
    """The key of an expression or a plan term, field by field: its terms in the standard
    order (so ``0`` and ``0.0`` alike, as they print and read back), the rest by kind."""
    if x is None:
        return (0,)
    if type(x) in _TERMS:
        return (1, order_key(x))  # type: ignore[arg-type]
    if isinstance(x, tuple):
        return (2, tuple(_node_key(i) for i in x))
    fields = getattr(x, "_fields", None)
    if fields is not None:
        return (3, type(x).__name__, tuple(_node_key(getattr(x, f)) for f in fields))
    return (4, str(x))


_TERMS = frozenset({Number, String, ListTerm, Struct, Var})


def _ns_key(ns: Term) -> Key:
    if type(ns) is Struct:
        return (0, ns.functor)
    return (1, order_key(ns))


def sorted_annots(annots: Iterable[Term]) -> tuple[Term, ...]:
    """``annots`` as Jason keeps them: sorted in the standard order, without duplicates."""
    unique = list(dict.fromkeys(annots))
    if len(unique) < 2:
        return tuple(unique)
    unique.sort(key=order_key)
    # a tail (the marker ``|(R)`` of agentbox.lang.tails) stays at the end of the list
    for n, t in enumerate(unique):
        if type(t) is Struct and t.functor == "|":
            unique.append(unique.pop(n))
            break
    return tuple(unique)
