"""The belief base: beliefs and rules, persistent, indexed by predicate and first argument.

It keeps Jason's order (a belief added with ``+b`` goes in front of the others of its predicate,
``+>b`` at the end; initial beliefs in source order) because queries answer in that order. A
belief that is already there gains the annotations it did not have, and adding it again with
no new annotation changes nothing — so it makes no event. A belief with free variables added
by a plan body is always a new one, as in Jason, where the body renames them apart first (so two
``+p(X)`` make two beliefs ``p(_)``). ``source(percept)``, ``source(self)``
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
from agentbox.lang.printer import format_term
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

    __slots__ = ("_hash", "_loose_order", "_order", "_positions", "by_first", "items", "loose")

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
        self._loose_order: tuple[Struct | Rule, ...] | None = None
        self._hash: int | None = None
        # argument position -> (ground argument -> candidates in order, candidates for any other)
        self._positions: (
            dict[int, tuple[dict[Term, tuple[Struct | Rule, ...]], tuple[Struct | Rule, ...]]]
            | None
        ) = None

    def order(self) -> tuple[Struct | Rule, ...]:
        o = self._order
        if o is None:
            o = self._order = tuple(item for _, item in sorted(self.items.values(), key=_seq))
        return o

    def loose_order(self) -> tuple[Struct | Rule, ...]:
        """The rules and facts not indexed by a ground first argument, in order."""
        o = self._loose_order
        if o is None:
            found = [self.items[k] for k in self.loose]
            o = self._loose_order = tuple(item for _, item in sorted(found, key=_seq))
        return o

    def at_position(
        self, pos: int
    ) -> tuple[dict[Term, tuple[Struct | Rule, ...]], tuple[Struct | Rule, ...]]:
        """The entry indexed by its argument at ``pos``, built once (entries are immutable, and
        those of unchanging predicates are shared by every later belief base)."""
        positions = self._positions
        if positions is None:
            positions = self._positions = {}
        got = positions.get(pos)
        if got is None:
            by_key: dict[Term, list[Struct | Rule]] = {}
            loose: list[Struct | Rule] = []
            for item in self.order():
                arg = item.args[pos] if type(item) is Struct else None
                if arg is None or not arg.ground:
                    loose.append(item)
                    for bucket in by_key.values():
                        bucket.append(item)
                else:
                    by_key.setdefault(arg, list(loose)).append(item)
            got = positions[pos] = ({k: tuple(v) for k, v in by_key.items()}, tuple(loose))
        return got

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


class _Copy:
    """The key of a further belief with the same arguments as one already there (a belief with
    free variables added by a plan body is always new: see :meth:`BeliefBase.add`)."""

    __slots__ = ("args", "n")

    def __init__(self, args: tuple[Term, ...], n: int) -> None:
        self.args = args
        self.n = n

    def __eq__(self, other: object) -> bool:
        return type(other) is _Copy and self.n == other.n and self.args == other.args

    def __hash__(self) -> int:
        return hash((self.args, self.n))


def _first_key(parts: Any, args: tuple[Term, ...]) -> Any:
    """The key of the first belief (in the base's order) with these arguments; None: none."""
    items = parts[0]
    if args in items:
        if all(args[i].ground for i in range(len(args))):
            return args  # ground: there are no copies
    elif all(a.ground for a in args):
        return None
    first = _index_of(args)
    keys = parts[1].get(first, ()) if first is not None else tuple(parts[2])
    found = [k for k in keys if (k == args or (type(k) is _Copy and k.args == args)) and k in items]
    if not found:
        return None
    return min(found, key=lambda k: items[k][0])


class _Edit:
    """Changes to a base, made predicate by predicate and turned into a new base once."""

    __slots__ = ("base", "entries", "percepts", "seq", "work")

    def __init__(self, base: BeliefBase) -> None:
        self.base = base
        self.percepts = base._percepts
        self.seq = base._seq
        # predicate -> [items, by_first, loose] being changed
        self.work: dict[PredicateKey, list[Any]] = {}

    def _parts(self, pk: PredicateKey) -> list[Any]:
        parts = self.work.get(pk)
        if parts is None:
            e = self.base._entries.get(pk) or _EMPTY_ENTRY
            parts = self.work[pk] = [e.items, e.by_first, e.loose]
        return parts

    def add(self, lit: Struct, at_end: bool, fresh: bool = False) -> Struct | None:
        pk = _pkey(lit)
        parts = self._parts(pk)
        items = parts[0]
        key: Any = lit.args
        found = items.get(key)
        if found is not None and fresh:
            # another copy: its variables are not those of the belief already there
            key = _Copy(key, self.seq + 1)
            found = None
        if found is not None:
            seq, old = found
            if type(old) is Struct:
                new_annots = [a for a in lit.annots if a not in old.annots]
                if not new_annots:
                    return None
                merged = old.with_annots(sorted_annots((*old.annots, *new_annots)))
                parts[0] = items.set(key, (seq, merged))
                if SOURCE_PERCEPT in lit.annots or (pk, key) in self.percepts:
                    self.percepts = self.percepts.set((pk, key), merged)
                return lit
        n = self.seq = self.seq + 1
        seq = n if at_end else -n
        parts[0] = items.set(key, (seq, lit))
        first = _index_of(lit.args)
        if first is not None:
            parts[1] = parts[1].set(first, (*parts[1].get(first, ()), key))
        else:
            parts[2] = parts[2].set(key, seq)
        if SOURCE_PERCEPT in lit.annots:
            self.percepts = self.percepts.set((pk, key), lit)
        return lit

    def remove(self, lit: Struct) -> Struct | None:
        pk = _pkey(lit)
        if pk not in self.work and pk not in self.base._entries:
            return None
        parts = self._parts(pk)
        items = parts[0]
        key = _first_key(parts, lit.args)
        if key is None:
            return None
        seq, old = items[key]
        if type(old) is not Struct or not all(a in old.annots for a in lit.annots):
            return None
        remaining = tuple(a for a in old.annots if a not in lit.annots)
        percepts = self.percepts
        if SOURCE_PERCEPT in lit.annots:
            percepts = percepts.delete((pk, key))
        if any(type(a) is Struct and a.functor == "source" for a in remaining):
            kept = old.with_annots(remaining)
            if (pk, key) in percepts:
                percepts = percepts.set((pk, key), kept)
            parts[0] = items.set(key, (seq, kept))
            self.percepts = percepts
            return lit
        self.percepts = percepts.delete((pk, key))
        parts[0] = items.delete(key)
        first = _index_of(lit.args)
        if first is not None:
            rest = tuple(k for k in parts[1].get(first, ()) if k != key)
            parts[1] = parts[1].set(first, rest) if rest else parts[1].delete(first)
        else:
            parts[2] = parts[2].delete(key)
        return lit

    def finish(self) -> BeliefBase:
        entries = self.base._entries
        for pk, (items, by_first, loose) in self.work.items():
            old = entries.get(pk)
            if old is not None and old.items is items:
                continue  # looked at, not changed
            entries = (
                entries.set(pk, _Entry(items, by_first, loose)) if items else entries.delete(pk)
            )
        return BeliefBase(entries, self.percepts, self.seq)


class BeliefBase:
    """An immutable belief base; every update returns a new base."""

    __slots__ = ("_entries", "_hash", "_percepts", "_seq", "derived", "perceived", "sensed")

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
        # the percepts (the very object) this base's percept beliefs were last made to match:
        # perceiving them again changes nothing. Not part of the base's value.
        self.sensed: object = None
        # percepts -> (the base after perceiving them, literals removed, literals added): a
        # cache of BUF's results from this base, kept by the base for its lifetime
        self.perceived: (
            dict[tuple[Struct, ...], tuple[BeliefBase, list[Struct], list[Struct]]] | None
        ) = None
        # what other parts of the engine derive from this base and keep with it, by key
        self.derived: dict[object, object] | None = None

    # ---- reading ---------------------------------------------------------------------------

    def find(self, lit: Struct) -> Struct | None:
        """The stored belief with ``lit``'s predicate and arguments (any annotations)."""
        e = self._entries.get(_pkey(lit))
        if e is None:
            return None
        key = _first_key((e.items, e.by_first, e.loose), lit.args)
        if key is None:
            return None
        found = e.items[key]
        if type(found[1]) is not Struct:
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
            if not keys:  # only rules (a recursive call, say) and facts of any first argument
                return iter(e.loose_order())
            items = [e.items[k] for k in keys]
            items.extend(e.items[k] for k in e.loose)
        items.sort(key=_seq)
        return (item for _, item in items)

    def candidates_at(self, lit: Struct, pos: int, key: Term) -> tuple[Struct | Rule, ...]:
        """Like :meth:`candidates`, for a query whose argument at ``pos`` is the ground ``key``."""
        e = self._entries.get(_pkey(lit))
        if e is None:
            return ()
        by_key, loose = e.at_position(pos)
        return by_key.get(key, loose)

    def size(self, lit: Struct) -> int:
        """How many beliefs and rules ``lit``'s predicate has."""
        e = self._entries.get(_pkey(lit))
        return len(e.items) if e is not None else 0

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

    def add(
        self, lit: Struct, at_end: bool = False, fresh: bool = False
    ) -> tuple[BeliefBase, Struct | None]:
        """The base with ``lit`` added, and the literal to announce as ``+lit`` (None when it
        was already believed with all these annotations). ``fresh``: ``lit``'s arguments have variables and
        they are new ones (a plan body's ``+b``, renamed apart as in Jason), so it is a new
        belief even when one with the same arguments is there."""
        edit = _Edit(self)
        done = edit.add(lit, at_end, fresh)
        return (edit.finish(), done) if done is not None else (self, None)

    def perceive(
        self, gone: list[Struct], new: list[Struct]
    ) -> tuple[BeliefBase, list[Struct], list[Struct]]:
        """The base with the percepts ``gone`` (each annotated ``source(percept)``) removed and
        ``new`` added, in that order, each predicate rebuilt once; and the literals removed and
        added, to announce."""
        edit = _Edit(self)
        removed = [r for r in (edit.remove(g) for g in gone) if r is not None]
        added = [a for a in (edit.add(n, False) for n in new) if a is not None]
        return (edit.finish() if removed or added else self), removed, added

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
        edit = _Edit(self)
        done = edit.remove(lit)
        return (edit.finish(), done) if done is not None else (self, None)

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
        shown = [
            format_term(b) if isinstance(b, Struct) else format_term(b.head) + " :- ..."
            for b in self
        ]
        return f"BeliefBase({', '.join(shown)})"
