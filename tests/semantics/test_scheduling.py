"""When intentions act and messages are read, as in Jason 3.3: the atomic slot an intention
keeps for one selection after its atomic plan ends, and messages handled by the default
``kqml_received`` plans (a reasoning cycle per step, as Jason's ``kqmlPlans.asl``)."""

from __future__ import annotations

import io

from agentbox.runtime import Agent, Runner, RunOptions
from tests.semantics.stdlib.helpers import ask, body


def outputs(*agents: tuple[str, str]) -> list[str]:
    """What a synchronous run of the agents prints, each line ``[name] text``."""
    out = io.StringIO()
    runner = Runner(
        [Agent.from_source(src, name) for name, src in agents],
        None,
        RunOptions(max_cycles=200),
        out,
        io.StringIO(),
    )
    runner.run()
    return out.getvalue().splitlines()


# ---- the atomic slot -----------------------------------------------------------------------------


def test_an_intention_keeps_the_atomic_slot_for_one_step_after_its_atomic_plan() -> None:
    """Circumstance.addRunningIntention puts an atomic intention in the slot AI before ClrInt
    pops its finished plan; SelInt empties the slot only when it takes it (removeAtomicIntention).
    So ``w`` runs ``.print(w2)`` before ``o`` gets its turn again."""
    r = body(
        "!!o; !a; .print(w2); .print(w3)",
        "@a[atomic] +!a <- .print(a1); .print(a2).\n+!o <- .print(o1); .print(o2).",
    )
    assert r.outputs == ["a1", "a2", "w2", "o1", "w3", "o2"]


def test_the_atomic_slot_holds_back_new_events_too() -> None:
    """While the slot is held (TransitionSystem.applySelEv: hasAtomicIntention) no event is
    selected: the ``!!n`` posted by the atomic plan's last step waits a cycle."""
    r = body(
        "!a; .print(after)",
        "@a[atomic] +!a <- .print(a1); !!n.\n+!n <- .print(n).",
    )
    assert r.outputs == ["a1", "after", "n"]


# ---- messages through the default plans ------------------------------------------------------------


LISTENER = "!run.\n+!run <- .print(l1); .print(l2); .print(l3); .print(l4).\nv(1)[source(bob)].\n"


def test_ask_one_is_answered_by_a_plan_behind_the_running_intentions() -> None:
    """The question is the goal ``!kqml_received(asker, askOne, v(X), Id)``: a new intention at
    the end of the queue (kqmlReceivedAskOne1d), which answers with the belief's own sources,
    nested by the asker under the answerer's (TransitionSystem.applyProcMsg, add_nested_source).
    Round 1: the question arrives (l adopts !run); 2: l's plan for it is adopted, l2; 3: it
    answers; 4: the asker, earlier in the round, reads the answer."""
    out = outputs(
        ("asker", "!s.\n+!s <- .send(l, askOne, v(X), A); .print(A)."),
        ("l", LISTENER),
    )
    assert out == [
        "[l] l1",
        "[l] l2",
        "[asker] v(1)[source(l)[source(bob)]]",
        "[l] l3",
        "[l] l4",
    ]


def test_ask_one_of_what_is_not_believed_answers_false_after_a_failed_test() -> None:
    """kqmlReceivedAskOne1c then kqmlReceivedAskOne2: ``?v(X)[source(asker)]`` fails and the
    failure plan answers ``untell``; a ``+?`` plan of the receiver may answer instead."""
    asker = "!s.\n+!s <- .send(l, askOne, w(X), A); .print(A)."
    assert outputs(("asker", asker), ("l", "")) == ["[asker] false"]
    answering = "+?w(X)[source(S)] <- X = 7; .print(asked_by, S)."
    assert outputs(("asker", asker), ("l", answering)) == [
        "[l] asked_byasker",
        "[asker] w(7)[source(l)]",
    ]


def test_ask_all_answers_every_belief_without_source_self() -> None:
    out = outputs(
        ("asker", "!s.\n+!s <- .send(l, askAll, v(X), A); .print(A)."),
        ("l", "v(1). v(2)[source(bob)]. v(3)[note]."),
    )
    assert out == ["[asker] [v(1)[source(l)],v(2)[source(l)[source(bob)]],v(3)[note,source(l)]]"]


def test_a_told_list_is_believed_one_member_at_a_time_each_with_a_new_focus() -> None:
    """kqmlReceivedTellList: each member is added by ``++`` (a new intention for its event) in
    a step of its own, so the listener's own intention runs in between."""
    out = outputs(
        ("teller", "!s.\n+!s <- .send(l, tell, [v(1), v(2)])."),
        (
            "l",
            "!w.\n+!w <- .print(w1); .print(w2); .print(w3); .print(w4); .print(w5); .print(w6).\n+v(N) <- .print(v, N).",
        ),
    )
    # the plan: !each (a cycle to post, one to adopt), .add_nested_source, ++v(1) (its event
    # is adopted next cycle), then the same for v(2)
    assert out == [f"[l] {x}" for x in ("w1", "w2", "w3", "w4", "w5", "v1", "w6", "v2")]


def test_own_kqml_received_plans_get_every_message() -> None:
    """With plans of its own for ``+!kqml_received`` (PlanLibrary.hasUserKqmlReceivedPlans) even
    a told literal goes through them; the default plans come after the agent's own."""
    out = outputs(
        ("teller", "!s.\n+!s <- .send(l, tell, v(1)); .send(l, tell, w(2))."),
        (
            "l",
            "+!kqml_received(S, tell, v(N), _) <- .print(mine, N).\n+w(N)[source(S)] <- .print(S, N).",
        ),
    )
    assert out == ["[l] mine1", "[l] teller2"]


def test_add_nested_source_and_remove_source_annot() -> None:
    """jason/stdlib/add_nested_source.java and remove_source_annot.java."""
    assert ask(".add_nested_source(v(1)[source(bob),x], al, R)", "R") == [
        "v(1)[source(al)[source(bob)],x]"
    ]
    assert ask(".add_nested_source([a, b[source(c)]], al, R)", "R") == [
        "[a[source(al)],b[source(al)[source(c)]]]"
    ]
    assert ask(".remove_source_annot([a[source(x), y], b], R)", "R") == ["[a[y],b]"]


# ---- an [atomic] intention in .wait: the agent sleeps ---------------------------------------------


def test_an_atomic_intention_in_wait_lets_the_agent_sleep_until_the_wait_ends() -> None:
    """TransitionSystem.canSleep: while an atomic intention is suspended (here in ``.wait``) and
    no message or action result is there, the agent sleeps; so the wait costs no reasoning
    cycles (it cost one per millisecond of the logical clock), and nothing else runs meanwhile."""
    src = (
        "!count(0).\n!honk.\n"
        "+!count(N) : N < 3 <- .print(count(N)); !count(N+1).\n+!count(_).\n"
        "@h[atomic] +!honk <- .print(honk); .wait(1000); .print(honked).\n"
    )
    out = io.StringIO()
    runner = Runner([Agent.from_source(src, "a")], None, RunOptions(max_cycles=100), out)
    result = runner.run()
    assert out.getvalue().splitlines() == [
        "[a] count(0)",
        "[a] honk",
        "[a] honked",
        "[a] count(1)",
        "[a] count(2)",
    ]
    assert result.reason == "idle"
    assert result.rounds < 20
    assert runner.clock >= 1000  # the time passed, by a jump of the clock
