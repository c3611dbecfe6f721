"""`agentbox lint`: one line per finding with a hint, --json, --select/--ignore, --report and
the exit status (0 clean, 1 warnings, 2 bad input); the paper's listings as printed."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PRINTED = HERE / "as_printed"


def agentbox(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "agentbox.cli", *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )


def write(tmp_path: Path, text: str) -> str:
    f = tmp_path / "a.asl"
    f.write_text(text)
    return str(f)


def test_clean_agent_exits_0(tmp_path: Path) -> None:
    r = agentbox("lint", write(tmp_path, "!g.\n+!g <- .print(hi).\n"))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no problems found" in r.stdout


def test_warnings_are_located_with_code_and_hint_and_exit_1(tmp_path: Path) -> None:
    r = agentbox("lint", write(tmp_path, "!start.\n+!strat <- .print(x).\n"))
    assert r.returncode == 1
    first, hint = r.stdout.splitlines()[:2]
    assert first.endswith("a.asl:1:1: AB102 goal start/0 is adopted but no plan handles it")
    assert hint == "    hint: did you mean !strat?"


def test_information_alone_exits_0(tmp_path: Path) -> None:
    text = "+!a(X) : X > 1 & X < 5 <- .print(a).\n+!a(X) : X > 3 <- .print(b).\n+!a(_).\n!a(1).\n"
    r = agentbox("lint", write(tmp_path, text))
    assert r.returncode == 0, r.stdout
    assert "AB205 [info]" in r.stdout


def test_json_select_and_ignore(tmp_path: Path) -> None:
    f = write(tmp_path, "!start.\nsafety(bump).\n+bump <- stop.\n")
    r = agentbox("lint", "--json", f)
    codes = sorted(x["code"] for x in json.loads(r.stdout)["findings"])
    assert codes == ["AB102", "AB302"]
    only = json.loads(agentbox("lint", "--json", "--select", "AB3", f).stdout)["findings"]
    assert [x["code"] for x in only] == ["AB302"]
    assert only[0]["line"] == 3 and only[0]["column"] == 1 and only[0]["severity"] == "warning"
    r = agentbox("lint", "--ignore", "AB102,AB302", f)
    assert r.returncode == 0


def test_bad_input_exits_2(tmp_path: Path) -> None:
    assert agentbox("lint", str(tmp_path / "missing.asl")).returncode == 2
    assert agentbox("lint", "--select", "ZZ9", write(tmp_path, "")).returncode == 2


def test_report_and_dot(tmp_path: Path) -> None:
    f = write(tmp_path, "!g.\n+!g <- !h; !k.\n+!h.\n+!k : true <- !h.\n")
    dot = tmp_path / "g.dot"
    r = agentbox("lint", "--report", "--dot", str(dot), f)
    assert "+!g/0" in r.stdout and "+!g/0 -> +!h/0, +!k/0" in r.stdout
    assert '"+!g/0" -> "+!h/0";' in dot.read_text()
    data = json.loads(agentbox("lint", "--report", "--json", f).stdout)
    (agent,) = data["report"]
    g = next(t for t in agent["triggers"] if t["trigger"] == "+!g/0")
    assert g["fan_out"] == 2 and g["plans"] == 1


def test_listing12_as_printed_misses_its_plus() -> None:
    r = agentbox("lint", str(PRINTED / "listing12_as_printed.asl"))
    assert r.returncode == 2
    assert "AB001" in r.stdout and "did you mean +pedestrian(_)?" in r.stdout


def test_listing08_as_printed_lost_its_trigger_and_misspells() -> None:
    r = agentbox("lint", str(PRINTED / "listing08_as_printed.asl"))
    assert r.returncode == 2
    assert "its trigger line may have been lost" in r.stdout
    r = agentbox("lint", str(PRINTED / "listing08_without_first_plan.asl"))
    assert "AB103 health(resource) names a trigger no plan has" in r.stdout
    assert "AB101 lowRersource/1 is tested" in r.stdout and "did you mean lowResource?" in r.stdout


def test_the_mail_listing_compares_a_quoted_atom() -> None:
    r = agentbox("lint", "--select", "AB104", "tests/lang/listings/listing20_mail_mission.asl")
    assert "'collectAndDeliverMail' is a different atom from collectAndDeliverMail" in r.stdout


def test_model_folder_and_mas2j(tmp_path: Path) -> None:
    r = agentbox("lint", "--select", "AB1", "models/grid")
    assert r.returncode == 0, r.stdout
    (tmp_path / "p.mas2j").write_text("MAS p { agents: a; b; }\n")
    (tmp_path / "a.asl").write_text("+!g <- .send(b, tell, hello).\n!g.\n")
    (tmp_path / "b.asl").write_text("+!h : helo <- .print(x).\n+!h.\n!h.\n")
    r = agentbox("lint", str(tmp_path / "p.mas2j"))
    assert "AB101 helo/0" in r.stdout and "did you mean hello?" in r.stdout


# The warnings each shipped agent is known to have, each justified by a comment beside the plan
# it is about; any other warning is a new defect (or a check that has gone wrong).
SHIPPED = {
    "models/grid": set(),
    "models/car": {"AB304"},  # obstacle ranked as map (the box) and as safety (the car)
    "models/mail": {"AB301"},  # Listing 25 as meant
    "examples/hello.asl": set(),
    "docs/examples/corridor": set(),
}


@pytest.mark.parametrize("target", sorted(SHIPPED))
def test_each_shipped_agent_has_only_its_justified_warnings(target: str) -> None:
    r = agentbox("lint", target, "--json")
    assert r.returncode in (0, 1), r.stderr
    found = json.loads(r.stdout)["findings"]
    warned = {f["code"] for f in found if f["severity"] != "info"}
    assert warned == SHIPPED[target], [f for f in found if f["severity"] != "info"]


def test_mas2j_options_are_the_agents_beliefs_and_goals(tmp_path: Path) -> None:
    """``beliefs=``/``goals=`` as ``run`` reads them: one file linted once per distinct options
    (Jason's St Claus: workers told their secretary); the ``aslSourcePath`` holds includes."""
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "greet.asl").write_text("+!greet : friend(F) <- .print(F).\n")
    (tmp_path / "w.asl").write_text('{ include("greet.asl") }\n+!start : boss(B) <- !greet.\n')
    (tmp_path / "p.mas2j").write_text(
        "MAS p {\n  agents:\n"
        '    a w.asl [beliefs="boss(x), friend(y)", goals="start"] #3;\n'
        '    b w.asl [beliefs="friend(y)", goals="start, strat"];\n'
        '  aslSourcePath: "lib";\n}\n'
    )
    r = agentbox("lint", "--json", str(tmp_path / "p.mas2j"))
    found = json.loads(r.stdout)["findings"]
    gaps = [f for f in found if f["code"] == "AB204"]
    assert len(gaps) == 1 and "no boss/1" in gaps[0]["message"], found  # agent b only
    (typo,) = [f for f in found if f["code"] == "AB102"]
    assert typo["file"].endswith("p.mas2j") and "strat/0" in typo["message"]
    assert typo["hint"] == "did you mean !start?"
    assert not [f for f in found if f["code"] in ("AB001", "AB101")], found


def test_a_bad_mas2j_option_is_one_line_exit_2(tmp_path: Path) -> None:
    (tmp_path / "a.asl").write_text("!g.\n+!g.\n")
    (tmp_path / "p.mas2j").write_text('MAS p { agents: a [beliefs="b(("]; }\n')
    r = agentbox("lint", str(tmp_path / "p.mas2j"))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "agent a: the beliefs option" in r.stderr and len(r.stderr.strip().splitlines()) == 1
