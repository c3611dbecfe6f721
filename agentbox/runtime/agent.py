"""An agent to run: the Python API for embedding agentbox (the CLI is a thin layer on it).

    agent = Agent.from_file("hello.asl")
    while not agent.idle:
        t = agent.step()
        for line in t.outputs:
            print(line)

The agent keeps one working step of the reasoning engine between cycles and builds an
immutable :class:`~agentbox.semantics.state.AgentState` only when asked (``agent.state``), so a
long run costs one reasoning cycle per step and nothing more. Every cycle is the same pure
``reason`` function the checker explores.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from agentbox.lang.ast import Plan, Rule, Struct, Trigger, TriggerOp, TriggerType
from agentbox.lang.parser import parse_file, parse_literal, parse_program
from agentbox.semantics.beliefs import SOURCE_SELF, BeliefBase, has_source
from agentbox.semantics.cycle import can_sleep, reason, reason_timed
from agentbox.semantics.literals import event_literal
from agentbox.semantics.loader import load_agent
from agentbox.semantics.program import AgentConfig
from agentbox.semantics.selection import (
    DEFAULT_PRIORITY,
    JasonSelection,
    PrioritySelection,
    Selection,
)
from agentbox.semantics.state import AgentState, Event, Intention, Message
from agentbox.semantics.step import Step, Transition
from agentbox.semantics.wake import sleep_pending

__all__ = ["Agent", "default_selection"]


def default_selection(state: AgentState) -> Selection:
    """Agent in a Box prioritised selection when the program has behaviour category beliefs
    (``safety(pedestrian)``...), else Jason's."""
    for category in DEFAULT_PRIORITY:
        if state.beliefs.predicate(category, 1):
            return PrioritySelection()
    return JasonSelection()


class Agent:
    """One AgentSpeak agent, run a reasoning cycle at a time."""

    def __init__(self, state: AgentState, selection: Selection | None = None) -> None:
        self._step = Step.start(state)
        self.selection = selection if selection is not None else default_selection(state)
        self.cycles = 0

    # ---- creating ------------------------------------------------------------------------

    @classmethod
    def from_file(
        cls,
        path: str | Path,
        name: str | None = None,
        selection: Selection | None = None,
        include_path: Sequence[str | Path] | None = None,
        beliefs: Iterable[str] = (),
        goals: Iterable[str] = (),
    ) -> Agent:
        """The agent programmed by the file ``path`` (named after the file unless ``name``)."""
        program = parse_file(path, include_path)
        return cls(
            load_agent(
                program,
                name or Path(path).stem,
                extra_beliefs=_lits(beliefs),
                extra_goals=_lits(goals),
            ),
            selection,
        )

    @classmethod
    def from_source(
        cls, text: str, name: str = "agent", selection: Selection | None = None
    ) -> Agent:
        """The agent programmed by ``text``."""
        return cls(load_agent(parse_program(text, f"<{name}>"), name), selection)

    # ---- running -------------------------------------------------------------------------

    @property
    def name(self) -> str:
        return self._step.config.name

    def step(
        self,
        percepts: Iterable[Struct] | None = None,
        messages: Sequence[Message] = (),
        feedback: Sequence[tuple[int, bool, str]] = (),
    ) -> Transition:
        """Run one reasoning cycle; what it did."""
        return self.advance(percepts, messages, feedback).transition()

    def advance(
        self,
        percepts: Iterable[Struct] | None = None,
        messages: Sequence[Message] = (),
        feedback: Sequence[tuple[int, bool, str]] = (),
        *,
        jump_clock: bool = True,
        times: list[float] | None = None,
        at: int | None = None,
    ) -> Step:
        """Run one reasoning cycle and return the working step, whose record fields
        (``outputs``, ``actions``, ``failures``, ``sent``...) say what it did — for runners that
        do not need a :class:`Transition` object every cycle. ``jump_clock=False`` for a
        runner that keeps the agent's clock itself (see ``reason``); ``times``: the profile's
        three sums (cycle.reason_timed); ``at``: the time (ms) of the cycle, for a runner that
        keeps the time (the agent's clock is set a tick before: the cycle adds its tick)."""
        step = self._step
        if at is not None:
            step.clock = at - step.config.tick
        step.next_cycle(tuple(feedback) if feedback else ())
        if times is not None:  # profiled: seconds sensing, deliberating, acting added
            reason_timed(step, self.selection, percepts, messages, times, jump_clock=jump_clock)
        elif jump_clock:  # the default, not passed: this is the hot path of long runs
            reason(step, self.selection, percepts, messages)
        else:
            reason(step, self.selection, percepts, messages, jump_clock=False)
        self.cycles += 1
        return step

    def set_agents(self, names: Iterable[str] | None) -> None:
        """The names of the agents of the agent's system (None: not known). Once known, a
        ``.send`` to any other name fails with ``error(receiver_not_found)``, as in Jason."""
        step = self._step
        step.config = step.config.with_agents(names)

    def use_directory(self, directory: Any) -> None:
        """The directory facilitator the agent's ``.df_*`` actions use (the runner's)."""
        self._step.services = directory

    def pending_action_id(self, action: Struct) -> int:
        """The identifier of a pending action emitted by the last step (to report its result)."""
        for p in reversed(self._step.pending):
            if p.action is action:
                return p.aid
        raise KeyError(action)

    @property
    def idle(self) -> bool:
        """Nothing to do: no events, intentions, pending actions, messages or feedback."""
        return not (self.busy or self._step.waiting)

    @property
    def busy(self) -> bool:
        """Something to do but wait on time: events, running intentions, pending actions,
        messages or feedback."""
        s = self._step
        return bool(
            s.events or s.running or s.pending or s.mailbox or s.feedback or sleep_pending(s)
        )

    @property
    def can_sleep(self) -> bool:
        """Nothing can happen before a deadline (Jason's canSleep): no events or running
        intentions, or an ``[atomic]`` intention waiting in ``.wait``; no messages, feedback
        or pending actions."""
        return can_sleep(self._step)

    @property
    def asleep(self) -> bool:
        """Nothing can happen in the agent until something arrives — a message, an action's
        result, a change of its percepts — or a ``.wait`` deadline comes (see ``deadlines``), so
        a runner need not give it a cycle meanwhile (Jason's agents sleep likewise: canSleep in
        TransitionSystem.java). No events, running intentions, pending actions, messages or
        feedback, and no intention waiting for a condition (tested at every cycle)."""
        s = self._step
        if s.events or s.running or s.pending or s.mailbox or s.feedback or sleep_pending(s):
            return False
        return all(w.reason != "condition" for w in s.waiting)

    @property
    def dormant(self) -> bool:
        """As ``asleep``, but its actions may be pending: nothing can happen in the agent
        until something arrives (their results included) — what the asynchronous runner,
        whose results come from another thread, waits for. An ``[atomic]`` intention waiting
        for its action's result lets nothing else run (Jason's canSleep and applySelInt,
        TransitionSystem.java: isAtomicIntentionSuspended)."""
        s = self._step
        if s.mailbox or s.feedback:
            return False
        if any(p.intention.atomic for p in s.pending):
            return True
        if s.events or s.running or sleep_pending(s):
            return False
        return all(w.reason != "condition" for w in s.waiting)

    @property
    def acting(self) -> bool:
        """Actions were issued whose results have not come back."""
        return bool(self._step.pending)

    def deadlines(self) -> list[int]:
        """The times (ms of the agent's clock) its ``.wait`` intentions wake at (those with a
        deadline)."""
        return [w.until for w in self._step.waiting if w.until > 0]

    @property
    def clock(self) -> int:
        """The agent's clock (ms); a runner that keeps the time sets it before each cycle."""
        return self._step.clock

    @clock.setter
    def clock(self, ms: int) -> None:
        self._step.clock = ms

    @property
    def config(self) -> AgentConfig:
        """What does not change while the agent runs: its name, actions and settings."""
        return self._step.config

    @property
    def belief_base(self) -> BeliefBase:
        """The current belief base (immutable), for queries such as behaviour categories."""
        return self._step.beliefs

    @property
    def runnable(self) -> bool:
        """Something can happen without outside help (events, running intentions, messages,
        feedback, or a ``.wait`` with a deadline)."""
        s = self._step
        if s.events or s.running or s.mailbox or s.feedback or sleep_pending(s):
            return True
        return bool(self.deadlines())

    @property
    def stopped(self) -> bool:
        """The agent ran ``.stopMAS``."""
        return self._step.stopped

    @property
    def state(self) -> AgentState:
        """The agent's current state (immutable)."""
        return self._step.state()

    @state.setter
    def state(self, state: AgentState) -> None:
        services = self._step.services
        self._step = Step.start(state)
        self._step.services = services

    # ---- reading ---------------------------------------------------------------------------

    @property
    def beliefs(self) -> list[Struct]:
        return list(self._step.beliefs.beliefs())

    @property
    def rules(self) -> list[Rule]:
        return [r for r in self._step.beliefs if isinstance(r, Rule)]

    @property
    def plans(self) -> list[Plan]:
        return [p.plan for p in self._step.plans.plans]

    @property
    def intentions(self) -> list[Intention]:
        return list(self.state.intentions())

    @property
    def events(self) -> list[Event]:
        return list(self._step.events)

    def believes(self, literal: str | Struct) -> bool:
        lit = _lit(literal) if isinstance(literal, str) else literal
        return lit in self._step.beliefs

    # ---- changing --------------------------------------------------------------------------

    def add_belief(self, literal: str | Struct) -> None:
        """Believe ``literal`` (``source(self)`` unless it names a source); an event ``+b``."""
        step = self._step
        bb, added = step.beliefs.add(_own(literal))
        step.set_beliefs(bb)
        if added is not None:
            step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, added)),)

    def remove_belief(self, literal: str | Struct) -> None:
        """Stop believing ``literal`` (from ``source(self)`` unless it names a source)."""
        step = self._step
        bb, removed = step.beliefs.remove(_own(literal))
        step.set_beliefs(bb)
        if removed is not None:
            step.events += (Event(Trigger(TriggerOp.DEL, TriggerType.BELIEF, removed)),)

    def post_goal(self, goal: str | Struct) -> None:
        """Adopt the goal ``!goal`` (a new intention once selected)."""
        lit = _lit(goal) if isinstance(goal, str) else goal
        step = self._step
        step.events += (
            Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, event_literal(lit, {}, step.query))),
        )

    def deliver(self, message: Message) -> None:
        """Put a message in the agent's mailbox (it is read at the next cycle)."""
        self._step.mailbox += (message,)

    def __repr__(self) -> str:
        return f"Agent({self.name}, {self.cycles} cycles)"


def _own(literal: str | Struct) -> Struct:
    """The literal, with ``source(self)`` unless it names a source."""
    lit = _lit(literal) if isinstance(literal, str) else literal
    return lit if has_source(lit) else lit.with_annots((*lit.annots, SOURCE_SELF))


def _lit(text: str) -> Struct:
    lit = parse_literal(text, "<api>")
    if not isinstance(lit, Struct):
        raise ValueError(f"not a literal: {text!r}")
    return lit


def _lits(texts: Iterable[str]) -> list[Struct]:
    return [_lit(t) for t in texts]
