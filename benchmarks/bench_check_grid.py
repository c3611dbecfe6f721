"""The grid property library checked on a scenario: states, states/s and peak memory for each
property, and the whole library's time.

    python benchmarks/bench_check_grid.py [--scenario paper] [--bounds P,D] [--intentions any]
                                          [--runs N] [--reduction]

Each property is checked in a fresh process (so that its peak memory is its own), with the full
reasoning cycle of the shipped grid robot; with ``--runs N`` (default 3) N times, and the
fastest run is shown (on a shared machine the others measure the neighbours). ``--bounds P,D`` replaces the scenario's [check]
bounds with P pedestrian appearances and D battery drains, for a larger state space. Nothing is
asserted: this prints a table.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def one(
    prop_name: str, scenario: str, bounds: str | None, intentions: str, reduction: bool = False
) -> dict[str, object]:
    """Check one property here and return its figures."""
    from agentbox.runtime.models import load_model
    from agentbox.verify.checking import check_property
    from agentbox.verify.properties import load_properties

    model = load_model(ROOT / "models" / "grid")
    chosen = model.scenario(scenario)
    if bounds is not None:
        pedestrians, drains = (int(x) for x in bounds.split(","))
        chosen = replace(chosen, check={"pedestrians": pedestrians, "drains": drains})
    prop = next(
        p for p in load_properties(ROOT / "models" / "grid" / "grid.props") if p.name == prop_name
    )
    v = check_property(model, chosen, prop, intentions_any=intentions == "any", reduction=reduction)
    r = v.result
    return {
        "property": prop_name,
        "verdict": str(r.verdict),
        "states": r.states,
        "transitions": r.transitions,
        "product_states": r.product_states,
        "seconds": r.seconds,
        "peak_memory_mb": r.peak_memory_mb,
        "cycles_run": len(v.system.memo),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default="paper")
    parser.add_argument("--bounds", help="P,D: pedestrian appearances and battery drains")
    parser.add_argument("--intentions", choices=["selection", "any"], default="selection")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--reduction", action="store_true", help="with the stutter reduction")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(
            json.dumps(one(args.one, args.scenario, args.bounds, args.intentions, args.reduction))
        )
        return
    from agentbox.verify.properties import load_properties

    names = [p.name for p in load_properties(ROOT / "models" / "grid" / "grid.props")]
    label = args.scenario + (f" with bounds {args.bounds}" if args.bounds else "")
    print(
        f"grid library on {label} ({args.intentions} intentions), one process per property, best of {args.runs}"
    )
    print(
        f"{'property':26} {'verdict':9} {'states':>9} {'transitions':>12} {'seconds':>8} {'states/s':>9} {'peak MB':>8}"
    )
    total_states = 0
    total_seconds = 0.0
    wall = time.perf_counter()
    for name in names:
        cmd = [
            sys.executable,
            __file__,
            "--one",
            name,
            "--scenario",
            args.scenario,
            "--intentions",
            args.intentions,
        ]
        if args.bounds:
            cmd += ["--bounds", args.bounds]
        if args.reduction:
            cmd.append("--reduction")
        runs = []
        for _ in range(args.runs):
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            runs.append(json.loads(out.strip().splitlines()[-1]))
        r = min(runs, key=lambda run: float(run["seconds"]))
        states, seconds = int(r["states"]), float(r["seconds"])
        total_states += states
        total_seconds += seconds
        print(
            f"{name:26} {r['verdict']:9} {states:>9,} {int(r['transitions']):>12,} {seconds:>8.2f}"
            f" {states / seconds:>9,.0f} {float(r['peak_memory_mb']):>8.0f}"
        )
    print(
        f"{'whole library':26} {'':9} {total_states:>9,} {'':>12} {total_seconds:>8.2f}"
        f" {total_states / total_seconds:>9,.0f}   (wall {time.perf_counter() - wall:.1f} s with process start-up)"
    )


if __name__ == "__main__":
    main()
