"""What a model's checking face provides: the environment as a few pure functions.

A checking model is the environment of ``agentbox run`` with its choices laid open: instead
of one next round it gives every outcome the scenario's bounds allow, each labelled, so that
the checker can explore them all. Its world states must be hashable and immutable.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from typing import Any, Protocol, runtime_checkable

from agentbox.errors import UserCodeFailed
from agentbox.lang.ast import Struct
from agentbox.models import Action, Proposition, WorldModel, delivered
from agentbox.semantics.state import Message

__all__ = ["QUIET", "CheckingModel", "WorldChecking", "property_argument"]

#: the label of the round in which the environment does only what ``advance`` does
QUIET = "quiet"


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

    def messages(self, world: Hashable, agent: str) -> tuple[Message, ...]:
        """The messages ``agent`` receives from outside in the round it perceives ``world``."""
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


def property_argument(text: str) -> object:
    """An atom's argument as a property writes it, as a plain value: ``3`` and ``2.5`` are
    numbers, anything else the name itself."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


class WorldChecking:
    """The checking face of a :class:`~agentbox.models.WorldModel` in one scenario: each round
    begins with ``advance`` (labelled ``quiet``) or with one of the disturbances after it."""

    def __init__(self, model: WorldModel, scenario: Any) -> None:
        self.model = model
        self.scenario = scenario
        # bound once: the checker calls these for every state
        self._advance = model.advance
        self._disturbances = model.disturbances
        self._percepts = model.percepts
        self._messages = model.messages
        self._silent = type(model).messages is WorldModel.messages  # sends no messages
        self._execute = model.execute
        self._actions: dict[Struct, Action] = {}
        self._propositions: dict[str, Proposition] = dict(model.propositions())

    def initial(self) -> Hashable:
        try:
            return self.model.initial(self.scenario)
        except Exception as e:
            raise UserCodeFailed("initial(scenario)", e) from e

    def outcomes(self, world: Hashable) -> Sequence[tuple[str, Hashable]]:
        s = self.scenario
        try:
            after = self._advance(s, world)
        except Exception as e:
            raise UserCodeFailed(f"advance(scenario, {world!r})", e) from e
        try:
            more = self._disturbances(s, after)
        except Exception as e:
            raise UserCodeFailed(f"disturbances(scenario, {after!r})", e) from e
        return [(QUIET, after), *more] if more else [(QUIET, after)]

    def percepts(self, world: Hashable, agent: str) -> Sequence[Struct]:
        try:
            got = self._percepts(self.scenario, world, agent)
        except Exception as e:
            raise UserCodeFailed(f"percepts(scenario, {world!r}, {agent!r})", e) from e
        return got if type(got) is tuple else tuple(got)

    def messages(self, world: Hashable, agent: str) -> tuple[Message, ...]:
        if self._silent:
            return ()
        try:
            return delivered(agent, self._messages(self.scenario, world, agent))
        except Exception as e:  # a ValueError from delivered: what the model gave is not right
            raise UserCodeFailed(f"messages(scenario, {world!r}, {agent!r})", e) from e

    def execute(self, world: Hashable, agent: str, action: Struct) -> tuple[Hashable, bool]:
        done = self._actions.get(action)
        if done is None:
            done = self._actions[action] = Action.of(action)
        try:
            effect = self._execute(self.scenario, world, agent, done)
        except Exception as e:
            raise UserCodeFailed(f"execute(scenario, {world!r}, {agent!r}, {done.term})", e) from e
        return effect.world, effect.ok

    def proposition(self, name: str, args: tuple[str, ...]) -> Callable[[Hashable], bool] | None:
        p = self._propositions.get(name)
        if p is None or len(args) != len(p.params):
            return None
        values = tuple(property_argument(a) for a in args)
        s = self.scenario
        if p.accepts is not None and not p.accepts(s, *values):
            return None
        test = p.test

        def holds(w: Hashable) -> bool:
            try:
                return bool(test(s, w, *values))
            except Exception as e:
                raise UserCodeFailed(f"the proposition {p.written(name)} in {w!r}", e) from e

        return holds

    def propositions(self) -> list[str]:
        return [p.written(name) for name, p in self._propositions.items()]

    def render(self, world: Hashable, beliefs: Sequence[Struct] | None = None) -> str:
        return self.model.render(self.scenario, world, beliefs)

    def describe(self, world: Hashable) -> str:
        return self.model.describe(self.scenario, world)
