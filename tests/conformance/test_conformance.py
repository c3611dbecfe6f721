"""The Jason 3.3 conformance corpus: every program prints exactly what Jason printed.

Each case is a program (``probes/``, ``random/``) and the standard output Jason 3.3 printed for
it (``.expected``, never edited). A first line ``// oracle: ARGS`` gives the run's options as
``README.md`` here describes them: ``--env ok`` (every action succeeds: agentbox's
``--env accept``), ``--actions`` (``--log-actions``) and ``name=file.asl`` agents in order. The
programs run in-process, in their own folder, with bare file names, as Jason ran them.
"""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from agentbox.runtime.commands import run_command

HERE = Path(__file__).parent
CASES = sorted(p for p in HERE.glob("*/*.asl") if p.with_suffix(".expected").is_file())


def oracle_arguments(program: Path) -> tuple[list[str], dict[str, object]]:
    """The run's targets and options from the program's ``// oracle:`` line."""
    first = program.read_text(encoding="utf-8").split("\n", 1)[0]
    words = first.removeprefix("// oracle:").split() if first.startswith("// oracle:") else []
    targets: list[str] = []
    options: dict[str, object] = {}
    words_iter = iter(words)
    for word in words_iter:
        if word == "--env":
            value = next(words_iter)
            assert value == "ok", f"unknown oracle environment {value!r}"
            options["env_spec"] = "accept"
        elif word == "--actions":
            options["log_actions"] = True
        else:
            targets.append(word)
    return targets or [program.name], options


def run_as_jason(program: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    """What agentbox prints for ``program``, run as the corpus README says Jason ran it."""
    targets, options = oracle_arguments(program)
    monkeypatch.chdir(program.parent)
    out, err = io.StringIO(), io.StringIO()
    run_command(targets, out=out, err=err, **options)  # type: ignore[arg-type]
    return out.getvalue()


@pytest.mark.parametrize("program", CASES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_prints_what_jason_printed(program: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    expected = program.with_suffix(".expected").read_text(encoding="utf-8")
    assert run_as_jason(program, monkeypatch).splitlines() == expected.splitlines()


def test_the_corpus_is_all_here() -> None:
    # 300 generated programs and the probes with an expected output: a lost file fails here
    assert sum(1 for c in CASES if c.parent.name == "random") == 300
    assert sum(1 for c in CASES if c.parent.name == "probes") == 18
