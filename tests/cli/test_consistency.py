"""One style for every command (issue 17): each help lists its exit statuses, -q/--quiet is
there, messages read ``agentbox: ...``, and a file given for a folder (or the reverse) says so
in plain words rather than click's "Directory 'hello.asl' is a file."."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from agentbox.cli import cli

ROOT = Path(__file__).resolve().parents[2]
COMMANDS = ["run", "check", "replay", "parse", "lint", "ros"]


def agentbox(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )


def help_of(command: str) -> str:
    result = CliRunner().invoke(cli, [command, "--help"], terminal_width=200)
    assert result.exit_code == 0, result.output
    return " ".join(result.output.split())


@pytest.mark.parametrize("command", COMMANDS)
def test_every_help_lists_the_exit_statuses(command: str) -> None:
    text = help_of(command)
    assert "Exit status 0 " in text
    assert "2 on bad input" in text
    assert "70 on an internal error (a bug)" in text
    if command != "parse":  # parsing is not long enough to interrupt
        assert "130 on Ctrl-C" in text


@pytest.mark.parametrize("command", COMMANDS)
def test_quiet_is_spelt_the_same_everywhere(command: str) -> None:
    assert "-q, --quiet" in help_of(command)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["check", "examples/hello.asl", "--all"],
            "agentbox: examples/hello.asl: a file, not a model folder (a folder with a model.py; "
            "agentbox run runs .asl files)",
        ),
        (
            ["run", "-I", "examples/hello.asl", "examples/hello.asl"],
            "agentbox: examples/hello.asl: a file, not a folder to search for included files",
        ),
        (["parse", "examples"], "agentbox: examples: a folder, not an AgentSpeak file"),
        # a missing file reads the same whichever command was given it
        (["parse", "nosuch.asl"], "agentbox: nosuch.asl: no such file\n"),
        (["run", "nosuch.asl"], "agentbox: nosuch.asl: no such file\n"),
        (["lint", "nosuch.asl"], "agentbox: nosuch.asl: no such file\n"),
        (["replay", "nosuch.json"], "agentbox: nosuch.json: no such file\n"),
        (
            ["check", "models/grid", "--all", "--props", "nosuch.props"],
            "agentbox: nosuch.props: no such file\n",
        ),
        (
            ["check", "models/grid", "--ltl", "respond(collision, docked)", "-q"],
            "agentbox: --ltl: unknown atom 'respond(collision,docked)': no atom respond (did you "
            "mean responds?); the patterns are: never, always, eventually, responds, precedes, "
            "preempts, resumes; the atoms are: believes,",
        ),
    ],
)
def test_messages_are_one_clear_line(args: list[str], message: str) -> None:
    r = agentbox(*args)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(message), r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert "Directory" not in r.stderr and "ltl: ltl:" not in r.stderr


def test_quiet_parse_and_run_print_nothing() -> None:
    r = agentbox("parse", "-q", "examples/hello.asl")
    assert (r.returncode, r.stdout, r.stderr) == (0, "", "")
    r = agentbox("run", "-q", "models/grid")
    assert (r.returncode, r.stdout) == (0, "")  # the mission completes, silently
    r = agentbox("run", "-q", "models/grid", "--max-cycles", "5")
    assert (r.returncode, r.stdout) == (1, "")


def test_quiet_lint_tells_by_its_exit_status() -> None:
    r = agentbox("lint", "-q", "examples/hello.asl")
    loud = agentbox("lint", "examples/hello.asl")
    assert r.returncode == loud.returncode and r.stdout == ""
