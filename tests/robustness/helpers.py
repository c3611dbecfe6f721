"""Running the ``agentbox`` command on bad input: its exit status and its messages."""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from agentbox.cli import main


@dataclass(frozen=True)
class Outcome:
    """What one command did: its exit status, stdout and stderr."""

    code: int
    out: str
    err: str

    @property
    def first(self) -> str:
        """The first line of the message on stderr (or stdout when stderr is empty)."""
        text = self.err.strip() or self.out.strip()
        return text.splitlines()[0] if text else ""


def cli(capsys: pytest.CaptureFixture[str], *args: str) -> Outcome:
    """``agentbox ARGS`` in this process (as ``tests/cli`` does through ``main``)."""
    capsys.readouterr()
    try:
        main(list(args))
        code = 0
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else 1
    captured = capsys.readouterr()
    return Outcome(code, captured.out, captured.err)


def cli_process(
    *args: str, cwd: Path, env: dict[str, str] | None = None, timeout: float = 60
) -> Outcome:
    """``python -m agentbox.cli ARGS`` as a subprocess, killed after ``timeout`` seconds."""
    done = subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
        env={**os.environ, **(env or {})},
    )
    return Outcome(done.returncode, done.stdout, done.stderr)


def write(folder: Path, name: str, text: str | bytes) -> Path:
    """Write ``text`` to ``folder/name`` and return the path."""
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path
