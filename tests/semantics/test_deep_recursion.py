"""Deep proofs without Python recursion (``agentbox.semantics.logic``): rules recursing a
million times, a runaway rule failing its plan at the depth limit, deep plan recursion.

Jason proves a rule's body under a unifier of its own and copies the answer back through the
head (``jason/asSyntax/Literal.java``, ``logicalConsequence``), on the Java stack, which
overflows near a million calls; agentbox proves it with explicit stacks, so only
``AgentConfig.max_depth`` bounds the depth. Failures carry the usual annotations
(``jason/asSemantics/TransitionSystem.java``, ``generateGoalDeletion``).
"""

from __future__ import annotations

import sys
from collections.abc import Iterator

import pytest

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_program, parse_term
from agentbox.lang.printer import format_term
from agentbox.semantics.cycle import reason, run_cycle
from agentbox.semantics.errors import RecursionLimit
from agentbox.semantics.loader import load_agent
from agentbox.semantics.logic import DEFAULT_MAX_DEPTH, Query, solve, solve_first
from agentbox.semantics.selection import JasonSelection
from agentbox.semantics.state import Intention
from agentbox.semantics.step import Step
from agentbox.semantics.terms import resolve

COUNT_DOWN = "count_down(0).\ncount_down(N) :- N > 0 & count_down(N - 1).\n"


def outputs(src: str, max_depth: int = DEFAULT_MAX_DEPTH, cycles: int = 1_000_000) -> list[str]:
    """What an agent running ``src`` prints, and its failures (``failure: kind``)."""
    state = load_agent(parse_program(src, "test.asl"), "ag", max_depth=max_depth)
    out: list[str] = []
    for _ in range(cycles):
        if state.idle():
            break
        tr, state = run_cycle(state, JasonSelection())
        out.extend(tr.outputs)
        out.extend(f"failure: {f.kind}" for f in tr.failures)
    return out


def query(src: str, max_depth: int = DEFAULT_MAX_DEPTH) -> Query:
    """A query over the beliefs and rules of an agent running ``src``."""
    state = load_agent(parse_program(src, "test.asl"), "ag", max_depth=max_depth)
    return Query.of(state.beliefs, state.config)


def answers(src: str, formula: str, var: str, machine: bool) -> Iterator[str]:
    """``var`` in each answer to ``formula``; ``machine``: rules proved by the explicit-stack
    machine from the first call (it takes over below the first few nested calls)."""
    q = query(src)
    if machine:
        q.depth = 100
    for s in solve(parse_term(formula), {}, q):
        yield format_term(resolve(parse_term(var), s, q))


def test_a_rule_recursing_a_million_times_succeeds() -> None:
    src = COUNT_DOWN + "!g.\n+!g <- ?count_down(1000000); .print(ok).\n"
    assert outputs(src) == ["ok"]


def test_a_deep_rule_in_a_context() -> None:
    src = COUNT_DOWN + "!g.\n+!g : count_down(100000) <- .print(ok).\n"
    assert outputs(src) == ["ok"]


def test_the_proof_does_not_use_the_python_stack() -> None:
    q = query(COUNT_DOWN)
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(200)
    try:
        assert solve_first(parse_term("count_down(5000)"), {}, q) is not None
    finally:
        sys.setrecursionlimit(limit)


def test_a_runaway_rule_fails_the_plan_naming_the_rule() -> None:
    src = (
        "p(X) :- p(X).\n!g.\n+!g <- ?p(1); .print(not_reached).\n"
        "-!g[error(E), error_msg(M), code_line(L)] <- .print(E, L); .print(M).\n"
        "+!g2 <- .print(goes_on).\n!g2.\n"
    )
    out = outputs(src, max_depth=5000)
    assert "recursion_limit3" in out
    assert any("p/1" in line and "5000" in line for line in out)
    assert "goes_on" in out and "not_reached" not in out


def test_a_runaway_rule_that_is_not_a_tail_call_fails_too() -> None:
    q = query("p(X) :- p(X) & q(X).\nq(_).\n", max_depth=2000)
    try:
        solve_first(parse_term("p(Y)"), {}, q)
    except RecursionLimit as e:
        assert e.rule == "p/1"
    else:
        raise AssertionError("no recursion limit")


def test_a_runaway_rule_in_a_context_makes_the_plan_not_applicable() -> None:
    src = "p(X) :- p(X).\n!g.\n+!g : p(1) <- .print(no).\n+!g <- .print(other_plan).\n"
    out = outputs(src, max_depth=3000)
    assert "other_plan" in out and "no" not in out


def test_non_tail_recursion_passes_answers_back() -> None:
    src = "len([], 0).\nlen([_ | T], N) :- len(T, M) & N = M + 1.\n"
    q = query(src)
    s = solve_first(parse_term(".findall(X, .range(X, 1, 5000), L)"), {}, q)
    assert s is not None
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(300)
    try:
        s = solve_first(parse_term("len(L, N)"), s, q)
    finally:
        sys.setrecursionlimit(limit)
    assert s is not None and format_term(resolve(parse_term("N"), s, q)) == "5000"


@pytest.mark.parametrize("machine", [False, True])
def test_answers_come_in_jasons_order_through_rules(machine: bool) -> None:
    src = (
        "mem(X, [X | _]).\nmem(X, [_ | T]) :- mem(X, T).\n"
        "r(X) :- (X = 1 | X = 2 | X = 3) & not X = 2.\n"
        "s(X, Y) :- mem(X, [a, b]) & mem(Y, [c, d]).\n"
        "t(X) :- b(X)[source(S)] & S \\== self.\nb(1)[source(ann)]. b(2). b(3)[source(bob)].\n"
        "u(X, Y) :- Y = X + 1.\nv(Z) :- u(1, Y) & u(Y, Z).\n"
    )
    assert list(answers(src, "mem(X, [a, b, c])", "X", machine)) == ["a", "b", "c"]
    assert list(answers(src, "r(X)", "X", machine)) == ["1", "3"]
    assert list(answers(src, "s(X, Y)", "p(X, Y)", machine)) == [
        "p(a,c)",
        "p(a,d)",
        "p(b,c)",
        "p(b,d)",
    ]
    assert list(answers(src, "t(X)", "X", machine)) == ["1", "3"]
    assert list(answers(src, "v(Z)", "Z", machine)) == ["3"]
    assert list(answers(src, "mem(X, [a, b]) & not mem(X, [a])", "X", machine)) == ["b"]
    # a free answer comes back as a variable
    assert all(a.startswith("_") for a in answers("f(X) :- true.", "f(X)", "X", machine))


def test_a_limit_below_the_generators_depth_still_holds() -> None:
    q = query("p(X) :- p(X).\n", max_depth=5)
    with pytest.raises(RecursionLimit) as e:
        solve_first(parse_term("p(1)"), {}, q)
    assert e.value.rule == "p/1" and "5 nested" in e.value.message


def test_the_search_benchmark_rule_recurses_once_per_node() -> None:
    # the shape of jason-lang/benchmarks ``search`` (its rule version), in our own words
    src = (
        "next_state(S, T) :- T = S + 2.\nnext_state(S, T) :- T = S + 1.\n"
        "bfs([p([Goal | Path]) | _], Goal, p([Goal | Path])).\n"
        "bfs([p([S | Path]) | Open], Goal, Found) :- S \\== Goal &\n"
        "  .findall(p([T, S | Path]), (next_state(S, T) & not .member(T, [S | Path])), More) &\n"
        "  .concat(Open, More, Open2) & bfs(Open2, Goal, Found).\n"
        "!g.\n+!g <- ?bfs([p([0])], 14, R); .print(R).\n"
    )
    assert outputs(src) == ["p([14,12,10,8,6,4,2,0])"]


def test_deep_plan_recursion_not_in_tail_position() -> None:
    src = (
        "!start.\n+!start <- !g(10000); .print(done).\n"
        "+!g(N) : N > 0 <- !g(N - 1); X = N.\n+!g(0) <- .print(bottom).\n"
    )
    assert outputs(src) == ["bottom", "done"]


DEEP = (
    "!start.\n+!start <- !g({n}); .print(done).\n"
    "+!g(N) : N > 0 <- !g(N - 1); X = N.\n+!g(0) <- .print(bottom).\n"
)


def run_steps(src: str, limit: int) -> tuple[list[str], int, int]:
    """Run ``src`` on one working step (as the runner does): what it printed, the cycles it
    took and the deepest intention it had."""
    step = Step.start(load_agent(parse_program(src, "test.asl"), "ag"))
    selection = JasonSelection()
    out: list[str] = []
    deepest = 0
    for cycles in range(limit):
        if not (step.events or step.running):
            return out, cycles, deepest
        step.next_cycle()
        reason(step, selection)
        out.extend(step.outputs)
        for i in step.running:
            deepest = max(deepest, i.depth)
    raise AssertionError(f"not done in {limit} cycles")


def test_plan_recursion_100000_deep_not_in_tail_position() -> None:
    # Jason keeps an intention as a stack of intended means (jason/asSemantics/Intention.java:
    # push and pop on a linked list); here a persistent chain, so each push and each pop is
    # O(1) and the whole run is linear (it was quadratic with stacks copied on each push).
    n = 100_000
    out, cycles, deepest = run_steps(DEEP.format(n=n), limit=4 * n)
    assert out == ["bottom", "done"]
    # !start and the n plans of !g(N) with N > 0 (!g(0) prints and is done in its cycle)
    assert deepest == n + 1
    assert cycles <= 2 * n + 10  # one cycle to post each goal, one to finish each plan


def test_an_intention_stack_shares_what_lies_below_its_top() -> None:
    state = load_agent(parse_program(DEEP.format(n=3), "test.asl"), "ag")
    for _ in range(6):
        _, state = run_cycle(state, JasonSelection())
    (i,) = state.intentions()
    assert i.depth == 3 and len(i.ims) == 3
    im = i.top
    pushed = i.push(im)
    assert pushed.frames is not None and pushed.frames.below is i.frames
    replaced = i.replace_top(im)
    assert replaced.frames is not None and i.frames is not None
    assert replaced.frames.below is i.frames.below
    # equal to the same stack built from a tuple, and hashed alike
    rebuilt = Intention(i.iid, i.ims)
    assert rebuilt == i and hash(rebuilt) == hash(i) and rebuilt.frames is not i.frames
    assert Intention(i.iid, i.ims[:-1]) != i and replaced == i


def test_a_literal_struct_is_answered_by_a_fact_before_the_rules() -> None:
    q = query(COUNT_DOWN)
    goal = parse_term("count_down(0)")
    assert isinstance(goal, Struct)
    assert solve_first(goal, {}, q) == {}
