"""Plan parts compiled to Python closures, for speed: same results as the general functions.

The reasoning cycle spends most of its time matching triggers, testing contexts and building
the literals of new events. For the common shapes — a trigger whose arguments are distinct
variables, a context that compares a variable with a number, a literal built from variables and
arithmetic — a closure specialised to the shape does the job without the general machinery's
type dispatch. Anything else falls back to :func:`~agentbox.semantics.terms.unify`,
:func:`~agentbox.semantics.logic.solve` and :func:`~agentbox.semantics.terms.resolve`, and
``tests/semantics/test_compile.py`` checks the closures against them.
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from typing import Any

from agentbox.lang.ast import ArithOp, BinOp, Number, RelExpr, RelOp, Struct, Term, Var
from agentbox.semantics.logic import Query, compare, solve
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = [
    "Builder",
    "ContextTest",
    "Matcher",
    "compile_builder",
    "compile_context",
    "compile_match",
]

Matcher = Callable[[Term, Query], "Subst | None"]
ContextTest = Callable[[Subst, Query], "Subst | None"]
Builder = Callable[[Subst, Query], Term]


def compile_match(pattern: Term) -> Matcher:
    """A function unifying the trigger literal ``pattern`` with an event literal, from an
    empty substitution (the event's own variables are renamed apart)."""
    if type(pattern) is Struct and not pattern.annots and pattern.ns is None:
        p: Struct = pattern
        names: list[str | None] = []
        for a in p.args:
            if type(a) is not Var or a.annots or a.negated or a.ns is not None:
                break
            name = a.name
            if name[0] == "_":
                names.append(None)
            elif name in names:
                break
            else:
                names.append(name)
        else:
            return _match_vars(names, p.negated, len(p.args))

    def match_general(lit: Term, q: Query) -> Subst | None:
        return unify(pattern, lit, {}, q)

    return match_general


def _match_vars(names: list[str | None], negated: bool, arity: int) -> Matcher:
    """The matcher of a trigger whose arguments are distinct variables (None: anonymous)."""
    keep = tuple((i, n) for i, n in enumerate(names) if n is not None)
    if len(keep) == 1 and arity == 1:
        only = keep[0][1]

        def match_one(lit: Term, q: Query) -> Subst | None:
            if type(lit) is not Struct or lit.negated is not negated or lit.ns is not None:
                return None
            args = lit.args
            return {only: args[0]} if len(args) == 1 else None

        return match_one

    def match_vars(lit: Term, q: Query) -> Subst | None:
        if type(lit) is not Struct or lit.negated is not negated or lit.ns is not None:
            return None
        args = lit.args
        if len(args) != arity:
            return None
        return {n: args[i] for i, n in keep}

    return match_vars


_COMPARE: dict[RelOp, Callable[[Any, Any], bool]] = {
    RelOp.LT: operator.lt,
    RelOp.LE: operator.le,
    RelOp.GT: operator.gt,
    RelOp.GE: operator.ge,
}


def compile_context(context: Term | None) -> ContextTest:
    """A function giving a context's first answer (or None) under a substitution."""
    if context is None:
        return lambda s, q: s
    if type(context) is RelExpr and context.op in _COMPARE:
        r: RelExpr = context
        cmp = _COMPARE[r.op]
        left, right = r.left, r.right
        if type(left) is Var and not left.annots and type(right) is Number:
            name, k = left.name, right.value

            def var_vs_number(s: Subst, q: Query) -> Subst | None:
                v = s.get(name)
                if type(v) is Number:
                    return s if cmp(v.value, k) else None
                return s if compare(r.op, resolve(left, s, q), right) else None

            return var_vs_number

    def general(s: Subst, q: Query) -> Subst | None:
        for answer in solve(context, s, q):
            return answer
        return None

    return general


_ARITH: dict[ArithOp, Callable[[Any, Any], Any]] = {
    ArithOp.ADD: operator.add,
    ArithOp.SUB: operator.sub,
    ArithOp.MUL: operator.mul,
}


def compile_builder(t: Term, annots: tuple[Term, ...] = ()) -> Builder:
    """A function instantiating ``t`` under a substitution, as ``resolve`` does; ``annots``
    (for a structure written without annotations) are attached to the result."""
    if annots:
        if type(t) is not Struct or t.annots:
            raise ValueError("annotations can only be attached to a structure without any")
        if t.inert:
            built = Struct(t.functor, t.args, annots, t.negated, t.ns, t.loc)
            return lambda s, q: built
    if t.inert:
        return lambda s, q: t
    tt = type(t)
    if tt is Var and not t.annots and not t.negated and t.ns is None:  # type: ignore[attr-defined]
        name = t.name  # type: ignore[attr-defined]

        def var(s: Subst, q: Query) -> Term:
            v = s.get(name)
            if v is None:
                return t
            if v.inert:
                return v
            return resolve(v, s, q)

        return var
    if tt is BinOp and t.op in _ARITH:  # type: ignore[attr-defined]
        b: BinOp = t  # type: ignore[assignment]
        fn = _ARITH[b.op]
        left, right = compile_builder(b.left), compile_builder(b.right)

        def arith(s: Subst, q: Query) -> Term:
            x, y = left(s, q), right(s, q)
            if type(x) is Number and type(y) is Number:
                return Number(fn(x.value, y.value))
            return resolve(t, s, q)

        return arith
    if tt is Struct and "." not in t.functor and not t.annots and t.ns is None:  # type: ignore[attr-defined]
        st: Struct = t  # type: ignore[assignment]
        functor, negated = st.functor, st.negated
        parts = tuple(compile_builder(a) for a in st.args)
        if len(parts) == 1:
            only = parts[0]
            return lambda s, q: Struct(functor, (only(s, q),), annots, negated)
        return lambda s, q: Struct(functor, tuple(p(s, q) for p in parts), annots, negated)
    if annots:
        return lambda s, q: _with(resolve(t, s, q), annots)
    return lambda s, q: resolve(t, s, q)


def _with(t: Term, annots: tuple[Term, ...]) -> Term:
    if type(t) is Struct and not t.annots:
        return Struct(t.functor, t.args, annots, t.negated, t.ns, t.loc)
    return t
