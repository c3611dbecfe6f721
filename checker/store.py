"""Visited-state stores for the search: full states, or 64-bit fingerprints (TLC style).

Both remember, for each visited state, the state it was first reached from, so a path can be
rebuilt. The full store keeps a dict from state to parent state. The fingerprint store keeps
fingerprints and parent numbers (20 to 28 bytes a state, see `FingerprintStore`), and rebuilds a path
by walking the chain of parents back and then replaying it forward from the initial states,
matching successors by fingerprint, as TLC does.
"""

from __future__ import annotations

import itertools
import sys
from array import array
from collections.abc import Callable, Hashable, Iterable
from typing import Any, Literal

from checker.fingerprint import MASK64, PHI, fingerprint

StoreKind = Literal["full", "fingerprint"]
PathStep = tuple[str | None, Any]  # (label of the transition into the state, state)


class TraceRebuildError(RuntimeError):
    """A fingerprint path could not be replayed: the sign of a fingerprint collision."""


class FullStore:
    """Visited states in a dict mapping each state to its parent (None for initial states)."""

    kind: StoreKind = "full"

    def __init__(self) -> None:
        self.parent: dict[Any, Any] = {}

    def __len__(self) -> int:
        return len(self.parent)

    def key(self, state: Any) -> Any:
        return state

    def add(self, state: Any, parent_key: Any) -> bool:
        if state in self.parent:
            return False
        self.parent[state] = parent_key
        return True

    def __contains__(self, state: Any) -> bool:
        return state in self.parent

    @property
    def nbytes(self) -> int:
        """Bytes of the dict itself (states and their parents are counted by the model)."""
        return sys.getsizeof(self.parent)

    def path(
        self,
        state: Any,
        initial: Callable[[], Iterable[Any]],
        successors: Callable[[Any], Iterable[tuple[str, Any]]],
    ) -> list[PathStep]:
        """The path from an initial state to `state`, with transition labels."""
        chain = [state]
        p = self.parent[state]
        while p is not None:
            chain.append(p)
            p = self.parent[p]
        chain.reverse()
        out: list[PathStep] = [(None, chain[0])]
        for prev, cur in itertools.pairwise(chain):
            out.append((_label_between(successors, prev, cur), cur))
        return out


class FingerprintStore:
    """Visited states as 64-bit fingerprints, numbered in the order they were first reached.

    `fps[i]` is the fingerprint of state i and `parents[i]` the number of the state it was
    reached from (`NO_PARENT` for initial states). The hash table `slots` holds state number + 1
    (0 = empty) in a 4-byte open-addressing array kept at most half full, so a state costs
    8 + 4 bytes plus 8 to 16 bytes of table: 20 to 28 bytes in all. Breadth-first search
    appends states in the order it queues them, which lets it know each queued state's number
    without storing it.
    """

    kind: StoreKind = "fingerprint"
    NO_PARENT = 0xFFFFFFFF

    def __init__(self, capacity: int = 1 << 14) -> None:
        self.fps = array("Q")
        self.parents = array("I")
        self._allocate(max(4, (max(capacity, 16) - 1).bit_length()))

    def _allocate(self, bits: int) -> None:
        self.slots = array("I", bytes(4 * (1 << bits)))
        self.shift = 64 - bits
        self.mask = (1 << bits) - 1
        self.limit = (1 << bits) // 2

    def __len__(self) -> int:
        return len(self.fps)

    def find(self, fp: int) -> int:
        """The number of the state with fingerprint `fp`, or -1."""
        slots, fps, mask = self.slots, self.fps, self.mask
        i = ((fp * PHI) & MASK64) >> self.shift
        v = slots[i]
        while v:
            if fps[v - 1] == fp:
                return v - 1
            i = (i + 1) & mask
            v = slots[i]
        return -1

    def insert(self, fp: int, parent: int) -> bool:
        """Add fingerprint `fp` reached from state number `parent`; False if already there."""
        slots, fps, mask = self.slots, self.fps, self.mask
        i = ((fp * PHI) & MASK64) >> self.shift
        v = slots[i]
        while v:
            if fps[v - 1] == fp:
                return False
            i = (i + 1) & mask
            v = slots[i]
        fps.append(fp)
        self.parents.append(parent)
        slots[i] = len(fps)
        if len(fps) > self.limit:
            self.grow()
        return True

    def grow(self) -> None:
        """Double the table and re-insert every state number."""
        self._allocate(64 - self.shift + 1)
        slots, mask, shift = self.slots, self.mask, self.shift
        for n, fp in enumerate(self.fps, start=1):
            i = ((fp * PHI) & MASK64) >> shift
            while slots[i]:
                i = (i + 1) & mask
            slots[i] = n

    def key(self, state: Hashable) -> int:
        return self.find(fingerprint(state))

    def add(self, state: Hashable, parent_key: int) -> bool:
        return self.insert(fingerprint(state), parent_key)

    def __contains__(self, state: Hashable) -> bool:
        return self.find(fingerprint(state)) >= 0

    @property
    def nbytes(self) -> int:
        """Bytes held by the three arrays (allocated length, not capacity)."""
        return (
            self.fps.itemsize * len(self.fps)
            + self.parents.itemsize * len(self.parents)
            + self.slots.itemsize * len(self.slots)
        )

    def path(
        self,
        state: Any,
        initial: Callable[[], Iterable[Any]],
        successors: Callable[[Any], Iterable[tuple[str, Any]]],
    ) -> list[PathStep]:
        """Rebuild the path to `state` by replaying its fingerprint chain from the start."""
        n = self.find(fingerprint(state))
        if n < 0:
            raise TraceRebuildError("the violating state is not in the store")
        chain = [self.fps[n]]
        while self.parents[n] != self.NO_PARENT:
            n = self.parents[n]
            chain.append(self.fps[n])
            if len(chain) > len(self.fps):
                raise TraceRebuildError("fingerprint parent chain has a cycle")
        chain.reverse()
        cur = next((s for s in initial() if fingerprint(s) == chain[0]), None)
        if cur is None:
            raise TraceRebuildError("no initial state has the first fingerprint of the path")
        out: list[PathStep] = [(None, cur)]
        for fp in chain[1:]:
            step = next(((lb, t) for lb, t in successors(cur) if fingerprint(t) == fp), None)
            if step is None:
                raise TraceRebuildError("a fingerprint of the path matches no successor")
            out.append(step)
            cur = step[1]
        return out


def _label_between(
    successors: Callable[[Any], Iterable[tuple[str, Any]]], prev: Any, cur: Any
) -> str:
    for label, t in successors(prev):
        if t == cur:
            return label
    raise TraceRebuildError("the model's successors changed between exploration and replay")


def make_store(kind: StoreKind) -> FullStore | FingerprintStore:
    if kind == "full":
        return FullStore()
    if kind == "fingerprint":
        return FingerprintStore()
    raise ValueError(f"store must be 'full' or 'fingerprint', not {kind!r}")
