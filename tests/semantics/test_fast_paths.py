"""Shortcuts of the reasoning cycle that must not change what it does (issue 13, speed).

Each checks that a fast path answers as the general one: the plan library knows whether any
plan handles goal meta events (Jason's ``hasCandidatePlan`` in ``GoalListenerForMetaEvents``
is asked for every goal; without a ``^!`` plan it is always false), whether the agent has
``kqml_received`` plans of its own (``TransitionSystem.applyProcMsg``), and a new intention's
identifier when nothing else is live.
"""

from __future__ import annotations

import pytest

from agentbox.lang.ast import Number, RelExpr
from agentbox.lang.parser import parse_program, parse_term
from agentbox.runtime import Agent
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.loader import load_agent
from agentbox.semantics.logic import Query, solve, solve_first
from agentbox.semantics.program import PlanLibrary
from agentbox.semantics.state import Intention
from agentbox.semantics.step import Step
from agentbox.semantics.terms import Subst
from tests.semantics.harness import run


def library(src: str) -> PlanLibrary:
    return load_agent(parse_program(src, "t.asl"), "ag").plans


def test_the_library_knows_whether_a_plan_handles_meta_events() -> None:
    assert not library("+!g <- .print(a).\n").meta
    assert library("+!g <- .print(a).\n^!g[state(S)] <- .print(S).\n").meta


def test_a_meta_plan_added_at_run_time_gets_the_meta_events() -> None:
    """``.add_plan`` rebuilds the library, which then sees its ``^!`` plan (Jason asks the plan
    library at each state change, so a plan added later is found)."""
    src = '!t.\n+!t <- .add_plan("^!go[state(S)] <- .print(S).") ; !go.\n+!go.\n'
    out = run(src).outputs
    assert "pending" in out and "achieved" in out and "finished" in out


def test_own_kqml_plans_are_told_apart_from_the_default_ones() -> None:
    ev = parse_program("+!kqml_received(S, P, C, M).\n", "t.asl").plans[0].trigger
    lit = ev.literal
    assert not library("+!g.\n").has_own_candidate(ev.op, ev.type, lit)  # type: ignore[arg-type]
    own = library("+!kqml_received(S, tell, C, M) <- .print(C).\n")
    assert own.has_own_candidate(ev.op, ev.type, lit)  # type: ignore[arg-type]
    # a plan for any goal (+!G) is relevant to kqml_received too
    assert library("+!G <- .print(G).\n").has_own_candidate(ev.op, ev.type, lit)  # type: ignore[arg-type]


def test_a_new_intention_takes_the_smallest_free_identifier() -> None:
    state = load_agent(parse_program("+!g.\n", "t.asl"), "ag")
    step = Step.start(state)
    assert step.free_intention_id() == 0  # nothing live: the shortcut
    step.running = (Intention(0, ()), Intention(2, ()))
    assert step.free_intention_id() == 1
    step.running = ()
    step.selected = Intention(0, ())
    assert step.free_intention_id() == 1


def test_advance_at_a_time_sets_the_agent_clock() -> None:
    """A runner that keeps the time gives each cycle its time (``Agent.advance(at=...)``): the
    agent's clock is that time after the cycle, as when it was set a tick before."""
    a = Agent.from_source("!g.\n+!g <- .print(a).\n", "ag")
    a.advance(jump_clock=False, at=40)
    assert a.clock == 40
    b = Agent.from_source("!g.\n+!g <- .print(a).\n", "ag")
    b.clock = 40 - b.config.tick
    b.advance(jump_clock=False)
    assert b.state == a.state


def test_the_first_answer_of_a_relation_is_its_only_one() -> None:
    """``solve_first`` answers a relational expression (a body's ``X = N``, ``X > 3``) without
    the solver's generator: the same answer as ``solve`` gives (Jason's RelExpr.logicalConsequence
    has at most one)."""
    state = load_agent(parse_program("b(1).\n", "t.asl"), "ag")
    q = Query.of(state.beliefs, state.config)
    subst: Subst = {"N": Number(3)}
    for text in [
        "X = N",
        "N = 3",
        "N = 4",
        "f(X, Y) = f(1, N)",
        "N > 2",
        "N == 3",
        "N \\== 3",
        "T =.. [default, f, [1], []]",
        "N < 1",
    ]:
        r = parse_term(text)
        assert isinstance(r, RelExpr), text
        assert solve_first(r, subst, q) == next(iter(solve(r, subst, q)), None), text
    unbound = parse_term("Y < 1")
    assert isinstance(unbound, RelExpr)
    with pytest.raises(ReasoningError):
        solve_first(unbound, subst, q)
    with pytest.raises(ReasoningError):
        next(iter(solve(unbound, subst, q)), None)
