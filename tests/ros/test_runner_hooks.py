"""The asynchronous runner's hooks the ROS bridge uses, with a plain environment (no ROS):
messages from outside (``messages()``), a ``.send`` to an agent elsewhere (``send_remote``),
and an action's result sent after the snapshot that follows it (agentbox/runtime/runner.py)."""

from __future__ import annotations

import io
from collections.abc import Sequence

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.runtime import Agent, Environment, Runner, RunOptions, percept
from agentbox.semantics.state import Message


class Outside(Environment):
    """A counter the agent steps; one message from outside; finished when it reached 3."""

    def __init__(self) -> None:
        self.n = 0
        self.sent: list[Message] = []
        self.pending = [Message("carol", "robot", "tell", parse_term("hello"), "m1")]

    def percepts(self, agent: str) -> Sequence[Struct]:
        return [percept(f"n({self.n})")]

    def execute(self, agent: str, action: Struct) -> bool:
        self.n += 1
        return True

    def messages(self) -> list[Message]:
        got, self.pending = self.pending, []
        return got

    def send_remote(self, message: Message) -> None:
        self.sent.append(message)

    def finished(self) -> bool:
        return self.n >= 3


def test_messages_in_and_out_and_fresh_percepts_with_results() -> None:
    # each step checks that the percept shows the previous step's effect: with the result
    # sent before the snapshot, the agent would step twice on a stale n(K)
    agent = Agent.from_source(
        """
        +hello[source(S)] <- .send(S, tell, thanks); !go.
        +!go : n(N) & N < 3 <- step; ?n(M); .print(N, "->", M); !go.
        +!go.
        """,
        "robot",
    )
    env = Outside()
    out = io.StringIO()
    runner = Runner([agent], env, RunOptions(asynchronous=True, period=0.002), out, io.StringIO())
    agent.set_agents(None)
    result = runner.run()
    assert result.reason == "idle"
    assert out.getvalue().splitlines() == ["[robot] 0->1", "[robot] 1->2", "[robot] 2->3"]
    assert [(m.receiver, format_term(m.content)) for m in env.sent] == [("carol", "thanks")]


class Slow(Environment):
    """Executes actions on a slow clock (the runner's period); finished after 3 steps."""

    def __init__(self) -> None:
        self.n = 0

    def percepts(self, agent: str) -> Sequence[Struct]:
        return [percept(f"n({self.n})")]

    def execute(self, agent: str, action: Struct) -> bool:
        self.n += 1
        return True

    def finished(self) -> bool:
        return self.n >= 3


def test_the_asynchronous_runner_lets_a_waiting_agent_sleep() -> None:
    # While its action's result is on its way (50 ms), an agent with nothing else to do gets
    # no cycles; an [atomic] intention waiting for its action blocks the others, so the agent
    # sleeps even with an event queued (Jason's canSleep: isAtomicIntentionSuspended,
    # TransitionSystem.java). Without sleeping, each wait cost hundreds of cycles.
    for source in [
        "!go. +!go : n(N) & N < 3 <- step; !go. +!go.",
        "!go. !other. @a[atomic] +!go : n(N) & N < 3 <- step; !go. +!go. +!other.",
    ]:
        agent = Agent.from_source(source, "robot")
        runner = Runner(
            [agent],
            Slow(),
            RunOptions(asynchronous=True, period=0.05),
            io.StringIO(),
            io.StringIO(),
        )
        result = runner.run()
        assert result.reason == "idle"
        assert agent.cycles < 40, (source, agent.cycles)
