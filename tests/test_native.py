"""The compiled modules (agentbox/native.py): used when built and fresh, passed over otherwise."""

from __future__ import annotations

import importlib.machinery
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from agentbox import native
from agentbox.lang.parser import parse_program, parse_term
from agentbox.semantics.loader import load_agent
from agentbox.semantics.logic import Query, solve_first

PROBE = (
    "import agentbox.native as n, importlib\n"
    "for m in n.MODULES: importlib.import_module(m)\n"
    "print(len(n.compiled()))\n"
)


def loaded(env: dict[str, str]) -> tuple[int, str]:
    """How many of the modules a fresh process loads compiled, and what it wrote on stderr."""
    out = subprocess.run(
        [sys.executable, "-c", PROBE],
        capture_output=True,
        text=True,
        env={**{k: v for k, v in os.environ.items() if k != "AGENTBOX_PURE_PYTHON"}, **env},
        check=True,
    )
    return int(out.stdout), out.stderr


def built() -> bool:
    return all(native.extension(m) is not None for m in native.MODULES) and not native.stale()


@pytest.mark.skipif(not built(), reason="the modules are not compiled here (make native)")
def test_built_and_fresh_extensions_are_what_a_process_runs() -> None:
    assert loaded({}) == (len(native.MODULES), "")


def test_pure_python_is_asked_for_and_every_module_comes_from_its_source() -> None:
    assert loaded({"AGENTBOX_PURE_PYTHON": "1"}) == (0, "")


def test_an_extension_older_than_its_source_or_missing_is_stale(tmp_path: Path) -> None:
    suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
    assert native.stale(tmp_path) == []  # nothing built: the sources, and nothing to say
    for m in native.MODULES:
        py = native.source(m, tmp_path)
        py.parent.mkdir(parents=True, exist_ok=True)
        py.write_text("")
        os.utime(py, (1_000, 2_000))
        so = py.with_suffix(suffix)
        so.write_bytes(b"")
        os.utime(so, (1_000, 3_000))
    edited, deleted = native.MODULES[1], native.MODULES[2]
    assert native.extension(edited, tmp_path) == native.source(edited, tmp_path).with_suffix(suffix)
    assert native.stale(tmp_path) == []
    os.utime(native.source(edited, tmp_path), (1_000, 4_000))  # edited after the build
    assert native.stale(tmp_path) == [edited]
    native.source(deleted, tmp_path).with_suffix(suffix).unlink()  # a partial build
    assert native.stale(tmp_path) == [edited, deleted]


def test_a_stale_extension_sends_every_module_to_its_source(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.delenv("AGENTBOX_PURE_PYTHON", raising=False)
    monkeypatch.setattr(native, "stale", lambda: ["agentbox.semantics.rules"])
    monkeypatch.setattr(sys, "meta_path", list(sys.meta_path))
    native.guard()
    finder = sys.meta_path[0]
    spec = finder.find_spec("agentbox.semantics.cycle", None)
    assert spec is not None and spec.origin == str(native.source("agentbox.semantics.cycle"))
    assert finder.find_spec("agentbox.semantics.kernel", None) is None  # not one of them
    err = capsys.readouterr().err
    assert "compiled agentbox.semantics.rules is missing or older than its source" in err
    assert "make native" in err


class _Alarm(Exception):
    """Raised by the test's timer inside the proof."""


def _ring(signum: int, frame: object) -> None:
    raise _Alarm


@pytest.mark.skipif(not hasattr(signal, "setitimer"), reason="no interval timer here")
def test_a_long_proof_lets_a_signal_in() -> None:
    """Compiled, the logic engine's loop would run to its depth limit before a signal handler
    (a time limit's timer, Ctrl-C) could run; it pauses for them every few thousand steps."""
    state = load_agent(parse_program("p(X) :- p(X).\n", "runaway.asl"), "ag", max_depth=10**8)
    q = Query.of(state.beliefs, state.config)
    previous = signal.signal(signal.SIGALRM, _ring)
    signal.setitimer(signal.ITIMER_REAL, 0.05)
    try:
        with pytest.raises(_Alarm):  # not RecursionLimit, 100 million calls later
            solve_first(parse_term("p(1)"), {}, q)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
