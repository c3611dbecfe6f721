"""The ROS 1 transport: rospy, as Debian packages it (``python3-rospy``, ``python3-std-msgs``).

Debian installs rospy for the system's Python (``/usr/lib/python3/dist-packages``); when it is
not importable here (a virtual environment), that folder is appended to ``sys.path`` — at the
end, so that the environment's own packages keep precedence. rospy allows one node per process:
every :class:`Ros1Transport` of a process shares it (named after the first), and ``close``
unregisters the transport's publishers and subscribers, leaving the node for the next one.
The master is ``ROS_MASTER_URI`` (rospy's default: http://localhost:11311).

rospy registers a node's topics with the master once: a master that restarts (a new process on
the same URI) knows none of them, so no new node would ever connect to the agent. A watchdog
thread (one per node) asks the master its pid every :data:`WATCH_PERIOD` seconds; when the
master was gone or its pid changed, it registers every publisher, subscriber and service of the
node with the new master (as rospy does at start) and says "the ROS master restarted:
reconnected". It also compares the message type each other node uses on a transport's topics
with the transport's: rospy refuses such a connection (md5sum mismatch) and only logs it.
"""

from __future__ import annotations

import contextlib
import importlib
import os
import sys
import threading
import time
import xmlrpc.client
from collections.abc import Callable
from http.client import HTTPConnection
from typing import Any

from agentbox.ros.bridge import Transport, TransportError

__all__ = ["DEBIAN_DIST_PACKAGES", "WATCH_PERIOD", "Ros1Transport", "import_rospy"]

DEBIAN_DIST_PACKAGES = "/usr/lib/python3/dist-packages"

#: seconds between two looks of the watchdog at the master (and at the other nodes' types)
WATCH_PERIOD = 0.5
#: seconds an XML-RPC call of the watchdog may take (a master or node that hangs)
CALL_TIMEOUT = 2.0

_node_lock = threading.Lock()
_node_name: str | None = None
_watchdog: _Watchdog | None = None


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


class _TimedTransport(xmlrpc.client.Transport):
    """XML-RPC over HTTP with a timeout: the watchdog must not hang on a stuck peer."""

    def make_connection(self, host: Any) -> HTTPConnection:
        conn = super().make_connection(host)
        conn.timeout = CALL_TIMEOUT
        return conn


def _proxy(uri: str) -> Any:
    return xmlrpc.client.ServerProxy(uri, transport=_TimedTransport(), allow_none=True)


class _Watchdog:
    """The node's watchdog: reconnects to a restarted master and checks the other nodes'
    message types on the transports' topics (module docstring)."""

    def __init__(self, rospy: Any) -> None:
        self.rospy = rospy
        self.registration = importlib.import_module("rospy.impl.registration")
        self.master_uri = str(importlib.import_module("rosgraph").get_master_uri())
        self.transports: list[Ros1Transport] = []
        self.lock = threading.Lock()
        self.pid: int | None = None
        self.lost = False
        self._types: dict[tuple[str, str, str], str] = {}  # (node, topic, role) -> its type
        self._thread = threading.Thread(target=self._loop, name="ros1-watchdog", daemon=True)
        self._thread.start()

    def add(self, transport: Ros1Transport) -> None:
        with self.lock:
            self.transports.append(transport)

    def remove(self, transport: Ros1Transport) -> None:
        with self.lock:
            if transport in self.transports:
                self.transports.remove(transport)

    def _loop(self) -> None:
        master = _proxy(self.master_uri)
        while not self.rospy.is_shutdown():
            with contextlib.suppress(Exception):  # a peer gone mid-call: look again later
                self.look(master)
            time.sleep(WATCH_PERIOD)

    def look(self, master: Any) -> None:
        """One look: the master's pid (reconnect when it changed or came back), then types."""
        caller = self.rospy.get_name()
        try:
            code, _, pid = master.getPid(caller)
        except (OSError, xmlrpc.client.Error):
            if not self.lost and self.pid is not None:
                self.lost = True
                self._notify(f"the ROS master at {self.master_uri} is gone: waiting for it")
            return
        if code != 1:
            return
        if self.pid is not None and (self.lost or pid != self.pid):
            self._register(master, caller)
            self._notify("the ROS master restarted: reconnected")
        self.pid, self.lost = pid, False
        self._check_types(master, caller)

    def _notify(self, text: str) -> None:
        with self.lock:
            transports = list(self.transports)
        for t in transports:
            t.notify(text)

    def _register(self, master: Any, caller: str) -> None:
        """Register the node's publishers, subscribers and services with the (new) master,
        and connect the subscribers to the publishers it already knows."""
        uri = self.rospy.get_node_uri()
        topics = self.registration.get_topic_manager()
        services = self.registration.get_service_manager()
        for name, type_name in topics.get_publications():
            master.registerPublisher(caller, name, type_name, uri)
        for name, service_uri in services.get_services():
            master.registerService(caller, name, service_uri, uri)
        node = _proxy(uri)
        for name, type_name in topics.get_subscriptions():
            code, _, publishers = master.registerSubscriber(caller, name, type_name, uri)
            if code == 1 and publishers:
                node.publisherUpdate("/master", name, publishers)

    def _check_types(self, master: Any, caller: str) -> None:
        """Report each other node publishing or subscribing to a transport's topic with
        another type (asking each node once per topic what it uses)."""
        with self.lock:
            expected = {topic for t in self.transports for topic in list(t.types)}
        if not expected:
            return
        code, _, state = master.getSystemState(caller)
        if code != 1:
            return
        present: set[tuple[str, str, str]] = set()
        for role, entries in (("publishes", state[0]), ("subscribes to", state[1])):
            for topic, nodes in entries:
                if topic not in expected:
                    continue
                for node in nodes:
                    if node == caller:
                        continue
                    key = (node, topic, role)
                    present.add(key)
                    found = self._types.get(key) or self._node_type(master, caller, key)
                    if found is None:
                        continue
                    self._types[key] = found
                    for t in self.transports_of(topic):
                        want = t.types[topic]
                        if found not in (want, "*"):
                            t.report_wrong_type(topic.lstrip("/"), f"{node} {role} {found}", want)
        for key in set(self._types) - present:  # nodes gone: ask again should they return
            del self._types[key]

    def transports_of(self, topic: str) -> list[Ros1Transport]:
        with self.lock:
            return [t for t in self.transports if topic in t.types]

    def _node_type(self, master: Any, caller: str, key: tuple[str, str, str]) -> str | None:
        """The type ``node`` gives ``topic`` (None: it did not say)."""
        node, topic, role = key
        code, _, uri = master.lookupNode(caller, node)
        if code != 1:
            return None
        peer = _proxy(uri)
        call = peer.getPublications if role == "publishes" else peer.getSubscriptions
        try:
            code, _, pairs = call(caller)
        except (OSError, xmlrpc.client.Error):  # a node gone or stuck: not the others' fault
            return None
        if code != 1:
            return None
        return next((str(ty) for name, ty in pairs if name == topic), None)


class Ros1Transport(Transport):
    """``std_msgs/String`` topics through rospy."""

    version = 1

    def __init__(self, node: str = "agentbox", timeout: float = 10.0) -> None:
        global _node_name, _watchdog
        super().__init__()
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
                _watchdog = _Watchdog(rospy)
        self.node = _node_name
        self.watchdog = _watchdog
        self._publishers: dict[str, Any] = {}
        self._subscribers: list[Any] = []
        self.types: dict[str, str] = {}  # the resolved topics used, and their types
        self._closed = False
        if self.watchdog is not None:
            self.watchdog.add(self)

    def _uses(self, topic: str, type_name: str) -> None:
        """Note that ``topic`` is used with ``type_name`` (for the watchdog's type check)."""
        self.types[self.rospy.resolve_name(topic)] = type_name

    def publisher(self, topic: str) -> Callable[[str], None]:
        pub = self._publishers.get(topic)
        if pub is None:
            pub = self.rospy.Publisher(topic, self.String, queue_size=100)
            self._publishers[topic] = pub
            self._uses(topic, "std_msgs/String")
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
        self._uses(topic, "std_msgs/String")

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
            self._uses(topic, type_name)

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
        self._uses(topic, type_name)

    def connected(self, topic: str) -> int:
        pub = self._publishers.get(topic)
        return int(pub.get_num_connections()) if pub is not None else 0

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self.watchdog is not None:
            self.watchdog.remove(self)
        for s in self._subscribers:
            s.unregister()
        for p in self._publishers.values():
            p.unregister()
        self._subscribers.clear()
        self._publishers.clear()
