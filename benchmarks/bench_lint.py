"""Time ``agentbox lint`` on a generated 200-plan agent (target: under 2 s), and on every
shipped agent. Prints CPU seconds (time.process_time) per run.

    .venv/bin/python benchmarks/bench_lint.py [--plans 200] [--runs 2] [--shipped]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from agentbox.lang.parser import parse_program
from agentbox.lint.index import Source
from agentbox.lint.registry import CHECKS
from agentbox.lint.run import lint_sources, load_sources

ROOT = Path(__file__).resolve().parent.parent


def generated_agent(plans: int) -> str:
    """``plans`` plans, four per goal: numeric contexts over the goal's argument, a belief,
    a rule, a default plan, subgoals to the next goal (so every check has work)."""
    lines = ["level(3).", "safety(bump).", "@b[atomic] +bump <- stop.", "!g0(1)."]
    goals = max(1, plans // 4)
    for g in range(goals):
        nxt = f"!g{g + 1}(X + 1)" if g + 1 < goals else ".print(done)"
        lines += [
            f"low{g}(X) :- level(L) & X < L.",
            f"+!g{g}(X) : low{g}(X) & X > 0 <- {nxt}.",
            f"+!g{g}(X) : X >= 5 & level(L) & L > X <- {nxt}.",
            f"+!g{g}(X) : X > 10 | not level(_) <- .print(X).",
            f"+!g{g}(_) <- .print(default).",
        ]
    return "\n".join(lines) + "\n"


def timed(label: str, sources: list[Source], runs: int) -> None:
    for _ in range(runs):
        start = time.process_time()
        found = lint_sources(sources, set(CHECKS))
        spent = time.process_time() - start
        print(f"{label:<48} {spent:6.2f} s CPU  {len(found)} findings")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--plans", type=int, default=200)
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--shipped", action="store_true", help="also every shipped agent")
    args = ap.parse_args()
    text = generated_agent(args.plans)
    program = parse_program(text, "generated.asl", resolve_includes=False)
    print(f"generated agent: {len(program.plans)} plans")
    timed(
        f"generated ({len(program.plans)} plans)",
        [Source("g", program, "generated.asl")],
        args.runs,
    )
    if args.shipped:
        targets = sorted(str(p.parent) for p in ROOT.glob("models/*/model.py"))
        targets += [str(ROOT / "agentbox/box/box.asl")]
        targets += sorted(str(p) for p in (ROOT / "examples").glob("*.asl"))
        targets += sorted(str(p) for p in (ROOT / "tests/lang/listings").glob("*.asl"))
        for t in targets:
            sources, _ = load_sources(t)
            timed(Path(t).relative_to(ROOT).as_posix(), sources, args.runs)


if __name__ == "__main__":
    main()
