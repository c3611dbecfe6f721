"""Robustness over real ROS: an agent survives a restarted ROS 1 master (a new rosmaster on the
same port: the agent's topics are registered with it again, so a translator node started then
reaches the agent), and a topic the bridge uses, published by another node with another message
type, is reported once per topic as a malformed message, the agent going on."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from agentbox.lang.printer import format_term
from agentbox.ros.bridge import Bridge, Topics
from agentbox.ros.command import open_transport
from agentbox.ros.manifest import ManifestBridge, load_manifest

from .conftest import Master

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

AGENT = "+go(N) <- move(N).\n"

# a translator node in a process of its own: publishes the snapshot argv[2] until the action
# argv[1] comes back on `actions` (at most argv[3] seconds); exit status 0 when it did
TRANSLATOR = """
import sys, time
from agentbox.ros.ros1 import Ros1Transport
want, snapshot, timeout = sys.argv[1], sys.argv[2], float(sys.argv[3])
t = Ros1Transport("translator")
got = []
t.subscribe("actions", got.append)
perceive = t.publisher("perceptions")
end = time.monotonic() + timeout
while want not in got and time.monotonic() < end:
    perceive(snapshot)
    time.sleep(0.05)
t.close()
print("got " + want if want in got else "no " + want + ", only " + repr(got), flush=True)
sys.exit(0 if want in got else 1)
"""

# a node in a process of its own publishing `perceptions` as std_msgs/Int32 and `odom` as
# std_msgs/String (ROS argv[1]) until its stdin closes
WRONG_TYPES = """
import sys, threading
from agentbox.ros.command import open_transport
t = open_transport(int(sys.argv[1]), "wrong")
numbers = t.typed_publisher("perceptions", "std_msgs/Int32")
texts = t.typed_publisher("odom", "std_msgs/String")
Int32, String = t.message_type("std_msgs/Int32"), t.message_type("std_msgs/String")
done = threading.Event()
threading.Thread(target=lambda: (sys.stdin.read(), done.set()), daemon=True).start()
print("ready", flush=True)
while not done.wait(0.05):
    n, s = Int32(), String()
    n.data, s.data = 7, "go(7)"
    numbers(n)
    texts(s)
t.close()
"""

MANIFEST = """
[percepts.position]
topic = "odom"
type = "nav_msgs/Odometry"
fields = ["pose.pose.position.x", "pose.pose.position.y"]
"""


def _translate(env: dict[str, str], want: str, snapshot: str) -> str:
    """Run a translator node until it got ``want`` back (bounded); its report."""
    done = subprocess.run(
        [sys.executable, "-c", TRANSLATOR, want, snapshot, "15"],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=40,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout.strip()


def test_an_agent_survives_a_restarted_ros1_master(own_master: Master, tmp_path: Path) -> None:
    env = {**os.environ, **own_master.env}
    asl = tmp_path / "robot.asl"
    asl.write_text(AGENT, encoding="utf-8")
    own_master.start()
    agent = subprocess.Popen(
        [sys.executable, "-m", "agentbox.cli", "ros", str(asl), "--ros", "1"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        cwd=ROOT,
    )
    try:
        assert _translate(env, "move(1)", "go(1)") == "got move(1)"
        own_master.stop()  # the master dies; a new one comes up on the same port
        time.sleep(1.0)
        own_master.start()
        # a node started now finds the agent only if its topics are registered again
        assert _translate(env, "move(2)", "go(2)") == "got move(2)"
        assert agent.poll() is None
    finally:
        agent.send_signal(signal.SIGTERM)
        try:
            _, err = agent.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            agent.kill()
            agent.communicate()
            pytest.fail("agentbox ros did not stop on SIGTERM")
    assert agent.returncode == 130, err
    assert err.count("the ROS master restarted: reconnected") == 1, err
    assert "is gone: waiting for it" in err


def test_a_wrong_message_type_is_reported_once_per_topic(
    ros: tuple[int, dict[str, str]], tmp_path: Path
) -> None:
    version, ros_env = ros
    path = tmp_path / "robot.toml"
    path.write_text(MANIFEST, encoding="utf-8")
    wrong = subprocess.Popen(
        [sys.executable, "-c", WRONG_TYPES, str(version)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, **ros_env},
        cwd=ROOT,
    )
    logs: list[str] = []
    savi = Bridge(open_transport(version, "agent"), Topics(), logs.append)
    mapped = ManifestBridge(
        open_transport(version, "agent"), load_manifest(path), Topics(), logs.append
    )
    good = open_transport(version, "translator")
    perceive = good.publisher("perceptions")
    try:
        assert wrong.stdout is not None and wrong.stdout.readline().strip() == "ready"
        end = time.monotonic() + 15
        while time.monotonic() < end and not (
            savi.problems.counts["message type"] and mapped.problems.counts["message type"]
        ):
            time.sleep(0.05)
        time.sleep(1.0)  # more looks and more messages of the wrong node: still once per topic
        assert savi.problems.counts["message type"] == 1, logs
        assert mapped.problems.counts["message type"] == 1, logs
        # the agent's side goes on: a right publisher's perceptions arrive
        stop = threading.Event()

        def feed() -> None:
            while not stop.wait(0.05):
                perceive("go(1)")

        feeder = threading.Thread(target=feed, daemon=True)
        feeder.start()
        try:
            assert savi.wait_snapshot(0, 10)
        finally:
            stop.set()
            feeder.join(timeout=2)
        assert [format_term(p) for p in savi.latest_percepts() or ()] == ["go(1)"]
    finally:
        if wrong.stdin is not None:
            wrong.stdin.close()
        try:
            wrong.wait(timeout=10)
        except subprocess.TimeoutExpired:
            wrong.kill()
            wrong.wait()
        good.close()
        savi.close()
        mapped.close()
    type_lines = [line for line in logs if "(message type)" in line]
    int32 = "std_msgs/Int32" if version == 1 else "std_msgs/msg/Int32"
    string = "std_msgs/String" if version == 1 else "std_msgs/msg/String"
    assert any(
        line.startswith("skipped a malformed message (message type): perceptions: ")
        and int32 in line
        for line in type_lines
    ), logs
    assert any("odom: " in line and string in line for line in type_lines), logs
    assert len(type_lines) == 2, logs
