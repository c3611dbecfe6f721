"""Annotations in unification, as Jason 3.3 does it.

- ``Unifier.unifiesNoUndo``: a variable with annotations (``G[error(E)]``) unifies with a
  literal whose annotations include its own, and is bound to the literal without annotations;
- ``Pred.hasSubsetAnnot``: the subset rule walks both sorted lists, each annotation used once,
  and a tail (``[a|R]``) gets what is left over;
- ``Literal.logicalConsequence``: a belief query with annotations backtracks over the subsets
  of the belief's annotations; with a tail it does not;
- ``ArithFunctionTerm.capply``: a function whose arguments are not ground stays as written.

Probes p01 (failure plans ``-!G[error(E)|Rest]``) and p02 (``?c(1)[|A]``) pin these down.
"""

from __future__ import annotations

from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.semantics.terms import resolve, unify
from tests.semantics.harness import run


def _unify(a: str, b: str) -> dict[str, str] | None:
    s = unify(parse_term(a), parse_term(b), {})
    if s is None:
        return None
    return {k: format_term(resolve(v, s)) for k, v in s.items()}


def test_an_annotated_variable_takes_the_literal_without_annotations() -> None:
    assert _unify("X[a]", "p(1)[a,b]") == {"X": "p(1)"}
    assert _unify("X[c]", "p(1)[a,b]") is None


def test_a_tail_gets_the_annotations_left_over() -> None:
    assert _unify("X[a|R]", "p(1)[a,b,c]") == {"X": "p(1)", "R": "[b,c]"}
    assert _unify("p[a|R]", "p[a]") == {"R": "[]"}


def test_what_the_other_side_lacks_goes_to_its_tail() -> None:
    s = _unify("p[a,c|T3]", "p[a|T4]")
    assert s is not None and s["T4"] == "[c]" and s["T3"] == "[c]"


def test_each_annotation_is_used_once() -> None:
    # hasSubsetAnnot removes each annotation it matched: X and Y take different ones
    assert _unify("p[X,Y]", "p[a,b]") == {"X": "a", "Y": "b"}


def test_a_failure_plan_with_a_variable_trigger_binds_the_goal_literal() -> None:
    r = run(
        "!start.\n+!start <- !a; !b.\n+!a <- .fail(why(testing)).\n+!b <- .member(q, [p]).\n"
        '-!G[error(E), why(W)] <- .print(G, " ", E, " ", W).\n'
        '-!G[error(E)] <- .print(G, " ", E).\n'
    )
    assert r.outputs == ["a internal_action testing", "b ia_failed"]


def test_a_trigger_tail_takes_the_rest_of_the_event_annotations() -> None:
    r = run('!g.\n+!g <- .fail.\n-!G[error(E)|R] <- .member(code(C), R); .print(G, " ", C).\n')
    assert r.outputs == ["g .fail"]


def test_a_belief_query_backtracks_over_annotation_subsets() -> None:
    # b[x,y] is b[source(self),x,y]: three pairs of annotations, each pair once; with a
    # tail, one answer
    r = run(
        "b[x,y].\n!g.\n"
        "+!g <- .findall(p(A,B), b[A,B], L); .length(L, N); .print(N);\n"
        "       .findall(Q, b[Q|_], M); .length(M, K); .print(K).\n"
    )
    assert r.outputs == ["3", "1"]


def test_a_function_of_unground_arguments_stays_as_written() -> None:
    r = run("!g.\n+!g <- X = [a(Y)]; .print(.length(X)); .print(.length([b])).\n")
    assert r.outputs == [".length(X)", "1"]
