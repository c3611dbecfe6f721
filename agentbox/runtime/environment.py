"""What an environment is to agentbox, the two that come with it, and loading your own.

An environment tells each agent what it perceives and carries out its actions:

- ``percepts(agent)``: the literals the agent perceives now (ground structures);
- ``execute(agent, action)``: do the action; True when it succeeded (a failed action makes the
  agent's goal fail with ``error(action_failed)``);
- ``update()``: the environment's own dynamics, once per round (between agents' actions);
- ``reset(seed)``: start again, with random choices made from ``seed``.

Write one by subclassing :class:`Environment` (every method has a default) and name it on the
command line as ``module:Class`` or ``path/to/file.py:Class``.
"""

from __future__ import annotations

import importlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_literal
from agentbox.runtime.pyfile import PythonFileError, load_python_file

__all__ = [
    "AcceptEnvironment",
    "Environment",
    "EnvironmentError",
    "NoEnvironment",
    "load_environment",
    "percept",
]


class EnvironmentError(Exception):
    """An environment that cannot be loaded, or that failed while running."""


class Environment:
    """The environment protocol, with defaults: no percepts, actions succeed, nothing moves."""

    #: whether the environment has percepts at all (``NoEnvironment`` has none, so agents keep
    #: the beliefs they have instead of losing their percepts every cycle)
    perceivable = True

    def reset(self, seed: int | None = None) -> None:
        """Start (again); ``seed`` makes random choices reproducible."""

    def percepts(self, agent: str) -> Sequence[Struct]:
        """What ``agent`` perceives now."""
        return ()

    def execute(self, agent: str, action: Struct) -> bool:
        """Carry out ``action`` for ``agent``; True when it succeeded."""
        return True

    def update(self) -> None:
        """The environment's own dynamics, once per round."""

    def finished(self) -> bool:
        """True when the environment has nothing more to happen (the run may end)."""
        return False


class NoEnvironment(Environment):
    """As in Jason with no environment: there are no percepts and every action fails."""

    perceivable = False

    def execute(self, agent: str, action: Struct) -> bool:
        return False

    def finished(self) -> bool:
        return True


class AcceptEnvironment(NoEnvironment):
    """Every action succeeds and does nothing; there are no percepts."""

    def execute(self, agent: str, action: Struct) -> bool:
        return True


def percept(text: str) -> Struct:
    """A percept written as AgentSpeak text, e.g. ``percept("pos(1,2)")``."""

    lit = parse_literal(text, "<percept>")
    if not isinstance(lit, Struct) or not lit.ground:
        raise ValueError(f"a percept must be a ground literal: {text!r}")
    return lit


def load_environment(spec: str | None, args: Sequence[Any] = ()) -> Environment:
    """The environment named by ``spec``: ``none``, ``accept``, ``module:Class`` or
    ``path/to/file.py:Class``. Errors are :class:`EnvironmentError` with one-line messages."""
    if spec is None or spec == "none":
        return NoEnvironment()
    if spec == "accept":
        return AcceptEnvironment()
    if ":" not in spec:
        raise EnvironmentError(
            f"unknown environment '{spec}': use none, accept, module:Class or path/to/file.py:Class"
        )
    where, _, cls_name = spec.rpartition(":")
    module: Any
    if where.endswith(".py") or "/" in where or "\\" in where:
        path = Path(where)
        if not path.is_file():
            raise EnvironmentError(f"environment file not found: {where}")
        try:
            module = load_python_file(path, f"agentbox_env_{abs(hash(path.resolve()))}")
        except PythonFileError as e:
            raise EnvironmentError(f"error loading {where}: {e}") from None
    else:
        try:
            module = importlib.import_module(where)
        except Exception as e:
            raise EnvironmentError(f"cannot import the environment module '{where}': {e}") from None
    cls = getattr(module, cls_name, None)
    if cls is None:
        raise EnvironmentError(f"there is no class '{cls_name}' in {where}")
    try:
        env = cls(*args)
    except Exception as e:
        raise EnvironmentError(
            f"cannot create the environment {cls_name}: {type(e).__name__}: {e}"
        ) from None
    for method in ("percepts", "execute"):
        if not callable(getattr(env, method, None)):
            raise EnvironmentError(f"{cls_name} is not an environment: it has no {method}() method")
    return env  # type: ignore[no-any-return]
