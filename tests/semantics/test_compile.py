"""The compiled plan parts (``agentbox.semantics.compile``) agree with the general functions.

A trigger matcher must give what ``unify`` gives from an empty substitution (Jason's
``Unifier.unifyTerms`` in ``jason/asSemantics/Unifier.java``), a builder what ``resolve`` gives
(``Literal.capply``), a context test the first answer of ``solve`` (``logicalConsequence`` in
``jason/asSyntax/Literal.java``). These check the fast paths one by one against them.
"""

from __future__ import annotations

import pytest

from agentbox.lang.ast import Struct, Term, Var
from agentbox.lang.parser import parse_program, parse_term
from agentbox.semantics.compile import (
    compile_args,
    compile_builder,
    compile_context,
    compile_match,
)
from agentbox.semantics.literals import event_literal, goal_literal
from agentbox.semantics.loader import load_agent
from agentbox.semantics.logic import Query, solve_first
from agentbox.semantics.messages import nested_source
from agentbox.semantics.terms import Subst, free_vars, resolve, substitute, unify

SRC = (
    "next(b). next(c)[source(x)]. r(X) :- next(X). p(1, a). p(2, f(a)).\n"
    "s(X) :- next(X). s(z). t(X, Y) :- p(X, Y).\n"
)


def query() -> Query:
    state = load_agent(parse_program(SRC, "test.asl"), "ag")
    return Query.of(state.beliefs, state.config)


def term(text: str) -> Term:
    """A term; ``V1``, ``V2``... stand for the engine's fresh variables ``#1``, ``#2``..."""
    t = parse_term(text)
    return substitute(t, {f"V{k}": Var(f"#{k}") for k in range(1, 4)})


TRIGGERS = [
    "fact(1, A, A)",
    "fact(N, A, X)",
    "g(a, X)",
    "g(1.0, _)",
    "g(f(1), Y)",
    "h(~a, 2)",
    "g(A, B)",  # two distinct variables (match_two)
    "~g(A, B)",
    "fact(N, _, X)",  # three, one anonymous (the general matcher of variables)
]
EVENTS = [
    "fact(1, 5, V1)",
    "fact(2, 5, V1)",
    "fact(1.0, 3, 3)",
    "fact(1, 3, 4)",
    "g(a, 1)",
    "g(b, 1)",
    "g(1, z)",
    "g(f(1), 2)",
    "g(f(2), 2)",
    "g(V1, 2)",
    "g(a(1), 2)",
    "h(~a, 2)",
    "h(a, 2)",
    "fact(N0 + 1, 1, V1)",
    "~g(a, 1)",
    "g(V1, V2)",
]


@pytest.mark.parametrize("trigger", TRIGGERS)
def test_a_matcher_agrees_with_unify(trigger: str) -> None:
    q = query()
    pattern = term(trigger)
    match = compile_match(pattern)
    for event in EVENTS:
        lit = term(event)
        if not same_predicate(pattern, lit):
            continue  # RelPl offers a plan only events of its functor and arity (candidates)
        assert match(lit, q) == unify(pattern, lit, {}, q), (trigger, event)


def same_predicate(a: Term, b: Term) -> bool:
    return (
        isinstance(a, Struct)
        and isinstance(b, Struct)
        and (a.functor, len(a.args)) == (b.functor, len(b.args))
    )


BUILT = [
    "N - 1",
    "N * A",
    "2 * N",
    "N + N",
    "X - 1",
    "f(N - 1, N * A, X)",
    "f(N, A, X, Y)",
    "N / 2",
]
SUBSTS: list[Subst] = [
    {"N": term("4"), "A": term("6")},
    {"N": term("4"), "A": term("Y + 1"), "Y": term("2")},
    {"N": term("M"), "M": term("3"), "A": term("1.5")},
    {"N": term("4")},
    {"N": term("a"), "A": term("1")},
]


@pytest.mark.parametrize("text", BUILT)
def test_a_builder_agrees_with_resolve(text: str) -> None:
    q = query()
    t = term(text)
    build = compile_builder(t)
    for s in SUBSTS:
        assert build(s, q) == resolve(t, s, q), (text, s)


CONTEXTS = [
    "next(X)",  # distinct variables: the first fact, read straight (compile._belief_vars)
    "next(b)",
    "next(d)",
    "r(X)",
    "p(2, Y)",
    "p(X, a)",
    "p(X, Y)",
    "~next(X)",
    "s(X)",  # a rule first: the general way
    "t(X, Y)",
    "q(X)",  # no such belief
    "p(X, X)",  # the same variable twice: the general way
    "true",
]


@pytest.mark.parametrize("text", CONTEXTS)
def test_a_context_test_agrees_with_the_first_answer(text: str) -> None:
    context = term(text)
    test = compile_context(context)
    for s in [{}, {"X": term("c")}, {"Y": term("f(a)")}, {"X": term("V1")}, {"Z": term("1")}]:
        # (a query each: rules rename their variables apart with the query's counter)
        assert test(s, query()) == solve_first(context, s, query()), (text, s)


def test_nested_source_of_a_literal_without_annotations() -> None:
    # jason/stdlib/add_nested_source.java: the sender becomes the literal's source
    lit = term("v(1)")
    assert isinstance(lit, Struct)
    got = nested_source(lit, term("alice"))
    assert got == term("v(1)[source(alice)]")
    assert nested_source(term("v(1)[source(bob)]"), term("alice")) == term(
        "v(1)[source(alice)[source(bob)]]"
    )


ARGS = [
    "f(N - 1)",
    "f(X, achieve, g(N - 1))",  # .send's shape: the middle argument written out
    'f(a, "text", 3)',  # all inert
    "f(N, A, X, Y)",
    "f(X, N * A)",
    "f([N, A | T], X)",
]


@pytest.mark.parametrize("text", ARGS)
def test_compiled_arguments_agree_with_resolve(text: str) -> None:
    # the arguments of an internal action in a plan body (rules.int_act): as
    # jason/asSemantics/TransitionSystem.java applies the unifier to the body literal (capply)
    q = query()
    t = term(text)
    assert isinstance(t, Struct)
    build = compile_args(t.args)
    for s in [*SUBSTS, {"X": term("bob"), "N": term("3"), "T": term("[1]")}]:
        assert build(s, q) == tuple(resolve(a, s, q) for a in t.args), (text, s)


@pytest.mark.parametrize(
    "text", ["g(N - 1, N * A, X)", "g(X, Y, X)", "g(_, X)", "g(X[a])", "g(f(X), Y)", "g(1, 2)"]
)
def test_a_goal_literal_names_its_free_variables_as_free_vars_does(text: str) -> None:
    # the #1, #2... renaming of a posted goal (jason/asSemantics/TransitionSystem.java, AchvGl
    # posts the goal with its free variables renamed apart): the fast path over plain
    # arguments (literals._arg_vars) and the general walk give the same names in order
    q = query()
    t = term(text)
    for s in SUBSTS:
        lit, names = goal_literal(t, s, q)
        built = compile_builder(t)(s, q)
        assert names == tuple(free_vars(built)), (text, s)
        assert lit == event_literal(t, s, q)
