"""The tables that name things once: the atoms of properties, the named selections, and the
one argument splitter of formula text."""

from __future__ import annotations

from pathlib import Path

import click
import pytest

from agentbox.cli import check as check_cli
from agentbox.cli import run as run_cli
from agentbox.semantics.selection import (
    SELECTIONS,
    JasonSelection,
    PrioritySelection,
    register_selection,
    selection_named,
)
from agentbox.verify.atoms import ATOMS, atoms_markdown, features
from agentbox.verify.properties import PATTERNS, expand
from agentbox.verify.states import FEATURES
from agentbox.verify.syntax import split_args, split_call

DOC = Path(__file__).resolve().parents[2] / "docs" / "properties.md"
BEGIN = "<!-- atoms: generated from agentbox/verify/atoms.py"
END = "<!-- end of atoms -->"


def test_the_atom_tables_of_the_docs_are_the_registry() -> None:
    """docs/properties.md's atom tables are ``atoms_markdown()``; regenerate them with
    ``.venv/bin/python -c 'from agentbox.verify.atoms import atoms_markdown as m; print(m())'``."""
    text = DOC.read_text(encoding="utf-8")
    start = text.index("\n", text.index(BEGIN)) + 1
    assert text[start : text.index(END)] == atoms_markdown()


def test_every_atom_reads_a_known_feature_and_has_its_arity() -> None:
    for atom in ATOMS.values():
        assert atom.feature is None or atom.feature in FEATURES
        assert atom.kind in ("term", "name", "trigger", "")
        assert (atom.kind == "") == (atom.arity == 0)
    assert features(["did(move(up))", "dropped", "believes(x)", "collision"]) == {
        "actions",
        "failures",
    }


def test_the_property_parser_checks_arities_from_the_table() -> None:
    with pytest.raises(ValueError, match=r"did\(A\): the step issued .*it takes 1 argument\)"):
        expand("never(did(a, b))")
    with pytest.raises(ValueError, match="it takes 0 arguments"):
        expand("always(!dropped(x))")
    # a world proposition is not in the table: its arguments are the model's business
    assert expand("never(at(1, 2))") == "(G !(at(1, 2)))"
    assert not set(PATTERNS) & set(ATOMS)


def test_one_splitter_for_patterns_and_atoms() -> None:
    assert split_args(' a, f(b, "x,)"), [c, d] ') == ["a", 'f(b, "x,)")', "[c, d]"]
    assert split_args("  ") == []
    assert split_args("a,") == ["a", ""]
    assert split_call("did(move(D))") == ("did", ["move(D)"])
    assert split_call("dropped") == ("dropped", [])
    with pytest.raises(ValueError, match="a name, optionally with arguments"):
        split_call("did(a)(b)")


def _choices(command: click.Command) -> list[str]:
    option = next(p for p in command.params if p.name == "selection")
    assert isinstance(option.type, click.Choice)
    return list(option.type.choices)


def test_the_cli_offers_the_registered_selections() -> None:
    assert list(SELECTIONS) == ["jason", "priority", "authors"]
    assert _choices(run_cli) == list(SELECTIONS) == _choices(check_cli)
    authors = selection_named("authors")
    assert isinstance(authors, PrioritySelection) and authors.functor_only
    assert isinstance(selection_named("jason"), JasonSelection)
    assert selection_named(None) is None
    with pytest.raises(ValueError, match="choose one of jason, priority, authors"):
        selection_named("nope")


def test_a_selection_registered_by_name_is_offered() -> None:
    register_selection("test-fifo", JasonSelection, "a test's")
    try:
        assert isinstance(selection_named("test-fifo"), JasonSelection)
    finally:
        del SELECTIONS["test-fifo"]
