"""The on-the-fly product of a transition system with a Büchi automaton, under fairness.

A product node is `(state, automaton state)`. From `(s, q)` the automaton takes a transition
whose guard holds in `s` and the system takes any transition of `s`, so the automaton reads
each state before the system leaves it (SPIN's convention). A state without successors
stutters on a self-loop labelled `STUTTER`.

Every product edge carries a bit set: bit 0 is reserved for the emptiness check ("an edge inside
the component exists"), bits 1..A are the automaton's acceptance sets, and the next bits say
which fairness constraints the edge's label satisfies. The set of constraints enabled in a
state is the union of its labels' bits. Atom valuations are bit masks computed once per
expansion, and the automaton's moves are memoised per (automaton state, valuation).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from checker.ltl.automaton import Automaton
from checker.system import STUTTER, Fairness, TransitionSystem

Node = tuple[Any, int]
Edge = tuple[str, Node, int]  # (label, target node, bits)
CYCLE_BIT = 1


class Product:
    """Expands product nodes; also knows which bits make a component accepting and fair."""

    def __init__(
        self,
        ts: TransitionSystem[Any],
        automaton: Automaton,
        evaluators: Sequence[Callable[[Any], bool]],
        fairness: Sequence[Fairness],
    ) -> None:
        self.ts = ts
        self.automaton = automaton
        self.evaluators = tuple(evaluators)
        self.fairness = tuple(fairness)
        n_acc = automaton.acceptance_sets
        self.acc_bits = ((1 << n_acc) - 1) << 1
        self.need = CYCLE_BIT | self.acc_bits
        shift = 1 + n_acc
        self.fair_bit = tuple(1 << (shift + i) for i in range(len(self.fairness)))
        self.weak_mask = sum(
            b for b, f in zip(self.fair_bit, self.fairness, strict=True) if f.kind == "weak"
        )
        self.strong_mask = sum(
            b for b, f in zip(self.fair_bit, self.fairness, strict=True) if f.kind == "strong"
        )
        self.fair_mask = self.weak_mask | self.strong_mask
        self.all_bits = (1 << (shift + len(self.fairness))) - 1
        self._nq = automaton.num_states
        self._rows = [
            [
                (
                    _mask(t.pos, automaton.atoms),
                    _mask(t.neg, automaton.atoms),
                    t.target,
                    sum(1 << (1 + a) for a in t.acc),
                )
                for t in ts_q
            ]
            for ts_q in automaton.transitions
        ]
        self.universal = tuple(q in automaton.universal for q in range(self._nq))
        self._moves: dict[int, tuple[tuple[int, int], ...]] = {}
        self._label_bits: dict[str, int] = {}
        self._successors = ts.successors

    def initial_nodes(self) -> list[Node]:
        return [(s, q) for s in self.ts.initial_states() for q in self.automaton.initial]

    def valuation(self, state: Any) -> int:
        v = 0
        bit = 1
        for ev in self.evaluators:
            if ev(state):
                v |= bit
            bit <<= 1
        return v

    def moves(self, q: int, valuation: int) -> tuple[tuple[int, int], ...]:
        """Automaton transitions (target, acceptance bits) enabled from `q` on `valuation`."""
        key = valuation * self._nq + q
        got = self._moves.get(key)
        if got is None:
            got = tuple(
                (target, acc)
                for pos, neg, target, acc in self._rows[q]
                if valuation & pos == pos and not valuation & neg
            )
            self._moves[key] = got
        return got

    def label_bits(self, label: str) -> int:
        got = self._label_bits.get(label)
        if got is None:
            got = 0
            for bit, f in zip(self.fair_bit, self.fairness, strict=True):
                if f.matches(label):
                    got |= bit
            self._label_bits[label] = got
        return got

    def expand(self, node: Node) -> tuple[list[Edge], int, int]:
        """Outgoing edges of `node`, the fairness constraints enabled in its state, and the
        number of system transitions of that state (-1 when the automaton blocks, in which case
        the system's successors were not computed)."""
        s, q = node
        moves = self.moves(q, self.valuation(s))
        if not moves:
            return [], 0, -1
        succs = list(self._successors(s))
        n = len(succs)
        if not succs:
            succs = [(STUTTER, s)]
        label_bits = self._label_bits
        enabled = 0
        edges: list[Edge] = []
        push = edges.append
        for label, t in succs:
            b = label_bits.get(label)
            if b is None:
                b = self.label_bits(label)
            enabled |= b
            for q2, acc in moves:
                push((label, (t, q2), acc | b))
        return edges, enabled, n

    def accepting(self, marks: int, enabled_any: int, enabled_all: int) -> bool:
        """Whether a strongly connected set with these accumulated bits has a fair accepting
        cycle: it has an inner edge and every acceptance set, every weak constraint enabled in
        all its states is taken in it, and every strong one enabled anywhere in it is taken."""
        return (
            marks & self.need == self.need
            and not enabled_all & self.weak_mask & ~marks
            and not enabled_any & self.strong_mask & ~marks
        )


def _mask(names: frozenset[str], order: tuple[str, ...]) -> int:
    return sum(1 << order.index(n) for n in names)
