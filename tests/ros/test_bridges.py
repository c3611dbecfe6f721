"""The bridge over a real ROS 1 master and real DDS on loopback: a translator node of the test's
own publishes perceptions and inbox messages and checks the actions and the outbox (SAVI ROS
BDI's topics, github NMAI-lab/savi_ros_bdi ros_connectors/*.java); the grid world as a ROS node
completes the paper's mission with the outcome of the synchronous run; SIGTERM is a clean stop."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from agentbox.ros.bridge import Transport
from agentbox.ros.command import open_transport, ros_command
from agentbox.runtime.commands import run_command

ROOT = Path(__file__).resolve().parents[2]
# rospy (Debian's) uses a threading name Python deprecates
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

AGENT = """
+go(N) <- move(N).
+hello(X)[source(S)] <- .print("hello ", X, " from ", S); .send(bob, tell, thanks(X)).
"""


class Translator:
    """The test's node: publishes perceptions and inbox messages, records actions and outbox."""

    def __init__(self, transport: Transport) -> None:
        self.transport = transport
        self.actions: list[str] = []
        self.outbox: list[str] = []
        self.perceive = transport.publisher("perceptions")
        self.inbox = transport.publisher("inbox")
        transport.subscribe("actions", self.actions.append)
        transport.subscribe("outbox", self.outbox.append)
        self.stop = threading.Event()

    def feed(self) -> None:
        """Perceptions every 20 ms (one malformed), a message once the agent has acted."""
        sent = False
        while not self.stop.wait(0.02):
            self.perceive("go(7) bad(")
            if self.actions and not sent:
                self.inbox("<m1,carol,tell,robot,hello(42)>")
                self.inbox("<m2,carol,shout,robot,hello(1)>")
                sent = True


def test_an_agent_over_savi_topics(ros: tuple[int, dict[str, str]], tmp_path: Path) -> None:
    version, _ = ros
    asl = tmp_path / "robot.asl"
    asl.write_text(AGENT, encoding="utf-8")
    translator = Translator(open_transport(version, "translator"))
    feeder = threading.Thread(target=translator.feed, daemon=True)
    feeder.start()
    out, err = io.StringIO(), io.StringIO()
    try:
        code = ros_command(str(asl), ros=version, duration=2.0, out=out, err=err)
    finally:
        translator.stop.set()
        feeder.join(timeout=2)
        translator.transport.close()
    assert code == 0, err.getvalue()
    assert translator.actions[:1] == ["move(7)"]
    assert len(translator.actions) == 1  # +go(7) once: the same snapshot adds nothing new
    assert "[robot] hello 42 from carol" in out.getvalue()
    assert [m.split(",", 1)[1] for m in translator.outbox] == ["robot,tell,bob,thanks(42)>"]
    log = err.getvalue()
    assert log.count("skipped a malformed message (percept)") == 1, log
    assert "skipped a malformed message (performative)" in log
    assert "malformed messages skipped (" in log


def test_the_asynchronous_grid_completes_its_mission(ros: tuple[int, dict[str, str]]) -> None:
    version, _ = ros
    sync = io.StringIO()
    assert (
        run_command([str(ROOT / "models/grid")], scenario="paper", out=sync, err=io.StringIO()) == 0
    )
    out, err = io.StringIO(), io.StringIO()
    code = ros_command(str(ROOT / "models/grid"), ros=version, scenario="paper", out=out, err=err)
    assert code == 0, out.getvalue() + err.getvalue()
    text = out.getvalue()
    assert "mission complete" in text
    expected = sync.getvalue().strip().splitlines()[-1].split(", ")[1:]  # not the cycles
    assert text.strip().splitlines()[-1].split(", ")[1:-1] == expected


def test_the_mail_robot_takes_its_missions_from_the_inbox(ros: tuple[int, dict[str, str]]) -> None:
    """The mail model's user interface sends each mission on ``inbox`` (SAVI's message format,
    as the authors' UI node did); the robot delivers both letters of `paper`."""
    version, _ = ros
    out, err = io.StringIO(), io.StringIO()
    code = ros_command(str(ROOT / "models/mail"), ros=version, scenario="paper", out=out, err=err)
    assert code == 0, out.getvalue() + err.getvalue()
    assert "mission complete: 2 letter(s) delivered" in out.getvalue()


def test_quiet_keeps_only_the_agents_own_output(ros2: dict[str, str]) -> None:
    out, err = io.StringIO(), io.StringIO()
    code = ros_command(
        str(ROOT / "models/grid"), ros=2, scenario="paper", quiet=True, out=out, err=err
    )
    assert code == 0, out.getvalue() + err.getvalue()
    assert "mission complete" not in out.getvalue()
    assert "agentbox ros:" not in err.getvalue()


def test_sigterm_stops_cleanly(ros2: dict[str, str], tmp_path: Path) -> None:
    asl = tmp_path / "robot.asl"
    asl.write_text(AGENT, encoding="utf-8")
    proc = subprocess.Popen(
        [sys.executable, "-m", "agentbox.cli", "ros", str(asl), "--ros", "2"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env={**os.environ, **ros2},
        text=True,
    )
    time.sleep(2.0)
    assert proc.poll() is None
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("agentbox ros did not stop on SIGTERM")
    assert proc.returncode == 130, err
    assert "interrupted" in err
