"""``agentbox ros``: agents on the asynchronous runner, their environment replaced by ROS topics.

For ``.asl`` files and ``.mas2j`` projects the world is whatever publishes ``perceptions`` and
reads ``actions`` (SAVI ROS BDI's translator nodes). For a model folder, the model's world is
started as a ROS node of its own (:class:`WorldNode`) on the same ROS, and the run reports the
mission's outcome as ``agentbox run`` does.
"""

from __future__ import annotations

import io
import signal
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from types import FrameType
from typing import Any, TextIO

from agentbox.errors import BadInput
from agentbox.ros.bridge import Bridge, Topics, Transport, TransportError
from agentbox.ros.environment import BridgeEnvironment, WorldNode
from agentbox.ros.manifest import ManifestBridge, load_manifest
from agentbox.ros.ros1 import Ros1Transport
from agentbox.ros.ros2 import Ros2Transport
from agentbox.runtime.agent import Agent
from agentbox.runtime.commands import write_profile
from agentbox.runtime.models import ModelError, load_model
from agentbox.runtime.profile import Profile
from agentbox.runtime.project import ProjectError, load_project
from agentbox.runtime.runner import Runner, RunOptions, RunResult
from agentbox.semantics.selection import Selection

__all__ = ["open_transport", "ros_command"]


def open_transport(version: int, node: str = "agentbox") -> Transport:
    """A transport on ROS ``version`` (1 or 2); :class:`TransportError` when unreachable."""
    if version == 1:
        return Ros1Transport(node)
    if version == 2:
        return Ros2Transport()
    raise BadInput(f"--ros {version}: use 1 or 2")


@contextmanager
def _terminate_as_interrupt() -> Iterator[None]:
    """SIGTERM ends the run as Ctrl-C does (a clean shutdown, exit status 130)."""

    def handler(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def ros_command(
    target: str,
    *,
    ros: int = 1,
    scenario: str | None = None,
    selection: Selection | None = None,
    max_cycles: int | None = None,
    duration: float | None = None,
    period: float = 0.01,
    settle: int | None = None,
    wait_percepts: float = 10.0,
    seed: int | None = None,
    log_actions: bool = False,
    manifest: str | None = None,
    profile_file: str | None = None,
    quiet: bool = False,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """Run ``target`` over ROS; the exit status as ``agentbox run``'s (model folders: 0 when
    the mission completed). ``manifest``: a TOML file mapping actions and percepts to topics
    and message types (agentbox.ros.manifest) instead of SAVI's topics. ``quiet``: only the
    agents' own output (errors and the count of malformed messages are still reported)."""
    out = out or sys.stdout
    err = err or sys.stderr

    def log(text: str) -> None:
        if not quiet:
            err.write(f"agentbox ros: {text}\n")

    folder = Path(target)
    model_mode = (folder / "model.py").is_file()
    world_env: Any = None
    agents: list[Agent]
    if model_mode:
        try:
            model = load_model(folder)
            chosen = model.scenario(scenario)
            agents = [model.agent(chosen, selection)]
        except ModelError as e:
            raise BadInput(str(e)) from None
        if manifest is not None:
            raise BadInput("--manifest is for .asl files and .mas2j projects")
        world_env = model.environment(chosen)
        out.write(f"{model.name}: scenario {getattr(chosen, 'name', scenario)} over ROS {ros}\n")
    else:
        if scenario is not None:
            raise BadInput("--scenario is for model folders")
        try:
            project = load_project([target], None, selection)
        except ProjectError as e:
            raise BadInput(str(e)) from None
        agents = project.agents
    mapping = load_manifest(manifest) if manifest is not None else None
    profile = Profile(f"{target} over ROS {ros}") if profile_file else None
    try:
        transport = open_transport(ros)
    except TransportError as e:
        raise BadInput(str(e)) from None
    world: WorldNode | None = None
    bridge: Bridge
    try:
        if mapping is not None:
            bridge = ManifestBridge(transport, mapping, Topics(), log)
        else:
            bridge = Bridge(transport, Topics(), log)
    except TransportError as e:  # a message type this ROS does not have
        transport.close()
        raise BadInput(str(e)) from None
    try:
        with _terminate_as_interrupt():
            if world_env is not None:
                world_transport = transport if ros == 1 else open_transport(ros)
                world = WorldNode(
                    world_env, world_transport, agents[0].name, period=period, seed=seed, log=log
                )
                world.start()
            _wait_ready(bridge, world, wait_percepts, log)
            finished: Callable[[], bool] | None = None
            acknowledged: Callable[[], int] | None = None
            if world is not None:
                w = world

                def finished() -> bool:
                    if w.failure is not None:
                        return True
                    # and every message the world sent has reached the runner
                    return bool(w.env.finished()) and bridge.inbox_taken >= w.messages_sent

                def acknowledged() -> int:
                    return w.acknowledged

            env = BridgeEnvironment(
                bridge,
                [a.name for a in agents],
                settle=settle if settle is not None else (2 if world is not None else 0),
                settle_timeout=max(1.0, 20 * period),
                finished=finished,
                acknowledged=acknowledged,
                deadline=time.monotonic() + duration if duration is not None else None,
            )
            options = RunOptions(
                max_cycles=max_cycles
                if max_cycles is not None
                else (10_000 if model_mode else None),
                seed=seed,
                log_actions=log_actions,
                asynchronous=True,
                period=period,
                profile=profile,
            )
            runner = Runner(agents, env, options, out, err)
            for a in agents:
                a.set_agents(None)  # other names are agents elsewhere: their messages go to outbox
            result = runner.run()
    finally:
        if world is not None:
            world.stop()
            if world.transport is not transport:
                world.transport.close()
        bridge.close()
    for m in result.messages:
        err.write(f"agentbox: {m}\n")
    problems = bridge.problems.total + (world.problems.total if world is not None else 0)
    if problems:
        kinds = dict(bridge.problems.counts)
        if world is not None:
            kinds.update(world.problems.counts)
        err.write(
            f"agentbox ros: {problems} malformed messages skipped ("
            + ", ".join(f"{k} {v}" for k, v in sorted(kinds.items()))
            + ")\n"
        )
    if profile is not None and profile_file:
        write_profile(profile, profile_file, err)
    if world is None:
        return 1 if result.failed else 0
    if world.failure is not None:
        err.write(f"agentbox: {world.failure}\n")
    return _report(world, agents[0], result, io.StringIO() if quiet else out)


def _wait_ready(
    bridge: Bridge, world: WorldNode | None, timeout: float, log: Callable[[str], None]
) -> None:
    """Wait (bounded) until the actions topic reaches the world and a first snapshot came:
    SAVI's agent does not reason before it has perceived."""
    end = time.monotonic() + timeout
    if isinstance(bridge, ManifestBridge):
        outputs = sorted({a.topic for a in bridge.manifest.actions.values()})
    else:
        outputs = [bridge.topics.actions]
    for topic in outputs:
        if not bridge.transport.wait_connected(topic, max(0.0, end - time.monotonic())):
            log(f"nobody subscribes to {topic} yet: going on")
    if world is not None and not world.transport.wait_connected(
        world.topics.perceptions, max(0.0, end - time.monotonic())
    ):
        log("the world node reaches no subscriber yet: going on")
    if (
        world is not None
        and world.sends_messages
        and not world.transport.wait_connected(world.topics.inbox, max(0.0, end - time.monotonic()))
    ):
        log("nobody subscribes to the world node's inbox yet: going on")
    if not bridge.wait_snapshot(0, max(0.0, end - time.monotonic())):
        log(f"no perceptions within {timeout:g} s: going on without")


def _report(world: WorldNode, agent: Agent, result: RunResult, out: TextIO) -> int:
    env = world.env
    complete, summary = _outcome(env)
    if world.failure is not None or result.reason == "environment-error":
        complete, summary = False, "mission failed: the environment failed"
    elif result.reason == "max-cycles":
        complete, summary = False, f"the run reached its cycle limit; {summary}"
    stats: dict[str, Any] = {"cycles": agent.cycles}
    statistics = getattr(env, "statistics", None)
    if statistics is not None:
        stats.update(statistics())
    stats["world ticks"] = world.ticks
    out.write("\n" + summary + "\n")
    out.write(", ".join(f"{k} {v}" for k, v in stats.items()) + "\n")
    return 0 if complete and not result.failed else 1


def _outcome(env: Any) -> tuple[bool, str]:
    """The world's outcome: an ``Outcome`` (complete, summary) or a (complete, reason) pair."""
    outcome = getattr(env, "outcome", None)
    if outcome is None:
        return True, "mission complete"
    got = outcome()
    if hasattr(got, "complete"):
        return bool(got.complete), str(got.summary)
    complete, reason = bool(got[0]), str(got[1])
    return complete, "mission complete" if complete else f"mission failed: {reason}"
