"""Model folders: ``agentbox run models/grid --scenario NAME``.

A model folder holds ``model.py`` (one :class:`agentbox.models.WorldModel` subclass), the
domain agent ``agent.asl``, ``scenarios/*.toml``, its properties ``NAME.props`` and optionally
``actions.py`` (its own internal actions, imported with ``model.py``); docs/models.md. This
module loads a folder and derives from its model the environment of ``agentbox run``
(:class:`ModelEnvironment`); ``agentbox.verify.world`` derives the checking face.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any, TextIO

from agentbox.errors import BadInput
from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_file
from agentbox.lang.printer import format_term, print_trigger
from agentbox.models import (
    Action,
    History,
    Moment,
    Outcome,
    ScenarioError,
    WorldModel,
    contract_errors,
    delivered,
)
from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import Environment, EnvironmentError
from agentbox.runtime.profile import Profile
from agentbox.runtime.pyfile import ACTIONS_FILE, PythonFileError, load_actions, load_python_file
from agentbox.runtime.runner import Runner, RunOptions
from agentbox.runtime.trace import trace_document, write_trace
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import Selection, category_of
from agentbox.semantics.state import AgentState, Message
from agentbox.semantics.step import Transition

__all__ = ["Model", "ModelEnvironment", "ModelError", "load_model", "run_model"]

MODEL_FILE = "model.py"
AGENT_FILE = "agent.asl"
SCENARIOS = "scenarios"
ORBIT_LIMIT = 10_000  # rounds of advance alone a run looks ahead for a model's next message


class ModelError(Exception):
    """A model folder or scenario that cannot be used, with a one-line message."""


class Model:
    """A loaded model folder: its :class:`WorldModel` (``world``), agent and scenarios."""

    def __init__(
        self,
        folder: Path,
        module: ModuleType,
        world: WorldModel,
        agent_file: Path | None = None,
        include: Sequence[str] = (),
    ) -> None:
        self.folder = folder
        self.module = module
        self.world = world
        self.name = folder.resolve().name
        self.agent_file = agent_file if agent_file is not None else folder / AGENT_FILE
        self.include = tuple(include)
        self.props_file = folder / f"{self.name}.props"
        self._loaded: tuple[Any, str, AgentState] | None = None  # see agent()

    def origin(self) -> dict[str, Any]:
        """How a trace names this model's agent when it is not the folder's own (``--agent``,
        ``-I``), so that a replay loads the same program."""
        doc: dict[str, Any] = {}
        if self.agent_file != self.folder / AGENT_FILE:
            doc["agent_file"] = str(self.agent_file)
        if self.include:
            doc["include_path"] = list(self.include)
        return doc

    def scenario_names(self) -> list[str]:
        """The scenarios shipped in the folder (``scenarios/*.toml``)."""
        return sorted(p.stem for p in (self.folder / SCENARIOS).glob("*.toml"))

    def scenario(self, name: str | None) -> Any:
        """The scenario called ``name`` (a name in ``scenarios/`` or a path to a .toml file)."""
        if name is None:
            name = self.world.default_scenario
        path = Path(name)
        if not path.suffix:
            path = self.folder / SCENARIOS / f"{name}.toml"
        if not path.is_file():
            known = ", ".join(self.scenario_names())
            raise ModelError(f"{self.folder}: no scenario {name} (the scenarios are: {known})")
        try:
            return self.world.load_scenario(path)
        except ScenarioError as e:
            raise ModelError(str(e)) from None

    def agent(
        self, scenario: Any, selection: Selection | None = None, name: str | None = None
    ) -> Agent:
        """The domain agent, told what the scenario says. (Its initial state, immutable, is
        loaded once per scenario and name: a check asks for it for each property, and a large
        world's beliefs take a while to load.)"""
        name = name or self.name
        last = self._loaded
        if last is not None and last[0] is scenario and last[1] == name:
            return Agent(last[2], selection)
        program = parse_file(self.agent_file, list(self.include))
        state = load_agent(
            program,
            name,
            extra_beliefs=list(self.world.beliefs(scenario)),
            extra_goals=list(self.world.goals(scenario)),
        )
        self._loaded = (scenario, name, state)
        return Agent(state, selection)

    def environment(self, scenario: Any, agents: Sequence[str] | None = None) -> ModelEnvironment:
        """The environment of ``agentbox run`` in ``scenario``, for the agents named (by
        default the domain agent, named after the folder)."""
        return ModelEnvironment(self.world, scenario, (self.name,) if agents is None else agents)


def _model_class(module: ModuleType, source: Path) -> type[WorldModel]:
    """The WorldModel subclass ``model.py`` defines (or names with ``MODEL = ...``)."""
    named = getattr(module, "MODEL", None)
    if named is not None:
        if not (isinstance(named, type) and issubclass(named, WorldModel)):
            raise ModelError(f"{source}: MODEL must be a subclass of agentbox.models.WorldModel")
        return named
    found = [
        v
        for v in vars(module).values()
        if isinstance(v, type)
        and issubclass(v, WorldModel)
        and v is not WorldModel
        and v.__module__ == module.__name__
    ]
    if not found:
        raise ModelError(
            f"{source}: defines no model (a subclass of agentbox.models.WorldModel; docs/models.md)"
        )
    if len(found) > 1:
        names = ", ".join(c.__name__ for c in found)
        raise ModelError(f"{source}: defines several models ({names}); say which: MODEL = ...")
    return found[0]


def load_model(
    folder: str | Path, agent_file: str | Path | None = None, include: Sequence[str] = ()
) -> Model:
    """The model in ``folder`` (which holds ``model.py``), checked against the contract; its
    agent is ``agent.asl`` unless ``agent_file`` names another program (its includes looked
    up in ``include`` too)."""
    folder = Path(folder)
    agent = Path(agent_file) if agent_file is not None else None
    if agent is not None and not agent.is_file():
        raise ModelError(f"--agent {agent}: no such file")
    source = folder / MODEL_FILE
    if not source.is_file():
        raise ModelError(f"{folder}: not a model folder (it has no {MODEL_FILE})")
    module_name = f"agentbox_model_{folder.resolve().name.replace('-', '_')}"
    try:
        module = load_python_file(source, module_name)
    except PythonFileError as e:
        raise ModelError(f"{source}: {e}") from None
    try:
        load_actions(folder)
    except PythonFileError as e:
        raise ModelError(f"{folder / ACTIONS_FILE}: {e}") from None
    cls = _model_class(module, source)
    errors = contract_errors(cls)
    if errors:
        raise ModelError(f"{source}: {errors[0]}")
    try:
        world = cls()
    except Exception as e:
        raise ModelError(f"{source}: {cls.__name__}() failed: {type(e).__name__}: {e}") from None
    return Model(folder, module, world, agent, include)


class ModelEnvironment(Environment):
    """A world model as the environment of ``agentbox run``: the world in a variable, each
    action and each round's ``advance`` applied to it and remembered (for ``statistics``).
    A run never takes the model's disturbances."""

    def __init__(self, model: WorldModel, scenario: Any, agents: Sequence[str] = ()) -> None:
        self.model = model
        self.scenario = scenario
        self.agents = tuple(agents)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.world: Hashable = self.model.initial(self.scenario)
        self.start = self.world
        self.moments: list[Moment] = []
        self.last_note = ""
        self.pending: deque[Message] = deque()  # sent, not yet read (a deque: thread-safe)

    def percepts(self, agent: str) -> Sequence[Struct]:
        return self.model.percepts(self.scenario, self.world, agent)

    def messages(self) -> list[Message]:
        """The messages the model sent since the last call: those of each world ``advance``
        made (as a check delivers them), whatever the agents' pace (``--async``)."""
        out = []
        pending = self.pending
        while pending:
            out.append(pending.popleft())
        return out

    def execute(self, agent: str, action: Struct) -> bool:
        done = Action.of(action)
        before = self.world
        effect = self.model.execute(self.scenario, before, agent, done)
        self.world = effect.world
        self.last_note = effect.note
        self.moments.append(Moment(before, effect.world, agent, done, effect.ok, effect.note))
        return effect.ok

    def update(self) -> None:
        before = self.world
        self.world = self.model.advance(self.scenario, before)
        if self.world is not before:
            self.moments.append(Moment(before, self.world))
        for agent in self.agents:
            try:
                sent = delivered(agent, self.model.messages(self.scenario, self.world, agent))
            except ValueError as e:
                raise EnvironmentError(f"the model's {e}") from None
            self.pending.extend(sent)

    def finished(self) -> bool:
        """Whether the world has nothing more to say on its own: no message waits to be read
        and no world that ``advance`` alone leads to sends one (while one does, a run goes on
        though its agents are idle: a user interface's next mission is still to come)."""
        if self.pending:
            return False
        if not self.agents or type(self.model).messages is WorldModel.messages:
            return True
        seen = set()
        world = self.world
        try:
            for _ in range(ORBIT_LIMIT):
                world = self.model.advance(self.scenario, world)
                if world in seen:  # a fixed point or a cycle: nothing new comes
                    return True
                seen.add(world)
                if any(self.model.messages(self.scenario, world, a) for a in self.agents):
                    return False
        except Exception as e:  # the model's own code
            raise EnvironmentError(
                f"the environment failed looking ahead for messages: {type(e).__name__}: {e}"
            ) from None
        return True

    def render(self, beliefs: Sequence[Struct] | None = None) -> str:
        return self.model.render(self.scenario, self.world, beliefs)

    def outcome(self) -> Outcome:
        return self.model.outcome(self.scenario, self.world)

    def history(self) -> History:
        """What happened so far."""
        return History(self.start, tuple(self.moments))

    def statistics(self) -> dict[str, object]:
        return dict(self.model.statistics(self.scenario, self.history()))


class _Showing(Environment):
    """The model's environment, drawn after each action it executes."""

    def __init__(self, env: ModelEnvironment, agent: Agent, out: TextIO, draw: bool) -> None:
        self.env = env
        self.agent = agent
        self.out = out
        self.draw = draw
        self.perceivable = env.perceivable

    def reset(self, seed: int | None = None) -> None:
        self.env.reset(seed)
        if self.draw:
            self.out.write(self.env.render(self.agent.beliefs) + "\n\n")

    def percepts(self, agent: str) -> Sequence[Struct]:
        return self.env.percepts(agent)

    def execute(self, agent: str, action: Struct) -> bool:
        ok = self.env.execute(agent, action)
        if self.draw:
            verdict = "" if ok else "  (refused)"
            note = f"  ({self.env.last_note})" if self.env.last_note else ""
            self.out.write(
                f"after {format_term(action)}{verdict}{note}:\n{self.env.render(self.agent.beliefs)}\n\n"
            )
        return ok

    def update(self) -> None:
        self.env.update()

    def messages(self) -> list[Message]:
        return self.env.messages()

    def finished(self) -> bool:
        return self.env.finished()


class _CategoryLog:
    """Prints the event and plan selected whenever the behaviour category changes."""

    def __init__(self, out: TextIO) -> None:
        self.out = out
        self.current: str | None = None

    def __call__(self, agent: Agent, t: Transition) -> None:
        if t.event is None or t.plan is None:
            return
        category = category_of(agent.belief_base, t.event.trigger) or "uncategorised"
        if category == self.current:
            return
        self.current = category
        self.out.write(
            f"[{agent.name}] {category}: {print_trigger(t.event.trigger)} -> plan {t.plan.name} ({t.plan.location})\n"
        )


def run_model(
    folder: Path,
    *,
    scenario: str | None = None,
    selection: Selection | None = None,
    max_cycles: int | None = None,
    seed: int | None = None,
    log_actions: bool = False,
    verbose: bool = False,
    trace_file: str | None = None,
    asynchronous: bool = False,
    world: bool = True,
    quiet: bool = False,
    profile: Profile | None = None,
    agent_file: str | None = None,
    include_path: Sequence[str] = (),
    out: TextIO,
    err: TextIO,
) -> int:
    """Run a model's agent in one of its scenarios (drawing the world after each action unless
    ``world`` is False) and close with the model's outcome line and statistics (``quiet``: only
    the agent's own output: no opening lines, drawing, log of categories or closing lines); the exit status
    is 0 when the outcome is complete, 1 when not."""
    try:
        model = load_model(folder, agent_file, include_path)
        chosen = model.scenario(scenario)
        agent = model.agent(chosen, selection)
    except ModelError as e:
        raise BadInput(str(e)) from None
    env = model.environment(chosen)
    description = getattr(chosen, "description", "")
    name = getattr(chosen, "name", None) or scenario or model.world.default_scenario
    if not quiet:
        out.write(f"{model.name}: scenario {name}\n")
        if description:
            out.write(" ".join(str(description).split()) + "\n")
        out.write(f"selection: {agent.selection.name}\n\n")
    trace: list[dict[str, Any]] | None = [] if trace_file else None
    options = RunOptions(
        max_cycles=max_cycles if max_cycles is not None else 10_000,
        seed=seed,
        log_actions=log_actions,
        verbose=verbose,
        asynchronous=asynchronous,
        trace=trace,
        profile=profile,
    )
    runner = Runner([agent], _Showing(env, agent, out, world and not quiet), options, out, err)
    if not quiet:
        runner.observers.append(_CategoryLog(out))
    result = runner.run()
    for m in result.messages:
        err.write(f"agentbox: {m}\n")
    outcome = closing(env, result.reason)
    stats: dict[str, Any] = {"cycles": agent.cycles}
    stats.update(env.statistics())
    if not quiet:
        out.write("\n" + outcome.summary + "\n")
        out.write(", ".join(f"{k} {v}" for k, v in stats.items()) + "\n")
    if trace is not None and trace_file:
        doc = trace_document(
            "run",
            str(folder),
            [agent.name],
            trace,
            scenario=name,
            result={
                "complete": outcome.complete,
                "reason": outcome.summary,
                "ended": result.reason,
                **stats,
            },
        )
        doc["selection"] = agent.selection.name
        doc["scenario_source"] = scenario if scenario is not None else doc["scenario"]
        doc.update(model.origin())
        write_trace(trace_file, doc)
    return 0 if outcome.complete and not result.failed else 1


def closing(env: ModelEnvironment, ended: str) -> Outcome:
    """How the run went: the model's outcome, unless the run was cut short (then it is not
    complete, whatever the world looks like)."""
    if ended == "environment-error":
        return Outcome(False, "the environment failed")
    outcome = env.outcome()
    if ended == "max-cycles":
        return Outcome(False, f"the run reached its cycle limit; {outcome.summary}")
    return outcome
