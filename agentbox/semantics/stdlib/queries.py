"""All the answers of a query: ``.findall``, ``.setof``, ``.count`` (also a function); and
whether it has one: ``.eval``.

The query is a formula with the syntax of a plan context (``a(X) & X > 2``, ``not b``,
``.member(X,L)``...), answered over the belief base and rules in Jason's order with the
bindings the action is called under.
"""

from __future__ import annotations

from collections.abc import Iterator

from agentbox.lang.ast import BinOp, ListTerm, Number, String, Term, UnaryMinus, atom
from agentbox.semantics.logic import Query, solve
from agentbox.semantics.registry import function, internal_action
from agentbox.semantics.stdlib.collections import sorted_unique
from agentbox.semantics.stdlib.terms import check_arity, show, wrong_argument
from agentbox.semantics.terms import Subst, deref, resolve, unify

__all__ = ["answers_of"]

_NOT_FORMULAS = (Number, String, ListTerm, BinOp, UnaryMinus)


def _formula(name: str, t: Term, s: Subst, which: str) -> Term:
    if type(deref(t, s)) in _NOT_FORMULAS:
        raise wrong_argument(
            name, f"{which} argument must be a formula (not '{show(deref(t, s))}')"
        )
    return t


def answers_of(template: Term, formula: Term, s: Subst, q: Query) -> list[Term]:
    """``template`` instantiated by each answer to ``formula``, in order."""
    return [resolve(template, answer, q) for answer in solve(formula, s, q)]


@internal_action(".findall")
def findall(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.findall(+T, +Q, ?L)``: L is the list of the instances of T for every answer to
    query Q, in order, duplicates kept (``.findall(X,.member(X,[c,a,b]),L)`` gives
    ``[c,a,b]``)."""
    check_arity(".findall", args, 3)
    formula = _formula(".findall", args[1], s, "second")
    found = unify(args[2], ListTerm(tuple(answers_of(args[0], formula, s, q))), s, q)
    return iter(()) if found is None else iter((found,))


@internal_action(".setof")
def setof(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.setof(+T, +Q, ?L)``: like ``.findall`` but L is sorted in the standard order and
    without duplicates (``c(100),c(200),c(100)`` give ``[100,200]``)."""
    check_arity(".setof", args, 3)
    formula = _formula(".setof", args[1], s, "second")
    found = unify(args[2], ListTerm(sorted_unique(answers_of(args[0], formula, s, q))), s, q)
    return iter(()) if found is None else iter((found,))


def _count(formula: Term, s: Subst, q: Query) -> int:
    n = 0
    for _ in solve(formula, s, q):
        n += 1
    return n


@internal_action(".count")
def count(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.count(+Q, ?N)``: N is the number of answers to query Q (``.count(a(2,_),N)``
    counts the beliefs that unify with ``a(2,_)``)."""
    check_arity(".count", args, 2)
    formula = _formula(".count", args[0], s, "first")
    found = unify(args[1], Number(_count(formula, s, q)), s, q)
    return iter(()) if found is None else iter((found,))


@function(".count", 1, unground=True)
def count_fn(args: tuple[Term, ...], q: Query) -> Term:
    """``.count(Q)`` in an expression: the number of answers to query Q, which may have free
    variables (``N = .count(b(_))``)."""
    return Number(_count(_formula(".count", args[0], {}, "first"), {}, q))


_TRUE = atom("true")
_FALSE = atom("false")


@internal_action(".eval")
def eval_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.eval(?B, +Q)``: B is ``true`` when query Q has an answer, else ``false``
    (``.eval(X, 3<5 & not 4+2<3)`` gives ``true``); Q's bindings are not kept
    (jason/stdlib/eval.java)."""
    check_arity(".eval", args, 2)
    formula = _formula(".eval", args[1], s, "second")
    holds = next(iter(solve(formula, s, q)), None) is not None
    found = unify(args[0], _TRUE if holds else _FALSE, s, q)
    return iter(()) if found is None else iter((found,))
