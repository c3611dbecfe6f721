"""Round trip percept → action over ROS 1 and ROS 2: median and 99th percentile latency, and
messages/s, on this machine.

    python benchmarks/bench_ros.py [--ros 1|2|both] [--samples N] [--period S]

A translator node publishes ``go(I)`` on ``perceptions`` and times the ``move(I)`` the agent
(``+go(N) <- move(N).`` on the asynchronous runner, through the bridge) publishes on
``actions``; then it sends a burst of snapshots and counts how many the bridge receives per
second. ROS 1 gets a rosmaster of its own on a free port (ROS_HOME in a temporary folder),
ROS 2 DDS on loopback in a random domain. Nothing is asserted: this prints a table.
"""

from __future__ import annotations

import argparse
import io
import os
import random
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from agentbox.ros.bridge import Bridge
from agentbox.ros.command import open_transport, ros_command

AGENT = "+go(N) <- move(N).\n"
DDS = """<?xml version="1.0" encoding="UTF-8" ?>
<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any"><General>
<Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast>
</General><Discovery><ParticipantIndex>auto</ParticipantIndex>
<Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>
"""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def measure(version: int, samples: int, period: float, folder: Path) -> dict[str, float]:
    asl = folder / "robot.asl"
    asl.write_text(AGENT, encoding="utf-8")
    translator = open_transport(version, "bench")
    arrived: dict[str, float] = {}
    got = threading.Event()

    def on_action(text: str) -> None:
        arrived[text] = time.perf_counter()
        got.set()

    perceive = translator.publisher("perceptions")
    translator.subscribe("actions", on_action)
    agent = threading.Thread(
        target=ros_command,
        args=(str(asl),),
        kwargs={
            "ros": version,
            "period": period,
            "duration": None,
            "out": io.StringIO(),
            "err": io.StringIO(),
            "max_cycles": None,
        },
        daemon=True,
    )
    # the agent runs until the process ends
    agent.start()
    translator.wait_connected("perceptions", 10)
    perceive("warmup(0)")
    time.sleep(0.5)
    latencies = []
    for i in range(samples):
        got.clear()
        sent = time.perf_counter()
        perceive(f"go({i})")
        if got.wait(2.0) and f"move({i})" in arrived:
            latencies.append(arrived[f"move({i})"] - sent)
        time.sleep(period)
    # throughput: a bridge of our own receives a burst of snapshots
    listener = Bridge(open_transport(version, "bench_rx"))
    translator.wait_connected("perceptions", 10)
    time.sleep(0.3)
    n = 5000
    start = time.perf_counter()
    base = listener.snapshots
    for i in range(n):
        perceive(f"p({i}) q({i})")
    while listener.snapshots - base < n and time.perf_counter() - start < 20:
        time.sleep(0.001)
    elapsed = time.perf_counter() - start
    rate = (listener.snapshots - base) / elapsed
    listener.close()
    translator.close()
    latencies.sort()
    p99 = latencies[min(len(latencies) - 1, int(0.99 * len(latencies)))] if latencies else 0.0
    return {
        "samples": len(latencies),
        "median_ms": statistics.median(latencies) * 1000 if latencies else float("nan"),
        "p99_ms": p99 * 1000,
        "msgs_per_s": rate,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ros", choices=["1", "2", "both"], default="both")
    ap.add_argument("--samples", type=int, default=300)
    ap.add_argument("--period", type=float, default=0.001)
    args = ap.parse_args()
    versions = [1, 2] if args.ros == "both" else [int(args.ros)]
    folder = Path(tempfile.mkdtemp(prefix="bench_ros_"))
    master = None
    rows = []
    try:
        if 2 in versions:
            (folder / "dds.xml").write_text(DDS, encoding="utf-8")
            os.environ["CYCLONEDDS_URI"] = (folder / "dds.xml").as_uri()
            os.environ["ROS_DOMAIN_ID"] = str(random.randint(100, 200))
        if 1 in versions:
            port = _free_port()
            os.environ.update(
                ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1", ROS_HOME=str(folder)
            )
            master = subprocess.Popen(
                ["rosmaster", "--core", "-p", str(port)],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            time.sleep(1.5)
        for v in versions:
            rows.append((v, measure(v, args.samples, args.period, folder)))
    finally:
        if master is not None:
            master.terminate()
            master.wait(timeout=5)
    print(f"round trip percept -> action (runner period {args.period * 1000:g} ms)")
    print(f"{'ROS':<5}{'samples':>8}{'median ms':>11}{'p99 ms':>9}{'msgs/s':>10}")
    for v, r in rows:
        print(
            f"{v:<5}{r['samples']:>8.0f}{r['median_ms']:>11.2f}{r['p99_ms']:>9.2f}"
            f"{r['msgs_per_s']:>10.0f}"
        )
    sys.stdout.flush()
    os._exit(0)  # the agent threads run until the process ends


if __name__ == "__main__":
    main()
