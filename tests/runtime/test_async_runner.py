"""The asynchronous runner: the environment runs in its own thread and publishes snapshots of
the percepts; agents take the latest at each cycle and queue their actions back to it."""

from __future__ import annotations

import io
import threading
import time
from collections.abc import Sequence
from typing import Any

from agentbox.lang.ast import Number, Struct
from agentbox.runtime import Agent, Environment, Runner, RunOptions, RunResult, percept
from agentbox.semantics.step import Transition


def run_async(
    agents: list[Agent], env: Environment, period: float = 0.002, **options: Any
) -> tuple[RunResult, list[str], list[str]]:
    out, err = io.StringIO(), io.StringIO()
    options = {"asynchronous": True, "period": period, **options}
    result = Runner(agents, env, RunOptions(**options), out, err).run()
    return result, out.getvalue().splitlines(), err.getvalue().splitlines()


class Alarm(Environment):
    """Publishes ``alarm`` once it has run ``at`` updates, and is finished ``at`` updates later."""

    def __init__(self, at: int = 20) -> None:
        self.at = at
        self.updates = 0
        self.thread: str | None = None
        self.published_at: float | None = None

    def percepts(self, agent: str) -> Sequence[Struct]:
        self.thread = threading.current_thread().name
        if self.updates >= self.at:
            if self.published_at is None:
                self.published_at = time.monotonic()
            return [percept("alarm")]
        return []

    def update(self) -> None:
        self.updates += 1

    def finished(self) -> bool:
        return self.updates >= 2 * self.at


def test_agent_reacts_to_a_percept_published_while_it_is_busy() -> None:
    # The agent counts without ever waiting; +alarm is an external event, so it becomes a new
    # intention that runs interleaved with the counting one (round robin), and the counting
    # plan's context sees alarm_seen the next time its goal is selected.
    agent = Agent.from_source(
        """
        !count(0).
        +!count(N) : alarm_seen <- .print("stopped at ", N).
        +!count(N) <- !count(N + 1).
        +alarm <- .print(alarm); +alarm_seen.
        """,
        "counter",
    )
    env = Alarm()
    started = time.monotonic()
    result, out, err = run_async([agent], env)
    assert err == []
    assert result.reason == "idle"
    assert env.thread == "environment"  # percepts are computed in the environment's thread
    assert env.published_at is not None and env.published_at > started
    assert out[0] == "[counter] alarm"
    assert len(out) == 2 and out[1].startswith("[counter] stopped at ")
    stopped_at = int(out[1].rsplit(" ", 1)[1])
    assert stopped_at > 0  # it was counting when the alarm came
    assert agent.believes("alarm[source(percept)]")


class Pair(Environment):
    """Publishes a(N) and b(N) with the same N, advancing N at every update."""

    def __init__(self, last: int = 150) -> None:
        self.n = 0
        self.last = last

    def percepts(self, agent: str) -> Sequence[Struct]:
        a = percept(f"a({self.n})")
        time.sleep(0.0001)  # give a torn read every chance to show
        return [a, percept(f"b({self.n})")]

    def update(self) -> None:
        self.n += 1

    def finished(self) -> bool:
        return self.n >= self.last


def _values(agent: Agent, functor: str) -> set[object]:
    return {
        b.args[0].value
        for b in agent.beliefs
        if b.functor == functor and len(b.args) == 1 and isinstance(b.args[0], Number)
    }


def test_percept_snapshots_are_never_torn() -> None:
    # The agent checks, at every iteration of its loop, that a(X) and b(Y) agree; the test
    # checks its beliefs after every cycle too.
    agent = Agent.from_source(
        """
        !watch(0, 0).
        +!watch(K, Bad) : done <- .print("checked ", K, " torn ", Bad).
        +!watch(K, Bad) : a(X) & b(Y) & X \\== Y <- !watch(K + 1, Bad + 1).
        +!watch(K, Bad) : a(X) & b(X) & X >= 149 <- +done; !watch(K + 1, Bad).
        +!watch(K, Bad) <- !watch(K + 1, Bad).
        """,
        "watcher",
    )
    torn: list[tuple[set[object], set[object]]] = []
    seen: set[object] = set()
    cycles = 0

    def check(a: Agent, t: Transition) -> None:
        nonlocal cycles
        cycles += 1
        va, vb = _values(a, "a"), _values(a, "b")
        if va != vb or len(va) != 1:
            torn.append((va, vb))
        seen.update(va)

    out, err = io.StringIO(), io.StringIO()
    runner = Runner([agent], Pair(), RunOptions(asynchronous=True, period=0.001), out, err)
    runner.observers.append(check)
    result = runner.run()
    assert result.reason == "idle"
    assert torn == []
    assert len(seen) > 20  # the snapshot changed many times while the agent ran
    assert cycles > len(seen)
    (line,) = out.getvalue().splitlines()
    assert line.startswith("[watcher] checked ") and line.endswith(" torn 0")


class Counter(Environment):
    def __init__(self) -> None:
        self.n = 0
        self.threads: set[str] = set()

    def percepts(self, agent: str) -> Sequence[Struct]:
        return [percept(f"count({self.n})")]

    def execute(self, agent: str, action: Struct) -> bool:
        self.threads.add(threading.current_thread().name)
        if action.functor == "inc":
            self.n += 1
            return True
        return False

    def finished(self) -> bool:
        return True


def test_actions_are_executed_in_the_environment_thread() -> None:
    agent = Agent.from_source(
        """
        !go.
        +!go : count(N) & N < 3 <- inc; !wait_for(N + 1); !go.
        +!go : count(N) <- .print("count is ", N); jump.
        +!wait_for(M) : count(M).
        +!wait_for(M) <- !wait_for(M).
        -!go[error(E)] <- .print(E).
        """,
        "c",
    )
    env = Counter()
    result, out, err = run_async([agent], env, log_actions=True)
    assert err == [] and result.reason == "idle"
    assert env.threads == {"environment"}
    assert [line for line in out if "ACTION" not in line] == ["[c] count is 3", "[c] action_failed"]
    assert out.count("[c] ACTION: inc") == 3


def test_async_max_cycles_and_stop_mas() -> None:
    loop = Agent.from_source("!l. +!l <- !l.", "loop")
    result, _, _ = run_async([loop], Alarm(10_000), max_cycles=50)
    assert (result.reason, result.rounds) == ("max-cycles", 50)
    stopper = Agent.from_source("!g. +!g <- .print(bye); .stopMAS.", "s")
    result, out, _ = run_async([stopper], Alarm(10_000))
    assert result.reason == "stopMAS" and out == ["[s] bye"]


class Exploding(Environment):
    def __init__(self) -> None:
        self.updates = 0

    def update(self) -> None:
        self.updates += 1
        if self.updates == 5:
            raise RuntimeError("sensor died")


def test_async_environment_failure_ends_the_run() -> None:
    agent = Agent.from_source("!l. +!l <- !l.", "loop")
    result, _, _ = run_async([agent], Exploding())
    assert result.reason == "environment-error" and result.failed
    assert result.messages == ["the environment failed: RuntimeError: sensor died"]


def test_two_agents_and_messages_in_async_mode() -> None:
    a = Agent.from_source("!g. +!g <- .send(b, askOne, v(X), A); .print(A).", "a")
    b = Agent.from_source("v(7).", "b")
    result, out, err = run_async([a, b], Counter())
    assert (result.reason, out, err) == ("idle", ["[a] v(7)[source(b)]"], [])
