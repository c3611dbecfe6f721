"""``python -m checker``: graphs with integer state ids, an atom no state lists explained with
the ``atoms`` key, and one message style (``checker: ...``) with the exit codes in --help."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from checker import UnknownAtom, check
from checker.graph import GraphError, graph_from_json


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "checker", *args], capture_output=True, text=True, timeout=120
    )


def test_integer_state_ids_are_read_as_their_digits() -> None:
    g = graph_from_json(
        {"initial": [0], "states": {"0": [], "1": ["p"]}, "edges": [[0, 1], [1, 0, "back"]]}
    )
    assert g.initial_states() == ("0",)
    assert g.successors("0") == (("", "1"),)
    assert check(g, ltl="G F p", progress=False).holds


def test_booleans_and_unknown_integers_are_still_refused() -> None:
    with pytest.raises(GraphError, match="strings or integers, got true"):
        graph_from_json({"initial": [True], "states": {"0": []}, "edges": []})
    with pytest.raises(GraphError, match="unknown state id '7'"):
        graph_from_json({"initial": [7], "states": {"0": []}, "edges": []})


def test_an_atom_no_state_lists_is_explained_with_the_atoms_key() -> None:
    g = graph_from_json({"initial": ["a"], "states": {"a": []}, "edges": []})
    with pytest.raises(UnknownAtom) as e:
        g.evaluator("done")
    assert 'declared in the graph\'s "atoms" list: "atoms": ["done"]' in str(e.value)
    g = graph_from_json({"initial": ["a"], "states": {"a": []}, "edges": [], "atoms": ["done"]})
    assert not g.evaluator("done")("a")


def test_the_command_line_messages(tmp_path: Path) -> None:
    graph = tmp_path / "g.json"
    graph.write_text(json.dumps({"initial": [0], "states": {"0": ["p"]}, "edges": [[0, 0]]}))
    r = run(str(graph), "--ltl", "G p", "-q")
    assert r.returncode == 0, r.stderr
    r = run(str(graph), "--ltl", "G q", "-q")
    assert r.returncode == 2
    assert r.stderr.startswith("checker: unknown atom 'q'") and '"atoms": ["q"]' in r.stderr
    r = run(str(graph), "--bogus")
    assert r.returncode == 2 and r.stderr.startswith("checker: unrecognized arguments: --bogus")
    r = run("--help")
    assert "70 internal error" in r.stdout and "130 interrupted" in r.stdout
    assert "-q, --quiet" in r.stdout
