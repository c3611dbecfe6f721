"""The agent state: beliefs, plans and Jason's circumstance, all immutable and hashable.

The circumstance holds the events (each a trigger and the intention waiting on it, if any),
the running intentions (a queue: the scheduler takes from the front, round robin), the
intentions waiting for an action's feedback, for time (``.wait``), for an answer to a question
or for ``.resume``, and the mailbox. An intention is a stack of intended means; an intended
means is a plan in progress: the plan, the event that triggered it, the rest of its body and
the substitution so far.

Two states that differ only in the names the engine gave fresh variables are equal: fresh
variables are named canonically where they are created (see :mod:`agentbox.semantics.rules`).
Identifiers of intentions and pending actions are the smallest numbers not in use, so they are
canonical too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from mypy_extensions import mypyc_attr

from agentbox.lang.ast import Formula, Struct, Term, Trigger
from agentbox.lang.printer import format_term, print_trigger
from agentbox.semantics.beliefs import BeliefBase
from agentbox.semantics.pmap import PMap
from agentbox.semantics.terms import Subst

_EMPTY_HEAP: PMap[int, Any] = PMap()

if TYPE_CHECKING:
    from agentbox.semantics.program import AgentConfig, CompiledPlan, PlanLibrary

__all__ = [
    "IM",
    "AgentState",
    "Cont",
    "Event",
    "Frames",
    "Intention",
    "Message",
    "PendingAction",
    "Waiting",
]


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Cont:
    """The rest of a plan body: a formula, then what follows it (None at the end).

    Plan bodies are compiled into shared chains once; ``if``/``while``/``for`` put their
    branch in front of the rest without copying it.
    """

    __slots__ = ("_hash", "formula", "next")

    def __init__(self, formula: Formula | Any, next: Cont | None) -> None:
        self.formula = formula
        self.next = next
        self._hash: int | None = None

    @staticmethod
    def of(formulas: tuple[Any, ...], rest: Cont | None = None) -> Cont | None:
        c = rest
        for f in formulas[::-1]:  # not reversed(): a mypyc crash on tuple[Any, ...]
            c = Cont(f, c)
        return c

    def __iter__(self) -> Any:
        c: Cont | None = self
        while c is not None:
            yield c.formula
            c = c.next

    def __eq__(self, other: object) -> bool:
        a: Cont | None = self
        b = other
        while True:
            if a is b:
                return True
            if type(b) is not Cont or a is None:
                return False
            if a.formula != b.formula:
                return False
            a, b = a.next, b.next
            if a is None or b is None:
                return a is b

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash((self.formula, self.next))
        return h

    def __repr__(self) -> str:
        return f"Cont({list(self)!r})"


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class IM:
    """An intended means: ``plan`` adopted for the event ``trigger``, at ``body`` (the formulas
    still to run; None when done) under ``subst``.

    ``ret`` maps the variables that the caller's goal left unbound (named ``#1``, ``#2``... in
    the event) to terms of this IM; it differs from the identity only after tail-recursion
    optimisation replaced the IM the caller called.
    """

    __slots__ = ("_hash", "body", "calls", "plan", "ret", "subst", "trigger")

    def __init__(
        self,
        plan: CompiledPlan,
        trigger: Trigger,
        body: Cont | None,
        subst: Subst,
        ret: tuple[Term, ...] | None = None,
    ) -> None:
        self.plan = plan
        self.trigger = trigger
        self.body = body
        self.subst = subst
        self.ret = ret
        self._hash: int | None = None
        # the free variables of the current goal, instantiated, once known (a cache that
        # takes no part in equality: see ``kernel.call_names``)
        self.calls: tuple[str, ...] | None = None

    def with_body(self, body: Cont | None, subst: Subst | None = None) -> IM:
        return IM(self.plan, self.trigger, body, self.subst if subst is None else subst, self.ret)

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        return (
            type(other) is IM
            and _same_plan(self.plan, other.plan)
            and self.body == other.body
            and self.trigger == other.trigger
            and self.subst == other.subst
            and self.ret == other.ret
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash(
                (self.plan.index, self.trigger, self.body, frozenset(self.subst.items()), self.ret)
            )
        return h

    def __repr__(self) -> str:
        return f"IM({print_trigger(self.trigger)}, plan {self.plan.name})"


def _same_plan(a: CompiledPlan, b: CompiledPlan) -> bool:
    """The same plan, also when compiled twice (a program loaded again, a library rebuilt)."""
    return a is b or (a.index == b.index and a.source == b.source and a.plan == b.plan)


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Frames:
    """A persistent stack of intended means: ``im`` on top of ``below`` (None at the bottom).

    Pushing, popping and replacing the top share the rest of the stack, so each is O(1)
    whatever the depth (a plan recursing 100,000 deep without tail calls); ``size``, whether
    some plan in it is ``[atomic]``, and the hash are known per node, so that equality and
    hashing of intentions (the checker's states) cost what differs, not the depth.
    """

    __slots__ = ("_hash", "atomic", "below", "im", "size")

    def __init__(self, im: IM, below: Frames | None) -> None:
        self.im = im
        self.below = below
        if below is None:
            self.size = 1
            self.atomic: bool = im.plan.atomic
        else:
            self.size = below.size + 1
            self.atomic = below.atomic or im.plan.atomic
        self._hash: int | None = None

    @staticmethod
    def of(ims: tuple[IM, ...] | list[IM]) -> Frames | None:
        """The stack of ``ims`` (the last on top; None when empty)."""
        f: Frames | None = None
        for im in ims:
            f = Frames(im, f)
        return f

    def ims(self) -> tuple[IM, ...]:
        """The intended means from the bottom up."""
        out: list[IM] = []
        f: Frames | None = self
        while f is not None:
            out.append(f.im)
            f = f.below
        out.reverse()
        return tuple(out)

    def __eq__(self, other: object) -> bool:
        a: Frames | None = self
        b = other
        if type(b) is not Frames or b.size != self.size:
            return False
        while a is not b:
            if a is None or b is None:
                return False
            if a._hash is not None and b._hash is not None and a._hash != b._hash:
                return False
            if a.im != b.im:
                return False
            a, b = a.below, b.below
        return True

    def __hash__(self) -> int:
        h = self._hash
        if h is not None:
            return h
        # the nodes below without a hash yet, hashed from the bottom up (no recursion)
        todo: list[Frames] = []
        f: Frames | None = self
        while f is not None and f._hash is None:
            todo.append(f)
            f = f.below
        value: int = 0 if f is None or f._hash is None else f._hash
        for node in reversed(todo):
            value = node._hash = hash((value, node.im))
        return value


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Intention:
    """A stack of intended means (``ims[-1]`` on top), with a small identifying number.

    The stack is a persistent :class:`Frames` chain (``frames``; None when empty): push, pop
    and replacing the top are O(1); ``ims`` gives it as a tuple, from the bottom up.

    ``atomic``: some plan of the stack is ``[atomic]`` — or, with ``held``, the intention has
    just finished its atomic plans and keeps the atomic slot until it is next selected, as in
    Jason (Circumstance.AI is set when an atomic intention goes back to the queue, before ClrInt
    pops its finished plans, and emptied only when SelInt takes it).
    """

    __slots__ = ("_hash", "_ims", "atomic", "frames", "iid")

    def __init__(
        self, iid: int, ims: tuple[IM, ...], held: bool = False, atomic: bool | None = None
    ) -> None:
        self.iid = iid
        frames = self.frames = Frames.of(ims)
        self._ims: tuple[IM, ...] | None = ims if type(ims) is tuple else None
        if atomic is None:
            atomic = held or (frames is not None and frames.atomic)
        self.atomic = atomic
        self._hash: int | None = None

    @staticmethod
    def on(iid: int, frames: Frames | None, held: bool = False) -> Intention:
        """The intention ``iid`` with the stack ``frames`` (atomic when a plan in it is, or
        ``held``)."""
        i = Intention.__new__(Intention)
        i.iid = iid
        i.frames = frames
        i._ims = None
        i.atomic = held or (frames is not None and frames.atomic)
        i._hash = None
        return i

    @property
    def ims(self) -> tuple[IM, ...]:
        ims = self._ims
        if ims is None:
            f = self.frames
            ims = self._ims = f.ims() if f is not None else ()
        return ims

    @property
    def depth(self) -> int:
        """How many intended means the stack holds."""
        f = self.frames
        return f.size if f is not None else 0

    @property
    def top(self) -> IM:
        f = self.frames
        assert f is not None, "an empty intention has no top"
        return f.im

    def replace_top(self, im: IM) -> Intention:
        f = self.frames
        assert f is not None, "an empty intention has no top"
        return Intention.on(self.iid, Frames(im, f.below))

    def push(self, im: IM) -> Intention:
        return Intention.on(self.iid, Frames(im, self.frames))

    def __eq__(self, other: object) -> bool:
        return self is other or (
            type(other) is Intention
            and self.iid == other.iid
            and self.atomic == other.atomic
            and (self.frames == other.frames if self.frames is not None else other.frames is None)
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash((self.iid, self.frames))
        return h

    def __repr__(self) -> str:
        return f"Intention({self.iid}, {list(self.ims)!r})"


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Event:
    """A triggering event and the intention waiting on it (None for an external event)."""

    __slots__ = ("_hash", "intention", "trigger")

    def __init__(self, trigger: Trigger, intention: Intention | None = None) -> None:
        self.trigger = trigger
        self.intention = intention
        self._hash: int | None = None

    def __eq__(self, other: object) -> bool:
        return self is other or (
            type(other) is Event
            and self.trigger == other.trigger
            and self.intention == other.intention
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash((self.trigger, self.intention))
        return h

    def __repr__(self) -> str:
        where = "" if self.intention is None else f" in intention {self.intention.iid}"
        return f"Event({print_trigger(self.trigger)}{where})"


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class PendingAction:
    """An action sent to the environment; ``intention`` waits for its feedback."""

    __slots__ = ("action", "aid", "intention")

    def __init__(self, aid: int, action: Struct, intention: Intention) -> None:
        self.aid = aid
        self.action = action
        self.intention = intention

    def _key(self) -> tuple[object, ...]:
        return (self.aid, self.action, self.intention)

    def __eq__(self, other: object) -> bool:
        return type(other) is PendingAction and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Waiting:
    """An intention set aside: ``reason`` is ``wait`` (until the clock reaches ``until``),
    ``answer`` (to the question ``key``), ``suspended`` (until ``.resume``)."""

    __slots__ = ("intention", "key", "reason", "until")

    def __init__(self, intention: Intention, reason: str, until: int = 0, key: Any = None) -> None:
        self.intention = intention
        self.reason = reason
        self.until = until
        self.key = key

    def _key(self) -> tuple[object, ...]:
        return (self.intention, self.reason, self.until, self.key)

    def __eq__(self, other: object) -> bool:
        return type(other) is Waiting and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class Message:
    """A message between agents: ``ilf`` is the performative (tell, achieve, askOne...)."""

    __slots__ = ("content", "ilf", "in_reply_to", "msg_id", "receiver", "sender")

    def __init__(
        self,
        sender: str,
        receiver: str,
        ilf: str,
        content: Term,
        msg_id: str,
        in_reply_to: str | None = None,
    ) -> None:
        self.sender = sender
        self.receiver = receiver
        self.ilf = ilf
        self.content = content
        self.msg_id = msg_id
        self.in_reply_to = in_reply_to

    def _key(self) -> tuple[object, ...]:
        return (self.sender, self.receiver, self.ilf, self.content, self.msg_id, self.in_reply_to)

    def __eq__(self, other: object) -> bool:
        return type(other) is Message and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return f"Message({self.sender} -> {self.receiver}: {self.ilf} {format_term(self.content)})"


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class AgentState:
    """One agent's complete state at the start of a reasoning cycle.

    ``config`` (the agent's name, functions, internal actions, settings) never changes and
    takes no part in equality; everything else does, except ``seq`` counters that only keep
    fresh numbers fresh.
    """

    __slots__ = (
        "_hash",
        "beliefs",
        "clock",
        "config",
        "events",
        "feedback",
        "heap",
        "mailbox",
        "msg_seq",
        "pending",
        "plans",
        "rng",
        "running",
        "sleeping",
        "stopped",
        "waiting",
    )

    def __init__(
        self,
        config: AgentConfig,
        plans: PlanLibrary,
        beliefs: BeliefBase,
        events: tuple[Event, ...] = (),
        running: tuple[Intention, ...] = (),
        pending: tuple[PendingAction, ...] = (),
        waiting: tuple[Waiting, ...] = (),
        mailbox: tuple[Message, ...] = (),
        clock: int = 0,
        rng: int = 0,
        msg_seq: int = 0,
        stopped: bool = False,
        feedback: tuple[tuple[int, bool, str], ...] = (),
        heap: Any = None,
        sleeping: bool = False,
    ) -> None:
        self.config = config
        self.plans = plans
        self.beliefs = beliefs
        self.events = events
        self.running = running
        self.pending = pending
        self.waiting = waiting
        self.mailbox = mailbox
        self.clock = clock
        self.rng = rng
        self.msg_seq = msg_seq
        self.stopped = stopped
        # action results (action id, success, reason) not yet taken by ProcAct
        self.feedback = feedback
        # objects of .set/.queue/.map, by number (Jason's are mutable Java objects)
        self.heap = heap if heap is not None else _EMPTY_HEAP
        # it announced +jag_sleeping and not yet +jag_awaking (Jason's sleepingEvt)
        self.sleeping = sleeping
        self._hash: int | None = None

    def replace(self, **changes: Any) -> AgentState:
        """A copy with some fields changed."""
        fields: dict[str, Any] = {
            "config": self.config,
            "plans": self.plans,
            "beliefs": self.beliefs,
            "events": self.events,
            "running": self.running,
            "pending": self.pending,
            "waiting": self.waiting,
            "mailbox": self.mailbox,
            "clock": self.clock,
            "rng": self.rng,
            "msg_seq": self.msg_seq,
            "stopped": self.stopped,
            "feedback": self.feedback,
            "heap": self.heap,
            "sleeping": self.sleeping,
        }
        fields.update(changes)
        return AgentState(**fields)

    @property
    def name(self) -> str:
        return self.config.name

    def intentions(self) -> tuple[Intention, ...]:
        """Every intention: running, in events, waiting for feedback, time or answers."""
        out = list(self.running)
        out.extend(e.intention for e in self.events if e.intention is not None)
        out.extend(p.intention for p in self.pending)
        out.extend(w.intention for w in self.waiting)
        return tuple(out)

    def idle(self) -> bool:
        """Nothing to do now or later: no events, intentions, pending actions or messages (and,
        for an agent with plans for ``+jag_sleeping``, it has announced that it sleeps)."""
        return not (
            self.events
            or self.running
            or self.pending
            or self.waiting
            or self.mailbox
            or self.feedback
            or (self.plans.jag and not self.sleeping)
        )

    def _key(self) -> tuple[object, ...]:
        return (
            self.beliefs,
            self.events,
            self.running,
            self.pending,
            self.waiting,
            self.mailbox,
            self.plans,
            self.clock,
            self.rng,
            self.stopped,
            self.feedback,
            self.heap,
            self.sleeping,
        )

    def __eq__(self, other: object) -> bool:
        return self is other or (type(other) is AgentState and self._key() == other._key())

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash(self._key())
        return h

    def __repr__(self) -> str:
        return (
            f"AgentState({self.name}: {len(self.events)} events, {len(self.running)} running, "
            f"{len(self.pending)} pending, {len(self.waiting)} waiting)"
        )
