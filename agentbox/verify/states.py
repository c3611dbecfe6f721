"""The states of the checking model: the agent's state, the world's, the results of the
agent's last actions and a summary of the last step (:class:`LastStep`).

The summary holds only what the property's atoms need (``FEATURES``, named by each atom of
:mod:`agentbox.verify.atoms`): recording more would split states the property cannot tell apart.
"""

from __future__ import annotations

from collections.abc import Hashable

from agentbox.lang.ast import Struct
from agentbox.semantics.state import AgentState

__all__ = ["FEATURES", "NOTHING", "LastStep", "State"]

FEATURES = {
    "actions": "the actions of the last step (did)",
    "plan": "the label of the plan chosen in the last step (selected)",
    "category": "the category of the event handled in the last step (category)",
    "began": "the categories pending or running when the last step began (began)",
    "acted": "the categories of the plans that acted in the last step (acted)",
    "beliefs": "the beliefs added and removed in the last step (added, removed)",
    "options": "whether the last step chose a default plan over a specific one",
    "failures": "whether the last step dropped an intention on a failure (dropped)",
}


class LastStep:
    """What the last step did, as far as the property needs to know."""

    __slots__ = (
        "_hash",
        "acted",
        "actions",
        "added",
        "began",
        "category",
        "default_over_specific",
        "dropped",
        "plan",
        "removed",
    )

    def __init__(
        self,
        actions: tuple[Struct, ...] = (),
        plan: str | None = None,
        category: str | None = None,
        began: frozenset[str] = frozenset(),
        acted: frozenset[str] = frozenset(),
        added: tuple[Struct, ...] = (),
        removed: tuple[Struct, ...] = (),
        default_over_specific: bool = False,
        dropped: bool = False,
    ) -> None:
        self.actions = actions
        self.plan = plan
        self.category = category
        self.began = began
        self.acted = acted
        self.added = added
        self.removed = removed
        self.default_over_specific = default_over_specific
        self.dropped = dropped
        self._hash = hash(self._key())

    def _key(self) -> tuple[object, ...]:
        return (
            self.actions,
            self.plan,
            self.category,
            self.began,
            self.acted,
            self.added,
            self.removed,
            self.default_over_specific,
            self.dropped,
        )

    def __eq__(self, other: object) -> bool:
        return self is other or (type(other) is LastStep and self._key() == other._key())

    def __hash__(self) -> int:
        return self._hash


NOTHING = LastStep()


class State:
    """One state of the agent with its world."""

    __slots__ = ("_hash", "agent", "feedback", "last", "world")

    def __init__(
        self,
        agent: AgentState,
        world: Hashable,
        feedback: tuple[tuple[int, bool, str], ...],
        last: LastStep,
    ) -> None:
        self.agent = agent
        self.world = world
        self.feedback = feedback
        self.last = last
        self._hash = hash((agent, world, feedback, last))

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        if type(other) is not State or self._hash != other._hash:
            return False
        return (
            self.world == other.world
            and self.feedback == other.feedback
            and self.last == other.last
            and self.agent == other.agent
        )

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return f"State({self.agent!r}, {self.world!r})"
