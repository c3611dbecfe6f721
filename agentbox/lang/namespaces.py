"""Modules: a program included into a namespace, ``{ include("m.asl", ns) }`` (Jason's modules).

Every belief, rule, goal and plan of the included program that does not name a namespace is put
in ``ns``: its literals — facts, rule heads and the literals of rule bodies and plan contexts,
triggers, goals, test goals and belief changes — become ``ns::literal``. Actions, internal
actions and the arguments of literals are left as they are, and so is a literal that names
another namespace; ``this_ns`` and ``::p`` (the module's own namespace) name ``ns``, as in
Jason; ``default::p`` stays in the default namespace (the parser keeps ``default::`` while it
reads a module). Jason's local namespaces (``{ begin namespace(priv, local) }``) are not
supported.
"""

from __future__ import annotations

from agentbox.lang.ast import (
    And,
    Body,
    Deed,
    DeedKind,
    Directive,
    For,
    Fork,
    Formula,
    Goal,
    If,
    Item,
    ListTerm,
    Not,
    Or,
    Plan,
    Program,
    Rule,
    Struct,
    Term,
    Trigger,
    While,
)

__all__ = ["THIS_NS", "in_namespace"]

# the namespace a module refers to itself by: ``this_ns``, or ``::p``; and the default one
THIS_NS = Struct("this_ns")
DEFAULT_NS = Struct("default")

# the body formulas whose term is a literal of the agent's mind (not an action)
_MENTAL = frozenset(DeedKind) - {
    DeedKind.ACTION,
    DeedKind.INTERNAL_ACTION,
    DeedKind.CONSTRAINT,
}


def in_namespace(program: Program, ns: Term) -> Program:
    """``program`` with everything that names no namespace put in ``ns``."""
    return Program(tuple(_item(i, ns) for i in program.items), program.source)


def _item(item: Item, ns: Term) -> Item:
    if isinstance(item, Struct):
        return _struct(item, ns)
    if isinstance(item, Rule):
        return Rule(_struct(item.head, ns), _formula_term(item.body, ns), item.loc)
    if isinstance(item, Goal):
        return Goal(_struct(item.literal, ns), item.loc)
    if isinstance(item, Plan):
        return _plan(item, ns)
    # a directive: a module's own includes and { begin ... } blocks go into the module too
    inner = in_namespace(item.included, ns) if item.included is not None else None
    items = tuple(_item(i, ns) for i in item.items) if item.items is not None else None
    return Directive(item.name, item.args, item.annots, items, inner, item.loc)


def _plan(p: Plan, ns: Term) -> Plan:
    t = p.trigger
    return Plan(
        Trigger(t.op, t.type, _literal(t.literal, ns), t.loc),
        _formula_term(p.context, ns) if p.context is not None else None,
        _body(p.body, ns),
        p.label,
        p.annots,
        p.goal_condition,
        tuple(_plan(sp, ns) for sp in p.subplans),
        p.loc,
    )


def _body(body: Body, ns: Term) -> Body:
    return tuple(_formula(f, ns) for f in body)


def _formula(f: Formula, ns: Term) -> Formula:
    if isinstance(f, Deed):
        if f.kind in _MENTAL:
            return Deed(f.kind, _literal(f.term, ns), f.loc)
        if f.kind is DeedKind.CONSTRAINT:
            return Deed(f.kind, _formula_term(f.term, ns), f.loc)
        return Deed(f.kind, _here(f.term, ns), f.loc)  # an action: ::p in its arguments
    if isinstance(f, If):
        return If(
            tuple((_formula_term(c, ns), _body(b, ns)) for c, b in f.branches),
            _body(f.else_body, ns) if f.else_body is not None else None,
            f.loc,
        )
    if isinstance(f, While):
        return While(_formula_term(f.condition, ns), _body(f.body, ns), f.loc)
    if isinstance(f, For):
        return For(_formula_term(f.condition, ns), _body(f.body, ns), f.loc)
    return Fork(f.join, tuple(_body(b, ns) for b in f.branches), f.loc)


def _formula_term(t: Term, ns: Term) -> Term:
    """A logical formula (context, rule body, condition) with its literals put in ``ns``."""
    if isinstance(t, And):
        return And(_formula_term(t.left, ns), _formula_term(t.right, ns))
    if isinstance(t, Or):
        return Or(_formula_term(t.left, ns), _formula_term(t.right, ns))
    if isinstance(t, Not):
        return Not(_formula_term(t.operand, ns))
    return _literal(t, ns)


def _literal(t: Term, ns: Term) -> Term:
    """``t`` in ``ns``, when it is a literal of no namespace (not an internal action); in its
    arguments, ``::p`` and ``this_ns`` name ``ns``."""
    return _struct(t, ns) if type(t) is Struct else t


def _struct(t: Struct, ns: Term) -> Struct:
    args = tuple(_here(a, ns) for a in t.args)
    if t.ns is None and "." not in t.functor:
        return Struct(t.functor, args, t.annots, t.negated, ns, t.loc)
    return Struct(t.functor, args, t.annots, t.negated, _here_ns(t.ns, ns), t.loc)


def _here_ns(name: Term | None, ns: Term) -> Term | None:
    """A namespace as the module names it: its own (``this_ns``) is ``ns``, ``default`` none."""
    if name == THIS_NS:
        return ns
    if name == DEFAULT_NS:
        return None
    return name


def _here(t: Term, ns: Term) -> Term:
    """``t`` with the module's own namespace (``this_ns``, written ``::p``) named: ``ns``."""
    if type(t) is Struct:
        if t == THIS_NS:
            return ns
        args = tuple(_here(a, ns) for a in t.args)
        here = _here_ns(t.ns, ns)
        if here is t.ns and all(a is b for a, b in zip(args, t.args, strict=True)):
            return t
        return Struct(t.functor, args, t.annots, t.negated, here, t.loc)
    if type(t) is ListTerm:
        tail = _here(t.tail, ns) if t.tail is not None else None
        return ListTerm(tuple(_here(i, ns) for i in t.items), tail)
    return t
