"""`agentbox parse`: canonical text or JSON on stdout; located errors on stderr, exit 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).parents[2] / "examples"


def agentbox(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args], capture_output=True, text=True, timeout=60
    )


def test_prints_canonical_program() -> None:
    r = agentbox("parse", str(EXAMPLES / "hello.asl"))
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith('greeting("Hello, world!").\n!start.\n\n+!start : greeting(G)\n')
    again = agentbox("parse", "/dev/stdin")
    assert again.returncode in (0, 2)  # stdin is empty here: an empty program is fine


def test_json_output(tmp_path: Path) -> None:
    src = tmp_path / "a.asl"
    src.write_text("+!g(X) : X > 1 <- .print(X).")
    r = agentbox("parse", "--json", str(src))
    assert r.returncode == 0
    data = json.loads(r.stdout)
    (plan,) = data["items"]
    assert plan["type"] == "plan"
    assert plan["trigger"] == {
        "type": "trigger",
        "op": "+",
        "kind": "achieve",
        "literal": {
            "type": "struct",
            "functor": "g",
            "args": [{"type": "var", "name": "X", "loc": [1, 5]}],
            "loc": [1, 3],
        },
        "loc": [1, 1],
    }
    assert plan["context"]["type"] == "rel"


def test_syntax_error_is_located_and_exits_2(tmp_path: Path) -> None:
    src = tmp_path / "bad.asl"
    src.write_text("+!g <- a b.\n")
    r = agentbox("parse", str(src))
    assert r.returncode == 2
    assert r.stdout == ""
    lines = r.stderr.splitlines()
    assert lines[0].startswith(f"{src}:1:10: unexpected 'b'")
    assert lines[2].strip() == "^"
    assert "Traceback" not in r.stderr


def test_missing_file_and_bad_option_exit_2() -> None:
    r = agentbox("parse", "no/such/file.asl")
    assert (r.returncode, r.stderr) == (2, "agentbox: no/such/file.asl: no such file\n")
    r = agentbox("parse", "--bogus", "x.asl")
    assert r.returncode == 2 and "No such option" in r.stderr
