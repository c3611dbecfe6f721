"""Programs written for another machine's folders (the authors' mail robot includes
``/home/pi/create_ws/src/saviRoomba/asl/...``) run with ``-I DIR``: an include not found as
written is looked up in DIR by its path, then by its file name (``docs/language.md``, Includes;
Jason's ``aslSourcePath`` lookup, ``SourcePath.fixPath``, joins folder and path)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

FIXTURES = Path(__file__).parent / "fixtures"


def agentbox(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=FIXTURES,
    )


def test_an_include_of_another_machine_is_found_with_dash_i() -> None:
    """``robot/main.asl`` includes ``/home/pi/nowhere/x.asl``, which includes
    ``/home/pi/nowhere/y.asl``: both are found in ``lib/`` by their names."""
    done = agentbox("run", "-I", "lib", "robot/main.asl")
    assert (done.returncode, done.stderr) == (0, "")
    assert done.stdout.splitlines() == ["[main] hello", "[main] included twice removed"]
    assert agentbox("parse", "-I", "lib", "robot/main.asl").returncode == 0


def test_without_dash_i_the_error_says_how_to_find_it() -> None:
    done = agentbox("run", "robot/main.asl")
    assert done.returncode == 2
    assert "robot/main.asl:3:1: cannot find the included file '/home/pi/nowhere/x.asl'" in (
        done.stderr
    )
    assert "-I DIR" in done.stderr
