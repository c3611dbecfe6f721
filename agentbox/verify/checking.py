"""Checking a property of a model's agent in one of its scenarios."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from agentbox.lang.ast import Struct
from agentbox.runtime.models import Model
from agentbox.semantics.selection import Selection
from agentbox.verify.atoms import argument, did_you_mean, features
from agentbox.verify.mentions import literal_of, mentioned, signature
from agentbox.verify.properties import Property
from agentbox.verify.system import AgentSystem, State
from agentbox.verify.vacuity import AtomWatch, vacuity
from agentbox.verify.world import CheckingModel, WorldChecking
from checker import Fairness, Result, UnknownAtom, check, parse
from checker.ltl.syntax import Formula, Next, children
from checker.ltl.syntax import atoms as formula_atoms
from checker.parallel import Distribution
from checker.store import StoreKind
from checker.trace import Step as TraceStep
from checker.trace import Trace
from checker.walks import random_walks as walk

__all__ = [
    "GrowthWatch",
    "NameCheck",
    "Verification",
    "build_system",
    "check_names",
    "check_property",
    "checking_model",
]

# With every schedule explored, liveness needs the scheduler to be fair: each intention that
# can run all along eventually runs. Intention numbers are the smallest free ones, so a few
# constraints cover every intention an agent holds at once.
SCHEDULER_FAIRNESS = tuple(Fairness("weak", f"* run:{n}") for n in range(12))


@dataclass
class Verification:
    """A property, the system it was checked on and the checker's result."""

    property: Property
    system: AgentSystem
    result: Result
    fairness: tuple[Fairness, ...]
    warnings: tuple[str, ...] = ()
    vacuous: str | None = None  # why it holds vacuously (see agentbox.verify.vacuity)
    reduced: bool = False  # stutter steps were merged (see AgentSystem.reduce)


# A size of the agent's states that keeps reaching new maxima is taken for unbounded growth
# (the state space may be infinite) once it passes GROWTH times, and MORE more than, the
# largest seen in the first EARLY states expanded: an intention stack's depth, the number of
# pending events (percepts raise many at first), the number of beliefs.
EARLY = 16
SAMPLE = 8  # after the first EARLY states, one in SAMPLE is measured
GROWTH = 4
MORE = {"stack": 48, "events": 200, "beliefs": 200}
HINTS = {
    "stack": "e.g. a retry plan `-!g <- ...; !g.` not in tail position",
    "events": "e.g. events raised faster than the agent handles them",
    "beliefs": "e.g. `+b(N)` adding a belief where `-+b(N)` would replace it",
}


class GrowthWatch:
    """The agent's system as the checker sees it, measuring each state it expands: when the
    deepest intention stack, the number of events or of beliefs keeps reaching new maxima
    far past those of the first states, it warns once (per measure) that the state space may
    be infinite. The checker knows nothing of agents: this is where the bridge looks at them.
    """

    def __init__(self, system: AgentSystem, warn: Callable[[str], None]) -> None:
        self.system = system
        self.warn = warn
        self.warnings: list[str] = []
        self.initial_states = system.initial_states
        self.evaluator = system.evaluator
        self.describe = system.describe
        self._successors = system.successors
        self.expanded = 0
        self.record = {"stack": 0, "events": 0, "beliefs": 0}  # the largest seen so far
        self.bound: dict[str, int] = {}  # set after EARLY states
        self._warned: set[str] = set()

    def successors(self, state: State) -> list[tuple[str, State]]:
        n = self.expanded = self.expanded + 1
        if n > EARLY and n % SAMPLE:  # growth shows as well in a sample of the states
            return self._successors(state)
        agent = state.agent
        record = self.record
        depth = max((len(i.ims) for i in agent.intentions()), default=0)
        if depth > record["stack"]:
            self._new_record("stack", depth)
        events = len(agent.events)
        if events > record["events"]:
            self._new_record("events", events)
        beliefs = len(agent.beliefs)
        if beliefs > record["beliefs"]:
            self._new_record("beliefs", beliefs)
        if self.expanded == EARLY:
            self.bound = {k: max(GROWTH * v, v + MORE[k]) for k, v in record.items()}
        return self._successors(state)

    def _new_record(self, kind: str, value: int) -> None:
        self.record[kind] = value
        bound = self.bound.get(kind)
        if bound is None or value < bound or kind in self._warned:
            return
        self._warned.add(kind)
        at = f"at state {self.expanded:,}"
        what = {
            "stack": f"the agent's intention stack grows without bound (depth {value} {at})",
            "events": f"the agent's pending events grow without bound ({value} {at})",
            "beliefs": f"the agent's beliefs grow without bound ({value} {at})",
        }[kind]
        message = f"warning: {what}: the state space may be infinite ({HINTS[kind]})"
        self.warnings.append(message)
        self.warn(message)


def checking_model(model: Model, scenario: Any) -> CheckingModel:
    """The model's checking face for a scenario, derived from its world model."""
    return WorldChecking(model.world, scenario)


def build_system(
    model: Model,
    scenario: Any,
    *,
    selection: Selection | None = None,
    intentions_any: bool = False,
    record: set[str] | None = None,
) -> AgentSystem:
    """The agent of ``model`` told what ``scenario`` says, in the model's checking face."""
    agent = model.agent(scenario, selection)
    return AgentSystem(
        agent.state,
        checking_model(model, scenario),
        agent.selection,
        intentions_any=intentions_any,
        record=record or set(),
    )


@dataclass(frozen=True)
class Prepared:
    """What a search of one property explores: the agent system (reduced when sound), the
    formula and fairness it is checked against, and the watches around the system."""

    system: AgentSystem
    formula: Formula
    fairness: tuple[Fairness, ...]
    reduced: bool
    watch: GrowthWatch
    seen: AtomWatch


def prepare(
    model: Model,
    scenario: Any,
    prop: Property,
    *,
    selection: Selection | None = None,
    intentions_any: bool = False,
    reduction: bool = False,
    warn: Callable[[str], None] | None = None,
) -> Prepared:
    """The system ``check_property`` searches for ``prop`` (also rebuilt as such in each
    cluster worker, so that every process explores the same states)."""
    formula = parse(prop.expanded())
    atoms = formula_atoms(formula)
    system = build_system(
        model,
        scenario,
        selection=selection,
        intentions_any=intentions_any,
        record=features(sorted(atoms)),
    )
    fairness = tuple(prop.fairness) + (SCHEDULER_FAIRNESS if intentions_any else ())
    reduced = reduction and reducible(formula, fairness)
    if reduced:
        system.reduce(atoms)
    watch = GrowthWatch(system, warn or (lambda _message: None))
    return Prepared(system, formula, fairness, reduced, watch, AtomWatch(watch, atoms))


def check_property(
    model: Model,
    scenario: Any,
    prop: Property,
    *,
    selection: Selection | None = None,
    intentions_any: bool = False,
    max_states: int | None = None,
    time_limit: float | None = None,
    memory_limit_mb: float | None = None,
    progress: bool | Callable[..., None] = False,
    warn: Callable[[str], None] | None = None,
    store: StoreKind = "full",
    reduction: bool = False,
    distribution: Distribution | None = None,
    random_walks: int | None = None,
    walk_depth: int = 100,
    seed: int = 0,
) -> Verification:
    """Check ``prop`` on every behaviour the scenario's checking face allows; ``warn`` hears
    at once of a state space that seems to grow without bound (see :class:`GrowthWatch`)."""
    prepared = prepare(
        model,
        scenario,
        prop,
        selection=selection,
        intentions_any=intentions_any,
        reduction=reduction,
        warn=warn,
    )
    system, formula, fairness, reduced = (
        prepared.system,
        prepared.formula,
        prepared.fairness,
        prepared.reduced,
    )
    if store == "fingerprint":
        system.compact()
    watch, seen = prepared.watch, prepared.seen
    if random_walks is not None:  # too big to explore: simulate (incomplete unless violated)
        result = walk(
            seen,
            formula,
            walks=random_walks,
            depth=walk_depth,
            seed=seed,
            fairness=fairness,
            time_limit=time_limit,
        )
        if reduced and result.trace is not None:
            result = replace(result, trace=unreduced_trace(system, result.trace))
        return Verification(prop, system, result, fairness, tuple(watch.warnings), None, reduced)
    result = check(
        seen,
        ltl=formula,
        fairness=fairness,
        max_states=max_states,
        time_limit=time_limit,
        memory_limit_mb=memory_limit_mb,
        progress=progress,
        store=store,
        distribution=distribution,
    )
    if reduced and result.trace is not None:
        result = replace(result, trace=unreduced_trace(system, result.trace))
    return Verification(
        prop,
        system,
        result,
        fairness,
        tuple(watch.warnings),
        vacuity(formula, seen, result),
        reduced,
    )


def reducible(formula: Formula, fairness: Sequence[Fairness]) -> bool:
    """Whether stutter steps may be merged when checking ``formula`` (see
    :meth:`AgentSystem.reduce`): it has no X (so it cannot count steps), and no fairness
    constraint names the labels of the steps that merging would hide."""
    if fairness:
        return False
    stack = [formula]
    while stack:
        f = stack.pop()
        if isinstance(f, Next):
            return False
        stack.extend(children(f))
    return True


def unreduced_trace(system: AgentSystem, trace: Trace) -> Trace:
    """A counterexample of the reduced system with its merged stutter steps put back, so that
    each step is one round (as ``explain`` and replays expect)."""
    steps = [trace.steps[0]]
    loop_start = 0 if trace.loop_start == 0 else None
    for i in range(1, len(trace.steps)):
        if i == trace.loop_start:
            loop_start = len(steps)
        steps.extend(_hops(system, trace.steps[i - 1], trace.steps[i]))
    loop_label = trace.loop_label
    if trace.loop_start is not None:
        back = _hops(system, trace.steps[-1], trace.steps[trace.loop_start])
        steps.extend(back[:-1])
        loop_label = back[-1].label
    return Trace(tuple(steps), loop_start, loop_label)


def _hops(system: AgentSystem, before: TraceStep, after: TraceStep) -> list[TraceStep]:
    hops = system.unreduced(before.state, after.state)
    out = [TraceStep(lb, t, system.describe(t), before.atoms) for lb, t in hops[:-1]]
    out.append(replace(after, label=hops[-1][0]))
    return out


@dataclass(frozen=True)
class NameCheck:
    """What the names of a command's properties say, before any search: the first property
    with an atom that names nothing (and its error), and warnings for the others' doubtful
    names (:func:`check_names`)."""

    unknown: tuple[Property, Exception] | None
    warnings: tuple[str, ...]


def check_names(
    model: Model,
    scenario: Any,
    props: list[Property],
    *,
    selection: Selection | None = None,
) -> NameCheck:
    """The names of ``props`` against the agent and the model, before any search starts.

    An atom that names nothing in the agent or the model (a misspelt category, plan label or
    proposition) is an error: it is never true and would make the property hold vacuously.
    An atom testing a belief, goal, event or action named nowhere in the agent's program,
    its model's declared percepts, or the percepts and messages of the model's first rounds
    (``believes(colision)``) gets a warning: most likely a misspelling, though a message of
    another agent could still bring the name."""
    formulas = [(p, sorted(formula_atoms(parse(p.expanded())))) for p in props]
    every = sorted({a for _, atoms in formulas for a in atoms})
    system = build_system(model, scenario, selection=selection, record=features(every))
    for prop, atoms in formulas:
        for atom in atoms:
            try:
                system.evaluator(atom)
            except UnknownAtom as e:
                return NameCheck((prop, e), ())
    known = _names_given(system, getattr(model.world, "percept_signatures", ()))
    functors = sorted({f for f, _ in known})
    world_atoms = {p.split("(")[0] for p in system.model.propositions()}
    warnings = []
    for prop, atoms in formulas:
        for atom in atoms:
            literal = literal_of(argument(atom))
            if literal is None or signature(literal) in known:
                continue
            sig = f"{literal.functor}/{len(literal.args)}"
            if literal.functor in world_atoms:
                test = atom.split("(")[0]
                hint = f" ({literal.functor} is an atom of the world: test it without {test})"
            else:
                hint = did_you_mean(literal.functor, functors)
            warnings.append(
                f"warning: {prop.name}: {atom}: nothing in the agent's program or its world "
                f"names {sig}{hint}, so the atom may never be true"
            )
    return NameCheck(None, tuple(warnings))


WORLD_ROUNDS = 3  # rounds of the model's outcomes whose percepts and messages are read
WORLD_WIDTH = 64  # worlds of each of those rounds read at most


def _names_given(system: AgentSystem, declared: Sequence[str]) -> set[tuple[str, int]]:
    """The signatures the agent's program names, with those its world gives in its first
    rounds and those the model declares."""
    agent = system.start.agent
    world: list[Any] = []
    frontier = [system.start.world]
    for _ in range(WORLD_ROUNDS):
        for w in frontier:
            world.extend(system.model.percepts(w, agent.name))
            world.extend(m.content for m in system.model.messages(w, agent.name))
        frontier = [w for f in frontier for _, w in system.model.outcomes(f)][:WORLD_WIDTH]
    return mentioned(agent, [t for t in world if isinstance(t, Struct)], declared)
