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
from agentbox.semantics.state import AgentState, Message
from agentbox.semantics.step import Option, Step
from agentbox.verify.atoms import Predicate, evaluator
from agentbox.verify.properties import PATTERNS
from agentbox.verify.states import FEATURES, NOTHING, LastStep, State
from agentbox.verify.world import CheckingModel

__all__ = ["FEATURES", "AgentSystem", "LastStep", "State", "Successor"]

FAILED_ACTION = "the environment failed the action"  # as the runner reports it
NO_NAMES: frozenset[str] = frozenset()  # `frozenset()` is a new 216-byte object each time

SHARED_LIMIT = 1 << 14
"""Entries of a generation of :class:`Shared` (see there): enough for the states of a few
breadth-first levels, where equal parts and repeated reasoning cycles meet."""
ROUNDS_LIMIT = 1 << 11  # successors of stutter states: whole states, so fewer kept
COMPACT_LIMIT = 1 << 11  # with fingerprints, where the tables would hold most of the memory


class Shared:
    """A bounded table of values shared between states: a lookup finds a key in the current
    generation or the one before (moving it forward), and a full current generation becomes
    the old one, the older forgotten. Equal parts of states (agent states, worlds, summaries,
    feedback) are then one object each, however many states hold them, and the table itself
    stays small: what a state holds keeps it alive, not the table. ``len`` counts every value
    ever stored (for reasoning cycles: the cycles run)."""

    __slots__ = ("limit", "new", "old", "stored")

    def __init__(self, limit: int = SHARED_LIMIT) -> None:
        self.limit = limit
        self.new: dict[Any, Any] = {}
        self.old: dict[Any, Any] = {}
        self.stored = 0

    def __len__(self) -> int:
        return self.stored

    def get(self, key: Any) -> Any:
        got = self.new.get(key)
        if got is None:
            got = self.old.get(key)
            if got is not None:
                self.new[key] = got
        return got

    def put(self, key: Any, value: Any) -> Any:
        new = self.new
        if len(new) >= self.limit:
            self.old = new
            new = self.new = {}
        new[key] = value
        self.stored += 1
        return value

    def intern(self, value: Any) -> Any:
        """The one object equal to ``value`` (``value`` itself the first time). (``get`` and
        ``put`` written out: it runs several times a reasoning cycle.)"""
        new = self.new
        got = new.get(value)
        if got is not None:
            return got
        got = self.old.get(value)
        if got is None:
            if len(new) >= self.limit:
                self.old = new
                new = self.new = {}
            self.stored += 1
            got = value
        new[value] = got
        return got


class Successor:
    """A transition with everything that happened in it (for traces and replays)."""

    __slots__ = ("label", "messages", "outcome", "percepts", "state", "step")

    def __init__(
        self,
        label: str,
        outcome: str,
        percepts: Sequence[Struct],
        step: Step,
        state: State,
        messages: Sequence[Message] = (),
    ) -> None:
        self.label = label
        self.outcome = outcome
        self.percepts = percepts
        self.step = step
        self.state = state
        self.messages = messages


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
        names = []
        ranked = priority_order(agent.beliefs, self.order)
        for c in ranked:
            names.extend(category_names(agent.beliefs, c, self.functor_only))
        # the names a property may use: every category the selection ranks (the framework's
        # six, and any the agent declares), even one the agent gives no trigger (then simply
        # never true of it); anything else is a misspelling
        self.known: tuple[str, ...] = tuple(ranked)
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
        # what the names in atoms may name: categories and plan labels (Names of atoms.py)
        self.names: dict[str, tuple[str, ...]] = {
            "category": self.categories.known,
            "label": tuple(dict.fromkeys(p.label for p in agent.plans.plans if p.label)),
            "plan": tuple(p.name for p in agent.plans.plans),  # labels, and p0, p1... as shown
            "pattern": tuple(PATTERNS),  # for the message about a misspelt pattern
        }
        self.start = State(normalise(agent), model.initial(), (), NOTHING)
        # reasoning cycles recently run: (agent, feedback, percepts) -> their results. States
        # that differ only in the world's unseen parts share them.
        self.memo = Shared()
        # one object per distinct agent state, world, summary and feedback of recent states
        self.agents = Shared()
        self.agents.intern(self.start.agent)
        self.parts = Shared()
        self.stutter: list[Predicate] | None = None  # the atoms' tests, when reducing
        self.cycles = 0  # reasoning cycles run
        self.rounds = Shared(ROUNDS_LIMIT)  # successors of recent stutter states, when reducing

    # ---- the TransitionSystem protocol ------------------------------------------------------

    def initial_states(self) -> list[State]:
        return [self.start]

    def evaluator(self, atom: str) -> Predicate:
        return evaluator(atom, self.record, self.model, self.categories.of, self.names)

    def describe(self, state: State) -> str:
        a = state.agent
        mind = f"{len(a.events)} events, {len(a.intentions())} intentions"
        return f"{self.model.describe(state.world)}; {mind}"

    # ---- one round ------------------------------------------------------------------------

    def compact(self) -> None:
        """Keep fewer recent parts and cycles (for a fingerprint search, which stores no
        states: the tables would then hold most of the memory)."""
        for table in (self.memo, self.agents, self.parts, self.rounds):
            table.limit = min(table.limit, COMPACT_LIMIT)

    def reduce(self, atoms: Iterable[str]) -> None:
        """Merge stutter steps from now on (see :meth:`successors`): steps that leave every
        one of ``atoms`` as it was, execute no action and leave the world as it was."""
        self.stutter = [self.evaluator(a) for a in sorted(set(atoms))]

    def successors(self, state: State) -> list[tuple[str, State]]:
        """The states one round away; with :meth:`reduce`, a successor reached by a stutter
        step (the same atoms, no action, the same world) is replaced by its own successors,
        and so on: the search stores only the states where something the property can see
        happens. Sound for LTL without X (stutter-invariant): every path of the unreduced
        system has a path of the reduced one with the same atoms up to repetitions, and back.
        A state without successors, or one met again on the way (a cycle of stutter steps),
        is kept as it is, so finite and looping runs stay."""
        if self.stutter is None:
            return self.round(state)
        out: dict[tuple[str, State], None] = {}
        for label, t, _via in self._merged(state, None):
            out[label, t] = None
        return list(out)

    def unreduced(self, before: State, after: State) -> list[tuple[str, State]]:
        """The unreduced steps (label, state) of a reduced transition ``before`` -> ``after``
        (one step when it merged nothing), for counterexamples."""
        for _label, t, via in self._merged(before, after):
            if t == after:
                return via
        raise ValueError("no reduced transition between the two states")

    def _merged(
        self, state: State, target: State | None
    ) -> Iterator[tuple[str, State, list[tuple[str, State]]]]:
        """The reduced transitions of ``state``: (label of the first step, state reached, the
        steps taken when ``target`` is given, else [])."""
        tests = self.stutter or []
        mark = [test(state) for test in tests]
        world = state.world
        rounds = self.rounds
        seen = {state}
        stack = [(label, t, [(label, t)]) for label, t in reversed(self.round(state))]
        while stack:
            label, t, via = stack.pop()
            if (
                t.feedback
                or not (t.world is world or t.world == world)
                or t in seen
                or [test(t) for test in tests] != mark
            ):
                yield label, t, via
                continue
            seen.add(t)
            after = rounds.get(t)  # other states' expansions may pass through t too
            if after is None:
                after = rounds.put(t, self.round(t))
            if not after:
                yield label, t, via
                continue
            for lb, u in reversed(after):
                stack.append((label, u, [*via, (lb, u)] if target is not None else via))

    def round(self, state: State) -> list[tuple[str, State]]:
        """The states one round away, unreduced."""
        out = []
        model = self.model
        name = self.name
        memo = self.memo
        for outcome, world in model.outcomes(state.world):
            percepts = model.percepts(world, name)
            messages = model.messages(world, name)
            key = (state.agent, state.feedback, percepts, messages)
            results = memo.get(key)
            if results is None:
                steps = self._reason(state, percepts, messages)
                results = memo.put(key, [self._result(state, percepts, step) for step in steps])
                self.cycles += 1
                for step in steps:  # else cyclic garbage, kept to the end by the searches,
                    step.release()  # which pause the collector (it was most of their memory)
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
            messages = model.messages(world, name)
            for step in self._reason(state, percepts, messages):
                label, after = self._act(outcome, world, self._result(state, percepts, step))
                yield Successor(label, outcome, percepts, step, after, messages)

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
        intern = self.parts.intern
        return label, State(agent, intern(w), intern(tuple(feedback)) if feedback else (), last)

    def _reason(
        self, state: State, percepts: Sequence[Struct], messages: Sequence[Message]
    ) -> list[Step]:
        if self.audit is not None:
            self.audit.flagged.clear()
        return reason(Step.start(state.agent, state.feedback), self.selection, percepts, messages)

    def _result(
        self, before: State, percepts: Sequence[Struct], step: Step
    ) -> tuple[AgentState, tuple[Struct, ...], tuple[int, ...], LastStep, int | None]:
        """What a reasoning step leaves: the agent's new state, its actions and their ids, the
        last-step summary and the intention it ran."""
        aids = tuple(_action_id(step, a) for a in step.actions)
        last = self.parts.intern(self._last(before, percepts, step)) if self.record else NOTHING
        if not step.waiting:
            step.clock = 0  # as normalise() would
        agent = step.state()
        # one object per distinct agent state, so that comparing states is mostly `is`
        got = self.agents.get(agent)
        if got is None:
            got = self.agents.put(agent, self._share(agent))
        agent = got
        return agent, step.actions, aids, last, step.intention

    def _share(self, agent: AgentState) -> AgentState:
        """``agent`` with its beliefs, events and intentions the objects equal ones of other
        states already are (states reached along different paths build equal parts anew)."""
        intern = self.parts.intern
        beliefs = intern(agent.beliefs)
        events = intern(agent.events) if agent.events else ()
        running = intern(agent.running) if agent.running else ()
        pending = intern(agent.pending) if agent.pending else ()
        if (
            beliefs is agent.beliefs
            and events is agent.events
            and running is agent.running
            and pending is agent.pending
        ):
            return agent
        return agent.replace(beliefs=beliefs, events=events, running=running, pending=pending)

    def _last(self, before: State, percepts: Sequence[Struct], step: Step) -> LastStep:
        record = self.record
        cat = self.categories.of
        plan = step.option.plan if step.option is not None else None
        category = None
        if "category" in record and plan is not None and step.event is not None:
            category = cat(step.event.trigger)
        began = NO_NAMES
        if "began" in record:
            began = self._began(before.agent, step)
        acted = NO_NAMES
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
