"""The working copy of one reasoning cycle, and the record of what the cycle did.

``cycle`` (in :mod:`agentbox.semantics.cycle`) is a pure function from a state to its
successors; inside, the rules of :mod:`agentbox.semantics.rules` update a :class:`Step` — a
scratch copy of the state's fields plus the record being written — and the cycle turns each
finished step into a new immutable :class:`AgentState` and a :class:`Transition`. Where the
selection offers several choices the step is cloned, so every successor has its own.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar

from mypy_extensions import mypyc_attr

from agentbox.lang.ast import Struct, Trigger
from agentbox.semantics.beliefs import BeliefBase
from agentbox.semantics.logic import Query
from agentbox.semantics.state import AgentState, Event, Intention, Message, PendingAction, Waiting
from agentbox.semantics.terms import Subst

if TYPE_CHECKING:
    from agentbox.semantics.logic import Query
    from agentbox.semantics.pmap import PMap
    from agentbox.semantics.program import AgentConfig, CompiledPlan, PlanLibrary

__all__ = ["RULE_NAMES", "Failure", "Option", "Step", "Transition", "rule_names"]


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Option:
    """An applicable plan with the substitution that makes its trigger and context hold."""

    __slots__ = ("effects", "plan", "subst")

    def __init__(self, plan: CompiledPlan, subst: Subst) -> None:
        self.plan = plan
        self.subst = subst
        # with every option wanted: what testing the contexts up to this one left in the step
        self.effects: tuple[Any, ...] | None = None

    def __repr__(self) -> str:
        return f"Option({self.plan.name})"


# The rules a cycle can fire, in cycle order; a transition records them as a bit set.
RULE_NAMES: tuple[str, ...] = (
    "Wake",
    "Perceive",
    "ProcMsg",
    "SelEv",
    "Discard",
    "Rel2",
    "Appl2",
    "Rel2Int",
    "SelAppl",
    "AddIM",
    "AddIM(TRO)",
    "ProcAct",
    "SelInt",
    "ExecInt",
    "Fail",
    "ClrInt",
)
WAKE = 1 << 0
PERCEIVE = 1 << 1
PROC_MSG = 1 << 2
SEL_EV = 1 << 3
DISCARD = 1 << 4
REL2 = 1 << 5
APPL2 = 1 << 6
REL2_INT = 1 << 7
SEL_APPL = 1 << 8
ADD_IM = 1 << 9
ADD_IM_TRO = 1 << 10
PROC_ACT = 1 << 11
SEL_INT = 1 << 12
EXEC_INT = 1 << 13
FAIL = 1 << 14
CLR_INT = 1 << 15


def rule_names(fired: int) -> tuple[str, ...]:
    """The names of the rules in a bit set, in cycle order."""
    return tuple(name for i, name in enumerate(RULE_NAMES) if fired >> i & 1)


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Failure:
    """A failure the cycle handled: Jason's error atom, its message and where it happened;
    ``dropped`` when no ``-!g`` plan could handle it and the intention was dropped.

    ``context`` names the plan when the error came from checking a plan's trigger or context
    for the event ``trigger``: that plan was not applicable (Jason logs the error and goes on),
    nothing was dropped."""

    __slots__ = ("context", "dropped", "kind", "location", "message", "trigger")

    def __init__(
        self,
        kind: str,
        message: str,
        location: str | None,
        trigger: str,
        dropped: bool,
        context: str | None = None,
    ) -> None:
        self.kind = kind
        self.message = message
        self.location = location
        self.trigger = trigger
        self.dropped = dropped
        self.context = context

    def __repr__(self) -> str:
        where = f" at {self.location}" if self.location else ""
        return f"Failure({self.kind}{where}: {self.message})"


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Transition:
    """What one reasoning cycle did, for the runner, the traces and the property atoms."""

    __slots__ = (
        "actions",
        "added",
        "event",
        "failures",
        "fired",
        "formula",
        "intention",
        "outputs",
        "plan",
        "removed",
        "sent",
        "stop",
    )

    def __init__(
        self,
        fired: int,
        event: Event | None,
        plan: CompiledPlan | None,
        intention: int | None,
        formula: Any,
        actions: tuple[Struct, ...],
        added: tuple[Struct, ...],
        removed: tuple[Struct, ...],
        sent: tuple[Message, ...],
        outputs: tuple[str, ...],
        failures: tuple[Failure, ...],
        stop: bool,
    ) -> None:
        self.fired = fired
        self.event = event
        self.plan = plan
        self.intention = intention
        self.formula = formula
        self.actions = actions
        self.added = added
        self.removed = removed
        self.sent = sent
        self.outputs = outputs
        self.failures = failures
        self.stop = stop

    @property
    def rules(self) -> tuple[str, ...]:
        """The rules fired, by name, in cycle order."""
        return rule_names(self.fired)

    @property
    def trigger(self) -> Trigger | None:
        return self.event.trigger if self.event is not None else None

    def __repr__(self) -> str:
        return f"Transition({', '.join(self.rules)})"


class Step:
    """A reasoning cycle in progress: the state's fields (changed in place) and the record."""

    __slots__: ClassVar[tuple[str, ...]] = (
        "actions",
        "added",
        "beliefs",
        "clock",
        "config",
        "event",
        "events",
        "failures",
        "feedback",
        "fired",
        "formula",
        "heap",
        "intention",
        "mailbox",
        "msg_seq",
        "option",
        "outputs",
        "pending",
        "plans",
        "query",
        "removed",
        "rng",
        "running",
        "selected",
        "sent",
        "services",
        "sleeping",
        "stopped",
        "waiting",
    )

    config: AgentConfig
    plans: PlanLibrary
    beliefs: BeliefBase
    events: tuple[Event, ...]
    running: tuple[Intention, ...]
    pending: tuple[PendingAction, ...]
    waiting: tuple[Waiting, ...]
    mailbox: tuple[Message, ...]
    feedback: tuple[tuple[int, bool, str], ...]
    clock: int  # the agent's clock, in milliseconds
    rng: int  # the state of its random number generator
    msg_seq: int  # the number of the last message it sent
    stopped: bool  # it ran .stopMAS
    heap: PMap[int, Any]  # the objects of .set, .queue and .map
    sleeping: bool  # it announced +jag_sleeping, not yet +jag_awaking
    services: Any  # the run's directory facilitator, if it has one (not part of the state)
    # the record of the cycle: what was selected and run
    event: Event | None
    option: Option | None
    intention: int | None
    selected: Intention | None
    formula: Any
    fired: int
    actions: tuple[Struct, ...]
    added: tuple[Struct, ...]
    removed: tuple[Struct, ...]
    sent: tuple[Message, ...]
    outputs: tuple[str, ...]
    failures: tuple[Failure, ...]
    query: Query

    @staticmethod
    def start(state: AgentState, feedback: tuple[tuple[int, bool, str], ...] = ()) -> Step:
        """A working copy of ``state`` for one cycle (or, with :meth:`next_cycle`, several)."""

        s = Step()
        s.config = state.config
        s.plans = state.plans
        s.beliefs = state.beliefs
        s.events = state.events
        s.running = state.running
        s.pending = state.pending
        s.waiting = state.waiting
        s.mailbox = state.mailbox
        s.feedback = state.feedback + tuple(feedback) if feedback else state.feedback
        s.clock = state.clock
        s.rng = state.rng
        s.msg_seq = state.msg_seq
        s.stopped = state.stopped
        s.heap = state.heap
        s.sleeping = state.sleeping
        s.query = Query.of(state.beliefs, state.config)
        s.query.step = s
        s.fired = 0
        s.event = None
        s.option = None
        s.intention = None
        s.selected = None
        s.services = None
        s.formula = None
        s.actions = s.added = s.removed = s.sent = s.outputs = s.failures = ()
        return s

    def next_cycle(self, feedback: tuple[tuple[int, bool, str], ...] = ()) -> None:
        """Start recording another cycle on the same working copy (runs that need only the
        last state skip building one per cycle)."""
        if feedback:
            self.feedback += feedback
        self.fired = 0
        self.event = None
        self.option = None
        self.intention = None
        self.selected = None
        self.formula = None
        self.actions = self.added = self.removed = self.sent = self.outputs = self.failures = ()

    def clone(self) -> Step:
        """An independent copy, for exploring another choice."""
        c = Step()
        for name in Step.__slots__:
            v = getattr(self, name)
            setattr(c, name, v)

        c.query = Query.of(self.beliefs, self.config)
        c.query.step = c
        return c

    def release(self) -> None:
        """The step is done with: its cycle with its query (``query.step``) broken, so that
        both go when the last reference does, with the garbage collector paused or not."""
        self.query.step = None

    # ---- belief base, kept in step with the query ------------------------------------------

    def set_beliefs(self, bb: BeliefBase) -> None:
        self.beliefs = bb
        self.query.beliefs = bb

    # ---- identifiers -----------------------------------------------------------------------

    def live_intentions(self) -> list[Intention]:
        """Every intention in the queue, in an event, waiting for an action or set aside (not
        the one being run)."""
        out = list(self.running)
        out.extend(e.intention for e in self.events if e.intention is not None)
        out.extend(p.intention for p in self.pending)
        out.extend(w.intention for w in self.waiting)
        return out

    def free_intention_id(self) -> int:
        """The smallest number no live intention uses (so identifiers stay canonical)."""
        # the sets directly, not through live_intentions(): this runs for every new intention
        if not (self.running or self.events or self.pending or self.waiting or self.selected):
            return 0  # (an agent that reacts to one event at a time: a message, a percept)
        used = {i.iid for i in self.running}
        used.update(e.intention.iid for e in self.events if e.intention is not None)
        used.update(p.intention.iid for p in self.pending)
        used.update(w.intention.iid for w in self.waiting)
        if self.selected is not None:
            used.add(self.selected.iid)
        n = 0
        while n in used:
            n += 1
        return n

    def free_action_id(self) -> int:
        used = {p.aid for p in self.pending}
        n = 0
        while n in used:
            n += 1
        return n

    # ---- finishing -------------------------------------------------------------------------

    def state(self) -> AgentState:
        return AgentState(
            self.config,
            self.plans,
            self.beliefs,
            self.events,
            self.running,
            self.pending,
            self.waiting,
            self.mailbox,
            self.clock,
            self.rng,
            self.msg_seq,
            self.stopped,
            self.feedback,
            self.heap,
            self.sleeping,
        )

    def transition(self) -> Transition:
        return Transition(
            self.fired,
            self.event,
            self.option.plan if self.option is not None else None,
            self.intention,
            self.formula,
            self.actions,
            self.added,
            self.removed,
            self.sent,
            self.outputs,
            self.failures,
            self.stopped,
        )
