"""Benchmark of `checker` on the grid-robot model, beside a plain BFS and SPIN, in one run.

For N = 9 and N = 12 it explores the model with a plain deque+dict BFS over the same successor
function, with `checker` storing full states and storing fingerprints, and with SPIN
(`benchmarks/grid_robot.pml`, `gcc -O2 -DSAFETY -DNOCLAIM -DNOREDUCE`). Each Python run is a
fresh subprocess so its memory figure (peak RSS growth / states) is its own. Then it checks
the liveness property `G(charging -> F !charging)` with SPIN and `checker`: violated (a human
can stay next to the robot forever, and without fairness the robot may simply never move),
and proved under the assumption stated in `ASSUMPTION`. Run: `python benchmarks/bench_checker_grid_robot.py`
(`--quick` for N = 5 and 7 only). SPIN is skipped with a note when `spin` or `gcc` is missing.
"""

from __future__ import annotations

import argparse
import gc
import json
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from collections import deque
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from checker import Fairness, check

HERE = Path(__file__).resolve().parent
PML = HERE / "grid_robot.pml"
BMAX = 30
LOW = 6

State = tuple[int, int, int, int, int, int, int, int, bool, bool]


class GridRobot:
    """The grid-robot model of `grid_robot.pml` as a TransitionSystem.

    State: (rx, ry, hx, hy, gx, gy, bat, wp, stopped, charging). Labels name the mover and the
    move: `human:right`, `human2:up`, `robot:stop`, `robot:unstop`, `robot:charge` (start
    charging), `robot:home` (a step towards the dock while charging), `robot:dock` (recharge),
    `robot:move` (a step towards the waypoint) and `robot:waypoint` (next waypoint).
    """

    def __init__(self, n: int) -> None:
        self.n = n
        self.wp = ((n - 1, 0), (n - 1, n - 1), (0, n - 1), (0, 0))

    def initial_states(self) -> list[State]:
        n = self.n
        return [(0, 0, n - 1, n - 1, 0, n - 1, BMAX, 0, False, False)]

    def successors(self, s: State) -> Iterator[tuple[str, State]]:
        rx, ry, hx, hy, gx, gy, bat, wp, stopped, charging = s
        top = self.n - 1
        if hx < top:
            yield "human:right", (rx, ry, hx + 1, hy, gx, gy, bat, wp, stopped, charging)
        if hx > 0:
            yield "human:left", (rx, ry, hx - 1, hy, gx, gy, bat, wp, stopped, charging)
        if hy < top:
            yield "human:up", (rx, ry, hx, hy + 1, gx, gy, bat, wp, stopped, charging)
        if hy > 0:
            yield "human:down", (rx, ry, hx, hy - 1, gx, gy, bat, wp, stopped, charging)
        if gx < top:
            yield "human2:right", (rx, ry, hx, hy, gx + 1, gy, bat, wp, stopped, charging)
        if gx > 0:
            yield "human2:left", (rx, ry, hx, hy, gx - 1, gy, bat, wp, stopped, charging)
        if gy < top:
            yield "human2:up", (rx, ry, hx, hy, gx, gy + 1, bat, wp, stopped, charging)
        if gy > 0:
            yield "human2:down", (rx, ry, hx, hy, gx, gy - 1, bat, wp, stopped, charging)
        a = -1 <= rx - hx <= 1 and -1 <= ry - hy <= 1
        if a:
            yield "robot:stop", (rx, ry, hx, hy, gx, gy, bat, wp, True, charging)
        elif stopped:
            yield "robot:unstop", (rx, ry, hx, hy, gx, gy, bat, wp, False, charging)
        if not a and not stopped and bat <= LOW and not charging:
            yield "robot:charge", (rx, ry, hx, hy, gx, gy, bat, wp, stopped, True)
        if charging:
            if (rx > 0 or ry > 0) and not a:
                b = bat - 1 if bat > 0 else 0
                if rx > 0:
                    yield "robot:home", (rx - 1, ry, hx, hy, gx, gy, b, wp, stopped, charging)
                else:
                    yield "robot:home", (rx, ry - 1, hx, hy, gx, gy, b, wp, stopped, charging)
            if rx == 0 and ry == 0 and bat < BMAX:
                yield "robot:dock", (rx, ry, hx, hy, gx, gy, BMAX, wp, stopped, False)
        elif not a and not stopped and bat > LOW:
            tx, ty = self.wp[wp]
            b = bat - 1
            if rx < tx:
                yield "robot:move", (rx + 1, ry, hx, hy, gx, gy, b, wp, stopped, charging)
            elif rx > tx:
                yield "robot:move", (rx - 1, ry, hx, hy, gx, gy, b, wp, stopped, charging)
            elif ry < ty:
                yield "robot:move", (rx, ry + 1, hx, hy, gx, gy, b, wp, stopped, charging)
            elif ry > ty:
                yield "robot:move", (rx, ry - 1, hx, hy, gx, gy, b, wp, stopped, charging)
            else:
                yield "robot:waypoint", (rx, ry, hx, hy, gx, gy, b, (wp + 1) % 4, stopped, charging)

    def evaluator(self, atom: str) -> Callable[[State], bool]:
        atoms: dict[str, Callable[[State], bool]] = {
            "charging": lambda s: s[9],
            "stopped": lambda s: s[8],
            "adj": lambda s: abs(s[0] - s[2]) <= 1 and abs(s[1] - s[3]) <= 1,
            "low": lambda s: s[6] <= LOW,
            "home": lambda s: s[0] == 0 and s[1] == 0,
        }
        if atom not in atoms:
            from checker import UnknownAtom

            raise UnknownAtom(atom, f"grid robot atoms are {', '.join(sorted(atoms))}")
        return atoms[atom]

    def describe(self, s: State) -> str:
        rx, ry, hx, hy, gx, gy, bat, wp, stopped, charging = s
        flags = " stopped" if stopped else ""
        flags += " charging" if charging else ""
        return f"robot ({rx},{ry}) bat {bat} wp {wp}{flags}; human ({hx},{hy}); human2 ({gx},{gy})"


def plain_bfs(ts: GridRobot) -> tuple[int, int]:
    """The baseline: a deque+dict BFS over the same successor function."""
    parent: dict[State, State | None] = {}
    queue: deque[State] = deque()
    for s in ts.initial_states():
        parent[s] = None
        queue.append(s)
    transitions = 0
    succ = ts.successors
    while queue:
        s = queue.popleft()
        for _, t in succ(s):
            transitions += 1
            if t not in parent:
                parent[t] = s
                queue.append(t)
    return len(parent), transitions


def _rss_kb() -> int:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * resource.getpagesize() // 1024


def worker(kind: str, n: int) -> dict[str, Any]:
    """One measurement, in its own process: states, seconds, peak RSS growth."""
    ts = GridRobot(n)
    before = _rss_kb()
    t0 = time.perf_counter()
    if kind in ("plain", "plain-nogc"):
        if kind == "plain-nogc":
            gc.disable()
        states, transitions = plain_bfs(ts)
        extra: dict[str, Any] = {}
    else:
        res = check(ts, deadlock=True, store=kind, progress=False)  # type: ignore[arg-type]
        assert res.holds, res.summary()
        states, transitions = res.states, res.transitions
        extra = {"collision": res.fingerprint_collision_probability}
    seconds = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {
        "states": states,
        "transitions": transitions,
        "seconds": seconds,
        "bytes_per_state": (peak - before) * 1024 / states,
        **extra,
    }


def run_worker(kind: str, n: int) -> dict[str, Any]:
    out = subprocess.run(
        [sys.executable, __file__, "--worker", kind, str(n)],
        capture_output=True,
        text=True,
        check=True,
    )
    return dict(json.loads(out.stdout.strip().splitlines()[-1]))


def fingerprint_store_bytes(n: int) -> float:
    """Bytes per state of the fingerprint table alone (keys and parent fingerprints)."""
    code = (
        f"import sys; sys.path.insert(0, {str(HERE)!r})\n"
        "from bench_checker_grid_robot import GridRobot\n"
        "from checker.explore import explore\n"
        f"e = explore(GridRobot({n}), store='fingerprint')\n"
        "print(e.store_bytes / e.states)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(out.stdout.strip())


# SPIN ----------------------------------------------------------------------------------------


def spin_available() -> bool:
    return shutil.which("spin") is not None and shutil.which("gcc") is not None


def spin_model(workdir: Path, n: int) -> Path:
    text = PML.read_text().replace("#define N 12", f"#define N {n}", 1)
    path = workdir / "grid_robot.pml"
    path.write_text(text)
    subprocess.run(["spin", "-a", path.name], cwd=workdir, check=True, capture_output=True)
    return path


def spin_explore(n: int) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        wd = Path(tmp)
        spin_model(wd, n)
        flags = ["-O2", "-w", "-DSAFETY", "-DNOCLAIM", "-DNOREDUCE", "-DMEMLIM=16000"]
        subprocess.run(["gcc", *flags, "-o", "pan", "pan.c"], cwd=wd, check=True)
        t0 = time.perf_counter()
        out = subprocess.run(
            ["./pan", "-m10000000", "-w24"], cwd=wd, capture_output=True, text=True, check=True
        ).stdout
        seconds = time.perf_counter() - t0
    states = int(re.search(r"(\d+) states, stored", out).group(1))  # type: ignore[union-attr]
    trans = int(re.search(r"(\d+) transitions", out).group(1))  # type: ignore[union-attr]
    mem = float(re.search(r"([\d.]+)\s+total actual memory usage", out).group(1))  # type: ignore[union-attr]
    return {
        "states": states,
        "transitions": trans,
        "seconds": seconds,
        "bytes_per_state": mem * 1024 * 1024 / states,
    }


def spin_liveness(n: int, fair: bool) -> dict[str, Any]:
    """pan -a (and -f) on the model's `resume` claim; summarises the counterexample's cycle."""
    with tempfile.TemporaryDirectory() as tmp:
        wd = Path(tmp)
        model = spin_model(wd, n)
        subprocess.run(
            ["gcc", "-O2", "-w", "-DNOREDUCE", "-DMEMLIM=16000", "-o", "pan", "pan.c"],
            cwd=wd,
            check=True,
        )
        args = ["./pan", "-a", "-m10000000", "-w24"] + (["-f"] if fair else [])
        t0 = time.perf_counter()
        out = subprocess.run(args, cwd=wd, capture_output=True, text=True, check=True).stdout
        seconds = time.perf_counter() - t0
        errors = int(re.search(r"errors: (\d+)", out).group(1))  # type: ignore[union-attr]
        movers: dict[str, int] = {}
        actions: set[str] = set()
        adj_always = None
        if errors:
            replay = subprocess.run(
                ["spin", "-t", "-p", "-g", model.name],
                cwd=wd,
                capture_output=True,
                text=True,
                check=True,
            ).stdout
            cycle = replay.split("<<<<<START OF CYCLE>>>>>", 1)[-1]
            steps: dict[str, set[str]] = {}
            for m in re.finditer(r"^\s*(\d+):\s+proc\s+\d+ \((\w+):\d+\) \S+:(\d+)", cycle, re.M):
                depth, proc, line = m.groups()
                if proc == "robot" and int(line) == ROBOT_LOOP_LINE:
                    continue  # the `do` statement's own step, not a move
                steps.setdefault(proc, set()).add(depth)
                if proc == "robot":
                    actions.add(ROBOT_LINES.get(int(line), f"line {line}"))
            movers = {proc: len(depths) for proc, depths in steps.items()}
            adj_always = _spin_cycle_adjacent(replay)
    return {
        "violated": bool(errors),
        "seconds": seconds,
        "cycle_movers": movers,
        "robot_actions": sorted(actions),
        "adj": adj_always,
    }


# grid_robot.pml line of each robot option, named like the Python model's labels
ROBOT_LOOP_LINE = 28
ROBOT_LINES = {29: "stop", 30: "unstop", 31: "charge", 32: "home", 33: "dock"}
ROBOT_LINES.update({line: "move" for line in range(34, 42)})


def _spin_cycle_adjacent(replay: str) -> bool | None:
    """Whether the human is next to the robot in every global state printed in the cycle."""
    head, _, cycle = replay.partition("<<<<<START OF CYCLE>>>>>")
    values: dict[str, int] = {}
    for m in re.finditer(r"^\s+(\w+) = (\d+)$", head, re.M):
        values[m.group(1)] = int(m.group(2))
    verdicts = []
    for line in cycle.splitlines():
        m = re.match(r"^\s+(\w+) = (\d+)$", line)
        if m:
            values[m.group(1)] = int(m.group(2))
            if {"rx", "ry", "hx", "hy"} <= values.keys():
                verdicts.append(
                    abs(values["rx"] - values["hx"]) <= 1 and abs(values["ry"] - values["hy"]) <= 1
                )
    return all(verdicts) if verdicts else None


# Liveness with checker ---------------------------------------------------------------------

PROPERTY = "G(charging -> F !charging)"
ASSUMPTION = "G F !adj"
ASSUMED_FAIRNESS = [Fairness("strong", "robot:home"), Fairness("weak", "robot:dock")]


def checker_liveness(n: int, ltl: str, fairness: list[Fairness]) -> dict[str, Any]:
    ts = GridRobot(n)
    res = check(ts, ltl=ltl, fairness=fairness, progress=False)
    info: dict[str, Any] = {
        "verdict": str(res.verdict),
        "seconds": res.seconds,
        "product_states": res.product_states,
    }
    if res.trace is not None and res.trace.loop_start is not None:
        cycle = res.trace.steps[res.trace.loop_start :]
        labels = [s.label for s in cycle[1:]] + [res.trace.loop_label]
        movers: dict[str, int] = {}
        actions: set[str] = set()
        for lb in labels:
            who, _, what = (lb or "").partition(":")
            movers[who] = movers.get(who, 0) + 1
            if who == "robot":
                actions.add(what)
        adj = ts.evaluator("adj")
        info.update(
            prefix=res.trace.loop_start,
            cycle=len(cycle),
            cycle_movers=movers,
            robot_actions=sorted(actions),
            adj=all(adj(s.state) for s in cycle),
            charging=all(s.state[9] for s in cycle),
        )
    return info


# Report --------------------------------------------------------------------------------------


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes only (N = 5, 7)")
    ap.add_argument("--worker", nargs=2, metavar=("KIND", "N"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker(args.worker[0], int(args.worker[1]))))
        return
    console = Console(width=160)
    sizes = (5, 7) if args.quick else (9, 12)
    live_n = 5 if args.quick else 9
    have_spin = spin_available()
    table = Table(title="Exploration of the grid-robot model (full state space, no property)")
    for col in (
        "N",
        "engine",
        "states",
        "transitions",
        "seconds",
        "states/s",
        "bytes/state",
        "vs plain",
    ):
        table.add_column(col, justify="right")
    notes = []
    for n in sizes:
        plain = run_worker("plain", n)
        rows = [("plain BFS (deque+dict)", plain)]
        rows.append(("plain BFS, gc paused", run_worker("plain-nogc", n)))
        rows.append(("checker, full states", run_worker("full", n)))
        fp = run_worker("fingerprint", n)
        rows.append(("checker, fingerprints", fp))
        if have_spin:
            rows.append(("SPIN pan -DSAFETY -DNOREDUCE", spin_explore(n)))
        base_rate = plain["states"] / plain["seconds"]
        for name, r in rows:
            rate = r["states"] / r["seconds"]
            table.add_row(
                str(n),
                name,
                f"{r['states']:,}",
                f"{r['transitions']:,}",
                f"{r['seconds']:.2f}",
                f"{rate:,.0f}",
                f"{r['bytes_per_state']:.0f}",
                f"{rate / base_rate:.0%}" if "SPIN" not in name else "",
            )
        store = fingerprint_store_bytes(n)
        notes.append(
            f"N={n}: fingerprint table alone {store:.1f} bytes/state; collision probability "
            f"about {fp['collision']:.1e} (n²/2^65)"
        )
    console.print(table)
    console.print(
        "bytes/state: peak RSS growth of the run divided by states (Python runs: a fresh process "
        "each; SPIN: pan's 'total actual memory usage', hash table and stack included)."
    )
    for line in notes:
        console.print(line)
    if not have_spin:
        console.print("SPIN rows skipped: spin or gcc not on PATH (Debian package 'spin').")

    live = Table(title=f"Liveness {PROPERTY} on N = {live_n}")
    for col in ("engine", "assumption", "verdict", "seconds", "counterexample cycle"):
        live.add_column(col)

    def cycle_text(info: dict[str, Any]) -> str:
        if "cycle_movers" not in info or not info.get("cycle_movers"):
            return ""
        movers = ", ".join(f"{k} x{v}" for k, v in sorted(info["cycle_movers"].items()))
        acts = info.get("robot_actions") or []
        robot = f"robot only {'/'.join(acts)}" if acts else "robot idle"
        adj = {True: "human adjacent throughout", False: "human not always adjacent", None: ""}
        total = sum(info["cycle_movers"].values())
        return f"{total} steps ({movers}); {robot}; {adj[info.get('adj')]}"

    if have_spin:
        for fair in (False, True):
            r = spin_liveness(live_n, fair)
            live.add_row(
                "SPIN pan -a" + (" -f" if fair else ""),
                "weak fairness on processes" if fair else "none",
                "violated" if r["violated"] else "holds",
                f"{r['seconds']:.2f}",
                cycle_text(r),
            )
    runs = [
        ("none", PROPERTY, []),
        ("weak fairness robot:*", PROPERTY, [Fairness("weak", "robot:*")]),
        (
            "strong robot:home, weak robot:dock",
            PROPERTY,
            ASSUMED_FAIRNESS,
        ),
        (
            f"{ASSUMPTION} and strong robot:home, weak robot:dock",
            f"{ASSUMPTION} -> {PROPERTY}",
            ASSUMED_FAIRNESS,
        ),
    ]
    for assumption, ltl, fairness in runs:
        r = checker_liveness(live_n, ltl, fairness)
        live.add_row("checker", assumption, r["verdict"], f"{r['seconds']:.2f}", cycle_text(r))
    console.print(live)
    console.print(
        "The property holds when the robot's moves home are strongly fair, docking is weakly "
        f"fair, and the human is infinitely often not adjacent to the robot ({ASSUMPTION}): "
        "then every charge ends at the dock."
    )


if __name__ == "__main__":
    main()
