"""Logical consequence: answering queries over beliefs and rules, with backtracking.

``solve(formula, s, q)`` yields every substitution under which ``formula`` follows from the
belief base, in Jason's order: beliefs and rules of a predicate in the base's order, ``&`` left
to right, ``|`` left then right. ``not f`` succeeds (binding nothing) when ``f`` has no answer.
Relational operators compare numbers by value and other terms by the standard order; ``=``
unifies and ``=..`` converts between a literal and ``[functor, [args], [annotations]]``.
Internal actions usable in contexts and rules (``.member``, ``.length``...) answer through the
registry the query carries.

Rules and non-ground facts are renamed apart at each use. Past the first few nested rule
calls, rule bodies are proved by a loop with explicit stacks (see ``_run``), not by Python
recursion, so rules may recurse as deep as memory allows; a query that nests more than ``Query.max_depth`` rule calls stops with a
:class:`RecursionLimit` error naming the rule (``p/1``), which fails the plan that asked.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from itertools import combinations
from operator import length_hint
from typing import TYPE_CHECKING, Any

from agentbox.lang.ast import (
    NIL,
    TRUE,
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
from agentbox.native import let_signals_in
from agentbox.semantics.calls import query_call
from agentbox.semantics.errors import ReasoningError, RecursionLimit
from agentbox.semantics.registry import EAGER_ANSWERS, takes_unground
from agentbox.semantics.terms import Subst, deref, free_vars, resolve, substitute, unify

if TYPE_CHECKING:
    from agentbox.semantics.beliefs import BeliefBase

__all__ = [
    "DEFAULT_MAX_DEPTH",
    "Query",
    "QueryFunction",
    "first_belief_answer",
    "indicator",
    "matches",
    "solve",
    "solve_first",
]

# rule calls nested in one query (a tail call counts too): a rule may recurse a million times
# (Jason's stack overflows before), and a runaway rule fails within seconds
DEFAULT_MAX_DEPTH = 1_000_000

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


# id(rule) -> (rule, its variables, plain): by identity, as a rule's hash is not cached
_RULE_VARS: dict[int, tuple[Rule, list[str], bool]] = {}


def _rule_vars(rule: Rule) -> tuple[list[str], bool]:
    """The names of a rule's variables, and whether each occurrence is a plain variable (no
    annotations, ``~`` or namespace) outside plan code, so that the rule may be used without
    renaming (see :func:`_enter`)."""
    info = _RULE_VARS.get(id(rule))
    if info is None or info[0] is not rule:
        if len(_RULE_VARS) > 100_000:  # rules added and dropped at run time
            _RULE_VARS.clear()
        names = free_vars(rule.body, None, free_vars(rule.head))
        info = _RULE_VARS[id(rule)] = (
            rule,
            names,
            _plain_vars(rule.head) and _plain_vars(rule.body),
        )
    return info[1], info[2]


def _plain_vars(t: Term) -> bool:
    """Whether every variable of ``t`` is plain (and ``t`` holds no plan code)."""
    stack = [t]
    while stack:
        x = stack.pop()
        if x.ground:
            continue
        tx = type(x)
        if tx is Var:
            if x.annots or x.negated or x.ns is not None:  # type: ignore[attr-defined]
                return False
        elif tx is Struct:
            stack.extend(x.args)  # type: ignore[attr-defined]
            stack.extend(x.annots)  # type: ignore[attr-defined]
            if x.ns is not None:  # type: ignore[attr-defined]
                stack.append(x.ns)  # type: ignore[attr-defined]
        elif tx is ListTerm:
            stack.extend(x.items)  # type: ignore[attr-defined]
            if x.tail is not None:  # type: ignore[attr-defined]
                stack.append(x.tail)  # type: ignore[attr-defined]
        elif tx is BinOp or tx is RelExpr or tx is And or tx is Or:
            stack.append(x.left)  # type: ignore[attr-defined]
            stack.append(x.right)  # type: ignore[attr-defined]
        elif tx is UnaryMinus or tx is Not:
            stack.append(x.operand)  # type: ignore[attr-defined]
        else:
            return False
    return True


def any_belief(v: Var, s: Subst, q: Query) -> Iterator[Subst]:
    """``_[source(ag)]`` queried: each belief that unifies with a variable with annotations
    (Jason's VarTerm is a literal whose candidate beliefs are all of them)."""
    for b in tuple(q.beliefs):
        if type(b) is not Struct:
            continue
        fact: Term = b if b.ground else substitute(b, q.fresh(free_vars(b)))
        s1 = unify(v, fact, s, q)
        if s1 is not None:
            yield s1


def solve_first(formula: Term, s: Subst, q: Query) -> Subst | None:
    """The first answer to ``formula``, or None."""
    if type(formula) is RelExpr:  # (``X = N`` in a body: its only answer, no generator)
        return _relation(formula, s, q)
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
            if t.annots:  # type: ignore[attr-defined]
                return any_belief(t, s, q)  # type: ignore[arg-type]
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


def _candidates(lit: Struct, s: Subst, q: Query) -> Iterator[Struct | Rule]:
    """The beliefs and rules that may answer ``lit``, in the base's order, found by the first
    argument when it is known (else by another, for a large predicate)."""
    args = lit.args
    if args:
        a0 = args[0]
        if not a0.inert:
            a0 = resolve(a0, s, q)
        if a0.ground:
            return q.beliefs.candidates(lit, a0)
        if len(args) > 1 and q.beliefs.size(lit) >= _INDEX_OTHER_ARGUMENTS:
            for pos in range(1, len(args)):
                a = args[pos]
                if not a.inert:
                    a = resolve(a, s, q)
                if a.ground and not (type(a) is Struct and a.annots):  # annotations unify by subset
                    return iter(q.beliefs.candidates_at(lit, pos, a))
    return q.beliefs.candidates(lit, None)


def _annots_open(lit: Struct) -> bool:
    """Whether ``lit``'s annotations can match a belief's in more than one way."""
    return bool(lit.annots) and not all(a.ground for a in lit.annots)


def _beliefs(lit: Struct, s: Subst, q: Query) -> Iterator[Subst]:
    annots_open = _annots_open(lit)
    for item in _candidates(lit, s, q):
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


def first_belief_answer(lit: Struct, s: Subst, q: Query) -> Subst | None:
    """The first answer to the literal ``lit`` (not an internal action, not ``true`` or
    ``false``) from the beliefs and rules: ``solve_first``'s result, without its generators
    (a plan context that is one belief literal, ``: next(X)``, is tested this way)."""
    annots_open = _annots_open(lit)
    for item in _candidates(lit, s, q):
        if type(item) is Struct:
            fact: Struct = item
            if not fact.ground:
                fact = substitute(fact, q.fresh(free_vars(fact)))  # type: ignore[assignment]
            if annots_open and fact.annots:
                for answer in _with_annots(lit, fact, s, q):
                    return answer
            else:
                one = unify(lit, fact, s, q)
                if one is not None:
                    return one
        else:
            for answer in _rule(lit, item, s, q):  # type: ignore[arg-type]
                return answer
    return None


def matches(lit: Struct, s: Subst, q: Query) -> Iterator[tuple[Subst, Struct | None]]:
    """Each answer to the literal ``lit`` from the beliefs and rules, in the base's order, with
    the belief it matched (None when a rule gave it) — what Jason's ``Content[|Annots]`` query
    of its askOne answer sees (``kqmlPlans.asl``, ``bel_no_source_self``)."""
    annots_open = _annots_open(lit)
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


# ---- rules: a machine with explicit stacks ----------------------------------------------------
#
# A rule's body is proved by a loop, not by Python recursion, so a proof can be as deep as
# memory allows (``count_down(1000000)``). Its state: the goals still to prove (a linked list
# ``(goal, rest)``, None when done), the substitution, the depth (rules entered), and a stack
# of choice points to backtrack to. As in Jason's ``Literal.logicalConsequence``, a rule's
# body is proved under a substitution of its own, started by unifying the instantiated call
# with the renamed head; an ``_Exit`` goal, met when the body is proved, copies the answer for
# the call's variables back into the caller's substitution. A call that is the last goal of a
# body (a tail call) replaces the caller's ``_Exit`` instead of adding one, so tail recursion
# runs in constant space. ``not f`` is a barrier choice point: proving ``f`` cuts back to it
# and fails; backtracking into it (``f`` has no answer) goes on.

Goals = tuple[Any, Any] | None


class _Exit:
    """The end of a rule's body: ``pairs`` are the call's variables and the terms (under the
    body's substitution) they stand for; ``subst`` and ``depth`` are the caller's."""

    __slots__ = ("depth", "pairs", "subst")

    def __init__(self, pairs: tuple[tuple[str, Term], ...], subst: Subst, depth: int) -> None:
        self.pairs = pairs
        self.subst = subst
        self.depth = depth


class _NotEnd:
    """The end of the operand of ``not``: it has an answer, so the ``not`` fails (``mark``:
    the place of the ``not``'s barrier on the choice point stack)."""

    __slots__ = ("mark",)

    def __init__(self, mark: int) -> None:
        self.mark = mark


# choice points: (_ALT, candidates, next candidate, literal, subst, rest, depth, annots_open),
# (_ANSWERS, iterator of substitutions, rest, depth), (_OR, right, subst, rest, depth),
# (_NOT, subst, rest, depth)
_ALT, _ANSWERS, _OR, _NOT = 0, 1, 2, 3

State = tuple[Goals, Subst, int]


def indicator(rule: Rule) -> str:
    """A rule's predicate indicator, as Jason names predicates (``p/1``, ``ns::~q/2``)."""
    head = rule.head
    name = f"~{head.functor}" if head.negated else head.functor
    if head.ns is not None:
        name = f"{format_term(head.ns)}::{name}"
    return f"{name}/{len(head.args)}"


# rule calls nested this deep are proved by Python generators (the quickest for the shallow
# rules of most contexts); deeper, by the machine
_SHALLOW = 24


def _rule(lit: Struct, rule: Rule, s: Subst, q: Query) -> Iterator[Subst]:
    """The answers to ``lit`` by ``rule``, extending ``s``."""
    if q.depth < _SHALLOW and q.depth < q.max_depth:
        return _shallow_rule(lit, rule, s, q)
    state = _enter(lit if lit.inert else resolve(lit, s, q), rule, s, None, q.depth, q)  # type: ignore[arg-type]
    if state is None:
        return iter(())
    return _run(state, q)


def _shallow_rule(lit: Struct, rule: Rule, s: Subst, q: Query) -> Iterator[Subst]:
    """A rule proved by nested generators in the caller's substitution (``q.depth`` counts
    them, suspended ones included, so the Python stack they take stays small)."""
    renaming = q.fresh(_rule_vars(rule)[0])
    s1 = unify(lit, substitute(rule.head, renaming), s, q)
    if s1 is None:
        return
    body = substitute(rule.body, renaming)
    q.depth += 1
    try:
        yield from solve(body, s1, q)
    finally:
        q.depth -= 1


def _enter(call: Struct, rule: Rule, s: Subst, rest: Goals, depth: int, q: Query) -> State | None:
    """The state proving the body of ``rule`` for ``call`` (the literal under ``s``), with
    ``rest`` the goals after the call; None when the head does not unify.

    The rule is renamed apart (a copy of its head and body with fresh variables), except for
    a ground call with nothing to pass back: nothing of the caller's can then meet the rule's
    variables, and the body's substitution is its own."""
    names, plain = _rule_vars(rule)
    ex: _Exit | None = rest[0] if rest is not None and type(rest[0]) is _Exit else None
    pairs: tuple[tuple[str, Term], ...] = ()
    if ex is not None and ex.pairs:  # a tail call: the caller's exit serves, under our subst
        pairs = tuple((v, t if t.inert else resolve(t, s, q)) for v, t in ex.pairs)
    if call.ground and plain and not pairs:
        # nothing of the caller's can meet the rule's variables: no renaming needed
        call_vars: list[str] = []
        s1 = unify(call, rule.head, {}, q)
        body = rule.body
    else:
        renaming = q.fresh(names)
        call_vars = free_vars(call)
        s1 = unify(call, substitute(rule.head, renaming), {}, q)
        body = substitute(rule.body, renaming)
    if s1 is None:
        return None
    if depth >= q.max_depth:
        raise RecursionLimit(indicator(rule), q.max_depth)
    if ex is not None:
        if pairs:
            rest = (_Exit(pairs, ex.subst, ex.depth), rest[1])  # type: ignore[index]
    else:
        rest = (_Exit(tuple((n, Var(n)) for n in call_vars), s, depth), rest)
    return (body, rest), s1, depth + 1


def _exit(ex: _Exit, s: Subst, q: Query) -> Subst:
    """The caller's substitution with the call's variables bound to their values under ``s``."""
    out = ex.subst
    copied = False
    for v, t in ex.pairs:
        value = t if t.inert else resolve(t, s, q)
        if type(value) is Var and value.name == v and not value.annots:  # still unbound
            continue
        if not copied:
            out = dict(out)
            copied = True
        out[v] = value
    return out


def _call(lit: Struct, s: Subst, rest: Goals, depth: int, q: Query, cps: list[Any]) -> State | None:
    """The state after the first way of proving the literal ``lit`` (None: there is none),
    the other ways left on ``cps``."""
    functor = lit.functor
    if not lit.args and not lit.annots and lit.ns is None and not lit.negated:
        if functor == "true":
            return rest, s, depth
        if functor == "false":
            return None
    if "." in functor:
        qa = q.query_actions.get(functor)
        saved = q.depth
        q.depth = depth
        try:
            answers = qa(lit.args, s, q) if qa is not None else _body_action(lit, s, q)
            s1 = next(answers, None)
        finally:
            q.depth = saved
        if s1 is None:
            return None
        if type(answers) not in EAGER_ANSWERS or length_hint(answers):
            cps.append((_ANSWERS, answers, rest, depth))
        return rest, s1, depth
    if not lit.inert:
        lit = resolve(lit, s, q)  # type: ignore[assignment]
    candidates = _candidates(lit, s, q)
    first = next(candidates, None)
    if first is None:
        return None
    return _choose(candidates, first, lit, s, rest, depth, _annots_open(lit), q, cps)


def _choose(
    candidates: Iterator[Struct | Rule],
    c: Struct | Rule | None,
    lit: Struct,
    s: Subst,
    rest: Goals,
    depth: int,
    annots_open: bool,
    q: Query,
    cps: list[Any],
) -> State | None:
    """The state after the first of the candidates (``c``, then ``candidates``) that answers
    ``lit``; a choice point for the others is left when there are any."""
    while c is not None:
        following = next(candidates, None)
        if type(c) is Struct:
            fact: Struct = c
            if not fact.ground:
                fact = substitute(fact, q.fresh(free_vars(fact)))  # type: ignore[assignment]
            if annots_open and fact.annots:
                ways = _with_annots(lit, fact, s, q)
                s1 = next(ways, None)
                if s1 is not None:
                    if following is not None:
                        cps.append((_ALT, candidates, following, lit, s, rest, depth, annots_open))
                    cps.append((_ANSWERS, ways, rest, depth))
                    return rest, s1, depth
            else:
                s1 = unify(lit, fact, s, q)
                if s1 is not None:
                    if following is not None:
                        cps.append((_ALT, candidates, following, lit, s, rest, depth, annots_open))
                    return rest, s1, depth
        else:
            state = _enter(lit, c, s, rest, depth, q)  # type: ignore[arg-type]
            if state is not None:
                if following is not None:
                    cps.append((_ALT, candidates, following, lit, s, rest, depth, annots_open))
                return state
        c = following
    return None


# every so many proof steps, pending signals are let in (compiled, the loop would not)
_SIGNALS_EVERY = (1 << 12) - 1


def _run(state: State, q: Query) -> Iterator[Subst]:
    """Every answer from ``state``, by proving its goals left to right and backtracking."""
    goals, s, depth = state
    cps: list[Any] = []
    steps = 0
    while True:
        steps += 1
        if not steps & _SIGNALS_EVERY:
            let_signals_in()
        if goals is None:
            yield s
            ok = False
        else:
            item, rest = goals
            tt = type(item)
            ok = True
            if tt is Struct:
                nxt = _call(item, s, rest, depth, q, cps)
                if nxt is None:
                    ok = False
                else:
                    goals, s, depth = nxt
            elif tt is And:
                goals = (item.left, (item.right, rest))
            elif tt is _Exit:
                s = _exit(item, s, q)
                depth = item.depth
                goals = rest
            elif tt is RelExpr:
                s1 = _relation(item, s, q)
                if s1 is None:
                    ok = False
                else:
                    s = s1
                    goals = rest
            elif tt is Not:
                cps.append((_NOT, s, rest, depth))
                goals = (item.operand, (_NotEnd(len(cps) - 1), None))
            elif tt is _NotEnd:
                del cps[item.mark :]
                ok = False
            elif tt is Or:
                cps.append((_OR, item.right, s, rest, depth))
                goals = (item.left, rest)
            elif tt is Var:
                value = deref(item, s)
                if type(value) is Var:
                    if not value.annots:
                        raise ReasoningError(
                            "unbound_variable", f"the variable {value.name} has no value to query"
                        )
                    ways = any_belief(value, s, q)
                    s1 = next(ways, None)
                    if s1 is None:
                        ok = False
                    else:
                        cps.append((_ANSWERS, ways, rest, depth))
                        s = s1
                        goals = rest
                else:
                    goals = (value, rest)
            else:
                raise ReasoningError(
                    "invalid_query", f"{format_term(item)} is not a formula that can be queried"
                )
        if ok:
            continue
        while cps:  # backtrack to the latest choice point with another way
            cp = cps.pop()
            kind = cp[0]
            if kind == _ALT:
                nxt = _choose(cp[1], cp[2], cp[3], cp[4], cp[5], cp[6], cp[7], q, cps)
                if nxt is not None:
                    goals, s, depth = nxt
                    break
            elif kind == _ANSWERS:
                saved = q.depth
                q.depth = cp[3]
                try:
                    s1 = next(cp[1], None)
                finally:
                    q.depth = saved
                if s1 is not None:
                    cps.append(cp)
                    goals, s, depth = cp[2], s1, cp[3]
                    break
            elif kind == _OR:
                goals, s, depth = (cp[1], cp[3]), cp[2], cp[4]
                break
            else:  # _NOT: its operand has no answer
                goals, s, depth = cp[2], cp[1], cp[3]
                break
        else:
            return


# ---- relational expressions -------------------------------------------------------------------


def _relational(r: RelExpr, s: Subst, q: Query) -> Iterator[Subst]:
    s1 = _relation(r, s, q)
    return iter(()) if s1 is None else iter((s1,))


def _same(left: Term, right: Term) -> bool:
    """``==``: equal terms; two plan terms are equal as Jason's ``Plan.equals`` has it — the
    same trigger and body, labels not compared, and the contexts equal, or the right one
    absent (``{+!g : c <- a} == {+!g <- a}``, not the other way round); ``: true`` is no
    context (Jason's parser leaves it out)."""
    if type(left) is CodeTerm and type(right) is CodeTerm:
        a, b = left.code, right.code
        if isinstance(a, Plan) and isinstance(b, Plan):
            ca = None if a.context == TRUE else a.context
            cb = None if b.context == TRUE else b.context
            if cb is not None and ca != cb:
                return False
            return a.trigger == b.trigger and a.body == b.body
    return left == right


def _relation(r: RelExpr, s: Subst, q: Query) -> Subst | None:
    """The one answer of a relational expression, or None."""
    op = r.op
    left = resolve(r.left, s, q)
    right = resolve(r.right, s, q)
    if op is RelOp.UNIFY:
        return unify(left, right, s, q)
    if op is RelOp.EQ:
        return s if _same(left, right) else None
    if op is RelOp.NE:
        return s if not _same(left, right) else None
    if op is RelOp.UNIV:
        return _univ(left, right, s, q)
    return s if compare(op, left, right) else None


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


def _univ(left: Term, right: Term, s: Subst, q: Query) -> Subst | None:
    """``p(a)[x] =.. [default, p, [a], [x]]``: a literal and its namespace, functor, arguments
    and annotations, as Jason 3's ``Literal.getAsListOfTerms``; a list without the namespace
    (``[p, [a], [x]]``, Jason 2's form) also builds a literal, in the default namespace."""
    if type(left) is CodeTerm and isinstance(left.code, Plan):
        return unify(_plan_as_list(left.code), right, s, q)
    if (
        type(right) is ListTerm
        and len(right.items) == 4
        and right.tail is None
        and type(resolve(right.items[1], s, q)) is CodeTerm
    ):
        plan = _plan_from_list(tuple(resolve(t, s, q) for t in right.items))
        if plan is not None:
            return unify(left, CodeTerm(plan), s, q)
    if type(left) is Struct:
        lit: Struct = left
        functor = Struct(lit.functor, negated=True) if lit.negated else atom(lit.functor)
        ns = lit.ns if lit.ns is not None else DEFAULT_NS
        as_list = ListTerm((ns, functor, ListTerm(lit.args), ListTerm(lit.annots)))
        return unify(as_list, right, s, q)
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
                return unify(left, built, s, q)
        if type(head) in (Number, String) and len(items) == 1:
            return unify(left, head, s, q)

    raise ReasoningError(
        "invalid_univ",
        f"=.. needs a literal or a list [namespace, functor, [args], [annots]]: {format_term(left)} =.. {format_term(right)}",
    )
