"""User code that raises or returns the wrong thing (issue 16): one line naming it, exit 1."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from .helpers import cli, write

CORRIDOR = Path(__file__).resolve().parents[2] / "docs" / "examples" / "corridor"


def broken_corridor(tmp_path: Path) -> Path:
    """The documented corridor model, whose percepts raise once the robot reaches cell 2."""
    folder = tmp_path / "corridor"
    shutil.copytree(CORRIDOR, folder)
    model = folder / "model.py"
    text = model.read_text(encoding="utf-8")
    anchor = '        out = [Struct("pos", (Number(world.position),))]\n'
    assert anchor in text, "the corridor example changed: update this test's anchor"
    model.write_text(
        text.replace(
            anchor,
            anchor + '        if world.position == 2:\n            raise ValueError("boom")\n',
        ),
        encoding="utf-8",
    )
    return folder


def test_an_exception_in_a_models_checking_face_is_the_models_error(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    done = cli(capsys, "check", str(broken_corridor(tmp_path)), "--all")
    assert done.code == 1, (done.out, done.err)
    assert done.first.startswith("agentbox: the model failed in percepts(")
    assert done.first.endswith("ValueError: boom")
    assert "internal error" not in done.err


def test_the_same_exception_in_a_run_is_reported_the_same_way(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    done = cli(capsys, "run", str(broken_corridor(tmp_path)), "--no-world")
    assert done.code == 1, (done.out, done.err)
    assert "ValueError: boom" in done.err


ENV_GIVING_STRINGS = """
from agentbox.runtime.environment import Environment

class Env(Environment):
    def percepts(self, agent):
        return ["hello"]

    def execute(self, agent, action):
        return True
"""


@pytest.mark.parametrize("mode", [[], ["--async"]], ids=["sync", "async"])
def test_an_environment_giving_strings_is_refused_in_one_line(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, mode: list[str]
) -> None:
    env = write(tmp_path, "env.py", ENV_GIVING_STRINGS)
    agent = write(tmp_path, "a.asl", "!g.\n+!g <- act.\n")
    done = cli(capsys, "run", *mode, "--env", f"{env}:Env", str(agent), "--max-cycles", "20")
    assert done.code == 1, (done.out, done.err)
    assert (
        done.first
        == "agentbox: the environment gave a a percept that is not a ground literal: 'hello'"
    )


@pytest.mark.parametrize("command", ["run", "check"])
def test_a_path_the_system_refuses_is_bad_input(
    capsys: pytest.CaptureFixture[str], command: str
) -> None:
    """Found by the fuzzer: a 5,000-character path ended in an internal OSError."""
    done = cli(capsys, command, "x" * 5000)
    assert done.code == 2, (done.out, done.err)
    assert len(done.first) < 200
    assert "internal error" not in done.err
