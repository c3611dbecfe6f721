"""Parsing speed: a generated 5,000-plan program, parsed several times (median reported).

    python benchmarks/bench_parse.py [PLANS]

Each plan is typical of Jason programs: a label, a goal trigger with two arguments, a
three-part context (belief, comparison, negated query with a list) and a five-formula body
(internal action, subgoal with arithmetic, belief update, query, mental note).
"""

from __future__ import annotations

import statistics
import sys
import time

from agentbox.lang.parser import parse_program


def program(n: int) -> str:
    return "\n".join(
        f"@p{i}\n+!goal{i % 50}(X, Y) : belief{i % 7}(X) & X > {i} & not other(Y, [a, b | T])\n"
        f'   <- .print("step ", X, Y); !sub{i}(X + 1, Y * 2); -+count{i % 3}(X); ?q(Z); +done({i}).'
        for i in range(n)
    )


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 5000
    text = program(n)
    parse_program("p.")  # build (or load) the parser tables once
    times, cpu = [], []
    for _ in range(5):
        start, start_cpu = time.perf_counter(), time.process_time()
        parsed = parse_program(text, "generated.asl")
        times.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    assert len(parsed.plans) == n
    median = statistics.median(times)
    print(
        f"parse {n} plans ({len(text) / 1e6:.2f} MB): median {median:.3f} s wall "
        f"({statistics.median(cpu):.3f} s CPU) over 5 runs, {n / median:,.0f} plans/s "
        f"(min {min(times):.3f} s, max {max(times):.3f} s)"
    )


if __name__ == "__main__":
    main()
