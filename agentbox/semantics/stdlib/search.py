"""Route search for the Agent in a Box navigation: ``box.a_star``.

``box.a_star(Start, Goal, Solution, Cost)`` runs A* over the agent's own successor rules
``suc(State, Next, Cost, Op)`` and heuristic ``h(State, Goal, H)``, asked through the logic
engine, and answers as Jason's ``a_star.asl`` does: ``Solution = [op(initial, Start),
op(Op1, S1), ..., op(Opn, Goal)]`` with the path's total ``Cost``; no answer when the goal
cannot be reached. A state is expanded once (a closed set, as ``a_star.asl``). Among paths of
equal estimate the one found first is kept (``a_star.asl`` breaks such ties by the order of
its priority queue's terms, so on ties the two may pick different, equally short, routes).

Routes are remembered while the beliefs and rules that ``suc`` and ``h`` read are unchanged
(:mod:`agentbox.semantics.dependencies`), so a robot — or the checker exploring it — plans the
same route on the same map once.
"""

from __future__ import annotations

import heapq
from collections.abc import Iterator

from agentbox.lang.ast import ListTerm, Number, Struct, Term, Var, atom
from agentbox.lang.printer import format_term
from agentbox.semantics.dependencies import Reads, reads
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.logic import Query, solve, solve_first
from agentbox.semantics.registry import internal_action
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = ["a_star"]

_NEXT, _COST, _OP, _H = Var("#a_next"), Var("#a_cost"), Var("#a_op"), Var("#a_h")
_INITIAL = atom("initial")
_SEARCH_RULES = (("suc", 4), ("h", 3))

# (start, goal, what the search read) -> (that, the route and its cost, or None: no route)
_ROUTES: dict[tuple[object, ...], tuple[Reads, tuple[Term, Term] | None]] = {}
_MAX_ROUTES = 4096


def _number(t: Term, what: str) -> float:
    if type(t) is Number:
        return t.value
    raise ReasoningError(INTERNAL_ACTION, f"box.a_star: {what} is {format_term(t)}, not a number")


@internal_action("box.a_star")
def a_star(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """A* from ``args[0]`` to ``args[1]`` over ``suc/4`` and ``h/3`` (see the module)."""
    if len(args) != 4:
        raise ReasoningError(
            INTERNAL_ACTION, "box.a_star needs four arguments: Start, Goal, Solution, Cost"
        )
    start = resolve(args[0], s, q)
    goal = resolve(args[1], s, q)
    if not start.ground or not goal.ground:
        raise ReasoningError(INTERNAL_ACTION, "box.a_star needs a start and a goal with values")

    read = reads(q.beliefs, _SEARCH_RULES)
    key = (start, goal, tuple(id(items) for _, items in read)) if read is not None else None
    known = _ROUTES.get(key) if key is not None else None
    if known is not None:
        answer = known[1]
    else:
        answer = _search(start, goal, q)
        if key is not None and read is not None:
            if len(_ROUTES) >= _MAX_ROUTES:
                _ROUTES.clear()
            _ROUTES[key] = (read, answer)  # holding `read` keeps the ids in the key unique
    if answer is None:
        return
    s1 = unify(args[2], answer[0], s, q)
    if s1 is not None:
        s1 = unify(args[3], answer[1], s1, q)
    if s1 is not None:
        yield s1


def _search(start: Term, goal: Term, q: Query) -> tuple[Term, Term] | None:
    """A* itself: the route and its cost, or None."""

    def heuristic(state: Term) -> float:
        answer = solve_first(Struct("h", (state, goal, _H)), {}, q)
        if answer is None:
            raise ReasoningError(
                INTERNAL_ACTION,
                f"box.a_star: no heuristic h({format_term(state)}, {format_term(goal)}, H)",
            )
        return _number(resolve(_H, answer, q), "the heuristic")

    counter = 0
    # (estimate, cost so far, order found, state, path as (op, state) pairs from the start)
    frontier: list[tuple[float, float, int, Term, tuple[tuple[Term, Term], ...]]] = [
        (0.0, 0.0, 0, start, ((_INITIAL, start),))
    ]
    closed: set[Term] = set()
    while frontier:
        _f, g, _n, state, path = heapq.heappop(frontier)
        if state == goal:
            solution = ListTerm(tuple(Struct("op", pair) for pair in path))
            return solution, Number(int(g) if g == int(g) else g)
        if state in closed:
            continue
        closed.add(state)
        for answer in solve(Struct("suc", (state, _NEXT, _COST, _OP)), {}, q):
            nxt = resolve(_NEXT, answer, q)
            if nxt in closed:
                continue
            step_cost = _number(resolve(_COST, answer, q), "a successor's cost")
            op = resolve(_OP, answer, q)
            ng = g + step_cost
            counter += 1
            heapq.heappush(frontier, (ng + heuristic(nxt), ng, counter, nxt, (*path, (op, nxt))))
    return None
