"""The ROS 1 transport: rospy, as Debian packages it (``python3-rospy``, ``python3-std-msgs``).

Debian installs rospy for the system's Python (``/usr/lib/python3/dist-packages``); when it is
not importable here (a virtual environment), that folder is appended to ``sys.path`` — at the
end, so that the environment's own packages keep precedence. rospy allows one node per process:
every :class:`Ros1Transport` of a process shares it (named after the first), and ``close``
unregisters the transport's publishers and subscribers, leaving the node for the next one.
The master is ``ROS_MASTER_URI`` (rospy's default: http://localhost:11311).
"""

from __future__ import annotations

import importlib
import os
import sys
import threading
from collections.abc import Callable
from typing import Any

from agentbox.ros.bridge import Transport, TransportError

__all__ = ["DEBIAN_DIST_PACKAGES", "Ros1Transport", "import_rospy"]

DEBIAN_DIST_PACKAGES = "/usr/lib/python3/dist-packages"

_node_lock = threading.Lock()
_node_name: str | None = None


def import_rospy() -> tuple[Any, Any]:
    """The ``rospy`` module and the ``std_msgs.msg.String`` class."""
    try:
        return _load()
    except ImportError:
        if os.path.isdir(DEBIAN_DIST_PACKAGES) and DEBIAN_DIST_PACKAGES not in sys.path:
            sys.path.append(DEBIAN_DIST_PACKAGES)
        try:
            return _load()
        except ImportError as e:
            raise TransportError(
                f"ROS 1 is not installed ({e}): install the Debian packages python3-rospy, "
                "python3-rosmaster and python3-std-msgs (make system-deps)"
            ) from None


def _load() -> tuple[Any, Any]:
    rospy = importlib.import_module("rospy")
    return rospy, importlib.import_module("std_msgs.msg").String


class Ros1Transport(Transport):
    """``std_msgs/String`` topics through rospy."""

    version = 1

    def __init__(self, node: str = "agentbox", timeout: float = 10.0) -> None:
        global _node_name
        self.rospy, self.String = import_rospy()
        rospy = self.rospy
        with _node_lock:
            if _node_name is None:
                master = rospy.get_master()
                try:
                    master.getPid()
                except Exception as e:
                    uri = os.environ.get("ROS_MASTER_URI", "http://localhost:11311")
                    raise TransportError(f"no ROS master at {uri} ({e})") from None
                rospy.init_node(node, anonymous=True, disable_signals=True)
                _node_name = rospy.get_name()
        self.node = _node_name
        self._publishers: dict[str, Any] = {}
        self._subscribers: list[Any] = []
        self._closed = False

    def publisher(self, topic: str) -> Callable[[str], None]:
        pub = self._publishers.get(topic)
        if pub is None:
            pub = self.rospy.Publisher(topic, self.String, queue_size=100)
            self._publishers[topic] = pub
        String = self.String

        def publish(text: str) -> None:
            if not self._closed:
                pub.publish(String(text))

        return publish

    def subscribe(self, topic: str, callback: Callable[[str], None]) -> None:
        def receive(msg: Any) -> None:
            if not self._closed:
                callback(msg.data)

        self._subscribers.append(self.rospy.Subscriber(topic, self.String, receive, queue_size=100))

    def message_type(self, type_name: str) -> Callable[[], Any]:
        """The rospy class of ``pkg/Name``: ``Name`` in the Python module ``pkg.msg``."""
        pkg, _, name = type_name.partition("/")
        try:
            cls = getattr(importlib.import_module(f"{pkg}.msg"), name) if name else None
        except ImportError:
            cls = None
        if not isinstance(cls, type):
            raise TransportError(
                f"unknown ROS 1 message type {type_name!r} (is the Debian package "
                f"python3-{pkg.replace('_', '-')} installed?)"
            )
        return cls

    def typed_publisher(self, topic: str, type_name: str) -> Callable[[Any], None]:
        pub = self._publishers.get(topic)
        if pub is None:
            pub = self.rospy.Publisher(topic, self.message_type(type_name), queue_size=100)
            self._publishers[topic] = pub

        def publish(msg: Any) -> None:
            if not self._closed:
                pub.publish(msg)

        return publish

    def typed_subscribe(self, topic: str, type_name: str, callback: Callable[[Any], None]) -> None:
        def receive(msg: Any) -> None:
            if not self._closed:
                callback(msg)

        cls = self.message_type(type_name)
        self._subscribers.append(self.rospy.Subscriber(topic, cls, receive, queue_size=100))

    def connected(self, topic: str) -> int:
        pub = self._publishers.get(topic)
        return int(pub.get_num_connections()) if pub is not None else 0

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        for s in self._subscribers:
            s.unregister()
        for p in self._publishers.values():
            p.unregister()
        self._subscribers.clear()
        self._publishers.clear()
