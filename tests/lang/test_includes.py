"""Includes resolve next to the including file, then on the search path; cycles are errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.lang.ast import Struct, atom
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import default_include_path, parse_file, parse_program


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_relative_to_the_including_file(tmp_path: Path) -> None:
    write(tmp_path / "lib" / "b.asl", "b.")
    write(tmp_path / "lib" / "a.asl", '{ include("b.asl") } a.')
    main = write(tmp_path / "main.asl", '{ include("lib/a.asl") } m.')
    p = parse_file(main)
    assert list(p.components()) == [atom("b"), atom("a"), atom("m")]
    inc = p.items[0]
    assert inc.included is not None and inc.included.source.endswith("a.asl")  # type: ignore[union-attr]


def test_search_path_then_box_library(tmp_path: Path) -> None:
    write(tmp_path / "shared" / "util.asl", "u.")
    main = write(tmp_path / "agent.asl", '{ include("util.asl") }')
    assert list(parse_file(main, [tmp_path / "shared"]).components()) == [atom("u")]
    assert any(p.name == "box" for p in default_include_path())


def test_included_errors_name_the_included_file(tmp_path: Path) -> None:
    write(tmp_path / "bad.asl", "\n\n+!g <- .")
    main = write(tmp_path / "main.asl", '{ include("bad.asl") }')
    with pytest.raises(AgentSpeakSyntaxError) as info:
        parse_file(main)
    assert info.value.file.endswith("bad.asl") and info.value.line == 3


def test_missing_include(tmp_path: Path) -> None:
    main = write(tmp_path / "main.asl", 'x.\n{ include("gone.asl") }')
    with pytest.raises(AgentSpeakSyntaxError) as info:
        parse_file(main)
    assert (info.value.line, info.value.column) == (2, 1)
    assert "cannot find the included file 'gone.asl'" in info.value.message


def test_include_cycle(tmp_path: Path) -> None:
    write(tmp_path / "a.asl", '{ include("b.asl") }')
    write(tmp_path / "b.asl", '{ include("a.asl") }')
    with pytest.raises(AgentSpeakSyntaxError) as info:
        parse_file(tmp_path / "a.asl")
    assert "include cycle: a.asl -> b.asl -> a.asl" in info.value.message


def test_includes_inside_blocks(tmp_path: Path) -> None:
    write(tmp_path / "n.asl", "k.")
    main = write(tmp_path / "main.asl", '{ begin namespace(ns) } { include("n.asl") } { end }')
    comps = list(parse_file(main).components())
    assert Struct("k") in comps


def test_unresolved_when_asked(tmp_path: Path) -> None:
    p = parse_program('{ include("nowhere.asl") }', resolve_includes=False)
    assert p.items[0].included is None  # type: ignore[union-attr]
