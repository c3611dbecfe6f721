"""The ROS 2 transport: the DDS wire protocol through the ``cyclonedds`` package (no rclpy).

A ROS 2 topic ``name`` of type ``std_msgs/msg/String`` is the DDS topic ``rt/name`` of type
``std_msgs::msg::dds_::String_`` (one string field, ``data``), with ROS 2's default QoS:
reliable, volatile, keep the last 10. The domain is ``ROS_DOMAIN_ID`` (default 0); the DDS
configuration (interfaces, peers) is cyclonedds's own, ``CYCLONEDDS_URI``. DDS does not match
a writer and a reader of one topic name with different types: DDS discovery (the built-in
publication and subscription topics) tells when another participant uses one of the
transport's topics with another type, and that is reported once per topic. Install with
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
    from cyclonedds.builtin import (
        BuiltinDataReader,
        BuiltinTopicDcpsPublication,
        BuiltinTopicDcpsSubscription,
    )
    from cyclonedds.builtin_types import DcpsEndpoint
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

__all__ = ["HAVE_CYCLONEDDS", "Ros2Transport", "ros2_topic", "ros2_type_name"]


def ros2_topic(name: str) -> str:
    """The DDS topic of a ROS 2 topic name."""
    return "rt/" + name.lstrip("/")


def ros2_type_name(dds_type: str) -> str:
    """The ROS 2 name of a DDS type name: ``std_msgs::msg::dds_::String_`` is
    ``std_msgs/msg/String`` (another name is kept as it is)."""
    parts = dds_type.split("::")
    if len(parts) == 4 and parts[2] == "dds_" and parts[3].endswith("_"):
        return f"{parts[0]}/{parts[1]}/{parts[3][:-1]}"
    return dds_type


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

    class _Discovery(Listener):
        """Calls ``found(topic, type, role)`` for each endpoint DDS discovers."""

        def __init__(self, found: Callable[[str, str, str], None], role: str) -> None:
            super().__init__()  # type: ignore[no-untyped-call]
            self.found = found
            self.role = role

        def on_data_available(self, reader: Any) -> None:
            if reader is None:  # called while the reader is made: _expect takes those
                return
            for sample in reader.take(N=256):
                if isinstance(sample, DcpsEndpoint):
                    self.found(sample.topic_name, sample.type_name, self.role)


class Ros2Transport(Transport):
    """``std_msgs/msg/String`` topics on a DDS domain."""

    version = 2

    def __init__(self, domain: int | None = None) -> None:
        if not HAVE_CYCLONEDDS:
            raise TransportError("ROS 2 needs the cyclonedds package: pip install 'agentbox[ros]'")
        super().__init__()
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
        self._types: dict[str, str] = {}  # DDS topic -> the DDS type used here
        self._seen: dict[str, set[tuple[str, str]]] = {}  # DDS topic -> (type, role) discovered
        self._seen_lock = threading.Lock()
        self._discovery = [  # (built-in reader, the role of the endpoints it tells)
            (
                BuiltinDataReader(self.participant, topic, listener=_Discovery(self._found, role)),
                role,
            )
            for topic, role in (
                (BuiltinTopicDcpsPublication, "publishes"),
                (BuiltinTopicDcpsSubscription, "subscribes to"),
            )
        ]

    def _topic(self, name: str, cls: Any = None) -> Any:
        t = self._topics.get(name)
        if t is None:
            cls = cls or String_
            t = Topic(self.participant, ros2_topic(name), cls, qos=self.qos)
            self._topics[name] = t
            self._expect(ros2_topic(name), cls.__idl_typename__)
        return t

    def _expect(self, topic: str, type_name: str) -> None:
        """``topic`` is used here with ``type_name``: check the endpoints discovered so far."""
        for reader, role in self._discovery:  # what discovery knows and no listener took yet
            for sample in reader.take(N=256):
                if isinstance(sample, DcpsEndpoint):
                    self._found(sample.topic_name, sample.type_name, role)
        with self._seen_lock:
            self._types[topic] = type_name
            seen = sorted(self._seen.get(topic, ()))
        for found, role in seen:
            self._compare(topic, found, role)

    def _found(self, topic: str, type_name: str, role: str) -> None:
        """Discovery found an endpoint (of any participant, this one's too)."""
        with self._seen_lock:
            self._seen.setdefault(topic, set()).add((type_name, role))
            watched = topic in self._types
        if watched:
            self._compare(topic, type_name, role)

    def _compare(self, topic: str, found: str, role: str) -> None:
        want = self._types[topic]
        if found != want:
            name = topic.removeprefix("rt/")
            self.report_wrong_type(
                name, f"a participant {role} {ros2_type_name(found)}", ros2_type_name(want)
            )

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
        for r in [*self._readers, *(reader for reader, _ in self._discovery)]:
            r.set_listener(None)
        self._readers.clear()
        self._discovery.clear()
        self._writers.clear()
        self._topics.clear()
        self.participant = None
