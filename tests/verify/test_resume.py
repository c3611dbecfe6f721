"""A check of an agent, killed with SIGKILL while it writes checkpoints, resumes in a new process
and ends with the same verdict, states and transitions as a check never interrupted (the
command line re-runs itself under a fixed hash seed and without address-space randomisation,
so the resumed process hashes the agent's states as the killed one did)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "models" / "grid" / "scenarios" / "paper.toml"


def _check(*args: str | Path) -> subprocess.Popen[str]:
    env = dict(os.environ)
    env.pop("PYTHONHASHSEED", None)  # the command fixes its own
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "agentbox.cli",
            "check",
            str(ROOT / "models" / "grid"),
            *map(str, args),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        cwd=ROOT,
    )


def test_a_killed_check_of_an_agent_resumes_with_the_same_result(tmp_path: Path) -> None:
    scenario = tmp_path / "bigger.toml"
    text = PAPER.read_text()
    assert "pedestrians = 1\n" in text
    scenario.write_text(text.replace("pedestrians = 1\n", "pedestrians = 3\n"))
    common = ["--scenario", scenario, "--property", "specific-plans-first", "--json"]
    whole = _check(*common)
    out, err = whole.communicate(timeout=300)
    assert whole.returncode == 0, err
    expected = json.loads(out)["results"][0]
    ck = tmp_path / "ck"
    run = _check(*common, "--checkpoint", ck, "--checkpoint-every", "0.05")
    meta = ck / "specific-plans-first" / "meta.json"
    deadline = time.monotonic() + 120
    while not meta.exists() or json.loads(meta.read_text())["generation"] < 3:
        assert run.poll() is None, "the check ended before its checkpoints were written"
        assert time.monotonic() < deadline
        time.sleep(0.02)
    run.send_signal(signal.SIGKILL)
    run.communicate()
    assert json.loads(meta.read_text())["states"] < expected["states"]
    again = _check(*common, "--resume", ck)
    out, err = again.communicate(timeout=300)
    assert again.returncode == 0, err
    got = json.loads(out)["results"][0]
    for key in ("verdict", "states", "transitions"):
        assert got[key] == expected[key], (key, got, expected)
