"""The parts of an agent made from its program: compiled plans, the plan library, the
configuration, and the clauses and goals that start it (:mod:`agentbox.semantics.loader` puts
them together with the standard library).

Initial beliefs are added as Jason adds them — each makes a ``+b`` event, beliefs with free
variables become rules, annotations default to ``source(self)`` — then the initial goals become
``+!g`` events in source order. (Jason adds the initial beliefs in reverse order so that the
belief base ends up in source order; their events therefore come in reverse source order too,
and so they do here.)
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any

from mypy_extensions import mypyc_attr

from agentbox.lang.ast import (
    CodeTerm,
    Plan,
    Rule,
    String,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    atom,
)
from agentbox.lang.errors import display_path
from agentbox.lang.order import sorted_annots
from agentbox.semantics.beliefs import SOURCE_SELF, BeliefBase, has_source
from agentbox.semantics.code import code_terms
from agentbox.semantics.compile import compile_context, compile_match
from agentbox.semantics.literals import event_literal
from agentbox.semantics.logic import DEFAULT_MAX_DEPTH
from agentbox.semantics.state import Cont, Event
from agentbox.semantics.terms import free_vars, resolve

if TYPE_CHECKING:
    from agentbox.semantics.logic import Query

__all__ = [
    "AgentConfig",
    "CompiledPlan",
    "LoadError",
    "PlanLibrary",
    "compile_plan",
    "labelled_plan",
]


class LoadError(Exception):
    """A program that parses but cannot be loaded (e.g. a bad directive), with its location."""


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class CompiledPlan:
    """A plan ready for the interpreter: its trigger split for indexing, its body as a shared
    continuation chain, its variables and flags precomputed."""

    __slots__ = (
        "all_unifs",
        "arity",
        "atomic",
        "body",
        "context",
        "functor",
        "index",
        "is_default",
        "label",
        "literal",
        "match",
        "name",
        "op",
        "plan",
        "source",
        "test",
        "ttype",
        "var_names",
    )

    def __init__(self, plan: Plan, index: int, source: str | None = None) -> None:
        self.plan = plan
        self.index = index
        t = plan.trigger
        self.op = t.op
        self.ttype = t.type
        self.literal = t.literal
        lit = t.literal
        self.functor = lit.functor if isinstance(lit, Struct) else None
        self.arity = len(lit.args) if isinstance(lit, Struct) else None
        self.context = plan.context
        self.is_default = plan.context is None or plan.context == atom("true")
        # compiled for speed: trigger matching from an empty substitution, the context's first answer
        self.match = compile_match(lit)
        self.test = compile_context(None if plan.context == atom("true") else plan.context)
        self.body = Cont.of(plan.body)
        annot_names = {a.functor for a in plan.annots if isinstance(a, Struct)}
        self.atomic = "atomic" in annot_names
        self.all_unifs = "all_unifs" in annot_names
        self.label = plan.label if isinstance(plan.label, str) else None
        self.name = self.label or f"p{index}"
        self.source = source if source is not None else (plan.loc.file if plan.loc else None)
        names = free_vars(lit)
        if plan.context is not None:
            free_vars(plan.context, None, names)

        for term in code_terms(CodeTerm(plan.body)):
            free_vars(term, None, names)
        self.var_names = frozenset(names)

    @property
    def location(self) -> str:
        loc = self.plan.loc
        return f"{display_path(loc.file)}:{loc.line}" if loc else "?"

    def __repr__(self) -> str:
        return f"CompiledPlan({self.name} at {self.location})"


_TRUE = atom("true")
Key = tuple[TriggerOp, TriggerType, str, int]

#: Plans every agent has after its own, as Jason loads its ``kqmlPlans.asl`` at the end of each
#: agent's plan library: relevant to events (``candidates``) but not listed in ``plans``.
#: Filled by :mod:`agentbox.semantics.kqml`.
DEFAULT_PLANS: dict[Key, tuple[CompiledPlan, ...]] = {}
#: the plan index of the first default plan (they come after any agent's own)
DEFAULT_PLANS_FROM = 1 << 40


JAG_SLEEPING = atom("jag_sleeping")
JAG_AWAKING = atom("jag_awaking")
_JAG = frozenset({"jag_sleeping", "jag_awaking", "jag_shutting_down"})


def _is_jag(t: Trigger) -> bool:
    lit = t.literal
    return (
        t.op is TriggerOp.ADD
        and t.type is TriggerType.BELIEF
        and type(lit) is Struct
        and lit.functor in _JAG
        and lit.is_atom
    )


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class PlanLibrary:
    """The plans of an agent, in order, indexed by trigger kind, functor and arity.

    Plans whose trigger literal is a variable (``-!G``) are relevant to every event of their
    kind and are merged into each lookup in plan order.
    """

    __slots__ = ("_cache", "_hash", "_index", "_own", "_wild", "jag", "meta", "plans")

    def __init__(self, plans: tuple[CompiledPlan, ...]) -> None:
        self.plans = plans
        # some plan is for +jag_sleeping, +jag_awaking or +jag_shutting_down: the agent then
        # announces when it falls asleep and wakes (Jason's PlanLibrary.hasJagPlans)
        self.jag = any(_is_jag(p.plan.trigger) for p in plans)
        # some plan handles goal meta events (``^!g``): without one, posting them is skipped
        self.meta = any(p.op is TriggerOp.GOAL_STATE for p in plans) or any(
            k[0] is TriggerOp.GOAL_STATE for k in DEFAULT_PLANS
        )
        index: dict[Key, list[CompiledPlan]] = {}
        wild: dict[tuple[TriggerOp, TriggerType], list[CompiledPlan]] = {}
        for p in plans:
            if p.functor is None:
                wild.setdefault((p.op, p.ttype), []).append(p)
            else:
                index.setdefault((p.op, p.ttype, p.functor, p.arity), []).append(p)  # type: ignore[arg-type]
        self._index = {k: tuple(v) for k, v in index.items()}
        self._wild = {k: tuple(v) for k, v in wild.items()}
        self._cache: dict[Key, tuple[CompiledPlan, ...]] = {}
        self._own: dict[Key, bool] = {}
        self._hash: int | None = None

    @staticmethod
    def of(plans: Iterable[Plan]) -> PlanLibrary:
        return PlanLibrary(tuple(CompiledPlan(p, i) for i, p in enumerate(plans)))

    def candidates(
        self, op: TriggerOp, ttype: TriggerType, literal: Term
    ) -> tuple[CompiledPlan, ...]:
        """The plans whose trigger could match an event (same kind, functor and arity)."""
        if type(literal) is not Struct:
            return self.plans_of_kind(op, ttype)
        key = (op, ttype, literal.functor, len(literal.args))
        found = self._cache.get(key)
        if found is None:
            specific = self._index.get(key, ())
            wild = self._wild.get((op, ttype), ())
            if not wild:
                found = specific
            elif not specific:
                found = wild
            else:
                found = tuple(sorted((*specific, *wild), key=lambda p: p.index))
            defaults = DEFAULT_PLANS.get(key)
            if defaults is not None:
                found = (*found, *defaults)
            self._cache[key] = found
        return found

    def plans_of_kind(self, op: TriggerOp, ttype: TriggerType) -> tuple[CompiledPlan, ...]:
        return tuple(p for p in self.plans if p.op is op and p.ttype is ttype)

    def has_candidate(self, op: TriggerOp, ttype: TriggerType, literal: Term) -> bool:
        return bool(self.candidates(op, ttype, literal))

    def has_own_candidate(self, op: TriggerOp, ttype: TriggerType, literal: Struct) -> bool:
        """Some plan of the agent's own, not a default one (``DEFAULT_PLANS``), could match
        the event (known once per kind, functor and arity)."""
        key = (op, ttype, literal.functor, len(literal.args))
        own = self._own.get(key)
        if own is None:
            own = self._own[key] = any(
                p.index < DEFAULT_PLANS_FROM for p in self.candidates(op, ttype, literal)
            )
        return own

    def add(self, plan: Plan, at_end: bool = True) -> PlanLibrary:
        """The library with ``plan`` added (at the end, or in front)."""
        existing = [p.plan for p in self.plans]
        plans = [*existing, plan] if at_end else [plan, *existing]
        return PlanLibrary.of(plans)

    def remove(self, label: str) -> PlanLibrary:
        """The library without the plan labelled ``label`` (unchanged when there is none)."""
        kept = [p.plan for p in self.plans if p.label != label]
        if len(kept) == len(self.plans):
            return self
        return PlanLibrary.of(kept)

    def by_label(self, label: str) -> CompiledPlan | None:
        return next((p for p in self.plans if p.label == label), None)

    def __eq__(self, other: object) -> bool:
        return self is other or (
            isinstance(other, PlanLibrary)
            and [p.plan for p in self.plans] == [p.plan for p in other.plans]
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash(tuple(p.plan for p in self.plans))
        return h

    def __len__(self) -> int:
        return len(self.plans)


@mypyc_attr(serializable=True)  # compiled: pickle makes it without calling __init__
class AgentConfig:
    """What does not change while an agent runs: its name, the internal actions and functions
    it can call, the interpreter's settings and, when the agent runs in a system that knows
    them, the names of the agents it can send messages to (``agents``; None: not known, any
    name is accepted). ``max_depth`` bounds the rule calls nested in one query: deeper, the
    query fails with a ``recursion_limit`` error naming the rule. ``urls``: the name Jason
    gives each source file of the agent (``file:./src/a.asl`` for ``src/a.asl`` read from a
    project, as its ``SourcePath.fixPath``), for ``code_src`` annotations (:meth:`src`); a
    file not in it is named as read."""

    __slots__ = (
        "agents",
        "body_actions",
        "functions",
        "max_depth",
        "name",
        "query_actions",
        "source",
        "tick",
        "urls",
        "warnings",
    )

    def __init__(
        self,
        name: str,
        body_actions: dict[str, Any],
        query_actions: dict[str, Any],
        functions: dict[tuple[str, int], Callable[..., Term]],
        source: str | None = None,
        max_depth: int = DEFAULT_MAX_DEPTH,
        tick: int = 1,
        warnings: tuple[str, ...] = (),
        agents: frozenset[str] | None = None,
        urls: dict[str, str] | None = None,
    ) -> None:
        self.name = name
        self.body_actions = body_actions
        self.query_actions = query_actions
        self.functions = functions
        self.source = source
        self.max_depth = max_depth
        self.tick = tick
        self.warnings = warnings
        self.agents = agents
        self.urls = urls or {}

    def src(self, file: str) -> str:
        """The name of the source file ``file`` in ``code_src`` annotations."""
        return self.urls.get(file, file)

    def with_agents(self, agents: Iterable[str] | None) -> AgentConfig:
        """A copy knowing the names of the agents of its system (None: not known)."""
        return AgentConfig(
            self.name,
            self.body_actions,
            self.query_actions,
            self.functions,
            self.source,
            self.max_depth,
            self.tick,
            self.warnings,
            frozenset(agents) if agents is not None else None,  # a frozenset is kept as it is
            self.urls,
        )


def compile_plan(plan: Plan, index: int) -> CompiledPlan:
    return CompiledPlan(plan, index)


def labelled_plan(plan: Plan) -> Plan:
    """A plan from a source file as Jason's PlanLibrary.add keeps it: its label annotated
    ``source(self)`` (unless it names a source) and ``url("file.asl")``, the file it was read
    from (``@greet[kind(hello),source(self),url("a.asl")]``). Plans without a label are left
    as they are (Jason names them ``p__1``, ``p__2``... with these annotations; see
    docs/semantics.md)."""
    if plan.label is None:
        return plan
    annots = list(plan.annots)
    if not any(type(a) is Struct and a.functor == "source" and len(a.args) == 1 for a in annots):
        annots.append(SOURCE_SELF)
    file = plan.loc.file if plan.loc is not None else ""
    if (
        file
        and not file.startswith("<")
        and not any(type(a) is Struct and a.functor == "url" for a in annots)
    ):
        annots.append(Struct("url", (String(file),)))
    new = sorted_annots(annots)
    if new == plan.annots:
        return plan
    return Plan(
        plan.trigger,
        plan.context,
        plan.body,
        plan.label,
        new,
        plan.goal_condition,
        plan.subplans,
        plan.loc,
    )


def add_clauses(
    bb: BeliefBase, clauses: Sequence[Struct | Rule], goals: Sequence[Struct], q: Query
) -> tuple[BeliefBase, list[Event]]:
    """``bb`` with a program's facts and rules, and the events they and its goals make.

    Jason's order: the facts and rules (in source order) are added in reverse, each in
    front, so the base ends in source order and their events come reversed; then a ``+!g``
    per goal, in order."""
    events: list[Event] = []
    for clause in reversed(clauses):
        if isinstance(clause, Rule):
            head = (
                clause.head
                if has_source(clause.head)
                else clause.head.with_annots(sorted_annots((*clause.head.annots, SOURCE_SELF)))
            )
            bb = bb.add_rule(Rule(head, clause.body, clause.loc), at_end=False)
            continue
        lit = (
            clause
            if has_source(clause)
            else clause.with_annots(sorted_annots((*clause.annots, SOURCE_SELF)))
        )
        if not lit.ground:
            bb = bb.add_rule(Rule(lit, _TRUE, lit.loc), at_end=False)
            continue
        bb, added = bb.add(resolve(lit, {}, q))  # type: ignore[arg-type]
        if added is not None:
            events.append(Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, added)))
    for goal in goals:
        lit = event_literal(goal, {}, q)
        events.append(Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit)))
    return bb, events
