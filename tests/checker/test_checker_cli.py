"""The command line: exit codes 0/1/2/3, readable and JSON output, graph export, bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from checker.graph import GraphError, graph_from_json, load_graph

GRAPH = {
    "initial": ["idle"],
    "states": {"idle": [], "req": ["req"], "wait": ["req"], "ack": ["ack"]},
    "edges": [
        ["idle", "req", "env:request"],
        ["req", "ack", "sys:ack"],
        ["ack", "idle", "env:reset"],
        ["req", "wait", "env:stall"],
        ["wait", "req", "env:stall"],
    ],
}


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "checker", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=120,
    )


@pytest.fixture
def graph_file(tmp_path: Path) -> Path:
    p = tmp_path / "g.json"
    p.write_text(json.dumps(GRAPH))
    return p


def test_exit_0_holds(graph_file: Path) -> None:
    r = run(str(graph_file), "--ltl", "G(req -> F ack)", "--fair-strong", "sys:ack", "--quiet")
    assert r.returncode == 0, r.stderr
    assert "holds" in r.stdout


def test_exit_1_violated_with_readable_trace(graph_file: Path) -> None:
    r = run(str(graph_file), "--ltl", "G(req -> F ack)", "--fair-weak", "sys:*", "--quiet")
    assert r.returncode == 1
    assert "violated" in r.stdout
    assert "1: initial state" in r.stdout and "back to step" in r.stdout
    assert "atoms: req" in r.stdout


def test_exit_1_invariant_path(graph_file: Path) -> None:
    r = run(str(graph_file), "--invariant", "!ack", "--quiet", "--fingerprint", "--dfs")
    assert r.returncode == 1
    assert "via sys:ack" in r.stdout and "fingerprint collision" in r.stdout


def test_json_output(graph_file: Path) -> None:
    r = run(str(graph_file), "--ltl", "[] (req -> <> ack)", "--json", "--quiet")
    assert r.returncode == 1
    data = json.loads(r.stdout)
    assert data["verdict"] == "violated"
    assert data["trace"]["loop_start"] is not None
    assert data["trace"]["steps"][0]["label"] is None


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["missing.json", "--ltl", "G a"], "no such file"),
        (["bad.json", "--ltl", "G a"], "invalid JSON"),
        (["g.json", "--ltl", "G(req -> )"], "column 10"),
        (["g.json", "--ltl", "G nope"], "unknown atom 'nope'"),
        (["g.json", "--invariant", "F req"], "not a propositional formula"),
        (["g.json", "--ltl", "G req", "--max-states", "-1"], "must not be negative"),
        (["g.json", "--no-such-flag"], "unrecognized arguments"),
        (["badedge.json", "--ltl", "G a"], "edge 0: unknown state id 'zz'"),
    ],
)
def test_exit_2_bad_input(tmp_path: Path, args: list[str], fragment: str) -> None:
    (tmp_path / "g.json").write_text(json.dumps(GRAPH))
    (tmp_path / "bad.json").write_text("{not json")
    (tmp_path / "badedge.json").write_text(
        json.dumps({"initial": ["a"], "states": {"a": []}, "edges": [["a", "zz"]]})
    )
    r = run(*args, cwd=tmp_path)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert fragment in r.stderr
    assert "Traceback" not in r.stderr
    assert r.stdout == ""


def test_syntax_error_shows_caret(graph_file: Path) -> None:
    r = run(str(graph_file), "--ltl", "G(req -> )")
    assert r.returncode == 2
    lines = r.stderr.splitlines()
    assert lines[0].startswith("checker: LTL syntax error at column 10")
    assert lines[2].index("^") == lines[1].index(")")


def test_exit_3_incomplete(graph_file: Path) -> None:
    r = run(str(graph_file), "--ltl", "G(req -> F ack)", "--max-states", "2", "--quiet")
    assert r.returncode == 3
    assert "incomplete" in r.stdout and "state limit" in r.stdout
    r = run(str(graph_file), "--invariant", "true", "--max-depth", "1", "--quiet")
    assert r.returncode == 3


def test_exports(graph_file: Path, tmp_path: Path) -> None:
    dot, gml = tmp_path / "g.dot", tmp_path / "g.graphml"
    r = run(str(graph_file), "--deadlock", "--dot", str(dot), "--graphml", str(gml), "--quiet")
    assert r.returncode == 0, r.stderr
    text = dot.read_text()
    assert text.startswith("digraph states {") and 'label="env:request"' in text
    assert "<graphml" in gml.read_text()


def test_plain_deadlock_exploration(tmp_path: Path) -> None:
    n = 60000
    big = {
        "initial": ["0"],
        "states": {str(i): [] for i in range(n)},
        "edges": [[str(i), str(i + 1)] for i in range(n - 1)] + [[str(n - 1), "0"]],
    }
    p = tmp_path / "big.json"
    p.write_text(json.dumps(big))
    r = run(str(p), "--deadlock")
    assert r.returncode == 0
    assert r.stdout.startswith("deadlock freedom: holds")


def test_graph_validation_messages() -> None:
    cases = [
        ([], "JSON object"),
        ({"initial": ["a"], "states": {"a": []}}, "missing key 'edges'"),
        ({"initial": [], "states": {"a": []}, "edges": []}, "non-empty list"),
        ({"initial": ["b"], "states": {"a": []}, "edges": []}, "initial[0]: unknown state id 'b'"),
        ({"initial": ["a"], "states": {"a": "p"}, "edges": []}, "state 'a'"),
        ({"initial": ["a"], "states": {"a": []}, "edges": [["a"]]}, "edge 0: expected"),
        ({"initial": ["a"], "states": {"a": []}, "edges": [], "extra": 1}, "unknown key 'extra'"),
        # integer ids are read as their digits (issue 17): a float is still refused
        ({"initial": [1.5], "states": {"a": []}, "edges": []}, "state ids are strings"),
    ]
    for data, fragment in cases:
        with pytest.raises(GraphError) as info:
            graph_from_json(data)
        assert fragment in str(info.value)
        assert "\n" not in str(info.value)


def test_graph_semantics(tmp_path: Path) -> None:
    p = tmp_path / "g.json"
    p.write_text(
        json.dumps(
            {
                "initial": ["a"],
                "states": {"a": ["p", "q"], "b": []},
                "edges": [["a", "b"], ["b", "a", "back"]],
                "atoms": ["never"],
            }
        )
    )
    g = load_graph(p)
    assert list(g.successors("a")) == [("", "b")]
    assert g.evaluator("p")("a") and not g.evaluator("never")("a")
    assert g.to_json()["atoms"] == ["never"]


def test_progress_printer_writes_plain_lines_when_not_a_terminal(
    capsys: pytest.CaptureFixture[str],
) -> None:
    from checker.monitor import ProgressInfo, StderrProgress

    StderrProgress()(ProgressInfo("explore (bfs)", 2.0, 1000, 5000, 10, 7, 500.0, 42.0))
    err = capsys.readouterr().err
    assert err == (
        "explore (bfs): 1,000 states, 5,000 transitions, queue 10, depth 7, 500 states/s, "
        "42 MB, 2 s\n"
    )
