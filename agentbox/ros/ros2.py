"""The ROS 2 transport: the DDS wire protocol through the ``cyclonedds`` package (no rclpy).

A ROS 2 topic ``name`` of type ``std_msgs/msg/String`` is the DDS topic ``rt/name`` of type
``std_msgs::msg::dds_::String_`` (one string field, ``data``), with ROS 2's default QoS:
reliable, volatile, keep the last 10. The domain is ``ROS_DOMAIN_ID`` (default 0); the DDS
configuration (interfaces, peers) is cyclonedds's own, ``CYCLONEDDS_URI``. Install with
``pip install 'agentbox[ros]'``. (No ``from __future__ import annotations`` here: cyclonedds
reads the message type's annotations at run time.)
"""

import os
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, cast

from agentbox.ros.bridge import Transport, TransportError

try:
    from cyclonedds.core import Listener, Policy, Qos
    from cyclonedds.domain import DomainParticipant
    from cyclonedds.idl import IdlStruct
    from cyclonedds.pub import DataWriter
    from cyclonedds.sub import DataReader
    from cyclonedds.topic import Topic
    from cyclonedds.util import duration

    from agentbox.ros.ros2types import ROS2_TYPES

    HAVE_CYCLONEDDS = True
except ImportError:  # the optional extra is not installed
    HAVE_CYCLONEDDS = False

__all__ = ["HAVE_CYCLONEDDS", "Ros2Transport", "ros2_topic"]


def ros2_topic(name: str) -> str:
    """The DDS topic of a ROS 2 topic name."""
    return "rt/" + name.lstrip("/")


if HAVE_CYCLONEDDS:

    @dataclass
    class String_(IdlStruct, typename="std_msgs::msg::dds_::String_"):
        """ROS 2's std_msgs/msg/String on the wire."""

        data: str

    class _Receiver(Listener):
        def __init__(
            self, callback: Callable[[Any], None], alive: threading.Event, raw: bool = False
        ) -> None:
            super().__init__()  # type: ignore[no-untyped-call]
            self.callback = callback
            self.alive = alive
            self.raw = raw  # the whole sample (a typed topic), not its text

        def on_data_available(self, reader: Any) -> None:
            for sample in reader.take(N=256):
                if not self.alive.is_set():
                    continue
                if self.raw:
                    if isinstance(sample, IdlStruct):  # a writer gone: an invalid sample
                        self.callback(sample)
                    continue
                data = getattr(sample, "data", None)
                if isinstance(data, str):
                    self.callback(data)


class Ros2Transport(Transport):
    """``std_msgs/msg/String`` topics on a DDS domain."""

    version = 2

    def __init__(self, domain: int | None = None) -> None:
        if not HAVE_CYCLONEDDS:
            raise TransportError("ROS 2 needs the cyclonedds package: pip install 'agentbox[ros]'")
        if domain is None:
            domain = int(os.environ.get("ROS_DOMAIN_ID", "0"))
        self.domain = domain
        try:
            self.participant: Any = DomainParticipant(domain)
        except Exception as e:
            raise TransportError(f"cannot join DDS domain {domain}: {e}") from None
        self.qos = Qos(
            Policy.Reliability.Reliable(duration(milliseconds=100)),
            Policy.History.KeepLast(10),
            Policy.Durability.Volatile,
        )
        self._topics: dict[str, Any] = {}
        self._writers: dict[str, Any] = {}
        self._readers: list[Any] = []
        self._alive = threading.Event()
        self._alive.set()

    def _topic(self, name: str, cls: Any = None) -> Any:
        t = self._topics.get(name)
        if t is None:
            t = Topic(self.participant, ros2_topic(name), cls or String_, qos=self.qos)
            self._topics[name] = t
        return t

    def message_type(self, type_name: str) -> Callable[[], Any]:
        """The DDS type of ``pkg/Name`` among agentbox.ros.ros2types's."""
        cls = ROS2_TYPES.get(type_name)
        if cls is None:
            known = ", ".join(sorted(ROS2_TYPES))
            raise TransportError(f"no ROS 2 message type {type_name!r} here (known: {known})")
        return cast("Callable[[], Any]", cls)

    def typed_publisher(self, topic: str, type_name: str) -> Callable[[Any], None]:
        w = self._writers.get(topic)
        if w is None:
            cls = self.message_type(type_name)
            w = DataWriter(self.participant, self._topic(topic, cls), qos=self.qos)
            self._writers[topic] = w
        alive = self._alive

        def publish(msg: Any) -> None:
            if alive.is_set():
                w.write(msg)

        return publish

    def typed_subscribe(self, topic: str, type_name: str, callback: Callable[[Any], None]) -> None:
        cls = self.message_type(type_name)
        listener = _Receiver(callback, self._alive, raw=True)
        self._readers.append(
            DataReader(self.participant, self._topic(topic, cls), qos=self.qos, listener=listener)
        )

    def publisher(self, topic: str) -> Callable[[str], None]:
        w = self._writers.get(topic)
        if w is None:
            w = DataWriter(self.participant, self._topic(topic), qos=self.qos)
            self._writers[topic] = w
        alive = self._alive

        def publish(text: str) -> None:
            if alive.is_set():
                w.write(String_(text))

        return publish

    def subscribe(self, topic: str, callback: Callable[[str], None]) -> None:
        listener = _Receiver(callback, self._alive)
        self._readers.append(
            DataReader(self.participant, self._topic(topic), qos=self.qos, listener=listener)
        )

    def connected(self, topic: str) -> int:
        w = self._writers.get(topic)
        return len(w.get_matched_subscriptions()) if w is not None else 0

    def close(self) -> None:
        if not self._alive.is_set():
            return
        self._alive.clear()
        for r in self._readers:
            r.set_listener(None)
        self._readers.clear()
        self._writers.clear()
        self._topics.clear()
        self.participant = None
