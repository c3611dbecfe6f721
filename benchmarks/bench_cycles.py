"""Reasoning cycles per second: an agent stepped until idle with ``Agent.advance()``.

    python benchmarks/bench_cycles.py [--quick]

(a) count: ``!count(0). +!count(N) : N < 100000 <- !count(N+1). +!count(N) <- .print(N).``
    (a sub-goal each step, kept flat by tail-recursion optimisation);
(b) the same with ``!!count(N+1)`` (a new intention each step);
(c) beliefs: add 1,000 / 2,000 / 4,000 beliefs ``b(I)`` (one goal each), then test each in a
    plan context (one goal per belief, context ``b(I)``); time per size and the ratio between
    sizes, which should stay near 2 for a linear cost.

Each figure is the median of 3 runs, wall and CPU time. Nothing is asserted: this prints a table.
``--quick`` uses a tenth of the sizes (to check the script runs).
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable

from agentbox.runtime import Agent

sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))

RUNS = 3

COUNT = """
!count(0).
+!count(N) : N < {n} <- !count(N + 1).
+!count(N) <- .print(N).
"""

COUNT_NEW_FOCUS = """
!count(0).
+!count(N) : N < {n} <- !!count(N + 1).
+!count(N) <- .print(N).
"""

BELIEFS = """
!add(0).
+!add(I) : I < {n} <- +b(I); !add(I + 1).
+!add(I) <- .print(added); !query(0).
+!query(I) : I < {n} & b(I) <- !query(I + 1).
+!query(I) : I < {n} <- .print(missing(I)); !query(I + 1).
+!query(I) <- .print(queried).
"""


class Measure:
    """One run: cycles, wall and CPU seconds, and the wall time at which a line was printed."""

    def __init__(self) -> None:
        self.cycles = 0
        self.wall = 0.0
        self.cpu = 0.0
        self.marks: dict[str, float] = {}
        self.outputs: list[str] = []


def run(src: str, name: str) -> Measure:
    agent = Agent.from_source(src, name)
    m = Measure()
    advance = agent.advance
    start, start_cpu = time.perf_counter(), time.process_time()
    while not agent.idle:
        step = advance()
        if step.outputs:
            now = time.perf_counter() - start
            for line in step.outputs:
                m.outputs.append(line)
                m.marks.setdefault(line, now)
    m.wall = time.perf_counter() - start
    m.cpu = time.process_time() - start_cpu
    m.cycles = agent.cycles
    return m


def median_of(runs: int, once: Callable[[], Measure]) -> tuple[Measure, list[Measure]]:
    results = [once() for _ in range(runs)]
    by_wall = sorted(results, key=lambda r: r.wall)
    return by_wall[len(by_wall) // 2], results


def row(cells: list[str], widths: list[int]) -> str:
    return "  ".join(
        c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths, strict=True))
    )


def main() -> None:
    quick = "--quick" in sys.argv
    n = 10_000 if quick else 100_000
    sizes = [100, 200, 400] if quick else [1_000, 2_000, 4_000]

    print(f"reasoning cycles, median of {RUNS} runs (Python {sys.version.split()[0]})\n")
    widths = [34, 10, 10, 10, 14]
    print(row(["program", "cycles", "wall s", "CPU s", "cycles/s"], widths))
    for label, template in (
        (f"(a) count to {n:,} with !", COUNT),
        (f"(b) count to {n:,} with !!", COUNT_NEW_FOCUS),
    ):
        med, results = median_of(RUNS, lambda t=template: run(t.format(n=n), "count"))  # type: ignore[misc]
        assert med.outputs == [str(n)], med.outputs
        cpu = statistics.median(r.cpu for r in results)
        print(
            row(
                [
                    label,
                    f"{med.cycles:,}",
                    f"{med.wall:.3f}",
                    f"{cpu:.3f}",
                    f"{med.cycles / med.wall:,.0f}",
                ],
                widths,
            )
        )

    print("\n(c) beliefs: add N beliefs b(I), then test each in a plan context\n")
    widths = [8, 9, 9, 9, 9, 9, 9, 13, 11]
    print(
        row(
            [
                "N",
                "cycles",
                "wall s",
                "CPU s",
                "add s",
                "query s",
                "ratio",
                "µs/belief",
                "cycles/s",
            ],
            widths,
        )
    )
    previous: float | None = None
    for size in sizes:
        med, results = median_of(RUNS, lambda s=size: run(BELIEFS.format(n=s), "beliefs"))  # type: ignore[misc]
        assert med.outputs == ["added", "queried"], med.outputs[:3]
        cpu = statistics.median(r.cpu for r in results)
        add = statistics.median(r.marks["added"] for r in results)
        query = statistics.median(r.wall - r.marks["added"] for r in results)
        ratio = f"{med.wall / previous:.2f}" if previous else "-"
        previous = med.wall
        print(
            row(
                [
                    f"{size:,}",
                    f"{med.cycles:,}",
                    f"{med.wall:.3f}",
                    f"{cpu:.3f}",
                    f"{add:.3f}",
                    f"{query:.3f}",
                    ratio,
                    f"{med.wall / size * 1e6:,.1f}",
                    f"{med.cycles / med.wall:,.0f}",
                ],
                widths,
            )
        )
    print("\nratio: wall time over the previous size's (2.00 = linear in the number of beliefs)")


if __name__ == "__main__":
    main()
