"""Manifest mode: actions and percepts mapped to arbitrary ROS topics and message types.

As jason_ros's manifests do (github jason-lang/jason_ros, ``actions_manifest`` and
``perceptions_manifest``: per action a topic, a message type and the fields its parameters
fill; per percept a topic, a type and the fields its arguments are read from), in one TOML
file (docs/ros.md)::

    [actions.move]                      # move(L, A): a geometry_msgs/Twist on cmd_vel
    topic = "cmd_vel"
    type = "geometry_msgs/Twist"
    fields = ["linear.x", "angular.z"]  # the arguments, in order
    set = { "linear.y" = 0.0 }          # optional: fields with a fixed value
    status = "move_status"              # optional: a std_msgs/Bool saying how it went

    [percepts.position]                 # position(X, Y), from the latest nav_msgs/Odometry
    topic = "odom"
    type = "nav_msgs/Odometry"
    fields = ["pose.pose.position.x", "pose.pose.position.y"]
    round = 2                           # optional: digits kept of a real number

The snapshot the agent perceives is the latest percept of each entry (one per topic, as
jason_ros's ``buf = update``). An action not in the manifest, or whose arguments do not fit its
fields, fails. With ``status``, the action's result is the next ``std_msgs/Bool`` on that
topic (false, or none within ``status_timeout`` seconds, default 5: it failed).
"""

from __future__ import annotations

import math
import threading
import time
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from agentbox.errors import BadInput
from agentbox.lang.ast import FALSE, TRUE, ListTerm, Number, String, Struct, Term
from agentbox.lang.printer import format_term
from agentbox.ros.bridge import Bridge, Topics, Transport

__all__ = [
    "ActionEntry",
    "Manifest",
    "ManifestBridge",
    "PerceptEntry",
    "from_term",
    "load_manifest",
    "read_field",
    "set_field",
    "to_term",
]


@dataclass(frozen=True)
class ActionEntry:
    """An action ``name/len(fields)`` published as a message of ``type`` on ``topic``."""

    name: str
    topic: str
    type: str
    fields: tuple[str, ...]
    constants: tuple[tuple[str, Any], ...] = ()
    status: str | None = None


@dataclass(frozen=True)
class PerceptEntry:
    """A percept ``name(F1, ..., Fn)`` read from the latest message of ``type`` on ``topic``."""

    name: str
    topic: str
    type: str
    fields: tuple[str, ...]
    digits: int | None = None


@dataclass(frozen=True)
class Manifest:
    actions: Mapping[tuple[str, int], ActionEntry]
    percepts: tuple[PerceptEntry, ...]
    status_timeout: float = 5.0


def _strings(where: str, value: object) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise BadInput(f'{where}: fields must be a list of field names ("linear.x")')
    return tuple(value)


def _entry(where: str, table: object) -> dict[str, Any]:
    if not isinstance(table, dict):
        raise BadInput(f"{where}: must be a table")
    for key in ("topic", "type"):
        if not isinstance(table.get(key), str) or not table[key]:
            raise BadInput(f'{where}: needs {key} = "..."')
    if "/" not in table["type"]:
        raise BadInput(f"{where}: type must be package/Name, as geometry_msgs/Twist")
    return table


def load_manifest(path: str | Path) -> Manifest:
    """Read a manifest; :class:`BadInput` (one line) when it is not one."""
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except OSError as e:
        raise BadInput(f"cannot read the manifest {p}: {e.strerror}") from None
    except tomllib.TOMLDecodeError as e:
        raise BadInput(f"{p}: not TOML: {e}") from None
    unknown = set(data) - {"actions", "percepts", "status_timeout"}
    if unknown:
        raise BadInput(f"{p}: unknown keys {', '.join(sorted(unknown))}")
    actions: dict[tuple[str, int], ActionEntry] = {}
    for name, table in dict(data.get("actions", {})).items():
        where = f"{p}: actions.{name}"
        t = _entry(where, table)
        fields = _strings(where, t.get("fields", []))
        constants = t.get("set", {})
        if not isinstance(constants, dict):
            raise BadInput(f"{where}: set must be a table of field = value")
        status = t.get("status")
        if status is not None and not isinstance(status, str):
            raise BadInput(f"{where}: status must be a topic name")
        actions[(name, len(fields))] = ActionEntry(
            name, t["topic"], t["type"], fields, tuple(constants.items()), status
        )
    percepts: list[PerceptEntry] = []
    for name, table in dict(data.get("percepts", {})).items():
        where = f"{p}: percepts.{name}"
        t = _entry(where, table)
        digits = t.get("round")
        if digits is not None and (not isinstance(digits, int) or digits < 0):
            raise BadInput(f"{where}: round must be a number of digits")
        percepts.append(
            PerceptEntry(name, t["topic"], t["type"], _strings(where, t.get("fields", [])), digits)
        )
    timeout = data.get("status_timeout", 5.0)
    if not isinstance(timeout, (int, float)) or timeout <= 0:
        raise BadInput(f"{p}: status_timeout must be a positive number of seconds")
    if not actions and not percepts:
        raise BadInput(f"{p}: maps no action and no percept")
    return Manifest(actions, tuple(percepts), float(timeout))


# ---- message fields <-> terms ----------------------------------------------------------


def read_field(msg: Any, path: str) -> Any:
    """The value at a dotted ``path`` of a message (AttributeError when there is none)."""
    value = msg
    for name in path.split("."):
        value = getattr(value, name)
    return value


def set_field(msg: Any, path: str, value: Any) -> None:
    """Set the field at ``path``, converted to the type of its current (default) value:
    ValueError when it does not fit."""
    *parents, last = path.split(".")
    holder = msg
    for name in parents:
        holder = getattr(holder, name)
    setattr(holder, last, _convert(value, getattr(holder, last), path))


def _convert(value: Any, default: Any, path: str) -> Any:
    if isinstance(value, Term):
        value = from_term(value)
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if isinstance(default, bool):
        fits = isinstance(value, bool)
    elif isinstance(default, int):
        fits = number and float(value).is_integer()
        value = int(value) if fits else value
    elif isinstance(default, float):
        fits = number
        value = float(value) if fits else value
    elif isinstance(default, str):
        fits = isinstance(value, str)
    else:
        fits = isinstance(default, (list, tuple, bytes)) and isinstance(value, list)
    if not fits:
        raise ValueError(f"{path}: {value!r} does not fit a {type(default).__name__} field")
    return value


def from_term(term: Term) -> Any:
    """A term as a Python value: a number, true/false, a string (or an atom's name), a list."""
    if isinstance(term, Number):
        return term.value
    if isinstance(term, String):
        return term.value
    if term is TRUE or term == TRUE:
        return True
    if term is FALSE or term == FALSE:
        return False
    if isinstance(term, Struct) and not term.args and not term.annots:
        return term.functor
    if isinstance(term, ListTerm) and term.tail is None:
        return [from_term(t) for t in term.items]
    return format_term(term)


def to_term(value: Any, digits: int | None = None) -> Term:
    """A message field's value as a term (ValueError for a nested message)."""
    if isinstance(value, bool):
        return TRUE if value else FALSE
    if isinstance(value, int):
        return Number(value)
    if isinstance(value, float):
        if digits is not None and math.isfinite(value):
            value = round(value, digits)
            if value == 0:
                value = 0.0  # not -0.0
        return Number(value)
    if isinstance(value, str):
        return String(value)
    if isinstance(value, (bytes, bytearray)):
        return ListTerm(tuple(Number(b) for b in value))
    if isinstance(value, (list, tuple)):
        return ListTerm(tuple(to_term(v, digits) for v in value))
    raise ValueError(f"a {type(value).__name__} is not a value a percept can hold")


# ---- the bridge ------------------------------------------------------------------------


class ManifestBridge(Bridge):
    """The agent's side in manifest mode: percepts from the manifest's topics, actions as the
    manifest's messages; ``inbox`` and ``outbox`` as in SAVI mode."""

    def __init__(
        self,
        transport: Transport,
        manifest: Manifest,
        topics: Topics | None = None,
        log: Callable[[str], None] | None = None,
    ) -> None:
        self.manifest = manifest
        self._latest: dict[str, Struct] = {}
        self._status: dict[str, list[bool]] = {}
        self._status_lock = threading.Condition()
        self._publishers: dict[str, Callable[[Any], None]] = {}
        self._factories: dict[str, Callable[[], Any]] = {}
        super().__init__(transport, topics, log)

    def _connect(self) -> None:
        t = self.transport
        for entry in self.manifest.actions.values():
            self._factories[entry.type] = t.message_type(entry.type)
            self._publishers[entry.topic] = t.typed_publisher(entry.topic, entry.type)
            if entry.status is not None and entry.status not in self._status:
                self._status[entry.status] = []
                t.typed_subscribe(entry.status, "std_msgs/Bool", self._on_status(entry.status))
        for p in self.manifest.percepts:
            t.typed_subscribe(p.topic, p.type, self._on_percept(p))

    def _on_percept(self, entry: PerceptEntry) -> Callable[[Any], None]:
        def receive(msg: Any) -> None:
            try:
                args = tuple(to_term(read_field(msg, f), entry.digits) for f in entry.fields)
            except (AttributeError, ValueError) as e:
                self.problems.report("field", f"{entry.topic}: {e}")
                return
            order = self.manifest.percepts
            with self._lock:
                self._latest[entry.name] = Struct(entry.name, args)
                snapshot = tuple(self._latest[p.name] for p in order if p.name in self._latest)
            self._new_snapshot(snapshot)

        return receive

    def _on_status(self, topic: str) -> Callable[[Any], None]:
        def receive(msg: Any) -> None:
            with self._status_lock:
                self._status[topic].append(bool(getattr(msg, "data", False)))
                self._status_lock.notify_all()

        return receive

    def publish_action(self, action: Struct) -> bool:
        """Publish ``action`` as its manifest says; whether it succeeded."""
        entry = self.manifest.actions.get((action.functor, len(action.args)))
        if entry is None:
            self.problems.report("unknown action", format_term(action))
            return False
        msg = self._factories[entry.type]()
        try:
            for path, value in entry.constants:
                set_field(msg, path, value)
            for path, arg in zip(entry.fields, action.args, strict=True):
                set_field(msg, path, arg)
        except (AttributeError, ValueError) as e:
            self.problems.report("action arguments", f"{format_term(action)}: {e}")
            return False
        if entry.status is None:
            self._publishers[entry.topic](msg)
            self.actions_sent += 1
            return True
        with self._status_lock:
            queue = self._status[entry.status]
            queue.clear()  # answers to earlier actions that came too late
        self._publishers[entry.topic](msg)
        self.actions_sent += 1
        end = time.monotonic() + self.manifest.status_timeout
        with self._status_lock:
            while not queue:
                left = end - time.monotonic()
                if left <= 0:
                    self.problems.report("no status", f"{entry.status} for {format_term(action)}")
                    return False
                self._status_lock.wait(left)
            return queue.pop(0)
