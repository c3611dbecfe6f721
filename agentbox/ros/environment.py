"""Agents and worlds on either side of ROS topics.

- :class:`BridgeEnvironment`: what the asynchronous runner sees as its environment: the percepts
  are the bridge's latest snapshot (taken whole at the start of a cycle), an action is published
  on ``actions`` and succeeds (SAVI assumes success), messages come from ``inbox`` and messages
  to agents not in the system go to ``outbox``.
- :class:`WorldNode`: an environment (a model's world) as a ROS node: on its own clock it
  executes the actions received on ``actions``, advances, and publishes the percepts on
  ``perceptions`` — the asynchronous grid of the paper (§4.4.1, Fig. 24b).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from agentbox.lang.ast import Struct
from agentbox.ros.bridge import Bridge, Topics, Transport
from agentbox.ros.formats import (
    BROADCAST,
    Problems,
    format_message,
    format_perceptions,
    parse_action,
)
from agentbox.runtime.environment import Environment
from agentbox.semantics.state import Message

__all__ = ["BridgeEnvironment", "WorldNode"]


class BridgeEnvironment(Environment):
    """The runner's environment over a :class:`Bridge`.

    ``settle``: after publishing an action, wait for that many more snapshots (at most
    ``settle_timeout`` s each) before its result is given, so that the agent's next cycle
    perceives the world after the action (0: SAVI's immediate success). ``acknowledged``
    (a world node in this process): how many actions' effects it has published; the result
    then waits for the snapshot that shows the action, exactly."""

    def __init__(
        self,
        bridge: Bridge,
        agents: Sequence[str],
        *,
        settle: int = 0,
        settle_timeout: float = 1.0,
        finished: Callable[[], bool] | None = None,
        deadline: float | None = None,
        acknowledged: Callable[[], int] | None = None,
    ) -> None:
        self.bridge = bridge
        self.deadline = deadline  # time.monotonic(): from then on, the environment is finished
        self.agents = list(agents)
        self.settle = settle
        self.settle_timeout = settle_timeout
        self._finished = finished
        self._acknowledged = acknowledged
        self.actions = 0

    def percepts(self, agent: str) -> Sequence[Struct]:
        snap = self.bridge.latest_percepts()
        return snap if snap is not None else ()

    def execute(self, agent: str, action: Struct) -> bool:
        seen = self.bridge.snapshots
        ok = self.bridge.publish_action(action)
        self.actions += 1
        if self._acknowledged is not None:
            # a world node of this process says when the action's effect was published
            end = time.monotonic() + self.settle_timeout
            while self._acknowledged() < self.actions and time.monotonic() < end:
                time.sleep(0.0005)
            self.bridge.wait_snapshot(self.bridge.snapshots, self.settle_timeout)
        elif self.settle > 0:
            self.bridge.wait_snapshot(seen + self.settle - 1, self.settle_timeout * self.settle)
        return ok

    def finished(self) -> bool:
        if self.deadline is not None and time.monotonic() >= self.deadline:
            return True
        return self._finished() if self._finished is not None else False

    def messages(self) -> list[Message]:
        """The messages received on ``inbox`` for the system's agents (a broadcast: for each)."""
        out: list[Message] = []
        for m in self.bridge.take_inbox():
            if m.receiver in (BROADCAST, "*"):
                for a in self.agents:
                    out.append(Message(m.sender, a, m.ilf, m.content, m.msg_id, m.in_reply_to))
            elif m.receiver in self.agents:
                out.append(m)
            else:
                self.bridge.problems.report("receiver", repr(m.receiver))
        return out

    def send_remote(self, message: Message) -> None:
        """A message to an agent outside the system: published on ``outbox``."""
        self.bridge.publish_outbox(message)


class WorldNode:
    """An environment as a ROS node, for one agent: every ``period`` seconds it executes the
    actions received since the last tick (in order), runs ``update()``, publishes the agent's
    percepts and, on ``inbox``, the messages the environment sends (a model's user interface,
    as the authors' UI node did)."""

    def __init__(
        self,
        env: Any,
        transport: Transport,
        agent: str,
        *,
        period: float = 0.01,
        topics: Topics | None = None,
        seed: int | None = None,
        log: Callable[[str], None] | None = None,
    ) -> None:
        self.env = env
        self.transport = transport
        self.agent = agent
        self.period = period
        self.topics = topics or Topics()
        self.seed = seed
        self.problems = Problems(log)
        self.executed = 0
        self.refused = 0
        self.ticks = 0
        self.acknowledged = 0  # actions whose effect is in a published snapshot
        self.messages_sent = 0
        self.failure: str | None = None
        self._queue: list[Struct] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._publish = transport.publisher(self.topics.perceptions)
        self._messages: Callable[[], list[Message]] = getattr(env, "messages", list)
        self._send = transport.publisher(self.topics.inbox) if hasattr(env, "messages") else None
        transport.subscribe(self.topics.actions, self._on_action)

    @property
    def sends_messages(self) -> bool:
        """Whether the environment sends messages (on ``inbox``)."""
        return self._send is not None

    def _on_action(self, text: str) -> None:
        action = parse_action(text, self.problems)
        if action is not None:
            with self._lock:
                self._queue.append(action)

    def start(self) -> None:
        reset = getattr(self.env, "reset", None)
        if reset is not None:
            reset(self.seed)
        self._thread = threading.Thread(target=self._loop, name="world-node", daemon=True)
        self._thread.start()

    def tick(self) -> None:
        """One tick of the world's clock."""
        with self._lock:
            todo, self._queue = self._queue, []
        for action in todo:
            if self.env.execute(self.agent, action):
                self.executed += 1
            else:
                self.refused += 1
        update = getattr(self.env, "update", None)
        if update is not None:
            update()
        self._publish(format_perceptions(self.env.percepts(self.agent)))
        if self._send is not None and self.transport.connected(self.topics.inbox):
            for m in self._messages():  # (held back until the agent's side subscribes)
                self._send(format_message(m))
                self.messages_sent += 1
        self.ticks += 1
        self.acknowledged += len(todo)

    def _loop(self) -> None:
        try:
            while not self._stop.is_set():
                self.tick()
                self._stop.wait(self.period)
        except Exception as e:  # the world's own code failed: stop, and say why
            self.failure = f"the world node failed: {type(e).__name__}: {e}"

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2)
