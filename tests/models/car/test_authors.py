"""The authors' own car agent (github.com/NMAI-lab/AirSimNavigatingCar,
``asl/AgentInABox/carController.asl`` and the files it includes by absolute Windows paths) runs
unchanged on models/car with ``agentbox run --agent FILE -I DIR`` and reaches its destination.

Their code is not in this repository. Bring the repository's ``asl/`` folder (with the ``fetch``
tool or ``git clone``) into ``$AGENTBOX_AUTHORS_SOURCES/AirSimNavigatingCar/asl/`` (default:
``third_party/`` at the project's root); without it these tests are skipped.

What it does (their map, their one-way roads, their plans):

- The agent brings its own map (``AgentInABox/map.asl``: post1 … post5, ``possible`` one way
  only, post5 4.6 m east of where ``asl/map.asl`` puts it), so each scenario is run with
  ``[agent] map = false``: the agent is told the goal and not our map (told both, it would hold
  two places for post5, and its ``nearestLocation`` would name post5 at post1). Their
  ``navigation.range``/``bearing`` are called by their Java package's name, which
  models/car/actions.py registers too.
- ``mission`` (post1 to post3): it arrives, by post2 and post5, as our agent does.
- ``paper``: it hits the parked car. carController.asl includes ``obstacleAvoidStopper.asl``,
  whose plan needs a belief ``obstacleStop`` nothing gives it (the steering plan of Listing 15
  is commented out there): the version on GitHub does not avoid obstacles. With the include it
  comments out (``obstacleAvoid.asl``, Listing 15) in its place, it steers round the parked car
  and arrives.
- ``lane-keep`` (post4 to post1): it never moves. Their ``nearestLocation`` rule takes a post
  nearer than *some* other post: from post4 that is post1, the first post listed, 177 m away. So
  A* plans from post1 to post1, a route with no ``drive`` step, and ``!navigate`` adopts itself
  again, for ever (the run ends at its cycle limit). Their map, with ``possible(post2, post4)``
  but no ``possible(post4, post2)``, would have had no route from post4 either.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from agentbox.cli import main

ROOT = Path(__file__).resolve().parents[3]
CAR = ROOT / "models" / "car"
SOURCES = Path(os.environ.get("AGENTBOX_AUTHORS_SOURCES", ROOT / "third_party"))
AIB = SOURCES / "AirSimNavigatingCar" / "asl" / "AgentInABox"
CONTROLLER = AIB / "carController.asl"
THEIR_FOLDER = "D:/Local Documents/ROS_Workspaces/AirSimNavigatingCar/asl/AgentInABox/"

pytestmark = pytest.mark.skipif(
    not CONTROLLER.is_file(),
    reason=f"the authors' sources are not in {AIB} (NMAI-lab/AirSimNavigatingCar; see this "
    "module's docstring, or set AGENTBOX_AUTHORS_SOURCES)",
)


def their_scenario(name: str, into: Path) -> Path:
    """The shipped scenario ``name``, with the agent told no map (it brings its own)."""
    text = (CAR / "scenarios" / f"{name}.toml").read_text(encoding="utf-8")
    path = into / f"{name}.toml"
    path.write_text(text + "\n[agent]\nmap = false\n", encoding="utf-8")
    return path


def drive(
    capsys: pytest.CaptureFixture[str], name: str, into: Path, agent: Path = CONTROLLER
) -> tuple[int, list[str], str]:
    """``agentbox run models/car`` with their agent and their folder as the include path:
    (exit status, the actions taken, the closing summary line)."""
    capsys.readouterr()
    args = ["run", str(CAR), "--scenario", str(their_scenario(name, into))]
    args += ["--agent", str(agent), "-I", str(AIB), "--no-world", "--log-actions"]
    try:
        main([*args, "--max-cycles", "1500"])
        code = 0
    except SystemExit as e:
        code = int(e.code or 0)
    got = capsys.readouterr()
    assert "Traceback" not in got.err, got.err
    lines = got.out.rstrip().splitlines()
    actions = [line.split("ACTION: ", 1)[1] for line in lines if "] ACTION: " in line]
    return code, actions, lines[-1]


def test_their_includes_are_absolute_windows_paths() -> None:
    """What -I is for: their own folder is named in every include, as it was on their disk."""
    text = CONTROLLER.read_text(encoding="utf-8")
    assert f'{{ include("{THEIR_FOLDER}obstacleAvoidStopper.asl") }}' in text
    assert text.count(f'include("{THEIR_FOLDER}') == 8


def test_without_the_include_path_their_agent_is_bad_input_at_its_first_include(
    capsys: pytest.CaptureFixture[str],
) -> None:
    capsys.readouterr()
    with pytest.raises(SystemExit) as e:
        main(["run", str(CAR), "--scenario", "mission", "--agent", str(CONTROLLER)])
    first = capsys.readouterr().err.splitlines()[0]
    assert e.value.code == 2
    assert "carController.asl:27:1: cannot find the included file" in first
    assert "obstacleAvoidStopper.asl" in first


def test_their_agent_drives_the_mission_to_post3(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, actions, summary = drive(capsys, "mission", tmp_path)
    assert code == 0, summary
    assert summary.startswith("cycles ") and "arrived yes" in summary
    assert summary.endswith("collisions 0")
    assert actions[:2] == ["steering(-0.003045767944143463)", "setSpeed(8)"]
    assert actions.count("setSpeed(0)") == 3  # at post2, post5 and post3


def test_their_agent_does_not_avoid_the_parked_car(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, actions, summary = drive(capsys, "paper", tmp_path)
    assert code == 1 and "collisions 1" in summary
    assert "steering(-0.3)" not in actions


def test_with_the_avoidance_they_commented_out_it_steers_round_and_arrives(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Their controller with obstacleAvoid.asl (Listing 15) included instead of the stopper."""
    text = CONTROLLER.read_text(encoding="utf-8")
    stopper = f'{{ include("{THEIR_FOLDER}obstacleAvoidStopper.asl") }}'
    avoid = f'//{{ include("{THEIR_FOLDER}obstacleAvoid.asl") }}'
    assert stopper in text and avoid in text
    agent = tmp_path / "carController.asl"
    agent.write_text(text.replace(stopper, "").replace(avoid, avoid[2:]), encoding="utf-8")
    code, actions, summary = drive(capsys, "paper", tmp_path, agent)
    assert code == 0, summary
    assert "steering(-0.3)" in actions and "arrived yes" in summary
    assert summary.endswith("collisions 0")


def test_their_nearest_post_rule_plans_from_the_wrong_post(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, actions, summary = drive(capsys, "lane-keep", tmp_path)
    assert code == 1 and actions == []
    assert summary.startswith("cycles 1500,") and "arrived no" in summary


def test_a_check_of_their_agent_proves_it_arrives(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """``agentbox check`` takes their agent and include path too: on the mission it arrives and
    never hits or leaves the road (no parked car there)."""
    capsys.readouterr()
    args = ["check", str(CAR), "--scenario", str(their_scenario("mission", tmp_path))]
    args += ["--agent", str(CONTROLLER), "-I", str(AIB), "--property", "arrives"]
    args += ["--property", "no-collision", "--property", "stays-on-road"]
    try:
        main(args)
        code = 0
    except SystemExit as e:
        code = int(e.code or 0)
    out = capsys.readouterr().out
    assert code == 0, out
    rows = {line.split()[0]: line.split() for line in out.splitlines() if line}
    assert [rows[p][1] for p in ("arrives", "no-collision", "stays-on-road")] == ["holds"] * 3
    assert (rows["arrives"][2], rows["no-collision"][2]) == ("432", "434")
