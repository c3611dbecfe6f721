"""The model contract: what a world model is to agentbox, written once.

A model folder (``models/NAME/``) holds ``model.py``, the domain agent ``agent.asl``,
``scenarios/*.toml``, its properties ``NAME.props`` and, when it needs them, its own internal
actions in ``actions.py``. ``model.py`` defines ONE subclass of :class:`WorldModel` (or names
it: ``MODEL = CarModel``). Every method is a pure function of immutable, hashable values
(frozen dataclasses, tuples): agentbox derives from this one class both the environment of
``agentbox run`` and the checking face of ``agentbox check``, so run and check cannot drift.

A round, in a run and in a check alike: the environment makes its own move, ``advance``; the
agent perceives ``percepts(world)``, reads the ``messages(world)`` sent to it (a user
interface's requests), reasons, and each of its actions is ``execute``d.
A check also explores every labelled ``disturbances`` of the advanced world (a run never
takes them, so runs are deterministic).

Errors: :class:`ScenarioError` for a bad scenario file; a folder that breaks the contract is
refused at load with one line naming what is missing (see :func:`contract_errors`).
"""

from __future__ import annotations

import inspect
from abc import ABC, abstractmethod
from collections.abc import Callable, Hashable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

from agentbox.lang.ast import ListTerm, Number, String, Struct
from agentbox.lang.printer import format_term
from agentbox.semantics.messages import PERFORMATIVES
from agentbox.semantics.state import Message

__all__ = [
    "Action",
    "Effect",
    "History",
    "Incoming",
    "Moment",
    "Outcome",
    "Proposition",
    "ScenarioError",
    "WorldModel",
    "contract_errors",
    "delivered",
    "plain",
]


class ScenarioError(Exception):
    """A scenario file that is not right, with a one-line message (``load_scenario`` raises it)."""


# ---- values a model receives and returns --------------------------------------------------------


def plain(term: object) -> object:
    """A term as a plain Python value: an atom or a string is a ``str``, a number an ``int`` or a
    ``float`` (as written: ``2`` or ``2.0``), a list a ``tuple`` of plain values; any other
    structure stays as it is (a :class:`Struct`: read its ``functor`` and ``args``)."""
    if type(term) is Struct:
        plain_atom = not term.args and not term.annots and not term.negated and term.ns is None
        return term.functor if plain_atom else term
    if type(term) is Number:
        return term.value
    if type(term) is String:
        return term.value
    if type(term) is ListTerm and term.tail is None:
        return tuple(plain(t) for t in term.items)
    return term


@dataclass(frozen=True, slots=True)
class Action:
    """An action an agent asks the environment to do.

    ``name`` is the functor and ``args`` the arguments as plain values (:func:`plain`): for
    ``move(right)`` ``name == "move"`` and ``args == ("right",)``; ``setSpeed(2.5)`` gives
    ``args == (2.5,)``. ``term`` is the action as the agent wrote it (a ground :class:`Struct`),
    for the rare model that must tell an atom from a string."""

    name: str
    args: tuple[Any, ...]
    term: Struct

    @classmethod
    def of(cls, term: Struct) -> Action:
        """The action ``term`` (a ground structure)."""
        return cls(term.functor, tuple(plain(a) for a in term.args), term)

    def __str__(self) -> str:
        return self.name + (f"({', '.join(map(str, self.args))})" if self.args else "")


@dataclass(frozen=True, slots=True)
class Effect:
    """What an action did: the world after it, whether it succeeded (a failed action fails the
    agent's goal with ``error(action_failed)``), and a note for the run's log (``collision``)."""

    world: Hashable
    ok: bool = True
    note: str = ""


@dataclass(frozen=True, slots=True)
class Outcome:
    """How a run ended, for its closing line: ``complete`` when the mission was achieved (the
    exit status is then 0), and a one-line ``summary`` (``mission complete``, ``the robot
    stopped at b, not at d``)."""

    complete: bool
    summary: str


@dataclass(frozen=True, slots=True)
class Incoming:
    """A message from outside the agents (a user, a user interface) to an agent: ``tell``,
    ``untell``, ``achieve`` or ``unachieve`` with a ground literal, as ``.send`` would send it;
    the agent sees its ``sender`` in the ``source`` annotation."""

    sender: str
    performative: str
    content: Struct


#: what a message from outside the agents may ask (a question would need an answer to no agent)
FROM_OUTSIDE = PERFORMATIVES - {"askOne", "askAll", "askHow"}


def delivered(agent: str, messages: Sequence[Incoming]) -> tuple[Message, ...]:
    """A model's messages to ``agent`` as the agent receives them (identifiers ``ext1``,
    ``ext2``... in the round's order); ValueError naming the first that is not a message
    from outside (a performative it cannot use, content that is not a ground literal)."""
    out = []
    for k, m in enumerate(messages, 1):
        if not isinstance(m, Incoming):
            raise ValueError(f"messages() gave {m!r}, not an agentbox.models.Incoming")
        if m.performative not in FROM_OUTSIDE:
            known = ", ".join(sorted(FROM_OUTSIDE))
            raise ValueError(
                f"messages() gave the performative {m.performative!r}; a message from outside"
                f" may be one of: {known}"
            )
        if not isinstance(m.content, Struct) or not m.content.ground:
            shown = format_term(m.content) if isinstance(m.content, Struct) else repr(m.content)
            raise ValueError(f"messages() gave content that is not a ground literal: {shown}")
        out.append(Message(m.sender, agent, m.performative, m.content, f"ext{k}"))
    return tuple(out)


@dataclass(frozen=True)
class Proposition:
    """An atom a property may use to test the world: ``test(scenario, world, *args) -> bool``.

    ``params`` names its arguments as a user writes them (``("Cell",)`` for ``at(Cell)``); the
    arguments reach ``test`` as plain values (numbers as numbers, names as strings).
    ``accepts(scenario, *args)``, when given, says whether the arguments make sense in the
    scenario (``at(zz)`` with no cell ``zz`` is then an unknown atom, not one that is never
    true). ``doc`` is one line for messages and docs."""

    test: Callable[..., bool]
    doc: str
    params: tuple[str, ...] = ()
    accepts: Callable[..., bool] | None = None

    def written(self, name: str) -> str:
        """The atom as a user writes it: ``at(Cell)``."""
        return f"{name}({','.join(self.params)})" if self.params else name


@dataclass(frozen=True, slots=True)
class Moment:
    """One change of the world in a run: an agent's action (``agent`` and ``action`` set, with
    its success and note), or the environment's own move (``agent`` and ``action`` None)."""

    before: Hashable
    after: Hashable
    agent: str | None = None
    action: Action | None = None
    ok: bool = True
    note: str = ""


@dataclass(frozen=True)
class History:
    """Everything that happened in a run, for :meth:`WorldModel.statistics`."""

    initial: Hashable
    moments: tuple[Moment, ...] = field(default=())

    def worlds(self) -> list[Hashable]:
        """Every world the run went through, the initial one first."""
        return [self.initial, *(m.after for m in self.moments)]

    def actions(self) -> list[Moment]:
        """The agents' actions, in order."""
        return [m for m in self.moments if m.action is not None]


# ---- the contract ---------------------------------------------------------------------------------


class WorldModel(ABC):
    """A world model. Subclass it in ``model.py`` and define the abstract methods; every method
    is pure (the same arguments give the same answer) and worlds are immutable and hashable.

    ``Scenario`` is whatever ``load_scenario`` returns (a frozen dataclass, say); if it has
    ``name`` and ``description`` attributes, ``agentbox run`` prints them."""

    #: the scenario ``agentbox run/check`` use without ``--scenario`` (a file ``scenarios/NAME.toml``)
    default_scenario: ClassVar[str]

    #: every percept the world can give, as ``"name/arity"`` (``"position/2"``): lets
    #: ``agentbox lint`` report a predicate the agent tests that nothing could ever give it.
    #: Default: unknown (lint then learns percepts from a few rounds of each scenario).
    percept_signatures: ClassVar[tuple[str, ...]] = ()

    #: what the marks of ``render``'s drawing mean, as ``(mark, meaning)`` pairs: the HTML
    #: viewer of a trace shows them as a legend. Default: none.
    legend: ClassVar[tuple[tuple[str, str], ...]] = ()

    @abstractmethod
    def load_scenario(self, path: Path) -> Any:
        """The scenario in the file ``path``; raise :class:`ScenarioError` for a bad file."""

    @abstractmethod
    def beliefs(self, scenario: Any) -> Sequence[Struct]:
        """What the agent is told at the start (added to its initial beliefs)."""

    def goals(self, scenario: Any) -> Sequence[Struct]:
        """The agent's initial goals (achievement goals, added to its own); default: none."""
        return ()

    @abstractmethod
    def initial(self, scenario: Any) -> Hashable:
        """The world before the first round."""

    @abstractmethod
    def percepts(self, scenario: Any, world: Any, agent: str) -> Sequence[Struct]:
        """What ``agent`` perceives in ``world`` (ground literals). Returning the same tuple for
        the same world is faster (the checker compares percepts)."""

    @abstractmethod
    def execute(self, scenario: Any, world: Any, agent: str, action: Action) -> Effect:
        """``agent``'s action done in ``world``."""

    def messages(self, scenario: Any, world: Any, agent: str) -> Sequence[Incoming]:
        """The messages ``agent`` receives in the round it perceives ``world`` (a mission from
        a user interface). Each is delivered once for each round it is returned in, so a world
        holds a message for one round: ``advance`` takes it out again. Default: none."""
        return ()

    def advance(self, scenario: Any, world: Any) -> Hashable:
        """The environment's own move once a round (scripted events, a time step), in a run and
        in a check; default: nothing changes."""
        return world  # type: ignore[no-any-return]

    def disturbances(self, scenario: Any, world: Any) -> Sequence[tuple[str, Hashable]]:
        """Further moves a check explores after ``advance`` (besides none: ``quiet``), each
        labelled (``pedestrian(c)``, ``drain``). Keep them bounded by counters in the world (a
        scenario's ``[check]`` table says how many); a run never takes them. Default: none."""
        return ()

    def propositions(self) -> Mapping[str, Proposition]:
        """The atoms the model offers to properties, by name; default: none."""
        return {}

    @abstractmethod
    def render(self, scenario: Any, world: Any, beliefs: Sequence[Struct] | None) -> str:
        """The world as text, drawn by ``agentbox run`` and in counterexamples (``beliefs``: the
        agent's, when known, to show what it believes)."""

    @abstractmethod
    def describe(self, scenario: Any, world: Any) -> str:
        """The world in one short line (for state listings)."""

    @abstractmethod
    def outcome(self, scenario: Any, world: Any) -> Outcome:
        """How the run ended in ``world``: its closing line."""

    def statistics(self, scenario: Any, history: History) -> Mapping[str, object]:
        """Figures for the run's closing summary (``collisions 0``...), from what happened;
        default: none."""
        return {}


# ---- checking a class against the contract ----------------------------------------------------------

#: each method of the contract as the error messages write it
SIGNATURES: dict[str, str] = {
    "load_scenario": "load_scenario(path)",
    "beliefs": "beliefs(scenario)",
    "goals": "goals(scenario)",
    "initial": "initial(scenario)",
    "percepts": "percepts(scenario, world, agent)",
    "execute": "execute(scenario, world, agent, action)",
    "messages": "messages(scenario, world, agent)",
    "advance": "advance(scenario, world)",
    "disturbances": "disturbances(scenario, world)",
    "propositions": "propositions()",
    "render": "render(scenario, world, beliefs)",
    "describe": "describe(scenario, world)",
    "outcome": "outcome(scenario, world)",
    "statistics": "statistics(scenario, history)",
}


def _arity(signature: str) -> int:
    inside = signature[signature.index("(") + 1 : -1]
    return len([p for p in inside.split(",") if p.strip()])


def contract_errors(cls: type) -> list[str]:
    """What is wrong with ``cls`` as a world model, one line each (empty when it is right): a
    method left abstract, a method taking the wrong number of arguments, no ``default_scenario``."""
    name = cls.__name__
    if not (isinstance(cls, type) and issubclass(cls, WorldModel)):
        return [f"{name} is not a subclass of agentbox.models.WorldModel"]
    out = []
    for method in sorted(getattr(cls, "__abstractmethods__", ())):
        out.append(f"{name} does not define {SIGNATURES.get(method, method)}")
    for method, signature in SIGNATURES.items():
        fn = getattr(cls, method, None)
        if method in getattr(cls, "__abstractmethods__", ()):
            continue
        if not callable(fn):
            out.append(f"{name}.{method} is not a method; the contract has {signature}")
            continue
        try:
            params = list(inspect.signature(fn).parameters.values())
        except (TypeError, ValueError):
            continue
        if any(p.kind in (p.VAR_POSITIONAL,) for p in params):
            continue
        if not isinstance(inspect.getattr_static(cls, method), staticmethod) and params:
            params = params[1:]  # self
        positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        required = [p for p in positional if p.default is p.empty]
        want = _arity(signature)
        if not len(required) <= want <= len(positional):
            got = ", ".join(p.name for p in positional)
            out.append(f"{name}.{method} takes ({got}); the contract has {signature}")
    default = getattr(cls, "default_scenario", None)
    if not isinstance(default, str):
        out.append(f"{name} does not set default_scenario (the name of a file in scenarios/)")
    return out
