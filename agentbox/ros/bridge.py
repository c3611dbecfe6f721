"""One bridge between agents and ROS, over ROS 1 (rospy) or ROS 2 (DDS through cyclonedds).

A :class:`Transport` moves ``std_msgs/String`` text on named topics; ``agentbox.ros.ros1`` and
``agentbox.ros.ros2`` implement it. The :class:`Bridge` is the agent's side, as SAVI ROS BDI's
node: it subscribes to ``perceptions`` (keeping the latest snapshot, parsed) and ``inbox``
(queued), and publishes ``actions`` and ``outbox``. Malformed messages are counted in
``bridge.problems`` and skipped.
"""

from __future__ import annotations

import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from agentbox.lang.ast import Struct
from agentbox.ros.formats import (
    Problems,
    format_action,
    format_message,
    parse_message,
    parse_perceptions,
)
from agentbox.semantics.state import Message

__all__ = ["Bridge", "Topics", "Transport", "TransportError"]


class TransportError(Exception):
    """ROS cannot be reached (no rospy or cyclonedds, no master), with a one-line message."""


class Transport(ABC):
    """Text messages (``std_msgs/String``) on named topics.

    What a transport notices on its own (a topic of the bridge's used with another message
    type, a lost and regained connection) goes where :meth:`report_to` says."""

    version: int = 0

    def __init__(self) -> None:
        self.problems: Problems | None = None
        self.log: Callable[[str], None] | None = None
        self._wrong_types: set[str] = set()
        self._report_lock = threading.Lock()

    def report_to(self, problems: Problems, log: Callable[[str], None] | None) -> None:
        """Count wrong message types in ``problems``; say connection events with ``log``."""
        self.problems = problems
        self.log = log

    def notify(self, text: str) -> None:
        """Say a connection event (the master restarted, ...) once, with the log given."""
        if self.log is not None:
            self.log(text)

    def report_wrong_type(self, topic: str, found: str, expected: str) -> None:
        """Another node uses ``topic`` with the type ``found``, not ``expected``: ROS does not
        connect the two, so their messages never arrive. Reported once per topic, as a
        malformed message of the kind ``message type``."""
        with self._report_lock:
            if self.problems is None or topic in self._wrong_types:
                return
            self._wrong_types.add(topic)
        self.problems.report("message type", f"{topic}: {found}, not {expected}", every=True)

    @abstractmethod
    def publisher(self, topic: str) -> Callable[[str], None]:
        """A function publishing one text on ``topic``."""

    @abstractmethod
    def subscribe(self, topic: str, callback: Callable[[str], None]) -> None:
        """Call ``callback`` (on a transport thread) with each text received on ``topic``."""

    def message_type(self, type_name: str) -> Callable[[], Any]:
        """A factory of fresh messages (every field at its default) of ``type_name``
        (``pkg/Name``, as ``geometry_msgs/Twist``); :class:`TransportError` when unknown."""
        raise TransportError(f"this transport has no message types ({type_name})")

    def typed_publisher(self, topic: str, type_name: str) -> Callable[[Any], None]:
        """A function publishing one message of ``type_name`` on ``topic``."""
        raise TransportError(f"this transport has no message types ({type_name})")

    def typed_subscribe(self, topic: str, type_name: str, callback: Callable[[Any], None]) -> None:
        """Call ``callback`` (on a transport thread) with each message received on ``topic``."""
        raise TransportError(f"this transport has no message types ({type_name})")

    @abstractmethod
    def connected(self, topic: str) -> int:
        """How many subscribers the publisher of ``topic`` reaches now."""

    @abstractmethod
    def close(self) -> None:
        """Stop receiving and publishing."""

    def wait_connected(self, topic: str, timeout: float) -> bool:
        """Wait (at most ``timeout`` seconds) until ``topic``'s publisher reaches a subscriber."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.connected(topic) > 0:
                return True
            time.sleep(0.01)
        return self.connected(topic) > 0


@dataclass(frozen=True)
class Topics:
    """The topic names (SAVI's by default)."""

    perceptions: str = "perceptions"
    actions: str = "actions"
    inbox: str = "inbox"
    outbox: str = "outbox"


class Bridge:
    """The agent's side: latest percept snapshot, inbox messages in, actions and outbox out."""

    def __init__(
        self,
        transport: Transport,
        topics: Topics | None = None,
        log: Callable[[str], None] | None = None,
    ) -> None:
        self.transport = transport
        self.topics = topics or Topics()
        self.problems = Problems(log)
        transport.report_to(self.problems, log)
        self._lock = threading.Condition()
        self._snapshot: tuple[Struct, ...] | None = None
        self._snapshots = 0  # how many have been received
        self._inbox: list[Message] = []
        self.inbox_taken = 0  # messages handed to the runner
        self.actions_sent = 0
        self._publish_outbox = transport.publisher(self.topics.outbox)
        transport.subscribe(self.topics.inbox, self._on_inbox)
        self._connect()

    def _connect(self) -> None:
        """SAVI's percepts and actions: ``perceptions`` in, ``actions`` out (std_msgs/String)."""
        self._publish_action = self.transport.publisher(self.topics.actions)
        self.transport.subscribe(self.topics.perceptions, self._on_perceptions)

    def _new_snapshot(self, percepts: tuple[Struct, ...]) -> None:
        with self._lock:
            self._snapshot = percepts
            self._snapshots += 1
            self._lock.notify_all()

    def _on_perceptions(self, text: str) -> None:
        self._new_snapshot(tuple(parse_perceptions(text, self.problems)))

    def _on_inbox(self, text: str) -> None:
        m = parse_message(text, self.problems)
        if m is not None:
            with self._lock:
                self._inbox.append(m)

    # ---- the interface ---------------------------------------------------------------

    def publish_action(self, action: Struct) -> bool:
        """Publish ``action``; whether it succeeded (SAVI: it does)."""
        self._publish_action(format_action(action))
        self.actions_sent += 1
        return True

    def publish_outbox(self, message: Message) -> None:
        self._publish_outbox(format_message(message))

    def latest_percepts(self) -> tuple[Struct, ...] | None:
        """The last snapshot received (None: none yet)."""
        return self._snapshot

    def take_inbox(self) -> list[Message]:
        """The messages received since the last call."""
        with self._lock:
            got, self._inbox = self._inbox, []
        self.inbox_taken += len(got)
        return got

    def close(self) -> None:
        self.transport.close()

    # ---- waiting -----------------------------------------------------------------------

    @property
    def snapshots(self) -> int:
        return self._snapshots

    def wait_snapshot(self, after: int, timeout: float) -> bool:
        """Wait (at most ``timeout`` s) until more than ``after`` snapshots were received."""
        end = time.monotonic() + timeout
        with self._lock:
            while self._snapshots <= after:
                left = end - time.monotonic()
                if left <= 0:
                    return False
                self._lock.wait(left)
        return True
