"""Parse every .asl file under a directory (e.g. a checkout of Jason's examples) and report.

    python benchmarks/parse_corpus.py DIR [DIR ...] [-I INCLUDE_DIR ...]

Includes are resolved next to each file; a file whose include is missing is counted apart.
This script measures; it asserts nothing.
"""

from __future__ import annotations

import sys
import time
from collections import Counter
from pathlib import Path

from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_file, parse_program
from agentbox.lang.printer import print_program


def main(args: list[str]) -> None:
    dirs = [a for i, a in enumerate(args) if a != "-I" and (i == 0 or args[i - 1] != "-I")]
    include = [args[i + 1] for i, a in enumerate(args) if a == "-I"]
    files = sorted(f for d in dirs for f in Path(d).rglob("*.asl"))
    ok, failed, missing = 0, [], []
    plans = 0
    round_trips = 0
    start = time.perf_counter()
    for f in files:
        try:
            p = parse_file(f, include)
            ok += 1
            plans += len(p.plans)
            again = parse_program(print_program(p), str(f), resolve_includes=False)
            round_trips += again == parse_program(f.read_text(), str(f), resolve_includes=False)
        except AgentSpeakSyntaxError as e:
            (missing if "cannot find the included file" in e.message else failed).append(e)
    seconds = time.perf_counter() - start
    print(
        f"{len(files)} files: {ok} parse, {len(failed)} syntax errors, {len(missing)} missing includes"
    )
    print(
        f"{plans} plans in {seconds:.2f} s; {round_trips} of {ok} print and parse back to the same AST"
    )
    reasons = Counter(e.message.split(";")[0] for e in failed)
    for e in failed:
        print(f"  {str(e).splitlines()[0]}")
    for e in missing:
        print(f"  {e.location}: {e.message.split(' (')[0]}")
    if reasons:
        print("by reason:", dict(reasons))


if __name__ == "__main__":
    main(sys.argv[1:])
