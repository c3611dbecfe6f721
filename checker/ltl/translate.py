"""LTL to transition-based generalized Büchi automaton, by an on-the-fly tableau.

The construction is the one of Couvreur (FM'99) also used by Spot's LTL2TGBA: a state is a set
of obligations (formulas in negation normal form whose conjunction must hold from here on).
Expanding a state yields its transitions: each gives the literals that must hold now, the
obligations for the next position, and the eventualities (`a U b`, `F b`) it postpones. The
transitions that do not postpone an eventuality form that eventuality's acceptance set, so an
accepting run cannot postpone any of them forever. Branches subsumed by another branch are
dropped during expansion, and the finished automaton is reduced (useless states removed,
bisimilar states merged; see `automaton.reduce_automaton`).
"""

from __future__ import annotations

from collections.abc import Iterator

from checker.ltl.automaton import Automaton, Transition, reduce_automaton, simplify_transitions
from checker.ltl.simplify import nnf, simplify
from checker.ltl.syntax import (
    And,
    Atom,
    Const,
    Finally,
    Formula,
    Globally,
    Next,
    Not,
    Or,
    Release,
    Until,
    atoms,
    conj,
    render,
)

Branch = tuple[frozenset[str], frozenset[str], frozenset[Formula], frozenset[Formula]]


def translate(formula: Formula, *, reduce: bool = True) -> Automaton:
    """A TGBA accepting exactly the infinite words that satisfy `formula`."""
    g = simplify(nnf(formula))
    names = tuple(sorted(atoms(g)))
    text = render(formula)
    if g == Const(False):
        return Automaton(text, names, (), (), 0, (), frozenset())
    init = _conjuncts(g)
    index: dict[frozenset[Formula], int] = {init: 0}
    order: list[frozenset[Formula]] = [init]
    eventualities: dict[Formula, int] = {}
    raw: list[list[tuple[frozenset[str], frozenset[str], int, frozenset[Formula]]]] = []
    i = 0
    while i < len(order):
        state = order[i]
        i += 1
        row = []
        for pos, neg, nxt, pending in _expand(state):
            if nxt not in index:
                index[nxt] = len(order)
                order.append(nxt)
            for u in pending:
                eventualities.setdefault(u, len(eventualities))
            row.append((pos, neg, index[nxt], pending))
        raw.append(row)
    all_ev = list(eventualities)
    trans = tuple(
        simplify_transitions(
            Transition(
                pos, neg, target, frozenset(eventualities[u] for u in all_ev if u not in pend)
            )
            for pos, neg, target, pend in row
        )
        for row in raw
    )
    aut = Automaton(
        formula=text,
        atoms=names,
        initial=(0,),
        transitions=trans,
        acceptance_sets=len(all_ev),
        state_names=tuple(render(conj(*s)) for s in order),
        universal=frozenset(q for q, s in enumerate(order) if not s),
    )
    return reduce_automaton(aut) if reduce else aut


def _conjuncts(f: Formula) -> frozenset[Formula]:
    if f == Const(True):
        return frozenset()
    if isinstance(f, And):
        return frozenset(f.args)
    return frozenset((f,))


def _expand(state: frozenset[Formula]) -> list[Branch]:
    """The non-redundant branches of the tableau expansion of a set of obligations."""
    found = set(_branches(sorted(state, key=render), set(), set(), set(), set(), set()))
    # a branch with weaker literals, fewer next obligations and fewer postponed eventualities
    # accepts at least as much as another one, which is then redundant
    branches = sorted(found, key=lambda b: (len(b[0]) + len(b[1]), len(b[2]), len(b[3])))
    kept: list[Branch] = []
    for b in branches:
        if not any(a[0] <= b[0] and a[1] <= b[1] and a[2] <= b[2] and a[3] <= b[3] for a in kept):
            kept.append(b)
    return kept


def _branches(
    todo: list[Formula],
    pos: set[str],
    neg: set[str],
    nxt: set[Formula],
    pending: set[Formula],
    done: set[Formula],
) -> Iterator[Branch]:
    while todo:
        f = todo.pop()
        if f in done:
            continue
        done.add(f)
        if isinstance(f, Const):
            if not f.value:
                return
            continue
        if isinstance(f, Atom):
            if f.name in neg:
                return
            pos.add(f.name)
            continue
        if isinstance(f, Not):
            assert isinstance(f.arg, Atom)
            if f.arg.name in pos:
                return
            neg.add(f.arg.name)
            continue
        if isinstance(f, And):
            todo.extend(f.args)
            continue
        if isinstance(f, Next):
            nxt.update(_conjuncts(f.arg))
            continue
        if isinstance(f, Globally):
            todo.append(f.arg)
            nxt.add(f)
            continue
        if isinstance(f, Or):
            if any(a in done for a in f.args):
                continue
            for a in f.args:
                yield from _fork(todo, [a], pos, neg, nxt, pending, done, ())
            return
        if isinstance(f, Finally):
            if f.arg in done:
                continue
            yield from _fork(todo, [f.arg], pos, neg, nxt, pending, done, ())
            yield from _fork(todo, [], pos, neg, nxt, pending, done, (f,), postpone=True)
            return
        if isinstance(f, Until):
            if f.right in done:
                continue
            yield from _fork(todo, [f.right], pos, neg, nxt, pending, done, ())
            yield from _fork(todo, [f.left], pos, neg, nxt, pending, done, (f,), postpone=True)
            return
        if isinstance(f, Release):
            if f.left in done and f.right in done:
                continue
            yield from _fork(todo, [f.left, f.right], pos, neg, nxt, pending, done, ())
            yield from _fork(todo, [f.right], pos, neg, nxt, pending, done, (f,))
            return
        raise TypeError(f"not in negation normal form: {f!r}")
    yield (frozenset(pos), frozenset(neg), frozenset(nxt), frozenset(pending))


def _fork(
    todo: list[Formula],
    extra: list[Formula],
    pos: set[str],
    neg: set[str],
    nxt: set[Formula],
    pending: set[Formula],
    done: set[Formula],
    carried: tuple[Formula, ...],
    *,
    postpone: bool = False,
) -> Iterator[Branch]:
    """Continue the expansion on a copy of the branch, with `extra` to do and `carried` next."""
    new_nxt = nxt | set(carried)
    new_pending = pending | set(carried) if postpone else set(pending)
    yield from _branches(todo + extra, set(pos), set(neg), new_nxt, new_pending, set(done))
