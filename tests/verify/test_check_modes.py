"""`agentbox check` search modes from the command line (issue 18): --reduction (the stutter
reduction, off by default), --fingerprints and --random-walks give the verdicts and counts of
the Python API they stand for."""

from __future__ import annotations

import json

import pytest

from agentbox.cli import main


def check(capsys: pytest.CaptureFixture[str], *options: str) -> tuple[int, dict[str, object]]:
    capsys.readouterr()
    try:
        main(
            [
                "check",
                "models/grid",
                "--scenario",
                "paper",
                "-p",
                "no-collision",
                "--json",
                "-q",
                *options,
            ]
        )
        code = 0
    except SystemExit as e:
        code = int(e.code or 0)
    doc = json.loads(capsys.readouterr().out)
    (result,) = doc["results"]
    return code, result


@pytest.mark.parametrize(
    ("options", "states"),
    [
        ((), 792),
        (("--reduction",), 280),
        (("--fingerprints",), 792),
        (("--fingerprints", "--reduction"), 280),
    ],
    ids=["reduced", "unreduced", "fingerprints", "fingerprints-unreduced"],
)
def test_each_exhaustive_mode_holds_with_its_state_count(
    capsys: pytest.CaptureFixture[str], options: tuple[str, ...], states: int
) -> None:
    code, result = check(capsys, *options)
    assert code == 0
    assert result["verdict"] == "holds"
    assert result["states"] == states


def test_random_walks_are_incomplete_and_reproducible(capsys: pytest.CaptureFixture[str]) -> None:
    runs = [check(capsys, "--random-walks", "20", "--depth", "40", "--seed", "7") for _ in range(2)]
    (code, first), (_, second) = runs
    assert code == 3
    assert first["verdict"] == "incomplete"
    assert first["states"] == second["states"]
