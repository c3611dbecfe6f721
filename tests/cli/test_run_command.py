"""`agentbox run` end to end, as a subprocess: the printed lines, stderr and the exit status.

Every expected output is derived from Jason 3.3's reasoning cycle (TransitionSystem.java): one
cycle is sense (BUF, ProcMsg: one message), deliberate (SelEv: one event, then FindOp/RelPl,
ApplPl, SelAppl, AddIM) and act (ProcAct, SelInt: the head of the intention queue, ExecInt: one
formula, ClrInt); an intention that ran goes to the back of the queue (round robin). The
comments name the rules that fix each order.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ENTRY = "import sys; from agentbox.cli import main; main()"  # what the agentbox script runs


def agentbox(
    *args: str, cwd: Path, timeout: float = 60, via: str = "module"
) -> subprocess.CompletedProcess[str]:
    """``python -m agentbox.cli run ARGS`` (or, ``via="entry"``, the console script's entry point)."""
    command = ["-m", "agentbox.cli"] if via == "module" else ["-c", ENTRY]
    return subprocess.run(
        [sys.executable, *command, "run", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
    )


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def lines(text: str) -> list[str]:
    return text.splitlines()


def of(agent: str, output: str) -> list[str]:
    """The lines one agent printed, in order (between agents Jason fixes no order)."""
    prefix = f"[{agent}] "
    return [line[len(prefix) :] for line in lines(output) if line.startswith(prefix)]


def assert_clean(r: subprocess.CompletedProcess[str]) -> None:
    assert "Traceback" not in r.stderr and "Traceback" not in r.stdout, r.stderr


# Bad input is reported with status 2 both through the console script's entry point and under
# ``python -m agentbox.cli`` (where the module runs as __main__: BadInput lives in
# agentbox.errors, so it is the same class either way). Each such test runs both ways.
VIA = pytest.mark.parametrize("via", ["entry", "module"])


# ---- single agents ------------------------------------------------------------------------------


def test_hello_world(tmp_path: Path) -> None:
    write(tmp_path, "hello.asl", '!start.\n+!start <- .print("hello world.").\n')
    r = agentbox("hello.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout == "[hello] hello world.\n"
    assert r.stderr == ""


def test_print_concatenates_its_arguments(tmp_path: Path) -> None:
    # .print writes the text of each argument with nothing between them; strings lose their
    # quotes (but keep them inside other terms), 7 / 2 is evaluated when the argument is.
    write(
        tmp_path,
        "p.asl",
        '!g.\n+!g <- .print("x = ", 42, ", l = ", [a, "s", 1.5, f(b)], ", ", 7 / 2).\n',
    )
    r = agentbox("p.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout == '[p] x = 42, l = [a,"s",1.5,f(b)], 3.5\n'


def test_recursion_with_base_case_and_returned_bindings(tmp_path: Path) -> None:
    # The first applicable plan in source order is chosen (SelAppl); countdown(0) matches the
    # base case. !fact(N - 1, F1) leaves F1 free: the sub-goal's plan binds it and ClrInt gives
    # the binding back to the caller, so F = 5 * 24.
    write(
        tmp_path,
        "count.asl",
        """
        !start.
        +!start <- !countdown(3); !fact(5, F); .print("5! = ", F).
        +!countdown(0) <- .print(liftoff).
        +!countdown(N) : N > 0 <- .print(N); !countdown(N - 1).
        +!fact(0, 1).
        +!fact(N, F) : N > 0 <- !fact(N - 1, F1); F = N * F1.
        """,
    )
    r = agentbox("count.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("count", r.stdout) == ["3", "2", "1", "liftoff", "5! = 120"]


def test_new_focus_goals_interleave_round_robin(tmp_path: Path) -> None:
    # Cycle by cycle (event selected -> intention run):
    #  1 +!start -> I1 [!!a]         queue I1
    #  2 +!a -> I2, I1 runs !!b      queue I2 I1
    #  3 +!b -> I3, I2 prints a1     queue I1 I3 I2
    #  4 I1 runs !!c                 queue I3 I2 I1
    #  5 +!c -> I4, I3 prints b1     (I3 finishes) queue I2 I1 I4
    #  6 a2   7 s (I1 finishes)   8 c1   9 a3   10 c2
    write(
        tmp_path,
        "rr.asl",
        """
        !start.
        +!start <- !!a; !!b; !!c; .print(s).
        +!a <- .print(a1); .print(a2); .print(a3).
        +!b <- .print(b1).
        +!c <- .print(c1); .print(c2).
        """,
    )
    r = agentbox("rr.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("rr", r.stdout) == ["a1", "b1", "a2", "s", "c1", "a3", "c2"]


def test_failure_plans_get_the_error_annotations(tmp_path: Path) -> None:
    # .fail fails with error(ia_failed); a test goal without a belief or a +? plan with
    # error(test_goal_failed); a goal with no plan at all with error(no_relevant). Each -!g plan
    # stands for the goal that failed and the caller goes on (ClrInt after a failure plan).
    write(
        tmp_path,
        "risky.asl",
        """!main.
+!main <- !risky(1); !risky(2); !nothing(3); .print(main_done).
+!risky(N) : N > 1 <- .print("trying ", N); ?missing(N); .print(never).
+!risky(N) <- .print("trying ", N); .fail.
-!risky(N)[error(E), code_line(L)] <- .print("risky(", N, ") failed: ", E, " at line ", L).
-!nothing(X)[error(E)] <- .print("nothing(", X, ") failed: ", E).
""",
    )
    r = agentbox("risky.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("risky", r.stdout) == [
        "trying 1",
        "risky(1) failed: ia_failed at line 4",
        "trying 2",
        "risky(2) failed: test_goal_failed at line 3",
        "nothing(3) failed: no_relevant",
        "main_done",
    ]
    assert r.stderr == ""


def test_failure_code_annotation_names_the_failed_formula(tmp_path: Path) -> None:
    # code(...) is the body term that failed, with the plan's bindings applied (for a test goal
    # the literal tested).
    write(
        tmp_path,
        "code.asl",
        """!g(5).
+!g(N) <- ?missing(N).
-!g(N)[error(E), code(C)] <- .print(E, ": ", C).
""",
    )
    r = agentbox("code.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("code", r.stdout) == ["test_goal_failed: missing(5)"]


def test_relational_expression_prints_in_parentheses(tmp_path: Path) -> None:
    write(tmp_path, "code.asl", "!g(5).\n+!g(N) <- N > 10.\n-!g(N)[code(C)] <- .print(C).\n")
    r = agentbox("code.asl", cwd=tmp_path)
    assert of("code", r.stdout) == ["(5 > 10)"]


def test_error_msg_of_a_plain_fail_is_empty(tmp_path: Path) -> None:
    write(tmp_path, "m.asl", '!g.\n+!g <- .fail.\n-!g[error_msg(M)] <- .print("msg=[", M, "]").\n')
    r = agentbox("m.asl", cwd=tmp_path)
    assert of("m", r.stdout) == ["msg=[]"]


def test_failure_inside_a_failure_plan_goes_below_the_failed_goal(tmp_path: Path) -> None:
    # Intention.findEventForFailure: a failure in the -!h plan looks for a failure plan below
    # the goal h that failed; -!g handles it and g's caller (the initial goal) is done.
    write(
        tmp_path,
        "ff.asl",
        """!g.
+!g <- !h; .print(not_after_h).
+!h <- .fail.
-!h <- .print(handling_h); .fail.
-!g <- .print(handling_g).
""",
    )
    r = agentbox("ff.asl", "--max-cycles", "100", cwd=tmp_path)
    assert (r.returncode, of("ff", r.stdout)) == (0, ["handling_h", "handling_g"])


def test_failure_inside_a_failure_plan_above_sub_goals(tmp_path: Path) -> None:
    # Jason: the failure of -!h looks below +!h: +!g has no -!g plan, so the intention is
    # dropped (exit 1) after one "handling".
    write(
        tmp_path,
        "ff.asl",
        """!g.
+!g <- !h.
+!h <- !k.
+!k <- .fail.
-!h <- .print(handling); .fail.
""",
    )
    r = agentbox("ff.asl", "--max-cycles", "100", cwd=tmp_path)
    assert (r.returncode, of("ff", r.stdout)) == (1, ["handling"])


def test_unhandled_failure_exits_1_and_reports_on_stderr(tmp_path: Path) -> None:
    # No -!g plan: the intention is dropped (Jason: "No failure event was generated"); the other
    # intention goes on to its end. !a and !b are selected in cycles 1 and 2, then round robin.
    write(
        tmp_path,
        "bad.asl",
        """!a. !b.
+!a <- .print(a1); .fail; .print(a_never).
+!b <- .print(b1); .print(b2); .print(b3).
""",
    )
    r = agentbox("bad.asl", cwd=tmp_path)
    assert r.returncode == 1
    assert of("bad", r.stdout) == ["a1", "b1", "b2", "b3"]
    err = lines(r.stderr)
    assert len(err) == 1, r.stderr
    assert err[0].startswith("[bad] ") and "+!a" in err[0] and ".fail" in err[0]
    assert_clean(r)


def test_goal_without_any_plan_is_an_unhandled_failure(tmp_path: Path) -> None:
    write(tmp_path, "noplan.asl", "!g.\n")
    r = agentbox("noplan.asl", cwd=tmp_path)
    assert r.returncode == 1
    assert r.stdout == ""
    assert "no relevant plan" in r.stderr and "+!g" in r.stderr
    assert_clean(r)


def test_named_agents_from_one_file(tmp_path: Path) -> None:
    write(tmp_path, "hi.asl", "!hi.\n+!hi <- .my_name(N); .print(N).\n")
    r = agentbox("x=hi.asl", "y=hi.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("x", r.stdout) == ["x"] and of("y", r.stdout) == ["y"]


# ---- several agents -------------------------------------------------------------------------------

BOB = """!start.
+!start
   <- .print("telling");
      .send(alice, tell, price(apple, 3));
      .send(alice, achieve, greet(bob));
      .send(alice, askOne, price(pear, P), A);
      .print("answer: ", A);
      .send(alice, askOne, price(pear, Q), price(_, V));
      .print("pear costs ", V);
      .send(alice, askOne, price(kiwi, K), Kiwi);
      .print("kiwi: ", Kiwi).
"""

ALICE = """price(pear, 5).
+price(F, P)[source(S)] : S \\== self <- .print(S, " says ", F, " costs ", P).
+!greet(W)[source(S)] <- .print("hello ", W, " (asked by ", S, ")").
"""


@pytest.mark.parametrize("order", [("bob.asl", "alice.asl"), ("alice.asl", "bob.asl")])
def test_two_agents_tell_achieve_and_ask(tmp_path: Path, order: tuple[str, str]) -> None:
    # alice's initial belief price(pear,5)[source(self)] makes an external event whose plan is
    # not applicable (S == self): it is discarded. Bob's messages reach alice in order, one per
    # cycle (ProcMsg): tell adds price(apple,3)[source(bob)] (event +price, plan prints), achieve
    # posts +!greet(bob)[source(bob)], askOne is answered by tell price(pear,5); the answer
    # resumes bob's intention with the fourth argument unified with the content annotated
    # source(alice). An askOne nobody can answer gets untell, i.e. false. Alice prints before
    # she answers, so bob's answer lines come after hers.
    write(tmp_path, "bob.asl", BOB)
    write(tmp_path, "alice.asl", ALICE)
    r = agentbox(*order, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("bob", r.stdout) == [
        "telling",
        "answer: price(pear,5)[source(alice)]",
        "pear costs 5",
        "kiwi: false",
    ]
    assert of("alice", r.stdout) == ["bob says apple costs 3", "hello bob (asked by bob)"]
    out = lines(r.stdout)
    assert out.index("[bob] telling") < out.index("[alice] bob says apple costs 3")
    assert out.index("[alice] hello bob (asked by bob)") < out.index(
        "[bob] answer: price(pear,5)[source(alice)]"
    )


def test_ask_one_with_an_anonymous_variable(tmp_path: Path) -> None:
    write(
        tmp_path,
        "bob.asl",
        "!s.\n+!s <- .send(alice, askOne, price(pear, _), A); .print(A).\n",
    )
    write(tmp_path, "alice.asl", "price(pear, 5).\n")
    r = agentbox("bob.asl", "alice.asl", cwd=tmp_path)
    assert of("bob", r.stdout) == ["price(pear,5)[source(alice)]"]


def test_ask_with_a_timeout_gets_the_answer(tmp_path: Path) -> None:
    write(tmp_path, "a.asl", "!w.\n+!w <- .send(b, askOne, v(X), A, 5000); .print(A).\n")
    write(tmp_path, "b.asl", "v(1).\n")
    r = agentbox("a.asl", "b.asl", cwd=tmp_path)
    assert (r.returncode, of("a", r.stdout)) == (0, ["v(1)[source(b)]"])


def test_asynchronous_ask_answer_is_a_tell(tmp_path: Path) -> None:
    write(
        tmp_path,
        "bob.asl",
        """!s.
+!s <- .send(alice, askOne, v(X)).
+v(X)[source(A)] <- .print("got ", X, " from ", A).
""",
    )
    write(tmp_path, "alice.asl", "v(1).\n")
    r = agentbox("bob.asl", "alice.asl", cwd=tmp_path)
    assert (r.returncode, of("bob", r.stdout)) == (0, ["got 1 from alice"])


def test_send_to_an_unknown_agent_fails_the_goal(tmp_path: Path) -> None:
    write(
        tmp_path,
        "a.asl",
        """!g.
+!g <- .send(zed, tell, hi); .print(after).
-!g[error(E)] <- .print(E).
""",
    )
    r = agentbox("a.asl", cwd=tmp_path)
    assert of("a", r.stdout) == ["receiver_not_found"]


def test_messages_arrive_in_order_and_broadcast_reaches_everyone_else(tmp_path: Path) -> None:
    # The mailbox is a queue and ProcMsg takes one message per cycle: ann gets n(1), n(2), n(3)
    # in that order, then the untell removes n(2)[source(boss)] (event -n(2)).
    write(
        tmp_path,
        "boss.asl",
        """!start.
+!start <- .broadcast(tell, shift(night)); .send(ann, tell, n(1)); .send(ann, tell, n(2));
           .send(ann, tell, n(3)); .send(ann, untell, n(2)).
""",
    )
    listener = """+shift(S)[source(B)] <- .print("shift ", S, " from ", B).
+n(X) <- .print("got ", X).
-n(X)[source(S)] <- .print("lost ", X, " from ", S).
"""
    write(tmp_path, "ann.asl", listener)
    write(tmp_path, "cat.asl", listener)
    r = agentbox("boss.asl", "ann.asl", "cat.asl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("ann", r.stdout) == [
        "shift night from boss",
        "got 1",
        "got 2",
        "got 3",
        "lost 2 from boss",
    ]
    assert of("cat", r.stdout) == ["shift night from boss"]
    assert of("boss", r.stdout) == []


def test_mas2j_project(tmp_path: Path) -> None:
    # agents with #3 are named worker1..worker3; beliefs= and goals= add initial beliefs and
    # goals; sources are looked up in aslSourcePath. Each worker reports to the boss by tell.
    write(
        tmp_path,
        "market.mas2j",
        """/* a small project */
MAS market {
    infrastructure: Centralised
    agents:
        boss [beliefs="team(3)", goals="open"];
        worker helper.asl [beliefs="boss(boss), shift(night)"] #3;
    aslSourcePath: "src";
}
""",
    )
    write(
        tmp_path,
        "src/boss.asl",
        """+!open : team(N) <- .print("opening with a team of ", N).
+ready(W)[source(W)] <- .print(W, " is ready").
""",
    )
    write(
        tmp_path,
        "src/helper.asl",
        """!hello.
+!hello : boss(B) & shift(S) <- .my_name(Me); .print(Me, " on the ", S, " shift"); .send(B, tell, ready(Me)).
""",
    )
    r = agentbox("market.mas2j", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    for k in (1, 2, 3):
        assert of(f"worker{k}", r.stdout) == [f"worker{k} on the night shift"]
    boss = of("boss", r.stdout)
    assert boss[0] == "opening with a team of 3"
    assert sorted(boss[1:]) == ["worker1 is ready", "worker2 is ready", "worker3 is ready"]
    assert len(lines(r.stdout)) == 7


def test_mas2j_with_a_java_environment_needs_env(tmp_path: Path) -> None:
    write(
        tmp_path,
        "p.mas2j",
        'MAS p {\n  environment: RoomEnv(3, "x")\n  agents: mover;\n}\n',
    )
    write(
        tmp_path,
        "mover.asl",
        "!go.\n+!go <- open(door); .print(opened).\n-!go <- .print(failed).\n",
    )
    r = agentbox("p.mas2j", cwd=tmp_path, via="entry")  # -m: see VIA
    assert r.returncode == 2
    assert "RoomEnv" in r.stderr and "--env" in r.stderr and len(lines(r.stderr)) == 1
    assert_clean(r)
    r = agentbox("p.mas2j", "--env", "accept", cwd=tmp_path)
    assert (r.returncode, of("mover", r.stdout)) == (0, ["opened"])
    r = agentbox("p.mas2j", "--env", "none", cwd=tmp_path)
    assert (r.returncode, of("mover", r.stdout)) == (0, ["failed"])


@VIA
def test_mas2j_java_environment_without_env_is_bad_input(tmp_path: Path, via: str) -> None:
    write(tmp_path, "p.mas2j", "MAS p {\n  environment: RoomEnv\n  agents: mover;\n}\n")
    write(tmp_path, "mover.asl", "!go.\n")
    r = agentbox("p.mas2j", cwd=tmp_path, via=via)
    assert (r.returncode, len(lines(r.stderr))) == (2, 1)


# ---- environments and actions ---------------------------------------------------------------------

MOVER = """!go.
+!go <- move(up); .print(moved); pick; .print(done).
-!go[error(E)] <- .print("go failed: ", E).
"""


def test_actions_with_accept_and_none(tmp_path: Path) -> None:
    # An action suspends its intention until its result comes back (ProcAct at a later cycle);
    # with none there is no environment and every action fails: -!go with error(action_failed).
    write(tmp_path, "mover.asl", MOVER)
    r = agentbox("mover.asl", "--env", "accept", cwd=tmp_path)
    assert (r.returncode, r.stdout, r.stderr) == (0, "[mover] moved\n[mover] done\n", "")
    r = agentbox("mover.asl", "--env", "none", cwd=tmp_path)
    assert (r.returncode, r.stdout, r.stderr) == (0, "[mover] go failed: action_failed\n", "")
    r = agentbox("mover.asl", cwd=tmp_path)  # the default is none
    assert r.stdout == "[mover] go failed: action_failed\n"


def test_log_actions(tmp_path: Path) -> None:
    write(tmp_path, "mover.asl", MOVER)
    r = agentbox("mover.asl", "--env", "accept", "--log-actions", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert lines(r.stdout) == [
        "[mover] ACTION: move(up)",
        "[mover] moved",
        "[mover] ACTION: pick",
        "[mover] done",
    ]
    r = agentbox("mover.asl", "--env", "none", "--log-actions", cwd=tmp_path)
    assert lines(r.stdout) == ["[mover] ACTION: move(up)", "[mover] go failed: action_failed"]


COUNTER_ENV = """
from agentbox.runtime import Environment, percept


class Counter(Environment):
    def __init__(self):
        self.n = 0

    def percepts(self, agent):
        return [percept(f"count({self.n})")]

    def execute(self, agent, action):
        if action.functor == "inc":
            self.n += 1
            return True
        return False

    def finished(self):
        return True
"""


def test_python_environment_percepts_and_actions(tmp_path: Path) -> None:
    # The environment executes inc, and the agent perceives count(N+1) (BUF) in the cycle in
    # which it learns the action succeeded, so the context of the next !go sees the new count.
    write(tmp_path, "counter_env.py", COUNTER_ENV)
    write(
        tmp_path,
        "c.asl",
        """!go.
+!go : count(N) & N < 3 <- inc; !go.
+!go : count(N) <- .print("count is ", N); jump.
-!go[error(E)] <- .print(E).
""",
    )
    r = agentbox("c.asl", "--env", "counter_env.py:Counter", "--log-actions", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert lines(r.stdout) == [
        "[c] ACTION: inc",
        "[c] ACTION: inc",
        "[c] ACTION: inc",
        "[c] count is 3",
        "[c] ACTION: jump",
        "[c] action_failed",
    ]
    # the same module named as module:Class
    r = subprocess.run(
        [sys.executable, "-m", "agentbox.cli", "run", "c.asl", "--env", "counter_env:Counter"],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
        env={**os.environ, "PYTHONPATH": str(tmp_path)},
    )
    assert (r.returncode, of("c", r.stdout)) == (0, ["count is 3", "action_failed"]), r.stderr


def test_async_environment_from_the_command_line(tmp_path: Path) -> None:
    write(tmp_path, "counter_env.py", COUNTER_ENV)
    write(
        tmp_path,
        "c2.asl",
        """!go.
+!go : count(N) & N < 3 <- inc; !wait_for(N + 1); !go.
+!go : count(N) <- .print("count is ", N).
+!wait_for(M) : count(M).
+!wait_for(M) <- !wait_for(M).
""",
    )
    r = agentbox("c2.asl", "--env", "counter_env.py:Counter", "--async", cwd=tmp_path)
    assert (r.returncode, r.stdout) == (0, "[c2] count is 3\n"), r.stderr


# ---- time ---------------------------------------------------------------------------------------

WAITS = """!start.
+!start <- !!w(300); !!w(100); !!w(250); .print(started).
+!w(T) <- .wait(T); .print(T, " waited ", T); .wait(T); .print(T, " waited ", 2 * T).
"""

WAIT_ORDER = [
    "started",
    "100 waited 100",
    "100 waited 200",
    "250 waited 250",
    "300 waited 300",
    "250 waited 500",
    "300 waited 600",
]


def test_wait_wakes_intentions_in_deadline_order_reproducibly(tmp_path: Path) -> None:
    # The three intentions start waiting a few cycles apart; each wakes when its time is up
    # and goes to the back of the queue. Deadlines are about 100, 200, 250, 300, 500, 600 ms.
    write(tmp_path, "w.asl", WAITS)
    first = agentbox("w.asl", cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    assert of("w", first.stdout) == WAIT_ORDER
    again = agentbox("w.asl", cwd=tmp_path)
    assert again.stdout == first.stdout


def test_logical_clock_does_not_sleep(tmp_path: Path) -> None:
    write(tmp_path, "long.asl", "!g.\n+!g <- .wait(30000); .print(a); .wait(30000); .print(b).\n")
    start = time.monotonic()
    r = agentbox("long.asl", cwd=tmp_path)
    assert (r.returncode, of("long", r.stdout)) == (0, ["a", "b"])
    assert time.monotonic() - start < 30  # a minute of logical time, nowhere near in wall time


def test_realtime_wait_takes_wall_time_in_deadline_order(tmp_path: Path) -> None:
    write(tmp_path, "w.asl", WAITS)
    start = time.monotonic()
    r = agentbox("w.asl", "--realtime", cwd=tmp_path)
    elapsed = time.monotonic() - start
    assert of("w", r.stdout) == WAIT_ORDER
    assert elapsed >= 0.6


def test_wait_for_a_time_orders_a_giver_and_a_taker(tmp_path: Path) -> None:
    write(
        tmp_path,
        "g.asl",
        """!taker. !giver.
+!taker <- .wait(200); .print("taker checks"); ?gift(G); .print("got ", G).
+!giver <- .wait(100); +gift(book); .print("gave book").
""",
    )
    r = agentbox("g.asl", cwd=tmp_path)
    assert (r.returncode, of("g", r.stdout)) == (0, ["gave book", "taker checks", "got book"])


def test_wait_for_an_event(tmp_path: Path) -> None:
    write(
        tmp_path,
        "we.asl",
        """!waiter. !giver.
+!waiter <- .wait({+go}); .print("waiter resumed").
+!giver <- .wait(50); .print("giving go"); +go.
""",
    )
    r = agentbox("we.asl", cwd=tmp_path)
    assert (r.returncode, of("we", r.stdout)) == (0, ["giving go", "waiter resumed"])


def test_wait_for_a_condition(tmp_path: Path) -> None:
    # .wait(b(X) & X > 1) resumes when the formula holds, with its bindings: b(1) does not
    # satisfy it, b(5) does.
    write(
        tmp_path,
        "wc.asl",
        """!g. !h.
+!g <- .wait(b(X) & X > 1); .print("got ", X).
+!h <- +b(1); .wait(20); -b(1); +b(5).
""",
    )
    r = agentbox("wc.asl", cwd=tmp_path)
    assert (r.returncode, of("wc", r.stdout)) == (0, ["got 5"])


def test_wait_timeout_fails_the_goal(tmp_path: Path) -> None:
    write(
        tmp_path,
        "wt.asl",
        "!g.\n+!g <- .wait(never_true, 100); .print(not_here).\n-!g[error(E)] <- .print(E).\n",
    )
    r = agentbox("wt.asl", cwd=tmp_path)
    assert of("wt", r.stdout) == ["wait_timeout"]


def test_wait_with_elapsed_time(tmp_path: Path) -> None:
    write(
        tmp_path,
        "wt2.asl",
        "!g.\n+!g <- .wait(never_true, 100, T); if (T >= 100) { .print(ok) }.\n",
    )
    r = agentbox("wt2.asl", cwd=tmp_path)
    assert (r.returncode, of("wt2", r.stdout)) == (0, ["ok"])


def test_stop_mas_ends_the_run(tmp_path: Path) -> None:
    # cycle 1 a1; 2 a's .wait(10); 3 b1; 4 b's .wait(1000); at 10 ms a2, then .stopMAS.
    write(
        tmp_path,
        "stop.asl",
        """!a. !b.
+!a <- .print(a1); .wait(10); .print(a2); .stopMAS; .print(never).
+!b <- .print(b1); .wait(1000); .print(b_never).
""",
    )
    r = agentbox("stop.asl", cwd=tmp_path)
    assert (r.returncode, of("stop", r.stdout), r.stderr) == (0, ["a1", "b1", "a2"], "")


def test_max_cycles_stops_a_runaway_agent(tmp_path: Path) -> None:
    # Each recursion takes two cycles: one selects +!loop(N) and runs .print (the plan's first
    # formula runs in the cycle its event is selected), the next runs !loop(N+1).
    write(tmp_path, "loop.asl", "!loop(0).\n+!loop(N) <- .print(N); !loop(N + 1).\n")
    r = agentbox("loop.asl", "--max-cycles", "10", cwd=tmp_path)
    assert (r.returncode, of("loop", r.stdout)) == (0, ["0", "1", "2", "3", "4"])
    r = agentbox("loop.asl", "--max-cycles", "0", cwd=tmp_path)
    assert (r.returncode, r.stdout) == (0, "")


# ---- what a run tells -------------------------------------------------------------------------


def test_verbose_names_selection_and_each_cycle(tmp_path: Path) -> None:
    write(tmp_path, "v.asl", "!g.\n+!g <- .print(one); !h.\n+!h <- .print(two).\n")
    r = agentbox("v.asl", "--verbose", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert of("v", r.stdout) == ["one", "two"]
    err = lines(r.stderr)
    assert err[0] == "[v] selection: jason"
    assert err[1].startswith("[v] cycle 1; event +!g[source(self)]; plan ")
    assert "(v.asl:2)" in err[1] and "; intention " in err[1]
    assert err[2].startswith("[v] cycle 2; intention ")
    assert (
        err[3].startswith("[v] cycle 3; event +!h[source(self)]; plan ") and "(v.asl:3)" in err[3]
    )
    assert err[-1] == "agentbox: run ended (idle) after 3 rounds, 3 reasoning cycles"
    r = agentbox("v.asl", "-v", "--selection", "priority", cwd=tmp_path)
    assert lines(r.stderr)[0] == "[v] selection: priority"
    r = agentbox("v.asl", "-v", "--env", "accept", cwd=tmp_path)
    assert r.returncode == 0


def test_verbose_lists_actions(tmp_path: Path) -> None:
    write(tmp_path, "mover.asl", MOVER)
    r = agentbox("mover.asl", "-v", "--env", "accept", cwd=tmp_path)
    assert any(line.endswith("actions move(up)") for line in lines(r.stderr)), r.stderr


STEP_FIELDS = {
    "index",
    "agent",
    "cycle",
    "environment",
    "percepts_added",
    "percepts_removed",
    "messages_received",
    "feedback",
    "rules",
    "event",
    "category",
    "plan",
    "intention",
    "formula",
    "actions",
    "beliefs_added",
    "beliefs_removed",
    "messages_sent",
    "outputs",
    "failures",
    "mind",
}


def test_trace_file(tmp_path: Path) -> None:
    write(tmp_path, "mover.asl", MOVER)
    r = agentbox("mover.asl", "--env", "accept", "--trace", "out.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "out.json").read_text())
    assert {
        k: doc[k]
        for k in ("format", "version", "kind", "target", "scenario", "agents", "loop_start")
    } == {
        "format": "agentbox-trace",
        "version": 1,
        "kind": "run",
        "target": "mover.asl",
        "scenario": None,
        "agents": ["mover"],
        "loop_start": None,
    }
    steps = doc["steps"]
    for n, step in enumerate(steps):
        assert set(step) == STEP_FIELDS
        assert (step["index"], step["agent"], step["cycle"]) == (n, "mover", n + 1)
        assert set(step["mind"]) == {"beliefs", "events", "intentions", "clock"}
    first = steps[0]
    assert first["event"] == "+!go[source(self)]"
    assert first["plan"] == {"label": first["plan"]["label"], "location": "mover.asl:2"}
    assert first["formula"] == "move(up)" and first["actions"] == ["move(up)"]
    assert first["rules"][:1] == ["SelEv"] and "ExecInt" in first["rules"]
    assert first["mind"]["intentions"][0]["stack"][0]["trigger"] == "+!go[source(self)]"
    second = steps[1]
    assert second["feedback"] == [{"action": second["feedback"][0]["action"], "ok": True}]
    assert "ProcAct" in second["rules"] and second["outputs"] == ["moved"]
    assert [s["outputs"] for s in steps if s["outputs"]] == [["moved"], ["done"]]


def test_trace_of_a_failure_and_of_messages(tmp_path: Path) -> None:
    write(tmp_path, "a.asl", "!g.\n+!g <- .send(b, tell, hi); .fail.\n")
    write(tmp_path, "b.asl", "+hi[source(S)] <- .print(hi, S).\n")
    r = agentbox("a.asl", "b.asl", "--trace", "t.json", cwd=tmp_path)
    assert r.returncode == 1
    doc = json.loads((tmp_path / "t.json").read_text())
    assert doc["agents"] == ["a", "b"]
    sent = [m for s in doc["steps"] for m in s["messages_sent"]]
    assert len(sent) == 1
    assert {k: sent[0][k] for k in ("to", "performative", "content")} == {
        "to": "b",
        "performative": "tell",
        "content": "hi",
    }
    failures = [f for s in doc["steps"] for f in s["failures"]]
    assert len(failures) == 1
    f = failures[0]
    assert (f["error"], f["goal"], f["dropped"]) == ("ia_failed", "+!g[source(self)]", True)
    assert f["location"] == "a.asl:2"
    added = [b for s in doc["steps"] if s["agent"] == "b" for b in s["beliefs_added"]]
    assert added == ["hi[source(a)]"]


# ---- bad input ------------------------------------------------------------------------------------


def assert_bad_input(r: subprocess.CompletedProcess[str], *words: str) -> None:
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert r.stdout == ""
    assert_clean(r)
    for w in words:
        assert w in r.stderr, r.stderr


@VIA
def test_missing_file(tmp_path: Path, via: str) -> None:
    r = agentbox("nope.asl", cwd=tmp_path, via=via)
    assert_bad_input(r, "nope.asl")
    assert lines(r.stderr) == ["agentbox: nope.asl: no such file"]
    assert_bad_input(agentbox("nope.mas2j", cwd=tmp_path, via=via), "nope.mas2j")


def test_syntax_error_is_located(tmp_path: Path) -> None:
    write(tmp_path, "syn.asl", "!g.\n+!g <- .print(x) .print(y).\n")
    r = agentbox("syn.asl", cwd=tmp_path)
    assert_bad_input(r)
    err = lines(r.stderr)
    assert err[0].startswith("syn.asl:2:18: unexpected '.print'")
    assert err[-1].strip() == "^"


def test_syntax_error_in_a_mas2j_agent(tmp_path: Path) -> None:
    write(tmp_path, "m.mas2j", "MAS m {\n  agents: a;\n}\n")
    write(tmp_path, "a.asl", "+!g <- .\n")
    assert_bad_input(agentbox("m.mas2j", cwd=tmp_path), "a.asl:1:")


@VIA
def test_bad_mas2j(tmp_path: Path, via: str) -> None:
    write(tmp_path, "m.mas2j", "agents: a;\n")
    r = agentbox("m.mas2j", cwd=tmp_path, via=via)
    assert_bad_input(r, "m.mas2j:1:")
    assert len(lines(r.stderr)) == 1
    write(tmp_path, "ghost.mas2j", "MAS g {\n  agents: ghost;\n}\n")
    assert_bad_input(agentbox("ghost.mas2j", cwd=tmp_path, via=via), "ghost")


@VIA
def test_unknown_environment(tmp_path: Path, via: str) -> None:
    write(tmp_path, "mover.asl", MOVER)
    write(tmp_path, "envs.py", "class NotAnEnvironment:\n    pass\n")
    cases = {
        "nosuch": "unknown environment 'nosuch'",
        "envs.py:Nope": "no class 'Nope'",
        "missing.py:Boom": "environment file not found: missing.py",
        "nosuchmodule_xyz:Env": "nosuchmodule_xyz",
        "envs.py:NotAnEnvironment": "not an environment",
    }
    for spec, words in cases.items():
        r = agentbox("mover.asl", "--env", spec, cwd=tmp_path, via=via)
        assert_bad_input(r, words)
        assert len(lines(r.stderr)) == 1


@VIA
def test_environment_that_cannot_load_or_start(tmp_path: Path, via: str) -> None:
    write(tmp_path, "mover.asl", MOVER)
    write(tmp_path, "broken.py", "import nonexistent_module_xyz\n")
    write(
        tmp_path,
        "envs.py",
        "from agentbox.runtime import Environment\n\n\nclass BadInit(Environment):\n"
        "    def __init__(self):\n        raise ValueError('no config')\n",
    )
    assert_bad_input(
        agentbox("mover.asl", "--env", "broken.py:X", cwd=tmp_path, via=via),
        "nonexistent_module_xyz",
    )
    assert_bad_input(
        agentbox("mover.asl", "--env", "envs.py:BadInit", cwd=tmp_path, via=via), "no config"
    )


FAILING_ENV = """
from agentbox.runtime import Environment


class Boom(Environment):
    def execute(self, agent, action):
        raise RuntimeError("the motor is on fire")


class BlindSpot(Environment):
    def percepts(self, agent):
        raise KeyError(agent)
"""


@pytest.mark.parametrize("asynchronous", [False, True])
def test_environment_that_raises_while_running(tmp_path: Path, asynchronous: bool) -> None:
    write(tmp_path, "mover.asl", MOVER)
    write(tmp_path, "envs.py", FAILING_ENV)
    extra = ["--async"] if asynchronous else []
    r = agentbox("mover.asl", "--env", "envs.py:Boom", *extra, cwd=tmp_path)
    assert r.returncode == 1
    assert_clean(r)
    err = lines(r.stderr)
    assert len(err) == 1 and err[0].startswith("agentbox: ")
    assert "RuntimeError: the motor is on fire" in err[0]
    r = agentbox("mover.asl", "--env", "envs.py:BlindSpot", *extra, cwd=tmp_path)
    assert r.returncode == 1
    assert_clean(r)
    assert "KeyError" in r.stderr and len(lines(r.stderr)) == 1


def test_bad_options(tmp_path: Path) -> None:
    write(tmp_path, "mover.asl", MOVER)
    for args, word in (
        (["mover.asl", "--bogus"], "--bogus"),
        (["mover.asl", "--max-cycles", "-1"], "--max-cycles"),
        (["mover.asl", "--max-cycles", "many"], "--max-cycles"),
        (["mover.asl", "--selection", "fancy"], "--selection"),
        ([], "TARGETS"),
    ):
        r = agentbox(*args, cwd=tmp_path)
        assert_bad_input(r, word)


@VIA
def test_bad_targets(tmp_path: Path, via: str) -> None:
    write(tmp_path, "a.asl", "!g.\n+!g <- .print(a).\n")
    write(tmp_path, "m.mas2j", "MAS m {\n  agents: a;\n}\n")
    (tmp_path / "folder").mkdir()
    assert_bad_input(agentbox("a.asl", "a.asl", cwd=tmp_path, via=via), "two agents are called a")
    assert_bad_input(agentbox("folder", cwd=tmp_path, via=via), "folder")
    assert_bad_input(agentbox("a.asl", "m.mas2j", cwd=tmp_path, via=via), ".mas2j")
    assert_bad_input(agentbox("a.asl", "--scenario", "x", cwd=tmp_path, via=via), "--scenario")


def test_trace_into_a_missing_folder_is_bad_input(tmp_path: Path) -> None:
    write(tmp_path, "hello.asl", '!start.\n+!start <- .print("hello world.").\n')
    r = agentbox("hello.asl", "--trace", "no/such/folder/t.json", cwd=tmp_path, via="entry")
    assert_bad_input(r, "no/such/folder")


def test_internal_action_in_a_context(tmp_path: Path) -> None:
    write(tmp_path, "me.asl", "!hi.\n+!hi : .my_name(Me) <- .print(Me).\n")
    r = agentbox("me.asl", cwd=tmp_path)
    assert (r.returncode, r.stdout) == (0, "[me] me\n")


GRID_MODEL = Path(__file__).resolve().parents[2] / "models" / "grid"


def test_bad_scenario_files_are_bad_input(tmp_path: Path) -> None:
    good = (GRID_MODEL / "scenarios" / "mission.toml").read_text()
    for name, text, word in (
        ("not_toml.toml", "[grid\n", "not_toml.toml"),
        ("no_rows.toml", good.replace("rows", "lines", 1), "missing [grid] rows"),
        ("int_cells.toml", good.replace('obstacles = ["j"]', "obstacles = 3"), "must be a list"),
        ("bad_cell.toml", good.replace('obstacles = ["j"]', "obstacles = ['z9']"), "cell z9"),
        ("bad_battery.toml", good.replace("low = 3", "low = 'x'"), "wrong type"),
    ):
        write(tmp_path, name, text)
        r = agentbox(str(GRID_MODEL), "--scenario", str(tmp_path / name), cwd=tmp_path)
        assert_bad_input(r, word)
        assert len(lines(r.stderr)) == 1, r.stderr
