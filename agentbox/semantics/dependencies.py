"""What a query can read: the predicates its rules reach, for caching answers safely.

A query for ``p`` reads the beliefs and rules of ``p`` and, through the bodies of ``p``'s rules,
of every predicate they mention, and so on. When every internal action and function those rules
call is pure, the answer depends on nothing else, so it can be kept for as long as those
predicates are unchanged — and since a belief base shares its unchanged predicates with the
bases that follow it, "unchanged" is an identity test.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from agentbox.lang.ast import CodeTerm, ExprNode, ListTerm, Rule, Struct, Term
from agentbox.semantics.beliefs import BeliefBase

__all__ = ["PURE", "Reads", "reads"]

# Internal actions and functions whose answers depend on their arguments (and on the beliefs
# their arguments name as queries) only.
PURE = frozenset(
    {
        ".member", ".length", ".concat", ".nth", ".reverse", ".max", ".min", ".sort",
        ".union", ".intersection", ".difference", ".findall", ".setof", ".count", ".ground",
        ".atom", ".number", ".string", ".structure", ".list", ".literal", ".substring",
        ".lower_case", ".upper_case", ".prefix", ".suffix", ".sublist", ".delete", ".empty",
        ".range", ".term2string", ".type",
    }
)  # fmt: skip
_IMPURE_FUNCTIONS = frozenset({"math.random", "system.time"})

Reads = tuple[tuple[tuple[str, int], tuple[Struct | Rule, ...]], ...]


def reads(bb: BeliefBase, roots: Iterable[tuple[str, int]]) -> Reads | None:
    """Every predicate a query for ``roots`` can read, with its current beliefs and rules (the
    tuple the base shares while the predicate is unchanged); None when the rules call
    something impure or hold code the analysis does not follow."""
    seen: dict[tuple[str, int], tuple[Struct | Rule, ...]] = {}
    todo = list(roots)
    while todo:
        key = todo.pop()
        if key in seen:
            continue
        items = bb.predicate(*key)
        seen[key] = items
        for item in items:
            if type(item) is not Rule:
                continue
            for t in _mentioned(item.body):
                if t is None:
                    return None
                name = t.functor
                if name.startswith("."):
                    if name not in PURE:
                        return None
                    continue
                if name in _IMPURE_FUNCTIONS:
                    return None
                todo.append((name, len(t.args)))
    return tuple(sorted(seen.items(), key=lambda kv: kv[0]))


def _mentioned(body: Term) -> Iterator[Struct | None]:
    """Every structure in a rule body (a query, an argument or a function call); None for
    anything else than terms and logical formulas."""
    stack: list[object] = [body]
    while stack:
        t = stack.pop()
        tt = type(t)
        if tt is Struct:
            assert isinstance(t, Struct)
            yield t
            stack.extend(t.args)
        elif tt is ListTerm:
            assert isinstance(t, ListTerm)
            stack.extend(t.items)
            if t.tail is not None:
                stack.append(t.tail)
        elif isinstance(t, ExprNode):
            stack.extend(getattr(t, f) for f in t._fields if f != "op")
        elif tt is CodeTerm or not isinstance(t, Term):
            yield None
