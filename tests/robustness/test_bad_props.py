"""Bad properties (issue 16): each ends with exit 2 and a one-line message, before any search."""

from __future__ import annotations

from pathlib import Path

import pytest

from .helpers import cli, write

GRID = str(Path(__file__).resolve().parents[2] / "models" / "grid")


ODD_ATOMS = [
    ("never(believes(X))", "believes takes a formula to query, not X"),
    ("never(believes(5))", "believes takes a formula to query, not 5"),
    ('never(believes("s"))', 'believes takes a formula to query, not "s"'),
    ("never(believes([a]))", "believes takes a formula to query, not [a]"),
    ("never(believes(.print(x)))", "it cannot be queried: there is no internal action .print"),
]


@pytest.mark.parametrize(("formula", "first"), ODD_ATOMS)
def test_an_odd_atom_argument_is_bad_input(
    capsys: pytest.CaptureFixture[str], formula: str, first: str
) -> None:
    done = cli(capsys, "check", GRID, "--scenario", "paper", "--ltl", formula, "-q")
    assert done.code == 2, done.err
    assert done.first.startswith("agentbox: --ltl:") and first in done.first, done.first


@pytest.mark.parametrize(("formula", "first"), ODD_ATOMS)
def test_an_odd_atom_argument_in_a_props_file_is_bad_input(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, formula: str, first: str
) -> None:
    props = write(tmp_path, "odd.props", f"property odd\n  holds {formula}\n")
    done = cli(capsys, "check", GRID, "--scenario", "paper", "--props", str(props), "--all", "-q")
    assert done.code == 2, done.err
    assert done.first.startswith(f"agentbox: {props}:1: odd: ") and first in done.first, done.first
    assert "property" not in done.out, "the search ran before the atom was refused"


@pytest.mark.parametrize(
    ("content", "first"),
    [
        (b"\x80\x81binary\x00", "not a text file (byte 0 is not UTF-8)"),
        (b"", "the file defines no property"),
        (
            b"property a\n  holds never(collision)\nproperty a\n  holds never(battery_empty)\n",
            "the property a is defined twice",
        ),
    ],
    ids=["binary", "empty", "defined-twice"],
)
def test_a_bad_props_file_is_bad_input(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, content: bytes, first: str
) -> None:
    props = write(tmp_path, "bad.props", content)
    done = cli(capsys, "check", GRID, "--scenario", "paper", "--props", str(props), "--all", "-q")
    assert done.code == 2, done.err
    assert first in done.first, done.first


@pytest.mark.parametrize("option", ["--trace", "--html"])
def test_an_unwritable_output_is_refused_before_the_search(
    capsys: pytest.CaptureFixture[str], option: str
) -> None:
    done = cli(capsys, "check", GRID, "--scenario", "paper", "--all", option, "/proc/cex.out")
    assert done.code == 2
    assert (
        done.first
        == f"agentbox: {option} /proc/cex.out: cannot write it (No such file or directory)"
    )
    assert "property" not in done.out, "the search ran before the output was checked"


@pytest.mark.parametrize("option", ["--trace", "--profile"])
def test_an_unwritable_run_output_is_refused_before_the_run(
    capsys: pytest.CaptureFixture[str], option: str
) -> None:
    """Once found out only after the whole run: a file /proc refuses (as a read-only folder
    would), though permissions say yes to root."""
    done = cli(capsys, "run", GRID, "--scenario", "paper", "--max-cycles", "5", option, "/proc/x")
    assert done.code == 2
    assert done.first.startswith(f"agentbox: {option} /proc/x: "), done.first
    assert len(done.err.splitlines()) == 1, done.err
    assert done.out == "", "the run started before the output was checked"
