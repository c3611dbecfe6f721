"""Random walks: bounded random simulations of a transition system too big to explore.

Each walk starts in an initial state and takes a successor chosen at random (from a seeded
`random.Random`, so a seed gives the same walks every time) until it has taken `depth` steps
or reaches a state without successors. A walk checks each state against the property's
invariant part (`G p`: the first bad state ends the search with a shortest-so-far path), and,
for other LTL formulas, each lasso it closes (a step back to a state already on the walk, or a
dead end stuttering forever) against the automaton of the negated formula, keeping only fair
lassos. A violation found is a real counterexample; finding none proves nothing, so the
verdict is then *incomplete*, with the coverage (distinct states reached) in the reason.
"""

from __future__ import annotations

import random
import time
from collections.abc import Sequence
from typing import Any

from checker.ltl.syntax import Formula, Not, render
from checker.ltl.translate import translate
from checker.props import as_formula, atoms_of, compile_predicate, evaluators, invariant_of
from checker.result import Result, Verdict
from checker.system import STUTTER, Fairness, TransitionSystem, describe_state
from checker.trace import Step, Trace

__all__ = ["random_walks"]


def random_walks(
    ts: TransitionSystem[Any],
    ltl: str | Formula,
    *,
    walks: int,
    depth: int,
    seed: int = 0,
    fairness: Sequence[Fairness] = (),
    time_limit: float | None = None,
) -> Result:
    """Run `walks` random walks of at most `depth` steps on `ts`, looking for a violation of
    `ltl`; the verdict is violated (with the walk as trace) or incomplete."""
    if walks < 1 or depth < 0:
        raise ValueError("random walks need walks >= 1 and depth >= 0")
    started = time.monotonic()
    formula = as_formula(ltl)
    text = ltl if isinstance(ltl, str) else render(formula)
    names = atoms_of(formula)
    evs = evaluators(ts, names)
    inv = invariant_of(formula)
    good = compile_predicate(inv, evs) if inv is not None else None
    automaton = translate(Not(formula)) if inv is None else None
    rng = random.Random(seed)
    initial = list(ts.initial_states())
    seen: set[int] = set()
    transitions = 0
    deepest = 0
    done = 0

    def atoms(s: Any) -> frozenset[str]:
        return frozenset(a for a in names if evs[a](s))

    def result(verdict: Verdict, trace: Trace | None, violation: str | None) -> Result:
        reach = f"{done:,} random walk{'s' if done != 1 else ''} of at most {depth} steps"
        reason = None
        if verdict is Verdict.INCOMPLETE:
            reason = (
                f"{reach} (seed {seed}) reached {len(seen):,} distinct states and found no "
                "violation"
            )
        return Result(
            verdict=verdict,
            property=text,
            reason=reason,
            violation=violation,
            states=len(seen),
            transitions=transitions,
            max_depth=deepest,
            seconds=time.monotonic() - started,
            trace=trace,
        )

    def trace_of(path: list[tuple[str | None, Any]], loop: int | None, back: str | None) -> Trace:
        steps = tuple(
            Step(lb, s, describe_state(ts, s), tuple(a for a in names if evs[a](s)))
            for lb, s in path
        )
        return Trace(steps, loop, back)

    for _ in range(walks):
        if not initial or (time_limit is not None and time.monotonic() - started > time_limit):
            break
        done += 1
        s = rng.choice(initial)
        path: list[tuple[str | None, Any]] = [(None, s)]
        words = [atoms(s)]
        labels_out: list[list[str]] = []
        where = {s: 0}
        seen.add(hash(s))
        if good is not None and not good(s):
            return result(Verdict.VIOLATED, trace_of(path, None, None), "invariant violated")
        for _step in range(depth):
            succ = list(ts.successors(s))
            labels_out.append([lb for lb, _t in succ])
            if not succ:  # a dead end stutters forever: the lasso s (s)^ω
                if automaton is not None and automaton.accepts(words, [words[-1]]):
                    trace = trace_of(path, len(path) - 1, STUTTER)
                    return result(Verdict.VIOLATED, trace, "acceptance cycle")
                break
            label, t = succ[rng.randrange(len(succ))]
            transitions += 1
            seen.add(hash(t))
            k = where.get(t)
            if k is not None and automaton is not None:
                cycle_labels = [lb or "" for lb, _s in path[k + 1 :]] + [label]
                if _fair(fairness, labels_out[k:], cycle_labels) and automaton.accepts(
                    words[:k], words[k:]
                ):
                    trace = trace_of(path, k, label)
                    return result(Verdict.VIOLATED, trace, "acceptance cycle")
            path.append((label, t))
            words.append(atoms(t))
            where.setdefault(t, len(path) - 1)
            deepest = max(deepest, len(path) - 1)
            if good is not None and not good(t):
                trace = trace_of(path, None, None)
                return result(Verdict.VIOLATED, trace, "safety violation (G p)")
            s = t
    return result(Verdict.INCOMPLETE, None, None)


def _fair(
    fairness: Sequence[Fairness], enabled: Sequence[Sequence[str]], taken: Sequence[str]
) -> bool:
    """Whether a cycle whose states have the outgoing labels `enabled` and whose steps take
    `taken` is fair: weak constraints enabled all along and strong ones enabled somewhere are
    taken on it."""
    for f in fairness:
        on = [any(f.matches(lb) for lb in labels) for labels in enabled]
        must = all(on) if f.kind == "weak" else any(on)
        if must and not any(f.matches(lb) for lb in taken):
            return False
    return True
