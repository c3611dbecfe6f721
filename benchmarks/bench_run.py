"""End-to-end ``agentbox run`` time: the 100,000-step counting program, start-up included.

    python benchmarks/bench_run.py [STEPS]

Runs ``python -m agentbox.cli run count.asl`` as a subprocess 5 times and prints the median
(wall time, and the CPU time of the child), next to the interpreter's own start-up
(``python -c pass``) and ``agentbox --version`` (start-up plus importing the CLI) for
reference. Nothing is asserted.
"""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RUNS = 5

PROGRAM = """!count(0).
+!count(N) : N < {n} <- !count(N + 1).
+!count(N) <- .print(N).
"""


def timed(command: list[str], cwd: Path) -> tuple[float, float, str]:
    """Wall seconds, child CPU seconds and stdout of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, cwd=cwd, check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed ({done.returncode}): {done.stderr.strip()}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.stdout


def measure(
    label: str, command: list[str], cwd: Path, expect: str | None = None
) -> tuple[str, float, float, float, float]:
    walls, cpus = [], []
    for _ in range(RUNS):
        wall, cpu, out = timed(command, cwd)
        if expect is not None and out != expect:
            raise SystemExit(f"{label}: unexpected output {out[:200]!r}")
        walls.append(wall)
        cpus.append(cpu)
    return label, statistics.median(walls), statistics.median(cpus), min(walls), max(walls)


def main() -> None:
    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    python = sys.executable
    agentbox = str(Path(python).with_name("agentbox"))
    version = (
        [agentbox, "--version"]
        if os.access(agentbox, os.X_OK)
        else [python, "-m", "agentbox.cli", "--version"]
    )
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "count.asl").write_text(PROGRAM.format(n=steps), encoding="utf-8")
        rows = [
            measure("python -c pass", [python, "-c", "pass"], folder),
            measure(
                " ".join(Path(c).name if i == 0 else c for i, c in enumerate(version)),
                version,
                folder,
            ),
            measure(
                f"agentbox run count.asl ({steps:,} steps)",
                [python, "-m", "agentbox.cli", "run", "count.asl"],
                folder,
                expect=f"[count] {steps}\n",
            ),
        ]
    print(f"end-to-end times, median of {RUNS} runs (Python {sys.version.split()[0]})\n")
    widths = (44, 10, 10, 10, 10)
    header = ("command", "wall s", "CPU s", "min s", "max s")
    print(
        "  ".join(
            h.ljust(w) if i == 0 else h.rjust(w)
            for i, (h, w) in enumerate(zip(header, widths, strict=True))
        )
    )
    for label, wall, cpu, lo, hi in rows:
        cells = (label, f"{wall:.3f}", f"{cpu:.3f}", f"{lo:.3f}", f"{hi:.3f}")
        print(
            "  ".join(
                c.ljust(w) if i == 0 else c.rjust(w)
                for i, (c, w) in enumerate(zip(cells, widths, strict=True))
            )
        )
    run_wall = rows[2][1]
    start_up = rows[1][1]
    # the run is steps + 1 reasoning cycles (one per step: select +!count(N), run !count(N+1))
    print(
        f"\nwithout start-up (run - version): {run_wall - start_up:.3f} s, "
        f"{(steps + 1) / max(run_wall - start_up, 1e-9):,.0f} cycles/s"
    )


if __name__ == "__main__":
    main()
