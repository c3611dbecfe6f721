"""Programs that once ended in an internal error (exit 70) or hung (issue 16): each now ends
with a one-line message and exit 1 or 2, or runs (a plan failure ``-!g`` can handle)."""

from __future__ import annotations

from pathlib import Path

import pytest

from .helpers import cli, cli_process, write

DEEP = 2000


def nested(functor: str, depth: int) -> str:
    return f"{functor}(" * depth + "a" + ")" * depth


CASES = [
    # Jason's ArithExpr: (int) x / (int) y throws on 0 -> an arithmetic error failing the plan
    ("div-by-zero", "!g.\n+!g <- X = 1 div 0; .print(X).\n", 1, "[t] / by zero (div)"),
    (
        "div-by-zero-handled",
        '!g.\n+!g <- X = 1 div 0; .print(X).\n-!g[error(E)] <- .print(failed, " ", E).\n',
        0,
        "[t] failed arithmetic_error",
    ),
    # Jason's mod is Java's % on doubles: x % 0 is NaN, no exception (in a body or a context)
    ("mod-by-zero", "!g.\n+!g <- X = 7 mod 0; .print(X).\n", 0, "[t] NaN"),
    (
        "mod-by-zero-in-a-context",
        "!g.\n+!g : 7 mod 0 > 0 <- .print(no).\n+!g <- .print(other).\n",
        0,
        "[t] other",
    ),
    # Jason's ** is Math.pow on doubles: 10 ** (10 ** 10) is Infinity, at once
    ("huge-power", "!g.\n+!g <- X = 10 ** (10 ** 10); .print(X).\n", 0, "[t] Infinity"),
    ("huge-power-print", "!g.\n+!g <- .print(10 ** 100000).\n", 0, "[t] Infinity"),
    (
        "terms-built-deep-at-run-time",
        f"!g(0,a).\n+!g(N,T) : N < {DEEP} <- !g(N+1, f(T)).\n"
        "+!g(N,T) <- .print(T); +b(T); ?b(Y); .print(ok).\n",
        0,
        "[t] f(f(f(",
    ),
    (
        "lists-3000-deep",
        "!g(0,[]).\n+!g(N,T) : N < 3000 <- !g(N+1, [T]).\n+!g(N,T) <- +b(T); .print(ok).\n",
        0,
        "[t] ok",
    ),
    (
        "rule-recursing-without-end",
        "p(X) :- p(f(X)).\n!g.\n+!g : p(a) <- .print(yes).\n",
        1,
        "[t] a query went deeper than",
    ),
    (
        "sum-of-1000-terms",
        "!g.\n+!g <- X = " + "+".join(["1"] * 1000) + "; .print(X).\n",
        0,
        "[t] 1000",
    ),
    (
        "nesting-at-the-parsers-limit",
        f"!g.\n+!g <- X = {nested('f', 198)}; .print(ok).\n",
        0,
        "[t] ok",
    ),
]


@pytest.mark.parametrize(
    ("program", "code", "first"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_a_bad_program_ends_cleanly(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, program: str, code: int, first: str
) -> None:
    path = write(tmp_path, "t.asl", program)
    done = cli(capsys, "run", str(path), "--max-cycles", "20000")
    assert done.code == code, done.err
    lines = (done.out + done.err).splitlines()
    assert any(line.startswith(first) for line in lines), (done.out[:300], done.err[:300])
    assert "internal error" not in done.err


def test_a_term_too_deep_to_process_is_one_line_not_an_internal_error(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    program = "!g(0,a).\n+!g(N,T) : N < 20000 <- !g(N+1, f(T)).\n+!g(N,T) <- .print(T).\n"
    done = cli(capsys, "run", str(write(tmp_path, "t.asl", program)), "--max-cycles", "50000")
    assert done.code == 1
    assert done.first.startswith("agentbox: a term or formula is nested too deeply")


def test_parse_of_an_endless_file_stops_at_the_size_bound(
    capsys: pytest.CaptureFixture[str],
) -> None:
    done = cli(capsys, "parse", "/dev/zero")
    assert done.code == 2
    assert done.first == "/dev/zero: cannot read the file: it is larger than 64 MB"


def test_run_of_a_device_says_it_is_not_a_regular_file(capsys: pytest.CaptureFixture[str]) -> None:
    done = cli(capsys, "run", "/dev/zero")
    assert done.code == 2
    assert done.first == "agentbox: /dev/zero: not a regular file"


def test_output_a_terminal_cannot_encode_is_escaped(tmp_path: Path) -> None:
    program = write(tmp_path, "t.asl", '!g.\n+!g <- .print("h\u00e9llo \u2603").\n')
    done = cli_process("run", str(program), cwd=tmp_path, env={"PYTHONIOENCODING": "ascii"})
    assert done.code == 0, done.err
    assert done.out.splitlines() == ["[t] h\\xe9llo \\u2603"]


def test_a_check_table_a_terminal_cannot_encode_is_escaped(tmp_path: Path) -> None:
    grid = str(Path(__file__).resolve().parents[2] / "models" / "grid")
    done = cli_process(
        "check", grid, "--scenario", "paper", "-p", "no-collision",
        cwd=tmp_path, env={"PYTHONIOENCODING": "ascii"},
    )  # fmt: skip
    assert done.code == 0, done.err
    assert done.out.splitlines()[2].startswith("\\u2500\\u2500"), done.out
    assert "Traceback" not in done.err
