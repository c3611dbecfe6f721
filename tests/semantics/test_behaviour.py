"""Behaviours of Jason that agentbox must reproduce (checked against Jason 3.3's
TransitionSystem.java and its documented results)."""

from __future__ import annotations

from agentbox.semantics.selection import PrioritySelection

from .harness import run


def test_new_focus_goals_interleave_round_robin() -> None:
    r = run(
        """
        !start.
        +!start <- !!a; !!b.
        +!a <- .print(a1); .print(a2); .print(a3).
        +!b <- .print(b1); .print(b2); .print(b3).
        """
    )
    assert r.outputs == ["a1", "b1", "a2", "b2", "a3", "b3"]


def test_atomic_intention_runs_alone_to_the_end() -> None:
    r = run(
        """
        !start.
        +!start <- !!a; !!b.
        @a[atomic] +!a <- .print(a1); .print(a2); .print(a3).
        +!b <- .print(b1); .print(b2); .print(b3).
        """
    )
    assert r.outputs == ["a1", "a2", "a3", "b1", "b2", "b3"]


def test_failure_plan_replaces_the_failed_goal_and_the_caller_goes_on() -> None:
    r = run(
        """
        !g.
        +!g <- !h; .print(after).
        +!h <- .fail.
        -!h[error(E), code_line(L)] <- .print("h failed: ", E, " at line ", L).
        """
    )
    assert r.outputs == ["h failed: ia_failed at line 4", "after"]


def test_failure_goes_to_the_nearest_goal_with_a_failure_plan() -> None:
    r = run(
        """
        !g.
        +!g <- !h; .print(not_here).
        +!h <- !k; .print(not_here_either).
        +!k <- X = 1; X > 2.
        -!g[error(E)] <- .print("g failed: ", E).
        """
    )
    assert r.outputs == ["g failed: constraint_failed"]
    assert r.final.idle()


def test_no_failure_plan_drops_the_intention() -> None:
    r = run("!g. +!g <- .print(one); .fail; .print(two).")
    assert r.outputs == ["one"]
    assert r.failures == ["ia_failed"]
    assert r.final.idle()


def test_goal_without_plan_fails_with_no_relevant_and_no_applicable() -> None:
    r = run(
        """
        !a. !b.
        +!b : false <- .print(never).
        -!a[error(E)] <- .print(a, " ", E).
        -!b[error(E)] <- .print(b, " ", E).
        """
    )
    assert r.outputs == ["a no_relevant", "b no_applicable"]


def test_drop_all_intentions_keeps_the_current_one() -> None:
    r = run(
        """
        !a. !b.
        +!a <- .print(a1); .print(a2); .print(a3).
        +!b <- .drop_all_intentions; .print(b_after).
        """
    )
    assert r.outputs == ["a1", "a2", "b_after"]


def test_adding_a_believed_literal_makes_no_event() -> None:
    r = run(
        """
        !g.
        +!g <- +b; +b; .print(done).
        +b <- .print(added).
        """
    )
    assert r.outputs == ["added", "done"]


def test_belief_plan_runs_inside_the_intention_before_its_next_formula() -> None:
    r = run(
        """
        !g.
        +!g <- +b; .print(after_b).
        +b <- .print(in_b1); .print(in_b2).
        """
    )
    assert r.outputs == ["in_b1", "in_b2", "after_b"]


def test_annotations_unify_by_inclusion() -> None:
    r = run(
        """
        p[a,b].
        q[a].
        !g.
        +!g : p[a] <- .print(sub_ok); !h.
        +!h : q[a,c] <- .print(wrong).
        +!h <- .print(super_rejected).
        """
    )
    assert r.outputs == ["sub_ok", "super_rejected"]


def test_numbers_print_as_jason_prints_them() -> None:
    r = run(
        '!g. +!g <- .print(4/2, " ", 1.5e3, " ", 7/2, " ", 10 div 3, " ", -7 mod 3, " ", -7 div 2, " ", 2 ** 10, " ", 1.0E20, " ", 0.0001).'
    )
    assert r.outputs == ["2 1500 3.5 3 -1 -3 1024 1.0E20 1.0E-4"]


def test_arithmetic_is_evaluated_when_used() -> None:
    # Listing 10's style: Y2 is bound to Y1-1 before Y1 has a value
    r = run(
        """
        at(1, 1).
        !g.
        +!g : [X2, Y2] = [X1, Y1 - 1] & at(X1, Y1) & Y2 == 0 <- .print(X1, Y2).
        """
    )
    assert r.outputs == ["1" + "0"]


def test_initial_beliefs_make_events_in_reverse_order_before_the_goals() -> None:
    r = run(
        """
        a. b.
        !g.
        +a <- .print(a).
        +b <- .print(b).
        +!g <- .print(g).
        """
    )
    assert r.outputs == ["b", "a", "g"]


def test_subgoal_binds_variables_of_the_caller() -> None:
    r = run(
        """
        !g.
        +!g <- !double(21, X); .print(X); !count(3, R); .print(R).
        +!double(N, M) <- M = N * 2.
        +!count(0, R) <- R = done.
        +!count(N, R) : N > 0 <- !count(N - 1, R).
        """
    )
    assert r.outputs == ["42", "done"]


def test_tail_recursion_keeps_the_stack_flat() -> None:
    r = run(
        "!count(0). +!count(N) : N < 500 <- !count(N + 1). +!count(N) <- .print(N).",
        max_cycles=2000,
    )
    assert r.outputs == ["500"]
    assert max(len(i.ims) for s in r.states for i in s.intentions()) <= 1


def test_test_goal_falls_back_to_a_test_plan() -> None:
    r = run(
        """
        !g.
        +!g <- ?value(V); .print(V).
        +?value(42).
        """
    )
    # no belief value/1: the test goal becomes +?value event handled by the plan (no bindings)
    assert r.outputs == ["42"]  # the plan binds the event's variable, which the caller gets


def test_if_while_for() -> None:
    r = run(
        """
        !g.
        +!g <- -+n(0);
               while (n(N) & N < 3) { -+n(N + 1) };
               ?n(M);
               if (M == 3) { .print(three) } elif (M > 3) { .print(more) } else { .print(less) };
               for (.member(X, [a, b])) { .print(X) }.
        """
    )
    assert r.outputs == ["three", "a", "b"]


def test_actions_and_their_feedback() -> None:
    r = run("!g. +!g <- move(up); .print(moved). -!g[error(E)] <- .print(E).", act=lambda a: True)
    assert r.actions == ["move(up)"] and r.outputs == ["moved"]
    r = run("!g. +!g <- move(up); .print(moved). -!g[error(E)] <- .print(E).", act=lambda a: False)
    assert r.outputs == ["action_failed"]


def test_priority_selection_prefers_safety_events_and_specific_plans() -> None:
    src = """
        safety(pedestrian).
        movement(waypoint).
        !waypoint(b).
        +!waypoint(X) <- .print(move_to, X).
        +pedestrian(D) <- .print(honk, D).
        +pedestrian(D) : near(D) <- .print(stop, D).
        near(left).
    """
    seen = {0: []}

    def percepts(n: int):
        from agentbox.lang.parser import parse_term

        return [parse_term("pedestrian(left)")] if n == 0 else None

    r = run(src, selection=PrioritySelection(), percepts=percepts)
    assert r.outputs[0] == "stopleft"
    r = run(src, percepts=percepts)  # Jason's default: the first event, the first plan
    assert r.outputs[0] == "move_tob"
    del seen
