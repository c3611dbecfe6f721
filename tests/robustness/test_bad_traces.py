"""Bad traces for ``agentbox replay`` (issue 16): exit 2 and a one-line message each."""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from agentbox.verify.commands import check_command

from .helpers import cli

GRID = str(Path(__file__).resolve().parents[2] / "models" / "grid")


@pytest.fixture(scope="module")
def trace(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    path = tmp_path_factory.mktemp("trace") / "cex.json"
    with open(os.devnull, "w") as null:
        status = check_command(
            GRID,
            scenario="paper",
            properties=["no-collision"],
            selection="jason",
            trace_file=str(path),
            progress=False,
            out=null,
            err=null,
        )
    assert status == 1
    doc: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return doc


def _set(key: str, value: Any) -> Callable[[dict[str, Any]], None]:
    return lambda d: d.__setitem__(key, value)


CASES: list[tuple[str, Callable[[dict[str, Any]], None], str]] = [
    ("bad-selection", _set("selection", "nonsense"), "unknown selection 'nonsense'"),
    ("no-steps", lambda d: d.pop("steps"), "the trace has no steps"),
    ("zero-steps", _set("steps", []), "the trace has no steps"),
    ("string-step", lambda d: d["steps"].__setitem__(1, "a string"), "step 1 is str"),
    ("unknown-version", _set("version", 999), "trace version 999"),
    ("a-step-field-gone", lambda d: d["steps"][1].clear(), "not a trace agentbox wrote"),
]


@pytest.mark.parametrize(("change", "first"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_a_bad_trace_is_bad_input(
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    trace: dict[str, Any],
    change: Callable[[dict[str, Any]], None],
    first: str,
) -> None:
    doc = json.loads(json.dumps(trace))
    change(doc)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    done = cli(capsys, "replay", str(path), "-q")
    assert done.code == 2, (done.out, done.err)
    assert done.first.startswith(f"agentbox: {path}: ") and first in done.first, done.first


@pytest.mark.parametrize(
    ("content", "first"),
    [
        (None, "cannot read it (it is larger than 64 MB)"),
        (b"\x80\x81trace", "not a text file (byte 0 is not UTF-8)"),
        (b"[" * 100_000 + b"]" * 100_000, "not an agentbox trace (JSON nested too deeply)"),
    ],
    ids=["dev-zero", "binary", "nested-too-deeply"],
)
def test_a_file_that_is_no_trace_at_all_is_bad_input(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, content: bytes | None, first: str
) -> None:
    """``replay /dev/zero`` once read until memory ran out."""
    path = Path("/dev/zero") if content is None else tmp_path / "bad.json"
    if content is not None:
        path.write_bytes(content)
    done = cli(capsys, "replay", str(path), "-q")
    assert done.code == 2, (done.out, done.err)
    assert done.first == f"agentbox: {path}: {first}"
