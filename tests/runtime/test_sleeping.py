"""Agents with nothing to do sleep: the runner gives them no cycle until something arrives (a
message, percepts that change their beliefs, a ``.wait`` deadline), as Jason's agents sleep
(TransitionSystem.canSleep, CentralisedAgArch) — with the same output as when every agent
ran every round."""

from __future__ import annotations

import io
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

from agentbox.lang.ast import Struct
from agentbox.runtime import Agent, Environment, Runner, RunOptions
from agentbox.runtime.environment import percept
from agentbox.runtime.project import load_project
from agentbox.semantics.step import Transition

# every node also holds an intention in a long .wait, which kept it awake before
RING_NODE = """
!init.
!doze.
+!doze <- .wait(1000000).
+!init
   :  .my_name(Me) & .delete("node", Me, Digits) & .term2string(K, Digits) &
      Succ = K mod 200 + 1 & .concat("node", Succ, Next)
   <- +next(Next);
      if (.my_name(node200)) { .send(node1, achieve, token(1000)) }.
+!token(0) <- .print("done"); .stopMAS.
+!token(N) : next(X) & N mod 150 == 0 <- .print("token at ", N); .send(X, achieve, token(N - 1)).
+!token(N) : next(X) <- .send(X, achieve, token(N - 1)).
"""

# what the runner printed when it gave every waiting agent a cycle each round
RING_OUTPUT = """\
[node101] token at 900
[node51] token at 750
[node1] token at 600
[node151] token at 450
[node101] token at 300
[node51] token at 150
[node1] done
"""


def counting(runner: Runner) -> tuple[Counter[str], list[Transition]]:
    cycles: Counter[str] = Counter()
    idle: list[Transition] = []

    def observe(agent: Agent, t: Transition) -> None:
        cycles[agent.name] += 1
        if not t.fired:
            idle.append(t)

    runner.observers.append(observe)
    return cycles, idle


def test_a_ring_of_200_agents_cycles_only_the_agents_with_something_to_do(
    tmp_path: Path,
) -> None:
    (tmp_path / "ring_node.asl").write_text(RING_NODE)
    (tmp_path / "ring.mas2j").write_text("MAS ring {\n  agents: node ring_node.asl #200;\n}\n")
    project = load_project([str(tmp_path / "ring.mas2j")])
    out = io.StringIO()
    runner = Runner(project.agents, project.env, RunOptions(), out, io.StringIO())
    cycles, idle = counting(runner)
    result = runner.run()
    assert out.getvalue() == RING_OUTPUT
    assert result.reason == "stopMAS" and result.rounds == 17
    assert idle == []  # no cycle was given to an agent with nothing to do
    # the token's 1,000 passes and a few cycles of each node to start, not 17 x 200
    assert sum(cycles.values()) == sum(a.cycles for a in project.agents) < 1000 + 200 * 4
    assert len(cycles) == 200


class OneLamp(Environment):
    """Only ``watcher`` perceives anything: a lamp lit in rounds 3 to 4."""

    def __init__(self) -> None:
        self.round = 0

    def update(self) -> None:
        self.round += 1

    def percepts(self, agent: str) -> Sequence[Struct]:
        if agent == "watcher" and 3 <= self.round <= 4:
            return [percept("lamp(on)")]
        return []

    def finished(self) -> bool:
        return self.round >= 6


def test_percepts_that_change_wake_an_agent_the_others_sleep() -> None:
    watcher = Agent.from_source(
        '+lamp(S) <- .print("lamp ", S).\n-lamp(_) <- .print(dark).', "watcher"
    )
    others = [Agent.from_source("+lamp(S) <- .print(S).", f"other{k}") for k in range(20)]
    out = io.StringIO()
    runner = Runner([*others, watcher], OneLamp(), RunOptions(), out, io.StringIO())
    cycles, idle = counting(runner)
    result = runner.run()
    assert result.reason == "idle" and result.rounds == 6
    assert out.getvalue() == "[watcher] lamp on\n[watcher] dark\n"
    assert idle == []
    assert dict(cycles) == {"watcher": 2}  # the two rounds its percepts changed


def test_an_asleep_agent_wakes_at_its_deadline_and_on_a_message() -> None:
    sleeper = Agent.from_source("!nap.\n+!nap <- .wait(50); .print(awake).", "sleeper")
    caller = Agent.from_source(
        "!call.\n+!call <- .wait(20); .send(sleeper, tell, hello).", "caller"
    )
    out = io.StringIO()
    runner = Runner([sleeper, caller], None, RunOptions(), out, io.StringIO())
    cycles, idle = counting(runner)
    result = runner.run()
    assert result.reason == "idle"
    assert out.getvalue() == "[sleeper] awake\n"
    assert sleeper.believes("hello[source(caller)]")
    assert idle == []
    assert cycles["sleeper"] < 10 and cycles["caller"] < 10  # not one per millisecond


def test_an_intention_waiting_for_a_condition_is_tested_each_cycle() -> None:
    """A condition is tested at every cycle (as Jason tests it at each new event), so an
    agent with one is kept awake: its own last step may have made it true."""
    agent = Agent.from_source(
        "!a.\n!b.\n+!a <- .wait(done); .print(woke).\n+!b <- .print(b1); +done.", "c"
    )
    out = io.StringIO()
    result = Runner([agent], None, RunOptions(), out, io.StringIO()).run()
    assert result.reason == "idle"
    assert out.getvalue() == "[c] b1\n[c] woke\n"


def test_the_500_agent_ring_benchmark_prints_what_it_printed_before() -> None:
    """benchmarks/jason_style/ring.mas2j (issue 13): the same output, rounds and cycles as
    when every agent ran every round (a cycle for the 50,000 passes and a few per node)."""
    ring = Path(__file__).resolve().parents[2] / "benchmarks" / "jason_style" / "ring.mas2j"
    project = load_project([str(ring)])
    out = io.StringIO()
    result = Runner(project.agents, project.env, RunOptions(), out, io.StringIO()).run()
    assert out.getvalue() == "[node1] token passed 50000 times\n"
    assert (result.reason, result.rounds) == ("stopMAS", 105)
    assert sum(a.cycles for a in project.agents) == 51003
