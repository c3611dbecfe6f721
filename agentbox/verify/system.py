"""An agent and its environment model as one transition system, for the checker.

A state is the agent's state, the world's, the results of the agent's last actions (which
reach it at its next cycle) and a summary of the last step. A transition is one round, as in
the synchronous runner: one labelled outcome of the environment, then the agent perceives and
runs one reasoning cycle — the same ``reason`` function ``agentbox run`` uses — and its actions
change the world. With ``intentions_any`` every intention the scheduler could pick is a
transition of its own (labelled ``run:N``), so properties hold for all schedules.

The summary of the last step holds only what the property's atoms need (see ``FEATURES``):
recording more would split states that the property cannot tell apart.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from typing import Any

from agentbox.lang.ast import Struct, Trigger, TriggerOp, TriggerType
from agentbox.semantics.beliefs import SOURCE_PERCEPT
from agentbox.semantics.cycle import reason
from agentbox.semantics.selection import (
    DEFAULT_PRIORITY,
    AllChoices,
    PrioritySelection,
    Selection,
    category_names,
    category_of,
    priority_order,
)
from agentbox.semantics.state import AgentState
from agentbox.semantics.step import Option, Step
from agentbox.verify.atoms import Predicate, evaluator
from agentbox.verify.states import FEATURES, NOTHING, LastStep, State
from agentbox.verify.world import CheckingModel

__all__ = ["FEATURES", "AgentSystem", "LastStep", "State", "Successor"]

FAILED_ACTION = "the environment failed the action"  # as the runner reports it


class Successor:
    """A transition with everything that happened in it (for traces and replays)."""

    __slots__ = ("label", "outcome", "percepts", "state", "step")

    def __init__(
        self, label: str, outcome: str, percepts: Sequence[Struct], step: Step, state: State
    ) -> None:
        self.label = label
        self.outcome = outcome
        self.percepts = percepts
        self.step = step
        self.state = state


class _OptionAudit(Selection):
    """The selection under test, noting when it picks a default plan although a plan with a
    context applies (it asks for every applicable option to know)."""

    def __init__(self, base: Selection) -> None:
        self.base = base
        self.name = base.name
        self.wanted = "all"
        self.flagged: set[int] = set()

    def select_event(self, step: Step) -> list[int]:
        return self.base.select_event(step)

    def select_intention(self, step: Step) -> list[int]:
        return self.base.select_intention(step)

    def select_option(self, step: Step, options: list[Option]) -> list[Option]:
        chosen = self.base.select_option(step, options)
        if any(not o.plan.is_default for o in options):
            for o in chosen:
                if o.plan.is_default:
                    self.flagged.add(id(o))
        return chosen


class _Categories:
    """Behaviour categories of triggers, by the agent's initial category beliefs (they are
    read once: agents do not change their categories)."""

    def __init__(self, agent: AgentState, selection: Selection) -> None:
        base = selection.base if isinstance(selection, AllChoices) else selection
        self.functor_only = isinstance(base, PrioritySelection) and base.functor_only
        self.order = tuple(base.order) if isinstance(base, PrioritySelection) else DEFAULT_PRIORITY
        self.beliefs = agent.beliefs
        names = [
            n
            for c in priority_order(agent.beliefs, self.order)
            for n in category_names(agent.beliefs, c, self.functor_only)
        ]
        self.by_functor = all(type(n) is str for n in names)
        self.cache: dict[tuple[object, ...], str | None] = {}

    def of(self, t: Trigger) -> str | None:
        if not self.by_functor:
            return category_of(self.beliefs, t, self.order, self.functor_only)
        lit = t.literal
        key = (lit.functor if type(lit) is Struct else None,)
        got = self.cache.get(key, 0)
        if got == 0:
            got = self.cache[key] = category_of(self.beliefs, t, self.order, self.functor_only)
        return got  # type: ignore[return-value]


def normalise(agent: AgentState) -> AgentState:
    """The agent's state with its clock set to 0 when nothing waits on time: the clock only
    matters to deadlines, and counting cycles would make every state new."""
    if agent.clock != 0 and not agent.waiting:
        return agent.replace(clock=0)
    return agent


class AgentSystem:
    """One agent in a checking model, as a :class:`checker.TransitionSystem`."""

    def __init__(
        self,
        agent: AgentState,
        model: CheckingModel,
        selection: Selection,
        *,
        intentions_any: bool = False,
        record: Iterable[str] = (),
    ) -> None:
        self.model = model
        self.name = agent.name
        self.record = frozenset(record)
        unknown = self.record - set(FEATURES)
        if unknown:
            raise ValueError(f"unknown features to record: {sorted(unknown)}")
        self.intentions_any = intentions_any
        self.base_selection = selection
        chosen: Selection = AllChoices(selection, intentions=True) if intentions_any else selection
        self.audit = _OptionAudit(chosen) if "options" in self.record else None
        self.selection: Selection = self.audit if self.audit is not None else chosen
        self.categories = _Categories(agent, selection)
        self.start = State(normalise(agent), model.initial(), (), NOTHING)
        # reasoning cycles already run: (agent, feedback, percepts) -> their results. States
        # that differ only in the world's unseen parts share them.
        self.memo: dict[tuple[object, ...], list[Any]] = {}
        self.agents: dict[AgentState, AgentState] = {self.start.agent: self.start.agent}

    # ---- the TransitionSystem protocol ------------------------------------------------------

    def initial_states(self) -> list[State]:
        return [self.start]

    def evaluator(self, atom: str) -> Predicate:
        return evaluator(atom, self.record, self.model, self.categories.of)

    def describe(self, state: State) -> str:
        a = state.agent
        mind = f"{len(a.events)} events, {len(a.intentions())} intentions"
        return f"{self.model.describe(state.world)}; {mind}"

    # ---- one round ------------------------------------------------------------------------

    def successors(self, state: State) -> list[tuple[str, State]]:
        out = []
        model = self.model
        name = self.name
        memo = self.memo
        for outcome, world in model.outcomes(state.world):
            percepts = model.percepts(world, name)
            key = (state.agent, state.feedback, percepts)
            results = memo.get(key)
            if results is None:
                steps = self._reason(state, percepts)
                results = memo[key] = [self._result(state, percepts, step) for step in steps]
            for result in results:
                out.append(self._act(outcome, world, result))
        return out

    def expand(self, state: State) -> Iterator[Successor]:
        """Every transition from ``state``, with the reasoning step that made it (for traces;
        the search itself uses :meth:`successors`, which remembers cycles it has run)."""
        model = self.model
        name = self.name
        for outcome, world in model.outcomes(state.world):
            percepts = model.percepts(world, name)
            for step in self._reason(state, percepts):
                label, after = self._act(outcome, world, self._result(state, percepts, step))
                yield Successor(label, outcome, percepts, step, after)

    def _act(
        self,
        outcome: str,
        world: Any,
        result: tuple[AgentState, tuple[Struct, ...], tuple[int, ...], LastStep, int | None],
    ) -> tuple[str, State]:
        """The transition a reasoning step's result makes in ``world``: the model executes its
        actions (their results are the next cycle's feedback), labelled by the outcome."""
        agent, actions, aids, last, intention = result
        w = world
        feedback = []
        for action, aid in zip(actions, aids, strict=True):
            w, ok = self.model.execute(w, self.name, action)
            feedback.append((aid, ok, "" if ok else FAILED_ACTION))
        label = f"env:{outcome}"
        if self.intentions_any and intention is not None:
            label += f" run:{intention}"
        return label, State(agent, w, tuple(feedback), last)

    def _reason(self, state: State, percepts: Sequence[Struct]) -> list[Step]:
        if self.audit is not None:
            self.audit.flagged.clear()
        return reason(Step.start(state.agent, state.feedback), self.selection, percepts, ())

    def _result(
        self, before: State, percepts: Sequence[Struct], step: Step
    ) -> tuple[AgentState, tuple[Struct, ...], tuple[int, ...], LastStep, int | None]:
        """What a reasoning step leaves: the agent's new state, its actions and their ids, the
        last-step summary and the intention it ran."""
        aids = tuple(_action_id(step, a) for a in step.actions)
        last = self._last(before, percepts, step) if self.record else NOTHING
        if not step.waiting:
            step.clock = 0  # as normalise() would
        agent = step.state()
        # one object per distinct agent state, so that comparing states is mostly `is`
        agent = self.agents.setdefault(agent, agent)
        return agent, step.actions, aids, last, step.intention

    def _last(self, before: State, percepts: Sequence[Struct], step: Step) -> LastStep:
        record = self.record
        cat = self.categories.of
        plan = step.option.plan if step.option is not None else None
        category = None
        if "category" in record and plan is not None and step.event is not None:
            category = cat(step.event.trigger)
        began: frozenset[str] = frozenset()
        if "began" in record:
            began = self._began(before.agent, step)
        acted: frozenset[str] = frozenset()
        if "acted" in record and step.actions:
            found = set()
            for action in step.actions:
                for p in reversed(step.pending):
                    if p.action is action:
                        c = cat(p.intention.top.trigger)
                        if c is not None:
                            found.add(c)
                        break
            acted = frozenset(found)
        return LastStep(
            actions=step.actions if "actions" in record else (),
            plan=plan.name if "plan" in record and plan is not None else None,
            category=category,
            began=began,
            acted=acted,
            added=step.added if "beliefs" in record else (),
            removed=step.removed if "beliefs" in record else (),
            default_over_specific=(
                self.audit is not None
                and step.option is not None
                and id(step.option) in self.audit.flagged
            ),
            dropped="failures" in record and any(f.dropped for f in step.failures),
        )

    def _began(self, agent: AgentState, step: Step) -> frozenset[str]:
        """The categories of the events pending and the intentions held when the cycle began,
        counting the events its perception added (the percepts the step gained and lost)."""
        cat = self.categories.of
        found: set[str | None] = {cat(e.trigger) for e in agent.events}
        for i in agent.intentions():
            for im in i.ims:
                found.add(cat(im.trigger))
        for b in step.added:
            if SOURCE_PERCEPT in b.annots:
                found.add(cat(Trigger(TriggerOp.ADD, TriggerType.BELIEF, b)))
        for b in step.removed:
            if SOURCE_PERCEPT in b.annots and agent.plans.has_candidate(
                TriggerOp.DEL, TriggerType.BELIEF, b
            ):
                found.add(cat(Trigger(TriggerOp.DEL, TriggerType.BELIEF, b)))
        return frozenset(c for c in found if c is not None)


def _action_id(step: Step, action: Struct) -> int:
    for p in reversed(step.pending):
        if p.action is action:
            return p.aid
    raise KeyError(action)
