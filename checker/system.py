"""What the checker needs from a model: initial states, labelled successors, atom evaluators.

Fairness constraints name transition labels, exactly or by an fnmatch glob (`env:*`). A state
with no successor is treated as stuttering forever on a self-loop labelled `STUTTER`, which no
pattern matches except the exact label itself, so finite runs get the usual infinite semantics
(as in SPIN and TLC).
"""

from __future__ import annotations

import fnmatch
import re
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, field
from typing import Literal, Protocol, TypeVar, runtime_checkable

S = TypeVar("S", bound=Hashable)

STUTTER = "<stutter>"
"""Label of the implicit self-loop of a state without successors."""


@runtime_checkable
class TransitionSystem(Protocol[S]):
    """A finite transition system explored on the fly; states must be hashable."""

    def initial_states(self) -> Iterable[S]: ...

    def successors(self, state: S) -> Iterable[tuple[str, S]]:
        """Pairs (transition label, successor state)."""
        ...

    def evaluator(self, atom: str) -> Callable[[S], bool]:
        """A predicate for `atom`; raise `UnknownAtom` when the system has no such atom."""
        ...


class UnknownAtom(Exception):
    """An atom of a property that the transition system cannot evaluate."""

    def __init__(self, atom: str, reason: str = "") -> None:
        self.atom = atom
        self.reason = reason
        super().__init__(f"unknown atom {atom!r}" + (f": {reason}" if reason else ""))


@dataclass(frozen=True)
class Fairness:
    """A weak or strong fairness constraint on the transitions whose label matches a pattern.

    The constraint is enabled in a state when some outgoing label matches, and taken by a step
    whose label matches. Weak: enabled continuously from some point on implies taken infinitely
    often. Strong: enabled infinitely often implies taken infinitely often.
    """

    kind: Literal["weak", "strong"]
    label_pattern: str
    _regex: re.Pattern[str] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.kind not in ("weak", "strong"):
            raise ValueError(f"fairness kind must be 'weak' or 'strong', not {self.kind!r}")
        if not self.label_pattern:
            raise ValueError("fairness label pattern must not be empty")
        object.__setattr__(self, "_regex", re.compile(fnmatch.translate(self.label_pattern)))

    def matches(self, label: str) -> bool:
        """Whether `label` is one of the constrained transitions."""
        if label == STUTTER or self.label_pattern == STUTTER:
            return label == self.label_pattern
        return label == self.label_pattern or self._regex.match(label) is not None

    def __str__(self) -> str:
        return f"{self.kind} fairness on {self.label_pattern}"


def describe_state(system: object, state: object) -> str:
    """The system's `describe(state)` when it has one, else `str(state)`."""
    describe = getattr(system, "describe", None)
    if callable(describe):
        return str(describe(state))
    return str(state)
