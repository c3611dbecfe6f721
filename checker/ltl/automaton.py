"""Transition-based generalized Büchi automata (TGBA) over valuations of atoms.

A transition carries a guard (atoms that must hold, atoms that must not) and the set of
acceptance sets it belongs to. A run is accepting when, for every acceptance set, it takes
transitions of that set infinitely often. With no acceptance sets every infinite run accepts.
The guard of a transition is read in the current position of the word, so a run over
`v0 v1 v2 ...` takes its i-th transition on `vi`, as SPIN's never claims do.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from checker.scc import strongly_connected_components


@dataclass(frozen=True, slots=True)
class Transition:
    """A guarded edge: enabled on valuations containing `pos` and disjoint from `neg`."""

    pos: frozenset[str]
    neg: frozenset[str]
    target: int
    acc: frozenset[int]

    def enabled(self, valuation: frozenset[str] | set[str]) -> bool:
        return self.pos <= valuation and self.neg.isdisjoint(valuation)

    def guard_text(self) -> str:
        lits = sorted([p for p in self.pos] + [f"!{n}" for n in self.neg])
        return " & ".join(lits) if lits else "true"


@dataclass(frozen=True, slots=True)
class Automaton:
    """A TGBA with states 0..n-1; `universal` states accept every suffix (the `true` sink)."""

    formula: str
    atoms: tuple[str, ...]
    initial: tuple[int, ...]
    transitions: tuple[tuple[Transition, ...], ...]
    acceptance_sets: int
    state_names: tuple[str, ...]
    universal: frozenset[int]

    @property
    def num_states(self) -> int:
        return len(self.transitions)

    @property
    def num_transitions(self) -> int:
        return sum(len(ts) for ts in self.transitions)

    def is_empty(self) -> bool:
        """True when the automaton accepts no word at all."""
        return not self.initial

    def accepts(self, prefix: Sequence[Iterable[str]], cycle: Sequence[Iterable[str]]) -> bool:
        """Whether the lasso word `prefix (cycle)^ω` is accepted; letters are sets of true atoms."""
        if not cycle:
            raise ValueError("the cycle of a lasso word must not be empty")
        word = [frozenset(x) for x in list(prefix) + list(cycle)]
        n = len(word)
        loop = len(prefix)
        full = frozenset(range(self.acceptance_sets))

        def nxt(i: int) -> int:
            return i + 1 if i + 1 < n else loop

        def succ(node: tuple[int, int]) -> list[tuple[int, int]]:
            q, i = node
            return [(t.target, nxt(i)) for t in self.transitions[q] if t.enabled(word[i])]

        starts = [(q, 0) for q in self.initial]
        seen: set[tuple[int, int]] = set(starts)
        stack = list(starts)
        while stack:
            node = stack.pop()
            for m in succ(node):
                if m not in seen:
                    seen.add(m)
                    stack.append(m)
        for comp in strongly_connected_components(sorted(seen), succ):
            members = set(comp)
            marks: set[int] = set()
            cyclic = False
            for q, i in comp:
                for t in self.transitions[q]:
                    if t.enabled(word[i]) and (t.target, nxt(i)) in members:
                        cyclic = True
                        marks |= t.acc
            if cyclic and marks >= full:
                return True
        return False

    def to_dot(self) -> str:
        """Graphviz text of the automaton, for documentation and debugging."""
        lines = ["digraph automaton {", "  rankdir=LR;", "  node [shape=circle, fontsize=10];"]
        for q in self.initial:
            lines.append(f"  init{q} [shape=point]; init{q} -> q{q};")
        for q, ts in enumerate(self.transitions):
            name = self.state_names[q].replace('"', '\\"')
            lines.append(f'  q{q} [label="{q}\\n{name}"];')
            for t in ts:
                acc = " {" + ",".join(str(a) for a in sorted(t.acc)) + "}" if t.acc else ""
                label = (t.guard_text() + acc).replace('"', '\\"')
                lines.append(f'  q{q} -> q{t.target} [label="{label}"];')
        lines.append("}")
        return "\n".join(lines) + "\n"


def reduce_automaton(aut: Automaton) -> Automaton:
    """Remove useless states, subsumed transitions and bisimilar duplicates; same language."""
    aut = _prune(aut)
    for _ in range(8):
        before = (aut.num_states, aut.num_transitions)
        aut = _prune(_quotient(_strip_acceptance(_merge_transitions(aut))))
        if (aut.num_states, aut.num_transitions) == before:
            break
    return _renumber_acceptance(aut)


def _accepting_components(aut: Automaton) -> tuple[list[list[int]], set[int]]:
    """SCCs of the automaton and the set of states lying in an accepting one."""
    full = frozenset(range(aut.acceptance_sets))
    comps = strongly_connected_components(
        range(aut.num_states), lambda q: [t.target for t in aut.transitions[q]]
    )
    good: set[int] = set()
    for comp in comps:
        members = set(comp)
        marks: set[int] = set()
        cyclic = False
        for q in comp:
            for t in aut.transitions[q]:
                if t.target in members:
                    cyclic = True
                    marks |= t.acc
        if cyclic and marks >= full:
            good |= members
    return comps, good


def _prune(aut: Automaton) -> Automaton:
    """Keep only states reachable from the initial ones that can reach an accepting cycle."""
    _, good = _accepting_components(aut)
    # backward closure of the good states
    preds: dict[int, set[int]] = {q: set() for q in range(aut.num_states)}
    for q, ts in enumerate(aut.transitions):
        for t in ts:
            preds[t.target].add(q)
    live = set(good)
    stack = list(good)
    while stack:
        q = stack.pop()
        for p in preds[q]:
            if p not in live:
                live.add(p)
                stack.append(p)
    # forward closure from the initial states, through live states only
    reach: list[int] = []
    seen: set[int] = set()
    stack = [q for q in aut.initial if q in live]
    for q in stack:
        seen.add(q)
    while stack:
        q = stack.pop()
        reach.append(q)
        for t in aut.transitions[q]:
            if t.target in live and t.target not in seen:
                seen.add(t.target)
                stack.append(t.target)
    order = sorted(reach)
    return _restrict(aut, order)


def _restrict(aut: Automaton, keep: list[int]) -> Automaton:
    index = {q: i for i, q in enumerate(keep)}
    trans = tuple(
        tuple(
            Transition(t.pos, t.neg, index[t.target], t.acc)
            for t in aut.transitions[q]
            if t.target in index
        )
        for q in keep
    )
    return Automaton(
        formula=aut.formula,
        atoms=aut.atoms,
        initial=tuple(sorted({index[q] for q in aut.initial if q in index})),
        transitions=trans,
        acceptance_sets=aut.acceptance_sets,
        state_names=tuple(aut.state_names[q] for q in keep),
        universal=frozenset(index[q] for q in aut.universal if q in index),
    )


def simplify_transitions(ts: Iterable[Transition]) -> tuple[Transition, ...]:
    """Drop transitions implied by another one and merge pairs differing in one literal."""
    items = set(ts)
    changed = True
    while changed:
        changed = False
        by_key: dict[tuple[int, frozenset[int]], list[Transition]] = {}
        for t in items:
            by_key.setdefault((t.target, t.acc), []).append(t)
        for group in by_key.values():
            for a in group:
                for b in group:
                    if a is b or a not in items or b not in items:
                        continue
                    merged = _merge_pair(a, b)
                    if merged is not None:
                        items.discard(a)
                        items.discard(b)
                        items.add(merged)
                        changed = True
        # subsumption: a makes b redundant when a's guard is weaker and a's marks a superset
        for a in list(items):
            for b in list(items):
                if (
                    a is not b
                    and a in items
                    and b in items
                    and a.target == b.target
                    and a.pos <= b.pos
                    and a.neg <= b.neg
                    and a.acc >= b.acc
                ):
                    items.discard(b)
                    changed = True
    return tuple(
        sorted(items, key=lambda t: (t.target, sorted(t.pos), sorted(t.neg), sorted(t.acc)))
    )


def _merge_pair(a: Transition, b: Transition) -> Transition | None:
    """`p & g` and `!p & g` with the same target and marks merge into `g`."""
    if a.pos == b.pos or a.neg == b.neg:
        return None
    da, db = a.pos - b.pos, b.pos - a.pos
    if len(da) == 1 and not db:
        p = next(iter(da))
        if b.neg == a.neg | {p} and p not in a.neg:
            return Transition(b.pos, a.neg, a.target, a.acc)
    if len(db) == 1 and not da:
        p = next(iter(db))
        if a.neg == b.neg | {p} and p not in b.neg:
            return Transition(a.pos, b.neg, a.target, a.acc)
    return None


def _merge_transitions(aut: Automaton) -> Automaton:
    trans = tuple(simplify_transitions(ts) for ts in aut.transitions)
    return _replace(aut, transitions=trans)


def _strip_acceptance(aut: Automaton) -> Automaton:
    """Marks only matter inside SCCs: clear those on edges leaving an SCC or in rejecting ones.

    Clearing inside a non-accepting SCC is harmless (no accepting run stays there), and giving
    edges between SCCs no marks makes more states look alike for the quotient.
    """
    comps, good = _accepting_components(aut)
    comp_of: dict[int, int] = {}
    for i, comp in enumerate(comps):
        for q in comp:
            comp_of[q] = i
    full = frozenset(range(aut.acceptance_sets))
    trans: list[tuple[Transition, ...]] = []
    for q, ts in enumerate(aut.transitions):
        row: list[Transition] = []
        for t in ts:
            if comp_of[q] != comp_of[t.target] or q not in good:
                acc: frozenset[int] = frozenset()
            elif q in aut.universal and t.target == q:
                acc = full  # the true sink's self-loop: any cycle there accepts
            else:
                acc = t.acc
            row.append(Transition(t.pos, t.neg, t.target, acc))
        trans.append(tuple(row))
    return _replace(aut, transitions=tuple(trans))


def _quotient(aut: Automaton) -> Automaton:
    """Merge bisimilar states (same guards, marks and target classes), by partition refinement."""
    n = aut.num_states
    if n == 0:
        return aut
    cls = [0] * n
    for _ in range(n + 1):
        sigs: dict[tuple[object, ...], int] = {}
        new = [0] * n
        for q in range(n):
            sig = (
                cls[q],
                q in aut.universal,
                frozenset((t.pos, t.neg, cls[t.target], t.acc) for t in aut.transitions[q]),
            )
            new[q] = sigs.setdefault(sig, len(sigs))
        if len(set(new)) == len(set(cls)):
            cls = new
            break
        cls = new
    count = max(cls) + 1
    if count == n:
        return aut
    rep: dict[int, int] = {}
    for q in range(n):
        rep.setdefault(cls[q], q)
    trans = tuple(
        simplify_transitions(
            Transition(t.pos, t.neg, cls[t.target], t.acc) for t in aut.transitions[rep[c]]
        )
        for c in range(count)
    )
    return Automaton(
        formula=aut.formula,
        atoms=aut.atoms,
        initial=tuple(sorted({cls[q] for q in aut.initial})),
        transitions=trans,
        acceptance_sets=aut.acceptance_sets,
        state_names=tuple(aut.state_names[rep[c]] for c in range(count)),
        universal=frozenset(cls[q] for q in aut.universal),
    )


def _renumber_acceptance(aut: Automaton) -> Automaton:
    """Drop acceptance sets that every cycle-closing transition belongs to, renumber the rest."""
    comps, _ = _accepting_components(aut)
    comp_of = {q: i for i, comp in enumerate(comps) for q in comp}
    used: set[int] = set()
    for q, ts in enumerate(aut.transitions):
        for t in ts:
            if comp_of[q] == comp_of[t.target]:
                used |= set(range(aut.acceptance_sets)) - t.acc
    # an acceptance set containing every transition inside SCCs constrains nothing
    keep = sorted(used)
    index = {a: i for i, a in enumerate(keep)}
    trans = tuple(
        tuple(
            Transition(t.pos, t.neg, t.target, frozenset(index[a] for a in t.acc if a in index))
            for t in ts
        )
        for ts in aut.transitions
    )
    return Automaton(
        formula=aut.formula,
        atoms=aut.atoms,
        initial=aut.initial,
        transitions=trans,
        acceptance_sets=len(keep),
        state_names=aut.state_names,
        universal=aut.universal,
    )


def _replace(aut: Automaton, *, transitions: tuple[tuple[Transition, ...], ...]) -> Automaton:
    return Automaton(
        formula=aut.formula,
        atoms=aut.atoms,
        initial=aut.initial,
        transitions=transitions,
        acceptance_sets=aut.acceptance_sets,
        state_names=aut.state_names,
        universal=aut.universal,
    )
