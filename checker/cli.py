"""Command line: check an LTL formula or invariant on a JSON graph.

Exit status: 0 the property holds, 1 it is violated (the counterexample is printed), 2 bad
input (one-line message on stderr), 3 incomplete (a limit stopped the search).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import NoReturn

from checker.api import check
from checker.export import ExportTooLarge, explored_graph, write_dot, write_graphml
from checker.graph import GraphError, load_graph
from checker.ltl.parser import LTLSyntaxError
from checker.props import PropertyError
from checker.result import Result, Verdict
from checker.store import TraceRebuildError
from checker.system import Fairness, UnknownAtom

EXIT_HOLDS, EXIT_VIOLATED, EXIT_BAD_INPUT, EXIT_INCOMPLETE = 0, 1, 2, 3


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see --help)\n")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="python -m checker",
        description="Explicit-state LTL model checker for JSON transition graphs.",
        epilog="exit status: 0 holds, 1 violated, 2 bad input, 3 incomplete",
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
    p.add_argument("--memory-limit", type=float, metavar="MB")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--dot", metavar="FILE", help="write the explored graph as Graphviz DOT")
    p.add_argument("--graphml", metavar="FILE", help="write the explored graph as GraphML")
    p.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return _run(args)
    except LTLSyntaxError as e:
        print(f"error: {e.args[0]}", file=sys.stderr)
        print(e.caret(), file=sys.stderr)
        return EXIT_BAD_INPUT
    except (GraphError, UnknownAtom, PropertyError, ExportTooLarge, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except TraceRebuildError as e:
        print(f"error: could not rebuild the counterexample: {e}", file=sys.stderr)
        return EXIT_INCOMPLETE
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # a one-line report instead of a traceback, as promised
        print(f"error: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


def _run(args: argparse.Namespace) -> int:
    for name in ("max_states", "max_depth", "time_limit", "memory_limit"):
        value = getattr(args, name)
        if value is not None and value < 0:
            raise ValueError(f"--{name.replace('_', '-')} must not be negative")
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
        memory_limit_mb=args.memory_limit,
        deadlock=args.deadlock,
        progress=not args.quiet,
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
