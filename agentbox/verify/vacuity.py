"""Vacuity: a property that holds only because part of it never mattered.

``preempts(C1, C2)`` holds trivially when nothing of category ``C1`` ever happens, and
``responds(p, q)`` when ``p`` is never true. :class:`AtomWatch` notes, over the states the
checker expands, which of the property's atoms were true in some state and which false in some
state; :func:`vacuity` then asks, for each literal of the formula (in negation normal form),
whether the formula with that literal made false — the strongest change, the literal's
polarity taken into account — still holds, which the atoms constant over every explored state
decide by simplification alone. A property whose every part is constant would reduce to
``true`` with any atom, so only literals whose replacement changes nothing count: ``never(p)``
holding because ``p`` is never true is the property, not a vacuity. A liveness property of a
state space of one state, repeated forever, holds vacuously too: nothing ever happens.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from checker import Result, Verdict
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
    conj,
    disj,
)
from checker.props import invariant_of

__all__ = ["AtomWatch", "vacuity"]


class AtomWatch:
    """A transition system as the checker sees it, noting over each state it expands which of
    ``atoms`` were true there and which false (an atom is no longer evaluated once it has been
    seen both ways, so the cost is one evaluation per state of the atoms that stay constant)."""

    def __init__(self, system: Any, atoms: Iterable[str]) -> None:
        self.system = system
        self.initial_states = system.initial_states
        self.evaluator = system.evaluator
        self.describe = system.describe
        self._successors = system.successors
        self.atoms = sorted(atoms)
        self.true: set[str] = set()
        self.false: set[str] = set()
        self._tests: list[tuple[str, Callable[[Any], bool]]] | None = None
        self.expanded = 0

    def successors(self, state: Any) -> list[tuple[str, Any]]:
        self.expanded += 1
        tests = self._tests
        if tests is None:
            tests = self._tests = [(a, self.system.evaluator(a)) for a in self.atoms]
        if tests:
            still = []
            for name, test in tests:
                (self.true if test(state) else self.false).add(name)
                if name not in self.true or name not in self.false:
                    still.append((name, test))
            self._tests = still
        out: list[tuple[str, Any]] = self._successors(state)
        return out

    def share(self) -> tuple[set[str], set[str], int]:
        """What this copy noted (in a worker of a distributed search)."""
        return self.true, self.false, self.expanded

    def absorb(self, shares: list[tuple[set[str], set[str], int]]) -> None:
        """Merge what the workers' copies noted into this one."""
        for true, false, expanded in shares:
            self.true |= true
            self.false |= false
            self.expanded += expanded
        self._tests = [
            (a, t) for a, t in (self._tests or []) if a not in self.true or a not in self.false
        ]

    def never_true(self) -> set[str]:
        return {a for a in self.atoms if a not in self.true}

    def always_true(self) -> set[str]:
        return {a for a in self.atoms if a not in self.false}


def _replace(f: Formula, values: dict[str, bool], literal: Formula | None) -> Formula:
    """``f`` (in negation normal form) with the atoms of ``values`` made constants and the
    literal ``literal`` (an atom or a negated atom) made false."""
    if f == literal:
        return Const(False)
    if isinstance(f, Atom):
        return Const(values[f.name]) if f.name in values else f
    if isinstance(f, Not):
        inner = _replace(f.arg, values, None)
        return Const(not inner.value) if isinstance(inner, Const) else Not(inner)
    if isinstance(f, And):
        return conj(*[_replace(a, values, literal) for a in f.args])
    if isinstance(f, Or):
        return disj(*[_replace(a, values, literal) for a in f.args])
    if isinstance(f, (Next, Finally, Globally)):
        return type(f)(_replace(f.arg, values, literal))
    if isinstance(f, (Until, Release)):
        return type(f)(_replace(f.left, values, literal), _replace(f.right, values, literal))
    return f


def _literals(f: Formula) -> list[Formula]:
    """The literals of a formula in negation normal form, in order, each once."""
    out: list[Formula] = []
    stack = [f]
    while stack:
        g = stack.pop()
        if isinstance(g, (Atom, Not)):
            if g not in out:
                out.append(g)
        elif isinstance(g, (And, Or)):
            stack.extend(reversed(g.args))
        elif isinstance(g, (Next, Finally, Globally)):
            stack.append(g.arg)
        elif isinstance(g, (Until, Release)):
            stack.extend((g.right, g.left))
    return out


def _atom_name(literal: Formula) -> str:
    if isinstance(literal, Not):
        literal = literal.arg
    assert isinstance(literal, Atom)
    return literal.name


def vacuity(formula: Formula, watch: AtomWatch, result: Result) -> str | None:
    """Why a property that holds holds vacuously (None: it does not, or it does not hold)."""
    if result.verdict is not Verdict.HOLDS:
        return None
    if result.states == 1 and invariant_of(formula) is None:
        return "the state space is a single state, repeated forever: nothing ever happens"
    values = {a: False for a in watch.never_true()}
    values.update({a: True for a in watch.always_true() - watch.never_true()})
    if not values:
        return None
    g = simplify(nnf(formula))
    n = f"{result.states:,} state{'s' if result.states != 1 else ''}"
    names = _names(g)
    for literal in _literals(g):
        name = _atom_name(literal)
        others = {a: v for a, v in values.items() if a != name and a in names}
        if others and simplify(nnf(_replace(g, others, literal))) == Const(True):
            why = [f"{a} is {'always' if v else 'never'} true" for a, v in sorted(others.items())]
            return f"{', '.join(why)} in the {n} explored, so {name} plays no part"
    return None


def _names(f: Formula) -> set[str]:
    return {_atom_name(lit) for lit in _literals(f)}
