"""agentbox check on the car: every property of models/car/car.props holds on the paper
scenario (with a parked car that may appear at any of three spots), and each faulty variant of
the agent is refuted by one of them, its counterexample replaying on the runtime."""

from __future__ import annotations

import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from agentbox.runtime.models import load_model
from agentbox.verify.checking import check_property
from agentbox.verify.explain import explain
from agentbox.verify.properties import load_properties
from agentbox.verify.replay import replay_on_runtime

CAR = Path(__file__).resolve().parents[3] / "models" / "car"
PROPS = {p.name: p for p in load_properties(CAR / "car.props")}

# reachable states of each property's check on `paper` (the last-step features each formula
# needs split states alike; `arrives`, a liveness property, is checked on its own product)
STATES = {
    "avoidance-preempts-driving": 1282,
    "no-collision": 1282,
    "stays-on-road": 1282,
    "stops-at-destination": 1282,
    "arrives": 1278,
}


def test_the_library_has_the_five_properties_of_the_issue() -> None:
    assert list(PROPS) == list(STATES)


@pytest.mark.parametrize("name", list(STATES))
def test_every_property_holds_on_paper(name: str) -> None:
    model = load_model(CAR)
    v = check_property(model, model.scenario("paper"), PROPS[name])
    assert v.result.holds, f"{name}: {v.result}"
    assert v.result.states == STATES[name]


def test_a_copy_elsewhere_under_another_name_still_checks(tmp_path: Path) -> None:
    """The folder is self-contained: copied away from the project and renamed, in a process of
    its own (so the copy's actions.py gives navigation.range), its only .props file is found
    and the check explores the same states."""
    copy = tmp_path / "elsewhere" / "mycar"
    shutil.copytree(CAR, copy, ignore=shutil.ignore_patterns("__pycache__"))
    command = [str(Path(sys.executable).parent / "agentbox"), "check", str(copy)]
    command += ["--scenario", "paper", "--property", "no-collision", "--property", "arrives"]
    done = subprocess.run(
        command,
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    rows = {line.split()[0]: line.split() for line in done.stdout.splitlines() if line}
    for name in ("no-collision", "arrives"):
        assert rows[name][1] == "holds" and rows[name][2] == f"{STATES[name]:,}"


@dataclass(frozen=True)
class Mutant:
    name: str
    fault: str
    find: str
    replace: str
    refuted_by: str


MUTANTS = [
    Mutant(
        "obstacle-not-atomic",
        "the avoidance plan is not [atomic]: the waypoint intention may take its step first",
        "@obstacleAvoidance[atomic]\n",
        "@obstacleAvoidance\n",
        "avoidance-preempts-driving",
    ),
    Mutant(
        "no-safety-obstacle",
        "no safety(obstacle): the obstacle event is only the box's map(obstacle)",
        "safety(obstacle).\n",
        "",
        "avoidance-preempts-driving",
    ),
    Mutant(
        "threshold-2-m",
        "the avoidance waits until the parked car is within 2 m",
        "+obstacle(Distance) : Distance < 5 <-",
        "+obstacle(Distance) : Distance < 2 <-",
        "no-collision",
    ),
]


def build(mutant: Mutant, into: Path) -> Path:
    folder = into / "car"
    shutil.copytree(CAR, folder, ignore=shutil.ignore_patterns("__pycache__"))
    agent = folder / "agent.asl"
    text = agent.read_text(encoding="utf-8")
    if text.count(mutant.find) != 1:
        raise AssertionError(f"mutant {mutant.name}: agent.asl no longer has the text it changes")
    agent.write_text(text.replace(mutant.find, mutant.replace), encoding="utf-8")
    return folder


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_the_mutant_is_refuted_and_its_counterexample_replays(
    mutant: Mutant, tmp_path: Path
) -> None:
    folder = build(mutant, tmp_path)
    model = load_model(folder)
    prop = PROPS[mutant.refuted_by]
    v = check_property(model, model.scenario("paper"), prop)
    assert v.result.violated, f"{mutant.name} ({mutant.fault}) survives {prop.name}"
    assert v.result.trace is not None
    doc = explain(
        v.system, v.result.trace, target=str(folder), scenario="paper", property_name=prop.name
    )
    doc["selection"] = v.system.base_selection.name
    replay = replay_on_runtime(doc)
    assert replay.ok, replay.mismatch
