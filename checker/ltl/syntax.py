"""LTL formula trees: immutable, hashable nodes shared by the parser, simplifier and translator.

Conjunction and disjunction are n-ary with their operands kept sorted and free of duplicates, so
two formulas that differ only by the order of their operands compare equal.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

ATOM_NAME = re.compile(r"[a-z_][A-Za-z0-9_.]*(\(.*\))?\Z", re.DOTALL)


class Formula:
    """Base class of all formula nodes; printing gives text that the parser reads back."""

    __slots__ = ()

    def __str__(self) -> str:
        return render(self)

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {render(self)}>"

    def __invert__(self) -> Formula:
        return Not(self)

    def __and__(self, other: Formula) -> Formula:
        return conj(self, other)

    def __or__(self, other: Formula) -> Formula:
        return disj(self, other)


@dataclass(frozen=True, slots=True, repr=False)
class Const(Formula):
    """`true` or `false`."""

    value: bool


@dataclass(frozen=True, slots=True, repr=False)
class Atom(Formula):
    """An atomic proposition, evaluated by the transition system."""

    name: str


@dataclass(frozen=True, slots=True, repr=False)
class Not(Formula):
    arg: Formula


@dataclass(frozen=True, slots=True, repr=False)
class And(Formula):
    """Conjunction of two or more sorted, distinct operands (build it with `conj`)."""

    args: tuple[Formula, ...]


@dataclass(frozen=True, slots=True, repr=False)
class Or(Formula):
    """Disjunction of two or more sorted, distinct operands (build it with `disj`)."""

    args: tuple[Formula, ...]


@dataclass(frozen=True, slots=True, repr=False)
class Implies(Formula):
    left: Formula
    right: Formula


@dataclass(frozen=True, slots=True, repr=False)
class Iff(Formula):
    left: Formula
    right: Formula


@dataclass(frozen=True, slots=True, repr=False)
class Next(Formula):
    arg: Formula


@dataclass(frozen=True, slots=True, repr=False)
class Finally(Formula):
    arg: Formula


@dataclass(frozen=True, slots=True, repr=False)
class Globally(Formula):
    arg: Formula


@dataclass(frozen=True, slots=True, repr=False)
class Until(Formula):
    left: Formula
    right: Formula


@dataclass(frozen=True, slots=True, repr=False)
class Release(Formula):
    left: Formula
    right: Formula


@dataclass(frozen=True, slots=True, repr=False)
class WeakUntil(Formula):
    left: Formula
    right: Formula


TRUE = Const(True)
FALSE = Const(False)


def sort_key(f: Formula) -> tuple[int, str]:
    """A total order on formulas: by kind first, then by printed text."""
    return (_KIND_ORDER[type(f)], render(f))


def conj(*parts: Formula) -> Formula:
    """Conjunction of `parts`, flattened, deduplicated and sorted; no simplification beyond that."""
    return _nary(And, parts, TRUE)


def disj(*parts: Formula) -> Formula:
    """Disjunction of `parts`, flattened, deduplicated and sorted; no simplification beyond that."""
    return _nary(Or, parts, FALSE)


def _nary(kind: type[And] | type[Or], parts: tuple[Formula, ...], unit: Const) -> Formula:
    flat: set[Formula] = set()
    for p in parts:
        if isinstance(p, kind):
            flat.update(p.args)
        else:
            flat.add(p)
    flat.discard(unit)
    if not flat:
        return unit
    if len(flat) == 1:
        return next(iter(flat))
    return kind(tuple(sorted(flat, key=sort_key)))


def atoms(f: Formula) -> frozenset[str]:
    """Names of the atomic propositions occurring in `f`."""
    found: set[str] = set()
    stack = [f]
    while stack:
        g = stack.pop()
        if isinstance(g, Atom):
            found.add(g.name)
        else:
            stack.extend(children(g))
    return frozenset(found)


def children(f: Formula) -> tuple[Formula, ...]:
    """Direct subformulas of `f`, left to right."""
    if isinstance(f, (Not, Next, Finally, Globally)):
        return (f.arg,)
    if isinstance(f, (And, Or)):
        return f.args
    if isinstance(f, (Implies, Iff, Until, Release, WeakUntil)):
        return (f.left, f.right)
    return ()


def is_propositional(f: Formula) -> bool:
    """True when `f` has no temporal operator."""
    if isinstance(f, (Next, Finally, Globally, Until, Release, WeakUntil)):
        return False
    return all(is_propositional(c) for c in children(f))


def size(f: Formula) -> int:
    """Number of nodes in the formula tree."""
    return 1 + sum(size(c) for c in children(f))


# Printing --------------------------------------------------------------------------------------

_KIND_ORDER: dict[type, int] = {
    Const: 0,
    Atom: 1,
    Not: 2,
    Next: 3,
    Finally: 4,
    Globally: 5,
    Until: 6,
    Release: 7,
    WeakUntil: 8,
    And: 9,
    Or: 10,
    Implies: 11,
    Iff: 12,
}

# Binding strength used when printing; higher binds tighter (matches the parser's precedence).
_PREC_IFF, _PREC_IMPLIES, _PREC_OR, _PREC_AND, _PREC_TEMPORAL, _PREC_UNARY = range(1, 7)

_BINARY_SYMBOL: dict[type, str] = {Until: "U", Release: "R", WeakUntil: "W"}
_UNARY_SYMBOL: dict[type, str] = {Not: "!", Next: "X ", Finally: "F ", Globally: "G "}


def atom_text(name: str) -> str:
    """How an atom is written in a formula: bare when the grammar allows, else double-quoted."""
    if name not in ("true", "false") and ATOM_NAME.match(name) and _balanced_call(name):
        return name
    escaped = name.replace("\\", "\\\\").replace('"', '\\"')
    return f'"{escaped}"'


def _balanced_call(name: str) -> bool:
    paren = name.find("(")
    if paren < 0:
        return True
    depth = 0
    in_quote = False
    i = paren
    while i < len(name):
        c = name[i]
        if in_quote:
            if c == "\\":
                i += 1
            elif c == '"':
                in_quote = False
        elif c == '"':
            in_quote = True
        elif c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return i == len(name) - 1 and not any(ch.isspace() for ch in _unquoted(name))
        i += 1
    return False


def _unquoted(text: str) -> str:
    return re.sub(r'"(\\.|[^"\\])*"', "", text)


def render(f: Formula) -> str:
    """Formula text in this package's syntax, with as few parentheses as precedence allows."""
    return _render(f, 0)


def _render(f: Formula, context: int) -> str:
    if isinstance(f, Const):
        return "true" if f.value else "false"
    if isinstance(f, Atom):
        return atom_text(f.name)
    if isinstance(f, (Not, Next, Finally, Globally)):
        return _UNARY_SYMBOL[type(f)] + _render(f.arg, _PREC_UNARY)
    prec: int
    if isinstance(f, (And, Or)):
        prec = _PREC_AND if isinstance(f, And) else _PREC_OR
        sep = " & " if isinstance(f, And) else " | "
        text = sep.join(_render(a, prec + 1) for a in f.args)
    elif isinstance(f, (Until, Release, WeakUntil)):
        prec = _PREC_TEMPORAL
        sym = _BINARY_SYMBOL[type(f)]
        text = f"{_render(f.left, prec + 1)} {sym} {_render(f.right, prec)}"
    elif isinstance(f, Implies):
        prec = _PREC_IMPLIES
        text = f"{_render(f.left, prec + 1)} -> {_render(f.right, prec)}"
    elif isinstance(f, Iff):
        prec = _PREC_IFF
        text = f"{_render(f.left, prec + 1)} <-> {_render(f.right, prec)}"
    else:
        raise TypeError(f"not a formula: {f!r}")
    return f"({text})" if prec < context else text
