"""The AgentSpeak abstract syntax: immutable, hashable terms, plans and programs.

The same classes serve the parser, the printer and the reasoning engine, so a term read from a
file is the term the interpreter unifies. Every node built from text carries a :class:`Loc`;
locations never take part in equality or hashing, so two programs that differ only in layout
are equal.

Terms are slotted classes with hand-written constructors rather than frozen dataclasses: the
reasoning engine creates terms on its hot path and ``object.__setattr__`` in a frozen
dataclass's ``__init__`` would cost several times more. Attributes are declared ``Final`` so
mypy rejects mutation; treat every instance as immutable.

Variables whose name starts with ``_`` are *anonymous*: each occurrence stands for a distinct
fresh variable, which the unifier implements by never binding them (see
:func:`is_anonymous`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from enum import StrEnum
from typing import Any, ClassVar, Final, TypeAlias

__all__ = [
    "FALSE",
    "NIL",
    "TRUE",
    "And",
    "ArithOp",
    "BinOp",
    "Body",
    "CodeTerm",
    "Deed",
    "DeedKind",
    "Directive",
    "Expr",
    "ExprNode",
    "For",
    "Fork",
    "Formula",
    "Goal",
    "If",
    "Item",
    "ListTerm",
    "LiteralLoc",
    "Loc",
    "Not",
    "Number",
    "Or",
    "Plan",
    "Program",
    "RelExpr",
    "RelOp",
    "Rule",
    "String",
    "Struct",
    "Term",
    "Trigger",
    "TriggerOp",
    "TriggerType",
    "UnaryMinus",
    "Var",
    "While",
    "atom",
    "is_anonymous",
    "is_literal_atom",
]


def by_constructor(obj: Any) -> tuple[object, tuple[object, ...]]:
    """How a node pickles: its class and the arguments that rebuild it (``_init_args``), since
    a compiled (mypyc) class's ``Final`` attributes cannot be set by unpickling."""
    return type(obj), tuple(getattr(obj, a) for a in obj._init_args)


class Loc:
    """A position in a source file (1-based line and column)."""

    __slots__ = ("column", "file", "line")
    _init_args: ClassVar[tuple[str, ...]] = ("file", "line", "column")

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        return by_constructor(self)

    def __init__(self, file: str, line: int, column: int) -> None:
        self.file: Final = file
        self.line: Final = line
        self.column: Final = column

    def __repr__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Loc)
            and self.file == other.file
            and self.line == other.line
            and self.column == other.column
        )

    def __hash__(self) -> int:
        return hash((self.file, self.line, self.column))


class LiteralLoc(Loc):
    """The position of an atom that Jason's parser keeps as a literal instead of making it an
    ``Atom``: an operand of a relational expression (``Z = atom``; its ``changeToAtom`` turns
    only arguments and list items into atoms). Such an atom, reached through a variable, is a
    structure for ``.structure`` (Jason's ``LiteralImpl.isStructure``); it is equal to any
    other atom of that name."""

    __slots__ = ()


def is_literal_atom(t: object) -> bool:
    """``t`` is an atom written where Jason keeps it a literal (see :class:`LiteralLoc`)."""
    return type(getattr(t, "loc", None)) is LiteralLoc


# --------------------------------------------------------------------------------------------
# Terms
# --------------------------------------------------------------------------------------------


class Term:
    """Base class of every term.

    ``ground`` is true when the term contains no variable; ``inert`` when, moreover, it has
    nothing to evaluate (no arithmetic, no function call), so that applying any substitution
    leaves it unchanged — the reasoning engine skips such terms without looking inside.
    """

    __slots__ = ()
    _init_args: ClassVar[tuple[str, ...]] = ()

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        return by_constructor(self)

    ground: bool
    inert: bool
    loc: Loc | None


# Every integer up to 2**53 is exactly a Java double; a larger one is not.
_EXACT_INT: Final = 1 << 53


class Number(Term):
    """A number, which in Jason is a Java ``double``. An integral value up to 2**53 may be a
    Python ``int`` (the same value: lists index with it, it prints without a point); a larger
    ``int`` becomes the ``float`` a double would round it to (``2**70`` is
    ``1.1805916207174113E21``), so arithmetic gives Jason's results. ``1 == 1.0``."""

    __slots__ = ("loc", "value")
    _init_args: ClassVar[tuple[str, ...]] = ("value", "loc")
    ground = True
    inert = True

    def __init__(self, value: int | float, loc: Loc | None = None) -> None:
        if type(value) is int and not -_EXACT_INT <= value <= _EXACT_INT:
            value = _as_double(value)
        self.value: Final = value
        self.loc = loc

    def __eq__(self, other: object) -> bool:
        return type(other) is Number and self.value == other.value

    def __hash__(self) -> int:
        return hash(self.value)

    def __repr__(self) -> str:
        return f"Number({self.value!r})"


def _as_double(value: int) -> float:
    """The Java ``double`` nearest a (large) integer: infinite beyond the double range."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


class String(Term):
    """A string literal, written ``"..."``."""

    __slots__ = ("loc", "value")
    _init_args: ClassVar[tuple[str, ...]] = ("value", "loc")
    ground = True
    inert = True

    def __init__(self, value: str, loc: Loc | None = None) -> None:
        self.value: Final = value
        self.loc = loc

    def __eq__(self, other: object) -> bool:
        return type(other) is String and self.value == other.value

    def __hash__(self) -> int:
        return hash(("s", self.value))

    def __repr__(self) -> str:
        return f"String({self.value!r})"


def is_anonymous(name: str) -> bool:
    """True for ``_`` and ``_Name``: anonymous variables, each occurrence distinct."""
    return name[0] == "_"


class Var(Term):
    """A variable. ``annots`` holds annotations written on the variable (``X[source(a)]``)."""

    __slots__ = ("annots", "loc", "name", "negated", "ns")
    _init_args: ClassVar[tuple[str, ...]] = ("name", "annots", "negated", "ns", "loc")
    ground = False
    inert = False

    def __init__(
        self,
        name: str,
        annots: tuple[Term, ...] = (),
        negated: bool = False,
        ns: Term | None = None,
        loc: Loc | None = None,
    ) -> None:
        self.name: Final = name
        self.annots: Final = annots
        self.negated: Final = negated
        self.ns: Final = ns
        self.loc = loc

    @property
    def anonymous(self) -> bool:
        return self.name[0] == "_"

    def __eq__(self, other: object) -> bool:
        return (
            type(other) is Var
            and self.name == other.name
            and self.annots == other.annots
            and self.negated == other.negated
            and self.ns == other.ns
        )

    def __hash__(self) -> int:
        return hash(("v", self.name))

    def __repr__(self) -> str:
        return f"Var({self.name!r})"


class Struct(Term):
    """A literal or structure: ``ns::~functor(args)[annots]``; an atom has no args or annots.

    ``annots`` is kept sorted (by :func:`annotation_key`) and free of duplicates, as Jason keeps
    them, so annotation sets compare equal whatever order they were written in. Functors that
    contain a ``.`` name internal actions (``.print``) or functions (``math.sqrt``).
    """

    __slots__ = ("_hash", "annots", "args", "functor", "ground", "inert", "loc", "negated", "ns")
    _init_args: ClassVar[tuple[str, ...]] = ("functor", "args", "annots", "negated", "ns", "loc")

    def __init__(
        self,
        functor: str,
        args: tuple[Term, ...] = (),
        annots: tuple[Term, ...] = (),
        negated: bool = False,
        ns: Term | None = None,
        loc: Loc | None = None,
    ) -> None:
        self.functor: Final = functor
        self.args: Final = args
        self.annots: Final = annots
        self.negated: Final = negated
        self.ns: Final = ns
        self.loc = loc
        ground = inert = True
        for a in args:
            if not a.inert:
                inert = False
                if not a.ground:
                    ground = False
                    break
        if ground:
            for a in annots:
                if not a.inert:
                    inert = False
                    if not a.ground:
                        ground = False
                        break
        if ground and ns is not None and not ns.ground:
            ground = False
        self.ground = ground
        self.inert = ground and inert and "." not in functor
        self._hash: int | None = None

    @property
    def arity(self) -> int:
        return len(self.args)

    @property
    def is_atom(self) -> bool:
        return not self.args and not self.annots and not self.negated and self.ns is None

    @property
    def is_internal(self) -> bool:
        """True when the functor names an internal action or function (it contains a dot)."""
        return "." in self.functor

    def with_annots(self, annots: tuple[Term, ...]) -> Struct:
        """The same literal with ``annots`` (already sorted and de-duplicated)."""
        return Struct(self.functor, self.args, annots, self.negated, self.ns, self.loc)

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        return (
            type(other) is Struct
            and self.functor == other.functor
            and self.args == other.args
            and self.annots == other.annots
            and self.negated == other.negated
            and self.ns == other.ns
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = hash((self.functor, self.args, self.annots, self.negated, self.ns))
            self._hash = h
        return h

    def __repr__(self) -> str:
        parts = [repr(self.functor)]
        if self.args:
            parts.append(f"args={self.args!r}")
        if self.annots:
            parts.append(f"annots={self.annots!r}")
        if self.negated:
            parts.append("negated=True")
        if self.ns is not None:
            parts.append(f"ns={self.ns!r}")
        return f"Struct({', '.join(parts)})"


_ATOMS: dict[str, Struct] = {}


def atom(name: str) -> Struct:
    """The (interned) atom called ``name``."""
    a = _ATOMS.get(name)
    if a is None:
        a = _ATOMS[name] = Struct(name)
    return a


TRUE: Final = atom("true")
FALSE: Final = atom("false")


class ListTerm(Term):
    """A list ``[a, b | T]``: ``items`` then ``tail`` (``None`` for a proper list).

    A tail that is itself a list is merged into ``items`` at construction, so ``[a|[b]]`` and
    ``[a,b]`` are the same term.
    """

    __slots__ = ("_hash", "ground", "inert", "items", "loc", "tail")
    _init_args: ClassVar[tuple[str, ...]] = ("items", "tail", "loc")

    def __init__(
        self, items: tuple[Term, ...], tail: Term | None = None, loc: Loc | None = None
    ) -> None:
        while type(tail) is ListTerm:
            items = items + tail.items
            tail = tail.tail
        self.items: Final[tuple[Term, ...]] = items
        self.tail: Final[Term | None] = tail
        self.loc = loc
        ground = tail is None or tail.ground
        inert = ground
        if ground:
            for t in items:
                if not t.inert:
                    inert = False
                    if not t.ground:
                        ground = False
                        break
        self.ground = ground
        self.inert = inert
        self._hash: int | None = None

    def __eq__(self, other: object) -> bool:
        return self is other or (
            type(other) is ListTerm and self.items == other.items and self.tail == other.tail
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash(("l", self.items, self.tail))
        return h

    def __len__(self) -> int:
        return len(self.items)

    def __iter__(self) -> Iterator[Term]:
        return iter(self.items)

    def __repr__(self) -> str:
        if self.tail is None:
            return f"ListTerm({self.items!r})"
        return f"ListTerm({self.items!r}, tail={self.tail!r})"


NIL: Final = ListTerm(())


# --------------------------------------------------------------------------------------------
# Expressions (also terms: Jason evaluates them when a term is used)
# --------------------------------------------------------------------------------------------


class ArithOp(StrEnum):
    """Binary arithmetic operators, by their AgentSpeak spelling."""

    ADD = "+"
    SUB = "-"
    MUL = "*"
    DIV = "/"
    INTDIV = "div"
    MOD = "mod"
    POW = "**"


class RelOp(StrEnum):
    """Relational operators, by their AgentSpeak spelling."""

    LT = "<"
    LE = "<="
    GT = ">"
    GE = ">="
    EQ = "=="
    NE = "\\=="
    UNIFY = "="
    UNIV = "=.."


class ExprNode(Term):
    """Shared equality and hashing for expression nodes: their fields other than ``loc``."""

    __slots__ = ("_hash", "ground", "loc")
    _fields: ClassVar[tuple[str, ...]] = ()
    _hash: int | None
    inert = False

    def _key(self) -> tuple[object, ...]:
        return tuple(getattr(self, f) for f in self._fields)

    def __eq__(self, other: object) -> bool:
        return self is other or (type(other) is type(self) and self._key() == other._key())

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash((type(self).__name__, *self._key()))
        return h

    def __repr__(self) -> str:
        inner = ", ".join(f"{f}={getattr(self, f)!r}" for f in self._fields)
        return f"{type(self).__name__}({inner})"


class BinOp(ExprNode):
    """An arithmetic expression ``left op right``."""

    __slots__ = ("left", "op", "right")
    _init_args: ClassVar[tuple[str, ...]] = ("op", "left", "right", "loc")
    _fields = ("op", "left", "right")

    def __init__(self, op: ArithOp, left: Term, right: Term, loc: Loc | None = None) -> None:
        self.op: Final = op
        self.left: Final = left
        self.right: Final = right
        self.loc = loc
        self.ground = left.ground and right.ground
        self._hash: int | None = None


class UnaryMinus(ExprNode):
    """Arithmetic negation ``-operand``."""

    __slots__ = ("operand",)
    _init_args: ClassVar[tuple[str, ...]] = ("operand", "loc")
    _fields = ("operand",)

    def __init__(self, operand: Term, loc: Loc | None = None) -> None:
        self.operand: Final = operand
        self.loc = loc
        self.ground = operand.ground
        self._hash: int | None = None


class RelExpr(ExprNode):
    """A relational expression ``left op right`` (comparison, unification or ``=..``)."""

    __slots__ = ("left", "op", "right")
    _init_args: ClassVar[tuple[str, ...]] = ("op", "left", "right", "loc")
    _fields = ("op", "left", "right")

    def __init__(self, op: RelOp, left: Term, right: Term, loc: Loc | None = None) -> None:
        self.op: Final = op
        self.left: Final = left
        self.right: Final = right
        self.loc = loc
        self.ground = left.ground and right.ground
        self._hash: int | None = None


class And(ExprNode):
    """Conjunction ``left & right``."""

    __slots__ = ("left", "right")
    _init_args: ClassVar[tuple[str, ...]] = ("left", "right", "loc")
    _fields = ("left", "right")

    def __init__(self, left: Term, right: Term, loc: Loc | None = None) -> None:
        self.left: Final = left
        self.right: Final = right
        self.loc = loc
        self.ground = left.ground and right.ground
        self._hash: int | None = None


class Or(ExprNode):
    """Disjunction ``left | right``."""

    __slots__ = ("left", "right")
    _init_args: ClassVar[tuple[str, ...]] = ("left", "right", "loc")
    _fields = ("left", "right")

    def __init__(self, left: Term, right: Term, loc: Loc | None = None) -> None:
        self.left: Final = left
        self.right: Final = right
        self.loc = loc
        self.ground = left.ground and right.ground
        self._hash: int | None = None


class Not(ExprNode):
    """Negation as failure ``not operand``."""

    __slots__ = ("operand",)
    _init_args: ClassVar[tuple[str, ...]] = ("operand", "loc")
    _fields = ("operand",)

    def __init__(self, operand: Term, loc: Loc | None = None) -> None:
        self.operand: Final = operand
        self.loc = loc
        self.ground = operand.ground
        self._hash: int | None = None


Expr: TypeAlias = BinOp | UnaryMinus | RelExpr | And | Or | Not


# --------------------------------------------------------------------------------------------
# Plans and their bodies
# --------------------------------------------------------------------------------------------


class TriggerOp(StrEnum):
    """The operator of a triggering event."""

    ADD = "+"
    DEL = "-"
    GOAL_STATE = "^"


class TriggerType(StrEnum):
    """What a triggering event is about."""

    BELIEF = ""
    ACHIEVE = "!"
    TEST = "?"


class Trigger:
    """A triggering event ``+!g(X)``: operator, type and literal (a struct or a variable)."""

    __slots__ = ("_hash", "literal", "loc", "op", "type")
    _init_args: ClassVar[tuple[str, ...]] = ("op", "type", "literal", "loc")

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        return by_constructor(self)

    def __init__(
        self, op: TriggerOp, type: TriggerType, literal: Term, loc: Loc | None = None
    ) -> None:
        self.op: Final = op
        self.type: Final = type
        self.literal: Final = literal
        self.loc = loc
        self._hash: int | None = None

    @property
    def is_goal(self) -> bool:
        return self.type is not TriggerType.BELIEF

    @property
    def is_addition(self) -> bool:
        return self.op is TriggerOp.ADD

    def __eq__(self, other: object) -> bool:
        return self is other or (
            type(other) is Trigger
            and self.op is other.op
            and self.type is other.type
            and self.literal == other.literal
        )

    def __hash__(self) -> int:
        h = self._hash
        if h is None:
            h = self._hash = hash((self.op, self.type, self.literal))
        return h

    def __repr__(self) -> str:
        return f"Trigger({self.op.value}{self.type.value}, {self.literal!r})"


class DeedKind(StrEnum):
    """The kinds of simple body formula, by the prefix that introduces them."""

    ACTION = "action"  # move(up)
    INTERNAL_ACTION = "internal_action"  # .print(X)
    CONSTRAINT = "constraint"  # X > 3, X = Y + 1
    ACHIEVE = "!"
    ACHIEVE_NEW_FOCUS = "!!"
    TEST = "?"
    ADD_BEL = "+"
    ADD_BEL_NEW_FOCUS = "++"
    ADD_BEL_BEGIN = "+<"
    ADD_BEL_END = "+>"
    DEL_BEL = "-"
    DEL_BEL_NEW_FOCUS = "--"
    DEL_ADD_BEL = "-+"


class _Record:
    """Equality, hashing and repr over ``_fields`` (never ``loc``) for the plan-level nodes."""

    __slots__ = ()
    _init_args: ClassVar[tuple[str, ...]] = ()

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        return by_constructor(self)

    _fields: ClassVar[tuple[str, ...]] = ()

    def _key(self) -> tuple[object, ...]:
        return tuple(getattr(self, f) for f in self._fields)

    def __eq__(self, other: object) -> bool:
        return self is other or (type(other) is type(self) and self._key() == other._key())

    def __hash__(self) -> int:
        return hash((type(self).__name__, *self._key()))

    def __repr__(self) -> str:
        inner = ", ".join(f"{f}={getattr(self, f)!r}" for f in self._fields)
        return f"{type(self).__name__}({inner})"


class Deed(_Record):
    """A simple body formula: an action, an internal action, a goal, a query, a belief change
    or a constraint, applied to ``term``."""

    __slots__ = ("kind", "loc", "term")
    _init_args: ClassVar[tuple[str, ...]] = ("kind", "term", "loc")
    _fields = ("kind", "term")

    def __init__(self, kind: DeedKind, term: Term, loc: Loc | None = None) -> None:
        self.kind: Final = kind
        self.term: Final = term
        self.loc = loc


class If(_Record):
    """``if (c1) {b1} elif (c2) {b2} ... else {bn}``: guarded branches and an optional else."""

    __slots__ = ("branches", "else_body", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("branches", "else_body", "loc")
    _fields = ("branches", "else_body")

    def __init__(
        self,
        branches: tuple[tuple[Term, Body], ...],
        else_body: Body | None,
        loc: Loc | None = None,
    ) -> None:
        self.branches: Final = branches
        self.else_body: Final = else_body
        self.loc = loc


class While(_Record):
    """``while (c) {body}``: the condition is re-evaluated, with fresh bindings, each time."""

    __slots__ = ("body", "condition", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("condition", "body", "loc")
    _fields = ("condition", "body")

    def __init__(self, condition: Term, body: Body, loc: Loc | None = None) -> None:
        self.condition: Final = condition
        self.body: Final = body
        self.loc = loc


class For(_Record):
    """``for (c) {body}``: the body runs once for each solution of the condition."""

    __slots__ = ("body", "condition", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("condition", "body", "loc")
    _fields = ("condition", "body")

    def __init__(self, condition: Term, body: Body, loc: Loc | None = None) -> None:
        self.condition: Final = condition
        self.body: Final = body
        self.loc = loc


class Fork(_Record):
    """``b1 |&| b2`` (``join="and"``: all branches) or ``b1 ||| b2`` (``"or"``: the first)."""

    __slots__ = ("branches", "join", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("join", "branches", "loc")
    _fields = ("join", "branches")

    def __init__(self, join: str, branches: tuple[Body, ...], loc: Loc | None = None) -> None:
        self.join: Final = join
        self.branches: Final = branches
        self.loc = loc


Formula: TypeAlias = Deed | If | While | For | Fork
Body: TypeAlias = tuple[Formula, ...]


class Plan(_Record):
    """``@label[annots] trigger : context <: goal_condition <- body.`` plus JasonER sub-plans.

    ``label`` is the label's name (a variable in plan terms), ``None`` when absent. ``context``
    is ``None`` when the plan has none; ``: true`` is kept as written.
    """

    __slots__ = (
        "annots",
        "body",
        "context",
        "goal_condition",
        "label",
        "loc",
        "subplans",
        "trigger",
    )
    _init_args: ClassVar[tuple[str, ...]] = (
        "trigger",
        "context",
        "body",
        "label",
        "annots",
        "goal_condition",
        "subplans",
        "loc",
    )
    _fields = ("label", "annots", "trigger", "context", "goal_condition", "body", "subplans")

    def __init__(
        self,
        trigger: Trigger,
        context: Term | None = None,
        body: Body = (),
        label: str | Var | None = None,
        annots: tuple[Term, ...] = (),
        goal_condition: Term | None = None,
        subplans: tuple[Plan, ...] = (),
        loc: Loc | None = None,
    ) -> None:
        self.trigger: Final = trigger
        self.context: Final = context
        self.body: Final = body
        self.label: Final = label
        self.annots: Final = annots
        self.goal_condition: Final = goal_condition
        self.subplans: Final = subplans
        self.loc = loc


class Rule(_Record):
    """A rule ``head :- body.`` (Prolog-like clause used by queries)."""

    __slots__ = ("body", "head", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("head", "body", "loc")
    _fields = ("head", "body")

    def __init__(self, head: Struct, body: Term, loc: Loc | None = None) -> None:
        self.head: Final = head
        self.body: Final = body
        self.loc = loc


class CodeTerm(Term):
    """A plan, trigger, plan body or rule written as a term in braces (``{ +!g <- a }``).

    ``bare``: a body taken out of a plan or of a longer body by unification (``B`` of
    ``{+!g <- B}``, ``H`` of ``{H; T}``), which Jason's ``toString`` shows without braces (its
    ``PlanBodyImpl.isTerm`` is false); it takes no part in equality."""

    __slots__ = ("bare", "code", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("code", "loc", "bare")
    _fields = ("code",)
    ground = False
    inert = False

    def __init__(
        self, code: Plan | Trigger | Body | Rule, loc: Loc | None = None, bare: bool = False
    ) -> None:
        self.code: Final = code
        self.loc = loc
        self.bare = bare

    # _Record's methods written out: a compiled (mypyc) class has one base class
    def __eq__(self, other: object) -> bool:
        return self is other or (type(other) is CodeTerm and self.code == other.code)

    def __hash__(self) -> int:
        return hash(("CodeTerm", self.code))

    def __repr__(self) -> str:
        return f"CodeTerm(code={self.code!r})"

    def as_trigger(self) -> Trigger | None:
        """The triggering event this term names, if it names one: ``{+!g}`` is read as a
        trigger; ``{+b}`` and ``{-b}`` read as bodies of one belief change, which in an event
        position (``.wait({+b})``, ``safety({+b})``) mean the events ``+b`` and ``-b``."""
        code = self.code
        if isinstance(code, Trigger):
            return code
        if isinstance(code, tuple) and len(code) == 1 and isinstance(code[0], Deed):
            deed = code[0]
            op = {DeedKind.ADD_BEL: TriggerOp.ADD, DeedKind.DEL_BEL: TriggerOp.DEL}.get(deed.kind)
            if op is not None:
                return Trigger(op, TriggerType.BELIEF, deed.term, self.loc)
        return None


class Goal(_Record):
    """An initial goal ``!g.``."""

    __slots__ = ("literal", "loc")
    _init_args: ClassVar[tuple[str, ...]] = ("literal", "loc")
    _fields = ("literal",)

    def __init__(self, literal: Struct, loc: Loc | None = None) -> None:
        self.literal: Final = literal
        self.loc = loc


class Directive(_Record):
    """``{ name(args)[annots] }``, or a ``{ begin name(args) } items { end }`` block.

    For ``include`` the parser stores the included file's program in ``included`` (the path
    it resolved to is ``included.source``); it takes no part in equality.
    """

    __slots__ = ("annots", "args", "included", "items", "loc", "name")
    _init_args: ClassVar[tuple[str, ...]] = ("name", "args", "annots", "items", "included", "loc")
    _fields = ("name", "args", "annots", "items")

    def __init__(
        self,
        name: str,
        args: tuple[Term, ...] = (),
        annots: tuple[Term, ...] = (),
        items: tuple[Item, ...] | None = None,
        included: Program | None = None,
        loc: Loc | None = None,
    ) -> None:
        self.name: Final = name
        self.args: Final = args
        self.annots: Final = annots
        self.items: Final = items
        self.included: Final = included
        self.loc = loc


Item: TypeAlias = Struct | Rule | Goal | Plan | Directive


class Program(_Record):
    """A parsed source file: its items in source order (beliefs, rules, goals, plans,
    directives). Use :meth:`components` for the program with includes expanded."""

    __slots__ = ("items", "source")
    _init_args: ClassVar[tuple[str, ...]] = ("items", "source")
    _fields = ("items",)

    def __init__(self, items: tuple[Item, ...], source: str = "<string>") -> None:
        self.items: Final = items
        self.source: Final = source

    def components(self) -> Iterator[Item]:
        """Every belief, rule, goal and plan, with includes and blocks expanded in place, plus
        the directives that are not includes (e.g. ``register_function``)."""
        yield from _expand(self.items)

    @property
    def plans(self) -> tuple[Plan, ...]:
        return tuple(i for i in self.components() if isinstance(i, Plan))

    @property
    def beliefs(self) -> tuple[Struct, ...]:
        return tuple(i for i in self.components() if isinstance(i, Struct))

    @property
    def rules(self) -> tuple[Rule, ...]:
        return tuple(i for i in self.components() if isinstance(i, Rule))

    @property
    def goals(self) -> tuple[Goal, ...]:
        return tuple(i for i in self.components() if isinstance(i, Goal))


def _expand(items: tuple[Item, ...]) -> Iterator[Item]:
    for item in items:
        if isinstance(item, Directive):
            if item.included is not None:
                yield from _expand(item.included.items)
            elif item.items is not None:
                yield item
                yield from _expand(item.items)
            else:
                yield item
        else:
            yield item
