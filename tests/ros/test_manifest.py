"""Manifest mode (agentbox/ros/manifest.py), as jason_ros's action and perception manifests
(github jason-lang/jason_ros, jason_ros/src/jason_ros/hw_controller.py): the TOML file read,
fields filled from an action's arguments and read into a percept's, and an agent driving a
small fake robot node (geometry_msgs/Twist in; nav_msgs/Odometry, sensor_msgs/BatteryState and
a std_msgs/Bool status out) over a real ROS 1 master and real DDS."""

from __future__ import annotations

import io
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from agentbox.errors import BadInput
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from agentbox.ros.bridge import Transport
from agentbox.ros.command import open_transport, ros_command
from agentbox.ros.manifest import load_manifest, read_field, set_field, to_term

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

MANIFEST = """
status_timeout = 3.0

[actions.move]
topic = "cmd_vel"
type = "geometry_msgs/Twist"
fields = ["linear.x", "angular.z"]
set = { "linear.y" = 0.0 }
status = "move_status"

[percepts.position]
topic = "odom"
type = "nav_msgs/Odometry"
fields = ["pose.pose.position.x", "pose.pose.position.y"]
round = 2

[percepts.resource]
topic = "battery"
type = "sensor_msgs/BatteryState"
fields = ["percentage"]
round = 2
"""

AGENT = """
!go.
+!go : position(X, _) & X >= 3 <- .print("arrived at ", X); !dock.
+!go : position(X, _) <- move(1, 0.5); !go.
+!go <- .wait(20); !go.
+!dock <- dock.
-!dock <- .print("no dock here").
+resource(P) : P < 0.8 & not warned <- +warned; .print("battery low").
"""


@dataclass
class Vec:
    x: float = 0.0
    y: float = 0.0


@dataclass
class Msg:
    linear: Vec = field(default_factory=Vec)
    count: int = 0
    on: bool = False
    name: str = ""
    values: list[float] = field(default_factory=list)


def test_the_manifest_is_read(tmp_path: Path) -> None:
    path = tmp_path / "robot.toml"
    path.write_text(MANIFEST, encoding="utf-8")
    m = load_manifest(path)
    move = m.actions[("move", 2)]
    assert (move.topic, move.type, move.fields, move.status) == (
        "cmd_vel",
        "geometry_msgs/Twist",
        ("linear.x", "angular.z"),
        "move_status",
    )
    assert [p.name for p in m.percepts] == ["position", "resource"]
    assert m.status_timeout == 3.0


@pytest.mark.parametrize(
    "text",
    [
        "[actions.move]\ntype = 'geometry_msgs/Twist'\n",  # no topic
        "[actions.move]\ntopic = 'a'\ntype = 'Twist'\n",  # no package
        "[percepts.p]\ntopic = 'a'\ntype = 'a/B'\nfields = 'x'\n",  # not a list
        "[robot]\n",  # unknown key
        "not = toml = at all",
        "",  # maps nothing
    ],
)
def test_a_bad_manifest_is_bad_input(tmp_path: Path, text: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(BadInput):
        load_manifest(path)


def test_fields_from_and_to_terms() -> None:
    msg = Msg()
    set_field(msg, "linear.x", parse_term("1"))
    set_field(msg, "count", parse_term("3"))
    set_field(msg, "on", parse_term("true"))
    set_field(msg, "name", parse_term("north"))  # an atom fills a string by its name
    set_field(msg, "values", parse_term("[1, 2.5]"))
    assert msg == Msg(Vec(1.0, 0.0), 3, True, "north", [1, 2.5])
    assert isinstance(msg.linear.x, float)
    for path, bad in [("count", "1.5"), ("on", "1"), ("linear.x", '"a"'), ("linear.q", "1")]:
        with pytest.raises((ValueError, AttributeError)):
            set_field(msg, path, parse_term(bad))
    assert format_term(to_term(read_field(msg, "linear.x"))) == format_term(parse_term("1.0"))
    assert format_term(to_term(0.123456, 2)) == "0.12"
    assert format_term(to_term([1, True, "s"])) == '[1,true,"s"]'
    with pytest.raises(ValueError):
        to_term(Vec())


class FakeRobot:
    """A robot node: each Twist moves it linear.x along x (and drains its battery); it
    publishes its odometry and battery every 20 ms and, after each move, a status."""

    def __init__(self, transport: Transport) -> None:
        self.t = transport
        self.x = 0.0
        self.twists: list[tuple[float, float, float]] = []
        self.odometry = transport.message_type("nav_msgs/Odometry")
        self.battery = transport.message_type("sensor_msgs/BatteryState")
        self.boolean = transport.message_type("std_msgs/Bool")
        self.pub_odom = transport.typed_publisher("odom", "nav_msgs/Odometry")
        self.pub_battery = transport.typed_publisher("battery", "sensor_msgs/BatteryState")
        self.pub_status = transport.typed_publisher("move_status", "std_msgs/Bool")
        transport.typed_subscribe("cmd_vel", "geometry_msgs/Twist", self.on_twist)
        self.lock = threading.Lock()
        self.stop = threading.Event()

    def publish(self) -> None:
        with self.lock:
            odom: Any = self.odometry()
            odom.pose.pose.position.x = self.x
            odom.pose.pose.position.y = 0.25
            battery: Any = self.battery()
            battery.percentage = 1.0 - 0.1 * len(self.twists)
        self.pub_odom(odom)
        self.pub_battery(battery)

    def on_twist(self, msg: Any) -> None:
        with self.lock:
            self.twists.append((msg.linear.x, msg.linear.y, msg.angular.z))
            self.x += msg.linear.x
        self.publish()
        status: Any = self.boolean()
        status.data = True
        self.pub_status(status)

    def run(self) -> None:
        while not self.stop.wait(0.02):
            self.publish()


def test_an_agent_drives_a_robot_through_a_manifest(
    ros: tuple[int, dict[str, str]], tmp_path: Path
) -> None:
    version, _ = ros
    manifest = tmp_path / "robot.toml"
    manifest.write_text(MANIFEST, encoding="utf-8")
    asl = tmp_path / "driver.asl"
    asl.write_text(AGENT, encoding="utf-8")
    robot = FakeRobot(open_transport(version, "robot"))
    clock = threading.Thread(target=robot.run, daemon=True)
    clock.start()
    out, err = io.StringIO(), io.StringIO()
    try:
        code = ros_command(
            str(asl), ros=version, manifest=str(manifest), duration=2.0, out=out, err=err
        )
    finally:
        robot.stop.set()
        clock.join(timeout=2)
        robot.t.close()
    assert code == 0, err.getvalue()
    text = out.getvalue()
    assert "[driver] arrived at " in text, text + err.getvalue()
    assert "[driver] no dock here" in text  # an action not in the manifest fails
    assert "[driver] battery low" in text
    assert len(robot.twists) >= 3
    assert set(robot.twists) == {(1.0, 0.0, 0.5)}
    assert "skipped a malformed message (unknown action)" in err.getvalue()
