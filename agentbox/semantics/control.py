"""The control statements of a plan body: ``if``, ``while`` and ``for`` (Jason's
``if_then_else``, ``loop`` and ``foreach`` internal actions), each test one reasoning step.
"""

from __future__ import annotations

from agentbox.lang.ast import For, If, While
from agentbox.semantics.kernel import proceed
from agentbox.semantics.logic import solve, solve_first
from agentbox.semantics.state import IM, Cont, Intention
from agentbox.semantics.step import Step
from agentbox.semantics.terms import Subst, settle

__all__ = ["ForEach", "Loop", "exec_for", "exec_if", "exec_while"]


class Loop:
    """A ``while`` in progress: the substitution from before the loop, which each test of the
    condition starts from again and the loop ends with (Jason's ``stdlib/loop.java`` keeps it
    as a backup unifier), so nothing an iteration binds is seen by the next one."""

    __slots__ = ("base", "stmt")

    def __init__(self, stmt: While, base: Subst) -> None:
        self.stmt = stmt
        self.base = base

    def _key(self) -> tuple[object, ...]:
        return (self.stmt, frozenset(self.base.items()))

    def __eq__(self, other: object) -> bool:
        return type(other) is Loop and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(("loop", *self._key()))


class ForEach:
    """A ``for`` in progress: the answers still to run the body with, and the substitution
    from before the loop (restored at the end)."""

    __slots__ = ("base", "remaining", "stmt")

    def __init__(self, stmt: For, remaining: tuple[Subst, ...], base: Subst) -> None:
        self.stmt = stmt
        self.remaining = remaining
        self.base = base

    def _key(self) -> tuple[object, ...]:
        return (
            self.stmt,
            tuple(frozenset(r.items()) for r in self.remaining),
            frozenset(self.base.items()),
        )

    def __eq__(self, other: object) -> bool:
        return type(other) is ForEach and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(("for", *self._key()))


def exec_if(step: Step, i: Intention, im: IM, f: If) -> None:
    """``if``: when the condition holds its branch runs next, with its bindings; otherwise an
    ``elif`` is the next step (Jason parses ``elif`` as an ``if`` inside the else branch, so
    each condition costs a step: ``stdlib/if_then_else.java``, ``AS2JavaParser.jj``)."""
    q = step.query
    rest = im.body.next if im.body is not None else None
    (cond, body), *others = f.branches
    answer = solve_first(cond, im.subst, q)
    if answer is not None:
        proceed(step, i, im.with_body(Cont.of(body, rest), settle(answer, q)))
        return
    if others:
        proceed(step, i, im.with_body(Cont(If(tuple(others), f.else_body, f.loc), rest)))
        return
    if f.else_body is not None:
        proceed(step, i, im.with_body(Cont.of(f.else_body, rest)))
        return
    proceed(step, i, im.with_body(rest))


def exec_while(step: Step, i: Intention, im: IM, f: While | Loop) -> None:
    """``while``: test the condition from the substitution the loop started with; if it holds
    run the body (with the condition's bindings) then test again, otherwise go on with the
    substitution from before the loop — as Jason's ``stdlib/loop.java``, one step per test."""
    q = step.query
    rest = im.body.next if im.body is not None else None
    if type(f) is While:
        stmt, base = f, im.subst
    else:
        stmt, base = f.stmt, f.base  # type: ignore[union-attr]
    answer = solve_first(stmt.condition, base, q)
    if answer is None:
        proceed(step, i, im.with_body(rest, base))
        return
    again = Cont(Loop(stmt, base), rest)
    proceed(step, i, im.with_body(Cont.of(stmt.body, again), settle(answer, q)))


def exec_for(step: Step, i: Intention, im: IM, f: For | ForEach) -> None:
    """``for``: run the body once for each answer of the condition (all found first, as
    Jason's ``.foreach``); afterwards the substitution is the one from before the loop."""
    q = step.query
    rest = im.body.next if im.body is not None else None
    if type(f) is For:
        base = im.subst
        answers = tuple(settle(a, q) for a in solve(f.condition, base, q))
        stmt = f
    else:
        base, answers, stmt = f.base, f.remaining, f.stmt  # type: ignore[union-attr]
    if not answers:
        proceed(step, i, im.with_body(rest, base))
        return
    first, later = answers[0], answers[1:]
    again = Cont(ForEach(stmt, later, base), rest)
    proceed(step, i, im.with_body(Cont.of(stmt.body, again), first))
