"""All the answers of a query: .findall, .setof, .count."""

from __future__ import annotations

from agentbox.lang.ast import Number
from agentbox.lang.parser import parse_term
from agentbox.semantics import registry
from tests.semantics.stdlib.helpers import error, prints, query

# (Jason's documentation lists c(100) twice; a belief base holds a belief once)
BB = "a(30).\na(20).\nb(1,2).\nb(3,4).\nb(5,6).\nc(100).\nc(200).\n"


class TestFindall:
    def test_beliefs_in_order(self) -> None:
        assert prints(".findall(X,a(X),L); .print(L)", BB) == ["[30,20]"]

    def test_template(self) -> None:
        assert prints(".findall(c(Y,X),b(X,Y),L); .print(L)", BB) == ["[c(2,1),c(4,3),c(6,5)]"]

    def test_conjunction(self) -> None:
        out = prints(".findall(r(X,V1,V2), (a(X) & b(V1,V2) & V1*V2 < X), L); .print(L)", BB)
        assert out == ["[r(30,1,2),r(30,3,4),r(20,1,2),r(20,3,4)]"]

    def test_duplicates_kept(self) -> None:
        program = BB + "e(X) :- c(X).\ne(100).\n"
        assert prints(".findall(X,e(X),L); .print(L)", program) == ["[100,200,100]"]

    def test_internal_actions_in_the_query(self) -> None:
        assert prints(".findall(X, .member(X,[c,a,b]), L); .print(L)") == ["[c,a,b]"]

    def test_no_answers(self) -> None:
        assert prints(".findall(X,d(X),L); .print(L)", BB) == ["[]"]

    def test_rules(self) -> None:
        program = BB + "big(X) :- c(X) & X > 150.\n"
        assert prints(".findall(X,big(X),L); .print(L)", program) == ["[200]"]

    def test_uses_current_bindings(self) -> None:
        assert prints("Y = 3; .findall(X,b(Y,X),L); .print(L)", BB) == ["[4]"]

    def test_bound_result(self) -> None:
        assert prints("if (.findall(X,a(X),[30,20])) { .print(yes) }", BB) == ["yes"]

    def test_needs_a_formula(self) -> None:
        e = error(".findall(X, 3, L)")
        assert e.kind == "wrong_arguments"
        assert (
            e.message
            == "Wrong argument for internal action '.findall': second argument must be a formula (not '3')"
        )


class TestSetof:
    def test_sorted_without_duplicates(self) -> None:
        program = BB + "e(X) :- c(X).\ne(100).\n"
        assert prints(".setof(X,e(X),L); .print(L)", program) == ["[100,200]"]
        assert prints(".setof(X,.member(X,[c,a,b,a]),L); .print(L)") == ["[a,b,c]"]


class TestCount:
    def test_counts_answers(self) -> None:
        assert prints(".count(c(_),N); .print(N)", BB) == ["2"]
        assert prints(".count(b(_,_),N); .print(N)", BB) == ["3"]

    def test_with_a_condition(self) -> None:
        assert prints(".count((a(X) & X > 25),N); .print(N)", BB) == ["1"]

    def test_checks_a_count(self) -> None:
        program = BB + "+!h : .count(c(_), 2) <- .print(two).\n"
        assert prints("!h", program) == ["two"]

    def test_as_a_function(self) -> None:
        assert prints("N = .count(c(100)) + 1; .print(N)", BB) == ["2"]

    def test_function_with_anonymous_variables(self) -> None:
        # called directly: the engine only calls functions on ground arguments (see report)
        q = query()
        from agentbox.semantics.beliefs import BeliefBase

        bb = BeliefBase()
        for text in ("c(100)", "c(200)", "d(1)"):
            bb, _ = bb.add(parse_term(text))  # type: ignore[arg-type]
        q.beliefs = bb
        fn = registry.FUNCTIONS[(".count", 1)]
        assert fn((parse_term("c(_)"),), q) == Number(2)


class TestEval:
    """jason/stdlib/eval.java: the first argument is ``true`` when the formula has an answer,
    else ``false``; the formula's bindings are not kept."""

    def test_true_and_false(self) -> None:
        assert prints(".eval(B1, 3 > 2 & 1 < 0); .eval(B2, 3 > 2 | 1 < 0); .print(B1, B2)") == [
            "falsetrue"
        ]

    def test_over_beliefs_without_keeping_bindings(self) -> None:
        assert prints(".eval(B, b(X)); X = 5; .print(B, X)", "b(1).") == ["true5"]
