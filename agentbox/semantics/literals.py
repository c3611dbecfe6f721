"""The literals a plan body posts as events, and how terms and triggers are shown in errors.

A goal or belief posted by a body formula is instantiated, its free variables renamed ``#1``...
(so that they cannot clash with the plan that handles it) and annotated ``source(self)``.
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import ListTerm, Struct, Term, Var
from agentbox.lang.order import sorted_annots
from agentbox.lang.printer import format_term
from agentbox.semantics.beliefs import SOURCE_SELF, has_source
from agentbox.semantics.compile import compile_builder
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import Query
from agentbox.semantics.terms import FRESH, Subst, free_vars, substitute

__all__ = [
    "event_literal",
    "fresh_names",
    "fresh_var",
    "goal_literal",
    "is_canonical",
    "loc_of",
    "name_anonymous",
    "show",
]


def fresh_names(names: list[str] | tuple[str, ...]) -> dict[str, Term]:
    """The canonical renaming of an event's free variables: ``#1``, ``#2``... in order."""
    return {n: fresh_var(i) for i, n in enumerate(names, 1)}


_FRESH_VARS: list[Var] = [Var(f"{FRESH}{i}") for i in range(65)]


def fresh_var(i: int) -> Var:
    """The fresh variable ``#i`` (shared: terms are immutable)."""
    if i < len(_FRESH_VARS):
        return _FRESH_VARS[i]
    return Var(f"{FRESH}{i}")


_CANONICAL: tuple[str, ...] = tuple(f"{FRESH}{i}" for i in range(1, 65))


def is_canonical(names: tuple[str, ...]) -> bool:
    """The names are already ``#1``, ``#2``... in order: renaming them changes nothing (a
    tail call passing its caller's unbound variable on, ``!fact(N-1, F*N, R)``)."""
    return names == _CANONICAL[: len(names)]


_SELF_ONLY: tuple[Term, ...] = (SOURCE_SELF,)  # variable length: mypyc keeps its identity


_BUILDERS: dict[int, tuple[Term, Any]] = {}
_MAX_BUILDERS = 4096


def _builder(term: Term) -> Any:
    """The compiled instantiation of a body formula's term as an event literal (cached by
    identity): a literal written without annotations gets ``source(self)`` as it is built."""
    entry = _BUILDERS.get(id(term))
    if entry is None or entry[0] is not term:
        if len(_BUILDERS) >= _MAX_BUILDERS:  # terms built at run time (``?b`` posted) come and go
            _BUILDERS.clear()
        plain = type(term) is Struct and not term.annots
        entry = _BUILDERS[id(term)] = (term, compile_builder(term, _SELF_ONLY if plain else ()))
    return entry[1]


def event_literal(term: Term, s: Subst, q: Query) -> Struct:
    """The literal of a goal or belief event posted by a body formula: instantiated, its free
    variables renamed ``#1``... so that they cannot clash with the plan that handles it, and
    annotated ``source(self)`` unless it names a source."""
    return goal_literal(term, s, q)[0]


_NO_NAMES: tuple[str, ...] = ()


def goal_literal(term: Term, s: Subst, q: Query) -> tuple[Struct, tuple[str, ...]]:
    """:func:`event_literal`, with the free variables of the instantiated term, in order
    (the names the event renamed ``#1``...: see ``kernel.call_names``)."""
    entry = _BUILDERS.get(id(term))
    lit = (entry[1] if entry is not None and entry[0] is term else _builder(term))(s, q)
    if type(lit) is not Struct:
        raise ReasoningError(
            "body_var_without_value" if type(lit) is Var else "body_var_not_literal",
            f"{show(lit)} is not a literal",
        )
    names: tuple[str, ...] | None
    if lit.ground:
        names = _NO_NAMES
    else:
        names = _arg_vars(lit) if lit.annots is _SELF_ONLY and lit.ns is None else None
        if names is None:
            names = tuple(free_vars(lit))
        if names != _CANONICAL[: len(names)]:
            lit = substitute(lit, fresh_names(names))
    if lit.annots is _SELF_ONLY:  # attached by the builder
        return lit, names
    return _with_source(lit), names


def _arg_vars(lit: Struct) -> tuple[str, ...] | None:
    """``free_vars(lit)`` for a literal (with ground annotations) whose arguments are ground or
    plain variables, as ``!fact(N - 1, N * A, X)`` builds it; None for any other."""
    names: list[str] = []
    for a in lit.args:
        if a.ground:
            continue
        if type(a) is not Var or a.annots:
            return None
        name = a.name
        if name[0] != "_" and name not in names:
            names.append(name)
    return tuple(names)


def _with_source(lit: Term) -> Struct:
    st: Struct = lit  # type: ignore[assignment]
    annots = st.annots
    if annots is _SELF_ONLY:  # attached by the builder
        return st
    if not annots:
        return Struct(st.functor, st.args, _SELF_ONLY, st.negated, st.ns, st.loc)
    if not has_source(st):
        st = st.with_annots(sorted_annots((*annots, SOURCE_SELF)))
    return st


def show(t: Any) -> str:
    return format_term(t) if not isinstance(t, str) else t


def loc_of(t: Any) -> str | None:
    loc = getattr(t, "loc", None)
    return f"{loc.file}:{loc.line}" if loc else None


def name_anonymous(t: Term, back: dict[str, Term]) -> Term:
    """``t`` with each anonymous variable (``_``, ``_X``: every occurrence distinct) a named
    one; ``back`` gets the renaming back, for what stays unbound."""
    if t.ground:
        return t
    if type(t) is Var:
        if t.name[0] != "_":
            return t
        new = Var(f"#ask{len(back) + 1}", t.annots, t.negated, t.ns, t.loc)
        back[new.name] = Var("_")
        return new
    if type(t) is Struct:
        return Struct(
            t.functor,
            tuple(name_anonymous(a, back) for a in t.args),
            sorted_annots(name_anonymous(a, back) for a in t.annots) if t.annots else (),
            t.negated,
            t.ns,
            t.loc,
        )
    if type(t) is ListTerm:
        return ListTerm(
            tuple(name_anonymous(i, back) for i in t.items),
            name_anonymous(t.tail, back) if t.tail is not None else None,
            t.loc,
        )
    return t
