"""Logical consequence: answering queries over beliefs and rules, with backtracking.

``solve(formula, s, q)`` yields every substitution under which ``formula`` follows from the
belief base, in Jason's order: beliefs and rules of a predicate in the base's order, ``&`` left
to right, ``|`` left then right. ``not f`` succeeds (binding nothing) when ``f`` has no answer.
Relational operators compare numbers by value and other terms by the standard order; ``=``
unifies and ``=..`` converts between a literal and ``[functor, [args], [annotations]]``.
Internal actions usable in contexts and rules (``.member``, ``.length``...) answer through the
registry the query carries.

Rules and non-ground facts are renamed apart at each use. A query that goes deeper than
``Query.max_depth`` rule calls stops with a :class:`RecursionLimit` error naming the rule.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from itertools import combinations
from typing import TYPE_CHECKING, Any

from agentbox.lang.ast import (
    NIL,
    And,
    BinOp,
    CodeTerm,
    ListTerm,
    Not,
    Number,
    Or,
    Plan,
    RelExpr,
    RelOp,
    Rule,
    String,
    Struct,
    Term,
    UnaryMinus,
    Var,
    atom,
)
from agentbox.lang.order import order_key, sorted_annots
from agentbox.lang.printer import format_term
from agentbox.lang.tails import split_tail
from agentbox.semantics.calls import query_call
from agentbox.semantics.errors import ReasoningError, RecursionLimit
from agentbox.semantics.registry import takes_unground
from agentbox.semantics.terms import Subst, deref, free_vars, resolve, substitute, unify

if TYPE_CHECKING:
    from agentbox.semantics.beliefs import BeliefBase

__all__ = ["DEFAULT_MAX_DEPTH", "Query", "QueryFunction", "matches", "solve", "solve_first"]

DEFAULT_MAX_DEPTH = 400

# An internal action used in a query: (arguments as written, substitution, query) -> answers.
QueryFunction = Callable[[tuple[Term, ...], Subst, "Query"], Iterator[Subst]]


class Query:
    """What a query needs: the beliefs, the internal actions and functions it may call, and a
    counter for renaming rules apart. One is made per reasoning step."""

    __slots__ = (
        "beliefs",
        "counter",
        "depth",
        "functions_table",
        "max_depth",
        "query_actions",
        "step",
    )

    def __init__(
        self,
        beliefs: BeliefBase,
        query_actions: dict[str, QueryFunction],
        functions: dict[tuple[str, int], Callable[[tuple[Term, ...], Query], Term]],
        max_depth: int = DEFAULT_MAX_DEPTH,
    ) -> None:
        self.beliefs = beliefs
        self.query_actions = query_actions
        self.functions_table = functions
        self.max_depth = max_depth
        self.counter = 0
        self.depth = 0
        # the reasoning step this query belongs to (clock, random numbers, .set/.queue objects)
        self.step: Any = None

    @classmethod
    def of(cls, beliefs: BeliefBase, config: Any) -> Query:
        """The query over ``beliefs`` with an agent's internal actions, functions and depth
        limit (``config``: its :class:`~agentbox.semantics.program.AgentConfig`)."""
        return cls(beliefs, config.query_actions, config.functions, config.max_depth)

    # the Evaluator protocol of agentbox.semantics.terms
    def function(self, name: str, arity: int) -> Callable[[tuple[Term, ...]], Term] | None:
        f = self.functions_table.get((name, arity))
        if f is None:
            return None
        return lambda args: f(args, self)

    def takes_unground(self, name: str, arity: int) -> bool:

        return takes_unground(self.functions_table.get((name, arity)))

    def fresh(self, names: list[str]) -> dict[str, Term]:
        """A renaming of ``names`` apart from every other variable of this query."""
        self.counter += 1
        n = self.counter
        return {name: Var(f"#r{n}_{name}") for name in names}


_RULE_VARS: dict[Rule, list[str]] = {}


def _rule_vars(rule: Rule) -> list[str]:
    names = _RULE_VARS.get(rule)
    if names is None:
        names = free_vars(rule.body, None, free_vars(rule.head))
        _RULE_VARS[rule] = names
    return names


def solve_first(formula: Term, s: Subst, q: Query) -> Subst | None:
    """The first answer to ``formula``, or None."""
    for answer in solve(formula, s, q):
        return answer
    return None


def solve(formula: Term, s: Subst, q: Query) -> Iterator[Subst]:
    """Every substitution extending ``s`` under which ``formula`` holds."""
    t = formula
    tt = type(t)
    if tt is Var:
        t = deref(t, s)
        tt = type(t)
        if tt is Var:
            raise ReasoningError("unbound_variable", f"the variable {t.name} has no value to query")  # type: ignore[attr-defined]
    if tt is Struct:
        return _literal(t, s, q)  # type: ignore[arg-type]
    if tt is And:
        return _and(t, s, q)  # type: ignore[arg-type]
    if tt is RelExpr:
        return _relational(t, s, q)  # type: ignore[arg-type]
    if tt is Not:
        return _not(t, s, q)  # type: ignore[arg-type]
    if tt is Or:
        return _or(t, s, q)  # type: ignore[arg-type]

    raise ReasoningError("invalid_query", f"{format_term(t)} is not a formula that can be queried")


def _and(t: And, s: Subst, q: Query) -> Iterator[Subst]:
    right = t.right
    for s1 in solve(t.left, s, q):
        yield from solve(right, s1, q)


def _or(t: Or, s: Subst, q: Query) -> Iterator[Subst]:
    yield from solve(t.left, s, q)
    yield from solve(t.right, s, q)


def _not(t: Not, s: Subst, q: Query) -> Iterator[Subst]:
    for _ in solve(t.operand, s, q):
        return
    yield s


def _literal(lit: Struct, s: Subst, q: Query) -> Iterator[Subst]:
    functor = lit.functor
    if not lit.args and not lit.annots and lit.ns is None and not lit.negated:
        if functor == "true":
            return iter((s,))
        if functor == "false":
            return iter(())
    if "." in functor:
        qa = q.query_actions.get(functor)
        if qa is None:
            return _body_action(lit, s, q)
        return qa(lit.args, s, q)
    return _beliefs(lit, s, q)


def _body_action(lit: Struct, s: Subst, q: Query) -> Iterator[Subst]:
    """An internal action with effects (``.my_name``, ``.print``...) in a context or a rule:
    Jason runs any internal action there (see :func:`agentbox.semantics.calls.query_call`)."""
    step = q.step
    action = step.config.body_actions.get(lit.functor) if step is not None else None
    if action is None:
        raise ReasoningError(
            "unknown_internal_action",
            f"there is no internal action {lit.functor} usable in a query (context or rule)",
        )
    return query_call(step, action, lit, s)


# a predicate with at least this many beliefs is searched by another argument when the first
# is not known
_INDEX_OTHER_ARGUMENTS = 8


def _beliefs(lit: Struct, s: Subst, q: Query) -> Iterator[Subst]:
    first: Term | None = None
    candidates: Iterable[Struct | Rule] | None = None
    args = lit.args
    if args:
        a0 = args[0]
        if not a0.inert:
            a0 = resolve(a0, s, q)
        if a0.ground:
            first = a0
        elif len(args) > 1 and q.beliefs.size(lit) >= _INDEX_OTHER_ARGUMENTS:
            for pos in range(1, len(args)):
                a = args[pos]
                if not a.inert:
                    a = resolve(a, s, q)
                if a.ground and not (type(a) is Struct and a.annots):  # annotations unify by subset
                    candidates = q.beliefs.candidates_at(lit, pos, a)
                    break
    annots_open = bool(lit.annots) and not all(a.ground for a in lit.annots)
    if candidates is None:
        candidates = q.beliefs.candidates(lit, first)
    for item in candidates:
        if type(item) is Struct:
            fact: Struct = item
            if not fact.ground:
                fact = substitute(fact, q.fresh(free_vars(fact)))  # type: ignore[assignment]
            if annots_open and fact.annots:
                yield from _with_annots(lit, fact, s, q)
            else:
                s1 = unify(lit, fact, s, q)
                if s1 is not None:
                    yield s1
        else:
            yield from _rule(lit, item, s, q)  # type: ignore[arg-type]


def matches(lit: Struct, s: Subst, q: Query) -> Iterator[tuple[Subst, Struct | None]]:
    """Each answer to the literal ``lit`` from the beliefs and rules, in the base's order, with
    the belief it matched (None when a rule gave it) — what Jason's ``Content[|Annots]`` query
    of its askOne answer sees (``kqmlPlans.asl``, ``bel_no_source_self``)."""
    annots_open = bool(lit.annots) and not all(a.ground for a in lit.annots)
    for item in q.beliefs.candidates(lit, None):
        if type(item) is Struct:
            fact: Struct = item
            if not fact.ground:
                fact = substitute(fact, q.fresh(free_vars(fact)))  # type: ignore[assignment]
            if annots_open and fact.annots:
                for s1 in _with_annots(lit, fact, s, q):
                    yield s1, fact
            else:
                one = unify(lit, fact, s, q)
                if one is not None:
                    yield one, fact
        else:
            for s1 in _rule(lit, item, s, q):  # type: ignore[arg-type]
                yield s1, None


def _with_annots(lit: Struct, fact: Struct, s: Subst, q: Query) -> Iterator[Subst]:
    """Every way the query's annotations (some with variables) match the belief's, as Jason's
    ``Literal.logicalConsequence``: the belief with each subset of its annotations of the
    query's size, in order (``p[X,Y]`` and ``p[a,b,c]``: ``[a,b]``, ``[a,c]``, ``[b,c]``); a
    query with a tail (``p[A|R]``) unifies once, without backtracking on annotations."""
    items, tail = split_tail(lit.annots)
    if tail is not None:
        s1 = unify(lit, fact, s, q)
        if s1 is not None:
            yield s1
        return
    for subset in combinations(fact.annots, len(items)):
        s1 = unify(lit, fact.with_annots(subset), s, q)
        if s1 is not None:
            yield s1


def _rule(lit: Struct, rule: Rule, s: Subst, q: Query) -> Iterator[Subst]:
    renaming = q.fresh(_rule_vars(rule))
    head = substitute(rule.head, renaming)
    s1 = unify(lit, head, s, q)
    if s1 is None:
        return
    if q.depth >= q.max_depth:
        raise RecursionLimit(f"{format_term(rule.head)} :- ...", q.max_depth)
    body = substitute(rule.body, renaming)
    q.depth += 1
    try:
        yield from solve(body, s1, q)
    finally:
        q.depth -= 1


# ---- relational expressions -------------------------------------------------------------------


def _relational(r: RelExpr, s: Subst, q: Query) -> Iterator[Subst]:
    op = r.op
    left = resolve(r.left, s, q)
    right = resolve(r.right, s, q)
    if op is RelOp.UNIFY:
        s1 = unify(left, right, s, q)
        if s1 is not None:
            yield s1
        return
    if op is RelOp.EQ:
        if left == right:
            yield s
        return
    if op is RelOp.NE:
        if left != right:
            yield s
        return
    if op is RelOp.UNIV:
        yield from _univ(left, right, s, q)
        return
    if compare(op, left, right):
        yield s


def compare(op: RelOp, left: Term, right: Term) -> bool:
    """``left op right`` for ``< <= > >=``: numbers by value, other terms by the standard order."""
    if type(left) is Number and type(right) is Number:
        x: Any = left.value
        y: Any = right.value
    else:
        for side in (left, right):
            if type(side) in (BinOp, UnaryMinus) or not side.ground:
                raise ReasoningError(
                    "arithmetic_error",
                    f"cannot compare {format_term(left)} {op.value} {format_term(right)}: "
                    "a variable has no value",
                )
        x, y = order_key(left), order_key(right)
    if op is RelOp.LT:
        return x < y  # type: ignore[no-any-return]
    if op is RelOp.LE:
        return x <= y  # type: ignore[no-any-return]
    if op is RelOp.GT:
        return x > y  # type: ignore[no-any-return]
    return x >= y  # type: ignore[no-any-return]


# The namespace Jason names the default one, in ``=..`` lists.
DEFAULT_NS = atom("default")


def _plan_as_list(p: Plan) -> ListTerm:
    """``{ @l +!g : c <- b } =.. [l, {+!g}, c, {b}]`` (Jason's ``Plan.getAsListOfTerms``): no
    context is ``true``, no label a fresh variable."""
    label: Term = Struct(p.label, (), p.annots) if isinstance(p.label, str) else Var("_")
    if isinstance(p.label, Var):
        label = p.label
    context = p.context if p.context is not None else atom("true")
    return ListTerm((label, CodeTerm(p.trigger), context, CodeTerm(p.body)))


def _plan_from_list(items: tuple[Term, ...]) -> Plan | None:
    """The plan ``[Label, {Trigger}, Context, {Body}]`` describes (None: it describes none)."""
    label, trigger, context, body = items
    trig = trigger.as_trigger() if type(trigger) is CodeTerm else None
    if trig is None or type(body) is not CodeTerm or type(body.code) is not tuple:
        return None
    name = label.functor if type(label) is Struct and not label.args else None
    annots = label.annots if type(label) is Struct else ()
    return Plan(trig, None if context == atom("true") else context, body.code, name, annots)


def _univ(left: Term, right: Term, s: Subst, q: Query) -> Iterator[Subst]:
    """``p(a)[x] =.. [default, p, [a], [x]]``: a literal and its namespace, functor, arguments
    and annotations, as Jason 3's ``Literal.getAsListOfTerms``; a list without the namespace
    (``[p, [a], [x]]``, Jason 2's form) also builds a literal, in the default namespace."""
    if type(left) is CodeTerm and isinstance(left.code, Plan):
        s1 = unify(_plan_as_list(left.code), right, s, q)
        if s1 is not None:
            yield s1
        return
    if (
        type(right) is ListTerm
        and len(right.items) == 4
        and right.tail is None
        and type(resolve(right.items[1], s, q)) is CodeTerm
    ):
        plan = _plan_from_list(tuple(resolve(t, s, q) for t in right.items))
        if plan is not None:
            s1 = unify(left, CodeTerm(plan), s, q)
            if s1 is not None:
                yield s1
            return
    if type(left) is Struct:
        lit: Struct = left
        functor = Struct(lit.functor, negated=True) if lit.negated else atom(lit.functor)
        ns = lit.ns if lit.ns is not None else DEFAULT_NS
        as_list = ListTerm((ns, functor, ListTerm(lit.args), ListTerm(lit.annots)))
        s1 = unify(as_list, right, s, q)
        if s1 is not None:
            yield s1
        return
    if type(right) is ListTerm and right.items and right.tail is None:
        items = right.items
        ns_term: Term | None = None
        if len(items) == 4:
            ns_term = resolve(items[0], s, q)
            items = items[1:]
        head = resolve(items[0], s, q)
        if type(head) is Struct and not head.args and (ns_term is None or type(ns_term) is Struct):
            name = head.functor
            negated = head.negated or name.startswith("~")
            args = resolve(items[1], s, q) if len(items) > 1 else NIL
            annots = resolve(items[2], s, q) if len(items) > 2 else NIL
            if type(args) is ListTerm and type(annots) is ListTerm:
                namespace = None if ns_term is None or ns_term == DEFAULT_NS else ns_term
                built = Struct(
                    name.lstrip("~"), args.items, sorted_annots(annots.items), negated, namespace
                )
                s1 = unify(left, built, s, q)
                if s1 is not None:
                    yield s1
                return
        if type(head) in (Number, String) and len(items) == 1:
            s1 = unify(left, head, s, q)
            if s1 is not None:
                yield s1
            return

    raise ReasoningError(
        "invalid_univ",
        f"=.. needs a literal or a list [namespace, functor, [args], [annots]]: {format_term(left)} =.. {format_term(right)}",
    )
