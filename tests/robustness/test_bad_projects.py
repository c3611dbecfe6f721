"""Bad ``.mas2j`` projects (issue 16): exit 2 and a one-line message each."""

from __future__ import annotations

from pathlib import Path

import pytest

from .helpers import cli, write


@pytest.mark.parametrize(
    ("mas2j", "first"),
    [
        ("MAS m { agents: ag #99999999999999999999; }", "at most 10000 agents of one declaration"),
    ],
    ids=["huge-count"],
)
def test_a_bad_project_is_bad_input(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, mas2j: str, first: str
) -> None:
    write(tmp_path, "ag.asl", "!g.\n+!g <- .print(hi).\n")
    project = write(tmp_path, "p.mas2j", mas2j + "\n")
    done = cli(capsys, "run", str(project), "--max-cycles", "3")
    assert done.code == 2, (done.out, done.err)
    assert first in done.first, done.first


@pytest.mark.parametrize(
    ("agents", "names"),
    [("ag; ag;", ["ag", "ag_1"]), ("ag #2; ag1 ag.asl;", ["ag1", "ag2", "ag1_1"])],
    ids=["declared-twice", "twice-through-a-count"],
)
def test_an_agent_declared_twice_gets_a_new_name_as_in_jason(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, agents: str, names: list[str]
) -> None:
    """Jason's BaseRuntimeServices.getNewAgentName: a name in use gets ``_1``, ``_2``..."""
    write(tmp_path, "ag.asl", "!g.\n+!g <- .my_name(N); .print(N).\n")
    project = write(tmp_path, "p.mas2j", f"MAS m {{ agents: {agents} }}\n")
    done = cli(capsys, "run", str(project), "--max-cycles", "5")
    assert done.code == 0, (done.out, done.err)
    printed = sorted(line.split("] ", 1)[1] for line in done.out.splitlines() if "] " in line)
    assert printed == sorted(names)


def test_a_bad_beliefs_option_is_reported_against_the_project(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    write(tmp_path, "ag.asl", "!g.\n+!g <- .print(hi).\n")
    project = write(tmp_path, "p.mas2j", 'MAS m {\n  agents:\n    ag [beliefs="p(,"];\n}\n')
    done = cli(capsys, "run", str(project))
    assert done.code == 2, (done.out, done.err)
    assert done.first.startswith(f"agentbox: {project}: agent ag: the beliefs option 'p(,'")
    assert "ag.asl" not in done.first
