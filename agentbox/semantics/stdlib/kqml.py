"""What the default plans for messages use (:mod:`agentbox.semantics.kqml`, Jason's
``kqmlPlans.asl``): ``.add_nested_source``, ``.remove_source_annot`` and
``.kqml_bel_no_source_self``. Importing this module also loads those plans."""

from __future__ import annotations

from collections.abc import Iterator

import agentbox.semantics.kqml  # noqa: F401  (the default plans for messages)
from agentbox.lang.ast import CodeTerm, ListTerm, Plan, Struct, Term, atom
from agentbox.lang.order import sorted_annots
from agentbox.semantics.literals import name_anonymous
from agentbox.semantics.logic import Query, matches
from agentbox.semantics.messages import nested_source
from agentbox.semantics.registry import internal_action
from agentbox.semantics.stdlib.terms import check_arity
from agentbox.semantics.terms import Subst, free_vars, resolve, substitute, unify

__all__: list[str] = []


def _is_source(a: Term) -> bool:
    return type(a) is Struct and a.functor == "source"


def _one(s: Subst | None) -> Iterator[Subst]:
    return iter((s,)) if s is not None else iter(())


@internal_action(".add_nested_source")
def add_nested_source(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.add_nested_source(T, S, R)``: R is T with its sources nested in ``source(S)``
    (``v[source(bob)]`` gives ``v[source(S)[source(bob)]]``); a list, each member
    (jason/stdlib/add_nested_source.java)."""
    check_arity(".add_nested_source", args, 3)
    return _one(unify(args[2], nested_source(resolve(args[0], s, q), resolve(args[1], s, q)), s, q))


def _without_sources(t: Term) -> Term:
    if type(t) is Struct and t.annots:
        return t.with_annots(tuple(a for a in t.annots if not _is_source(a)))
    if type(t) is CodeTerm and isinstance(t.code, Plan) and any(map(_is_source, t.code.annots)):
        p = t.code
        kept = sorted_annots(a for a in p.annots if not _is_source(a))
        return CodeTerm(
            Plan(p.trigger, p.context, p.body, p.label, kept, p.goal_condition, p.subplans, p.loc)
        )
    return t


@internal_action(".remove_source_annot")
def remove_source_annot(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.remove_source_annot(T, R)``: R is T without ``source`` annotations (a plan: its
    label's); a list, each member (jason/stdlib/remove_source_annot.java)."""
    check_arity(".remove_source_annot", args, 2)
    t = resolve(args[0], s, q)
    if type(t) is ListTerm:
        out: Term = ListTerm(tuple(_without_sources(i) for i in t.items))
    else:
        out = _without_sources(t)
    return _one(unify(args[1], out, s, q))


_SELF_SOURCE = Struct("source", (atom("self"),))


@internal_action(".kqml_bel_no_source_self")
def kqml_bel_no_source_self(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.kqml_bel_no_source_self(C, A)``: for each belief matching ``C``, ``A`` is it with
    its annotations but ``source(self)`` (an answer a rule gives has none) — the answer to an
    ``askOne`` or ``askAll`` (Jason's ``kqml::bel_no_source_self`` rule, kqmlPlans.asl)."""
    check_arity(".kqml_bel_no_source_self", args, 2)
    c = resolve(args[0], s, q)
    if type(c) is not Struct:
        return
    back: dict[str, Term] = {}
    named = name_anonymous(c, back)  # so that an answer binds them, as Jason's Unifier does
    assert type(named) is Struct
    plain = named.with_annots(()) if named.annots else named
    for s1, fact in matches(named, s, q):
        if fact is not None:
            found = resolve(fact, s1, q)
            assert type(found) is Struct
            answer: Term = found.with_annots(tuple(a for a in found.annots if a != _SELF_SOURCE))
        else:
            answer = resolve(plain, s1, q)
        if back and not answer.ground:
            left = {n: back[n] for n in free_vars(answer) if n in back}
            answer = substitute(answer, left) if left else answer
        r = unify(args[1], answer, s, q)
        if r is not None:
            yield r
