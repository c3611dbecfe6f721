"""Jason-style programs end to end: ``agentbox run`` as a user runs it, start-up included.

    python benchmarks/bench_jason_style.py [--runs N] [NAME ...]

The five programs of ``benchmarks/jason_style/`` have the shape of Jason's own benchmark suite
(github jason-lang/benchmarks: ``fat``, ``search``, ``eval-token-ring-*``), written anew:

- ``count``: a counting loop to 100,000 (``!count(N + 1)``);
- ``fact``: the tail-recursive factorial ``!fact(400, 1, X)`` 1,000 times from a ``for``;
- ``search``: breadth-first search by a recursive rule and by recursive plans (``.findall``,
  ``.concat``) to the goal 17, 10 times each;
- ``ring``: a token passed 50,000 times round a ring of 500 agents (a ``.mas2j``, ``#500``);
- ``beliefs``: 4,000 beliefs added, then each tested in a plan's context;
- ``deep``: plan recursion 100,000 deep not in tail position (no Jason figure: not measured).

Each is run ``--runs`` times (default 3) with ``agentbox run --stats`` in a subprocess; printed
are the medians of the wall and CPU seconds (the child's user + system time), the reasoning
cycles (from ``--stats``) and cycles per CPU second, and the time Jason 3.3 took in the same
setting (issue 13: medians of paired runs on a quiet 2-core machine, JVM start-up included)
with the ratios (wall/J and cpu/J: below 1, agentbox is faster). ``best`` is the fastest run's
wall time: on a shared machine the slower runs measure the neighbours, and Jason's figures are
from a quiet one. Each program prints one final
line; a different one is reported as WRONG (nothing else is asserted, and a failing program
does not stop the others).

``--bytecode-cache``: the children compile agentbox's modules once into a private cache
(``PYTHONPYCACHEPREFIX`` in a temporary folder, after one warm-up run) even where the
environment sets ``PYTHONDONTWRITEBYTECODE``, as an installed package has its ``.pyc`` files;
without it, such an environment recompiles every module at each start (about 0.15 s more).
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent / "jason_style"
STATS = re.compile(r"run ended \((\w[\w-]*)\) after (\d+) rounds, (\d+) reasoning cycles")


@dataclass(frozen=True)
class Program:
    name: str
    target: str  # relative to HERE
    last_line: str  # what the run must print last
    jason: float | None  # Jason 3.3, seconds end to end (issue 13); None: not measured


PROGRAMS = [
    Program("count", "count.asl", "[count] counted to 100000", 0.59),
    Program("fact", "fact.asl", "[fact] 1000 factorials of 400; 10! = 3628800", 1.26),
    Program(
        "search",
        "search.asl",
        "[search] by rule p([17,16,14,12,10,8,6,4,2,0]), by plan p([17,16,14,12,10,8,6,4,2,0])",
        6.0,
    ),
    Program("ring", "ring.mas2j", "[node1] token passed 50000 times", 1.84),
    Program("beliefs", "beliefs.asl", "[beliefs] 4000 beliefs added and found", 2.07),
    Program("deep", "deep.asl", "[deep] recursed 100000 deep", None),
]


@dataclass
class Run:
    wall: float
    cpu: float
    cycles: int | None
    rounds: int | None
    problem: str | None  # None: the output was the expected one


def agentbox_command() -> list[str]:
    """The installed ``agentbox`` script beside this Python (as a user runs it)."""
    script = Path(sys.executable).with_name("agentbox")
    if script.is_file():
        return [str(script)]
    return [sys.executable, "-m", "agentbox.cli"]


def run_once(program: Program, env: dict[str, str] | None = None) -> Run:
    command = [*agentbox_command(), "run", "--stats", program.target]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, cwd=HERE, check=False, env=env)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    found = STATS.search(done.stderr)
    rounds = int(found.group(2)) if found else None
    cycles = int(found.group(3)) if found else None
    lines = done.stdout.splitlines()
    last = lines[-1] if lines else ""
    problem = None
    if done.returncode != 0:
        tail = done.stderr.strip().splitlines()[-1:] or [""]
        problem = f"exit {done.returncode}: {tail[0][:160]}"
    elif last != program.last_line:
        problem = f"printed {last[:160]!r}"
    return Run(wall, cpu, cycles, rounds, problem)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=3, help="runs per program (median)")
    parser.add_argument(
        "--bytecode-cache",
        action="store_true",
        help="let the children keep compiled modules (in a temporary folder)",
    )
    parser.add_argument("names", nargs="*", help="only these programs")
    args = parser.parse_args()
    chosen = [p for p in PROGRAMS if not args.names or p.name in args.names]
    env: dict[str, str] | None = None
    if args.bytecode_cache:
        env = dict(os.environ)
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = tempfile.mkdtemp(prefix="agentbox-bench-pyc-")
        run_once(PROGRAMS[0], env)  # the warm-up run that compiles the modules
    cache = ", bytecode cached" if args.bytecode_cache else ""
    print(
        f"agentbox run, end to end, median of {args.runs}{cache} ({' '.join(agentbox_command())})"
    )
    print(
        f"{'program':<9} {'wall s':>8} {'cpu s':>8} {'cycles':>9} {'rounds':>8} "
        f"{'cycles/s':>10} {'best s':>7} {'Jason s':>8} {'wall/J':>7} {'cpu/J':>6} {'best/J':>7}"
        "  check"
    )
    for p in chosen:
        runs = [run_once(p, env) for _ in range(args.runs)]
        wall = statistics.median(r.wall for r in runs)
        cpu = statistics.median(r.cpu for r in runs)
        best = min(r.wall for r in runs)
        cycles = runs[-1].cycles
        rounds = runs[-1].rounds
        rate = f"{cycles / cpu:,.0f}" if cycles and cpu > 0 else "-"
        problems = [r.problem for r in runs if r.problem]
        check = "ok" if not problems else f"WRONG: {problems[0]}"
        if p.jason is None:
            jason = f"{'-':>8} {'-':>7} {'-':>6} {'-':>7}"
        else:
            jason = (
                f"{p.jason:8.2f} {wall / p.jason:7.2f} {cpu / p.jason:6.2f} {best / p.jason:7.2f}"
            )
        print(
            f"{p.name:<9} {wall:8.2f} {cpu:8.2f} {cycles if cycles is not None else '-':>9} "
            f"{rounds if rounds is not None else '-':>8} {rate:>10} {best:7.2f} {jason}  {check}",
            flush=True,
        )


if __name__ == "__main__":
    main()
