"""Projects as Jason reads them (issue 21): ``aslSourcePath`` relative to the working
directory (jason/runtime/SourcePath.fixPath; Jason runs ``RunLocalMAS
src/test/jason/unit_tests.mas2j`` from ``jason-interpreter/``), agent options with escaped
quotes (jason/runtime/Settings.getUserParameter), ``$jasonJar/...`` includes read from the
folder named by ``AGENTBOX_JASON_JAR``."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from agentbox.lang.parser import JASON_JAR_ENV
from agentbox.runtime.commands import run_command
from agentbox.runtime.mas2j import parse_mas2j


def _layout(root: Path) -> None:
    (root / "src" / "proj" / "inc").mkdir(parents=True)
    (root / "src" / "proj" / "p.mas2j").write_text(
        'MAS p {\n agents: boss [goals="g(\\"./src/proj\\")", beliefs="n(2)"];\n'
        ' aslSourcePath: "src/proj/inc";\n}\n'
    )
    (root / "src" / "proj" / "inc" / "boss.asl").write_text(
        '{ include("$jasonJar/lib/helper.asl") }\n+!g(P) : n(N) <- .print(P, N); !helped.\n'
    )
    (root / "jar" / "lib").mkdir(parents=True)
    (root / "jar" / "lib" / "helper.asl").write_text("+!helped <- .print(helped).\n")


def test_mas2j_option_unescapes_quotes(tmp_path: Path) -> None:
    _layout(tmp_path)
    mas = parse_mas2j(tmp_path / "src" / "proj" / "p.mas2j")
    assert mas.agents[0].option("goals") == 'g("./src/proj")'


def test_source_path_relative_to_the_working_directory(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _layout(tmp_path)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv(JASON_JAR_ENV, str(tmp_path / "jar"))
    out, err = io.StringIO(), io.StringIO()
    status = run_command(["src/proj/p.mas2j"], out=out, err=err)
    assert status == 0, err.getvalue()
    assert out.getvalue().splitlines() == ["[boss] ./src/proj2", "[boss] helped"]
