"""Substitutions, unification and instantiation of terms, as Jason does them.

A substitution is a ``dict`` from variable name to term, never changed once built: operations
that bind return a new dict. Bindings are triangular (a value may contain bound variables),
so reading goes through :func:`deref`; :func:`resolve` builds the fully instantiated term,
evaluating arithmetic whose variables are all bound (Jason evaluates "at use time": ``Y2`` may
be bound to ``Y1-1`` before ``Y1`` is known).

Anonymous variables (``_``, ``_X``) never bind: each occurrence matches anything.

Annotations unify by inclusion, asymmetrically as in Jason: ``p[a]`` unifies with
``p[a,b]`` (every annotation of the first matches one of the second) but ``p[a,b]`` does not
unify with ``p[a]``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

from agentbox.lang.ast import (
    And,
    ArithOp,
    BinOp,
    CodeTerm,
    Deed,
    DeedKind,
    ListTerm,
    Not,
    Number,
    Or,
    Plan,
    RelExpr,
    String,
    Struct,
    Term,
    UnaryMinus,
    Var,
)
from agentbox.lang.order import order_key, sorted_annots
from agentbox.lang.printer import format_term
from agentbox.lang.tails import join_annots, split_tail
from agentbox.semantics.code import code_terms, map_code, skeleton
from agentbox.semantics.errors import ReasoningError

__all__ = [
    "EMPTY",
    "Evaluator",
    "Subst",
    "arith_value",
    "bind",
    "deref",
    "free_vars",
    "has_variables",
    "is_fresh",
    "resolve",
    "resolve_code",
    "settle",
    "substitute",
    "substitute_code",
    "unify",
]

Subst = dict[str, Term]
EMPTY: Subst = {}

# Fresh variables (renamed apart by the engine) are named "#<n>"; no source name starts so.
FRESH = "#"


def is_fresh(name: str) -> bool:
    return name[0] == FRESH


class Evaluator(Protocol):
    """What :func:`resolve` needs to call functions (``math.sqrt(X)``, ``.count(b(_))``, user
    functions registered with ``register_function``).

    A function is called once its arguments are ground, or at once when ``takes_unground``
    says it accepts free variables (``.count(b(_))`` counts whatever unifies)."""

    def function(self, name: str, arity: int) -> Callable[[tuple[Term, ...]], Term] | None: ...

    def takes_unground(self, name: str, arity: int) -> bool: ...


# ---- reading bindings -----------------------------------------------------------------------


def deref(t: Term, s: Subst) -> Term:
    """The term a variable stands for (itself when unbound), following chains of bindings."""
    while type(t) is Var:
        v = s.get(t.name)
        if v is None:
            return t
        if t.annots or t.negated or t.ns is not None:
            return _decorate(v, t, s)
        t = v
    return t


def _decorate(value: Term, var: Var, s: Subst) -> Term:
    """``X[a]`` with ``X`` bound to ``p[b]`` stands for ``p[a,b]`` (likewise ``~X``, ``ns::X``)."""
    value = deref(value, s)
    if type(value) is not Struct:
        return value
    v: Struct = value
    annots = v.annots
    if var.annots:
        annots = sorted_annots((*v.annots, *var.annots))
    return Struct(
        v.functor,
        v.args,
        annots,
        v.negated != var.negated,
        var.ns if var.ns is not None else v.ns,
        v.loc,
    )


def bind(s: Subst, name: str, value: Term) -> Subst:
    """``s`` extended with ``name`` bound to ``value``."""
    out = dict(s)
    out[name] = value
    return out


# ---- instantiation ----------------------------------------------------------------------------


def resolve(t: Term, s: Subst, ev: Evaluator | None = None) -> Term:
    """``t`` with its bound variables replaced and its ground arithmetic evaluated."""
    if t.inert:
        return t
    tt = type(t)
    if tt is Var:
        v = s.get(t.name)  # type: ignore[attr-defined]
        if v is None:
            return t
        if t.annots or t.negated or t.ns is not None:  # type: ignore[attr-defined]
            return resolve(_decorate(v, t, s), s, ev)  # type: ignore[arg-type]
        return resolve(v, s, ev)
    if tt is Struct:
        st: Struct = t  # type: ignore[assignment]
        # (list comprehensions: faster than generators, and this is the engine's busiest loop)
        if st.ground:
            args = tuple([a if a.inert else resolve(a, s, ev) for a in st.args]) if st.args else ()
            annots = st.annots
        else:
            args = tuple([a if a.inert else resolve(a, s, ev) for a in st.args])
            annots = _resolve_annots(st.annots, s, ev) if st.annots else ()
        ns = st.ns
        if ns is not None and not ns.ground:
            ns = resolve(ns, s, ev)
        if ev is not None and "." in st.functor and not annots:
            f = ev.function(st.functor, len(args))
            if f is not None:
                if all(a.ground for a in args) or ev.takes_unground(st.functor, len(args)):
                    return f(args)
                # Jason's ArithFunctionTerm.capply: a function it cannot evaluate yet stays
                # as written (``.length(R)`` with ``R = [p(X)]`` prints ``.length(R)``)
                return t
        return Struct(st.functor, args, annots, st.negated, ns, st.loc)
    if tt is ListTerm:
        lt: ListTerm = t  # type: ignore[assignment]
        items = tuple([i if i.inert else resolve(i, s, ev) for i in lt.items])
        tail = resolve(lt.tail, s, ev) if lt.tail is not None else None
        return ListTerm(items, tail, lt.loc)
    if tt is BinOp:
        b: BinOp = t  # type: ignore[assignment]
        left = resolve(b.left, s, ev)
        right = resolve(b.right, s, ev)
        if _numeric(left) and _numeric(right):
            return Number(_arith(b.op, left.value, right.value), b.loc)  # type: ignore[attr-defined]
        return BinOp(b.op, left, right, b.loc)
    if tt is UnaryMinus:
        operand = resolve(t.operand, s, ev)  # type: ignore[attr-defined]
        if type(operand) is Number:
            return Number(-operand.value, t.loc)
        return UnaryMinus(operand, t.loc)
    if tt is RelExpr:
        r: RelExpr = t  # type: ignore[assignment]
        return RelExpr(r.op, resolve(r.left, s, ev), resolve(r.right, s, ev), r.loc)
    if tt is And:
        return And(resolve(t.left, s, ev), resolve(t.right, s, ev), t.loc)  # type: ignore[attr-defined]
    if tt is Or:
        return Or(resolve(t.left, s, ev), resolve(t.right, s, ev), t.loc)  # type: ignore[attr-defined]
    if tt is Not:
        return Not(resolve(t.operand, s, ev), t.loc)  # type: ignore[attr-defined]
    if tt is CodeTerm:
        return resolve_code(t, s, ev)  # type: ignore[arg-type]
    return t


def _resolve_annots(annots: tuple[Term, ...], s: Subst, ev: Evaluator | None) -> tuple[Term, ...]:
    """Resolved annotations, a tail bound to a list spliced in (``[a|R]``, ``R = [b]``)."""
    items, tail = split_tail(annots)
    resolved = [resolve(a, s, ev) for a in items]
    if tail is None:
        return sorted_annots(resolved)
    return join_annots(resolved, resolve(tail, s, ev))


def _numeric(t: Term) -> bool:
    return type(t) is Number


def arith_value(t: Term, s: Subst, ev: Evaluator | None = None) -> int | float:
    """The numeric value of an arithmetic term, or a ``ReasoningError`` naming what is wrong."""
    v = resolve(t, s, ev)
    if type(v) is Number:
        return v.value
    if not v.ground:
        raise ReasoningError(
            "arithmetic_error", f"cannot evaluate {format_term(v)}: a variable has no value"
        )

    raise ReasoningError("arithmetic_error", f"{format_term(v)} is not a number")


def _arith(op: ArithOp, x: int | float, y: int | float) -> int | float:
    """``x op y`` as Jason's ``ArithExpr`` computes it on Java doubles. Integer operands give
    the exact integer result, which :class:`Number` rounds to a double when it is beyond 2**53
    (the same value the double operation gives, both being correctly rounded)."""
    try:
        if op is ArithOp.ADD:
            return x + y
        if op is ArithOp.SUB:
            return x - y
        if op is ArithOp.MUL:
            return x * y
        if op is ArithOp.DIV:
            if y == 0:  # Java doubles: 1/0 is Infinity, 0/0 is NaN
                if x == 0 or x != x:
                    return math.nan
                return math.copysign(math.inf, x) * math.copysign(1, y)
            if type(x) is int and type(y) is int and x % y == 0:
                return x // y
            return x / y
        if op is ArithOp.INTDIV:  # (int) x / (int) y: Java ints, truncated toward zero
            a, b = _java_int(x), _java_int(y)
            if b == 0:
                raise ReasoningError("arithmetic_error", "/ by zero (div)")
            q = abs(a) // abs(b)
            q = q if (a >= 0) == (b >= 0) else -q
            return -(1 << 31) if q == 1 << 31 else q
        if op is ArithOp.MOD:  # Java's % on doubles: the sign of x, NaN for y = 0
            if type(x) is int and type(y) is int:
                if y == 0:
                    return math.nan
                r = abs(x) % abs(y)
                return -r if x < 0 else r
            return math.fmod(x, y)
        return _pow(x, y)
    except OverflowError:  # only a float product or quotient: Java's result is infinite
        return math.copysign(math.inf, x) * math.copysign(1, y)
    except ValueError:  # fmod of an infinity or by zero
        return math.nan


def _java_int(x: int | float) -> int:
    """Java's ``(int) x``: truncated toward zero, clamped to 32 bits, 0 for NaN."""
    if x != x:
        return 0
    if x >= 2147483647:
        return 2147483647
    if x <= -2147483648:
        return -2147483648
    return int(x)


def _pow(x: int | float, y: int | float) -> int | float:
    """Java's ``Math.pow``: exact for integers while the result is within reach of a double,
    NaN where Python's ``math.pow`` reports a domain error, signed infinity on overflow."""
    if (
        type(x) is int
        and type(y) is int
        and y >= 0
        and (-1 <= x <= 1 or y * x.bit_length() <= 1100)
    ):
        exact: int = x**y
        return exact
    odd = float(y).is_integer() and abs(y) < 2**53 and int(y) % 2 == 1
    try:
        return math.pow(x, y)
    except OverflowError:
        return -math.inf if x < 0 and odd else math.inf
    except ValueError:
        if x == 0 and y < 0:  # 0 ** -1: infinite, negative for -0.0 and an odd power
            return -math.inf if odd and math.copysign(1, x) < 0 else math.inf
        return math.nan


# ---- unification ------------------------------------------------------------------------------


def unify(a: Term, b: Term, s: Subst, ev: Evaluator | None = None) -> Subst | None:
    """A substitution extending ``s`` under which ``a`` and ``b`` are equal, or None.

    When both sides are unbound variables the first is bound to the second, so a plan's
    variable is bound to the event's (see the renaming in :mod:`agentbox.semantics.rules`).
    """
    out = dict(s)
    if _unify(a, b, out, ev):
        return out
    return None


def _unify(a: Term, b: Term, s: Subst, ev: Evaluator | None) -> bool:
    ta = type(a)
    if ta is Var:
        if a.annots:  # type: ignore[attr-defined]
            return _unify_annotated(a, b, s, ev)
        a = deref(a, s)
        ta = type(a)
    tb = type(b)
    if tb is Var:
        if b.annots:  # type: ignore[attr-defined]
            return _unify_annotated(a, b, s, ev)
        b = deref(b, s)
        tb = type(b)
    if a is b:
        return True
    if ta is Var:
        va: Var = a  # type: ignore[assignment]
        if va.name[0] == "_":
            return True
        if tb is Var:
            if b.name[0] == "_" or b.name == va.name:  # type: ignore[attr-defined]
                return True
        elif not _occurs_ok(va.name, b, s):
            return False
        s[va.name] = b
        return True
    if tb is Var:
        vb: Var = b  # type: ignore[assignment]
        if vb.name[0] == "_":
            return True
        if not _occurs_ok(vb.name, a, s):
            return False
        s[vb.name] = a
        return True
    if ta is Struct:
        if tb is not Struct:
            if tb is BinOp or tb is UnaryMinus:
                return _unify_expr(b, a, s, ev)
            if tb is Number and "." in a.functor:  # type: ignore[attr-defined]
                return _unify_expr(a, b, s, ev)
            return False
        sa: Struct = a  # type: ignore[assignment]
        sb: Struct = b  # type: ignore[assignment]
        if sa.functor != sb.functor or sa.negated != sb.negated:
            return False
        aa, ab = sa.args, sb.args
        if len(aa) != len(ab):
            return False
        if sa.ns is not sb.ns and not _unify_ns(sa.ns, sb.ns, s, ev):
            return False
        for x, y in zip(aa, ab, strict=True):
            if x is not y and not _unify(x, y, s, ev):
                return False
        if sa.annots:
            return _subset_annots(sa.annots, sb.annots, s, ev)
        return True
    if ta is Number:
        if tb is Number:
            return a.value == b.value  # type: ignore[attr-defined,no-any-return]
        if tb is BinOp or tb is UnaryMinus or tb is Struct:
            return _unify_expr(b, a, s, ev)
        return False
    if ta is String:
        return tb is String and a.value == b.value  # type: ignore[attr-defined]
    if ta is ListTerm:
        if tb is not ListTerm:
            return False
        return _unify_lists(a, b, s, ev)  # type: ignore[arg-type]
    if ta is BinOp or ta is UnaryMinus:
        return _unify_expr(a, b, s, ev)
    if ta is CodeTerm:
        return tb is CodeTerm and _unify_code(a, b, s, ev)  # type: ignore[arg-type]
    return a == b


def _unify_code(a: CodeTerm, b: CodeTerm, s: Subst, ev: Evaluator | None) -> bool:
    """Plan terms unify as Jason's do: same shape, and the terms inside unify in order
    (``{ +!G }`` with ``{ +!g(1)[source(self)] }`` binds G). In a body, a formula that is a
    variable stands for any one formula, and as the last formula for all the rest (``{ H; R }``
    with ``{ a; b; c }``: ``H = { a }``, ``R = { b; c }``), as Jason's plan bodies unify."""
    if type(a.code) is tuple and type(b.code) is tuple:
        body_a: tuple[Any, ...] = a.code
        body_b: tuple[Any, ...] = b.code
        if _has_body_var(body_a) or _has_body_var(body_b):
            return _unify_bodies(body_a, body_b, s, ev, a.bare, b.bare)
    if type(a.code) is Plan and type(b.code) is Plan and (_open_plan(a.code) or _open_plan(b.code)):
        return _unify_plans(a.code, b.code, s, ev)
    shape_a, terms_a = skeleton(a)
    shape_b, terms_b = skeleton(b)
    if shape_a != shape_b:
        return False
    return all(_unify(x, y, s, ev) for x, y in zip(terms_a, terms_b, strict=True))


def _label_var(p: Plan) -> Var | None:
    """The variable a plan term's label is (``@L`` in ``{@L +!g <- B}``)."""
    label = p.label
    if type(label) is Var:
        return label
    return None


def _open_plan(p: Plan) -> bool:
    """A plan pattern: its label, context or body is a variable (``{@L +!T : C <- B}``)."""
    return (
        _label_var(p) is not None
        or type(p.context) is Var
        or (len(p.body) == 1 and _body_var(p.body[0]) is not None)
    )


def _unify_plans(a: Plan, b: Plan, s: Subst, ev: Evaluator | None) -> bool:
    """Plan terms as Jason's plan structures unify: label, trigger, context (``true`` when
    none) and body, a variable in any of them standing for the other's (its label as a term
    with its annotations)."""
    if a.subplans or b.subplans or a.goal_condition is not None or b.goal_condition is not None:
        return False
    la, lb = _label_var(a), _label_var(b)
    if la is not None or lb is not None:
        if la is not None and lb is not None:
            ok = _unify(la, lb, s, ev)
        elif la is not None:
            ok = type(b.label) is str and _unify(la, Struct(b.label, (), b.annots), s, ev)
        else:
            assert lb is not None
            ok = type(a.label) is str and _unify(Struct(a.label, (), a.annots), lb, s, ev)
        if not ok:
            return False
    elif (
        a.label != b.label
        or len(a.annots) != len(b.annots)
        or not all(_unify(x, y, s, ev) for x, y in zip(a.annots, b.annots, strict=True))
    ):
        return False
    if not _unify_code(CodeTerm(a.trigger), CodeTerm(b.trigger), s, ev):
        return False
    true = Struct("true")
    ca = a.context if a.context is not None else true
    cb = b.context if b.context is not None else true
    if not _unify(ca, cb, s, ev):
        return False
    # a plan's own body (Jason's isTerm false): what a variable takes of it shows bare
    return _unify_code(CodeTerm(a.body, bare=True), CodeTerm(b.body, bare=True), s, ev)


def _body_var(f: Any) -> Var | None:
    """The variable a body formula is, when it is just one (``H`` in ``{ H; R }``)."""
    if type(f) is Deed and f.kind is DeedKind.ACTION and type(f.term) is Var:
        return f.term
    return None


def _has_body_var(body: tuple[Any, ...]) -> bool:
    return any(_body_var(f) is not None for f in body)


def _unify_bodies(
    a: tuple[Any, ...],
    b: tuple[Any, ...],
    s: Subst,
    ev: Evaluator | None,
    bare_a: bool = False,
    bare_b: bool = False,
) -> bool:
    """Formula by formula, as Jason's ``Unifier`` does plan bodies: a variable formula takes
    one formula (Jason's ``getHead``, shown without braces), or, as the last, the rest (shown
    as the body it comes from); a last variable after a variable takes the empty body
    (``{A; T} = {a}``), after another formula it needs one (``{a; T} = {a}`` fails)."""
    for n in range(max(len(a), len(b))):
        fa = a[n] if n < len(a) else None
        fb = b[n] if n < len(b) else None
        va = _body_var(fa) if fa is not None else None
        vb = _body_var(fb) if fb is not None else None
        if va is not None and n == len(a) - 1:
            if fb is None and (n == 0 or _body_var(a[n - 1]) is None):
                return False
            return _unify(va, CodeTerm(b[n:], bare=bare_b), s, ev)
        if vb is not None and n == len(b) - 1:
            if fa is None and (n == 0 or _body_var(b[n - 1]) is None):
                return False
            return _unify(CodeTerm(a[n:], bare=bare_a), vb, s, ev)
        if fa is None or fb is None:
            return False
        if not _unify(CodeTerm((fa,), bare=True), CodeTerm((fb,), bare=True), s, ev):
            return False
    return True


def _unify_ns(x: Term | None, y: Term | None, s: Subst, ev: Evaluator | None) -> bool:
    if x is None or y is None:
        return x is y
    return _unify(x, y, s, ev)


def _occurs_ok(name: str, t: Term, s: Subst) -> bool:
    """False when binding ``name`` to ``t`` would make a cyclic term."""
    if t.ground:
        return True
    tt = type(t)
    if tt is Var:
        t = deref(t, s)
        if type(t) is Var:
            return t.name != name
        return _occurs_ok(name, t, s)
    if tt is Struct:
        return all(_occurs_ok(name, x, s) for x in t.args) and all(  # type: ignore[attr-defined]
            _occurs_ok(name, x, s)
            for x in t.annots  # type: ignore[attr-defined]
        )
    if tt is ListTerm:
        lt: ListTerm = t  # type: ignore[assignment]
        return all(_occurs_ok(name, x, s) for x in lt.items) and (
            lt.tail is None or _occurs_ok(name, lt.tail, s)
        )
    return True


def _subset_annots(
    mine: tuple[Term, ...], theirs: tuple[Term, ...], s: Subst, ev: Evaluator | None
) -> bool:
    """Jason's subset rule (``Pred.hasSubsetAnnot``): each of ``mine`` unifies with one of
    ``theirs``, each of theirs used once, walking both sorted lists together; what is left of
    theirs goes to my tail (``[a|R]``), and what theirs lacks to their tail. As in Jason a
    failed trial is not undone (``unifiesNoUndo``)."""
    items, my_tail = split_tail(mine)
    rest, their_tail = split_tail(theirs)
    if not items and my_tail is None:
        return True
    if not rest and their_tail is None:  # the special case of a[|T] = a
        return not items and _unify(my_tail, _NIL, s, ev)  # type: ignore[arg-type]
    if my_tail is not None:
        my_tail = deref(my_tail, s)
        if type(my_tail) is ListTerm:  # a tail already bound: its items are mine too
            items = (*items, *my_tail.items)
            my_tail = my_tail.tail
    mine_items = [resolve(a, s, ev) for a in items]
    pending = list(rest)  # theirs not yet used
    their_vars = iter([t for t in rest if type(t) is Var])
    added: list[Term] = []  # mine that went to their tail
    nxt = 0  # the iterator over ``pending``: index of the next one, and the current one
    current: Term | None = None
    reset = False
    for annot in mine_items:
        if type(annot) is Var and not reset:  # my variables search theirs from the start
            reset = True
            nxt, current = 0, None
        ok = False
        while True:
            if current is not None and _unify(annot, current, s, ev):
                ok = True
                nxt -= 1
                del pending[nxt]
                current = pending[nxt] if nxt < len(pending) else None
                nxt += 1
                break
            if current is not None and order_key(current) > order_key(annot):
                v = next(their_vars, None)  # perhaps one of their variables takes it
                if v is not None and _unify(annot, v, s, ev):
                    ok = True
                break
            if nxt < len(pending):
                current = pending[nxt]
                nxt += 1
            else:
                break
        if not ok and their_tail is not None:
            added.append(annot)
            ok = True
        if not ok:
            return False
    if added:
        assert their_tail is not None
        bound = deref(their_tail, s)
        if type(bound) is Var:
            _unify(bound, ListTerm(tuple(added)), s, ev)
        elif type(bound) is ListTerm and type(their_tail) is Var:
            s[their_tail.name] = ListTerm((*bound.items, *added), bound.tail)
    if my_tail is not None:
        _unify(my_tail, ListTerm(tuple(pending), their_tail), s, ev)
    return True


def _unify_annotated(a: Term, b: Term, s: Subst, ev: Evaluator | None) -> bool:
    """Unification where a side is a variable with annotations (``Unifier.unifiesNoUndo``):
    between literals, the first's annotations must be a subset of the second's, then the
    variable takes the other side without its annotations (``G[error(E)]`` with
    ``g(1)[error(x),source(self)]`` binds ``G = g(1)``; the rest is the tail's)."""
    ta, tb = type(a), type(b)
    a_var = ta is Var and bool(a.annots)  # type: ignore[attr-defined]
    b_var = tb is Var and bool(b.annots)  # type: ignore[attr-defined]
    preds = (ta is Var or ta is Struct) and (tb is Var or tb is Struct)
    if preds and not _subset_annots(a.annots, b.annots, s, ev):  # type: ignore[attr-defined]
        return False
    x = _plain_var(a) if a_var else a
    y = _plain_var(b) if b_var else b
    if not _unify(x, y, s, ev):
        return False
    if preds:
        for side, annotated in ((a, a_var), (b, b_var)):
            if annotated:
                _strip_annots(side.name, s)  # type: ignore[attr-defined]
    return True


def _plain_var(v: Term) -> Term:
    """An annotated variable as a term to unify (as Jason's unifyTerms sees it): its value
    when bound, else the bare variable."""
    return Var(v.name)  # type: ignore[attr-defined]


def _strip_annots(name: str, s: Subst) -> None:
    """Rebind the last variable of ``name``'s chain to its value without annotations."""
    value = s.get(name)
    while type(value) is Var:
        nxt = s.get(value.name)
        if nxt is None:
            return
        name, value = value.name, nxt
    if type(value) is Struct and value.annots:
        s[name] = value.with_annots(())


def _unify_lists(a: ListTerm, b: ListTerm, s: Subst, ev: Evaluator | None) -> bool:
    while True:
        ia, ib = a.items, b.items
        n = min(len(ia), len(ib))
        for i in range(n):
            x, y = ia[i], ib[i]
            if x is not y and not _unify(x, y, s, ev):
                return False
        rest_a: Term | None
        rest_b: Term | None
        if len(ia) > n:  # b's items ran out first: the rest of a against b's tail
            if b.tail is None:
                return False
            rest_a, rest_b = ListTerm(ia[n:], a.tail), b.tail
        elif len(ib) > n:
            if a.tail is None:
                return False
            rest_a, rest_b = a.tail, ListTerm(ib[n:], b.tail)
        else:
            rest_a, rest_b = a.tail, b.tail
            if rest_a is None and rest_b is None:
                return True
        ra = deref(rest_a if rest_a is not None else _NIL, s)
        rb = deref(rest_b if rest_b is not None else _NIL, s)
        if type(ra) is ListTerm and type(rb) is ListTerm:
            a, b = ra, rb
            continue
        return _unify(ra, rb, s, ev)


_NIL = ListTerm(())


def _unify_expr(expr: Term, other: Term, s: Subst, ev: Evaluator | None) -> bool:
    """Unify an arithmetic expression: by value once its variables are bound."""
    value = resolve(expr, s, ev)
    if type(value) is Number:
        other_value = resolve(other, s, ev)
        if type(other_value) is Number:
            return value.value == other_value.value
        if type(other_value) is Var:
            return _unify(other_value, value, s, ev)
        return False
    other_value = resolve(other, s, ev)
    if type(other_value) is Var:
        return _unify(other_value, value, s, ev)
    return value == other_value


# ---- variables --------------------------------------------------------------------------------


def has_variables(t: Term) -> bool:
    """``t`` has a variable, anonymous ones included, also inside plan terms (whose ``ground``
    is always false): Jason's ``isGround`` negated."""
    if t.ground:
        return False
    stack: list[Any] = [t]
    while stack:
        x = stack.pop()
        if x.ground:
            continue
        tx = type(x)
        if tx is Var:
            return True
        if tx is Struct:
            stack.extend(x.annots)
            stack.extend(x.args)
            if x.ns is not None:
                stack.append(x.ns)
        elif tx is ListTerm:
            if x.tail is not None:
                stack.append(x.tail)
            stack.extend(x.items)
        elif tx is BinOp or tx is RelExpr or tx is And or tx is Or:
            stack.append(x.right)
            stack.append(x.left)
        elif tx is UnaryMinus or tx is Not:
            stack.append(x.operand)
        elif tx is CodeTerm:
            stack.extend(code_terms(x))
    return False


def free_vars(t: Term, s: Subst | None = None, out: list[str] | None = None) -> list[str]:
    """Names of the unbound, named (not anonymous) variables of ``t``, in order of appearance."""
    if out is None:
        out = []
    if t.ground:
        return out
    if s is None and type(t) is Struct and t.ns is None:
        # the usual literal, walked here argument by argument (the same order)
        for part in (t.args, t.annots):
            for a in part:
                if a.ground:
                    continue
                if type(a) is Var and not a.annots:
                    name = a.name
                    if name[0] != "_" and name not in out:
                        out.append(name)
                else:
                    _free_vars(a, None, out)
        return out
    _free_vars(t, s, out)
    return out


def _free_vars(t: Term, s: Subst | None, out: list[str]) -> None:
    stack: list[Any] = [t]
    while stack:
        x = stack.pop()
        if x.ground:
            continue
        tx = type(x)
        if tx is Var:
            if s is not None:
                y = deref(x, s)
                if y is not x:
                    stack.append(y)
                    continue
            name = x.name
            if name[0] != "_" and name not in out:
                out.append(name)
            for a in reversed(x.annots):
                stack.append(a)
        elif tx is Struct:
            stack.extend(reversed(x.annots))
            stack.extend(reversed(x.args))
            if x.ns is not None:
                stack.append(x.ns)
        elif tx is ListTerm:
            if x.tail is not None:
                stack.append(x.tail)
            stack.extend(reversed(x.items))
        elif tx is BinOp or tx is RelExpr or tx is And or tx is Or:
            stack.append(x.right)
            stack.append(x.left)
        elif tx is UnaryMinus or tx is Not:
            stack.append(x.operand)
        elif tx is CodeTerm:
            stack.extend(reversed(list(code_terms(x))))


def substitute(t: Term, mapping: dict[str, Term]) -> Term:
    """``t`` with the variables named in ``mapping`` replaced, all at once (unlike
    :func:`resolve`, replacements are not themselves looked up: ``{X: Y, Y: Z}`` swaps
    names without chaining). Nothing is evaluated."""
    if t.ground:
        return t
    tt = type(t)
    if tt is Var:
        v: Var = t  # type: ignore[assignment]
        new = mapping.get(v.name)
        annots = tuple(substitute(a, mapping) for a in v.annots) if v.annots else ()
        if new is None:
            if not v.annots:
                return v
            return Var(v.name, sorted_annots(annots), v.negated, v.ns, v.loc)
        if type(new) is Var and (v.annots or v.negated or v.ns is not None):
            return Var(new.name, sorted_annots(annots), v.negated, v.ns, v.loc)
        return new
    if tt is Struct:
        st: Struct = t  # type: ignore[assignment]
        return Struct(
            st.functor,
            tuple(substitute(a, mapping) for a in st.args),
            sorted_annots(substitute(a, mapping) for a in st.annots) if st.annots else (),
            st.negated,
            substitute(st.ns, mapping) if st.ns is not None else None,
            st.loc,
        )
    if tt is ListTerm:
        lt: ListTerm = t  # type: ignore[assignment]
        return ListTerm(
            tuple(substitute(i, mapping) for i in lt.items),
            substitute(lt.tail, mapping) if lt.tail is not None else None,
            lt.loc,
        )
    if tt is BinOp:
        b: BinOp = t  # type: ignore[assignment]
        return BinOp(b.op, substitute(b.left, mapping), substitute(b.right, mapping), b.loc)
    if tt is UnaryMinus:
        return UnaryMinus(substitute(t.operand, mapping), t.loc)  # type: ignore[attr-defined]
    if tt is RelExpr:
        r: RelExpr = t  # type: ignore[assignment]
        return RelExpr(r.op, substitute(r.left, mapping), substitute(r.right, mapping), r.loc)
    if tt is And:
        return And(substitute(t.left, mapping), substitute(t.right, mapping), t.loc)  # type: ignore[attr-defined]
    if tt is Or:
        return Or(substitute(t.left, mapping), substitute(t.right, mapping), t.loc)  # type: ignore[attr-defined]
    if tt is Not:
        return Not(substitute(t.operand, mapping), t.loc)  # type: ignore[attr-defined]
    if tt is CodeTerm:
        return substitute_code(t, mapping)  # type: ignore[arg-type]
    return t


def resolve_code(t: CodeTerm, s: Subst, ev: Evaluator | None) -> CodeTerm:
    """The plan term ``t`` with every term in it instantiated under ``s``. A term whose
    arithmetic fails is instantiated without evaluating it: a plan term is code, run later
    (``{+!g <- math.median([a])}`` is a plan whose body fails, not an error now)."""
    return map_code(t, lambda x: _resolve_in_code(x, s, ev))


def _resolve_in_code(t: Term, s: Subst, ev: Evaluator | None) -> Term:
    try:
        return resolve(t, s, ev)
    except ReasoningError:
        return resolve(t, s, None)


def substitute_code(t: CodeTerm, mapping: dict[str, Term]) -> CodeTerm:
    """The plan term ``t`` with its variables renamed by ``mapping``."""
    return map_code(t, lambda x: substitute(x, mapping))


def settle(s: Subst, q: Evaluator | None) -> Subst:
    """Keep a plan's substitution canonical after a query: bindings of the query's own
    (renamed-apart) variables are folded into the plan's, and any such variable still unbound
    is renamed ``#n`` after the variables the plan already knows."""
    for k in s:  # (loops, not any(): this runs for every applicable plan's answer)
        if k[0] == FRESH and k[1] == "r":
            break
    else:
        for v in s.values():
            if not v.ground and any(n[0] == FRESH and n[1] == "r" for n in free_vars(v)):
                break
        else:
            return s  # (a rule's answer binds only the query's variables, maybe to renamed ones)
    out: Subst = {}
    for k, v in s.items():
        if k[0] == FRESH and k[1] == "r":
            continue
        out[k] = resolve(v, s, q)
    leftovers: list[str] = []
    for k in sorted(out):
        v = out[k]
        if not v.ground:
            for name in free_vars(v):
                if name[0] == FRESH and name[1] == "r" and name not in leftovers:
                    leftovers.append(name)
    if leftovers:
        used = [int(k[1:]) for k in out if k[0] == FRESH and k[1:].isdigit()]
        start = max(used, default=0) + 1
        renaming: dict[str, Term] = {n: Var(f"{FRESH}{start + i}") for i, n in enumerate(leftovers)}
        out = {k: substitute(v, renaming) for k, v in out.items()}
    return out
