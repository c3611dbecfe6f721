"""A persistent hash map (a hash array mapped trie): immutable, with structural sharing.

``m.set(k, v)`` and ``m.delete(k)`` return a new map that shares all but O(log32 n) nodes
with ``m``; lookups are O(log32 n). The belief base is built on it so that a state and its
successors share their beliefs, and adding one belief to a base of n costs O(log n), not O(n).

Each node is a tuple ``(bitmap, entries)`` where bit i of ``bitmap`` says whether slot i of
the 32 slots at this level is used and ``entries`` holds, in slot order, either a leaf
``(key, value)`` pair (stored as a 2-tuple) or a child node. Keys whose 60 hash bits are all
equal share a collision node ``(None, ((k, v), ...))``.
"""

from __future__ import annotations

from collections.abc import Hashable, Iterator
from typing import Any, Generic, TypeVar

__all__ = ["PMap"]

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")

_BITS = 5
_MASK = (1 << _BITS) - 1
_MAX_SHIFT = 60
_MISSING: Any = object()

Node = tuple[Any, tuple[Any, ...]]
_EMPTY_NODE: Node = (0, ())


def _popcount(x: int) -> int:
    return x.bit_count()


class _Leaf(tuple):
    """A (key, value) pair, distinguishable from a child node."""

    __slots__ = ()


def _leaf(key: Any, value: Any) -> _Leaf:
    return _Leaf((key, value))


def _set(node: Node, key: Any, value: Any, h: int, shift: int) -> tuple[Node, bool]:
    """``node`` with key bound to value, and whether the key is new."""
    bitmap, entries = node
    if bitmap is None:
        for i, (k, _) in enumerate(entries):
            if k == key:
                return (None, (*entries[:i], _leaf(key, value), *entries[i + 1 :])), False
        return (None, (*entries, _leaf(key, value))), True
    bit = 1 << ((h >> shift) & _MASK)
    idx = _popcount(bitmap & (bit - 1))
    if not bitmap & bit:
        return (bitmap | bit, (*entries[:idx], _leaf(key, value), *entries[idx:])), True
    entry = entries[idx]
    if isinstance(entry, _Leaf):
        k, v = entry
        if k == key:
            if v is value:
                return node, False
            return (bitmap, (*entries[:idx], _leaf(key, value), *entries[idx + 1 :])), False
        child = _split(entry, hash(k), _leaf(key, value), h, shift + _BITS)
        return (bitmap, (*entries[:idx], child, *entries[idx + 1 :])), True
    child, added = _set(entry, key, value, h, shift + _BITS)
    if child is entry:
        return node, added
    return (bitmap, (*entries[:idx], child, *entries[idx + 1 :])), added


def _split(a: _Leaf, ha: int, b: _Leaf, hb: int, shift: int) -> Node:
    """A node holding two leaves whose hashes agree below ``shift``."""
    if shift > _MAX_SHIFT:  # every hash bit agrees: a collision node
        return (None, (a, b))
    ia = (ha >> shift) & _MASK
    ib = (hb >> shift) & _MASK
    if ia == ib:
        return (1 << ia, (_split(a, ha, b, hb, shift + _BITS),))
    if ia < ib:
        return ((1 << ia) | (1 << ib), (a, b))
    return ((1 << ia) | (1 << ib), (b, a))


def _delete(node: Node, key: Any, h: int, shift: int) -> Node | None:
    """``node`` without key (``node`` itself when the key is absent); None when emptied."""
    bitmap, entries = node
    if bitmap is None:
        rest = tuple(e for e in entries if e[0] != key)
        if len(rest) == len(entries):
            return node
        return (None, rest) if len(rest) > 1 else _single(rest[0], shift) if rest else None
    bit = 1 << ((h >> shift) & _MASK)
    if not bitmap & bit:
        return node
    idx = _popcount(bitmap & (bit - 1))
    entry = entries[idx]
    if isinstance(entry, _Leaf):
        if entry[0] != key:
            return node
        if len(entries) == 1:
            return None
        return (bitmap & ~bit, (*entries[:idx], *entries[idx + 1 :]))
    child = _delete(entry, key, h, shift + _BITS)
    if child is entry:
        return node
    if child is None:
        if len(entries) == 1:
            return None
        return (bitmap & ~bit, (*entries[:idx], *entries[idx + 1 :]))
    # a child left with a single leaf is pulled up
    if child[0] is not None and len(child[1]) == 1 and isinstance(child[1][0], _Leaf):
        return (bitmap, (*entries[:idx], child[1][0], *entries[idx + 1 :]))
    return (bitmap, (*entries[:idx], child, *entries[idx + 1 :]))


def _single(leaf: _Leaf, shift: int) -> Node:
    return (1 << ((hash(leaf[0]) >> shift) & _MASK), (leaf,))


def _items(node: Node) -> Iterator[tuple[Any, Any]]:
    stack = [node[1]]
    while stack:
        for e in stack.pop():
            if isinstance(e, _Leaf):
                yield e[0], e[1]
            else:
                stack.append(e[1])


class PMap(Generic[K, V]):
    """An immutable mapping; ``set``/``delete`` return new maps sharing structure."""

    __slots__ = ("_hash", "_len", "_root")

    def __init__(self, _root: Node = _EMPTY_NODE, _len: int = 0) -> None:
        self._root = _root
        self._len = _len
        self._hash: int | None = None

    def get(self, key: K, default: V | None = None) -> V | None:
        root = self._root
        if not root[1]:
            return default
        v = _lookup(root, key, hash(key))
        return default if v is _MISSING else v

    def __contains__(self, key: object) -> bool:
        return bool(self._root[1]) and _lookup(self._root, key, hash(key)) is not _MISSING

    def __getitem__(self, key: K) -> V:
        v = _lookup(self._root, key, hash(key)) if self._root[1] else _MISSING
        if v is _MISSING:
            raise KeyError(key)
        return v  # type: ignore[no-any-return]

    def set(self, key: K, value: V) -> PMap[K, V]:
        h = hash(key)
        old = _lookup(self._root, key, h) if self._hash is not None and self._root[1] else _MISSING
        root, added = _set(self._root, key, value, h, 0)
        if root is self._root:
            return self
        m: PMap[K, V] = PMap(root, self._len + 1 if added else self._len)
        if self._hash is not None:  # keep the hash up to date: it is a sum over the items
            change = _item_hash(key, value) - (_item_hash(key, old) if old is not _MISSING else 0)
            m._hash = (self._hash + change) & _HASH_MASK
        return m

    def delete(self, key: K) -> PMap[K, V]:
        if not self._root[1]:
            return self
        h = hash(key)
        old = _lookup(self._root, key, h) if self._hash is not None else _MISSING
        root = _delete(self._root, key, h, 0)
        if root is self._root:
            return self
        m: PMap[K, V] = PMap(root if root is not None else _EMPTY_NODE, self._len - 1)
        if self._hash is not None and old is not _MISSING:
            m._hash = (self._hash - _item_hash(key, old)) & _HASH_MASK
        return m

    def items(self) -> Iterator[tuple[K, V]]:
        return _items(self._root)

    def keys(self) -> Iterator[K]:
        return (k for k, _ in _items(self._root))

    def values(self) -> Iterator[V]:
        return (v for _, v in _items(self._root))

    def __iter__(self) -> Iterator[K]:
        return self.keys()

    def __len__(self) -> int:
        return self._len

    def __bool__(self) -> bool:
        return self._len > 0

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        if not isinstance(other, PMap) or self._len != other._len:
            return False
        if self._hash is not None and other._hash is not None and self._hash != other._hash:
            return False
        if _same_nodes(self._root, other._root):
            return True
        for k, v in _items(self._root):
            ov = _lookup(other._root, k, hash(k)) if other._root[1] else _MISSING
            if ov is _MISSING or ov != v:
                return False
        return True

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = 0
            for k, v in _items(self._root):
                h += _item_hash(k, v)
            h = self._hash = h & _HASH_MASK
        return h

    def __repr__(self) -> str:
        return "PMap({" + ", ".join(f"{k!r}: {v!r}" for k, v in _items(self._root)) + "})"


_HASH_MASK = (1 << 61) - 1


def _item_hash(key: Any, value: Any) -> int:
    """An item's part of the map's hash, which is the sum of its items' (order-free, and
    updated in O(1) by ``set`` and ``delete``)."""
    return hash((key, value))


def _same_nodes(a: Node, b: Node) -> bool:
    """Whether two tries hold the same items, node by node; False when their shapes differ
    (the caller then compares item by item). Shared subtries are equal at once."""
    if a is b:
        return True
    ba, ea = a
    bb, eb = b
    if ba != bb or len(ea) != len(eb) or ba is None:
        return False
    for x, y in zip(ea, eb, strict=True):
        if x is y:
            continue
        xl, yl = isinstance(x, _Leaf), isinstance(y, _Leaf)
        if xl != yl:
            return False
        if xl:
            if x[0] != y[0] or x[1] != y[1]:
                return False
        elif not _same_nodes(x, y):
            return False
    return True


def _lookup(node: Node, key: Any, h: int) -> Any:
    shift = 0
    while True:
        bitmap, entries = node
        if bitmap is None:
            for e in entries:
                if e[0] == key:
                    return e[1]
            return _MISSING
        bit = 1 << ((h >> shift) & _MASK)
        if not bitmap & bit:
            return _MISSING
        entry = entries[(bitmap & (bit - 1)).bit_count()]
        if isinstance(entry, _Leaf):
            return entry[1] if entry[0] == key else _MISSING
        node = entry
        shift += _BITS
