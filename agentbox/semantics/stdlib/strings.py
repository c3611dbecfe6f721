"""Strings: ``.substring``, ``.upper_case``, ``.lower_case``, ``.replace``.

The actions Jason shares between lists and strings (``.length``, ``.concat``, ``.delete``,
``.reverse``, ``.nth``, ``.prefix``, ``.suffix``) are in :mod:`agentbox.semantics.stdlib.lists`;
``.string`` and ``.term2string`` in :mod:`agentbox.semantics.stdlib.terms`.

Where Jason takes "any term", a term that is not a string stands for its text (an atom for its
name, other terms as written). ``.replace`` (and ``.delete`` on strings) use regular
expressions, as Java's ``String.replaceAll``; Python's ``re`` reads Java's common syntax the
same way, and the replacement's ``$1`` group references and ``\\`` escapes are read as Java
reads them.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator

from agentbox.lang.ast import Number, String, Term, Var
from agentbox.semantics.errors import INTERNAL_ACTION, UNKNOWN, ReasoningError
from agentbox.semantics.logic import Query
from agentbox.semantics.registry import internal_action
from agentbox.semantics.stdlib.terms import (
    check_arity,
    plain_text,
    show,
    wrong_argument,
)
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = ["java_replacement"]


def _text(t: Term) -> str:
    return plain_text(t)


@internal_action(".substring")
def substring(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.substring(+Sub, +S)``: the text of Sub occurs in the text of S.
    ``.substring(+Sub, +S, ?P)``: P is a position (from 0) where it occurs; backtracks over
    every occurrence in order (``.substring("a","abbacca",X)`` gives 0, 3, 6); a fourth
    argument is then the position of the occurrence's last character.
    ``.substring(-Sub, +S, +Start)`` and ``.substring(-Sub, +S, +Start, +End)``: Sub is the
    text of S from Start (to End, excluded); with the second argument free and the first
    bound, the other way round (``.substring("abcdef", X, 2, 4)`` gives ``"cd"``), as
    jason/stdlib/substring.java."""
    check_arity(".substring", args, 2, 4)
    a = [resolve(x, s, q) for x in args]
    sub, whole = _text(a[0]), _text(a[1])
    if len(args) == 2:
        return iter((s,)) if sub in whole else iter(())
    start = a[2]
    if start.ground and type(start) is Number:
        for free, text in ((0, whole), (1, sub)):
            if type(a[free]) is Var:
                end = a[3] if len(a) == 4 and type(a[3]) is Number else None
                part = _slice(text, int(start.value), len(text) if end is None else int(end.value))
                return _one(unify(args[free], String(part), s, q))
    return _occurrences(sub, whole, args[2], args[3] if len(args) == 4 else None, s, q)


def _slice(text: str, start: int, end: int) -> str:
    """Java's ``String.substring(start, end)``, which rejects indices out of the text."""
    if not 0 <= start <= end <= len(text):
        raise ReasoningError(
            UNKNOWN, f".substring: begin {start}, end {end}, length {len(text)} (out of range)"
        )
    return text[start:end]


def _one(s1: Subst | None) -> Iterator[Subst]:
    return iter(()) if s1 is None else iter((s1,))


def _occurrences(
    sub: str, whole: str, pos: Term, last: Term | None, s: Subst, q: Query
) -> Iterator[Subst]:
    i = 0
    while i < len(whole):
        i = whole.find(sub, i)
        if i < 0:
            return
        s1 = unify(pos, Number(i), s, q)
        if s1 is not None and last is not None:
            s1 = unify(last, Number(i - 1 + len(sub)), s1, q)
        if s1 is not None:
            yield s1
        i += 1


def _case(
    name: str, convert: Callable[[str], str], args: tuple[Term, ...], s: Subst, q: Query
) -> Iterator[Subst]:
    check_arity(name, args, 2)
    s1 = unify(String(convert(_text(resolve(args[0], s, q)))), args[1], s, q)
    return iter(()) if s1 is None else iter((s1,))


@internal_action(".upper_case")
def upper_case(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.upper_case(+S, ?U)``: U is the text of S in upper case
    (``.upper_case("CArtAgO",X)`` gives ``"CARTAGO"``)."""
    return _case(".upper_case", str.upper, args, s, q)


@internal_action(".lower_case")
def lower_case(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.lower_case(+S, ?L)``: L is the text of S in lower case
    (``.lower_case("CArtAgO",X)`` gives ``"cartago"``)."""
    return _case(".lower_case", str.lower, args, s, q)


def java_replacement(repl: str) -> Callable[[re.Match[str]], str]:
    """A ``re.sub`` replacement function reading ``repl`` as Java's ``replaceAll`` does:
    ``$n`` is group n, ``\\x`` is the character x."""

    def expand(m: re.Match[str]) -> str:
        out: list[str] = []
        i = 0
        while i < len(repl):
            c = repl[i]
            if c == "\\" and i + 1 < len(repl):
                out.append(repl[i + 1])
                i += 2
            elif c == "$" and i + 1 < len(repl) and repl[i + 1].isdigit():
                j = i + 1
                while j < len(repl) and repl[j].isdigit():
                    j += 1
                out.append(m.group(int(repl[i + 1 : j])) or "")
                i = j
            else:
                out.append(c)
                i += 1
        return "".join(out)

    return expand


@internal_action(".replace")
def replace(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.replace(+S, +Old, +New, ?R)``: R is the text of S with every match of the regular
    expression Old replaced by New (``.replace("banana","a","o",X)`` gives ``"bonono"``)."""
    check_arity(".replace", args, 4)
    a = tuple(resolve(x, s, q) for x in args)
    for i, which in ((1, "second"), (2, "third")):
        if type(a[i]) is not String:
            raise wrong_argument(
                ".replace", f"the {which} argument must be a string (not '{show(a[i])}')"
            )
    old = plain_text(a[1])
    new = plain_text(a[2])
    try:
        pattern = re.compile(old)
    except re.error as e:
        raise ReasoningError(
            INTERNAL_ACTION, f".replace: '{old}' is not a valid regular expression: {e}"
        ) from None
    try:
        result = pattern.sub(java_replacement(new), _text(a[0]))
    except (IndexError, re.error) as e:
        raise ReasoningError(INTERNAL_ACTION, f".replace: bad replacement '{new}': {e}") from None
    s1 = unify(String(result), args[3], s, q)
    return iter(()) if s1 is None else iter((s1,))
