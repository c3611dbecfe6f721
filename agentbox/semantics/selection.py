"""Selection functions: which event, which applicable plan, which intention.

- :class:`JasonSelection`: Jason's defaults — the first event, the first applicable plan in
  plan-library order, the first intention of the queue (round robin).
- :class:`PrioritySelection`: the *Agent in a Box* behaviour prioritisation (paper §4.2):
  events by behaviour category (safety > health > map > mission > navigation > movement),
  plans preferring one with a context over a default plan.
- :class:`AllChoices`: every choice the nondeterministic semantics allows, for the checker;
  it wraps one of the above and widens the choices you ask for.

A selection returns a list of choices; the deterministic ones return exactly one.

Categories are beliefs naming triggers: ``safety(pedestrian)`` says events on ``pedestrian``
are safety behaviour. agentbox reads them as the paper intends: only one-argument category
beliefs count, and their argument names the event's functor (``safety(pedestrian)``) or is a
trigger term matching the event precisely (``safety({+pedestrian(blocking)})``). The authors'
code (savi_ros_bdi, ``SaviAgentBrain.java``) matched any belief named like a category by any
argument equal to the functor, so that the mission mental note ``mission(navigate,[d])`` lifted
``!navigate`` to mission level; ``PrioritySelection(functor_only=True)`` does exactly that.
The order is the belief ``behaviour_priority([...])`` when the agent has one, else ``order``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from agentbox.lang.ast import CodeTerm, ListTerm, Rule, Struct, Trigger
from agentbox.semantics.terms import unify

if TYPE_CHECKING:
    from agentbox.semantics.beliefs import BeliefBase
    from agentbox.semantics.step import Option, Step

__all__ = [
    "DEFAULT_PRIORITY",
    "SELECTIONS",
    "AllChoices",
    "JasonSelection",
    "NamedSelection",
    "PrioritySelection",
    "Selection",
    "category_of",
    "register_selection",
    "selection_named",
    "selections_help",
]

DEFAULT_PRIORITY: tuple[str, ...] = ("safety", "health", "map", "mission", "navigation", "movement")


class Selection:
    """A selection strategy (the default methods are Jason's)."""

    name = "jason"
    # how many applicable options select_option needs (see rules.appl_pl)
    wanted = "first"
    # the choice is always the first of each (see JasonSelection)
    first_only = False

    def select_event(self, step: Step) -> list[int]:
        """Indices (into ``step.events``) of the events to try, as alternatives."""
        return [0]

    def select_option(self, step: Step, options: list[Option]) -> list[Option]:
        """The options to adopt, as alternatives (an empty list: none is applicable)."""
        return options[:1]

    def select_intention(self, step: Step) -> list[int]:
        """Indices (into ``step.running``) of the intentions to run, as alternatives."""
        return [0]

    def __repr__(self) -> str:
        return f"{type(self).__name__}()"


class JasonSelection(Selection):
    """Jason's default selection functions."""

    # always the first event, option and intention: the rules take them without asking
    # (a subclass may choose otherwise, so it asks)
    first_only = True

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        cls.first_only = False


class PrioritySelection(Selection):
    """The Agent in a Box prioritised event and option selection."""

    name = "priority"
    wanted = "specific"

    def __init__(self, order: Sequence[str] = DEFAULT_PRIORITY, functor_only: bool = False) -> None:
        self.order = tuple(order)
        self.functor_only = functor_only
        self.name = "authors" if functor_only else "priority"
        self._cached: tuple[tuple[str, ...], tuple[object, ...], _Ranking] | None = None

    def select_event(self, step: Step) -> list[int]:
        """The first pending event of the highest category that has one (the first event when
        none has a category)."""
        events = step.events
        if len(events) == 1:
            return [0]
        ranking = self._ranking(step.beliefs)
        best, best_rank = 0, ranking.none
        for idx, e in enumerate(events):
            r = ranking.of(e.trigger)
            if r < best_rank:
                best, best_rank = idx, r
                if r == 0:
                    break
        return [best]

    def _ranking(self, bb: BeliefBase) -> _Ranking:
        """The rank of each category's triggers, kept with the base and while the category
        beliefs are the same (they are shared, unchanged, between the belief bases of
        successive cycles)."""
        derived = bb.derived
        if derived is not None:
            known = derived.get(self)
            if known is not None:
                return known  # type: ignore[return-value]
        ranking = self._rank(bb)
        if derived is None:
            derived = bb.derived = {}
        derived[self] = ranking
        return ranking

    def _rank(self, bb: BeliefBase) -> _Ranking:
        order = tuple(priority_order(bb, self.order))
        arities = range(6) if self.functor_only else (1,)
        sources = tuple(bb.predicate(c, a) for c in order for a in arities)
        cached = self._cached
        if (
            cached is not None
            and cached[0] == order
            and all(x is y for x, y in zip(cached[1], sources, strict=True))
        ):
            return cached[2]
        ranking = _Ranking(len(order))
        for rank, category in enumerate(order):
            for name in category_names(bb, category, self.functor_only):
                ranking.add(rank, name)
        self._cached = (order, sources, ranking)
        return ranking

    def select_option(self, step: Step, options: list[Option]) -> list[Option]:
        """The first option whose plan has a context; failing that, the first default plan."""
        for opt in options:
            if not opt.plan.is_default:
                return [opt]
        return options[:1]

    def __repr__(self) -> str:
        return f"PrioritySelection(order={list(self.order)}, functor_only={self.functor_only})"


class _Ranking:
    """Category ranks of triggers: 0 for the first category, ``none`` for no category."""

    __slots__ = ("by_functor", "none", "triggers")

    def __init__(self, categories: int) -> None:
        self.none = categories
        self.by_functor: dict[str, int] = {}
        self.triggers: list[tuple[int, Trigger]] = []

    def add(self, rank: int, name: object) -> None:
        if type(name) is str:
            self.by_functor.setdefault(name, rank)
        elif isinstance(name, Trigger):
            self.triggers.append((rank, name))

    def of(self, t: Trigger) -> int:
        lit = t.literal
        r = self.by_functor.get(lit.functor, self.none) if type(lit) is Struct else self.none
        for rank, trigger in self.triggers:
            if rank < r and _matches(t, [trigger], False):
                r = rank
        return r


def priority_order(bb: BeliefBase, default: Sequence[str]) -> Sequence[str]:
    """The category order: the agent's ``behaviour_priority([...])`` belief, or ``default``."""
    for item in bb.predicate("behaviour_priority", 1):
        if type(item) is Struct and type(item.args[0]) is ListTerm:
            names = [t.functor for t in item.args[0].items if type(t) is Struct]
            if names:
                return names
    return default


def category_names(bb: BeliefBase, category: str, functor_only: bool = False) -> list[object]:
    """What the beliefs of one category name: functors (str) or trigger terms."""
    out: list[object] = []
    if functor_only:
        for (functor, _arity, negated, _ns), entry_items in _all_of(bb, category):
            del functor, negated
            for item in entry_items:
                if type(item) is Struct:
                    out.extend(a.functor for a in item.args if type(a) is Struct and not a.args)
        return out
    for item in bb.predicate(category, 1):
        if type(item) is Rule:  # a non-ground belief (a trigger term) is kept as a fact rule
            item = item.head
        if type(item) is not Struct:
            continue
        arg = item.args[0]
        if type(arg) is Struct and not arg.args:
            out.append(arg.functor)
        elif type(arg) is CodeTerm:
            trigger = arg.as_trigger()
            if trigger is not None:
                out.append(trigger)
    return out


def _all_of(
    bb: BeliefBase, functor: str
) -> Iterator[tuple[tuple[str, int, bool, object], tuple[object, ...]]]:
    for arity in range(0, 6):
        items = bb.predicate(functor, arity)
        if items:
            yield (functor, arity, False, None), items


def _matches(t: Trigger, names: list[object], functor_only: bool) -> bool:
    lit = t.literal
    functor = lit.functor if type(lit) is Struct else None
    for n in names:
        if type(n) is str:
            if n == functor:
                return True
        elif (
            isinstance(n, Trigger)
            and n.op is t.op
            and n.type is t.type
            and unify(n.literal, lit, {}) is not None
        ):
            return True
    return False


def category_of(
    bb: BeliefBase, t: Trigger, order: Sequence[str] = DEFAULT_PRIORITY, functor_only: bool = False
) -> str | None:
    """The behaviour category of a trigger, by the agent's category beliefs (None: none)."""
    for category in priority_order(bb, order):
        if _matches(t, category_names(bb, category, functor_only), functor_only):
            return category
    return None


class AllChoices(Selection):
    """Every choice where asked (``events``, ``options``, ``intentions``), the ``base``
    selection's choice elsewhere — what the checker explores."""

    def __init__(
        self,
        base: Selection | None = None,
        events: bool = False,
        options: bool = False,
        intentions: bool = True,
    ) -> None:
        self.base = base if base is not None else JasonSelection()
        self.events = events
        self.options = options
        self.intentions = intentions
        self.name = f"all-choices({self.base.name})"
        self.wanted = "all" if options else self.base.wanted

    def select_event(self, step: Step) -> list[int]:
        if self.events:
            return list(range(len(step.events)))
        return self.base.select_event(step)

    def select_option(self, step: Step, options: list[Option]) -> list[Option]:
        if self.options:
            return options
        return self.base.select_option(step, options)

    def select_intention(self, step: Step) -> list[int]:
        if self.intentions:
            return list(range(len(step.running)))
        return self.base.select_intention(step)

    def __repr__(self) -> str:
        return f"AllChoices({self.base!r}, events={self.events}, options={self.options}, intentions={self.intentions})"


@dataclass(frozen=True)
class NamedSelection:
    """A selection users can name (``--selection``, trace files): how to make one, and what it
    is."""

    name: str
    make: Callable[[], Selection]
    doc: str


# the named selections, in the order the CLI lists them
SELECTIONS: dict[str, NamedSelection] = {}


def register_selection(name: str, make: Callable[[], Selection], doc: str) -> None:
    """Offer a selection under ``name`` (to :func:`selection_named` and the CLI's
    ``--selection``)."""
    SELECTIONS[name] = NamedSelection(name, make, doc)


register_selection("jason", JasonSelection, "Jason's defaults")
register_selection("priority", PrioritySelection, "Agent in a Box, by trigger")
register_selection(
    "authors",
    lambda: PrioritySelection(functor_only=True),
    "Agent in a Box as the authors' code matches categories, by functor only",
)


def selection_named(name: str | None) -> Selection | None:
    """The selection a user names (a key of ``SELECTIONS``); None for None."""
    if name is None:
        return None
    entry = SELECTIONS.get(name)
    if entry is None:
        raise ValueError(f"unknown selection {name!r} (choose one of {', '.join(SELECTIONS)})")
    return entry.make()


def selections_help() -> str:
    """The named selections, each with what it is: ``jason (Jason's defaults), ...``."""
    return ", ".join(f"{e.name} ({e.doc})" for e in SELECTIONS.values())
