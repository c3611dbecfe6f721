"""Model folders: ``agentbox run models/grid --scenario NAME``.

A model folder holds ``model.py``, the domain agent ``agent.asl`` and ``scenarios/*.toml`` (and
optionally ``actions.py``, its own internal actions, imported with ``model.py``).
``model.py`` is a few functions (the same for every model, so that the runner and the checker
need to know nothing of grids, cars or mail):

- ``load_scenario(path) -> scenario`` (raising ``ScenarioError`` for a bad file),
  ``scenarios() -> list[str]``, ``default_scenario: str``;
- ``beliefs(scenario)`` and ``goals(scenario)``: what the agent is told at the start;
- ``environment(scenario)``: the environment to run in, which may also offer ``render()``
  (the world as text, given the agent's beliefs), ``outcome() -> (complete, reason)`` and ``statistics() -> dict``;
- ``checking_model(scenario)`` for ``agentbox check``.
"""

from __future__ import annotations

from pathlib import Path
from types import ModuleType
from typing import Any, TextIO

from agentbox.errors import BadInput
from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_file
from agentbox.lang.printer import format_term, print_trigger
from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import Environment
from agentbox.runtime.pyfile import ACTIONS_FILE, PythonFileError, load_actions, load_python_file
from agentbox.runtime.runner import Runner, RunOptions
from agentbox.runtime.trace import trace_document, write_trace
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import Selection, category_of
from agentbox.semantics.step import Transition

__all__ = ["Model", "ModelError", "load_model", "run_model"]


class ModelError(Exception):
    """A model folder or scenario that cannot be used, with a one-line message."""


class Model:
    """A loaded model folder."""

    def __init__(self, folder: Path, module: ModuleType) -> None:
        self.folder = folder
        self.module = module
        self.name = folder.resolve().name
        self.agent_file = folder / "agent.asl"

    def scenario_names(self) -> list[str]:
        return list(self.module.scenarios())

    def scenario(self, name: str | None) -> Any:
        """The scenario called ``name`` (a name in ``scenarios/`` or a path to a .toml file)."""
        if name is None:
            name = getattr(self.module, "default_scenario", None)
            if name is None:
                raise ModelError(
                    f"{self.folder}: choose a scenario with --scenario ({', '.join(self.scenario_names())})"
                )
        path = Path(name)
        if not path.suffix:
            path = self.folder / "scenarios" / f"{name}.toml"
        if not path.is_file():
            known = ", ".join(self.scenario_names())
            raise ModelError(f"{self.folder}: no scenario {name} (the scenarios are: {known})")
        try:
            return self.module.load_scenario(path)
        except Exception as e:
            if type(e).__name__ == "ScenarioError":
                raise ModelError(str(e)) from None
            raise

    def agent(
        self, scenario: Any, selection: Selection | None = None, name: str | None = None
    ) -> Agent:
        """The domain agent, told what the scenario says."""

        program = parse_file(self.agent_file)
        state = load_agent(
            program,
            name or self.name,
            extra_beliefs=self.module.beliefs(scenario),
            extra_goals=self.module.goals(scenario),
        )
        return Agent(state, selection)

    def environment(self, scenario: Any) -> Environment:
        env: Environment = self.module.environment(scenario)
        return env


def load_model(folder: str | Path) -> Model:
    """The model in ``folder`` (which holds ``model.py``)."""
    folder = Path(folder)
    source = folder / "model.py"
    if not source.is_file():
        raise ModelError(f"{folder}: not a model folder (it has no model.py)")
    module_name = f"agentbox_model_{folder.resolve().name.replace('-', '_')}"
    try:
        module = load_python_file(source, module_name)
    except PythonFileError as e:
        raise ModelError(f"{source}: {e}") from None
    try:
        load_actions(folder)
    except PythonFileError as e:
        raise ModelError(f"{folder / ACTIONS_FILE}: {e}") from None
    for needed in ("load_scenario", "scenarios", "beliefs", "goals", "environment"):
        if not hasattr(module, needed):
            raise ModelError(f"{source}: a model must define {needed}()")
    return Model(folder, module)


class _Showing(Environment):
    """The model's environment, drawn after each action it executes."""

    def __init__(self, env: Environment, agent: Agent, out: TextIO, draw: bool) -> None:
        self.env = env
        self.agent = agent
        self.out = out
        self.draw = draw and hasattr(env, "render")
        self.perceivable = getattr(env, "perceivable", True)

    def _render(self) -> str:
        text: str = self.env.render(self.agent.beliefs)  # type: ignore[attr-defined]
        return text

    def reset(self, seed: int | None = None) -> None:
        self.env.reset(seed)
        if self.draw:
            self.out.write(self._render() + "\n\n")

    def percepts(self, agent: str) -> list[Struct]:
        return list(self.env.percepts(agent))

    def execute(self, agent: str, action: Struct) -> bool:
        ok = self.env.execute(agent, action)
        if self.draw:
            verdict = "" if ok else "  (refused)"
            self.out.write(f"after {format_term(action)}{verdict}:\n{self._render()}\n\n")
        return ok

    def update(self) -> None:
        self.env.update()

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
    grid: bool = True,
    out: TextIO,
    err: TextIO,
) -> int:
    """Run a model's agent in one of its scenarios and report how the mission went; the exit
    status is 0 when the mission completed, 1 when not."""
    try:
        model = load_model(folder)
        chosen = model.scenario(scenario)
        agent = model.agent(chosen, selection)
    except ModelError as e:
        raise BadInput(str(e)) from None
    env = model.environment(chosen)
    description = getattr(chosen, "description", "")
    out.write(f"{model.name}: scenario {getattr(chosen, 'name', scenario)}\n")
    if description:
        out.write(" ".join(description.split()) + "\n")
    out.write(f"selection: {agent.selection.name}\n\n")
    trace: list[dict[str, Any]] | None = [] if trace_file else None
    options = RunOptions(
        max_cycles=max_cycles if max_cycles is not None else 10_000,
        seed=seed,
        log_actions=log_actions,
        verbose=verbose,
        asynchronous=asynchronous,
        trace=trace,
    )
    runner = Runner([agent], _Showing(env, agent, out, grid), options, out, err)
    runner.observers.append(_CategoryLog(out))
    result = runner.run()
    for m in result.messages:
        err.write(f"agentbox: {m}\n")
    complete, reason = _outcome(env, result.reason)
    stats: dict[str, Any] = {"cycles": agent.cycles}
    statistics = getattr(env, "statistics", None)
    if statistics is not None:
        stats.update(statistics())
    out.write("\n" + ("mission complete" if complete else f"mission failed: {reason}") + "\n")
    out.write(", ".join(f"{k} {v}" for k, v in stats.items()) + "\n")
    if trace is not None and trace_file:
        doc = trace_document(
            "run",
            str(folder),
            [agent.name],
            trace,
            scenario=getattr(chosen, "name", scenario),
            result={"complete": complete, "reason": reason, "ended": result.reason, **stats},
        )
        doc["selection"] = agent.selection.name
        doc["scenario_source"] = scenario if scenario is not None else doc["scenario"]
        write_trace(trace_file, doc)
    return 0 if complete and not result.failed else 1


def _outcome(env: Environment, ended: str) -> tuple[bool, str]:
    outcome = getattr(env, "outcome", None)
    if ended == "max-cycles":
        return False, "the run reached its cycle limit"
    if ended == "environment-error":
        return False, "the environment failed"
    if outcome is None:
        return True, ""
    complete, reason = outcome()
    return bool(complete), str(reason)
