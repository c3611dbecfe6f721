"""Goal meta events ``^!g[state(S)]`` (Jason 3's GoalListenerForMetaEvents, called from
TransitionSystem — ClrInt: achieved, generateGoalDeletion: failed — and from the .suspend,
.resume, .succeed_goal and .fail_goal internal actions)."""

from __future__ import annotations

from tests.semantics.harness import run

META = "^!go(X)[state(S)] <- +state(S).\n+!show <- .findall(S, state(S), L); .print(L).\n"


def states(src: str) -> list[str]:
    r = run(META + src)
    return r.outputs


def test_pending_achieved_finished() -> None:
    """pending when the goal is posted, then achieved and finished when its plan ends."""
    assert states("!t.\n+!t <- !go(1); !show.\n+!go(X).\n") == ["[finished,achieved,pending]"]


def test_failed_goal_without_failure_plan() -> None:
    out = states("!t.\n+!t <- !!go(1); .wait(10); !show.\n+!go(X) <- .fail.\n")
    assert out == ["[finished,failed,pending]"]


def test_failed_goal_with_failure_plan_goes_on_executing() -> None:
    out = states("!t.\n+!t <- !go(1); !show.\n+!go(X) <- .fail.\n-!go(X).\n")
    assert "failed" in out[0] and "executing" in out[0]


def test_waiting_suspended_resumed() -> None:
    src = (
        "!t.\n+!t <- !!go(1); .wait(5); .suspend(go(1)); .wait(5); .resume(go(1)); "
        ".wait(50); !show.\n+!go(X) <- .wait(20).\n"
    )
    out = states(src)[0]
    for s in ("pending", "waiting", "suspended", "resumed", "achieved", "finished"):
        assert s in out


def test_suspending_an_event_not_yet_handled() -> None:
    """suspend.java sets aside a ``+!g`` event of no intention too (addPendingEvent); it is
    still a desire, and .resume puts it back."""
    src = (
        "!t.\n@[atomic] +!t <- !!go(1); .suspend(go(1)); "
        "if (.desire(go(1))) { .print(desired) }; !!u.\n"
        "+!u <- .wait(5); !show; .resume(go(1)); .wait(5); !show.\n+!go(X).\n"
    )
    out = states(src)
    assert out[0] == "desired"
    assert out[1] == "[suspended,pending]"
    assert "resumed" in out[2] and "achieved" in out[2]


def test_succeed_goal_of_an_event() -> None:
    src = "!t.\n+!t <- !!go(1); .succeed_goal(go(1)); .wait(5); !show.\n+!go(X) <- .wait(50).\n"
    assert states(src) == ["[finished,achieved,pending]"]


def test_no_meta_plan_no_event() -> None:
    """A meta event is made only when some plan could handle it (hasCandidatePlan); one
    with no applicable plan is discarded, not a failure."""
    r = run("!t.\n+!t <- !g.\n+!g.\n^!g[state(failed)] <- .print(never).\n")
    assert r.outputs == [] and r.failures == []
