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
from agentbox.semantics.logic import Query, compare, first_belief_answer, solve
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = [
    "ArgsBuilder",
    "Builder",
    "ContextTest",
    "Matcher",
    "compile_args",
    "compile_builder",
    "compile_context",
    "compile_match",
]

Matcher = Callable[[Term, Query], "Subst | None"]
ContextTest = Callable[[Subst, Query], "Subst | None"]
Builder = Callable[[Subst, Query], Term]
ArgsBuilder = Callable[[Subst, Query], "tuple[Term, ...]"]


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

    rejects = _quick_rejects(pattern)
    if rejects:
        arity = len(pattern.args)  # type: ignore[attr-defined]

        def match_checked(lit: Term, q: Query) -> Subst | None:
            if type(lit) is Struct:
                args = lit.args
                if len(args) == arity:
                    for i, kind, k in rejects:
                        x = args[i]
                        if type(x) is kind and (
                            x.value != k if kind is Number else x.functor != k  # type: ignore[attr-defined]
                        ):
                            return None
            return unify(pattern, lit, {}, q)

        return match_checked

    def match_general(lit: Term, q: Query) -> Subst | None:
        return unify(pattern, lit, {}, q)

    return match_general


def _quick_rejects(pattern: Term) -> tuple[tuple[int, type, Any], ...]:
    """The arguments of a trigger literal that are numbers or atoms: an event literal with a
    different number or a structure of another functor there cannot unify with it (``unify``
    would say so after walking the arguments before), so the matcher rejects it at once."""
    if type(pattern) is not Struct:
        return ()
    out: list[tuple[int, type, Any]] = []
    for i, a in enumerate(pattern.args):
        if type(a) is Number:
            out.append((i, Number, a.value))
        elif type(a) is Struct and a.is_atom and "." not in a.functor:
            out.append((i, Struct, a.functor))
    return tuple(out)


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
    if len(keep) == arity == 2:
        (_, a), (_, b) = keep

        def match_two(lit: Term, q: Query) -> Subst | None:
            if type(lit) is not Struct or lit.negated is not negated or lit.ns is not None:
                return None
            args = lit.args
            return {a: args[0], b: args[1]} if len(args) == 2 else None

        return match_two
    if len(keep) == arity == 3:
        (_, a), (_, b), (_, c) = keep

        def match_three(lit: Term, q: Query) -> Subst | None:
            if type(lit) is not Struct or lit.negated is not negated or lit.ns is not None:
                return None
            args = lit.args
            return {a: args[0], b: args[1], c: args[2]} if len(args) == 3 else None

        return match_three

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

    if (
        type(context) is Struct
        and "." not in context.functor
        and not (context.is_atom and context.functor in ("true", "false"))
    ):
        lit: Struct = context
        names = _distinct_vars(lit)
        if names:
            return _belief_vars(lit, names)

        def belief(s: Subst, q: Query) -> Subst | None:
            return first_belief_answer(lit, s, q)

        return belief

    def general(s: Subst, q: Query) -> Subst | None:
        for answer in solve(context, s, q):
            return answer
        return None

    return general


def _distinct_vars(lit: Struct) -> tuple[str, ...]:
    """The names of ``lit``'s arguments when they are distinct named variables written plain
    and ``lit`` has no annotations or namespace (``next(X)``); else ()."""
    if lit.annots or lit.ns is not None or not lit.args:
        return ()
    names = tuple(_plain_var(a) or "" for a in lit.args)
    if any(n == "" or n[0] == "_" for n in names) or len(set(names)) != len(names):
        return ()
    return names


def _belief_vars(lit: Struct, names: tuple[str, ...]) -> ContextTest:
    """The context ``lit`` whose arguments are the distinct variables ``names``: when they are
    unbound, the first answer is the predicate's first belief, if it is a ground fact (its
    arguments bound to the variables, as ``unify`` would bind them); anything else is left to
    :func:`~agentbox.semantics.logic.first_belief_answer`."""

    def belief_vars(s: Subst, q: Query) -> Subst | None:
        for n in names:
            if n in s:
                return first_belief_answer(lit, s, q)
        for item in q.beliefs.candidates(lit, None):
            if type(item) is Struct and item.ground and item.ns is None:
                out = dict(s)
                for n, v in zip(names, item.args, strict=True):
                    out[n] = v
                return out
            break
        return first_belief_answer(lit, s, q)

    return belief_vars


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
            if v.inert or (type(v) is Var and v.name not in s):  # (resolve: the same)
                return v
            return resolve(v, s, q)

        return var
    if tt is BinOp and t.op in _ARITH:  # type: ignore[attr-defined]
        b: BinOp = t  # type: ignore[assignment]
        fn = _ARITH[b.op]
        direct = _direct_arith(b, fn)
        if direct is not None:
            return direct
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
        if len(parts) == 2:
            p1, p2 = parts
            return lambda s, q: Struct(functor, (p1(s, q), p2(s, q)), annots, negated)
        if len(parts) == 3:
            r1, r2, r3 = parts
            return lambda s, q: Struct(functor, (r1(s, q), r2(s, q), r3(s, q)), annots, negated)
        return lambda s, q: Struct(functor, tuple([p(s, q) for p in parts]), annots, negated)
    if annots:
        return lambda s, q: _with(resolve(t, s, q), annots)
    return lambda s, q: resolve(t, s, q)


def compile_args(args: tuple[Term, ...]) -> ArgsBuilder:
    """A function instantiating each of ``args`` under a substitution, as ``resolve`` does
    (the arguments of an internal action in a plan body); inert ones are taken as they are."""
    if all(a.inert for a in args):
        return lambda s, q: args
    if len(args) == 1:
        only = compile_builder(args[0])
        return lambda s, q: (only(s, q),)
    if len(args) == 3 and not args[0].inert and args[1].inert and not args[2].inert:
        # ``.send(To, tell, Content)``, ``.print(X, " ", Y)``...: the middle one written out
        first, middle, last = compile_builder(args[0]), args[1], compile_builder(args[2])
        return lambda s, q: (first(s, q), middle, last(s, q))
    parts = tuple(None if a.inert else compile_builder(a) for a in args)
    pairs = tuple(zip(args, parts, strict=True))
    return lambda s, q: tuple([a if p is None else p(s, q) for a, p in pairs])


def _plain_var(t: Term) -> str | None:
    """The name of a variable written without annotations, negation or namespace."""
    if type(t) is Var and not t.annots and not t.negated and t.ns is None:
        return t.name
    return None


def _direct_arith(b: BinOp, fn: Callable[[Any, Any], Any]) -> Builder | None:
    """``X op Y``, ``X op k``, ``k op X`` (variables, numbers) read straight from the
    substitution: a variable bound to a number needs no call; anything else (unbound, bound to
    an expression) is left to ``resolve``, which the general builder would reach too."""
    left, right = b.left, b.right
    x_name, y_name = _plain_var(left), _plain_var(right)
    if x_name is not None and y_name is not None:

        def var_var(s: Subst, q: Query) -> Term:
            x, y = s.get(x_name), s.get(y_name)
            if type(x) is Number and type(y) is Number:
                return Number(fn(x.value, y.value))
            return resolve(b, s, q)

        return var_var
    if x_name is not None and type(right) is Number:
        k = right.value

        def var_number(s: Subst, q: Query) -> Term:
            x = s.get(x_name)
            if type(x) is Number:
                return Number(fn(x.value, k))
            return resolve(b, s, q)

        return var_number
    if y_name is not None and type(left) is Number:
        j = left.value

        def number_var(s: Subst, q: Query) -> Term:
            y = s.get(y_name)
            if type(y) is Number:
                return Number(fn(j, y.value))
            return resolve(b, s, q)

        return number_var
    return None


def _with(t: Term, annots: tuple[Term, ...]) -> Term:
    if type(t) is Struct and not t.annots:
        return Struct(t.functor, t.args, annots, t.negated, t.ns, t.loc)
    return t
