"""Goals and intentions (``agentbox/semantics/stdlib/intentions.py``), against Jason 3's
``jason.stdlib`` classes of the same names (cited in each class) and the circumstance they change
(``asSemantics/Circumstance.java``, ``asSemantics/Intention.java``, ``TransitionSystem.java``).

Each test runs a small agent and asserts what was printed, which failures there were and what is
left in the final state. The schedule is Jason's: one event a cycle, then one formula of one
intention, round robin; an intention posting ``!g`` waits in the event ``+!g`` until it is
selected.
"""

from __future__ import annotations

from agentbox.lang.parser import parse_program
from agentbox.semantics.cycle import run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import JasonSelection
from agentbox.semantics.state import AgentState
from tests.semantics.harness import Run, run
from tests.semantics.stdlib.helpers import failure, prints


def stalled(src: str, max_cycles: int = 500) -> Run:
    """Run ``src`` with an environment that never answers: every action stays pending. Stops
    when nothing can run any more (no events, no running intention, no ``.wait`` with a time)."""
    state = load_agent(parse_program(src, "test.asl"), "ag")
    r = Run()
    r.states.append(state)
    for _ in range(max_cycles):
        if not (state.events or state.running or any(w.until for w in state.waiting)):
            break
        tr, state = run_cycle(state, JasonSelection())
        r.outputs.extend(tr.outputs)
        r.transitions.append(tr)
        r.states.append(state)
    return r


def in_event(action: str, extra: str = "") -> Run:
    """Run ``action`` while another intention waits in an event with the goal ``g`` in its stack.

    ``main`` calls ``g``, whose ``-+b(2)`` posts the external event ``-b(1)`` and then the event
    ``+b(2)`` that ``main``'s intention waits on; the next cycle selects ``-b(1)``, whose plan
    runs ``action`` first, with ``+b(2)`` (and the intention) still in the queue."""
    return run(
        "b(1).\n!main.\n"
        "+!main <- !g; .print(main_after).\n"
        "+!g <- -+b(2); .print(g_after).\n"
        f"-b(1) <- {action}; .print(after_action).\n{extra}"
    )


def waits_in_event(s: AgentState) -> bool:
    return any(e.intention is not None for e in s.events)


def test_in_event_runs_the_action_while_the_intention_waits_in_an_event() -> None:
    # the scenario itself: with an action that does nothing, main's intention goes on
    r = in_event("true")
    assert r.outputs == ["after_action", "g_after", "main_after"]
    # the cycle that ran the action started with main's intention in the event +b(2)
    k = next(n for n, t in enumerate(r.transitions) if t.trigger and not t.trigger.is_addition)
    assert waits_in_event(r.states[k])


# ---- .drop_all_intentions ----------------------------------------------------------------------


class TestDropAllIntentions:
    """``drop_all_intentions.java``: empties I, PA, PI and the events of intentions; the current
    intention, not in I while it runs, goes on."""

    def test_keeps_the_current_intention_and_drops_the_other_running_one(self) -> None:
        r = run(
            "!a. !b.\n"
            "+!a <- .print(a1); .print(a2); .print(a3).\n"
            "+!b <- .drop_all_intentions; .print(b_after).\n"
        )
        assert r.outputs == ["a1", "a2", "b_after"]
        assert r.failures == []
        assert r.final.idle()

    def test_drops_intentions_waiting_for_an_action_a_wait_or_a_resume(self) -> None:
        r = stalled(
            "!a. !s. !w. !c.\n"
            "+!a <- act(1); .print(never_a).\n"
            "+!s <- .suspend; .print(never_s).\n"
            "+!w <- .wait(10000); .print(never_w).\n"
            "+!c <- .drop_all_intentions; .print(c_done).\n"
        )
        before = r.states[3]  # after three cycles: a pending, s suspended, w waiting
        assert len(before.pending) == 1 and len(before.waiting) == 2
        assert r.outputs == ["c_done"]
        assert r.final.pending == () and r.final.waiting == () and r.final.running == ()
        assert r.final.clock < 10000  # nothing waited for the .wait

    def test_drops_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".drop_all_intentions")
        assert r.outputs == ["after_action"]
        assert r.final.idle()

    def test_keeps_the_external_events(self) -> None:
        r = run("!a. !x.\n+!a <- .drop_all_intentions; .print(a_done).\n+!x <- .print(x_runs).\n")
        assert r.outputs == ["a_done", "x_runs"]


# ---- .drop_intention -----------------------------------------------------------------------------


class TestDropIntention:
    """``drop_intention.java``: removes every intention with a ``+!G`` plan from E, PA, I, PI
    (and the current one); without argument the current intention. No event, no failure."""

    def test_without_argument_drops_the_current_intention(self) -> None:
        r = run("!g.\n+!g <- .print(one); .drop_intention; .print(two).\n-!g <- .print(fails).\n")
        assert r.outputs == ["one"]
        assert r.failures == []
        assert r.final.idle()

    def test_drops_the_whole_intention_from_inside_a_subgoal(self) -> None:
        r = run(
            "!main.\n+!main <- !g; .print(never_main).\n+!g <- !h.\n"
            "+!h <- .drop_intention(g); .print(never_h).\n-!g <- .print(never_fails).\n"
        )
        assert r.outputs == []
        assert r.failures == []
        assert r.final.idle()

    def test_drops_the_intentions_with_the_goal_and_keeps_the_others(self) -> None:
        r = run(
            "!b(1). !d. !c.\n"
            "+!b(N) <- .print(b(N)); .print(b(N)); .print(b(N)); .print(b(N)).\n"
            "+!d <- .print(d); .print(d); .print(d); .print(d).\n"
            "+!c <- .drop_intention(b(_)); .print(c).\n"
        )
        # b(1) prints three times before c drops it; d finishes
        assert r.outputs == ["b(1)", "b(1)", "d", "b(1)", "d", "c", "d", "d"]

    def test_drops_an_intention_waiting_for_an_action(self) -> None:
        r = stalled("!g. !k.\n+!g <- act; .print(never).\n+!k <- .drop_intention(g); .print(k).\n")
        assert r.outputs == ["k"]
        assert r.final.pending == ()

    def test_drops_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".drop_intention(g)")
        assert r.outputs == ["after_action"]
        assert r.final.idle()

    def test_a_goal_nobody_pursues_changes_nothing(self) -> None:
        assert prints(".drop_intention(nothing); .print(still_here)") == ["still_here"]


# ---- .drop_desire, .drop_event, .drop_all_events, .drop_all_desires ---------------------------


class TestDropDesire:
    """``drop_desire.java``: the events ``+!G`` and the intentions with ``G`` (as
    ``.drop_intention``) go, without ``-!G``."""

    def test_drops_the_goal_event_before_it_is_adopted(self) -> None:
        r = run("!a. !g.\n+!a <- .drop_desire(g); .print(a).\n+!g <- .print(never).\n")
        assert r.outputs == ["a"]
        assert r.final.idle()

    def test_does_not_run_the_failure_plan(self) -> None:
        r = run(
            "!g.\n+!g <- .print(g1); .drop_desire(g); .print(never).\n-!g <- .print(fail_plan).\n"
        )
        assert r.outputs == ["g1"]
        assert r.failures == []

    def test_drops_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".drop_desire(g)")
        assert r.outputs == ["after_action"]
        assert r.final.idle()

    def test_keeps_other_instances_of_the_goal(self) -> None:
        r = run(
            "!k. !g(1). !g(2).\n+!k <- .drop_desire(g(1)); .print(k).\n+!g(N) <- .print(g(N)).\n"
        )
        assert r.outputs == ["k", "g(2)"]


class TestDropEvent:
    """``drop_event.java``: the events ``+!G`` only (``drop_desire``'s ``dropEvt``)."""

    def test_removes_the_goal_events_but_not_the_intentions_with_the_goal(self) -> None:
        # k is atomic: no event is selected while it runs, so g(2)'s event is still queued
        r = run(
            "!g(1). !k. !g(2).\n"
            "+!g(N) <- .print(g(N,a)); .print(g(N,b)).\n"
            "@k[atomic] +!k <- .drop_event(g(_)); .print(k).\n"
        )
        assert r.outputs == ["g(1,a)", "k", "g(1,b)"]

    def test_removes_a_suspended_event_and_so_its_intention(self) -> None:
        # main's intention waits in the event +!g, which .suspend set aside (Jason's PE)
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n+!g <- .print(g1).\n"
            "+!k <- .suspend(g); .print(k1); .drop_event(g); .print(k2).\n"
        )
        assert r.outputs == ["k1", "k2"]
        assert r.final.idle()

    def test_drop_all_events_removes_the_queued_goals(self) -> None:
        r = run(
            "!a. !x. !y.\n+!a <- .drop_all_events; .print(a).\n+!x <- .print(x).\n+!y <- .print(y).\n"
        )
        assert r.outputs == ["a"]
        assert r.final.idle()

    def test_drop_all_events_keeps_an_intention_waiting_in_an_event(self) -> None:
        # agentbox difference: Jason's clearEvents empties E, and so loses such an intention
        r = in_event(".drop_all_events")
        assert r.outputs == ["after_action", "g_after", "main_after"]


class TestDropAllDesires:
    """``drop_all_desires.java``: ``drop_all_intentions``, then the goal events
    (``clearEvents(true)``); belief events stay."""

    def test_drops_goal_events_and_other_intentions_and_keeps_belief_events(self) -> None:
        r = run(
            "c(1).\n!a. !k. !x.\n"
            "+c(X) <- .print(c(X)).\n"
            "+!a <- .print(a1); .print(a2).\n"
            "@k[atomic] +!k <- ++c(2); .drop_all_desires; .print(k).\n"
            "+!x <- .print(never_x).\n"
        )
        # +c(1) (initial belief), +!a, then the atomic k, during which no event is selected:
        # .drop_all_desires drops a's intention and the event +!x, not the external event +c(2)
        assert r.outputs == ["c(1)", "a1", "k", "c(2)"]
        assert r.final.idle()

    def test_drops_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".drop_all_desires")
        assert r.outputs == ["after_action"]


# ---- .succeed_goal -------------------------------------------------------------------------------


class TestSucceedGoal:
    """``succeed_goal.java``: wherever ``+!G`` is pursued (E, I, the current intention, PA, PI)
    its plans, and those above them, are removed and the plan that posted ``!G`` goes on past
    it; an event ``+!G`` not yet handled is removed (its intention goes on past ``!G``)."""

    def test_the_caller_goes_on_past_the_goal(self) -> None:
        r = run(
            "!main.\n+!main <- !g; .print(after_g).\n+!g <- !h; .print(never_g).\n"
            "+!h <- .succeed_goal(g); .print(never_h).\n"
        )
        assert r.outputs == ["after_g"]
        assert r.failures == []
        assert r.final.idle()

    def test_the_goal_at_the_bottom_ends_the_intention(self) -> None:
        r = run("!g.\n+!g <- .print(g1); .succeed_goal(g); .print(never).\n")
        assert r.outputs == ["g1"]
        assert r.failures == []
        assert r.final.idle()

    def test_the_goal_of_another_running_intention(self) -> None:
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n"
            "+!g <- .print(g1); .print(g2); .print(g3).\n"
            "+!k <- .print(k0); .print(k1); .succeed_goal(g); .print(k).\n"
        )
        # g1 runs after k1 (g's event came after k's); g2 would have run after .succeed_goal
        assert r.outputs == ["k0", "k1", "g1", "main_after", "k"]

    def test_an_event_for_the_goal_posted_by_an_intention(self) -> None:
        # main's !g is still an event when k runs: main goes on past !g at once
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n+!g <- .print(never).\n"
            "+!k <- .succeed_goal(g); .print(k).\n"
        )
        assert r.outputs == ["main_after", "k"]

    def test_an_external_event_for_the_goal_is_removed(self) -> None:
        r = run("!k. !g.\n+!k <- .succeed_goal(g); .print(k).\n+!g <- .print(never).\n")
        assert r.outputs == ["k"]
        assert r.final.idle()

    def test_the_goal_of_an_intention_in_a_wait(self) -> None:
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n"
            "+!g <- .wait(1000); .print(never).\n"
            "+!k <- .print(k0); .print(k1); .print(k2); .succeed_goal(g); .print(k).\n"
        )
        assert r.outputs == ["k0", "k1", "k2", "main_after", "k"]
        assert r.final.clock < 1000  # nobody waited for the .wait

    def test_the_goal_of_an_intention_waiting_for_an_action(self) -> None:
        r = stalled(
            "!main. !k.\n+!main <- !g; .print(main_after).\n+!g <- act; .print(never).\n"
            "+!k <- .print(k0); .print(k1); .succeed_goal(g); .print(k).\n"
        )
        assert r.outputs == ["k0", "k1", "main_after", "k"]
        assert r.final.pending == ()

    def test_the_goal_of_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".succeed_goal(g)")
        assert r.outputs == ["main_after", "after_action"]
        assert r.final.idle()

    def test_the_goal_of_a_suspended_intention(self) -> None:
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n"
            "+!g <- .print(g1); .print(g2).\n"
            "+!k <- .print(k0); .print(k1); .suspend(g); .print(k2); .succeed_goal(g); .print(k).\n"
        )
        assert r.outputs == ["k0", "k1", "g1", "k2", "main_after", "k"]
        assert r.final.idle()

    def test_the_argument_unifies_with_the_goal(self) -> None:
        r = run(
            "!main.\n+!main <- !g(1); .print(after).\n+!g(N) <- .succeed_goal(g(_)); .print(no).\n"
        )
        assert r.outputs == ["after"]


# ---- .fail_goal ----------------------------------------------------------------------------------


class TestFailGoal:
    """``fail_goal.java``: the plans for ``+!G`` (and above) are removed and ``G`` fails: its
    ``-!G`` plan runs, then the plan that posted ``!G`` goes on; a ``+!G`` event not yet handled
    becomes ``-!G``."""

    def test_runs_the_failure_plan_and_the_caller_goes_on(self) -> None:
        r = run(
            "!main.\n+!main <- !g; .print(after).\n+!g <- !h; .print(never_g).\n"
            "+!h <- .fail_goal(g); .print(never_h).\n-!g <- .print(g_failed).\n"
        )
        assert r.outputs == ["g_failed", "after"]
        assert r.final.idle()

    def test_the_failure_event_has_no_error_annotations(self) -> None:
        """jason/stdlib/fail_goal.java: the ``-!g`` event has the goal's literal only
        (``addAnnotsToFailEvent`` adds nothing), so a plan ``-!g[error(E)]`` is not applicable."""
        r = run("!g.\n+!g <- .fail_goal(g).\n-!g[error(E)] <- .print(E).\n-!g <- .print(failed).\n")
        assert r.outputs == ["failed"]

    def test_without_a_failure_plan_the_intention_is_dropped(self) -> None:
        r = run("!main.\n+!main <- !g; .print(never_main).\n+!g <- .fail_goal(g); .print(no).\n")
        assert r.outputs == []
        assert r.final.idle()

    def test_a_failure_plan_below_handles_it(self) -> None:
        r = run(
            "!main.\n+!main <- !g; .print(never_main).\n+!g <- .fail_goal(g); .print(no).\n"
            "-!main <- .print(main_failed).\n"
        )
        assert r.outputs == ["main_failed"]

    def test_the_goal_of_another_running_intention(self) -> None:
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n"
            "+!g <- .print(g1); .print(g2); .print(g3).\n-!g <- .print(g_failed).\n"
            "+!k <- .print(k0); .print(k1); .fail_goal(g); .print(k).\n"
        )
        assert r.outputs == ["k0", "k1", "g1", "k", "g_failed", "main_after"]

    def test_the_goal_of_an_intention_in_a_wait(self) -> None:
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n"
            "+!g <- .wait(1000); .print(never).\n-!g <- .print(g_failed).\n"
            "+!k <- .print(k0); .print(k1); .print(k2); .fail_goal(g); .print(k).\n"
        )
        assert r.outputs == ["k0", "k1", "k2", "k", "g_failed", "main_after"]
        assert r.final.clock < 1000

    def test_the_goal_of_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".fail_goal(g)", "-!g <- .print(g_failed).\n")
        assert r.outputs == ["after_action", "g_failed", "main_after"]
        assert r.final.idle()

    def test_an_event_for_the_goal_becomes_its_failure_event(self) -> None:
        r = run(
            "!k. !g.\n+!k <- .fail_goal(g); .print(k).\n+!g <- .print(never).\n"
            "-!g <- .print(g_failed).\n"
        )
        assert r.outputs == ["k", "g_failed"]
        assert r.final.idle()


# ---- .fail ---------------------------------------------------------------------------------------


class TestFail:
    """``fail.java``: the intention fails (the IA returns false: ``error(ia_failed)``, empty
    ``error_msg``); with arguments it throws a JasonException (``error(internal_action)``,
    probe p01), ``error_msg(M)`` gives the message ("fail" by default) and every other argument
    is one more annotation."""

    def test_without_arguments_fails_with_ia_failed(self) -> None:
        r = run(
            "!g.\n+!g <- .print(one); .fail; .print(two).\n"
            '-!g[error(E), error_msg(M)] <- .print(E, "|", M, "|").\n'
        )
        assert r.outputs == ["one", "ia_failed||"]

    def test_without_a_failure_plan_the_intention_is_dropped(self) -> None:
        r = run("!g.\n+!g <- .fail; .print(never).\n")
        assert r.outputs == []
        assert r.failures == ["ia_failed"]
        assert r.transitions[-1].failures[0].dropped

    def test_annotations_of_the_failure_event(self) -> None:
        r = run(
            '!g.\n+!g <- .fail(error(my_err), error_msg("it broke"), code(c)).\n'
            '-!g[error(E), error_msg(M), code(C)] <- .print(E, "|", M, "|", C).\n'
        )
        # Jason's fail.java: every argument is an annotation, so code(c) replaces the default
        # code(...); error(my_err) is one more error annotation beside error(internal_action),
        # which comes first in the standard order
        assert r.outputs == ["internal_action|it broke|c"]

    def test_an_error_argument_is_one_more_error_annotation(self) -> None:
        assert failure(".fail(error(my_err))") == ("internal_action", "fail")
        r = run("!g.\n+!g <- .fail(error(my_err)).\n-!g[error(my_err)] <- .print(mine).\n")
        assert r.outputs == ["mine"]

    def test_arguments_make_it_internal_action(self) -> None:
        r = run("!g.\n+!g <- .fail(why(testing)).\n-!g[error(E), why(W)] <- .print(E, W).\n")
        assert r.outputs == ["internal_actiontesting"]

    def test_in_a_context_the_plan_is_not_applicable(self) -> None:
        program = "+!h : .fail <- .print(no).\n+!h <- .print(yes).\n"
        assert prints("!h", program) == ["yes"]


# ---- .wait ---------------------------------------------------------------------------------------


class TestWait:
    """``wait.java``: the intention waits (in PI) for a time, an event or a formula; with a
    timeout, the ``.wait`` for an event or a formula fails (``wait_timeout``) unless it has a
    third argument, which gets the time waited."""

    def test_milliseconds_on_the_logical_clock(self) -> None:
        r = run("!g.\n+!g <- T0 = system.time; .wait(1000); T1 = system.time; .print(T1 - T0).\n")
        (elapsed,) = r.outputs
        assert 1000 <= int(elapsed) <= 1002
        waiting = next(s.waiting for s in r.states if s.waiting)
        assert waiting[0].reason == "wait" and waiting[0].until >= 1000

    def test_other_intentions_run_meanwhile(self) -> None:
        r = run("!a. !b.\n+!a <- .wait(50); .print(a).\n+!b <- .print(b1); .print(b2).\n")
        assert r.outputs == ["b1", "b2", "a"]

    def test_an_event_resumes_it_with_its_bindings(self) -> None:
        r = run("!g. !h.\n+!g <- .wait({+v(X)}); .print(got(X)).\n+!h <- .print(h); +v(7).\n")
        assert r.outputs == ["h", "got(7)"]
        assert r.final.idle()

    def test_an_event_that_does_not_come_in_time_fails_the_wait(self) -> None:
        r = run(
            "!g.\n+!g <- .wait({+never}, 100); .print(not_here).\n"
            '-!g[error(E), error_msg(M)] <- .print(E, "|", M).\n'
        )
        assert r.outputs == ["wait_timeout|timeout in .wait"]
        assert r.final.clock >= 100

    def test_an_event_in_time_ends_the_wait_before_the_timeout(self) -> None:
        r = run(
            "!g. !h.\n+!g <- .wait({+go}, 500); .print(resumed).\n+!h <- .wait(20); +go.\n"
            "-!g <- .print(failed).\n"
        )
        assert r.outputs == ["resumed"]
        assert r.final.clock < 500

    def test_a_third_argument_takes_the_time_instead_of_failing(self) -> None:
        assert prints(".wait({+never}, 100, T); .print(T)") == ["100"]

    def test_a_formula_that_holds_already_goes_on_at_once(self) -> None:
        r = run("b(3).\n!g.\n+!g <- .wait(b(X) & X > 2); .print(X).\n")
        assert r.outputs == ["3"]
        assert all(not s.waiting for s in r.states)

    def test_a_plain_time_never_fails(self) -> None:
        r = run("!g.\n+!g <- .wait(100); .print(done).\n-!g <- .print(failed).\n")
        assert r.outputs == ["done"]
        assert r.failures == []

    def test_in_a_context_it_is_an_error_and_the_plan_is_not_applicable(self) -> None:
        r = run("!g.\n+!g : .wait(10) <- .print(never).\n+!g <- .print(other).\n")
        assert r.outputs == ["other"]
        (f,) = [f for t in r.transitions for f in t.failures]
        assert f.context is not None and not f.dropped


# ---- .suspend, .resume, .suspended -----------------------------------------------------------------


class TestSuspendResume:
    """``suspend.java``, ``resume.java``, ``suspended.java``: suspended intentions wait in PI
    until ``.resume``; a self-suspended one goes on past its ``.suspend``."""

    def test_the_current_intention_waits_until_resumed(self) -> None:
        r = run(
            "!g. !r.\n+!g <- .print(g1); .suspend; .print(g2).\n"
            "+!r <- .print(r1); .print(r2); .resume(g); .print(r3).\n"
        )
        assert r.outputs == ["g1", "r1", "r2", "g2", "r3"]
        assert r.final.idle()

    def test_never_resumed_it_stays_suspended(self) -> None:
        r = run("!g.\n+!g <- .suspend; .print(never).\n")
        assert r.outputs == []
        (w,) = r.final.waiting
        assert w.reason == "suspended"

    def test_a_goal_of_another_intention(self) -> None:
        r = run(
            "!g. !s.\n+!g <- .print(g1); .print(g2); .print(g3).\n"
            "+!s <- .suspend(g); .print(s1); .print(s2); .resume(g); .print(s3).\n"
        )
        # g1 and g2 ran before the .suspend; g3 waits for the .resume
        assert r.outputs == ["g1", "g2", "s1", "s2", "g3", "s3"]

    def test_suspending_its_own_goal_resumes_past_the_suspend(self) -> None:
        r = run(
            "!g. !r.\n+!g <- .suspend(g); .print(resumed).\n"
            "+!r <- .print(r1); .resume(g); .print(r2).\n"
        )
        assert r.outputs == ["r1", "resumed", "r2"]
        assert r.final.idle()

    def test_an_intention_in_a_wait(self) -> None:
        # g's .wait ends while it is suspended: it goes on only when resumed
        r = run(
            "!g. !s.\n+!g <- .wait(100); .print(g_done).\n"
            "+!s <- .suspend(g); .wait(500); .print(s_resumes); .resume(g); .print(s2).\n"
        )
        assert r.outputs == ["s_resumes", "g_done", "s2"]

    def test_an_intention_waiting_in_an_event(self) -> None:
        r = in_event(".suspend(g); .print(suspended); .resume(g)")
        assert r.outputs == ["suspended", "after_action", "g_after", "main_after"]

    def test_an_event_for_the_goal_waits_until_resumed(self) -> None:
        r = run(
            "!main. !k.\n+!main <- !g; .print(main_after).\n+!g <- .print(g1).\n"
            "+!k <- .suspend(g); .print(k1); .print(k2); .resume(g); .print(k3).\n"
        )
        assert r.outputs == ["k1", "k2", "k3", "g1", "main_after"]

    def test_resume_leaves_an_intention_that_was_not_suspended(self) -> None:
        r = run("!g. !r.\n+!g <- .wait(100); .print(g).\n+!r <- .resume(g); .print(r).\n")
        assert r.outputs == ["r", "g"]
        assert r.final.clock >= 100

    def test_suspended_gives_the_reason(self) -> None:
        r = stalled(
            "!s. !w. !a. !k.\n"
            "+!s <- .suspend.\n+!w <- .wait(10000).\n+!a <- act.\n"
            "+!k <- .suspended(s, R1); .suspended(w, R2); .suspended(a, R3);\n"
            '       .print(R1, " ", R2, " ", R3);\n'
            "       if (.suspended(k, _)) { .print(wrong) } else { .print(k_runs) }.\n"
        )
        # jason/stdlib/suspended.java: an action's reason is the atom act; wait.java names its
        # intention wait(Id)[time(Ms)]; suspend.java's reason is suspend_ia
        assert r.outputs == ["suspend_ia wait(2)[time(10000)] act", "k_runs"]

    def test_suspended_only_considers_goals(self) -> None:
        r = run(
            "!g. !k.\n+!g <- +b; .print(g).\n+b <- .suspend.\n"
            "+!k <- .print(k0); if (.suspended(b, _)) { .print(wrong) }; .suspended(g, R); .print(R).\n"
        )
        assert r.outputs == ["k0", "suspend_ia"]

    def test_the_state_of_a_suspended_intention(self) -> None:
        r = run(
            "!g. !k.\n+!g <- .suspend.\n"
            '+!k <- .print(k0); .intention(I, suspended, [im(_, T, _, _)]); .print(I, " ", T).\n'
        )
        assert r.outputs == ["k0", "1 { +!g[source(self)] }"]  # Jason numbers from 1


# ---- .desire, .intend ------------------------------------------------------------------------------


class TestDesireIntend:
    """``desire.java``, ``intend.java``: ``.intend(G)`` holds when an intention (selected,
    running, in an event, PA, PI) has a ``+!G`` plan, one answer per intention (its topmost such
    plan); ``.desire(G)`` also when an event ``+!G`` waits, or is the event being handled."""

    def test_a_queued_goal_is_desired_but_not_intended(self) -> None:
        body = (
            "if (.desire(g)) { .print(desire) }; "
            "if (.intend(g)) { .print(intend) } else { .print(not_intended) }"
        )
        r = run(f"!k. !g.\n@k[atomic] +!k <- {body}.\n+!g <- .print(g).\n")
        assert r.outputs == ["desire", "not_intended", "g"]

    def test_a_goal_being_pursued_is_intended_and_desired(self) -> None:
        r = run(
            "!g.\n+!g <- !h.\n"
            "+!h <- if (.intend(g) & .desire(g) & .intend(h)) { .print(yes) } else { .print(no) }.\n"
        )
        assert r.outputs == ["yes"]

    def test_a_goal_no_longer_pursued_is_not_intended(self) -> None:
        r = run("!g.\n+!g <- !h; if (.intend(h)) { .print(still) } else { .print(done) }.\n+!h.\n")
        assert r.outputs == ["done"]

    def test_the_goal_of_another_intention(self) -> None:
        r = stalled("!g. !k.\n+!g <- act.\n+!k <- .findall(X, .intend(X), L); .print(L).\n")
        assert r.outputs == ["[k[source(self)],g[source(self)]]"]

    def test_one_answer_per_plan_from_the_top(self) -> None:
        # Jason 3.3 (intend.allIntentions): every plan of the intention for the goal
        r = run(
            "!g(1).\n+!g(N) : N < 3 <- !g(N+1); .print(N).\n"
            "+!g(3) <- .findall(X, .intend(g(X)), L); .print(L).\n"
        )
        assert r.outputs[0] == "[3,2,1]"

    def test_in_the_context_of_the_goal_it_is_desired(self) -> None:
        r = run("!g.\n+!g : .desire(g) <- .print(desired).\n+!g <- .print(not_desired).\n")
        assert r.outputs == ["desired"]

    def test_in_a_context_the_intention_of_the_event_counts(self) -> None:
        r = run("!g.\n+!g <- !h.\n+!h : .intend(g) <- .print(yes).\n+!h <- .print(no).\n")
        assert r.outputs == ["yes"]


# ---- .intention, .current_intention ----------------------------------------------------------------


class TestIntention:
    """``intention.java``: ``.intention(Id, State[, Stack[, current]])`` over every intention
    (``Circumstance.getAllIntentions``: the one of the selected event, the selected one, events,
    PA, PI, running); the stack from the top down, each ``im(Label, {Trigger}, {Body}, Map)``
    (``IntendedMeans.getAsTerm``). Identifiers count from 1, as Jason's (agentbox's own
    identifiers, from 0, plus one)."""

    def test_the_current_intention_is_running_with_its_stack_from_the_top(self) -> None:
        r = run(
            "!g.\n+!g <- X = 5; !h(X).\n"
            "+!h(A) <- .intention(I, S, [im(_, T1, _, M1), im(_, T2, B2, M2)], current);\n"
            '          .print(I, " ", S); .print(T1, " ", M1); .print(T2, " ", B2, " ", M2).\n'
        )
        # IntendedMeans.getAsTerm: the body as written, fresh anonymous variables (also in
        # the map's keys); Jason 3.3 printed the same
        assert r.outputs == [
            "1 running",
            "{ +!h(5)[source(self)] } [map(_1A,5)]",
            "{ +!g[source(self)] } { !h(_10X) } [map(_9X,5)]",
        ]

    def test_the_state_of_an_intention_waiting_for_an_action(self) -> None:
        r = stalled(
            "!a. !k.\n+!a <- act(1).\n+!k <- .findall(I/S, .intention(I, S), L); .print(L).\n"
        )
        assert r.outputs == ["[(2/running),(1/waiting[action(act(1))])]"]

    def test_the_state_of_an_intention_in_a_wait(self) -> None:
        r = run("!w. !k.\n+!w <- .wait(100).\n+!k <- .print(k0); .intention(1, S); .print(S).\n")
        # intention.java: waiting[reason(R)], R the reason .suspended gives (wait.java's)
        assert r.outputs == ["k0", "waiting[reason(wait(1)[time(100)])]"]

    def test_every_intention_the_current_first(self) -> None:
        r = stalled(
            "!a. !w. !k.\n+!a <- act.\n+!w <- .wait(10000).\n"
            "+!k <- .findall(I, .intention(I, _), L); .print(L).\n"
        )
        assert r.outputs == ["[3,1,2]"]

    def test_current_names_only_the_running_intention(self) -> None:
        r = run(
            "!a. !b.\n+!a <- .print(a); .print(a).\n"
            "+!b <- .findall(I, .intention(I, _, _, current), L); .print(L).\n"
        )
        assert r.outputs == ["a", "a", "[2]"]

    def test_in_a_context_current_is_the_intention_that_posted_the_event(self) -> None:
        r = run(
            "!g.\n+!g <- !h.\n"
            '+!h : .intention(I, _, [im(_, T, _, _)], current) <- .print(I, " ", T).\n'
        )
        assert r.outputs == ["1 { +!g[source(self)] }"]

    def test_a_wrong_number_of_arguments_is_an_error(self) -> None:
        assert failure(".intention(I)")[0] == "wrong_arguments"

    def test_current_intention_gives_the_id_and_the_stack(self) -> None:
        r = run(
            "!g.\n+!g <- !h.\n"
            "+!h <- .current_intention(intention(I, [im(_, T1, _, _), im(_, T2, _, _)]));\n"
            '       .print(I, " ", T1, " ", T2).\n'
        )
        assert r.outputs == ["1 { +!h[source(self)] } { +!g[source(self)] }"]


# ---- .stopMAS --------------------------------------------------------------------------------------


class TestStopMAS:
    """``stopMAS.java``: the whole system stops (the runner ends once the cycle is over)."""

    def test_marks_the_agent_stopped_in_that_cycle(self) -> None:
        r = run("!g.\n+!g <- .print(bye); .stopMAS.\n")
        assert r.outputs == ["bye"]
        assert [t.stop for t in r.transitions] == [False, True]
        assert r.final.stopped
        assert not r.states[1].stopped
