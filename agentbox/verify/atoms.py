"""The atoms of properties: what a formula may say about the agent's mind, its last step and
the world.

Arguments are AgentSpeak terms matched by unification, so variables stand for anything
(``believes(mission(_, _))``, ``did(move(D))``); each atom is matched on its own, so a variable
does not carry from one atom to another.
"""

from __future__ import annotations

from collections.abc import Callable

from agentbox.lang.ast import CodeTerm, Term, TriggerType
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_term
from agentbox.semantics.logic import Query, solve_first
from agentbox.semantics.state import AgentState
from agentbox.semantics.terms import unify
from agentbox.verify.system import AgentSystem, State
from checker import UnknownAtom

__all__ = ["ATOMS", "evaluator", "features", "split_atom"]

Predicate = Callable[[State], bool]

# name -> (what it means, the feature of the last step it needs or None)
ATOMS: dict[str, tuple[str, str | None]] = {
    "believes": ("believes(L): L is a logical consequence of the beliefs (and rules)", None),
    "desires": ("desires(G): an event +!G is pending or an intention is for G", None),
    "intends": ("intends(G): an intention is for G (a plan for +!G is in it)", None),
    "event": ("event(T): an event unifying the trigger T (+b, -b, +!g...) is pending", None),
    "active": ("active(C): an event or an intention of category C is there", None),
    "did": ("did(A): the last step issued the action A", "actions"),
    "selected": ("selected(Label): the last step chose the plan labelled Label", "plan"),
    "category": ("category(C): the event handled in the last step is of category C", "category"),
    "began": (
        "began(C): an event or intention of category C was there when the last step began",
        "began",
    ),
    "acted": ("acted(C): a plan of category C issued an action in the last step", "acted"),
    "added": ("added(L): the last step added a belief unifying L", "beliefs"),
    "removed": ("removed(L): the last step removed a belief unifying L", "beliefs"),
    "default_over_specific": (
        "default_over_specific: the last step chose a plan without a context while one with a context applied",
        "options",
    ),
    "dropped": (
        "dropped: the last step dropped an intention on a failure no plan handled",
        "failures",
    ),
}


def split_atom(text: str) -> tuple[str, list[str]]:
    """``name(a, f(b, c))`` into ``name`` and its top-level argument texts."""
    text = text.strip()
    if "(" not in text:
        return text, []
    if not text.endswith(")"):
        raise UnknownAtom(text, "an atom is a name, optionally with arguments in parentheses")
    name, _, inner = text.partition("(")
    inner = inner[:-1]
    args: list[str] = []
    depth = 0
    quoted = False
    current = ""
    for ch in inner:
        if quoted:
            current += ch
            if ch == '"':
                quoted = False
            continue
        if ch == '"':
            quoted = True
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            args.append(current.strip())
            current = ""
            continue
        current += ch
    if current.strip() or args:
        args.append(current.strip())
    return name.strip(), args


def features(atoms: list[str]) -> set[str]:
    """What the last-step summary must record for these atoms."""
    out = set()
    for a in atoms:
        name, _ = split_atom(a)
        entry = ATOMS.get(name)
        if entry is not None and entry[1] is not None:
            out.add(entry[1])
    return out


def evaluator(system: AgentSystem, atom: str) -> Predicate:
    """The test of a state for ``atom`` (raises :class:`checker.UnknownAtom`)."""
    name, args = split_atom(atom)
    entry = ATOMS.get(name)
    if entry is None:
        return _world(system, atom, name, args)
    feature = entry[1]
    if feature is not None and feature not in system.record:
        raise UnknownAtom(atom, f"the system was built without recording {feature}")
    arity = 0 if name in ("default_over_specific", "dropped") else 1
    if len(args) != arity:
        raise UnknownAtom(
            atom, f"{ATOMS[name][0]} (it takes {arity} argument{'s' if arity != 1 else ''})"
        )
    if arity == 0:
        return (
            (lambda s: s.last.default_over_specific)
            if name == "default_over_specific"
            else (lambda s: s.last.dropped)
        )
    arg = args[0]
    if name in ("active", "category", "began", "acted", "selected"):
        word = arg.strip()
        if not word.replace("_", "a").isalnum():
            raise UnknownAtom(atom, f"{name} takes a name, not {word!r}")
        return _named(system, name, word)
    if name == "event":
        return _event(atom, arg)
    term = _term(atom, arg)
    if name == "believes":
        return lambda s: solve_first(term, {}, _query(s.agent)) is not None
    if name == "desires":
        return lambda s: _desires(s.agent, term)
    if name == "intends":
        return lambda s: _intends(s.agent, term)
    if name == "did":
        return lambda s: any(unify(term, a, {}) is not None for a in s.last.actions)
    if name == "added":
        return lambda s: any(unify(term, b, {}) is not None for b in s.last.added)
    return lambda s: any(unify(term, b, {}) is not None for b in s.last.removed)


def _term(atom: str, text: str) -> Term:
    try:
        return parse_term(text)
    except AgentSpeakSyntaxError as e:
        raise UnknownAtom(atom, f"{text!r} is not an AgentSpeak term: {e.message}") from None


def _query(agent: AgentState) -> Query:
    cfg = agent.config
    return Query(agent.beliefs, cfg.query_actions, cfg.functions, cfg.max_depth)


def _named(system: AgentSystem, name: str, word: str) -> Predicate:
    if name == "selected":
        return lambda s: s.last.plan == word
    if name == "category":
        return lambda s: s.last.category == word
    if name == "began":
        return lambda s: word in s.last.began
    if name == "acted":
        return lambda s: word in s.last.acted
    cat = system.categories.of

    def active(s: State) -> bool:
        a = s.agent
        if any(cat(e.trigger) == word for e in a.events):
            return True
        return any(cat(im.trigger) == word for i in a.intentions() for im in i.ims)

    return active


def _event(atom: str, text: str) -> Predicate:
    trigger = None
    try:
        code = parse_term("{" + text + "}")
        if type(code) is CodeTerm:
            trigger = code.as_trigger()
    except AgentSpeakSyntaxError:
        pass
    if trigger is None:
        raise UnknownAtom(atom, f"event takes a trigger such as +b, -b or +!g, not {text!r}")
    t = trigger

    def pending(s: State) -> bool:
        for e in s.agent.events:
            et = e.trigger
            if et.op is t.op and et.type is t.type and unify(t.literal, et.literal, {}) is not None:
                return True
        return False

    return pending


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


def _world(system: AgentSystem, atom: str, name: str, args: list[str]) -> Predicate:
    test = system.model.proposition(name, tuple(args))
    if test is None:
        known = ", ".join([*ATOMS, *system.model.propositions()])
        raise UnknownAtom(atom, f"the atoms are: {known}")
    return lambda s: bool(test(s.world))


def describe_atoms(system: AgentSystem) -> list[tuple[str, str]]:
    """Every atom with what it means (for ``agentbox check --list``)."""
    out = [(name, text) for name, (text, _f) in ATOMS.items()]
    out += [(p, "a proposition of the model") for p in system.model.propositions()]
    return out
