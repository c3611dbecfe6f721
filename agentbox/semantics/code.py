"""Terms inside plan terms (``{ +!g <- .print(X) }``): mapping a function over a plan,
trigger, body or rule, and listing the terms it contains."""

from __future__ import annotations

from collections.abc import Callable, Iterator

from agentbox.lang.ast import (
    Body,
    CodeTerm,
    Deed,
    For,
    Fork,
    Formula,
    If,
    Plan,
    Rule,
    Struct,
    Term,
    Trigger,
    While,
)

__all__ = [
    "code_terms",
    "map_code",
    "map_plan",
    "skeleton",
]

TermMap = Callable[[Term], Term]


def map_code(t: CodeTerm, fn: TermMap) -> CodeTerm:
    """``t`` with ``fn`` applied to every term it contains."""
    code = t.code
    if isinstance(code, Plan):
        return CodeTerm(map_plan(code, fn), t.loc)
    if isinstance(code, Trigger):
        return CodeTerm(_trigger(code, fn), t.loc)
    if isinstance(code, Rule):
        head = fn(code.head)
        return CodeTerm(
            Rule(head if isinstance(head, Struct) else code.head, fn(code.body), code.loc), t.loc
        )
    return CodeTerm(_body(code, fn), t.loc, t.bare)


def map_plan(p: Plan, fn: TermMap) -> Plan:
    return Plan(
        _trigger(p.trigger, fn),
        fn(p.context) if p.context is not None else None,
        _body(p.body, fn),
        p.label,
        tuple(fn(a) for a in p.annots),
        fn(p.goal_condition) if p.goal_condition is not None else None,
        tuple(map_plan(sp, fn) for sp in p.subplans),
        p.loc,
    )


def _trigger(t: Trigger, fn: TermMap) -> Trigger:
    return Trigger(t.op, t.type, fn(t.literal), t.loc)


def _body(body: Body, fn: TermMap) -> Body:
    return tuple(_formula(f, fn) for f in body)


def _formula(f: Formula, fn: TermMap) -> Formula:
    if isinstance(f, Deed):
        return Deed(f.kind, fn(f.term), f.loc)
    if isinstance(f, If):
        return If(
            tuple((fn(c), _body(b, fn)) for c, b in f.branches),
            _body(f.else_body, fn) if f.else_body is not None else None,
            f.loc,
        )
    if isinstance(f, While):
        return While(fn(f.condition), _body(f.body, fn), f.loc)
    if isinstance(f, For):
        return For(fn(f.condition), _body(f.body, fn), f.loc)
    return Fork(f.join, tuple(_body(b, fn) for b in f.branches), f.loc)


_HOLE = Struct("$term")


def skeleton(t: CodeTerm) -> tuple[CodeTerm, list[Term]]:
    """``t``'s shape, with every term it contains replaced by a hole, and those terms in order:
    two plan terms unify when their shapes are equal and their terms unify."""
    terms: list[Term] = []

    def take(x: Term) -> Term:
        terms.append(x)
        return _HOLE

    return map_code(t, take), terms


def code_terms(t: CodeTerm) -> Iterator[Term]:
    """Every term inside a plan term, for finding its variables."""
    code = t.code
    if isinstance(code, Plan):
        yield from _plan_terms(code)
    elif isinstance(code, Trigger):
        yield code.literal
    elif isinstance(code, Rule):
        yield code.head
        yield code.body
    else:
        yield from _body_terms(code)


def _plan_terms(p: Plan) -> Iterator[Term]:
    yield p.trigger.literal
    if p.context is not None:
        yield p.context
    yield from _body_terms(p.body)


def _body_terms(body: Body) -> Iterator[Term]:
    for f in body:
        if isinstance(f, Deed):
            yield f.term
        elif isinstance(f, If):
            for c, b in f.branches:
                yield c
                yield from _body_terms(b)
            if f.else_body is not None:
                yield from _body_terms(f.else_body)
        elif isinstance(f, While | For):
            yield f.condition
            yield from _body_terms(f.body)
        else:
            for b in f.branches:
                yield from _body_terms(b)
