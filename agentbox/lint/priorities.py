"""Priority checks (AB3xx) for Agent in a Box agents: categories and atomic plans.

A plan's category is its trigger's, by the agent's category beliefs read as the prioritised
selection reads them (:meth:`Index.category_of`); the order is the agent's
``behaviour_priority`` or the default safety > health > map > mission > navigation > movement.
"""

from __future__ import annotations

from collections.abc import Iterator

from agentbox.lang.ast import (
    CodeTerm,
    DeedKind,
    ListTerm,
    Plan,
    Struct,
    Trigger,
    TriggerOp,
    TriggerType,
)
from agentbox.lang.printer import format_term, print_trigger
from agentbox.lint.index import Index, context_literals, loc_of, subgoals, walk_body
from agentbox.lint.registry import Finding

__all__ = ["PRIORITY_CHECKS", "is_atomic"]


def is_atomic(p: Plan) -> bool:
    return any(isinstance(a, Struct) and a.functor == "atomic" and not a.args for a in p.annots)


def _finding(code: str, p: Plan | Struct, ix: Index, message: str, hint: str = "") -> Finding:
    loc = loc_of(p, ix.top)
    return Finding(code, loc.file, loc.line, loc.column, message, hint)


def atomic_adopts_lower(ix: Index) -> Iterator[Finding]:
    """AB301: an atomic plan of category c adopting a goal of a category ranked below c: the
    lower behaviour then runs atomically, shutting out every other (safety too)."""
    rank = {c: i for i, c in enumerate(ix.categories)}
    for p in ix.plans:
        if not is_atomic(p):
            continue
        cat = ix.category_of(p.trigger)
        if cat is None:
            continue
        for goal, deed in subgoals(p):
            if deed.kind is not DeedKind.ACHIEVE:
                continue  # !!g is a new intention, outside the atomic one
            gcat = ix.category_of(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, goal))
            if gcat is not None and rank[gcat] > rank[cat]:
                yield _finding(
                    "AB301",
                    p,
                    ix,
                    f"atomic {cat} plan {print_trigger(p.trigger)} adopts !{goal.functor}, a {gcat} goal",
                    f"adopt it with !!{goal.functor} (a new intention) or drop [atomic]",
                )


def safety_not_atomic(ix: Index) -> Iterator[Finding]:
    """AB302: a safety plan without ``[atomic]`` can be interleaved with lower behaviour. A
    goal adopted only by atomic plans (or by its own plans) runs in their atomic intention, so
    its plans need no label of their own."""
    adopters: dict[tuple[str, int], list[Plan]] = {}
    for q in ix.plans:
        for g, _ in subgoals(q):
            adopters.setdefault((g.functor, len(g.args)), []).append(q)
    for p in ix.plans:
        lit = p.trigger.literal
        if p.trigger.type is TriggerType.ACHIEVE and isinstance(lit, Struct):
            by = adopters.get((lit.functor, len(lit.args)), [])
            same = [q for q in by if q.trigger.literal == lit or _same_trigger(q, p)]
            if by and all(is_atomic(q) or q in same for q in by) and any(is_atomic(q) for q in by):
                continue
        if (
            p.trigger.op is TriggerOp.ADD
            and ix.category_of(p.trigger) == "safety"
            and not is_atomic(p)
        ):
            yield _finding(
                "AB302",
                p,
                ix,
                f"safety plan {print_trigger(p.trigger)} is not atomic",
                "label it @name[atomic] so nothing runs between its steps",
            )


def _same_trigger(q: Plan, p: Plan) -> bool:
    a, b = q.trigger, p.trigger
    la, lb = a.literal, b.literal
    return (
        a.op is b.op
        and a.type is b.type
        and isinstance(la, Struct)
        and isinstance(lb, Struct)
        and (la.functor, len(la.args)) == (lb.functor, len(lb.args))
    )


def movement_tests_safety(ix: Index) -> Iterator[Finding]:
    """AB303: a movement plan whose context (or a condition in its body) tests a percept that
    is a safety trigger: the selection already runs the safety behaviour first."""
    safety = set()
    for cat, arg, _ in ix.category_beliefs():
        if cat == "safety":
            if isinstance(arg, Struct) and not arg.args:
                safety.add(arg.functor)
            elif isinstance(arg, CodeTerm):
                t = arg.as_trigger()
                if t is not None and isinstance(t.literal, Struct):
                    safety.add(t.literal.functor)
    for p in ix.plans:
        if ix.category_of(p.trigger) != "movement":
            continue
        conds = [p.context] + [c for _, c in walk_body(p.body) if c is not None]
        for c in conds:
            for lit in context_literals(c):
                if lit.functor in safety:
                    yield _finding(
                        "AB303",
                        p,
                        ix,
                        f"movement plan {print_trigger(p.trigger)} tests {format_term(lit)}, a safety percept",
                        "leave safety to the safety plans; the prioritised selection runs them first",
                    )
                    break


def category_twice(ix: Index) -> Iterator[Finding]:
    """AB304: a trigger named by two categories, or a category listed twice in the order."""
    seen: dict[str, str] = {}
    for cat, arg, belief in ix.category_beliefs():
        name = arg.functor if isinstance(arg, Struct) and not arg.args else format_term(arg)
        first = seen.setdefault(name, cat)
        if first != cat:
            yield _finding(
                "AB304",
                belief,
                ix,
                f"{name} is ranked as {first} and as {cat}",
                f"only {min((first, cat), key=ix.categories.index)} counts (the higher category)",
            )
    for b in ix.facts:
        if (
            b.functor == "behaviour_priority"
            and len(b.args) == 1
            and isinstance(b.args[0], ListTerm)
        ):
            names = [format_term(i) for i in b.args[0].items]
            dups = sorted({n for n in names if names.count(n) > 1})
            if dups:
                yield _finding(
                    "AB304",
                    b,
                    ix,
                    f"behaviour_priority lists {', '.join(dups)} twice",
                    "each category once, highest first",
                )


PRIORITY_CHECKS = {
    "AB301": atomic_adopts_lower,
    "AB302": safety_not_atomic,
    "AB303": movement_tests_safety,
    "AB304": category_twice,
}
