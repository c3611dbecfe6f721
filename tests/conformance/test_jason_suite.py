"""Jason's own AgentSpeak test suite (jason-interpreter/src/test/jason of jason-lang/jason)
run under agentbox as Jason runs it (tools/jason_suite.py). The suite is Jason's code, kept
outside version control: in ``third_party/jason-suite`` or the folder (or Jason checkout)
named by ``JASON_SOURCES``; without it the test is skipped.

Jason 3.3 reports ``#468 tests executed, #468 PASSED and #0 failed.``, and so does agentbox
(see docs/semantics.md, "Differences from Jason"): the whole line is pinned, so that a
regression shows."""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# Jason 3.3's summary, which agentbox's run gives too
JASON = (468, 468, 0)


def _tool() -> object:
    spec = importlib.util.spec_from_file_location("jason_suite", ROOT / "tools" / "jason_suite.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["jason_suite"] = module
    spec.loader.exec_module(module)
    return module


def _suite_folder() -> Path | None:
    given = os.environ.get("JASON_SOURCES")
    return Path(given) if given else ROOT / "third_party" / "jason-suite"


def test_jason_suite() -> None:
    tool = _tool()
    folder = _suite_folder()
    suite = tool.find_suite(folder) if folder is not None else None  # type: ignore[attr-defined]
    if suite is None:
        pytest.skip(
            f"Jason's test suite is not here ({folder}): fetch jason-lang/jason's "
            "jason-interpreter/src/test/jason to third_party/jason-suite, or set JASON_SOURCES"
        )
    status, output = tool.run_suite(suite, timeout=600)  # type: ignore[attr-defined]
    summaries = [m for m in map(tool.SUMMARY.search, output.splitlines()) if m]  # type: ignore[attr-defined]
    assert summaries, f"no summary (exit status {status}):\n{output[-3000:]}"
    executed, passed, failed = (int(g) for g in summaries[-1].groups())
    assert (executed, passed, failed) == JASON, output[-3000:]
    assert status == 0, output[-3000:]
