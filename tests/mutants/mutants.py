"""Faulty variants of the grid robot and its framework, each a small textual change to a
shipped file, and the library property that must refute it.

A mutant whose change no longer applies (the text it looks for is gone) is an error, never a
silent pass: the catalogue has to follow the files it mutates.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
GRID = ROOT / "models" / "grid"
BOX = ROOT / "agentbox" / "box"


@dataclass(frozen=True)
class Mutant:
    name: str
    fault: str
    file: str  # "agent.asl" or "box/<name>.asl"
    find: str
    replace: str
    scenario: str
    refuted_by: str
    selection: str | None = None


MUTANTS = [
    Mutant(
        "safety-not-atomic",
        "the pedestrian plan is not [atomic], so the waypoint intention keeps running beside it",
        "agent.asl",
        "@pedestrianAvoidance[atomic]\n",
        "@pedestrianAvoidance\n",
        "pedestrian",
        "safety-preempts-movement",
    ),
    Mutant(
        "safety-category-missing",
        "the category belief safety(pedestrian) is missing, so pedestrian events wait their turn",
        "agent.asl",
        "safety(pedestrian).\n",
        "",
        "pedestrian",
        "no-collision",
    ),
    Mutant(
        "movement-above-safety",
        "the agent ranks movement above safety",
        "agent.asl",
        "movement(waypoint).\n",
        "movement(waypoint).\nbehaviour_priority([movement, safety, health, map, mission, navigation]).\n",
        "pedestrian",
        "safety-preempts-movement",
    ),
    Mutant(
        "recharge-forgets-mission",
        "after recharging the resource plan does not take the mission up again",
        "box/resource.asl",
        "      -replenishing;\n      !!resumeMission.",
        "      -replenishing.",
        "recharge",
        "resumes-after-recharge",
    ),
    Mutant(
        "map-update-keeps-edge",
        "the map update re-plans without removing the edge to the obstacle",
        "box/map_update.asl",
        "   <- -possible(Current, Next);\n",
        "   <- true;\n",
        "map-error",
        "map-update-before-replan",
    ),
    Mutant(
        "jason-selection",
        "Jason's default selection instead of the prioritised one",
        "agent.asl",
        "",
        "",
        "pedestrian",
        "no-collision",
        selection="jason",
    ),
    Mutant(
        "honk-once",
        "the paper's Listing 12: honk once on +pedestrian(_), never again while one is there",
        "agent.asl",
        "+pedestrian(Direction) <- honk(horn); !giveWay(Direction).",
        "+pedestrian(_) <- honk(horn).",
        "paper",
        "no-collision",
    ),
]


def build(mutant: Mutant, into: Path) -> Path:
    """A copy of the grid model in ``into`` (with its own copy of the box) carrying the fault;
    the model folder's path."""
    model = into / "models" / "grid"
    shutil.copytree(GRID, model, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(BOX, model / "box", ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    if mutant.find:
        target = model / mutant.file
        text = target.read_text(encoding="utf-8")
        if text.count(mutant.find) != 1:
            raise AssertionError(
                f"mutant {mutant.name}: {mutant.file} no longer has the text it changes"
            )
        target.write_text(text.replace(mutant.find, mutant.replace), encoding="utf-8")
    return model
