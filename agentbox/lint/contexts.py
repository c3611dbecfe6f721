"""Context checks (AB2xx), decided with z3: dead, shadowed, overlapping plans and goal gaps.

Encoding (see docs/lint.md): every term is a value of one sort ``Val`` — a number (a Real) or a
symbol (one per distinct ground term); each predicate ``p/n`` is an uninterpreted relation (the
belief base, free, since beliefs change, but holding the initial beliefs nothing removes),
or'ed with its rules unfolded ``RULE_DEPTH`` deep; a
plan applies to an event ``E1..En`` when its trigger unifies and its context holds, the
context's own variables existentially quantified, ``not`` quantifying the variables first met
inside it (negation as failure). Comparisons follow the standard order of terms: numbers by
value and before every other term, the program's other ground terms numbered in that order. What cannot be encoded — internal actions, annotations, compound patterns with
variables, ``=..``, ``div``/``mod``/``**`` — becomes a fresh free Boolean: claims that something
can never happen (dead, shadowed) stay sound, and claims that something can (overlap, gap) are
made only when every plan involved was encoded exactly. z3 answering unknown means no claim.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator
from dataclasses import dataclass

import z3

from agentbox.lang.ast import (
    And,
    ArithOp,
    BinOp,
    ListTerm,
    Loc,
    Not,
    Number,
    Or,
    Plan,
    RelExpr,
    RelOp,
    String,
    Struct,
    Term,
    TriggerOp,
    TriggerType,
    UnaryMinus,
    Var,
)
from agentbox.lang.errors import display_path
from agentbox.lang.order import order_key
from agentbox.lang.printer import format_term, print_trigger
from agentbox.lint.index import Index, Key, key_of, loc_of
from agentbox.lint.registry import Finding

__all__ = ["CONTEXT_CHECKS", "Applies", "Encoder", "is_default", "plan_groups"]

RULE_DEPTH = 3
TIMEOUT_MS = 2000

_ValDecl = z3.Datatype("Val")
_ValDecl.declare("num", ("n", z3.RealSort()))
_ValDecl.declare("sym", ("s", z3.IntSort()))
VAL = _ValDecl.create()

_CMP = {RelOp.LT: "<", RelOp.LE: "<=", RelOp.GT: ">", RelOp.GE: ">="}


@dataclass
class Applies:
    """When a plan applies: a z3 formula over the event's arguments, and whether it is exact."""

    plan: Plan
    formula: z3.BoolRef
    exact: bool


def is_default(p: Plan) -> bool:
    """A plan with no context or ``: true`` (a default plan to the prioritised selection)."""
    c = p.context
    return c is None or (isinstance(c, Struct) and c.functor == "true" and not c.args)


class Encoder:
    """Turns plans' triggers and contexts into z3 formulas for one agent (see the module doc)."""

    def __init__(self, ix: Index) -> None:
        self.ix = ix
        # a predicate with rules is taken to be derived only, unless the program also believes,
        # adds or perceives it
        self.believable = ix.believable(derived=False)
        self.rules: dict[Key, list] = defaultdict(list)
        for r in ix.rules:
            self.rules[key_of(r.head)].append(r)
        self.persistent = ix.persistent_facts()
        self.symbols: dict[Term, int] = {}
        self.relations: dict[Key, z3.FuncDeclRef] = {}
        self.counter = 0
        self.exact = True
        self.created: list[z3.ExprRef] = []
        self.used: set[Key] = set()  # the relations met since the last reset
        self._collect_symbols()

    # ---- values ------------------------------------------------------------------------------

    def _collect_symbols(self) -> None:
        """Number every ground non-number term of the program in the standard order of terms
        (2, 4, 6...), so that ``<`` between symbols is ``<`` between their numbers; a value
        the program does not write may fall between two (the odd numbers, and beyond)."""
        found: set[Term] = set()

        def walk(t: Term) -> None:
            if isinstance(t, Number | Var):
                return
            if t.ground and t.inert and isinstance(t, Struct | String | ListTerm):
                found.add(t)
            for sub in (
                *getattr(t, "args", ()),
                *getattr(t, "items", ()),
                *(getattr(t, a, None) for a in ("left", "right", "operand")),
            ):
                if isinstance(sub, Term):
                    walk(sub)

        ix = self.ix
        for p in ix.plans:
            walk(p.trigger.literal)
            if p.context is not None:
                walk(p.context)
        for r in ix.rules:
            walk(r.head)
            walk(r.body)
        for b in ix.facts:
            walk(b)
        for i, t in enumerate(sorted(found, key=order_key)):
            self.symbols[t] = 2 * (i + 1)

    def symbol(self, t: Term) -> z3.ExprRef:
        k = self.symbols.get(t)
        if k is None:  # not met when numbering: after every other (the order is then unknown)
            k = self.symbols[t] = 2 * (len(self.symbols) + 1) + 10**9
        return VAL.sym(k)

    def fresh(self) -> z3.BoolRef:
        self.exact = False
        self.counter += 1
        return z3.Bool(f"?u{self.counter}")

    def var(self, name: str, env: dict[str, z3.ExprRef]) -> z3.ExprRef:
        v = env.get(name)
        if v is None:
            self.counter += 1
            v = z3.Const(f"{name}#{self.counter}", VAL)
            if name[0] != "_":
                env[name] = v
            self.created.append(v)
        return v

    def value(self, t: Term, env: dict[str, z3.ExprRef]) -> z3.ExprRef | None:
        if isinstance(t, Var):
            if t.annots or t.negated or t.ns is not None:
                return None
            return self.var(t.name, env)
        if isinstance(t, Number):
            return VAL.num(z3.RealVal(t.value))
        if t.ground and t.inert and isinstance(t, Struct | String | ListTerm):
            return self.symbol(t)
        return None

    def arith(
        self, t: Term, env: dict[str, z3.ExprRef], reqs: list[z3.BoolRef]
    ) -> z3.ArithRef | None:
        if isinstance(t, Number):
            return z3.RealVal(t.value)
        if isinstance(t, Var):
            v = self.value(t, env)
            if v is None:
                return None
            reqs.append(VAL.is_num(v))
            return VAL.n(v)
        if isinstance(t, UnaryMinus):
            a = self.arith(t.operand, env, reqs)
            return None if a is None else -a
        if isinstance(t, BinOp):
            left = self.arith(t.left, env, reqs)
            right = self.arith(t.right, env, reqs)
            if left is None or right is None:
                return None
            if t.op is ArithOp.ADD:
                return left + right
            if t.op is ArithOp.SUB:
                return left - right
            if t.op is ArithOp.MUL:
                return left * right
            if t.op is ArithOp.DIV and isinstance(t.right, Number) and t.right.value != 0:
                return left / right
        return None

    # ---- formulas ----------------------------------------------------------------------------

    def formula(self, t: Term, env: dict[str, z3.ExprRef], depth: int = 0) -> z3.BoolRef:
        if isinstance(t, And):
            left = self.formula(t.left, env, depth)
            return z3.And(left, self.formula(t.right, env, depth))
        if isinstance(t, Or):
            left = self.formula(t.left, env, depth)
            return z3.Or(left, self.formula(t.right, env, depth))
        if isinstance(t, Not):
            inner_env = dict(env)
            mark = len(self.created)
            body = self.formula(t.operand, inner_env, depth)
            local = self.created[mark:]
            del self.created[mark:]
            return z3.Not(z3.Exists(local, body) if local else body)
        if isinstance(t, RelExpr):
            return self.relation(t, env)
        if isinstance(t, Struct):
            if t.functor in ("true", "false") and not t.args and not t.annots:
                return z3.BoolVal(t.functor == "true")
            if t.is_internal or t.annots or t.ns is not None:
                return self.fresh()
            vals = [self.value(a, env) for a in t.args]
            if any(v is None for v in vals):
                return self.fresh()
            return self.literal(key_of(t), vals, depth)
        return self.fresh()

    def relation(self, t: RelExpr, env: dict[str, z3.ExprRef]) -> z3.BoolRef:
        reqs: list[z3.BoolRef] = []
        if t.op in _CMP:
            lv, rv = self.simple(t.left, env), self.simple(t.right, env)
            if lv is not None and rv is not None:
                return self.ordered(t.op, lv, rv)
            left = self.arith(t.left, env, reqs)
            right = self.arith(t.right, env, reqs)
            if left is None or right is None:
                return self.fresh()
            # an operand that is not a number makes Jason's value NaN (with a warning): unknown
            return z3.If(z3.And(*reqs), _real_cmp(t.op, left, right), self.fresh())
        if t.op in (RelOp.EQ, RelOp.NE, RelOp.UNIFY):
            lv = self.value(t.left, env)
            rv = self.value(t.right, env)
            eq: z3.BoolRef
            if lv is not None and rv is not None:
                eq = lv == rv
            else:
                la = self.arith(t.left, env, reqs) if lv is None else None
                ra = self.arith(t.right, env, reqs) if rv is None else None
                if lv is not None and ra is not None:
                    eq = z3.And(VAL.is_num(lv), VAL.n(lv) == ra, *reqs)
                elif rv is not None and la is not None:
                    eq = z3.And(VAL.is_num(rv), VAL.n(rv) == la, *reqs)
                elif la is not None and ra is not None:
                    eq = z3.And(*reqs, la == ra)
                else:
                    return self.fresh()
            return z3.Not(eq) if t.op is RelOp.NE else eq
        return self.fresh()

    def simple(self, t: Term, env: dict[str, z3.ExprRef]) -> z3.ExprRef | None:
        """The value of a variable, a number or a ground term; None for an expression."""
        if isinstance(t, Var | Number) or (t.ground and t.inert):
            return self.value(t, env)
        return None

    def ordered(self, op: RelOp, lv: z3.ExprRef, rv: z3.ExprRef) -> z3.BoolRef:
        """``lv op rv`` in the standard order: numbers by value, before every other term,
        other terms by their place in the order (see :meth:`_collect_symbols`)."""
        lower = op in (RelOp.LT, RelOp.LE)
        return z3.If(
            z3.And(VAL.is_num(lv), VAL.is_num(rv)),
            _real_cmp(op, VAL.n(lv), VAL.n(rv)),
            z3.If(
                VAL.is_num(lv),
                z3.BoolVal(lower),
                z3.If(
                    VAL.is_num(rv),
                    z3.BoolVal(not lower),
                    _int_cmp(op, VAL.s(lv), VAL.s(rv)),
                ),
            ),
        )

    def literal(self, key: Key, vals: list[z3.ExprRef], depth: int) -> z3.BoolRef:
        """``p(v1..vn)``: the belief base's relation, or one of the rules for ``p/n``."""
        options: list[z3.BoolRef] = []
        self.used.add(key)
        if key in self.believable or key not in self.rules:  # the belief base's part
            rel = self.relations.get(key)
            if rel is None:
                name = f"{'~' if key[2] else ''}{key[0]}/{key[1]}"
                rel = z3.Function(name, *([VAL] * key[1]), z3.BoolSort())
                self.relations[key] = rel
            options.append(rel(*vals))
            # the initial beliefs nothing removes are in the belief base in every state
            for fact in self.persistent.get(key, ()):
                fvals = [self.value(a, {}) for a in fact.args]
                if all(fv is not None for fv in fvals):
                    options.append(z3.And(*[fv == v for fv, v in zip(fvals, vals, strict=True)]))
        for r in self.rules.get(key, ()):
            if depth >= RULE_DEPTH:
                options.append(self.fresh())
                continue
            renv: dict[str, z3.ExprRef] = {}
            mark = len(self.created)
            conj: list[z3.BoolRef] = []
            for arg, v in zip(r.head.args, vals, strict=True):
                if isinstance(arg, Var) and not arg.annots and arg.name not in renv:
                    if arg.name[0] != "_":
                        renv[arg.name] = v
                    continue
                hv = self.value(arg, renv)
                conj.append(self.fresh() if hv is None else hv == v)
            conj.append(self.formula(r.body, renv, depth + 1))
            local = self.created[mark:]
            del self.created[mark:]
            body = z3.And(*conj)
            options.append(z3.Exists(local, body) if local else body)
        return z3.Or(*options) if options else z3.BoolVal(False)

    def applies(self, p: Plan, event: list[z3.ExprRef]) -> Applies:
        """When ``p`` is relevant and applicable for the event ``event``."""
        self.exact = True
        env: dict[str, z3.ExprRef] = {}
        mark = len(self.created)
        conj: list[z3.BoolRef] = []
        lit = p.trigger.literal
        assert isinstance(lit, Struct)
        if lit.annots:
            conj.append(self.fresh())
        for arg, e in zip(lit.args, event, strict=True):
            if isinstance(arg, Var) and not arg.annots and arg.name not in env:
                if arg.name[0] != "_":
                    env[arg.name] = e
                continue
            v = self.value(arg, env)
            conj.append(self.fresh() if v is None else v == e)
        if p.context is not None:
            conj.append(self.formula(p.context, env))
        local = self.created[mark:]
        del self.created[mark:]
        body = z3.And(*conj) if conj else z3.BoolVal(True)
        return Applies(p, z3.Exists(local, body) if local else body, self.exact)


def _real_cmp(op: RelOp, a: z3.ArithRef, b: z3.ArithRef) -> z3.BoolRef:
    return {RelOp.LT: a < b, RelOp.LE: a <= b, RelOp.GT: a > b, RelOp.GE: a >= b}[op]


_int_cmp = _real_cmp


GroupKey = tuple[TriggerOp, TriggerType, str, str, int]


def plan_groups(ix: Index) -> dict[GroupKey, list[Plan]]:
    """The plans of each trigger (operator, type, namespace, functor, arity), in library
    order. A module included in two namespaces gives two groups."""
    groups: dict[GroupKey, list[Plan]] = defaultdict(list)
    for p in ix.plans:
        lit = p.trigger.literal
        if isinstance(lit, Struct) and not lit.negated:
            ns = "" if lit.ns is None else format_term(lit.ns)
            groups[(p.trigger.op, p.trigger.type, ns, lit.functor, len(lit.args))].append(p)
    return groups


_SOLVER: list[z3.Solver] = []


def _check(*formulas: z3.BoolRef) -> tuple[z3.CheckSatResult, z3.ModelRef | None]:
    """Whether the formulas can hold together (and a model when they can), on one solver kept
    between calls (push/pop: creating a solver per question costs more than most questions)."""
    if not _SOLVER:
        s = z3.Solver()
        s.set("timeout", TIMEOUT_MS)
        _SOLVER.append(s)
    s = _SOLVER[0]
    s.push()
    try:
        s.add(*formulas)
        r = s.check()
        return r, (s.model() if r == z3.sat else None)
    finally:
        s.pop()


def _line(p: Plan, ix: Index) -> str:
    loc = loc_of(p, ix.top)
    return f"line {loc.line}" if loc.file == ix.top.file else f"{display_path(loc.file)}:{loc.line}"


def _show(v: z3.ExprRef, names: dict[int, str]) -> str:
    if z3.is_app_of(v, VAL.num.kind()) and v.decl() == VAL.num:
        r = v.arg(0)
        return str(r.as_fraction() if r.denominator_as_long() != 1 else r.as_long())
    if v.decl() == VAL.sym:
        k = v.arg(0).as_long()
        return names.get(k, "something else")
    return "anything"


def _witness(m: z3.ModelRef, lit: Struct, event: list[z3.ExprRef], enc: Encoder) -> str:
    names = {k: format_term(t) for t, k in enc.symbols.items()}
    args = [_show(m.eval(e, model_completion=True), names) for e in event]
    text = lit.functor + (f"({', '.join(args)})" if args else "")
    held = []
    for key, rel in enc.relations.items():
        if key not in enc.used:
            continue
        interp = m[rel] if rel in m.decls() else None
        if interp is None:
            held.append(f"no {key[0]}/{key[1]}")
            continue
        if key[1] == 0:
            held.append(
                f"{key[0]}" if z3.is_true(m.eval(rel(), model_completion=True)) else f"no {key[0]}"
            )
            continue
        entries = interp.as_list()
        rows = [e for e in entries[:-1] if z3.is_true(e[-1])]
        if z3.is_true(entries[-1]):
            held.append(f"{key[0]}/{key[1]} for almost anything")
        elif not rows:
            held.append(f"no {key[0]}/{key[1]}")
        else:
            shown = ", ".join(
                f"{key[0]}({', '.join(_show(x, names) for x in row[:-1])})" for row in rows[:3]
            )
            held.append(shown)
    return text + (" with " + "; ".join(held) if held else "")


def _adoptions(
    enc: Encoder, ix: Index, ns: str, functor: str, arity: int, event: list[z3.ExprRef]
) -> z3.BoolRef | None:
    """The events the program can post for ``+!functor/arity``: one of its ``!g(...)`` (and
    initial goals), each argument equal to what the site writes (a bound variable: anything).
    Any event when the goal is never adopted here, adopted through a variable (``!G``), or
    asked for by another agent (``achieve``). None (unknown) when a site may leave a variable
    unbound: that event unifies with whatever a plan's trigger writes, which no value encodes."""
    key = (functor, arity, False)
    if ix.any_goal_adopted or key in ix.source.achieved:
        return z3.BoolVal(True)
    sites = []
    for goal, _ in ix.adopted:
        gns = "" if goal.ns is None else format_term(goal.ns)
        if goal.functor != functor or len(goal.args) != arity or gns != ns:
            continue
        if any(open_goal is goal for open_goal in ix.open_goals):
            return None
        env: dict[str, z3.ExprRef] = {}
        mark = len(enc.created)
        conj = []
        for arg, e in zip(goal.args, event, strict=True):
            v = enc.simple(arg, env)
            if v is not None:
                conj.append(v == e)
            else:
                reqs: list[z3.BoolRef] = []
                a = enc.arith(arg, env, reqs)
                if a is not None:
                    conj.append(z3.Or(VAL.is_sym(e), z3.And(VAL.is_num(e), VAL.n(e) == a)))
        local = enc.created[mark:]
        del enc.created[mark:]
        body = z3.And(*conj) if conj else z3.BoolVal(True)
        sites.append(z3.Exists(local, body) if local else body)
    return z3.Or(*sites) if sites else z3.BoolVal(True)


def _nicer(
    m: z3.ModelRef, event: list[z3.ExprRef], enc: Encoder, *facts: z3.BoolRef
) -> z3.ModelRef:
    """A witness with readable values if one exists: numbers between -10 and 10, symbols the
    program writes; else ``m``."""
    if not event:
        return m
    known = sorted(k for k in enc.symbols.values() if k < 10**9)
    small = [z3.And(VAL.is_num(e), VAL.n(e) >= -10, VAL.n(e) <= 10) for e in event]
    written = [
        z3.And(VAL.is_sym(e), z3.Or(*[VAL.s(e) == k for k in known]))
        if known
        else z3.BoolVal(False)
        for e in event
    ]
    for nice in (small, [z3.Or(a, b) for a, b in zip(small, written, strict=True)]):
        r, better = _check(*facts, *nice)
        if r == z3.sat and better is not None:
            return better
    return m


def _finding(code: str, p: Plan, ix: Index, message: str, hint: str = "") -> Finding:
    loc: Loc = loc_of(p, ix.top)
    return Finding(code, loc.file, loc.line, loc.column, message, hint)


def context_findings(ix: Index) -> Iterator[Finding]:
    """Every AB2xx finding of one agent (the four checks share the encoding)."""
    enc = Encoder(ix)
    priority = ix.uses_priority
    for (op, kind, ns, functor, arity), plans in plan_groups(ix).items():
        if ns and not ns[0].islower():
            continue  # a variable namespace: relevant to every namespace, left out
        event = [z3.Const(f"E{i}", VAL) for i in range(arity)]
        enc.used = set()
        apps = [enc.applies(p, event) for p in plans]
        dead: set[int] = set()
        for i, a in enumerate(apps):
            if a.plan.context is None:
                continue
            r, _ = _check(a.formula)
            if r == z3.unsat:
                dead.add(i)
                yield _finding(
                    "AB201",
                    a.plan,
                    ix,
                    f"plan for {print_trigger(a.plan.trigger)} can never apply: its context never holds",
                    "the context contradicts itself (or its rules)",
                )
        if ix.own_selection or any(q is p for p in plans for q in ix.rewritten):
            continue  # which plan is chosen is not Jason's: only dead plans are certain
        for i, a in enumerate(apps):
            if i in dead:
                continue
            if priority:
                if is_default(a.plan):
                    earlier = [
                        b
                        for j, b in enumerate(apps)
                        if j != i and (not is_default(b.plan) or j < i)
                    ]
                else:
                    earlier = [b for b in apps[:i] if not is_default(b.plan)]
                code = "AB203"
            else:
                earlier = apps[:i]
                code = "AB202"
            earlier = [b for b in earlier if apps.index(b) not in dead]
            if not earlier:
                continue
            cover = next(
                (b for b in earlier if _check(a.formula, z3.Not(b.formula))[0] == z3.unsat), None
            )
            if cover is not None:
                by = f"the plan at {_line(cover.plan, ix)} applies"
            elif (
                len(earlier) > 1
                and _check(a.formula, z3.Not(z3.Or(*[b.formula for b in earlier])))[0] == z3.unsat
            ):
                by = "the plans at " + ", ".join(_line(b.plan, ix) for b in earlier) + " apply"
            else:
                continue
            sel = "prioritised selection" if priority else "Jason's selection"
            dead.add(i)  # never chosen: left out of the overlap and gap reports
            yield _finding(
                code,
                a.plan,
                ix,
                f"plan for {print_trigger(a.plan.trigger)} is never chosen under {sel}: {by} whenever it does",
                "reorder the plans, or make the context more specific",
            )
        live = [a for i, a in enumerate(apps) if i not in dead]
        # (the gap check below still counts every plan: a shadowed plan's cases are covered)
        specific = [a for a in live if not is_default(a.plan) and a.exact]
        for j, b in enumerate(specific):
            for a in specific[:j]:
                r, m = _check(a.formula, b.formula)
                if r == z3.sat and m is not None:
                    m = _nicer(m, event, enc, a.formula, b.formula)
                    lit = b.plan.trigger.literal
                    assert isinstance(lit, Struct)
                    yield _finding(
                        "AB205",
                        b.plan,
                        ix,
                        f"this plan and the one at {_line(a.plan, ix)} can both apply, e.g. for {_witness(m, lit, event, enc)}",
                        "the earlier plan is chosen; make the contexts exclusive if that is not meant",
                    )
                    break
        if (
            op is TriggerOp.ADD
            and kind is TriggerType.ACHIEVE
            and (functor, arity) not in ix.failure_handlers
            and apps
            and all(a.exact for a in apps)
        ):
            inputs = _adoptions(enc, ix, ns, functor, arity, event)
            falls = z3.Not(z3.Or(*[a.formula for a in apps]))
            r, m = _check(inputs, falls) if inputs is not None else (z3.unknown, None)
            if r == z3.sat and m is not None and inputs is not None:
                m = _nicer(m, event, enc, inputs, falls)
                first = plans[0]
                lit = first.trigger.literal
                assert isinstance(lit, Struct)
                yield _finding(
                    "AB204",
                    first,
                    ix,
                    f"no plan for +!{functor}/{arity} applies for {_witness(m, lit, event, enc)}: the goal fails",
                    f"add a default plan or a -!{functor} plan",
                )


#: the context checks: one function reports all four codes (the caller filters by code)
CONTEXT_CHECKS = {code: context_findings for code in ("AB201", "AB202", "AB203", "AB204", "AB205")}
