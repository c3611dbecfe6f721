"""What a model's checking face provides: the environment as a few pure functions.

A checking model is the environment of ``agentbox run`` with its choices laid open: instead
of one next round it gives every outcome the scenario's bounds allow, each labelled, so that
the checker can explore them all. Its world states must be hashable and immutable.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from typing import Protocol, runtime_checkable

from agentbox.lang.ast import Struct

__all__ = ["CheckingModel"]


@runtime_checkable
class CheckingModel(Protocol):
    """The environment as the checker sees it."""

    def initial(self) -> Hashable:
        """The world before the first round."""
        ...

    def outcomes(self, world: Hashable) -> Sequence[tuple[str, Hashable]]:
        """Every way the next round may begin, labelled (``quiet``, ``pedestrian(c)``...)."""
        ...

    def percepts(self, world: Hashable, agent: str) -> Sequence[Struct]:
        """What ``agent`` perceives (ground literals)."""
        ...

    def execute(self, world: Hashable, agent: str, action: Struct) -> tuple[Hashable, bool]:
        """The world after ``agent``'s action, and whether the action succeeded."""
        ...

    def proposition(self, name: str, args: tuple[str, ...]) -> Callable[[Hashable], bool] | None:
        """A test of the world for the atom ``name(args)``, or None when there is no such."""
        ...

    def propositions(self) -> list[str]:
        """The atoms the model offers, as a user writes them (for messages and docs)."""
        ...

    def render(self, world: Hashable, beliefs: Sequence[Struct] | None = None) -> str:
        """The world as text, given what the agent believes."""
        ...

    def describe(self, world: Hashable) -> str:
        """The world in one short line."""
        ...
