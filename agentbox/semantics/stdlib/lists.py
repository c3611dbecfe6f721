"""Lists (and strings where Jason allows them): ``.member .length .empty .concat .delete
.reverse .nth .max .min .sort .shuffle .union .intersection .difference .prefix .suffix
.sublist .range``.

All are query actions (usable in plan contexts, rules and bodies) that backtrack in Jason's
order; ``.shuffle`` draws from the agent's random generator. ``.member``, ``.length`` and
``.empty`` also accept the sets and queues (``.length``/``.empty``: and maps) made by
:mod:`agentbox.semantics.stdlib.collections`.

The standard order used by ``.sort``, ``.max``, ``.min`` and the set operations is
:func:`agentbox.lang.order.order_key`.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from agentbox.lang.ast import NIL, ListTerm, Number, String, Term, Var
from agentbox.lang.order import order_key
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.logic import Query
from agentbox.semantics.registry import body_action, internal_action
from agentbox.semantics.stdlib.arith import next_int
from agentbox.semantics.stdlib.collections import object_elements, object_size, sorted_unique
from agentbox.semantics.stdlib.terms import (
    check_arity,
    number_value,
    plain_text,
    show,
    wrong_argument,
)
from agentbox.semantics.terms import Subst, resolve, unify

__all__: list[str] = []


def _one(s: Subst | None) -> Iterator[Subst]:
    return iter(()) if s is None else iter((s,))


def _args(args: tuple[Term, ...], s: Subst, q: Query) -> tuple[Term, ...]:
    return tuple(resolve(a, s, q) for a in args)


# ---- membership and size ----------------------------------------------------------------------


@internal_action(".member")
def member(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.member(?T, +L)``: T is a member of list L (or of the set or queue L refers to);
    backtracks over the members in order when T is not ground (``.member(X,[c,a,b])`` gives
    c, a, b)."""
    check_arity(".member", args, 2)
    coll = resolve(args[1], s, q)
    if type(coll) is ListTerm:
        return _members(args[0], coll.items, s, q)
    elems = object_elements(q, coll)
    if elems is None:
        raise wrong_argument(".member", "second argument must be a list or a set")
    t = resolve(args[0], s, q)
    if t.ground:  # Jason uses contains() for ground terms on sets and queues
        key = order_key(t)
        return iter((s,)) if any(order_key(e) == key for e in elems) else iter(())
    return _members(t, elems, s, q)


def _members(t: Term, items: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    for item in items:
        s1 = unify(t, item, s, q)
        if s1 is not None:
            yield s1


def _size(t: Term, q: Query) -> int | None:
    if type(t) is ListTerm:
        return len(t.items)
    if type(t) is String:
        return len(t.value)
    return object_size(q, t)


@internal_action(".length")
def length(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.length(+L, ?N)``: N is the number of members of list L, of characters of string L,
    or of elements of the set, queue or map L refers to; false for other terms."""
    check_arity(".length", args, 2)
    n = _size(resolve(args[0], s, q), q)
    if n is None:
        return iter(())
    return _one(unify(args[1], Number(n), s, q))


@internal_action(".empty")
def empty(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.empty(+L)``: L is the empty list, the empty string or an empty set/queue/map."""
    check_arity(".empty", args, 1)
    return iter((s,)) if _size(resolve(args[0], s, q), q) == 0 else iter(())


# ---- building lists and strings ---------------------------------------------------------------


@internal_action(".concat")
def concat(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.concat(+A1, ..., +An, ?R)``: with lists, R is their concatenation
    (``.concat([a,b],[c],X)`` gives ``[a,b,c]``); otherwise R is the string of the arguments'
    texts run together (``.concat("a b",1,a,X)`` gives ``"a b1a"``). A bound R that is not a
    string is compared by its text. No backtracking."""
    if len(args) < 2:
        raise ReasoningError(
            "wrong_arguments",
            "The internal action '.concat' has not received the required number of argument(s). "
            "At least 2 arguments are expected.",
        )
    a = _args(args, s, q)
    last = a[-1]
    if type(a[0]) is ListTerm:
        if type(last) is not Var and type(last) is not ListTerm:
            raise ReasoningError(
                INTERNAL_ACTION,
                f"Last argument of concat '{show(last)}' is not a list nor a variable.",
            )
        items: list[Term] = []
        tail: Term | None = None
        for i, part in enumerate(a[:-1]):
            if type(part) is not ListTerm:
                raise wrong_argument(".concat", f"arg[{i}] is not a list")
            items.extend(part.items)
            tail = part.tail
        return _one(unify(ListTerm(tuple(items), tail), args[-1], s, q))
    text = "".join(plain_text(part) for part in a[:-1])
    target: Term = last if type(last) in (String, Var) else String(show(last))
    return _one(unify(String(text), target, s, q))


def _java_regex(name: str, pattern: str) -> re.Pattern[str]:
    try:
        return re.compile(pattern)
    except re.error as e:
        raise ReasoningError(
            INTERNAL_ACTION, f"{name}: '{pattern}' is not a valid regular expression: {e}"
        ) from None


@internal_action(".delete")
def delete(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.delete(+T, +L, ?R)``: R is list L without the members that unify with T
    (``.delete(a,[a,b,c,a],L)`` gives ``[b,c]``); with a string T and a string L, R is L
    without the matches of regular expression T (``.delete("a","banana",S)`` gives
    ``"bnn"``); with a number T, R is L (list or string) without its T-th member (from 0).
    ``.delete(+Start, +End, +L, ?R)``: without the members from Start to End-1."""
    check_arity(".delete", args, 3, 4)
    a = _args(args, s, q)
    if type(a[0]) is Number:
        start = int(a[0].value)
        end = start + 1
        at = 1
        if len(a) == 4 and type(a[1]) is Number:
            at = 2
            end = int(a[1].value)
        where = a[at]
        if type(where) is String:
            text: str = where.value
            if 0 <= start <= end <= len(text):
                text = text[:start] + text[end:]
            return _one(unify(args[at + 1], String(text), s, q))
        if type(where) is ListTerm:
            kept = tuple(x for i, x in enumerate(where.items) if i < start or i >= end)
            return _one(unify(args[at + 1], ListTerm(kept), s, q))
    if len(a) == 3:
        if type(a[0]) is String:
            pattern = _java_regex(".delete", a[0].value)
            source = a[1].value if type(a[1]) is String else plain_text(a[1])
            return _one(unify(args[2], String(pattern.sub("", source)), s, q))
        if type(a[1]) is ListTerm:
            kept = tuple(x for x in a[1].items if unify(a[0], x, s, q) is None)
            return _one(unify(args[2], ListTerm(kept), s, q))
    raise ReasoningError(
        INTERNAL_ACTION, "Incorrect use of the internal action '.delete' (see documentation)."
    )


@internal_action(".reverse")
def reverse(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.reverse(+L, ?R)``: R is list L reversed (``[a,b,c|T]`` gives ``[c,b,a|T]``), or
    the string of L's text reversed."""
    check_arity(".reverse", args, 2)
    a = _args(args, s, q)
    if type(a[0]) is ListTerm:
        if type(a[1]) not in (Var, ListTerm):
            raise wrong_argument(
                ".reverse", f"last argument '{show(a[1])}' must be a list or a variable."
            )
        lt: ListTerm = a[0]
        return _one(unify(ListTerm(tuple(reversed(lt.items)), lt.tail), args[1], s, q))
    if type(a[1]) not in (Var, String):
        raise wrong_argument(
            ".reverse", f"last argument '{show(a[1])}' must be a string or a variable."
        )
    return _one(unify(String(plain_text(a[0])[::-1]), args[1], s, q))


@internal_action(".nth")
def nth(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.nth(?I, +L, ?T)``: T is the member of list (or character of string) L at position
    I, from 0 (``.nth(0,[a,b,c],X)`` gives a); with a free I, backtracks over every position
    whose member unifies with T (``.nth(X,[a,b,c,a,e],a)`` gives 0 then 3). An index out of
    range is an error."""
    check_arity(".nth", args, 3)
    index = resolve(args[0], s, q)
    coll = resolve(args[1], s, q)
    if type(index) not in (Number, Var):
        raise wrong_argument(
            ".nth", f"the first argument should be numeric or a variable -- not '{show(index)}'."
        )
    if type(coll) is ListTerm:
        items: tuple[Term, ...] = coll.items
    elif type(coll) is String:
        items = tuple(String(c) for c in coll.value)
    else:
        raise wrong_argument(
            ".nth", f"the second argument should be a list or string and not '{show(coll)}'."
        )
    if type(index) is Number:
        i = int(index.value)
        if i < 0 or i >= len(items):
            raise ReasoningError(INTERNAL_ACTION, f"nth: index {i} is out of bounds ({len(items)})")
        return _one(unify(args[2], items[i], s, q))
    return _positions(index, items, args[2], s, q)


def _positions(
    index: Term, items: tuple[Term, ...], pattern: Term, s: Subst, q: Query
) -> Iterator[Subst]:
    for i, item in enumerate(items):
        s1 = unify(pattern, item, s, q)
        if s1 is not None:
            s2 = unify(index, Number(i), s1, q)
            if s2 is not None:
                yield s2


# ---- order ------------------------------------------------------------------------------------


def _extreme(
    name: str, args: tuple[Term, ...], s: Subst, q: Query, greater: bool
) -> Iterator[Subst]:
    check_arity(name, args, 2)
    lst = resolve(args[0], s, q)
    if type(lst) is not ListTerm:
        raise wrong_argument(name, "first argument must be a list")
    items: tuple[Term, ...] = lst.items
    if not items:
        return iter(())
    best = items[0]
    best_key = order_key(best)
    for t in items[1:]:
        k = order_key(t)
        if (k > best_key) if greater else (k < best_key):
            best, best_key = t, k
    return _one(unify(args[1], best, s, q))


@internal_action(".max")
def max_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.max(+L, ?X)``: X is the greatest member of list L in the standard order (the first
    of equal ones); fails for ``[]``."""
    return _extreme(".max", args, s, q, True)


@internal_action(".min")
def min_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.min(+L, ?X)``: X is the least member of list L in the standard order; fails for
    ``[]``."""
    return _extreme(".min", args, s, q, False)


@internal_action(".sort")
def sort(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.sort(+L, ?S)``: S is list L sorted in the standard order, duplicates kept."""
    check_arity(".sort", args, 2)
    lst = resolve(args[0], s, q)
    if type(lst) is not ListTerm:
        raise wrong_argument(".sort", "first argument must be a list")
    items = sorted(lst.items, key=order_key)
    return _one(unify(ListTerm(tuple(items)), args[1], s, q))


def _shuffle(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    check_arity(".shuffle", args, 2)
    lst = resolve(args[0], s, q)
    if type(lst) is not ListTerm:
        raise wrong_argument(".shuffle", "first argument must be a list")
    items = list(lst.items)
    for i in range(len(items) - 1, 0, -1):
        j = next_int(q.step, i + 1)
        items[i], items[j] = items[j], items[i]
    return _one(unify(args[1], ListTerm(tuple(items)), s, q))


@internal_action(".shuffle")
def shuffle(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.shuffle(+L, ?R)``: R is list L in a random order (drawn from the agent's
    generator, so the same seed gives the same order)."""
    return _shuffle(args, s, q)


@body_action(".shuffle")
def shuffle_body(call: Call) -> Iterator[Subst]:
    """``.shuffle`` in a plan body (see :func:`shuffle`)."""
    return _shuffle(call.raw, call.subst, call.query)


# ---- sets as lists ----------------------------------------------------------------------------


def _set_args(name: str, args: tuple[Term, ...], s: Subst, q: Query) -> tuple[ListTerm, ListTerm]:
    check_arity(name, args, 3)
    a = _args(args, s, q)
    if type(a[0]) is not ListTerm:
        raise wrong_argument(name, f"first argument '{show(a[0])}' is not a list.")
    if type(a[1]) is not ListTerm:
        raise wrong_argument(name, f"second argument '{show(a[1])}' is not a list.")
    if type(a[2]) not in (Var, ListTerm):
        raise wrong_argument(name, f"last argument '{show(a[2])}' is not a list nor a variable.")
    return a[0], a[1]


@internal_action(".union")
def union(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.union(+S1, +S2, ?S3)``: S3 is the sorted list of the members of S1 or S2, without
    duplicates (``.union([a,b],[b,c],X)`` gives ``[a,b,c]``)."""
    l1, l2 = _set_args(".union", args, s, q)
    return _one(unify(args[2], ListTerm(sorted_unique(l2.items + l1.items)), s, q))


@internal_action(".intersection")
def intersection(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.intersection(+S1, +S2, ?S3)``: S3 is the sorted list of the members of both S1
    and S2, without duplicates."""
    l1, l2 = _set_args(".intersection", args, s, q)
    keep = {order_key(t) for t in l1.items}
    return _one(
        unify(args[2], ListTerm(sorted_unique([t for t in l2.items if order_key(t) in keep])), s, q)
    )


@internal_action(".difference")
def difference(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.difference(+S1, +S2, ?S3)``: S3 is the sorted list of the members of S1 that are
    not in S2, without duplicates (``.difference([a,b,a,c],[f,e,a,c],X)`` gives ``[b]``)."""
    l1, l2 = _set_args(".difference", args, s, q)
    drop = {order_key(t) for t in l2.items}
    return _one(
        unify(
            args[2],
            ListTerm(sorted_unique([t for t in l1.items if order_key(t) not in drop])),
            s,
            q,
        )
    )


# ---- prefixes, suffixes, sublists -------------------------------------------------------------


def _candidates(pattern: Term, candidates: Iterator[Term], s: Subst, q: Query) -> Iterator[Subst]:
    for c in candidates:
        s1 = unify(pattern, c, s, q)
        if s1 is not None:
            yield s1


def _affix_args(name: str, args: tuple[Term, ...], s: Subst, q: Query) -> Term:
    check_arity(name, args, 2)
    part = resolve(args[0], s, q)
    whole = resolve(args[1], s, q)
    if type(part) not in (ListTerm, Var, String):
        raise wrong_argument(name, "first argument must be a list, string, or a variable")
    if type(whole) not in (ListTerm, String):
        raise wrong_argument(name, "second argument must be either a list or a string")
    return whole


@internal_action(".prefix")
def prefix(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.prefix(?P, +L)``: P is a prefix of list (or string) L; backtracks from the longest
    to the empty one (``.prefix(X,[a,b,c])`` gives ``[a,b,c]``, ``[a,b]``, ``[a]``, ``[]``)."""
    whole = _affix_args(".prefix", args, s, q)
    if isinstance(whole, String):
        text = whole.value
        return _candidates(args[0], (String(text[:n]) for n in range(len(text), -1, -1)), s, q)
    assert isinstance(whole, ListTerm)
    items = whole.items
    return _candidates(args[0], (ListTerm(items[:n]) for n in range(len(items), -1, -1)), s, q)


@internal_action(".suffix")
def suffix(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.suffix(?S, +L)``: S is a suffix of list (or string) L; backtracks from the longest
    to the empty one (``.suffix(X,[a,b,c])`` gives ``[a,b,c]``, ``[b,c]``, ``[c]``, ``[]``).
    For ``[a,b|T]`` the suffixes are ``[a,b|T]`` and ``[b|T]``."""
    whole = _affix_args(".suffix", args, s, q)
    if isinstance(whole, String):
        text = whole.value
        return _candidates(args[0], (String(text[n:]) for n in range(len(text) + 1)), s, q)
    assert isinstance(whole, ListTerm)
    lt = whole
    items = lt.items
    if lt.tail is None:
        return _candidates(args[0], (ListTerm(items[n:]) for n in range(len(items) + 1)), s, q)
    return _candidates(args[0], (ListTerm(items[n:], lt.tail) for n in range(len(items))), s, q)


@internal_action(".sublist")
def sublist(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.sublist(?S, +L)``: S is a contiguous sublist of list L; backtracks over the
    prefixes of each suffix, longest first, and ``[]`` last (``.sublist(X,[a,b,c])`` gives
    ``[a,b,c]``, ``[a,b]``, ``[a]``, ``[b,c]``, ``[b]``, ``[c]``, ``[]``)."""
    check_arity(".sublist", args, 2)
    part = resolve(args[0], s, q)
    whole = resolve(args[1], s, q)
    if type(part) not in (ListTerm, Var):
        raise wrong_argument(".sublist", "first argument must be a list or a variable")
    if type(whole) is not ListTerm:
        raise wrong_argument(".sublist", "second argument must be a list")
    items: tuple[Term, ...] = whole.items

    def gen() -> Iterator[Term]:
        for start in range(len(items)):
            for end in range(len(items), start, -1):
                yield ListTerm(items[start:end])
        yield NIL

    return _candidates(args[0], gen(), s, q)


# ---- ranges -----------------------------------------------------------------------------------


@internal_action(".range")
def range_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.range(?X, +Start, +End)`` / ``.range(?X, +Start, +End, +Step)``: with a free X,
    backtracks X over Start, Start+Step, ... up to End (Step defaults to 1; a negative Step
    counts down: ``.range(X,5,1,-1)`` gives 5, 4, 3, 2, 1). With a bound X, checks
    Start =< X =< End (ignoring Step, as Jason does). Numbers are truncated to integers."""
    check_arity(".range", args, 3, 4)
    a = _args(args, s, q)
    names = ("second", "third", "fourth")
    for i in range(1, len(a)):
        if type(a[i]) is not Number:
            raise wrong_argument(
                ".range", f"{names[i - 1]} parameter ('{show(a[i])}') must be a number!"
            )
    start = int(number_value(a[1]))
    end = int(number_value(a[2]))
    step = int(number_value(a[3])) if len(a) == 4 else 1
    x = a[0]
    if type(x) is not Var:
        if type(x) is not Number:
            raise wrong_argument(
                ".range", f"first parameter ('{show(x)}') must be a number or a variable!"
            )
        v = int(x.value)
        return iter((s,)) if start <= v <= end else iter(())
    if step == 0:
        raise wrong_argument(".range", "the step must not be 0")
    return _count(x, start, end, step, s, q)


def _count(x: Term, start: int, end: int, step: int, s: Subst, q: Query) -> Iterator[Subst]:
    v = start
    while (v <= end) if step > 0 else (v >= end):
        s1 = unify(x, Number(v), s, q)
        if s1 is not None:
            yield s1
        v += step
