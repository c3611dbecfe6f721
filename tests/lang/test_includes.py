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


# ---- modules: { include("m.asl", ns) } (Jason's namespaces) ------------------------------


MODULE = """
count(0).
done :- count(N) & N > 0.
+!hi <- .print(hi); !inc; ?count(N); .print(N); !default::top; .send(bob, tell, ::ready).
+!inc : count(N) & not done <- -+count(N+1).
"""


def test_a_module_puts_its_beliefs_rules_and_plans_in_its_namespace(tmp_path: Path) -> None:
    write(tmp_path / "mod.asl", MODULE)
    main = write(tmp_path / "main.asl", '{ include("mod.asl", m) }\n+!top <- .print(top).\n')
    (d,) = [i for i in parse_file(main).items if type(i).__name__ == "Directive"]
    module = d.included  # type: ignore[union-attr]
    assert module is not None
    from agentbox.lang.printer import print_program

    text = print_program(module)
    assert "m::count(0)." in text
    assert "m::done" in text
    assert "+!m::hi" in text and "!m::inc" in text and "?m::count(N)" in text
    assert "-+m::count(N + 1)" in text
    # the default namespace stays the default one; ::p (this module) is m; actions are not
    # put in a namespace, internal actions neither
    assert "!top" in text and "!m::top" not in text and "default::" not in text
    assert ".send(bob,tell,m::ready)" in text
    assert ".print(hi)" in text


def test_a_module_runs_in_its_namespace(tmp_path: Path) -> None:
    from tests.semantics.harness import run

    write(tmp_path / "mod.asl", MODULE)
    src = '{ include("mod.asl", m) }\n!m::hi.\n+!top <- .print(top).\n'
    main = write(tmp_path / "main.asl", src)
    r = run(main.read_text(), filename=str(main))
    assert r.outputs == ["hi", "1", "top"]
    assert r.believes("m::count(1)[source(self)]")


def test_the_namespace_of_an_include_must_be_an_atom(tmp_path: Path) -> None:
    write(tmp_path / "mod.asl", "p.")
    main = write(tmp_path / "main.asl", '{ include("mod.asl", "m") }')
    with pytest.raises(AgentSpeakSyntaxError, match="namespace of an include"):
        parse_file(main)


# ---- includes by paths of another machine (Jason's aslSourcePath lookup, SourcePath.fixPath) --


def test_an_absolute_path_of_another_machine_is_found_by_name_on_the_include_path(
    tmp_path: Path,
) -> None:
    """``{ include("/home/pi/nowhere/x.asl") }``, a path of the authors' robot, is found with
    ``-I DIR`` as ``DIR/x.asl`` (and the includes of the included file the same way)."""
    write(tmp_path / "lib" / "x.asl", 'x.\n{ include("/home/pi/nowhere/y.asl") }')
    write(tmp_path / "lib" / "y.asl", "y.")
    main = write(tmp_path / "robot" / "main.asl", '{ include("/home/pi/nowhere/x.asl") }\nm.')
    p = parse_file(main, [tmp_path / "lib"])
    assert list(p.components()) == [atom("x"), atom("y"), atom("m")]


def test_an_absolute_path_is_first_looked_up_relative_to_each_include_folder(
    tmp_path: Path,
) -> None:
    """Jason joins each aslSourcePath folder and the included path (``path + "/" + f``), so
    ``/home/pi/a/x.asl`` is ``DIR/home/pi/a/x.asl`` before it is ``DIR/x.asl``."""
    write(tmp_path / "lib" / "home" / "pi" / "a" / "x.asl", "deep.")
    write(tmp_path / "lib" / "x.asl", "shallow.")
    main = write(tmp_path / "main.asl", '{ include("/home/pi/a/x.asl") }')
    assert list(parse_file(main, [tmp_path / "lib"]).components()) == [atom("deep")]


def test_a_relative_path_not_found_is_looked_up_by_its_file_name(tmp_path: Path) -> None:
    write(tmp_path / "lib" / "x.asl", "x.")
    main = write(tmp_path / "main.asl", '{ include("../elsewhere/x.asl") }')
    assert list(parse_file(main, [tmp_path / "lib"]).components()) == [atom("x")]


def test_without_the_folder_an_absolute_path_is_an_error_with_a_hint(tmp_path: Path) -> None:
    """The fallbacks use only the folders given (``-I``, aslSourcePath), never the including
    file's own folder or agentbox's library: nothing is found by name without being asked."""
    write(tmp_path / "x.asl", "x.")
    main = write(tmp_path / "main.asl", '{ include("/home/pi/nowhere/x.asl") }')
    with pytest.raises(AgentSpeakSyntaxError) as info:
        parse_file(main)
    assert "cannot find the included file '/home/pi/nowhere/x.asl'" in info.value.message
    assert "-I DIR" in info.value.message
