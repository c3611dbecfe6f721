"""Concurrent branches, ``|&|`` and ``|||``, as Jason's .fork/.join
(jason/stdlib/fork.java, join.java)."""

from __future__ import annotations

from .harness import run


def test_fork_and_runs_the_branches_interleaved_and_goes_on_once_both_end() -> None:
    r = run(
        "!g.\n"
        "+!g <- (.print(a1); .print(a2); .print(a3)) |&| (.print(b1); .print(b2)); .print(end).\n"
    )
    assert r.outputs == ["a1", "b1", "a2", "b2", "a3", "end"]
    assert r.failures == []
    assert r.final.idle()


def test_fork_and_goes_on_with_the_bindings_of_the_last_branch_to_end() -> None:
    r = run("!g.\n+!g <- (X = 1) |&| (.print(b); Y = 2); .print(X, Y).\n")
    # Jason goes on in the copy of the intention that reached the join last: X was bound in
    # the other copy, which ended at the join
    assert r.outputs == ["b", "X<no-value>2"]


def test_fork_or_goes_on_with_the_first_branch_to_end_and_drops_the_others() -> None:
    r = run(
        "!g.\n"
        "+!g <- (.print(a1); .print(a2); .print(a3)) ||| (.print(b1)); .print(end).\n"
        "+!never <- .print(never).\n"
    )
    # round robin: a1, b1, a2, then the second branch reaches the join and drops the first
    assert r.outputs == ["a1", "b1", "a2", "end"]
    assert r.final.idle()


def test_a_failing_branch_of_fork_and_ends_the_others_and_the_goal_fails() -> None:
    r = run(
        "!g.\n"
        "+!g <- (.print(a1); .print(a2); .print(a3)) |&| (.print(b1); .fail); .print(end).\n"
        "-!g <- .print(recovered).\n"
    )
    assert r.outputs == ["a1", "b1", "a2", "recovered"]
    assert r.final.idle()


def test_a_failing_branch_of_fork_or_just_ends_and_the_other_wins() -> None:
    r = run(
        "!g.\n"
        "+!g <- (.print(a1); .fail) ||| (.print(b1); .print(b2); .print(b3)); .print(end).\n"
        "-!g <- .print(recovered).\n"
    )
    assert r.outputs == ["a1", "b1", "b2", "b3", "end"]
    assert not [f for t in r.transitions for f in t.failures if f.dropped]


def test_a_failure_handled_inside_a_branch_stays_in_that_branch() -> None:
    r = run(
        "!g.\n+!g <- !h |&| .print(b); .print(end).\n+!h <- .fail.\n-!h <- .print(h_recovered).\n"
    )
    assert r.outputs == ["b", "h_recovered", "end"]


def test_subgoals_in_branches_and_nested_forks() -> None:
    r = run("!g.\n+!g <- (!p(1) |&| (!p(2) ||| !p(3))); .print(end).\n+!p(N) <- .print(N).\n")
    # the three subgoals start in round robin; !p(2) ends first, so !p(3)'s branch is dropped
    # after it has printed (each prints in its plan's first step)
    assert r.outputs == ["1", "2", "3", "end"]
    assert r.final.idle()


def test_forks_are_numbered_canonically() -> None:
    # after a fork is over, the next one gets the same number: equal minds, equal states
    r = run("!g.\n+!g <- (.print(a)) |&| (.print(b)); !h.\n+!h <- (.print(c)) |&| (.wait(5)).\n")
    joins = [
        f.stmt.term.args[0]
        for s in r.states
        for i in s.running
        for im in i.ims
        for f in (im.body or ())
        if type(f).__name__ == "Join"
    ]
    assert joins and {format(j) for j in joins} == {format(joins[0])}
