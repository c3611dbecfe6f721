"""Properties of name spaces and rules as terms: ``.namespace_set_prop``,
``.namespace_get_prop`` and ``.relevant_rules`` (Jason's ``jason/stdlib/{namespace_set_prop,
namespace_get_prop,relevant_rules}.java``).

Jason keeps a name space's properties in its belief base, in a Java ``HashMap`` per name
space: here they are in the agent's heap (under :data:`NS_PROPS`, apart from the objects of
``.set``/``.queue``/``.map``, whose numbers start at 0), and listed in the order that
``HashMap`` lists them (by the atoms' hash codes), so ``.findall`` over the keys answers as
Jason does.
"""

from __future__ import annotations

from collections.abc import Iterator

from agentbox.lang.ast import CodeTerm, ListTerm, Rule, Struct, Term, Var, atom
from agentbox.lang.order import sorted_annots
from agentbox.semantics.calls import Call
from agentbox.semantics.logic import Query
from agentbox.semantics.registry import body_action, internal_action
from agentbox.semantics.stdlib.terms import check_arity, wrong_argument
from agentbox.semantics.terms import Subst, free_vars, resolve, substitute, unify

__all__ = ["NS_PROPS", "java_hash_order"]

NS_PROPS = -1  # the heap slot of the name spaces' properties: {ns: ((key, value), ...)}


def _java_hash(text: str) -> int:
    h = 0
    for c in text:
        h = (31 * h + ord(c)) & 0xFFFFFFFF
    return h


_DEFAULT_NS_HASH = _java_hash("default")


def java_hash_order(keys: list[str]) -> list[str]:
    """``keys`` (atoms of the default name space, in insertion order) in the order a Java
    ``HashMap`` iterates them: by bucket (``Atom.hashCode`` is the functor's hash plus the
    name space's), a table of 16 buckets doubled whenever it is three quarters full."""
    size = 16
    while len(keys) > size * 3 // 4:
        size *= 2

    def bucket(k: str) -> int:
        h = (_java_hash(k) + _DEFAULT_NS_HASH) & 0xFFFFFFFF
        return (h ^ (h >> 16)) & (size - 1)

    return sorted(keys, key=bucket)  # stable: insertion order within a bucket


def _atom_name(t: Term) -> str | None:
    return t.functor if type(t) is Struct and t.is_atom else None


def _props(q: Query, ns: str) -> tuple[tuple[str, Term], ...]:
    step = q.step
    if step is None:
        return ()
    table: tuple[tuple[str, tuple[tuple[str, Term], ...]], ...] = step.heap.get(NS_PROPS) or ()
    for name, found in table:
        if name == ns:
            return found
    return ()


@body_action(".namespace_set_prop")
def namespace_set_prop(call: Call) -> bool:
    """``.namespace_set_prop(NS, Key, Value)``: the property ``Key`` of the name space ``NS``
    is ``Value`` (replacing any value it had)."""
    args = call.args
    check_arity(".namespace_set_prop", args, 3)
    ns = _atom_name(args[0])
    if ns is None:
        raise wrong_argument(
            ".namespace_set_prop", "first argument must be an atom (the namespace id)."
        )
    key = _atom_name(args[1])
    if key is None:
        raise wrong_argument(".namespace_set_prop", "second argument must be an atom (the key).")
    step = call.step
    # an immutable table (the heap is part of the agent's state, which a check hashes):
    # ((ns, ((key, value), ...)), ...)
    table = dict(step.heap.get(NS_PROPS) or ())
    before = table.get(ns, ())
    if any(k == key for k, _ in before):  # a HashMap keeps a replaced key where it was
        props = tuple((k, args[2] if k == key else v) for k, v in before)
    else:
        props = (*before, (key, args[2]))
    table[ns] = props
    step.heap = step.heap.set(NS_PROPS, tuple(table.items()))
    return True


@internal_action(".namespace_get_prop")
def namespace_get_prop(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.namespace_get_prop(NS, Key, Value[, Default])``: the value of a property (or
    ``Default`` when there is none); with ``Key`` free, each key (and its value) in turn."""
    check_arity(".namespace_get_prop", args, 2, 4)
    ns_t = resolve(args[0], s, q)
    ns = _atom_name(ns_t)
    if ns is None:
        raise wrong_argument(
            ".namespace_get_prop", "first argument must be an atom (the namespace id)."
        )
    props = dict(_props(q, ns))
    key_t = resolve(args[1], s, q)
    if type(key_t) is not Var:
        key = _atom_name(key_t)
        value = props.get(key) if key is not None else None
        if value is not None and len(args) > 2:
            s1 = unify(args[2], value, s, q)
        elif value is None and len(args) == 4:
            s1 = unify(args[3], args[2], s, q)
        else:
            s1 = s if value is not None else None
        if s1 is not None:
            yield s1
        return
    for key in java_hash_order(list(props)):
        s1 = unify(key_t, atom(key), s, q)
        if s1 is not None and len(args) == 3:
            s1 = unify(args[2], props[key], s1, q)
        if s1 is not None:
            yield s1


@internal_action(".relevant_rules")
def relevant_rules(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.relevant_rules(Pattern, Rules)``: the rules of the belief base whose head unifies
    with ``Pattern``, as rule terms without their sources."""
    check_arity(".relevant_rules", args, 2)
    pattern = resolve(args[0], s, q)
    if type(pattern) is not Struct:
        return
    found: list[Term] = []
    for item in q.beliefs.predicate(
        pattern.functor, len(pattern.args), pattern.negated, pattern.ns
    ):
        if type(item) is not Rule:
            continue
        renamed = substitute(item.head, q.fresh(free_vars(item.head)))
        if unify(pattern, renamed, s, q) is None:
            continue
        head = item.head.with_annots(
            sorted_annots(
                a for a in item.head.annots if not (type(a) is Struct and a.functor == "source")
            )
        )
        found.append(CodeTerm(Rule(head, item.body, item.loc)))
    s1 = unify(args[1], ListTerm(tuple(found)), s, q)
    if s1 is not None:
        yield s1
