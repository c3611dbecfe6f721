"""Sets, queues and maps: ``.set.*``, ``.queue.*``, ``.map.*``, with Jason's names and modes.

In Jason these are mutable Java objects held by a variable (a ``SetTerm``, an ``ObjectTerm``
wrapping a ``Queue``, a ``MapTerm``); an action changes the object every holder sees. Here an
agent's state is immutable, so an object lives in the agent's *heap* (``step.heap``, a
:class:`~agentbox.semantics.pmap.PMap` from a number to an immutable value) and the variable
holds a *reference*: the ground term ``'$set'(N)``, ``'$queue'(N)`` or ``'$map'(N)``, N being
the smallest number not yet used in the heap. Changing an object stores a new value under the
same number, so every holder of the reference sees the change, as in Jason. Objects are never
freed.

Heap values: ``("set", items)`` with items sorted in the standard order without duplicates
(Jason's ``TreeSet``), ``("queue", items)`` in arrival order (``ArrayDeque``), ``("pqueue",
items)`` kept sorted, equal items in arrival order (``PriorityBlockingQueue``), ``("map",
((key, value), ...))`` sorted by key (``TreeMap``). Terms are compared by the standard order
(:func:`agentbox.lang.order.order_key`), as Java compares them with ``compareTo``.

Jason lets every one of these actions run in rule bodies and plan contexts too (its
``demos/search/a_star.asl`` adds to a queue and a set inside a rule), so all of them are
registered as query actions; they read and change ``q.step.heap``, the heap of the reasoning
step the query belongs to, and like Jason's they are not undone when the query backtracks.
In plan bodies they are used through the same functions.

Printing: ``format_term`` shows the reference (``'$set'(0)``); :func:`show_object` and
:func:`format_with_heap` give Jason's text of the contents (``{a,b}``, ``[a, b]``,
``{a->10,b->ok}``) for whoever has the heap.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from agentbox.lang.ast import ListTerm, Number, Struct, Term, Var, atom
from agentbox.lang.order import order_key
from agentbox.lang.printer import format_term
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.logic import Query
from agentbox.semantics.registry import internal_action
from agentbox.semantics.stdlib.terms import (
    check_arity,
    number_value,
    object_kind,
    plain_text,
    show,
    wrong_argument,
)
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = [
    "format_with_heap",
    "make_ref",
    "object_elements",
    "object_size",
    "ref_id",
    "show_object",
    "sorted_unique",
]

# the quotes are part of the functor, as in a quoted atom read from text ('$set'(0))
_FUNCTOR = {"set": "'$set'", "queue": "'$queue'", "map": "'$map'"}
# the heap tag of each kind of object, and the reference kind of each tag
_KIND_OF_TAG = {"set": "set", "queue": "queue", "pqueue": "queue", "map": "map"}

Value = tuple[str, tuple[Any, ...]]


# ---- references and the heap ------------------------------------------------------------------


def make_ref(kind: str, oid: int) -> Struct:
    """The reference term of object ``oid`` of kind ``set``, ``queue`` or ``map``."""
    return Struct(_FUNCTOR[kind], (Number(oid),))


def ref_id(t: Term) -> int:
    """The object number of a reference made by :func:`make_ref`."""
    assert isinstance(t, Struct)
    return int(number_value(t.args[0]))


def _step(q: Query, name: str) -> Any:
    step = q.step
    if step is None:
        raise ReasoningError(
            INTERNAL_ACTION, f"{name} needs a running agent: its objects live in the agent's state"
        )
    return step


def _new(q: Query, name: str, value: Value) -> Struct:
    """Store ``value`` under the smallest free number; its reference."""
    step = _step(q, name)
    heap = step.heap
    oid = 0
    while oid in heap:
        oid += 1
    step.heap = heap.set(oid, value)
    return make_ref(_KIND_OF_TAG[value[0]], oid)


def _get(q: Query, ref: Term, name: str = "this action") -> Value:
    value: Value | None = _step(q, name).heap.get(ref_id(ref))
    if value is None:
        raise ReasoningError(INTERNAL_ACTION, f"{format_term(ref)} is not an object of this agent")
    return value


def _put(q: Query, ref: Term, value: Value) -> None:
    step = q.step
    step.heap = step.heap.set(ref_id(ref), value)


def _the(name: str, kind: str, args: tuple[Term, ...], s: Subst, q: Query) -> Term:
    """The first argument, which must be a reference to an object of ``kind``."""
    t = resolve(args[0], s, q)
    if object_kind(t) != kind:
        raise wrong_argument(name, f"first argument must be a {kind} (not '{show(t)}')")
    _get(q, t, name)
    return t


def object_size(q: Query, t: Term) -> int | None:
    """The number of elements (entries of a map) of the object ``t`` refers to, or None when
    ``t`` is no reference or there is no heap."""
    if object_kind(t) is None or q.step is None:
        return None
    value = q.step.heap.get(ref_id(t))
    return None if value is None else len(value[1])


def object_elements(q: Query, t: Term) -> tuple[Term, ...] | None:
    """The elements of the set or queue ``t`` refers to, in iteration order (sorted for sets
    and priority queues); None for anything else (maps are not collections, as in Java)."""
    kind = object_kind(t)
    if kind not in ("set", "queue") or q.step is None:
        return None
    value = q.step.heap.get(ref_id(t))
    return None if value is None else value[1]


def _items_of(name: str, t: Term, q: Query, which: str) -> tuple[Term, ...]:
    """The terms of a list, set or queue given as the ``which`` argument."""
    if type(t) is ListTerm:
        return t.items
    elems = object_elements(q, t)
    if elems is not None:
        return elems
    raise wrong_argument(name, f"{which} argument must be a list or a set (not '{show(t)}')")


def sorted_unique(items: Iterable[Term]) -> tuple[Term, ...]:
    """``items`` sorted in the standard order without (order-)equal duplicates, as Java's
    ``TreeSet`` keeps them (the first of equal ones stays)."""
    seen: dict[Any, Term] = {}
    for t in items:
        seen.setdefault(order_key(t), t)
    return tuple(seen[k] for k in sorted(seen))


def _keys(items: tuple[Term, ...]) -> list[Any]:
    return [order_key(t) for t in items]


# ---- printing ---------------------------------------------------------------------------------


def show_object(t: Term, heap: Any) -> str | None:
    """Jason's text of the object ``t`` refers to: ``{a,b}`` (set), ``[a, b]`` (queue),
    ``{a->10,b->ok}`` (map); None when ``t`` is no reference to an object of ``heap``."""
    if object_kind(t) is None:
        return None
    value = heap.get(ref_id(t))
    if value is None:
        return None
    tag, data = value
    if tag == "map":
        return (
            "{"
            + ",".join(f"{format_with_heap(k, heap)}->{format_with_heap(v, heap)}" for k, v in data)
            + "}"
        )
    inner = [format_with_heap(x, heap) for x in data]
    if tag == "set":
        return "{" + ",".join(inner) + "}"
    return "[" + ", ".join(inner) + "]"


def format_with_heap(t: Term, heap: Any, text: Callable[[Term], str] = format_term) -> str:
    """``text(t)`` (``format_term`` by default) with every object reference inside replaced by
    the object's text."""
    direct = show_object(t, heap)
    if direct is not None:
        return direct
    if not _has_ref(t):
        return text(t)
    texts: dict[str, str] = {}

    def swap(x: Term) -> Term:
        shown = show_object(x, heap)
        if shown is not None:
            key = f"\x00{len(texts)}\x00"
            texts[key] = shown
            return atom(key)
        if type(x) is Struct:
            st: Struct = x
            return Struct(
                st.functor,
                tuple(swap(a) for a in st.args),
                tuple(swap(a) for a in st.annots),
                st.negated,
                st.ns,
            )
        if type(x) is ListTerm:
            lt: ListTerm = x
            return ListTerm(
                tuple(swap(i) for i in lt.items), None if lt.tail is None else swap(lt.tail)
            )
        return x

    out = text(swap(t))
    for key, shown in texts.items():
        out = out.replace("'" + key + "'", shown)
    return out


def _has_ref(t: Term) -> bool:
    if object_kind(t) is not None:
        return True
    if type(t) is Struct:
        return any(_has_ref(a) for a in t.args) or any(_has_ref(a) for a in t.annots)
    if type(t) is ListTerm:
        return any(_has_ref(i) for i in t.items)
    return False


def _one(s: Subst | None) -> Iterator[Subst]:
    return iter(()) if s is None else iter((s,))


def _each(pattern: Term, candidates: Iterable[Term], s: Subst, q: Query) -> Iterator[Subst]:
    for c in candidates:
        s1 = unify(pattern, c, s, q)
        if s1 is not None:
            yield s1


# ---- sets -------------------------------------------------------------------------------------


def _set_arg(name: str, args: tuple[Term, ...], s: Subst, q: Query) -> tuple[Term, Subst]:
    """Jason's ``getSet``: the set the first argument refers to, or a new one bound to it
    when it is a free variable."""
    t = resolve(args[0], s, q)
    if type(t) is Var:
        ref = _new(q, name, ("set", ()))
        s1 = unify(t, ref, s, q)
        assert s1 is not None
        return ref, s1
    return _the(name, "set", args, s, q), s


@internal_action(".set.create")
def set_create(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.create(-S)``: S is a new empty set (fails when S is not free)."""
    check_arity(".set.create", args, 1)
    t = resolve(args[0], s, q)
    if type(t) is not Var:
        return iter(())
    return _one(unify(t, _new(q, ".set.create", ("set", ())), s, q))


def _set_update(
    name: str, args: tuple[Term, ...], s: Subst, q: Query, change: Any
) -> Iterator[Subst]:
    check_arity(name, args, 2)
    ref, s1 = _set_arg(name, args, s, q)
    items = _get(q, ref)[1]
    _put(q, ref, ("set", change(items, resolve(args[1], s, q))))
    return iter((s1,))


@internal_action(".set.add")
def set_add(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.add(?S, +T)``: adds T to set S (a free S is bound to a new set first)."""
    return _set_update(".set.add", args, s, q, lambda items, t: sorted_unique((*items, t)))


@internal_action(".set.add_all")
def set_add_all(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.add_all(?S, +L)``: adds the members of list (or set) L to set S."""
    return _set_update(
        ".set.add_all",
        args,
        s,
        q,
        lambda items, t: sorted_unique((*items, *_items_of(".set.add_all", t, q, "second"))),
    )


@internal_action(".set.union")
def set_union(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.union(?S, +L)``: S becomes S ∪ L (L a list or a set)."""
    return _set_update(
        ".set.union",
        args,
        s,
        q,
        lambda items, t: sorted_unique((*items, *_items_of(".set.union", t, q, "second"))),
    )


@internal_action(".set.remove")
def set_remove(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.remove(+S, +T)``: removes T from set S (nothing happens when T is absent)."""

    def without(items: tuple[Term, ...], t: Term) -> tuple[Term, ...]:
        key = order_key(t)
        return tuple(x for x in items if order_key(x) != key)

    return _set_update(".set.remove", args, s, q, without)


@internal_action(".set.difference")
def set_difference(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.difference(+S, +L)``: S becomes S − L (L a list or a set)."""

    def minus(items: tuple[Term, ...], t: Term) -> tuple[Term, ...]:
        drop = set(_keys(_items_of(".set.difference", t, q, "second")))
        return tuple(x for x in items if order_key(x) not in drop)

    return _set_update(".set.difference", args, s, q, minus)


@internal_action(".set.intersection")
def set_intersection(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.intersection(+S, +L)``: S becomes S ∩ L (L a list or a set)."""

    def meet(items: tuple[Term, ...], t: Term) -> tuple[Term, ...]:
        keep = set(_keys(_items_of(".set.intersection", t, q, "second")))
        return tuple(x for x in items if order_key(x) in keep)

    return _set_update(".set.intersection", args, s, q, meet)


@internal_action(".set.clear")
def set_clear(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.clear(+S)``: removes every member of set S."""
    check_arity(".set.clear", args, 1)
    ref, s1 = _set_arg(".set.clear", args, s, q)
    _put(q, ref, ("set", ()))
    return iter((s1,))


@internal_action(".set.copy")
def set_copy(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.copy(+S, ?C)``: C is a new set with the members of S."""
    check_arity(".set.copy", args, 2)
    ref = _the(".set.copy", "set", args, s, q)
    return _one(unify(_new(q, ".set.copy", _get(q, ref)), args[1], s, q))


@internal_action(".set.to_list")
def set_to_list(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.set.to_list(+S, ?L)``: L is the list of S's members, sorted."""
    check_arity(".set.to_list", args, 2)
    ref = _the(".set.to_list", "set", args, s, q)
    return _one(unify(args[1], ListTerm(_get(q, ref)[1]), s, q))


# ---- queues -----------------------------------------------------------------------------------


@internal_action(".queue.create")
def queue_create(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.create(-Q)``: Q is a new empty FIFO queue; ``.queue.create(-Q, priority)``: a
    new priority queue, kept sorted in the standard order (its head is the least member).
    Fails when Q is not free."""
    check_arity(".queue.create", args, 1, 2)
    t = resolve(args[0], s, q)
    if type(t) is not Var:
        return iter(())
    priority = len(args) == 2 and plain_text(resolve(args[1], s, q)) == "priority"
    return _one(unify(t, _new(q, ".queue.create", ("pqueue" if priority else "queue", ())), s, q))


def _offer(tag: str, items: tuple[Term, ...], new: Iterable[Term]) -> tuple[Term, ...]:
    if tag == "queue":
        return (*items, *new)
    out = list(items)
    keys = _keys(items)
    for t in new:
        k = order_key(t)
        i = bisect.bisect_right(keys, k)
        keys.insert(i, k)
        out.insert(i, t)
    return tuple(out)


@internal_action(".queue.add")
def queue_add(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.add(+Q, +T)``: adds T at the end of queue Q (in its place, for a priority
    queue)."""
    check_arity(".queue.add", args, 2)
    ref = _the(".queue.add", "queue", args, s, q)
    tag, items = _get(q, ref)
    _put(q, ref, (tag, _offer(tag, items, (resolve(args[1], s, q),))))
    return iter((s,))


@internal_action(".queue.add_all")
def queue_add_all(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.add_all(+Q, +L)``: adds the members of list L to queue Q, in order."""
    check_arity(".queue.add_all", args, 2)
    ref = _the(".queue.add_all", "queue", args, s, q)
    new = resolve(args[1], s, q)
    if type(new) is not ListTerm:
        raise wrong_argument(
            ".queue.add_all", f"second argument must be a list (not '{show(new)}')"
        )
    tag, items = _get(q, ref)
    _put(q, ref, (tag, _offer(tag, items, new.items)))
    return iter((s,))


@internal_action(".queue.head")
def queue_head(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.head(+Q, ?H)``: H is the first member of Q, which stays; fails when Q is
    empty."""
    check_arity(".queue.head", args, 2)
    ref = _the(".queue.head", "queue", args, s, q)
    items = _get(q, ref)[1]
    if not items:
        return iter(())
    return _one(unify(args[1], items[0], s, q))


@internal_action(".queue.remove")
def queue_remove(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.remove(+Q, ?H)``: takes the first member off Q and unifies it with H (it is
    removed even when it does not unify); fails when Q is empty."""
    check_arity(".queue.remove", args, 2)
    ref = _the(".queue.remove", "queue", args, s, q)
    tag, items = _get(q, ref)
    if not items:
        return iter(())
    _put(q, ref, (tag, items[1:]))
    return _one(unify(args[1], items[0], s, q))


@internal_action(".queue.clear")
def queue_clear(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.clear(+Q)``: removes every member of Q."""
    check_arity(".queue.clear", args, 1)
    ref = _the(".queue.clear", "queue", args, s, q)
    _put(q, ref, (_get(q, ref)[0], ()))
    return iter((s,))


@internal_action(".queue.copy")
def queue_copy(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.copy(+Q, ?C)``: C is a new queue of the same kind with Q's members."""
    check_arity(".queue.copy", args, 2)
    ref = _the(".queue.copy", "queue", args, s, q)
    return _one(unify(args[1], _new(q, ".queue.copy", _get(q, ref)), s, q))


@internal_action(".queue.to_list")
def queue_to_list(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.queue.to_list(+Q, ?L)``: L is the list of Q's members, head first."""
    check_arity(".queue.to_list", args, 2)
    ref = _the(".queue.to_list", "queue", args, s, q)
    return _one(unify(args[1], ListTerm(_get(q, ref)[1]), s, q))


# ---- maps -------------------------------------------------------------------------------------


def _map_arg(name: str, args: tuple[Term, ...], s: Subst, q: Query) -> tuple[Term, Subst]:
    """Jason's ``getMap``: the map the first argument refers to, or a new one bound to it when
    it is a free variable."""
    t = resolve(args[0], s, q)
    if type(t) is Var:
        ref = _new(q, name, ("map", ()))
        s1 = unify(t, ref, s, q)
        assert s1 is not None
        return ref, s1
    return _the(name, "map", args, s, q), s


def _entries(q: Query, ref: Term) -> tuple[tuple[Term, Term], ...]:
    return _get(q, ref)[1]


def _find(entries: tuple[tuple[Term, Term], ...], key: Term) -> int:
    k = order_key(key)
    for i, (kk, _) in enumerate(entries):
        if order_key(kk) == k:
            return i
    return -1


@internal_action(".map.create")
def map_create(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.create(-M)``: M is a new empty map (fails when M is not free)."""
    check_arity(".map.create", args, 1)
    t = resolve(args[0], s, q)
    if type(t) is not Var:
        return iter(())
    return _one(unify(t, _new(q, ".map.create", ("map", ())), s, q))


@internal_action(".map.put")
def map_put(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.put(?M, +K, +V)``: M maps K to V from now on (a free M is bound to a new map)."""
    check_arity(".map.put", args, 3)
    ref, s1 = _map_arg(".map.put", args, s, q)
    key, value = resolve(args[1], s, q), resolve(args[2], s, q)
    entries = list(_entries(q, ref))
    i = _find(tuple(entries), key)
    if i >= 0:
        entries[i] = (entries[i][0], value)
    else:
        entries.append((key, value))
        entries.sort(key=lambda e: order_key(e[0]))
    _put(q, ref, ("map", tuple(entries)))
    return iter((s1,))


@internal_action(".map.get")
def map_get(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.get(+M, +K, ?V)``: V is the value of K in M (fails when K has none);
    ``.map.get(+M, +K, ?V, +Default)``: V is Default when K has no value."""
    check_arity(".map.get", args, 3, 4)
    ref = _the(".map.get", "map", args, s, q)
    entries = _entries(q, ref)
    i = _find(entries, resolve(args[1], s, q))
    if i < 0:
        if len(args) == 4:
            return _one(unify(args[2], resolve(args[3], s, q), s, q))
        return iter(())
    return _one(unify(args[2], entries[i][1], s, q))


@internal_action(".map.key")
def map_key(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.key(+M, ?K)``: K is a key of M; backtracks over the keys in order."""
    check_arity(".map.key", args, 2)
    ref = _the(".map.key", "map", args, s, q)
    return _each(args[1], [k for k, _ in _entries(q, ref)], s, q)


@internal_action(".map.value")
def map_value(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.value(+M, ?V)``: V is a value of M; backtracks over the values in key order."""
    check_arity(".map.value", args, 2)
    ref = _the(".map.value", "map", args, s, q)
    return _each(args[1], [v for _, v in _entries(q, ref)], s, q)


@internal_action(".map.remove")
def map_remove(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.remove(+M, +K, ?V)``: removes K from M and unifies its value with V; fails when
    K has no value."""
    check_arity(".map.remove", args, 3)
    ref = _the(".map.remove", "map", args, s, q)
    entries = _entries(q, ref)
    i = _find(entries, resolve(args[1], s, q))
    if i < 0:
        return iter(())
    _put(q, ref, ("map", entries[:i] + entries[i + 1 :]))
    return _one(unify(args[2], entries[i][1], s, q))


@internal_action(".map.clear")
def map_clear(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.clear(+M)``: removes every entry of M."""
    check_arity(".map.clear", args, 1)
    ref, s1 = _map_arg(".map.clear", args, s, q)
    _put(q, ref, ("map", ()))
    return iter((s1,))


@internal_action(".map.copy")
def map_copy(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.map.copy(+M, ?C)``: C is a new map with M's entries."""
    check_arity(".map.copy", args, 2)
    ref = _the(".map.copy", "map", args, s, q)
    return _one(unify(_new(q, ".map.copy", _get(q, ref)), args[1], s, q))
