"""The synchronous runner: rounds, environments, messages, how runs end, what they report."""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any

import pytest

from agentbox.lang.ast import Struct
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.printer import format_term
from agentbox.runtime import (
    AcceptEnvironment,
    Agent,
    Environment,
    NoEnvironment,
    Runner,
    RunOptions,
    RunResult,
    percept,
)
from agentbox.runtime.environment import EnvironmentError, load_environment
from agentbox.semantics.step import Transition


def run(
    agents: Sequence[Agent], env: Any = None, **options: Any
) -> tuple[RunResult, list[str], list[str]]:
    out, err = io.StringIO(), io.StringIO()
    result = Runner(agents, env, RunOptions(**options), out, err).run()
    return result, out.getvalue().splitlines(), err.getvalue().splitlines()


class Logger(Environment):
    """Records every call; count(N) is perceived, inc increments it, anything else fails."""

    def __init__(self) -> None:
        self.n = 0
        self.log: list[tuple[Any, ...]] = []

    def reset(self, seed: int | None = None) -> None:
        self.log.append(("reset", seed))

    def percepts(self, agent: str) -> Sequence[Struct]:
        self.log.append(("percepts", agent))
        return [percept(f"count({self.n})")]

    def execute(self, agent: str, action: Struct) -> bool:
        self.log.append(("execute", agent, format_term(action)))
        if action.functor == "inc":
            self.n += 1
            return True
        return False

    def update(self) -> None:
        self.log.append(("update",))

    def finished(self) -> bool:
        return True


def test_a_round_updates_then_each_agent_perceives_reasons_and_acts() -> None:
    env = Logger()
    a = Agent.from_source("!go. +!go <- inc; .print(done).", "a")
    b = Agent.from_source("!go. +!go <- .print(b).", "b")
    result, out, err = run([a, b], env, seed=7)
    assert (result.reason, result.failed, err) == ("idle", False, [])
    assert out == ["[b] b", "[a] done"]
    assert env.log[:6] == [
        ("reset", 7),
        ("update",),
        ("percepts", "a"),
        ("execute", "a", "inc"),  # a's action, executed at once after its cycle
        ("percepts", "b"),
        ("update",),
    ]
    assert result.rounds == 2


def test_actions_see_their_effects_in_the_next_percepts() -> None:
    # The result of inc and the percept count(N+1) reach the agent in the same cycle, so the
    # context of the next !go sees the new count (as in Jason, where sense precedes ProcAct).
    env = Logger()
    agent = Agent.from_source(
        """!go.
        +!go : count(N) & N < 3 <- inc; !go.
        +!go : count(N) <- .print("count is ", N); jump.
        -!go[error(E)] <- .print(E).""",
        "c",
    )
    result, out, _ = run([agent], env, log_actions=True)
    assert out == [
        "[c] ACTION: inc",
        "[c] ACTION: inc",
        "[c] ACTION: inc",
        "[c] count is 3",
        "[c] ACTION: jump",
        "[c] action_failed",
    ]
    assert result.reason == "idle"


class Light(Environment):
    """light(on) is perceived in rounds 3 to 5 only."""

    def __init__(self) -> None:
        self.round = 0

    def update(self) -> None:
        self.round += 1

    def percepts(self, agent: str) -> Sequence[Struct]:
        return [percept("light(on)")] if 3 <= self.round <= 5 else []

    def finished(self) -> bool:
        return self.round >= 8


def test_percepts_gained_and_lost_are_events() -> None:
    agent = Agent.from_source(
        """+light(S)[source(percept)] <- .print("light ", S).
        -light(S) <- .print("dark again").""",
        "eye",
    )
    # the round (the environment's count), not the agent's cycles: an agent asleep with
    # unchanged percepts is not given a cycle (see test_sleeping_agents_are_not_cycled)
    seen: list[tuple[int, list[str]]] = []
    light = Light()
    runner = Runner([agent], light, RunOptions(), io.StringIO(), io.StringIO())
    runner.observers.append(lambda a, t: seen.append((light.round, list(t.outputs))))
    result = runner.run()
    assert result.reason == "idle"
    assert [(c, o) for c, o in seen if o] == [(3, ["light on"]), (6, ["dark again"])]
    assert not agent.believes("light(on)")
    assert agent.cycles == 2  # the two rounds the light changed: nothing else to do


def test_no_environment_keeps_beliefs_and_skips_idle_agents() -> None:
    agent = Agent.from_source("!g. +!g <- +b; .print(ok).", "a")
    result, out, _ = run([agent], NoEnvironment())
    assert (result.reason, out) == ("idle", ["[a] ok"])
    assert agent.believes("b")  # no environment: nothing takes its beliefs away
    assert Runner([agent]).env.__class__ is NoEnvironment  # the default


def test_a_message_goes_straight_into_the_receivers_mailbox() -> None:
    """As Jason's local architecture (LocalAgArch.sendMsg): an agent later in the round reads
    a message in that round's cycle; one earlier (or the sender itself) in the next round."""
    a = Agent.from_source("!g. +!g <- .send(b, tell, hi); .print(sent).", "a")
    b = Agent.from_source("+hi[source(S)] <- .print(hi, from, S); .send(a, tell, ho).", "b")
    cycles: list[tuple[str, int, tuple[str, ...]]] = []
    runner = Runner([a, b], None, RunOptions(), io.StringIO(), io.StringIO())
    runner.observers.append(lambda ag, t: cycles.append((ag.name, ag.cycles, t.outputs)))
    runner.run()
    # round 1: a sends, and b reads the message: its +hi plan runs in the same cycle (ProcMsg,
    # then SelEv of +hi, then ExecInt); round 2: a prints, b answers; a reads it in round 3
    assert [c for c in cycles if c[2]] == [("b", 1, ("hifroma",)), ("a", 2, ("sent",))]
    assert a.believes("ho[source(b)]") and len([c for c in cycles if c[0] == "a"]) == 3


def test_send_to_an_unknown_agent_fails_the_goal() -> None:
    # Jason: sendMsg throws ReceiverNotFoundException, the goal fails (error(receiver_not_found))
    a = Agent.from_source("!g. +!g <- .send(zed, tell, hi); .print(sent).", "a")
    result, out, err = run([a])
    assert out == []
    assert len(err) == 1 and err[0].startswith("[a] Receiver 'zed' does not exist")
    assert "intention dropped" in err[0]
    assert result.failed


def test_one_clock_for_all_agents_waits_wake_in_deadline_order() -> None:
    # the clock jumps only when the whole system waits, to the earliest deadline of any agent:
    # a's message (sent at 100 ms) reaches b before b's wait (200 ms) is over
    a = Agent.from_source("!g. +!g <- .wait(100); .send(b, tell, early).", "a")
    b = Agent.from_source("!g. +!g <- .wait(200); ?early[source(S)]; .print(S).", "b")
    result, out, err = run([a, b])
    assert (result.reason, out, err) == ("idle", ["[b] a"], [])
    assert result.rounds < 20  # the waits cost no rounds


def test_realtime_waits_take_wall_time() -> None:
    import time

    a = Agent.from_source("!g. +!g <- .wait(150); .print(done).", "a")
    start = time.monotonic()
    result, out, _ = run([a], realtime=True)
    assert (result.reason, out) == ("idle", ["[a] done"])
    assert time.monotonic() - start >= 0.15
    assert result.rounds < 50  # slept, not spun


def test_an_error_in_a_context_is_reported_and_the_plan_not_applicable() -> None:
    a = Agent.from_source("!g. +!g : X = math.floor(a) <- .print(X). +!g <- .print(other).", "a")
    result, out, err = run([a])
    assert out == ["[a] other"] and not result.failed
    (line,) = err
    assert line.startswith("[a] math.floor") and "(plan p0 at <a>:1): not applicable to +!g" in line


def test_max_cycles() -> None:
    agent = Agent.from_source("!l(0). +!l(N) <- .print(N); !l(N + 1).", "a")
    result, out, _ = run([agent], max_cycles=6)
    assert (result.reason, result.rounds) == ("max-cycles", 6)
    assert out == ["[a] 0", "[a] 1", "[a] 2"]


def test_stop_mas() -> None:
    a = Agent.from_source("!g. +!g <- .print(a); .stopMAS; .print(never).", "a")
    b = Agent.from_source("!g. +!g <- .print(b1); .print(b2); .print(b3); .print(b4).", "b")
    result, out, _ = run([a, b])
    assert result.reason == "stopMAS" and not result.failed
    assert out == ["[a] a", "[b] b1", "[b] b2"]


def test_unhandled_failures_are_counted() -> None:
    agent = Agent.from_source("!a. !b. +!a <- .fail. +!b <- .fail.", "a")
    result, _, err = run([agent])
    assert (result.reason, result.errors, result.failed) == ("idle", 2, True)
    assert len(err) == 2 and all(line.startswith("[a] ") for line in err)
    assert all("intention dropped" in line for line in err)


def test_waiting_forever_ends_the_run() -> None:
    agent = Agent.from_source("!g. +!g <- .suspend; .print(never).", "a")
    result, out, _ = run([agent])
    assert (result.reason, result.failed, out) == ("waiting", False, [])
    assert result.messages and "waiting" in result.messages[0]


class Broken(Environment):
    def __init__(self, where: str) -> None:
        self.where = where

    def reset(self, seed: int | None = None) -> None:
        if self.where == "reset":
            raise OSError("no robot")

    def update(self) -> None:
        if self.where == "update":
            raise ZeroDivisionError("division by zero")

    def percepts(self, agent: str) -> Sequence[Any]:
        if self.where == "percepts":
            raise KeyError(agent)
        if self.where == "not-ground":
            from agentbox.lang.parser import parse_literal

            return [parse_literal("p(X)")]
        if self.where == "not-a-term":
            return ["p"]
        return []

    def execute(self, agent: str, action: Struct) -> bool:
        raise RuntimeError("motor on fire")


def test_environment_errors_end_the_run_with_a_message() -> None:
    for where, words in (
        ("reset", "reset(None): OSError: no robot"),
        ("update", "update(): ZeroDivisionError"),
        ("percepts", "percepts(a): KeyError"),
        ("execute", "execute(a, move): RuntimeError: motor on fire"),
        ("not-ground", "not a ground literal: p(X)"),  # AgentSpeak text, not a Python repr
        ("not-a-term", "not a ground literal: 'p'"),
    ):
        agent = Agent.from_source("!g. +!g <- move.", "a")
        result, _, _ = run([agent], Broken(where))
        assert (result.reason, result.failed) == ("environment-error", True), where
        (message,) = result.messages
        assert words in message, (where, message)


def test_verbose_and_log_actions_write_to_the_given_streams() -> None:
    agent = Agent.from_source("!g.\n+!g <- move(1); .print(ok).\n", "a")
    _, out, err = run([agent], AcceptEnvironment(), verbose=True, log_actions=True)
    assert out == ["[a] ACTION: move(1)", "[a] ok"]
    assert err[0].startswith("[a] cycle 1; event +!g[source(self)]; plan ")
    assert err[0].endswith("; actions move(1)")
    assert err[1].startswith("[a] cycle 2; intention ")


def test_trace_records_one_step_per_cycle() -> None:
    trace: list[dict[str, Any]] = []
    a = Agent.from_source("!g.\n+!g <- move(1); .print(ok).\n", "a")
    result, _, _ = run([a], Logger(), trace=trace)
    assert [s["index"] for s in trace] == list(range(len(trace)))
    assert [s["cycle"] for s in trace] == list(range(1, len(trace) + 1))
    assert trace[0]["percepts_added"] == ["count(0)[source(percept)]"]
    assert trace[0]["actions"] == ["move(1)"]
    assert trace[1]["feedback"] == [{"action": "0", "ok": False}]
    assert "mind" in trace[0] and trace[0]["mind"]["clock"] == 1
    no_minds: list[dict[str, Any]] = []
    run(
        [Agent.from_source("!g.\n+!g <- move(1).\n", "a")],
        Logger(),
        trace=no_minds,
        trace_minds=False,
    )
    assert no_minds and all("mind" not in s for s in no_minds)
    assert result.reason == "idle"


def test_observers_see_every_cycle() -> None:
    seen: list[Transition] = []
    agent = Agent.from_source("!g. +!g <- .print(a); .print(b).", "a")
    runner = Runner([agent], None, RunOptions(), io.StringIO(), io.StringIO())
    runner.observers.append(lambda ag, t: seen.append(t))
    runner.run()
    assert [t.outputs for t in seen] == [("a",), ("b",)]


def test_load_environment() -> None:
    assert isinstance(load_environment(None), NoEnvironment)
    assert isinstance(load_environment("none"), NoEnvironment)
    assert isinstance(load_environment("accept"), AcceptEnvironment)
    env = load_environment("tests.runtime.test_runner:Broken", ["update"])
    assert isinstance(env, Broken) and env.where == "update"
    for spec in ("bogus", "tests.runtime.test_runner:Nope", "no_such_module_xyz:Env", "x/y.py:Env"):
        with pytest.raises(EnvironmentError) as e:
            load_environment(spec)
        assert "\n" not in str(e.value)
    assert NoEnvironment().execute("a", percept("x")) is False
    assert AcceptEnvironment().execute("a", percept("x")) is True
    default = Environment()
    assert (
        list(default.percepts("a")),
        default.execute("a", percept("x")),
        default.finished(),
    ) == ([], True, False)


def test_percept_helper() -> None:
    assert format_term(percept("pos(1, 2)")) == "pos(1,2)"
    with pytest.raises(ValueError):
        percept("pos(X)")
    with pytest.raises(AgentSpeakSyntaxError):
        percept("1")
