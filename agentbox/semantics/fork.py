"""Concurrent branches in a plan body: ``b1 |&| b2`` (all must succeed) and ``b1 ||| b2`` (the
first to finish wins), as Jason's ``.fork`` and ``.join`` (``jason/stdlib/fork.java``,
``join.java``).

The intention running the fork is replaced by one copy of itself per branch, each with the
branch put in front of the rest of the plan and a join marker between them. A branch reaching
its join: for ``|&|``, if other branches of the fork are still alive it is finished (dropped),
and the last one goes on past the join; for ``|||``, the others are dropped and it goes on.
A failure inside a branch that would be handled at or below the plan holding the fork: for
``|&|`` the other branches are dropped and the failure is handled as usual; for ``|||`` the
branch just ends, and the others go on.

Forks are numbered with the smallest number no live join marker uses, so states stay
canonical; the marker is the only record of a fork, and which branches are alive is read off
the intentions that still hold it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from agentbox.lang.ast import Deed, DeedKind, Fork, Number, Struct, atom
from agentbox.semantics.state import IM, Cont, Intention

if TYPE_CHECKING:
    from agentbox.semantics.step import Step

__all__ = ["Join", "drop_other_branches", "exec_fork", "exec_join", "fork_point"]


class Join:
    """The join of fork number ``fid`` in each branch's body; ``stmt`` is how it is shown."""

    __slots__ = ("every", "fid", "stmt")

    def __init__(self, fid: int, every: bool) -> None:
        self.fid = fid
        self.every = every  # |&|: every branch must finish
        self.stmt = Deed(
            DeedKind.INTERNAL_ACTION,
            Struct(".join", (Number(fid), atom("and" if every else "or"))),
        )

    def __eq__(self, other: object) -> bool:
        return type(other) is Join and self.fid == other.fid and self.every == other.every

    def __hash__(self) -> int:
        return hash(("join", self.fid, self.every))


def _joins(i: Intention) -> list[tuple[int, Join]]:
    """The join markers in ``i``'s plans, with the index of the plan holding each."""
    out = []
    for k, im in enumerate(i.ims):
        c = im.body
        while c is not None:
            if type(c.formula) is Join:
                out.append((k, c.formula))
            c = c.next
    return out


def _holds(i: Intention, fid: int) -> bool:
    return any(j.fid == fid for _, j in _joins(i))


def exec_fork(step: Step, i: Intention, im: IM, f: Fork) -> None:
    """The fork: one copy of ``i`` per branch, each running its branch then the join."""
    used = {j.fid for x in (*step.live_intentions(), i) for _, j in _joins(x)}
    fid = 0
    while fid in used:
        fid += 1
    rest = im.body.next if im.body is not None else None
    join = Cont(Join(fid, f.join == "and"), rest)
    first = True
    for branch in f.branches:
        top = im.with_body(Cont.of(branch, join))
        if first:  # the first branch keeps the intention's number
            step.running += (Intention(i.iid, (*i.ims[:-1], top)),)
            first = False
        else:
            step.running += (Intention(step.free_intention_id(), (*i.ims[:-1], top)),)


def exec_join(step: Step, i: Intention, im: IM, j: Join) -> bool:
    """A branch at its join: True when it goes on past it (the caller requeues it)."""
    others = [x for x in step.live_intentions() if x.iid != i.iid and _holds(x, j.fid)]
    if j.every and others:
        return False  # finished; the last branch of the fork goes on
    if not j.every:
        drop_other_branches(step, j.fid, i.iid)
    return True


def drop_other_branches(step: Step, fid: int, keep: int) -> None:
    """Drop the branches of fork ``fid`` but intention ``keep``."""

    def other(x: Intention | None) -> bool:
        return x is not None and x.iid != keep and _holds(x, fid)

    step.running = tuple(x for x in step.running if not other(x))
    step.pending = tuple(p for p in step.pending if not other(p.intention))
    step.waiting = tuple(w for w in step.waiting if not other(w.intention))
    step.events = tuple(e for e in step.events if not other(e.intention))


def fork_point(i: Intention) -> tuple[int, Join] | None:
    """The innermost fork ``i`` is a branch of: the index of the plan holding it, its join."""
    joins = _joins(i)
    return joins[-1] if joins else None
