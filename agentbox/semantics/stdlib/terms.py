"""Type tests and conversions of terms: ``.atom``, ``.number``, ``.string``, ``.structure``,
``.literal``, ``.list``, ``.ground``, ``.type``, ``.term2string``, ``.namespace``.

Also the helpers the other families share: argument-count checks and Jason's error texts
(``Wrong argument for internal action '.nth': ...``, error kind ``wrong_arguments``), and
``plain_text``, the text Jason uses for a term where a string is expected.

Arguments are instantiated with ``resolve`` first, so a variable bound to a term is tested as
that term; a free variable is of type ``free`` only.
"""

from __future__ import annotations

from collections.abc import Iterator

from agentbox.lang.ast import (
    CodeTerm,
    ListTerm,
    Number,
    Rule,
    String,
    Struct,
    Term,
    Var,
    atom,
    is_literal_atom,
)
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import jason_text
from agentbox.semantics.code import code_terms
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.logic import Query
from agentbox.semantics.registry import internal_action
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = [
    "check_arity",
    "is_atom",
    "is_literal",
    "is_structure",
    "number_value",
    "object_kind",
    "plain_text",
    "show",
    "wrong_argument",
]


# ---- shared helpers ---------------------------------------------------------------------------


def show(t: Term) -> str:
    """A term as Jason's ``toString`` writes it (strings quoted, expressions in parentheses)."""
    return jason_text(t)


def plain_text(t: Term) -> str:
    """The text of a term where Jason wants a string: a string's characters, an atom's name
    without quotes, any other term as written."""
    if type(t) is String:
        return t.value
    if type(t) is Struct and is_atom(t) and t.ns is None:
        return t.functor
    return jason_text(t)


def number_value(t: Term) -> int | float:
    """The value of a term already known to be a :class:`Number`."""
    assert isinstance(t, Number)
    return t.value


def wrong_argument(name: str, reason: str) -> ReasoningError:
    """Jason's ``JasonException.createWrongArgument``: kind ``wrong_arguments``."""
    return ReasoningError(
        "wrong_arguments", f"Wrong argument for internal action '{name}': {reason}"
    )


def check_arity(name: str, args: tuple[Term, ...], low: int, high: int | None = None) -> None:
    """Raise Jason's ``wrong_arguments`` error unless ``low <= len(args) <= high``."""
    high = low if high is None else high
    if low <= len(args) <= high:
        return
    if low == high:
        expected = " One argument is expected." if low == 1 else f" {low} arguments are expected."
    else:
        expected = f" From {low} to {high} arguments are expected."
    raise ReasoningError(
        "wrong_arguments",
        f"The internal action '{name}' has not received the required number of argument(s).{expected}",
    )


def object_kind(t: Term) -> str | None:
    """``set``, ``queue`` or ``map`` for a reference made by ``.set``/``.queue``/``.map``
    (see :mod:`agentbox.semantics.stdlib.collections`), else None."""
    if type(t) is Struct:
        s: Struct = t
        if (
            s.functor in _OBJECT_FUNCTORS
            and len(s.args) == 1
            and type(s.args[0]) is Number
            and not s.annots
        ):
            return _OBJECT_FUNCTORS[s.functor]
    return None


_OBJECT_FUNCTORS = {"'$set'": "set", "'$queue'": "queue", "'$map'": "map"}


def is_atom(t: Term) -> bool:
    """Jason's ``isAtom``: a positive literal without arguments or annotations (``a``,
    ``ns::a``)."""
    if type(t) is not Struct:
        return False
    s: Struct = t
    return not s.args and not s.annots and not s.negated


def is_literal(t: Term) -> bool:
    """Jason's ``isLiteral``: atoms and ``[~]p(args)[annots]``, and plan terms (``{+!g <- a}``,
    ``{a :- b}``, ``{a; b}``: Java ``Structure``s); not lists, strings, numbers."""
    return (type(t) is Struct and object_kind(t) is None) or type(t) is CodeTerm


def is_structure(t: Term) -> bool:
    """Jason's ``isStructure``: literals with arguments, annotations or ``~``, and lists; an
    atom is not a structure (Jason's ``Atom`` class) unless it is one Jason's parser keeps a
    literal (``Z = atom``: :func:`~agentbox.lang.ast.is_literal_atom`); plan terms are."""
    if type(t) is ListTerm or type(t) is CodeTerm:  # plan terms are Java Structures
        return True
    return type(t) is Struct and (not is_atom(t) or is_literal_atom(t)) and object_kind(t) is None


def _test(s: Subst, ok: bool) -> Iterator[Subst]:
    return iter((s,)) if ok else iter(())


def _one(name: str, args: tuple[Term, ...], s: Subst, q: Query) -> Term:
    check_arity(name, args, 1)
    return resolve(args[0], s, q)


# ---- type tests -------------------------------------------------------------------------------


@internal_action(".atom")
def atom_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.atom(+T)``: T is an atom (``a``; not ``a(1)``, ``~a``, ``a[x]``, numbers, strings)."""
    return _test(s, is_atom(_one(".atom", args, s, q)))


@internal_action(".number")
def number(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.number(+T)``: T is a number."""
    return _test(s, type(_one(".number", args, s, q)) is Number)


@internal_action(".string")
def string(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.string(+T)``: T is a string (``"s"``)."""
    return _test(s, type(_one(".string", args, s, q)) is String)


@internal_action(".structure")
def structure(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.structure(+T)``: T is a structure: ``p(1)``, ``~p``, ``p[a]``, ``[a,b]``, ``[]``.
    Numbers, strings, free variables and (as in Jason 3's ``Atom`` class) plain atoms are not."""
    return _test(s, is_structure(_one(".structure", args, s, q)))


@internal_action(".literal")
def literal(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.literal(+T)``: T is a literal: ``p``, ``p(1)``, ``~p(1)``, ``p(1)[a]`` (not lists)."""
    return _test(s, is_literal(_one(".literal", args, s, q)))


@internal_action(".list")
def list_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.list(+T)``: T is a list (``[]``, ``[a,b]``, ``[a|T]``)."""
    return _test(s, type(_one(".list", args, s, q)) is ListTerm)


@internal_action(".ground")
def ground(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.ground(+T)``: T has no free variable (a plan term neither, as Jason's ``isGround``;
    a rule term never is)."""
    return _test(s, is_ground(_one(".ground", args, s, q)))


def is_ground(t: Term) -> bool:
    """Jason's ``isGround``: no free variable; for a plan term, none in its code (a rule term
    is never ground: Jason's ``Rule`` does not say so)."""
    if type(t) is CodeTerm:
        if isinstance(t.code, Rule):
            return False
        return all(x.ground for x in code_terms(t))
    return t.ground


def type_names(t: Term) -> list[str]:
    """Jason's ``.type`` answers for ``t``, from the most primitive to the least."""
    kinds: list[str] = []
    obj = object_kind(t)
    tt = type(t)
    if tt is Number:
        kinds.append("number")
    if is_atom(t):
        kinds.append("atom")
    if is_literal(t):
        kinds.append("literal")
    if tt is String:
        kinds.append("string")
    if tt is ListTerm:
        kinds.append("list")
    if obj == "set":
        kinds.append("set")
    if obj == "map":
        kinds.append("map")
    if is_structure(t):
        kinds.append("structure")
    if isinstance(t, CodeTerm):
        code = t.code
        if isinstance(code, Rule):
            kinds.append("rule")
        elif isinstance(code, tuple):
            kinds.append("plan")
    if obj == "queue":
        kinds.append("queue")
    if is_ground(t):
        kinds.append("ground")
    if tt is Var:
        kinds.append("free")
    return kinds


@internal_action(".type")
def type_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.type(+T, ?Type)``: Type is one of T's types: ``number atom literal string list set
    map structure rule plan queue ground free``; backtracks over them in that order when Type
    is free (``.type(b,T)`` gives ``atom``, ``literal``, ``ground``)."""
    check_arity(".type", args, 2)
    t = resolve(args[0], s, q)
    want = resolve(args[1], s, q)
    names = type_names(t)
    if type(want) is not Var:
        if type(want) is Struct and is_atom(want) and want.functor in names:
            yield s
        return
    for name in names:
        s1 = unify(want, atom(name), s, q)
        if s1 is not None:
            yield s1


# ---- conversions ------------------------------------------------------------------------------


@internal_action(".term2string")
def term2string(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.term2string(?T, ?S)``: S is the string of term T (``.term2string(b,S)`` gives
    ``"b"``), or T the term read from string S (``.term2string(T,"10")`` gives the number 10).
    With both bound it checks that T's text is S; with both free it is an error."""
    check_arity(".term2string", args, 2)
    t = resolve(args[0], s, q)
    text = resolve(args[1], s, q)
    t_free = type(t) is Var
    if not t_free and type(text) is String:
        if jason_text(t) == text.value:
            yield s
        return
    if not t_free and type(text) is Var:
        s1 = unify(String(jason_text(t)), text, s, q)
        if s1 is not None:
            yield s1
        return
    if t_free and type(text) is String:
        source: str = text.value
        try:
            parsed = parse_term(source)
        except AgentSpeakSyntaxError as e:
            raise ReasoningError(
                INTERNAL_ACTION, f'.term2string: "{source}" is not a term: {e.message}'
            ) from None
        s1 = unify(t, parsed, s, q)
        if s1 is not None:
            yield s1
        return
    raise ReasoningError(INTERNAL_ACTION, "invalid case of term2string")


# ---- name spaces ------------------------------------------------------------------------------

DEFAULT_NS = atom("default")


def namespaces(q: Query) -> list[Term]:
    """The name spaces of the belief base: ``default`` first, then those of beliefs and rules
    in the base's order."""
    out: list[Term] = [DEFAULT_NS]
    for item in q.beliefs:
        head = item.head if isinstance(item, Rule) else item
        ns = head.ns
        if ns is not None and ns not in out:
            out.append(ns)
    return out


@internal_action(".namespace")
def namespace(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.namespace(?NS)``: NS is a name space of the belief base (``default`` or the ``ns``
    of some ``ns::belief``); backtracks over them when NS is free."""
    check_arity(".namespace", args, 1)
    ns = resolve(args[0], s, q)
    if type(ns) is not Var and not is_atom(ns):
        raise wrong_argument(".namespace", "first argument must be an atom or variable.")
    for candidate in namespaces(q):
        s1 = unify(ns, candidate, s, q)
        if s1 is not None:
            yield s1
            if type(ns) is not Var:
                return
