"""The mail delivery robot (models/mail, issue 15): its scenarios run to completion, the checker
proves the bumper and recharge scenarios' properties, mutants of the agent and the authors' UI
are refuted, the paper's defect is the position note, and the authors' own agent runs."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
MAIL = ROOT / "models" / "mail"


def agentbox(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(Path(sys.executable).parent / "agentbox"), *map(str, args)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )


@pytest.mark.parametrize("scenario", ["delivery", "bumper", "recharge", "paper"])
def test_each_scenario_completes(scenario: str) -> None:
    done = agentbox("run", MAIL, "--scenario", scenario, "--no-world")
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    assert "mission complete" in done.stdout


def test_the_run_draws_the_lab_the_heading_and_the_mail() -> None:
    done = agentbox("run", MAIL, "--scenario", "delivery")
    assert ">*b" in done.stdout  # facing east, carrying the letter of a
    assert "carrying the letter a->c" in done.stdout


def test_every_property_holds_in_the_bumper_scenario() -> None:
    done = agentbox("check", MAIL, "--scenario", "bumper", "--all")
    assert done.returncode == 0, done.stdout[-3000:]


def mutant(tmp_path: Path, old: str, new: str) -> Path:
    folder = tmp_path / "mail"
    shutil.copytree(MAIL, folder)
    agent = folder / "agent.asl"
    text = agent.read_text()
    assert old in text
    agent.write_text(text.replace(old, new))
    return folder


BUMPLOW = Path(__file__).parent / "scenarios" / "bumplow.toml"


@pytest.mark.parametrize(
    ("old", "new", "scenario", "prop"),
    [
        # the bumper plan not atomic: a waypoint plan drives on in the middle of the manoeuvre
        ("@bumper[atomic]", "@bumper", "bumper", "bumper-preempts-movement"),
        # no safety(bumper): a low battery read as the robot bumps into the chair goes first
        ("safety(bumper).", "", str(BUMPLOW), "bumper-first"),
        # the resource behaviour removed: the battery of `recharge` is too small for the mission
        (
            '{ include("box/box.asl") }',
            '{ include("box/mission.asl") }\n{ include("box/navigation.asl") }',
            "recharge",
            "battery-never-empty",
        ),
    ],
    ids=["bumper-not-atomic", "no-safety-bumper", "no-resource-behaviour"],
)
def test_mutants_are_refuted(tmp_path: Path, old: str, new: str, scenario: str, prop: str) -> None:
    folder = mutant(tmp_path, old, new)
    done = agentbox("check", folder, "--scenario", scenario, "--property", prop, "--no-world")
    assert done.returncode == 1, done.stdout[-3000:]
    assert f"{prop} is violated" in done.stdout


@pytest.mark.parametrize(("scenario", "prop"), [(str(BUMPLOW), "bumper-first")])
def test_the_shipped_agent_holds_where_the_mutants_fail(scenario: str, prop: str) -> None:
    done = agentbox("check", MAIL, "--scenario", scenario, "--property", prop, "--no-world")
    assert done.returncode == 0, done.stdout[-3000:]


def test_every_property_holds_in_the_recharge_scenario() -> None:
    done = agentbox("check", MAIL, "--scenario", "recharge", "--all", "--no-world")
    assert done.returncode == 0, done.stdout[-3000:]


def test_the_authors_ui_is_refuted_on_resumes_after_recharge() -> None:
    """Item 6: !collectAndDeliverMail sent directly leaves no mission note, so the low battery
    drops nothing, both intentions drive the robot, and the mission, dropped on a failure, is
    never taken up again after recharging (docs/mail.md)."""
    done = agentbox(
        "check", MAIL, "--scenario", "ui-direct", "--property", "resumes-after-recharge",
        "--no-world",
    )  # fmt: skip
    assert done.returncode == 1, done.stdout[-3000:]
    assert "resumes-after-recharge is violated" in done.stdout


def position_perceived(tmp_path: Path) -> Path:
    """The shipped agent with defect D1 of docs/mail.md repaired: the position is taken from
    odometry instead of Listing 22's note."""
    folder = mutant(tmp_path, "      -position(_, _);\n      +position(X, Y);\n", "")
    agent = folder / "agent.asl"
    agent.write_text(agent.read_text() + "\nposition(X, Y) :- odometry(X, Y).\n")
    model = folder / "model.py"
    text = model.read_text()
    line = '    out.append(Struct("position", (Number(x), Number(y))))\n'
    assert line in text
    model.write_text(text.replace(line, ""))
    return folder


def test_the_paper_violations_are_the_position_note(tmp_path: Path) -> None:
    """D1: with the position perceived, position-believed and collected-before-delivered hold
    on `paper`."""
    folder = position_perceived(tmp_path)
    done = agentbox(
        "check", folder, "--scenario", "paper", "--property", "position-believed",
        "--property", "collected-before-delivered", "--no-world",
    )  # fmt: skip
    assert done.returncode == 0, done.stdout[-3000:]


MISSION_PLAN = """+!mission(Goal, Parameters)
   : Goal = collectAndDeliverMail & Parameters = [Sender, Receiver]
   <- +mission(Goal, Parameters);
      !collectAndDeliverMail(Sender, Receiver);
      -mission(Goal, Parameters).
"""

# D2 repaired: a mission the user sends while the robot replenishes or runs another mission
# waits its turn instead of running beside them
ONE_MISSION_AT_A_TIME = """+!mission(Goal, Parameters)[source(user)] : replenishing | mission(_, _)
   <- +queued(Goal, Parameters).

+!mission(Goal, Parameters)
   : Goal = collectAndDeliverMail & Parameters = [Sender, Receiver]
   <- +mission(Goal, Parameters);
      !collectAndDeliverMail(Sender, Receiver);
      -mission(Goal, Parameters);
      !nextMission.

mission(nextMission).
+!nextMission : queued(Goal, Parameters) & not replenishing
   <- -queued(Goal, Parameters); !mission(Goal, Parameters).
+!nextMission.

-replenishing : not mission(_, _) <- !nextMission.
"""


def test_the_other_paper_violations_are_the_missions_side_by_side(tmp_path: Path) -> None:
    """D2: with D1 repaired too and one mission at a time, the four properties that still
    fail on `paper` hold (docs/mail.md)."""
    folder = position_perceived(tmp_path)
    agent = folder / "agent.asl"
    text = agent.read_text()
    assert MISSION_PLAN in text
    agent.write_text(text.replace(MISSION_PLAN, ONE_MISSION_AT_A_TIME))
    props = ["mail-delivered", "bumper-preempts-movement", "bumper-first", "battery-never-empty"]
    before = agentbox(
        "check", position_perceived(tmp_path / "d1"), "--scenario", "paper",
        *(a for p in props for a in ("--property", p)), "--no-world",
    )  # fmt: skip
    assert before.returncode == 1 and before.stdout.count(" violated ") >= 4, before.stdout[-3000:]
    done = agentbox(
        "check", folder, "--scenario", "paper", *(a for p in props for a in ("--property", p)),
        "--no-world",
    )  # fmt: skip
    assert done.returncode == 0, done.stdout[-3000:]


def test_missions_arrive_as_messages_from_the_user(tmp_path: Path) -> None:
    """Item 3: the user interface sends each mission as an achieve message, the second once the
    first letter is delivered, and the robot delivers both."""
    trace = tmp_path / "run.json"
    done = agentbox("run", MAIL, "--scenario", "paper", "--no-world", "--trace", trace)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    steps = json.loads(trace.read_text())["steps"]
    received = [(k, m) for k, s in enumerate(steps) for m in s["messages_received"]]
    assert [(m["from"], m["performative"], m["content"]) for _, m in received] == [
        ("user", "achieve", "mission(collectAndDeliverMail,[a,c])"),
        ("user", "achieve", "mission(collectAndDeliverMail,[c,h])"),
    ]
    second = received[1][0]
    assert any(
        b.startswith("mission(collectAndDeliverMail,[c,h])")
        for s in steps[second:]
        for b in s["beliefs_added"]
    )


SAVI = ROOT / "third_party" / "saviRoomba" / "asl"
AUTHORS = Path(__file__).parent / "scenarios" / "authors.toml"
THEIR_PATH = "/home/pi/create_ws/src/saviRoomba/asl/"


@pytest.mark.skipif(
    not (SAVI / "mailAgent.asl").is_file(), reason="no third_party/saviRoomba (git-ignored)"
)
def test_the_authors_mail_agent_runs_on_the_model(tmp_path: Path) -> None:
    """Item 7: NMAI-lab/saviRoomba's mailAgent.asl and its includes, with the one-line repair
    of obstacleAvoid.asl (`@Bumper [atomic]` -> `@bumper[atomic]`: a label must be an atom, in
    Jason 3.3 too), deliver the letter in the authors' own lab. Their absolute include paths
    are cut to file names here, as -I would find them (model runs do not take -I yet)."""
    folder = tmp_path / "mail"
    shutil.copytree(MAIL, folder)
    for source in SAVI.glob("*.asl"):
        text = source.read_text().replace(THEIR_PATH, "")
        if source.name == "obstacleAvoid.asl":
            assert "@Bumper [atomic]" in text
            text = text.replace("@Bumper [atomic]", "@bumper[atomic]")
        (folder / source.name).write_text(text)
    (folder / "agent.asl").write_text((folder / "mailAgent.asl").read_text())
    done = agentbox("run", folder, "--scenario", AUTHORS, "--no-world")
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    assert "mission complete" in done.stdout
