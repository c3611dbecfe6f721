"""A fuzzer over the command line's inputs (issue 16): AgentSpeak programs, ``.mas2j``
projects, ``.props`` files, ``--ltl`` formulas, traces and grid scenarios, each a real file of
the project mutated token by token (deletions, insertions of tokens from the same corpus,
duplications, swaps). Whatever the input, ``agentbox`` must end with an exit status in 0-3 and
neither a traceback nor an "internal error".

Commands run in this process (``agentbox.cli.main``) with bounds (``--max-cycles``,
``--max-states``, ``--time-limit``) and a CPU-time watchdog per example, so nothing hangs. The
seed is fixed (``derandomize``) and the budget small for ``make test`` (40 examples per test,
20 s of CPU time at most per example); for a long run, more examples and another seed:

    AGENTBOX_FUZZ_EXAMPLES=2000 AGENTBOX_FUZZ_SEED=16 \
        .venv/bin/pytest tests/robustness/test_fuzz_cli.py -q --hypothesis-show-statistics
"""

from __future__ import annotations

import copy
import io
import json
import os
import re
import signal
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path
from types import FrameType
from typing import Any

import pytest
from hypothesis import HealthCheck, event, given, seed, settings
from hypothesis import strategies as st

from agentbox.cli import main

ROOT = Path(__file__).resolve().parents[2]
# `agentbox` raises the recursion limit for deep terms; raised before hypothesis starts, so
# that hypothesis does not warn that it changed under it
sys.setrecursionlimit(max(sys.getrecursionlimit(), 20_000))
EXAMPLES = int(os.environ.get("AGENTBOX_FUZZ_EXAMPLES", "40"))
CPU_SECONDS = float(os.environ.get("AGENTBOX_FUZZ_CPU_SECONDS", "20"))
# unset: hypothesis derives the examples from each test's name alone (the same every run)
SEED = os.environ.get("AGENTBOX_FUZZ_SEED")
SETTINGS = settings(
    max_examples=EXAMPLES,
    derandomize=SEED is None,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


def fuzz(test: Callable[..., None]) -> Callable[..., None]:
    """The fuzzer's settings, and the seed of ``AGENTBOX_FUZZ_SEED`` when one is given."""
    test = SETTINGS(test)
    return test if SEED is None else seed(int(SEED))(test)


OK_CODES = {0, 1, 2, 3}
CORRIDOR = ROOT / "docs" / "examples" / "corridor"  # the example of docs/models.md
GRID = ROOT / "models" / "grid"

TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|\d+(?:\.\d+)?|\"(?:[^\"\\\n]|\\.)*\"|\s+|.", re.S)


def tokens(text: str) -> list[str]:
    return TOKEN.findall(text)


def read_all(paths: list[Path]) -> list[str]:
    return [p.read_text(encoding="utf-8") for p in paths]


PROGRAMS = read_all(
    sorted((ROOT / "tests" / "conformance" / "probes").glob("*.asl"))
    + sorted((ROOT / "tests" / "conformance" / "random").glob("*.asl"))[:40]
    + sorted((ROOT / "tests" / "lang" / "listings").glob("*.asl"))
)
MAS2J = [
    "MAS fuzz {\n  agents:\n    a a.asl;\n    b b.asl #2;\n}\n",
    'MAS fuzz {\n  infrastructure: Centralised\n  agents: a a.asl [beliefs="n(1), m(x)", '
    'goals="go"] #3; b [verbose=1];\n  aslSourcePath: "."; \n}\n',
    "MAS fuzz {\n  agents: a; b b.asl;\n}\n",
]
AGENT_A = "n(0).\n!go.\n+!go : n(N) & N < 3 <- -+n(N + 1); .print(N); !go.\n+!go <- .print(done).\n"
AGENT_B = '+!start <- .send(a, tell, hello); .print("b").\n!start.\n'
# each model folder with its own .props files (their atoms are the model's)
PROPS = [
    (folder, props.read_text(encoding="utf-8"))
    for folder in (GRID, CORRIDOR)
    for props in sorted(folder.glob("*.props"))
]
FORMULAS = [
    "never(collision)",
    "eventually(at_destination & !believes(mission(_, _)))",
    "always(selected(updateMap) -> precedes(removed(possible(_, _)), category(navigation)))",
    "preempts(safety, movement)",
    "resumes(health, mission(_, _))",
    "G (battery_empty -> F !battery_empty)",
    "at(a) U at_destination",
    "[] <> at_destination",
    "never(believes(battery(0)))",
    "eventually(intends(mission(_, _)))",
    "X X at(b) & !collision | F G at_destination",
]
SCENARIOS = read_all(sorted((GRID / "scenarios").glob("*.toml")))


EDITS = [0, 1, 1, 1, 1, 2, 2, 3, 5, 8]  # how many edits: mostly few, so most inputs stay near


@st.composite
def mutated(draw: st.DrawFn, corpus: list[str]) -> str:
    """One text of ``corpus`` with a few token edits; inserted tokens come from the corpus."""
    text = draw(st.sampled_from(corpus))
    toks = tokens(text)
    pool = sorted({t for doc in corpus for t in tokens(doc) if not t.isspace()})
    for _ in range(draw(st.sampled_from(EDITS))):
        if not toks:
            toks = [draw(st.sampled_from(pool))]
        i = draw(st.integers(0, len(toks) - 1))
        op = draw(st.sampled_from(["delete", "insert", "duplicate", "swap", "cut"]))
        if op == "delete":
            del toks[i]
        elif op == "insert":
            toks.insert(i, draw(st.sampled_from(pool)))
        elif op == "duplicate":
            j = min(len(toks), i + draw(st.integers(1, 8)))
            toks[i:i] = toks[i:j]
        elif op == "swap":
            j = draw(st.integers(0, len(toks) - 1))
            toks[i], toks[j] = toks[j], toks[i]
        else:
            toks = toks[:i]
    return "".join(toks)


ODD = [None, True, 0, -1, 1, 2**63, 1e308, -0.5, "", "x", "-1", "α\u2028<!--", [], {}, [0], {"": 0}]


def _paths(doc: object, here: tuple[object, ...] = ()) -> Iterator[tuple[object, ...]]:
    yield here
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, (*here, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _paths(v, (*here, i))


def _values(doc: object) -> Iterator[object]:
    if isinstance(doc, dict):
        for v in doc.values():
            yield v
            yield from _values(v)
    elif isinstance(doc, list):
        for v in doc:
            yield v
            yield from _values(v)


@st.composite
def mutated_json(draw: st.DrawFn, corpus: list[str]) -> str:
    """One JSON document of ``corpus`` with a few edits of its structure: a value replaced
    by another of the document or an odd one, a key or an item deleted, an item repeated, a
    list cut short; sometimes token edits of the text as well."""
    doc = json.loads(draw(st.sampled_from(corpus)))
    for _ in range(draw(st.sampled_from(EDITS[1:]))):
        paths = list(_paths(doc))
        path = draw(st.sampled_from(paths[1:])) if len(paths) > 1 else ()
        if not path:
            break
        parent: Any = doc
        for step in path[:-1]:
            parent = parent[step]
        key: Any = path[-1]
        op = draw(st.sampled_from(["replace", "odd", "delete", "repeat", "cut"]))
        if op == "replace":
            parent[key] = copy.deepcopy(draw(st.sampled_from([*_values(doc)])))
        elif op == "odd":
            parent[key] = copy.deepcopy(draw(st.sampled_from(ODD)))
        elif op == "delete":
            del parent[key]
        elif op == "repeat" and isinstance(parent, list):
            parent.insert(key, copy.deepcopy(parent[key]))
        elif op == "cut" and isinstance(parent, list):
            del parent[key:]
    text = json.dumps(doc, indent=1)
    if draw(st.integers(0, 9)) == 0:
        text = draw(mutated([text]))
    return text


class Hang(BaseException):
    """An example that used more CPU time than any input should."""


@contextmanager
def cpu_watchdog(seconds: float) -> Iterator[None]:
    """Raise Hang after ``seconds`` of CPU time (SIGVTALRM: the checker's timer is SIGALRM)."""

    def expire(signum: int, frame: FrameType | None) -> None:
        raise Hang(f"more than {seconds:g} s of CPU time")

    previous = signal.signal(signal.SIGVTALRM, expire)
    signal.setitimer(signal.ITIMER_VIRTUAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_VIRTUAL, 0)
        signal.signal(signal.SIGVTALRM, previous)


def agentbox(*args: str | Path) -> tuple[int, str]:
    """Run ``agentbox ARGS`` here; its exit status and all it printed."""
    out, err = io.StringIO(), io.StringIO()
    code: int
    with redirect_stdout(out), redirect_stderr(err), cpu_watchdog(CPU_SECONDS):
        try:
            main([str(a) for a in args])
            code = 0
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 1
    return code, out.getvalue() + err.getvalue()


def assert_clean(code: int, output: str, given_input: str) -> None:
    event(f"exit {code}")  # --hypothesis-show-statistics tells how often each happened
    detail = f"\n--- input ---\n{given_input}\n--- output (exit {code}) ---\n{output[-3000:]}"
    assert code in OK_CODES, detail
    assert "Traceback" not in output, detail
    assert "internal error" not in output, detail


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("fuzz")
    (folder / "a.asl").write_text(AGENT_A, encoding="utf-8")
    (folder / "b.asl").write_text(AGENT_B, encoding="utf-8")
    return folder


@pytest.fixture(scope="module")
def traces(work: Path) -> list[str]:
    """Real traces: a run of the grid and a counterexample of it."""
    run_trace, check_trace = work / "run.json", work / "check.json"
    code, output = agentbox(
        "run", GRID, "--scenario", "paper", "--max-cycles", "200", "--trace", run_trace
    )
    assert code in (0, 1) and run_trace.is_file(), output
    code, output = agentbox(
        "check", GRID, "--scenario", "paper", "-p", "no-collision", "--selection", "jason",
        "--trace", check_trace, "-q",
    )  # fmt: skip
    assert code == 1, output
    return [run_trace.read_text(encoding="utf-8"), check_trace.read_text(encoding="utf-8")]


@fuzz
@given(text=mutated(PROGRAMS))
def test_programs(work: Path, text: str) -> None:
    path = work / "fuzz.asl"
    path.write_text(text, encoding="utf-8")
    assert_clean(*agentbox("parse", path), text)
    assert_clean(*agentbox("run", path, "--max-cycles", "25"), text)


@fuzz
@given(text=mutated(MAS2J), agent=st.one_of(st.just(AGENT_B), mutated([AGENT_A, AGENT_B])))
def test_projects(work: Path, text: str, agent: str) -> None:
    (work / "b.asl").write_text(agent, encoding="utf-8")
    path = work / "fuzz.mas2j"
    path.write_text(text, encoding="utf-8")
    assert_clean(*agentbox("run", path, "--max-cycles", "25"), text + "\n--- b.asl ---\n" + agent)


@fuzz
@given(data=st.data())
def test_props_files(work: Path, data: st.DataObject) -> None:
    folder, original = data.draw(st.sampled_from(PROPS))
    text = data.draw(mutated([original]))
    path = work / "fuzz.props"
    path.write_text(text, encoding="utf-8")
    output = agentbox(
        "check", folder, "--props", path, "--all", "--max-states", "40", "--time-limit", "5",
        "-q",
    )  # fmt: skip
    assert_clean(*output, text)


@fuzz
@given(formula=mutated(FORMULAS))
def test_ltl_formulas(formula: str) -> None:
    output = agentbox(
        "check", GRID, "--scenario", "paper", "--ltl", formula, "--max-states", "40",
        "--time-limit", "5", "-q",
    )  # fmt: skip
    assert_clean(*output, formula)


@fuzz
@given(data=st.data())
def test_traces(work: Path, traces: list[str], data: st.DataObject) -> None:
    text = data.draw(mutated_json(traces))
    path = work / "fuzz.trace.json"
    path.write_text(text, encoding="utf-8")
    assert_clean(*agentbox("replay", path, "-q"), text)


@fuzz
@given(text=mutated(SCENARIOS))
def test_grid_scenarios(work: Path, text: str) -> None:
    path = work / "fuzz.toml"
    path.write_text(text, encoding="utf-8")
    assert_clean(*agentbox("run", GRID, "--scenario", path, "--max-cycles", "30"), text)
    output = agentbox(
        "check", GRID, "--scenario", path, "-p", "no-collision", "--max-states", "30",
        "--time-limit", "5", "-q",
    )  # fmt: skip
    assert_clean(*output, text)
