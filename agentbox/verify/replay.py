"""Replaying traces across the two faces of a model.

A counterexample found by the checker is re-run on the runtime — the synchronous runner, the
model's environment forced to take the recorded outcomes — and must do the same actions. A run
of a model folder is followed in the checker's state graph — every round the quiet outcome —
and must be a path of it. Either way the runtime and the checker are shown to be one semantics.
"""

from __future__ import annotations

import io
import sys
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import Any, TextIO

from agentbox.errors import BadInput
from agentbox.lang.ast import Struct
from agentbox.lang.printer import format_term
from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import Environment
from agentbox.runtime.models import Model, ModelError, load_model
from agentbox.runtime.runner import Runner, RunOptions
from agentbox.runtime.trace import VERSION as TRACE_VERSION
from agentbox.semantics.selection import SELECTIONS, Selection, selection_named
from agentbox.semantics.state import Message
from agentbox.semantics.step import Step, Transition
from agentbox.verify.checking import build_system, checking_model
from agentbox.verify.commands import read_trace
from agentbox.verify.world import CheckingModel

__all__ = ["Replay", "replay_command", "replay_in_checker", "replay_on_runtime"]


@dataclass
class Replay:
    """How a replay went: the steps that matched, and the first that did not."""

    steps: int
    matched: int
    mismatch: str | None = None

    @property
    def ok(self) -> bool:
        return self.mismatch is None and self.matched == self.steps


class _Forced(Environment):
    """A checking model run by the runner, taking at each round the recorded outcome."""

    def __init__(self, model: CheckingModel, outcomes: Sequence[str], agent: str) -> None:
        self.model = model
        self.outcomes = list(outcomes)
        self.agent = agent
        self.round = 0
        self.world: Hashable = model.initial()
        self.problem: str | None = None
        self.sent: tuple[Message, ...] = ()

    def update(self) -> None:
        if self.round >= len(self.outcomes):
            self.round += 1
            return
        wanted = self.outcomes[self.round]
        self.round += 1
        for label, world in self.model.outcomes(self.world):
            if label == wanted:
                self.world = world
                self.sent = self.model.messages(world, self.agent)
                return
        options = ", ".join(label for label, _ in self.model.outcomes(self.world))
        self.problem = (
            f"round {self.round}: the environment cannot do {wanted} here (it can do: {options})"
        )
        raise RuntimeError(self.problem)

    def percepts(self, agent: str) -> list[Struct]:
        return list(self.model.percepts(self.world, agent))

    def messages(self) -> tuple[Message, ...]:
        sent, self.sent = self.sent, ()
        return sent

    def execute(self, agent: str, action: Struct) -> bool:
        self.world, ok = self.model.execute(self.world, agent, action)
        return ok

    def finished(self) -> bool:
        return self.round >= len(self.outcomes)


class _ForcedIntentions(Selection):
    """The selection under test, but running the intention the trace recorded each cycle."""

    def __init__(self, base: Selection, intentions: Sequence[int | None]) -> None:
        self.base = base
        self.name = base.name
        self.wanted = base.wanted
        self.intentions = list(intentions)
        self.cycle = 0

    def select_event(self, step: Step) -> list[int]:
        return self.base.select_event(step)

    def select_option(self, step: Step, options: list[Any]) -> list[Any]:
        return self.base.select_option(step, options)

    def select_intention(self, step: Step) -> list[int]:
        wanted = self.intentions[self.cycle - 1] if 0 < self.cycle <= len(self.intentions) else None
        if wanted is not None:
            for k, i in enumerate(step.running):
                if i.iid == wanted:
                    return [k]
        return self.base.select_intention(step)


def _load(doc: dict[str, Any]) -> tuple[Model, Any, Selection | None]:
    try:
        agent = doc.get("agent_file")
        include = doc.get("include_path") or []
        if not (agent is None or isinstance(agent, str)) or not isinstance(include, list):
            raise BadInput("the trace's agent_file or include_path is not a path")
        model = load_model(str(doc["target"]), agent, [str(i) for i in include])
        scenario = model.scenario(doc.get("scenario_source") or doc.get("scenario"))
    except ModelError as e:
        raise BadInput(f"the trace's model: {e}") from None
    except KeyError:
        raise BadInput("the trace names no model folder (target)") from None
    return model, scenario, selection_named(doc.get("selection"))


def _step_summary(actions: Sequence[str], plan: str | None) -> str:
    return f"actions [{', '.join(actions)}]" + (f", plan {plan}" if plan else "")


def replay_on_runtime(doc: dict[str, Any]) -> Replay:
    """Re-run a counterexample on the runtime and compare every step's actions and plan."""
    model, scenario, selection = _load(doc)
    steps = doc["steps"][1:]
    outcomes = [str(s["environment"]) for s in steps]
    agent = model.agent(scenario, selection)
    env = _Forced(checking_model(model, scenario), outcomes, agent.name)
    forced = None
    if doc.get("intentions") == "any":
        forced = _ForcedIntentions(agent.selection, [s.get("intention") for s in steps])
        agent.selection = forced
    seen: list[Transition] = []

    def observe(_agent: Agent, t: Transition) -> None:
        seen.append(t)
        if forced is not None:
            forced.cycle = len(seen) + 1

    if forced is not None:
        forced.cycle = 1
    quiet = io.StringIO()
    runner = Runner([agent], env, RunOptions(max_cycles=len(steps)), quiet, quiet)
    runner.observers.append(observe)
    result = runner.run()
    if env.problem is not None:
        return Replay(len(steps), 0, env.problem)
    if result.reason == "environment-error":
        return Replay(len(steps), 0, "; ".join(result.messages))
    matched = 0
    for k, rec in enumerate(steps):
        want = ([str(a) for a in rec["actions"]], (rec.get("plan") or {}).get("label"))
        if k >= len(seen):
            if want[0]:
                return Replay(
                    len(steps),
                    matched,
                    f"step {k + 1}: the run ended, the trace does {_step_summary(*want)}",
                )
            matched += 1
            continue
        t = seen[k]
        got = ([format_term(a) for a in t.actions], t.plan.name if t.plan is not None else None)
        if got != want:
            return Replay(
                len(steps),
                matched,
                f"step {k + 1}: the runtime does {_step_summary(*got)}, the trace {_step_summary(*want)}",
            )
        matched += 1
    return Replay(len(steps), matched)


def replay_in_checker(doc: dict[str, Any]) -> Replay:
    """Follow a run's trace (``agentbox run MODEL --trace``) in the checker's state graph: each
    step must be the quiet outcome's successor and do the same actions."""
    model, scenario, selection = _load(doc)
    system = build_system(model, scenario, selection=selection)
    steps = doc["steps"]
    state = system.start
    matched = 0
    for k, rec in enumerate(steps):
        want = ([str(a) for a in rec["actions"]], (rec.get("plan") or {}).get("label"))
        found = None
        for succ in system.expand(state):
            if succ.outcome == "quiet":
                found = succ
                break
        if found is None:
            return Replay(
                len(steps), matched, f"step {k + 1}: the checker has no quiet successor here"
            )
        t = found.step
        got = (
            [format_term(a) for a in t.actions],
            t.option.plan.name if t.option is not None else None,
        )
        if got != want:
            return Replay(
                len(steps),
                matched,
                f"step {k + 1}: the checker does {_step_summary(*got)}, the run {_step_summary(*want)}",
            )
        state = found.state
        matched += 1
    return Replay(len(steps), matched)


def check_shape(path: str, doc: dict[str, Any]) -> None:
    """Raise :class:`BadInput` for a trace whose version, steps or selection agentbox would
    not have written: replaying it would prove nothing (or fail half way)."""
    if doc.get("version") != TRACE_VERSION:
        raise BadInput(
            f"{path}: trace version {doc.get('version')!r}; this agentbox reads version {TRACE_VERSION}"
        )
    steps = doc.get("steps")
    if not isinstance(steps, list) or not steps:
        raise BadInput(f"{path}: the trace has no steps")
    for n, step in enumerate(steps):
        if not isinstance(step, dict):
            raise BadInput(f"{path}: step {n} is {type(step).__name__}, not a step record")
    selection = doc.get("selection")
    if selection is not None and selection not in SELECTIONS:
        raise BadInput(
            f"{path}: unknown selection {selection!r} (the selections are: {', '.join(SELECTIONS)})"
        )


def replay_command(path: str, *, quiet: bool = False, out: TextIO | None = None) -> int:
    """``agentbox replay TRACE.json``: 0 when every step matches, 1 at the first that does not."""

    out = out or sys.stdout
    doc = read_trace(path)
    check_shape(path, doc)
    kind = doc.get("kind")
    try:
        if kind == "counterexample":
            result = replay_on_runtime(doc)
            where, what = "on the runtime", "the counterexample"
        elif kind == "run":
            if doc.get("scenario") is None:
                raise BadInput(
                    f"{path}: a run of .asl files or a project cannot be replayed; only a model folder's run can"
                )
            result = replay_in_checker(doc)
            where, what = "in the checker", "the run"
        else:
            raise BadInput(f"{path}: a trace of kind {kind!r} cannot be replayed")
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as e:
        # a field of a step that agentbox would not have written (edited by hand, truncated)
        raise BadInput(f"{path}: not a trace agentbox wrote ({type(e).__name__}: {e})") from None
    if result.ok:
        out.write(f"replayed {what} {where}: all {result.steps} steps do the same actions\n")
        return 0
    out.write(
        f"replayed {what} {where}: {result.matched} of {result.steps} steps match; {result.mismatch}\n"
    )
    return 1
