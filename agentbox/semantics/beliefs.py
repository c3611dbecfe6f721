"""The belief base: beliefs and rules, persistent, indexed by predicate and first argument.

It keeps Jason's order (a belief added with ``+b`` goes in front of the others of its predicate,
``+>b`` at the end; initial beliefs in source order) because queries answer in that order. A
belief that is already there gains the annotations it did not have, and adding it again with
no new annotation changes nothing — so it makes no event. ``source(percept)``, ``source(self)``
and ``source(Agent)`` annotations say where a belief came from; a belief without any source
annotation left is gone.

Persistence: a new base shares all unchanged predicates with the old one, and within a
predicate all but O(log n) of the trie (see :mod:`agentbox.semantics.pmap`), so one update
costs O(log n) whatever the size. Order is kept with a sequence number per belief; equality and
hashing look only at the order it induces, so two bases holding the same beliefs in the same
order are equal however they got there.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from agentbox.lang.ast import Rule, Struct, Term, atom
from agentbox.lang.order import sorted_annots
from agentbox.semantics.pmap import PMap

__all__ = ["SOURCE_PERCEPT", "SOURCE_SELF", "BeliefBase", "PredicateKey", "has_source", "source"]

PredicateKey = tuple[str, int, bool, Term | None]  # functor, arity, strong negation, namespace


def source(name: str) -> Struct:
    """The annotation ``source(name)``."""
    return _SOURCES.get(name) or Struct("source", (atom(name),))


SOURCE_SELF = Struct("source", (atom("self"),))
SOURCE_PERCEPT = Struct("source", (atom("percept"),))
_SOURCES = {"self": SOURCE_SELF, "percept": SOURCE_PERCEPT}


def has_source(lit: Struct) -> bool:
    return any(type(a) is Struct and a.functor == "source" and len(a.args) == 1 for a in lit.annots)


def _pkey(lit: Struct) -> PredicateKey:
    return (lit.functor, len(lit.args), lit.negated, lit.ns)


class _Entry:
    """The beliefs and rules of one predicate: key -> (sequence number, item)."""

    __slots__ = ("_hash", "_order", "by_first", "items", "loose")

    def __init__(
        self,
        items: PMap[Any, tuple[int, Struct | Rule]],
        by_first: PMap[Term, tuple[Any, ...]],
        loose: PMap[Any, int],
    ) -> None:
        self.items = items
        # facts by their (ground) first argument, and the rest (rules, non-ground first args)
        self.by_first = by_first
        self.loose = loose
        self._order: tuple[Struct | Rule, ...] | None = None
        self._hash: int | None = None

    def order(self) -> tuple[Struct | Rule, ...]:
        o = self._order
        if o is None:
            o = self._order = tuple(item for _, item in sorted(self.items.values(), key=_seq))
        return o

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _Entry) and (self is other or self.order() == other.order())

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash(self.order())
        return h


def _seq(pair: tuple[int, Any]) -> int:
    return pair[0]


def _index_of(args: tuple[Term, ...]) -> Term | None:
    """The first argument, when facts can be indexed by it."""
    if args and args[0].ground:
        return args[0]
    return None


_EMPTY_ENTRY = _Entry(PMap(), PMap(), PMap())


class BeliefBase:
    """An immutable belief base; every update returns a new base."""

    __slots__ = ("_entries", "_hash", "_percepts", "_seq")

    def __init__(
        self,
        _entries: PMap[PredicateKey, _Entry] | None = None,
        _percepts: PMap[Any, Struct] | None = None,
        _seq: int = 0,
    ) -> None:
        self._entries: PMap[PredicateKey, _Entry] = _entries if _entries is not None else PMap()
        self._percepts: PMap[Any, Struct] = _percepts if _percepts is not None else PMap()
        self._seq = _seq
        self._hash: int | None = None

    # ---- reading ---------------------------------------------------------------------------

    def find(self, lit: Struct) -> Struct | None:
        """The stored belief with ``lit``'s predicate and arguments (any annotations)."""
        e = self._entries.get(_pkey(lit))
        if e is None:
            return None
        found = e.items.get(lit.args)
        if found is None or type(found[1]) is not Struct:
            return None
        return found[1]

    def candidates(self, lit: Struct, first: Term | None) -> Iterator[Struct | Rule]:
        """Beliefs and rules that may answer a query for ``lit``, in the base's order.

        ``first`` is the query's first argument when it is ground (then only facts with that
        first argument, plus rules and facts whose first argument is a variable, come back).
        """
        e = self._entries.get(_pkey(lit))
        if e is None:
            return iter(())
        if first is None or not e.by_first:
            return iter(e.order())
        keys = e.by_first.get(first, ())
        if not e.loose:
            if len(keys) == 1:  # type: ignore[arg-type]
                return iter((e.items[keys[0]][1],))  # type: ignore[index]
            items = [e.items[k] for k in keys]  # type: ignore[union-attr]
        else:
            items = [e.items[k] for k in keys]  # type: ignore[union-attr]
            items.extend(e.items[k] for k in e.loose)
        items.sort(key=_seq)
        return (item for _, item in items)

    def predicate(
        self, functor: str, arity: int, negated: bool = False, ns: Term | None = None
    ) -> tuple[Struct | Rule, ...]:
        """All beliefs and rules of one predicate, in order."""
        e = self._entries.get((functor, arity, negated, ns))
        return e.order() if e is not None else ()

    def __iter__(self) -> Iterator[Struct | Rule]:
        """Every belief and rule, predicate by predicate (predicates in no special order)."""
        for _, e in self._entries.items():
            yield from e.order()

    def beliefs(self) -> Iterator[Struct]:
        """Every belief (not rule)."""
        for item in self:
            if type(item) is Struct:
                yield item

    def percepts(self) -> Iterator[Struct]:
        """The beliefs annotated ``source(percept)``."""
        return self._percepts.values()

    def __len__(self) -> int:
        return sum(len(e.items) for e in self._entries.values())

    def __contains__(self, lit: object) -> bool:
        """Whether ``lit`` is believed with (at least) its annotations."""
        if not isinstance(lit, Struct):
            return False
        found = self.find(lit)
        return found is not None and set(lit.annots) <= set(found.annots)

    # ---- changing --------------------------------------------------------------------------

    def add(self, lit: Struct, at_end: bool = False) -> tuple[BeliefBase, Struct | None]:
        """The base with ``lit`` added, and the literal to announce as ``+lit`` (None when it
        was already believed with all these annotations)."""
        pk = _pkey(lit)
        e = self._entries.get(pk) or _EMPTY_ENTRY
        key = lit.args
        found = e.items.get(key)
        percepts = self._percepts
        if found is not None:
            seq, old = found
            if type(old) is Struct:
                new_annots = [a for a in lit.annots if a not in old.annots]
                if not new_annots:
                    return self, None
                merged = old.with_annots(sorted_annots((*old.annots, *new_annots)))
                items = e.items.set(key, (seq, merged))
                if SOURCE_PERCEPT in lit.annots or (pk, key) in percepts:
                    percepts = percepts.set((pk, key), merged)
                entry = _Entry(items, e.by_first, e.loose)
                return BeliefBase(self._entries.set(pk, entry), percepts, self._seq), lit
        n = self._seq + 1
        seq = n if at_end else -n
        items = e.items.set(key, (seq, lit))
        first = _index_of(key)
        if first is not None:
            by_first = e.by_first.set(first, (*e.by_first.get(first, ()), key))  # type: ignore[misc]
            loose = e.loose
        else:
            by_first = e.by_first
            loose = e.loose.set(key, seq)
        if SOURCE_PERCEPT in lit.annots:
            percepts = percepts.set((pk, key), lit)
        entry = _Entry(items, by_first, loose)
        return BeliefBase(self._entries.set(pk, entry), percepts, n), lit

    def add_rule(self, rule: Rule, at_end: bool = True) -> BeliefBase:
        """The base with a rule added (rules make no events)."""
        head = rule.head
        pk = _pkey(head)
        e = self._entries.get(pk) or _EMPTY_ENTRY
        key = ("rule", rule)
        if key in e.items:
            return self
        n = self._seq + 1
        seq = n if at_end else -n
        entry = _Entry(e.items.set(key, (seq, rule)), e.by_first, e.loose.set(key, seq))
        return BeliefBase(self._entries.set(pk, entry), self._percepts, n)

    def remove(self, lit: Struct) -> tuple[BeliefBase, Struct | None]:
        """The base without ``lit``'s annotations on the belief with its arguments (the belief
        goes when no source annotation is left), and the literal to announce as ``-lit``; None
        when nothing changed (not believed, or believed without those annotations)."""
        pk = _pkey(lit)
        e = self._entries.get(pk)
        if e is None:
            return self, None
        key = lit.args
        found = e.items.get(key)
        if found is None:
            return self, None
        seq, old = found
        if type(old) is not Struct:
            return self, None
        if not all(a in old.annots for a in lit.annots):
            return self, None
        remaining = tuple(a for a in old.annots if a not in lit.annots)
        percepts = self._percepts
        if SOURCE_PERCEPT in lit.annots:
            percepts = percepts.delete((pk, key))
        if any(type(a) is Struct and a.functor == "source" for a in remaining):
            kept = old.with_annots(remaining)
            if (pk, key) in percepts:
                percepts = percepts.set((pk, key), kept)
            entry = _Entry(e.items.set(key, (seq, kept)), e.by_first, e.loose)
            return BeliefBase(self._entries.set(pk, entry), percepts, self._seq), lit
        percepts = percepts.delete((pk, key))
        items = e.items.delete(key)
        if not items:
            return BeliefBase(self._entries.delete(pk), percepts, self._seq), lit
        first = _index_of(key)
        by_first, loose = e.by_first, e.loose
        if first is not None:
            rest = tuple(k for k in by_first.get(first, ()) if k != key)  # type: ignore[union-attr]
            by_first = by_first.set(first, rest) if rest else by_first.delete(first)
        else:
            loose = loose.delete(key)
        entry = _Entry(items, by_first, loose)
        return BeliefBase(self._entries.set(pk, entry), percepts, self._seq), lit

    def remove_rule(self, rule: Rule) -> BeliefBase:
        pk = _pkey(rule.head)
        e = self._entries.get(pk)
        key = ("rule", rule)
        if e is None or key not in e.items:
            return self
        items = e.items.delete(key)
        if not items:
            return BeliefBase(self._entries.delete(pk), self._percepts, self._seq)
        entry = _Entry(items, e.by_first, e.loose.delete(key))
        return BeliefBase(self._entries.set(pk, entry), self._percepts, self._seq)

    def abolish(
        self, functor: str, arity: int, negated: bool = False, ns: Term | None = None
    ) -> BeliefBase:
        """The base without any belief or rule of that predicate."""
        pk = (functor, arity, negated, ns)
        e = self._entries.get(pk)
        if e is None:
            return self
        percepts = self._percepts
        for key in e.items:
            percepts = percepts.delete((pk, key))
        return BeliefBase(self._entries.delete(pk), percepts, self._seq)

    # ---- identity --------------------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        return isinstance(other, BeliefBase) and (self is other or self._entries == other._entries)

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash(self._entries)
        return h

    def __repr__(self) -> str:
        from agentbox.lang.printer import format_term

        shown = [
            format_term(b) if isinstance(b, Struct) else format_term(b.head) + " :- ..."
            for b in self
        ]
        return f"BeliefBase({', '.join(shown)})"
