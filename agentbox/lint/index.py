"""What a program says about names: every predicate believed, added, removed, tested or derived,
every goal adopted and handled, with where — the facts the lint checks read.

One :class:`Index` per agent, built in one walk over its plans, rules, beliefs and goals.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator
from dataclasses import dataclass, field

from agentbox.lang.ast import (
    And,
    BinOp,
    Body,
    CodeTerm,
    Deed,
    DeedKind,
    Directive,
    For,
    Fork,
    Goal,
    If,
    ListTerm,
    Loc,
    Not,
    Or,
    Plan,
    Program,
    RelExpr,
    Rule,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    UnaryMinus,
    Var,
    While,
)
from agentbox.semantics.selection import DEFAULT_PRIORITY

__all__ = [
    "Index",
    "Key",
    "Source",
    "atoms_in",
    "context_literals",
    "key_of",
    "loc_of",
    "subgoals",
    "var_names",
    "walk_body",
]

#: a predicate: functor, arity and strong negation (``~p``)
Key = tuple[str, int, bool]

_ADDS = {
    DeedKind.ADD_BEL,
    DeedKind.ADD_BEL_NEW_FOCUS,
    DeedKind.ADD_BEL_BEGIN,
    DeedKind.ADD_BEL_END,
    DeedKind.DEL_ADD_BEL,
}
_DELS = {DeedKind.DEL_BEL, DeedKind.DEL_BEL_NEW_FOCUS}
_ACHIEVE = {DeedKind.ACHIEVE, DeedKind.ACHIEVE_NEW_FOCUS}


@dataclass
class Source:
    """An agent to lint: its program, the beliefs it is told from outside (a model's scenario,
    a ``.mas2j`` option) and the percepts its environment gives: None when not known, else
    those known, which are all of them when ``percepts_complete`` (a model that declares its
    percept signatures)."""

    name: str
    program: Program
    file: str
    extra_beliefs: list[Struct] = field(default_factory=list)
    percepts: set[Key] | None = None
    percepts_complete: bool = False
    told: set[Key] = field(default_factory=set)  # beliefs other agents tell it
    achieved: set[Key] = field(default_factory=set)  # goals other agents ask it to achieve
    # initial goals given from outside (a ``.mas2j`` option), with where they are given
    extra_goals: list[tuple[Struct, Loc]] = field(default_factory=list)


def key_of(t: Struct) -> Key:
    return (t.functor, len(t.args), t.negated)


def loc_of(node: object, default: Loc) -> Loc:
    loc = getattr(node, "loc", None)
    return loc if isinstance(loc, Loc) else default


def walk_body(body: Body) -> Iterator[tuple[Deed | None, Term | None]]:
    """Every deed of a body, nested ones included, and every condition (``if``/``while``/
    ``for``): pairs ``(deed, None)`` or ``(None, condition)``."""
    for f in body:
        if isinstance(f, Deed):
            yield f, None
        elif isinstance(f, If):
            for cond, b in f.branches:
                yield None, cond
                yield from walk_body(b)
            if f.else_body is not None:
                yield from walk_body(f.else_body)
        elif isinstance(f, While | For):
            yield None, f.condition
            yield from walk_body(f.body)
        elif isinstance(f, Fork):
            for b in f.branches:
                yield from walk_body(b)


def context_literals(t: Term | None) -> Iterator[Struct]:
    """The belief literals a logical formula queries (not internal actions, not relations)."""
    if t is None:
        return
    if isinstance(t, And | Or):
        yield from context_literals(t.left)
        yield from context_literals(t.right)
    elif isinstance(t, Not):
        yield from context_literals(t.operand)
    elif isinstance(t, Struct) and not t.is_internal and t.functor not in ("true", "false"):
        yield t


def atoms_in(t: Term) -> Iterator[Struct]:
    """Every atom (and functor-bearing structure) inside a term, itself included."""
    if isinstance(t, Struct):
        yield t
        for a in (*t.args, *t.annots):
            yield from atoms_in(a)
    elif isinstance(t, ListTerm):
        for a in t.items:
            yield from atoms_in(a)
        if t.tail is not None:
            yield from atoms_in(t.tail)
    elif isinstance(t, RelExpr | BinOp | And | Or):
        yield from atoms_in(t.left)
        yield from atoms_in(t.right)
    elif isinstance(t, Not | UnaryMinus):
        yield from atoms_in(t.operand)
    elif isinstance(t, CodeTerm):
        code = t.code
        if isinstance(code, Trigger):
            yield from atoms_in(code.literal)


def var_names(t: Term) -> set[str]:
    """The names of every variable in a term, anonymous ones (``_``, ``_X``) included: what a
    deed may bind, or needs bound."""
    out: set[str] = set()
    stack: list[Term] = [t]
    while stack:
        x = stack.pop()
        if x.ground:
            continue
        if isinstance(x, Var | Struct) and x.ns is not None:
            stack.append(x.ns)
        if isinstance(x, Var):
            out.add(x.name)
            stack.extend(x.annots)
        elif isinstance(x, Struct):
            stack.extend((*x.args, *x.annots))
        elif isinstance(x, ListTerm):
            stack.extend(x.items)
            if x.tail is not None:
                stack.append(x.tail)
        elif isinstance(x, RelExpr | BinOp | And | Or):
            stack.extend((x.left, x.right))
        elif isinstance(x, Not | UnaryMinus):
            stack.append(x.operand)
        elif isinstance(x, CodeTerm):
            code = x.code
            if isinstance(code, Trigger):
                stack.append(code.literal)
    return out


def subgoals(plan: Plan) -> list[tuple[Struct, Deed]]:
    """The achievement goals a plan's body adopts (``!g`` and ``!!g``), in order."""
    out = []
    for deed, _ in walk_body(plan.body):
        if deed is not None and deed.kind in _ACHIEVE and isinstance(deed.term, Struct):
            out.append((deed.term, deed))
    return out


class Index:
    """The names of one agent's program (see the module doc)."""

    def __init__(self, source: Source) -> None:
        self.source = source
        program = source.program
        top = Loc(source.file, 1, 1)
        self.top = top
        self.plans: list[Plan] = []
        self.rules: list[Rule] = []
        self.facts: list[Struct] = list(source.extra_beliefs)
        self.initial_goals: list[tuple[Struct, Loc]] = list(source.extra_goals)
        for item in program.components():
            if isinstance(item, Plan):
                self.plans.append(item)
                self.plans.extend(item.subplans)
            elif isinstance(item, Rule):
                self.rules.append(item)
            elif isinstance(item, Struct):
                self.facts.append(item)
            elif isinstance(item, Goal):
                self.initial_goals.append((item.literal, loc_of(item, top)))
        self.derived: dict[Key, list[Loc]] = defaultdict(list)
        for r in self.rules:
            self.derived[key_of(r.head)].append(loc_of(r, top))
        self.initial: dict[Key, list[Loc]] = defaultdict(list)
        for b in self.facts:
            self.initial[key_of(b)].append(loc_of(b, top))
        self.added: dict[Key, list[Loc]] = defaultdict(list)
        self.removed: dict[Key, list[Loc]] = defaultdict(list)
        self.tested: list[tuple[Struct, Loc]] = []
        self.adopted: list[tuple[Struct, Loc]] = list(self.initial_goals)
        # the adopted goals with a variable that may be unbound where adopted (``!g(X)`` with X
        # first met there, an initial goal ``!g(X).``): such an event unifies with any argument
        # a plan's trigger writes, which the context encoding has no value for
        self.open_goals: list[Struct] = [g for g, _ in self.initial_goals if not g.ground]
        self.calls: list[tuple[Struct, Loc]] = []  # internal actions in bodies
        self.belief_triggers: dict[Key, list[Plan]] = defaultdict(list)
        self.goal_handlers: set[tuple[str, int]] = set()
        self.failure_handlers: set[tuple[str, int]] = set()
        self.any_goal_handler = False
        self.labels: set[str] = set()
        # plans added while running (.include, .add_plan, +{plan}): goals may be handled by them
        self.dynamic_plans = False
        self.any_goal_adopted = False  # a body adopts !G, G a variable
        self.replaced: set[Key] = set()  # -+b: the old b is removed
        self.removes_unknown = False  # -B, -+B or .abolish(B), B a variable: any belief
        for p in self.plans:
            self._plan(p)
        for r in self.rules:
            for lit in context_literals(r.body):
                self.tested.append((lit, loc_of(lit, loc_of(r, top))))
        self.categories = self._categories()
        # plans a pattern directive rewrites when loaded (``{ begin ebdg(g) } ... { end }``:
        # Jason's declarative goals retry the next plan), and whether the agent chooses its
        # options itself (a ``select__option/4`` rule): which plan is chosen is then unknown
        self.rewritten: list[Plan] = list(_rewritten(program.items, False))
        self.own_selection = ("select__option", 4, False) in self.derived

    def _plan(self, p: Plan) -> None:
        top = loc_of(p, self.top)
        if isinstance(p.label, str):
            self.labels.add(p.label)
        t = p.trigger
        lit = t.literal
        if t.type is TriggerType.BELIEF and isinstance(lit, Struct):
            self.belief_triggers[key_of(lit)].append(p)
        elif t.type is TriggerType.ACHIEVE:
            if isinstance(lit, Struct):
                target = self.goal_handlers if t.op is TriggerOp.ADD else self.failure_handlers
                target.add((lit.functor, len(lit.args)))
            elif t.op is TriggerOp.ADD:
                self.any_goal_handler = True
        bound = var_names(lit) if isinstance(lit, Struct | Var) else set()
        for cond in (p.context, p.goal_condition):
            for c in context_literals(cond):
                self.tested.append((c, loc_of(c, top)))
            if cond is not None:
                bound |= var_names(cond)
        for deed, cond in walk_body(p.body):
            if cond is not None:
                for c in context_literals(cond):
                    self.tested.append((c, loc_of(c, top)))
                bound |= var_names(cond)
                continue
            assert deed is not None
            if deed.kind in _ACHIEVE and isinstance(deed.term, Struct):
                names = var_names(deed.term)
                if any(n.startswith("_") or n not in bound for n in names):
                    self.open_goals.append(deed.term)
            bound |= var_names(deed.term)
            term = deed.term
            where = loc_of(deed, top)
            if isinstance(term, CodeTerm) and deed.kind in _ADDS:
                self.dynamic_plans = True
            if isinstance(term, Var) and deed.kind in _ACHIEVE:
                self.any_goal_adopted = True
            if not isinstance(term, Struct):
                if deed.kind in _DELS or deed.kind is DeedKind.DEL_ADD_BEL:
                    self.removes_unknown = True
                continue
            if deed.kind is DeedKind.DEL_ADD_BEL:
                self.replaced.add(key_of(term))
            if deed.kind in _ADDS and isinstance(term, Struct):
                self.added[key_of(term)].append(where)
            elif deed.kind in _DELS:
                self.removed[key_of(term)].append(where)
            elif deed.kind in _ACHIEVE:
                self.adopted.append((term, where))
            elif deed.kind is DeedKind.TEST:
                self.tested.append((term, where))
            elif deed.kind is DeedKind.INTERNAL_ACTION:
                self.calls.append((term, where))
                if term.functor in (".include", ".add_plan", ".load_from"):
                    self.dynamic_plans = True
                if term.functor in (".abolish",) and term.args:
                    a = term.args[0]
                    if isinstance(a, Struct):
                        self.removed[key_of(a)].append(where)
                    else:
                        self.removes_unknown = True

    def _categories(self) -> list[str]:
        """The behaviour category order: a ``behaviour_priority([...])`` belief, else the
        default one."""
        for b in self.facts:
            if b.functor == "behaviour_priority" and len(b.args) == 1:
                lst = b.args[0]
                if isinstance(lst, ListTerm):
                    return [i.functor for i in lst.items if isinstance(i, Struct)]
        return list(DEFAULT_PRIORITY)

    def category_beliefs(self) -> list[tuple[str, Term, Struct]]:
        """Each one-argument category belief (``safety(pedestrian)``): category, argument, belief."""
        cats = set(self.categories)
        return [
            (b.functor, b.args[0], b) for b in self.facts if b.functor in cats and len(b.args) == 1
        ]

    def category_of(self, trigger: Trigger) -> str | None:
        """A trigger's behaviour category, as the prioritised selection reads the beliefs."""
        lit = trigger.literal
        if not isinstance(lit, Struct):
            return None
        named: dict[str, set[str]] = {}
        for cat, arg, _ in self.category_beliefs():
            if isinstance(arg, Struct) and not arg.args:
                named.setdefault(arg.functor, set()).add(cat)
            elif isinstance(arg, CodeTerm):
                t = arg.as_trigger()
                if (
                    t is not None
                    and isinstance(t.literal, Struct)
                    and t.literal.functor == lit.functor
                    and t.type is trigger.type
                ):
                    named.setdefault(lit.functor, set()).add(cat)
        found = named.get(lit.functor, set())
        for cat in self.categories:
            if cat in found:
                return cat
        return None

    @property
    def uses_priority(self) -> bool:
        """Whether the agent runs under the prioritised selection (it has category beliefs)."""
        return bool(self.category_beliefs())

    def believable(self, derived: bool = True) -> set[Key]:
        """Every predicate that can be in the belief base or (``derived``) derived: initial,
        added, told, perceived (declared), with a ``+b``/``-b`` plan (it arrives from
        somewhere), or the head of a rule."""
        out: set[Key] = set(self.initial) | set(self.added)
        if derived:
            out |= set(self.derived)
        out |= self.source.told | set(self.belief_triggers)
        if self.source.percepts is not None:
            out |= self.source.percepts
        return out

    def persistent_facts(self) -> dict[Key, list[Struct]]:
        """The initial ground beliefs nothing can remove, by predicate: the program never
        removes (``-b``, ``-+b``, ``.abolish``) any belief of their name and removes none
        through a variable. Percepts and other agents' untells remove only the beliefs of their
        own source, so these hold in every state of the agent."""
        out: dict[Key, list[Struct]] = defaultdict(list)
        if self.removes_unknown:
            return out
        for b in self.facts:
            k = key_of(b)
            if b.ground and b.ns is None and k not in self.removed and k not in self.replaced:
                out[k].append(b)
        return out

    def handles(self, goal: Struct) -> bool:
        """Whether some plan may handle ``goal``: one of the program's, or one added while
        running (assumed when the program adds plans), or one in a namespace a variable names."""
        if self.any_goal_handler or self.dynamic_plans:
            return True
        if goal.ns is not None and not goal.ns.ground:
            return True
        return (goal.functor, len(goal.args)) in self.goal_handlers


def _rewritten(items: tuple[object, ...], inside: bool) -> Iterator[Plan]:
    """The plans inside a block directive other than ``namespace`` (includes looked into)."""
    for item in items:
        if isinstance(item, Plan) and inside:
            yield item
        elif isinstance(item, Directive):
            if item.included is not None:
                yield from _rewritten(item.included.items, inside)
            elif item.items is not None:
                yield from _rewritten(item.items, inside or item.name != "namespace")


def is_var(t: Term) -> bool:
    return isinstance(t, Var)
