"""The atoms of properties: what a formula may say about the agent's mind, its last step and
the world.

``ATOMS`` is the one table of them: each :class:`Atom` has its name, its parameters, the feature
of the last step it reads (``FEATURES``; None: it reads the state) and what it means. The
property parser checks atoms' arities with it, :func:`evaluator` builds their tests from it and
the atom tables of ``docs/properties.md`` are :func:`atoms_markdown` (a test keeps them equal).
A new atom is one entry here (and its test).

Arguments are AgentSpeak terms matched by unification, so variables stand for anything
(``believes(mission(_, _))``, ``did(move(D))``); each atom is matched on its own, so a variable
does not carry from one atom to another.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from operator import attrgetter
from typing import Any

from agentbox.lang.ast import CodeTerm, ListTerm, Number, String, Term, Trigger, TriggerType, Var
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import Query, solve_first
from agentbox.semantics.state import AgentState
from agentbox.semantics.terms import unify
from agentbox.verify.states import FEATURES, State
from agentbox.verify.syntax import split_call
from agentbox.verify.world import CheckingModel
from checker import UnknownAtom

__all__ = [
    "ATOMS",
    "Atom",
    "Predicate",
    "argument",
    "arity_error",
    "atoms_markdown",
    "did_you_mean",
    "evaluator",
    "features",
    "split_atom",
]

Predicate = Callable[[State], bool]
CategoryOf = Callable[[Trigger], "str | None"]

# how an atom's argument is read: an AgentSpeak term, a name (a category, a plan label) or a
# trigger (+b, -b, +!g...)
TERM, NAME, TRIGGER = "term", "name", "trigger"


@dataclass(frozen=True)
class Atom:
    """One atom of the property language."""

    name: str
    params: tuple[str, ...]  # the parameters as the docs write them ("L", "C"...)
    kind: str  # how the argument is read: TERM, NAME or TRIGGER ("" for none)
    feature: str | None  # the feature of the last step it reads (None: it reads the state)
    doc: str  # what makes it true (Markdown)
    test: Callable[[Any, CategoryOf], Predicate]  # the test, given the argument as read

    @property
    def arity(self) -> int:
        return len(self.params)

    @property
    def signature(self) -> str:
        return f"{self.name}({', '.join(self.params)})" if self.params else self.name

    def meaning(self) -> str:
        """``name(P): what it means`` in plain text (for error messages)."""
        return f"{self.signature}: {self.doc.replace('`', '')}"


def _query(agent: AgentState) -> Query:
    return Query.of(agent.beliefs, agent.config)


def _goals(agent: AgentState) -> list[Term]:
    return [
        im.trigger.literal
        for i in agent.intentions()
        for im in i.ims
        if im.trigger.type is TriggerType.ACHIEVE and im.trigger.is_addition
    ]


def _intends(agent: AgentState, goal: Term) -> bool:
    return any(unify(goal, g, {}) is not None for g in _goals(agent))


def _desires(agent: AgentState, goal: Term) -> bool:
    for e in agent.events:
        t = e.trigger
        if (
            t.type is TriggerType.ACHIEVE
            and t.is_addition
            and unify(goal, t.literal, {}) is not None
        ):
            return True
    return _intends(agent, goal)


def _believes(term: Term, _cat: CategoryOf) -> Predicate:
    """``believes(L)``: L must be a formula (not a number, a string, a list or a variable);
    a formula that cannot be queried (``believes(.print(x))``) is reported as a bad atom."""
    atom = f"believes({format_term(term)})"
    if type(term) in (Number, String, ListTerm, Var):
        raise UnknownAtom(atom, f"believes takes a formula to query, not {format_term(term)}")

    def believes(s: State) -> bool:
        try:
            return solve_first(term, {}, _query(s.agent)) is not None
        except ReasoningError as e:
            raise UnknownAtom(atom, f"it cannot be queried: {e}") from None

    return believes


def _pending(t: Trigger, _cat: CategoryOf) -> Predicate:
    def pending(s: State) -> bool:
        for e in s.agent.events:
            et = e.trigger
            if et.op is t.op and et.type is t.type and unify(t.literal, et.literal, {}) is not None:
                return True
        return False

    return pending


def _active(word: str, cat: CategoryOf) -> Predicate:
    def active(s: State) -> bool:
        a = s.agent
        if any(cat(e.trigger) == word for e in a.events):
            return True
        return any(cat(im.trigger) == word for i in a.intentions() for im in i.ims)

    return active


def _unifies_one(field: str) -> Callable[[Term, CategoryOf], Predicate]:
    """True when the term unifies one of the last step's ``field`` (actions, beliefs)."""

    get = attrgetter(field)

    def test(term: Term, _cat: CategoryOf) -> Predicate:
        return lambda s: any(unify(term, x, {}) is not None for x in get(s.last))

    return test


_TABLE: tuple[Atom, ...] = (
    # about the agent's mind, in the state
    Atom(
        "believes",
        ("L",),
        TERM,
        None,
        "`L` is a logical consequence of the beliefs and rules (as a plan context)",
        _believes,
    ),
    Atom(
        "desires",
        ("G",),
        TERM,
        None,
        "an event `+!G` is pending or an intention is for `G` (Jason's `.desire`)",
        lambda g, _c: lambda s: _desires(s.agent, g),
    ),
    Atom(
        "intends",
        ("G",),
        TERM,
        None,
        "an intention has a plan for `+!G` (Jason's `.intend`)",
        lambda g, _c: lambda s: _intends(s.agent, g),
    ),
    Atom(
        "event",
        ("T",),
        TRIGGER,
        None,
        "an event unifying the trigger `T` is pending: `event(+!navigate(_))`, "
        "`event(+pedestrian(_))`",
        _pending,
    ),
    Atom(
        "active",
        ("C",),
        NAME,
        None,
        "an event or an intention of behaviour category `C` is there",
        _active,
    ),
    # about the last step (the transition into the state)
    Atom("did", ("A",), TERM, "actions", "the step issued the action `A`", _unifies_one("actions")),
    Atom(
        "selected",
        ("Label",),
        NAME,
        "plan",
        "the step chose the plan labelled `Label` (`@updateMap`...)",
        lambda w, _c: lambda s: s.last.plan == w,
    ),
    Atom(
        "category",
        ("C",),
        NAME,
        "category",
        "the event the step chose a plan for is of category `C`",
        lambda w, _c: lambda s: s.last.category == w,
    ),
    Atom(
        "began",
        ("C",),
        NAME,
        "began",
        "an event or an intention of category `C` was there when the step began (after its "
        "perception)",
        lambda w, _c: lambda s: w in s.last.began,
    ),
    Atom(
        "acted",
        ("C",),
        NAME,
        "acted",
        "a plan of category `C` issued an action in the step (the plan on top of the acting "
        "intention)",
        lambda w, _c: lambda s: w in s.last.acted,
    ),
    Atom(
        "added",
        ("L",),
        TERM,
        "beliefs",
        "the step added a belief unifying `L`",
        _unifies_one("added"),
    ),
    Atom(
        "removed",
        ("L",),
        TERM,
        "beliefs",
        "the step removed a belief unifying `L`",
        _unifies_one("removed"),
    ),
    Atom(
        "default_over_specific",
        (),
        "",
        "options",
        "the step chose a plan without a context while a plan with one applied",
        lambda _w, _c: lambda s: s.last.default_over_specific,
    ),
    Atom(
        "dropped",
        (),
        "",
        "failures",
        "the step dropped an intention on a failure no `-!g` plan handled",
        lambda _w, _c: lambda s: s.last.dropped,
    ),
)

ATOMS: dict[str, Atom] = {a.name: a for a in _TABLE}
assert all(a.feature is None or a.feature in FEATURES for a in _TABLE)


def split_atom(text: str) -> tuple[str, list[str]]:
    """``name(a, f(b, c))`` into ``name`` and its top-level argument texts."""
    try:
        return split_call(text)
    except ValueError as e:
        raise UnknownAtom(text.strip(), str(e)) from None


def arity_error(atom: Atom) -> str:
    """The message for ``atom`` given the wrong number of arguments."""
    n = atom.arity
    return f"{atom.meaning()} (it takes {n} argument{'s' if n != 1 else ''})"


def features(atoms: Iterable[str]) -> set[str]:
    """What the last-step summary must record for these atoms."""
    out = set()
    for a in atoms:
        name, _ = split_atom(a)
        entry = ATOMS.get(name)
        if entry is not None and entry.feature is not None:
            out.add(entry.feature)
    return out


# what a name argument names, by atom: a plan label for selected, a category for the others
_NAMESPACE = {"selected": "label"}
_WHAT = {"label": ("a plan label", "the plan labels"), "category": ("a category", "the categories")}


def did_you_mean(word: str, known: Sequence[str]) -> str:
    """`` (did you mean X?)`` when ``word`` is close to one of ``known``, else ``""``."""
    close = difflib.get_close_matches(word, list(known), n=1)
    return f" (did you mean {close[0]}?)" if close else ""


def _known_name(atom: str, name: str, word: str, names: Mapping[str, Sequence[str]]) -> None:
    """Raise :class:`UnknownAtom` when ``word`` names no category or plan label of the agent
    (a misspelt name would make the atom never true and the property hold vacuously)."""
    space = _NAMESPACE.get(name, "category")
    known = names.get(space)
    if known is None or word in known or (space == "label" and word in names.get("plan", ())):
        return
    one, every = _WHAT[space]
    listed = f"{every} are: {', '.join(known)}" if known else f"the agent has no {every[4:]}"
    raise UnknownAtom(
        atom, f"{word} is not {one} of the agent{did_you_mean(word, known)}; {listed}"
    )


def evaluator(
    atom: str,
    record: frozenset[str],
    model: CheckingModel,
    category: CategoryOf,
    names: Mapping[str, Sequence[str]] | None = None,
) -> Predicate:
    """The test of a state for ``atom``, in a system that records the features ``record``,
    with the world's propositions of ``model`` and the behaviour category of a trigger
    ``category`` (raises :class:`checker.UnknownAtom`); with ``names`` (``category`` and
    ``label``: the agent's categories and plan labels) a name argument must be one of them."""
    name, args = split_atom(atom)
    entry = ATOMS.get(name)
    if entry is None:
        return _world(model, atom, name, args, (names or {}).get("pattern", ()))
    if entry.feature is not None and entry.feature not in record:
        raise UnknownAtom(atom, f"the system was built without recording {entry.feature}")
    if len(args) != entry.arity:
        raise UnknownAtom(atom, arity_error(entry))
    value: object = None
    if entry.kind == NAME:
        word = args[0].strip()
        if not word.replace("_", "a").isalnum():
            raise UnknownAtom(atom, f"{name} takes a name, not {word!r}")
        if names is not None:
            _known_name(atom, name, word, names)
        value = word
    elif entry.kind == TRIGGER:
        value = _trigger(atom, args[0])
    elif entry.kind == TERM:
        value = _term(atom, args[0])
    return entry.test(value, category)


def argument(atom: str) -> Term | Trigger | None:
    """The term or trigger an atom of the agent's mind tests (``believes(p)``: ``p``), or
    None for the other atoms; raises :class:`UnknownAtom` as :func:`evaluator` does."""
    name, args = split_atom(atom)
    entry = ATOMS.get(name)
    if entry is None or len(args) != entry.arity:
        return None
    if entry.kind == TRIGGER:
        return _trigger(atom, args[0])
    if entry.kind == TERM:
        return _term(atom, args[0])
    return None


def _term(atom: str, text: str) -> Term:
    try:
        return parse_term(text)
    except AgentSpeakSyntaxError as e:
        raise UnknownAtom(atom, f"{text!r} is not an AgentSpeak term: {e.message}") from None


def _trigger(atom: str, text: str) -> Trigger:
    trigger = None
    try:
        code = parse_term("{" + text + "}")
        if type(code) is CodeTerm:
            trigger = code.as_trigger()
    except AgentSpeakSyntaxError:
        pass
    if trigger is None:
        raise UnknownAtom(atom, f"event takes a trigger such as +b, -b or +!g, not {text!r}")
    return trigger


def _world(
    model: CheckingModel, atom: str, name: str, args: list[str], patterns: Sequence[str]
) -> Predicate:
    test = model.proposition(name, tuple(args))
    if test is None:
        every = [*ATOMS, *model.propositions()]
        hint = did_you_mean(name, [*patterns, *(e.split("(")[0] for e in every)])
        listed = f"the patterns are: {', '.join(patterns)}; " if patterns else ""
        raise UnknownAtom(atom, f"no atom {name}{hint}; {listed}the atoms are: {', '.join(every)}")
    return lambda s: bool(test(s.world))


def atoms_markdown() -> str:
    """The atom tables of ``docs/properties.md``: the state's atoms, then the last step's."""

    def table(atoms: list[Atom]) -> str:
        rows = [f"| `{a.signature}` | {a.doc} |" for a in atoms]
        return "\n".join(["| atom | true when |", "| --- | --- |", *rows])

    mind = [a for a in _TABLE if a.feature is None]
    step = [a for a in _TABLE if a.feature is not None]
    return (
        "About the agent's mind, in the state:\n\n"
        + table(mind)
        + "\n\nAbout the last step (the transition into the state):\n\n"
        + table(step)
        + "\n"
    )
