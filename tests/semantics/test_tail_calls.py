"""Tail calls and the goal-posting hot path (Jason's ``TransitionSystem.java``: applyAddIM's
tail-recursion optimisation, joinRenamedVarsIntoIntentionUnifier; ``asSyntax/Literal.java``
for the event's renamed variables).

A tail call replaces the top intended means; the result variable of the caller is linked
through ``IM.ret`` without the substitution growing, and the free variables of each posted goal
are computed once (``IM.calls``), not again at each tail call.
"""

from __future__ import annotations

from agentbox.lang.ast import Struct, Var
from agentbox.lang.parser import parse_term
from agentbox.runtime import Agent
from agentbox.semantics.kernel import call_names
from agentbox.semantics.literals import event_literal, goal_literal, is_canonical
from agentbox.semantics.logic import Query
from agentbox.semantics.selection import JasonSelection
from agentbox.semantics.terms import free_vars, resolve

FACT = """
!go.
+!go <- !fact(30, 1, X); .print(X).
+!fact(N, F, R) : N > 0 <- !fact(N - 1, F * N, R).
+!fact(0, F, F).
"""


def outputs(agent: Agent) -> list[str]:
    out: list[str] = []
    while not agent.idle:
        out.extend(agent.advance().outputs)
    return out


def test_a_tail_recursion_keeps_one_intended_means_with_a_small_substitution() -> None:
    agent = Agent.from_source(FACT, "fact")
    out: list[str] = []
    while not agent.idle:
        out.extend(agent.advance().outputs)
        for i in agent.state.intentions():
            assert len(i.ims) <= 2  # !go and the current !fact: TRO replaced the others
            top = i.ims[-1]
            if len(i.ims) == 2:
                assert len(top.subst) <= 3  # N, F, R: nothing accumulates
                assert top.ret in (None, (Var("#1"),))
    assert out == ["2.652528598121911E32"]  # 30! as Jason's double


def test_a_tail_call_that_reorders_the_callers_variables_links_each_result() -> None:
    # each call swaps A and B: the renaming of the tail goal is not the identity
    src = """
    !go.
    +!go <- !h(3, X, Y); .print(X, Y).
    +!h(N, A, B) : N > 0 <- !h(N - 1, B, A).
    +!h(0, A, B) <- A = 1; B = 2.
    """
    assert outputs(Agent.from_source(src, "swap")) == ["21"]


def test_the_names_of_a_posted_goal_are_recorded_once() -> None:
    agent = Agent.from_source("!go. +!go <- !g(X, f(Y), X). +!g(A, B, C).", "a")
    agent.advance()  # adopts +!go and posts !g(X, f(Y), X)
    (event,) = agent.state.events
    assert event.intention is not None
    caller = event.intention.top
    assert caller.calls == ("X", "Y")
    assert call_names(caller, Query.of(agent.belief_base, agent.config)) == ("X", "Y")


def test_free_variables_in_order_of_appearance() -> None:
    t = parse_term("p(X, f(Y, X), [Z|T], _, W)[a(V)]")
    assert free_vars(t) == ["X", "Y", "Z", "T", "W", "V"]
    assert free_vars(t) == free_vars(t, {})  # the general walk agrees


def test_an_event_whose_variables_are_already_canonical_is_not_renamed() -> None:
    agent = Agent.from_source("+!g(A).", "a")
    q = Query.of(agent.belief_base, agent.config)
    term = parse_term("g(R, X)")
    lit, names = goal_literal(term, {"R": Var("#1")}, q)
    assert names == ("#1", "X") and not is_canonical(names)
    assert lit.args == (Var("#1"), Var("#2"))
    assert lit == event_literal(term, {"R": Var("#1")}, q)
    lit, names = goal_literal(parse_term("g(R, 1)"), {"R": Var("#1")}, q)
    assert names == ("#1",) and is_canonical(names)
    assert isinstance(lit, Struct) and lit.args[0] == Var("#1")
    swapped, names = goal_literal(parse_term("g(A, B)"), {"A": Var("#2"), "B": Var("#1")}, q)
    assert names == ("#2", "#1")
    assert swapped.args == (Var("#1"), Var("#2"))
    assert free_vars(resolve(term, {"R": Var("#1")})) == list(("#1", "X"))


def test_a_subclass_of_jasons_selection_is_asked() -> None:
    class Last(JasonSelection):
        def select_intention(self, step):  # type: ignore[no-untyped-def]
            return [len(step.running) - 1]

    assert JasonSelection.first_only and not Last.first_only
    src = "!a. !b. !c. +!a <- .print(a1); .print(a2). +!b <- .print(b1); .print(b2). +!c."
    first = outputs(Agent.from_source(src, "x", JasonSelection()))
    assert first == ["a1", "b1", "a2", "b2"] or first == ["a1", "a2", "b1", "b2"]
    assert outputs(Agent.from_source(src, "x", Last())) != first
