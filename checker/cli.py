"""Command line: check an LTL formula or invariant on a JSON graph.

Exit status: 0 the property holds, 1 it is violated (the counterexample is printed), 2 bad
input (a one-line message on stderr, ``checker: ...``), 3 incomplete (a limit stopped the
search), 70 an internal error (a bug), 130 interrupted.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from collections.abc import Sequence
from typing import NoReturn

from checker.api import check
from checker.checkpoint import CheckpointError, fix_hash_seed, seed_in
from checker.export import ExportTooLarge, explored_graph, write_dot, write_graphml
from checker.graph import GraphError, load_graph
from checker.ltl.parser import LTLSyntaxError
from checker.monitor import DEFAULT_MEMORY_SHARE, default_memory_limit_mb, parse_size
from checker.parallel import Distribution
from checker.props import PropertyError
from checker.result import Result, Verdict
from checker.store import TraceRebuildError
from checker.system import Fairness, UnknownAtom

EXIT_HOLDS, EXIT_VIOLATED, EXIT_BAD_INPUT, EXIT_INCOMPLETE = 0, 1, 2, 3
EXIT_INTERNAL, EXIT_INTERRUPTED = 70, 130
PREFIX = "checker: "  # every message on stderr begins so, as agentbox's begin with "agentbox: "


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{PREFIX}{message} (see {self.prog} --help)\n")


def _size(text: str) -> float:
    try:
        return parse_size(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="python -m checker",
        description="Explicit-state LTL model checker for JSON transition graphs.",
        epilog="exit status: 0 holds, 1 violated, 2 bad input, 3 incomplete, 70 internal error "
        "(a bug), 130 interrupted",
    )
    p.add_argument("graph", metavar="GRAPH.json", help="the transition graph (see docs/checker.md)")
    prop = p.add_mutually_exclusive_group()
    prop.add_argument("--ltl", metavar="FORMULA", help="LTL formula to check on all runs")
    prop.add_argument("--invariant", metavar="PROP", help="propositional formula for all states")
    p.add_argument(
        "--fair-weak",
        metavar="LABEL",
        action="append",
        default=[],
        help="weak fairness on transitions matching LABEL (exact or glob); repeatable",
    )
    p.add_argument(
        "--fair-strong",
        metavar="LABEL",
        action="append",
        default=[],
        help="strong fairness on transitions matching LABEL; repeatable",
    )
    p.add_argument("--deadlock", action="store_true", help="report reachable deadlocks")
    p.add_argument("--dfs", action="store_true", help="depth-first exploration (default BFS)")
    p.add_argument(
        "--fingerprint", action="store_true", help="store 64-bit fingerprints instead of states"
    )
    p.add_argument("--max-states", type=int, metavar="N")
    p.add_argument("--max-depth", type=int, metavar="N")
    p.add_argument("--time-limit", type=float, metavar="S", help="seconds")
    p.add_argument(
        "--memory-limit",
        type=_size,
        metavar="SIZE",
        help="resident memory, e.g. 8G or 500M (a plain number is MB; default "
        f"{DEFAULT_MEMORY_SHARE * 100:.0f}%% of the memory available at start)",
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--dot", metavar="FILE", help="write the explored graph as Graphviz DOT")
    p.add_argument("--graphml", metavar="FILE", help="write the explored graph as GraphML")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")
    p.add_argument("--workers", type=int, default=1, metavar="N", help="explore in N processes")
    p.add_argument("--cluster", metavar="ADDRESS", help="explore on a Ray cluster (or auto)")
    p.add_argument("--checkpoint", metavar="DIR", help="write checkpoints of the search to DIR")
    p.add_argument("--checkpoint-every", type=float, default=60.0, metavar="S", help="seconds")
    p.add_argument("--resume", metavar="DIR", help="continue the search checkpointed in DIR")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return _run(args)
    except LTLSyntaxError as e:
        print(f"{PREFIX}{e.args[0]}", file=sys.stderr)
        print(e.caret(), file=sys.stderr)
        return EXIT_BAD_INPUT
    except (
        GraphError,
        UnknownAtom,
        PropertyError,
        ExportTooLarge,
        CheckpointError,
        ValueError,
    ) as e:
        print(f"{PREFIX}{e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except TraceRebuildError as e:
        print(f"{PREFIX}could not rebuild the counterexample: {e}", file=sys.stderr)
        return EXIT_INCOMPLETE
    except KeyboardInterrupt:
        print(f"{PREFIX}interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as e:  # a one-line report instead of a traceback, as promised
        print(f"{PREFIX}internal error: {type(e).__name__}: {e} (this is a bug)", file=sys.stderr)
        return EXIT_INTERNAL


def _run(args: argparse.Namespace) -> int:
    for name in ("max_states", "max_depth", "time_limit"):
        value = getattr(args, name)
        if value is not None and value < 0:
            raise ValueError(f"--{name.replace('_', '-')} must not be negative")
    distribution = None
    if args.workers != 1 or args.cluster or args.checkpoint or args.resume:
        if args.checkpoint or args.resume:
            fix_hash_seed(seed_in(args.resume) if args.resume else None)
        distribution = Distribution(
            workers=args.workers,
            cluster=args.cluster,
            factory=functools.partial(load_graph, args.graph) if args.cluster else None,
            checkpoint=args.checkpoint,
            resume=args.resume,
            checkpoint_every=args.checkpoint_every,
            key=f"{args.graph} {args.ltl or args.invariant or ''} {args.deadlock}",
        )
    ts = load_graph(args.graph)
    fairness = [Fairness("weak", lb) for lb in args.fair_weak]
    fairness += [Fairness("strong", lb) for lb in args.fair_strong]
    if args.dot or args.graphml:
        graph = explored_graph(ts)
        if args.dot:
            write_dot(graph, args.dot)
        if args.graphml:
            write_graphml(graph, args.graphml)
    result = check(
        ts,
        ltl=args.ltl,
        invariant=args.invariant,
        fairness=fairness,
        search="dfs" if args.dfs else "bfs",
        store="fingerprint" if args.fingerprint else "full",
        max_states=args.max_states,
        max_depth=args.max_depth,
        time_limit=args.time_limit,
        memory_limit_mb=args.memory_limit
        if args.memory_limit is not None
        else default_memory_limit_mb(),
        deadlock=args.deadlock,
        progress=not args.quiet,
        distribution=distribution,
    )
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        print(_report(result))
    return {
        Verdict.HOLDS: EXIT_HOLDS,
        Verdict.VIOLATED: EXIT_VIOLATED,
        Verdict.INCOMPLETE: EXIT_INCOMPLETE,
    }[result.verdict]


def _report(result: Result) -> str:
    lines = [result.summary()]
    if result.trace is not None:
        kind = "lasso" if result.trace.is_lasso else "path"
        lines.append(f"Counterexample ({kind}, {len(result.trace)} steps):")
        lines.append(result.trace.format())
    return "\n".join(lines)
