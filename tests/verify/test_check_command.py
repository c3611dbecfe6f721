"""agentbox check and agentbox replay from the command line: tables, counterexamples, exit
statuses, files, and bad input in one line."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import pytest

from agentbox.verify.checking import check_property
from agentbox.verify.commands import check_command

ROOT = Path(__file__).resolve().parents[2]


def agentbox(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_every_library_property_holds_on_the_paper_scenario() -> None:
    r = agentbox("check", "models/grid", "--scenario", "paper", "--all", "-q")
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("models/grid, scenario paper: 7 properties (priority selection")
    for name in (
        "no-collision",
        "safety-preempts-movement",
        "resumes-after-recharge",
        "mission-completes",
    ):
        row = next(line for line in lines if line.startswith(name))
        assert row.split()[1] == "holds"
    assert r.stderr == ""


def test_a_violation_prints_its_counterexample_and_exits_1() -> None:
    r = agentbox(
        "check",
        "models/grid",
        "--scenario",
        "paper",
        "-p",
        "no-collision",
        "--selection",
        "jason",
        "-q",
    )
    assert r.returncode == 1
    assert "no-collision is violated" in r.stdout
    assert "Counterexample, a path" in r.stdout
    assert "action     move(right)" in r.stdout and "atoms      collision" in r.stdout


def test_a_state_limit_gives_incomplete_and_exits_3() -> None:
    r = agentbox(
        "check",
        "models/grid",
        "--scenario",
        "paper",
        "-p",
        "no-collision",
        "--max-states",
        "20",
        "-q",
    )
    assert r.returncode == 3
    # rows are printed as each property finishes, so a reason goes at the end of its row
    row = next(line for line in r.stdout.splitlines() if line.startswith("no-collision"))
    assert row.split()[1] == "incomplete" and row.endswith("(state limit of 20 reached)")


def test_an_ad_hoc_formula_with_patterns() -> None:
    r = agentbox(
        "check",
        "models/grid",
        "--scenario",
        "mission",
        "--ltl",
        "eventually(at(d)) & never(collision) & always(did(honk(_)) -> !pedestrian_near)",
        "-q",
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_json_results(tmp_path: Path) -> None:
    r = agentbox(
        "check",
        "models/grid",
        "--scenario",
        "paper",
        "-p",
        "no-collision",
        "-p",
        "mission-completes",
        "--selection",
        "jason",
        "--json",
        "-q",
    )
    assert r.returncode == 1
    doc = json.loads(r.stdout)
    verdicts = {res["property"]: res["verdict"] for res in doc["results"]}
    assert verdicts == {"no-collision": "violated", "mission-completes": "violated"}
    lasso = next(res for res in doc["results"] if res["property"] == "mission-completes")
    assert lasso["counterexample"]["loop_start"] is not None


def test_trace_and_html_files_and_their_replay(tmp_path: Path) -> None:
    trace = tmp_path / "cx.json"
    page = tmp_path / "cx.html"
    r = agentbox(
        "check",
        "models/grid",
        "--scenario",
        "pedestrian",
        "-p",
        "no-collision",
        "--selection",
        "jason",
        "--trace",
        str(trace),
        "--html",
        str(page),
        "-q",
    )
    assert r.returncode == 1
    doc = json.loads(trace.read_text())
    assert doc["format"] == "agentbox-trace" and doc["kind"] == "counterexample"
    assert doc["property"] == "no-collision" and doc["steps"][-1]["atoms"] == ["collision"]
    assert page.read_text().startswith("<!DOCTYPE html>")
    replay = agentbox("replay", str(trace))
    assert replay.returncode == 0, replay.stdout + replay.stderr
    assert "replayed the counterexample on the runtime" in replay.stdout


def test_a_run_replays_in_the_checker(tmp_path: Path) -> None:
    trace = tmp_path / "run.json"
    r = agentbox(
        "run", "models/grid", "--scenario", "map-error", "--no-grid", "--trace", str(trace)
    )
    assert r.returncode == 0
    replay = agentbox("replay", str(trace))
    assert replay.returncode == 0
    assert "replayed the run in the checker" in replay.stdout


def test_a_tampered_trace_does_not_replay(tmp_path: Path) -> None:
    trace = tmp_path / "run.json"
    agentbox("run", "models/grid", "--scenario", "mission", "--no-world", "--trace", str(trace))
    doc = json.loads(trace.read_text())
    step = next(s for s in doc["steps"] if s["actions"])
    step["actions"] = ["move(up)"]
    trace.write_text(json.dumps(doc))
    replay = agentbox("replay", str(trace))
    assert replay.returncode == 1
    assert "the checker does actions [move(right)]" in replay.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["check", "models/grid", "--scenario", "paper"], "choose what to check"),
        (["check", "models/grid", "--scenario", "paper", "-p", "nosuch"], "no property nosuch"),
        (["check", "models/grid", "--scenario", "nosuch", "--all"], "no scenario nosuch"),
        (["check", "models/grid", "--ltl", "G(", "-q"], "--ltl"),
        (["check", "models/grid", "--ltl", "G(colission)", "-q"], "unknown atom"),
        (["check", "models/grid", "--ltl", "G(x)", "--all"], "not both"),
        (["check", "examples", "--all"], "not a model folder"),
        (
            ["check", "models/grid", "--all", "--trace", "/nonexistent/dir/x.json"],
            "--trace /nonexistent/dir/x.json: the folder /nonexistent/dir does not exist",
        ),
        (
            ["check", "models/grid", "--all", "--props", "nosuch.props"],
            "nosuch.props: no such file",
        ),
        (["check", "models/grid", "--all", "--props", "/root"], "/root: a folder, not a file"),
        (["replay", "nosuch.json"], "agentbox: nosuch.json: no such file"),
        (["replay", "README.md"], "not JSON"),
        (["check", "models/grid", "--intentions", "sometimes"], "Invalid value for '--intentions'"),
        (["run", "--bogus", "x.asl"], "No such option '--bogus'"),
        (["frobnicate"], "No such command 'frobnicate'"),
    ],
)
def test_bad_input_is_one_line_with_exit_2(args: list[str], message: str) -> None:
    r = agentbox(*args)
    assert r.returncode == 2, r.stdout + r.stderr
    first, *rest = r.stderr.strip().splitlines()
    assert message in first
    assert "Traceback" not in r.stderr
    if "syntax error" in first:
        assert len(rest) == 2 and rest[1].strip() == "^"  # the formula, a caret under the column
    else:
        assert rest == []


def test_check_all_prints_each_verdict_before_the_next_search(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """--all streams: when a property's search begins, every earlier property's row is
    already written and flushed; the tally comes at the end."""

    class Out(io.StringIO):
        flushed = ""

        def flush(self) -> None:
            self.flushed = self.getvalue()

    out = Out()
    seen: list[tuple[str, str]] = []

    def recording(model: object, scenario: object, prop: object, **kw: object) -> object:
        seen.append((prop.name, out.flushed))  # type: ignore[attr-defined]
        return check_property(model, scenario, prop, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr("agentbox.verify.commands.check_property", recording)
    code = check_command(
        "models/grid", scenario="paper", every=True, progress=False, out=out, err=io.StringIO()
    )
    assert code == 0 and len(seen) == 7
    for k, (_name, written) in enumerate(seen):
        rows = [
            n for n, _ in seen if any(line.startswith(n + " ") for line in written.splitlines())
        ]
        assert rows == [n for n, _ in seen[:k]]
        assert "properties:" not in written
    assert out.getvalue().splitlines()[-1] == "7 properties: 7 hold"
