"""Real ROS for the tests: a ``rosmaster`` on 127.0.0.1 (a free port, ROS_HOME in a temporary
folder) and DDS on the loopback interface only (a CycloneDDS configuration, a random domain).

rospy allows one node per process, bound to the master it first met: so the master is one
for the whole session. Both are skipped (with the reason) when not installed; ``make test``
installs them (Makefile system-deps, the ``ros`` extra).
"""

from __future__ import annotations

import os
import random
import shutil
import socket
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from agentbox.ros.bridge import TransportError
from agentbox.ros.ros1 import import_rospy
from agentbox.ros.ros2 import HAVE_CYCLONEDDS

DDS_CONFIG = """<?xml version="1.0" encoding="UTF-8" ?>
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
"""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _set(env: dict[str, str]) -> dict[str, str | None]:
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    return old


def _restore(old: dict[str, str | None]) -> None:
    for k, v in old.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


class Master:
    """A ``rosmaster`` process of a test's own on 127.0.0.1:``port``, started and stopped at
    will (a restart is a new process on the same port); ``env`` reaches it."""

    def __init__(self, rosmaster: str, port: int, env: dict[str, str]) -> None:
        self.rosmaster = rosmaster
        self.port = port
        self.env = env
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self) -> None:
        self.proc = subprocess.Popen(
            [self.rosmaster, "--core", "-p", str(self.port)],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env={**os.environ, **self.env},
        )
        deadline = time.monotonic() + 15
        while True:
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=0.5).close()
                return
            except OSError:
                if time.monotonic() > deadline or self.proc.poll() is not None:
                    self.stop()
                    pytest.fail("rosmaster did not start")
                time.sleep(0.05)

    def stop(self) -> None:
        if self.proc is None:
            return
        self.proc.terminate()
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=5)
        self.proc = None


def _rosmaster() -> str:
    """The rosmaster program (the test is skipped, with the reason, without ROS 1)."""
    rosmaster = shutil.which("rosmaster")
    try:
        import_rospy()
    except TransportError as e:
        pytest.skip(str(e))
    if rosmaster is None:
        pytest.skip("rosmaster is not installed (Debian package python3-rosmaster)")
    return rosmaster


def _master_env(home: Path, port: int) -> dict[str, str]:
    return {
        "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
        "ROS_IP": "127.0.0.1",
        "ROS_HOME": str(home),
    }


@pytest.fixture(scope="session")
def ros1(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, str]]:
    """A rosmaster for the session; the environment variables that reach it."""
    rosmaster = _rosmaster()
    port = _free_port()
    env = _master_env(tmp_path_factory.mktemp("ros_home"), port)
    old = _set(env)
    master = Master(rosmaster, port, env)
    try:
        master.start()
        yield env
    finally:
        master.stop()
        _restore(old)


@pytest.fixture
def own_master(tmp_path: Path) -> Iterator[Master]:
    """A rosmaster of the test's own, not started yet, on a free port (for nodes in other
    processes: this process's rospy node stays with the session's master); stopped after."""
    rosmaster = _rosmaster()
    port = _free_port()
    home = tmp_path / "ros_home"
    home.mkdir()
    master = Master(rosmaster, port, _master_env(home, port))
    try:
        yield master
    finally:
        master.stop()


@pytest.fixture(scope="session")
def ros2(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, str]]:
    """DDS on loopback, a random domain; the environment variables that set it."""
    if not HAVE_CYCLONEDDS:
        pytest.skip("cyclonedds is not installed (pip install 'agentbox[ros]')")
    config = Path(tmp_path_factory.mktemp("dds")) / "cyclonedds.xml"
    config.write_text(DDS_CONFIG, encoding="utf-8")
    env = {
        "CYCLONEDDS_URI": config.as_uri(),
        "ROS_DOMAIN_ID": str(random.randint(100, 200)),
    }
    old = _set(env)
    try:
        yield env
    finally:
        _restore(old)


@pytest.fixture(params=[1, 2], ids=["ros1", "ros2"])
def ros(request: pytest.FixtureRequest) -> tuple[int, dict[str, str]]:
    """Each ROS in turn: (version, its environment variables)."""
    version = int(request.param)
    env = request.getfixturevalue("ros1" if version == 1 else "ros2")
    return version, env
