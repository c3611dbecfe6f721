"""Another agent program on a model folder (issue 14: the authors' agents on our models):
``--agent FILE`` and ``-I DIR`` for ``run``, ``check`` and the traces ``replay`` reads."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from agentbox.cli import main

CORRIDOR = str(Path(__file__).resolve().parents[2] / "docs" / "examples" / "corridor")

# the corridor agent without its plan for the shut door, its plans in an included file
CARELESS = """
+!reach : pos(X) & end(X) <- .print("reached the end at ", X).
+!reach <- move(forward); !reach.
-!reach <- !reach.
"""


def careless_agent(tmp_path: Path) -> tuple[Path, Path]:
    """An agent file that includes its plans from another folder: (the agent, that folder)."""
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "plans.asl").write_text(CARELESS, encoding="utf-8")
    agent = tmp_path / "careless.asl"
    agent.write_text('{ include("plans.asl") }\n', encoding="utf-8")
    return agent, lib


def cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    capsys.readouterr()
    try:
        main(list(args))
        code = 0
    except SystemExit as e:
        code = int(e.code or 0)
    got = capsys.readouterr()
    return code, got.out, got.err


def test_run_takes_another_agent_and_its_include_path(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    agent, lib = careless_agent(tmp_path)
    code, out, err = cli(capsys, "run", CORRIDOR, "--agent", str(agent), "-I", str(lib), "-q")
    assert code == 0, err
    assert "reached the end" in out


def test_without_the_include_path_the_include_is_not_found(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    agent, _lib = careless_agent(tmp_path)
    code, _out, err = cli(capsys, "run", CORRIDOR, "--agent", str(agent))
    assert code == 2
    assert "plans.asl" in err


def test_check_refutes_the_other_agent_and_replay_finds_it_again(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """The shipped agent holds never-bumps; the careless one walks into the shut door. The
    trace names the agent file and include path, so replay runs the same program."""
    agent, lib = careless_agent(tmp_path)
    trace = tmp_path / "cx.json"
    code, _out, err = cli(
        capsys,
        "check",
        CORRIDOR,
        "--property",
        "never-bumps",
        "--agent",
        str(agent),
        "-I",
        str(lib),
        "--trace",
        str(trace),
        "-q",
    )
    assert code == 1, err
    doc = json.loads(trace.read_text(encoding="utf-8"))
    assert doc["agent_file"] == str(agent)
    assert doc["include_path"] == [str(lib)]
    code, out, err = cli(capsys, "replay", str(trace))
    assert code == 0, out + err


def test_agent_is_for_model_folders(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    agent, _lib = careless_agent(tmp_path)
    code, _out, err = cli(capsys, "run", str(agent), "--agent", str(agent))
    assert code == 2
    assert "--agent is for model folders" in err
