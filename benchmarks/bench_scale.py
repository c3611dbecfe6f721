"""How the checker scales: one holding property on grid worlds of growing size and disturbance
budgets, with states, transitions, seconds, states/s, peak MB and bytes per state.

    python benchmarks/bench_scale.py [--large] [--property NAME] [--store full|fingerprint]
                                     [--reduction] [--case P,D | --case 6x6:P,D] [--runs N]

The cases are the ``paper`` scenario with P pedestrian appearances and D battery drains (its
[check] bounds replaced), and a generated 6×6 world (two pedestrians, three obstacles, the
charger at the start, the mission across the grid). Routine cases finish in about a minute in
all; ``--large`` adds the big ones (``paper`` with pedestrians 4, drains 2: a million states
unreduced). Each case runs in a fresh process, so its peak memory is its own; bytes/state is
the growth of the resident memory during the check over the states stored. CPU seconds
(user + sys of the check) are printed next to the wall seconds: the machine may be shared.
Nothing is asserted: this prints a table (docs/scale.md).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
ROUTINE = ["0,0", "1,0", "2,0", "3,0", "0,1", "1,1", "2,1", "0,2", "1,2", "6x6:1,0", "6x6:2,0"]
LARGE = ["4,0", "3,1", "2,2", "4,1", "3,2", "4,2", "6x6:3,0", "6x6:2,1"]


def grid_6x6() -> str:
    """A 6×6 scenario: cells c00..c55 (column, row from the top), the mission from the bottom
    left to the top right, three obstacles, two pedestrians, the charger at the start."""
    rows = [" ".join(f"c{x}{y}" for x in range(6)) for y in range(6)]
    quoted = ", ".join(f'"{r}"' for r in rows)
    return f"""name = "grid6x6"
description = "A generated 6x6 world (benchmarks/bench_scale.py)."

[grid]
rows = [{quoted}]

[world]
obstacles = ["c22", "c33", "c41"]
pedestrians = ["c14", "c50"]
charger = "c05"

[battery]
start = 20
drain = 1
low = 5
full = 30
charge = 5

[mission]
start = "c05"
destination = "c50"
"""


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def one(case: str, prop_name: str, store: str, reduction: bool) -> dict[str, Any]:
    """Check one case here and return its figures."""
    from agentbox.runtime.models import load_model
    from agentbox.verify.checking import check_property
    from agentbox.verify.properties import load_properties

    model = load_model(ROOT / "models" / "grid")
    world, _, bounds = case.rpartition(":")
    if world == "6x6":
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "grid6x6.toml"
            path.write_text(grid_6x6())
            scenario = model.scenario(str(path))
    else:
        scenario = model.scenario("paper")
    pedestrians, drains = (int(x) for x in bounds.split(","))
    scenario = replace(scenario, check={"pedestrians": pedestrians, "drains": drains})
    prop = next(
        p for p in load_properties(ROOT / "models" / "grid" / "grid.props") if p.name == prop_name
    )
    base = rss_mb()
    cpu = time.process_time()
    v = check_property(model, scenario, prop, store=store, reduction=reduction)
    cpu = time.process_time() - cpu
    r = v.result
    return {
        "case": case,
        "verdict": str(r.verdict),
        "states": r.states,
        "transitions": r.transitions,
        "seconds": r.seconds,
        "cpu": cpu,
        "peak_mb": r.peak_memory_mb,
        "growth_mb": max(0.0, r.peak_memory_mb - base),
        "collision": r.fingerprint_collision_probability,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    parser.add_argument("--large", action="store_true", help="add the big cases")
    parser.add_argument("--case", action="append", help="only these cases (P,D or 6x6:P,D)")
    parser.add_argument("--property", default="specific-plans-first")
    parser.add_argument("--store", choices=["full", "fingerprint"], default="full")
    parser.add_argument("--reduction", action="store_true", help="the stutter-reduced search")
    parser.add_argument("--runs", type=int, default=1, help="runs per case (the fastest shown)")
    parser.add_argument("--json", action="store_true", help="one JSON line per case")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one(args.one, args.property, args.store, args.reduction)))
        return
    cases = args.case or (ROUTINE + (LARGE if args.large else []))
    mode = f"{args.store} store, {'reduction' if args.reduction else 'no reduction'}"
    if not args.json:
        print(f"{args.property} on grid worlds ({mode}), one process per case")
        print(
            f"{'case':12} {'verdict':8} {'states':>10} {'transitions':>12} {'seconds':>8}"
            f" {'cpu s':>8} {'states/s':>9} {'peak MB':>8} {'B/state':>8}"
        )
    for case in cases:
        cmd = [sys.executable, __file__, "--one", case, "--property", args.property]
        cmd += ["--store", args.store] + (["--reduction"] if args.reduction else [])
        runs = []
        for _ in range(args.runs):
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            runs.append(json.loads(out.strip().splitlines()[-1]))
        r = min(runs, key=lambda run: float(run["cpu"]))
        if args.json:
            print(json.dumps(r), flush=True)
            continue
        states, seconds = int(r["states"]), float(r["seconds"])
        name = case if ":" in case else f"paper:{case}"
        print(
            f"{name:12} {r['verdict']:8} {states:>10,} {int(r['transitions']):>12,}"
            f" {seconds:>8.2f} {float(r['cpu']):>8.2f} {states / max(seconds, 1e-9):>9,.0f}"
            f" {float(r['peak_mb']):>8.0f} {float(r['growth_mb']) * 2**20 / states:>8,.0f}",
            flush=True,
        )


if __name__ == "__main__":
    main()
