"""`check`: the one entry point that picks the right search for the property and limits."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

from checker.checkpoint import Checkpointer, Resumed
from checker.cluster import RayPool
from checker.emptiness import find_fair_accepting_run
from checker.explore import Exploration, Search, explore
from checker.ltl.parser import LTLSyntaxError
from checker.ltl.syntax import Formula, Not, render
from checker.ltl.translate import translate
from checker.monitor import Limits, Monitor, ProgressCallback, StderrProgress, gc_paused
from checker.parallel import Backend, Distribution, ForkPool, InProcess, Plan, explore_partitioned
from checker.product import Product
from checker.props import (
    PropertyError,
    as_formula,
    atoms_of,
    compile_predicate,
    evaluators,
    invariant_of,
)
from checker.result import Result, Verdict
from checker.store import PathStep, StoreKind
from checker.system import Fairness, TransitionSystem, describe_state
from checker.trace import Step, Trace

__all__ = ["LTLSyntaxError", "PropertyError", "check"]


@gc_paused()
def check(
    ts: TransitionSystem[Any],
    *,
    ltl: str | Formula | None = None,
    invariant: str | Formula | None = None,
    fairness: Sequence[Fairness] = (),
    search: Search = "bfs",
    store: StoreKind = "full",
    max_states: int | None = None,
    max_depth: int | None = None,
    time_limit: float | None = None,
    memory_limit_mb: float | None = None,
    deadlock: bool = False,
    progress: bool | ProgressCallback = True,
    progress_interval: float = 2.0,
    distribution: Distribution | None = None,
) -> Result:
    """Check an LTL formula or an invariant on `ts` (or only explore it, e.g. for deadlocks).

    `ltl` is checked on every infinite run (under `fairness`); `invariant` is a propositional
    formula that must hold in every reachable state. Give at most one of them. With
    `deadlock=True` a reachable state without successors is a violation too. `search` and
    `store` choose breadth- or depth-first order and full states or 64-bit fingerprints for
    explorations; LTL formulas not of the form `G p` always use the depth-first product search.
    Any limit that stops the search makes the verdict `incomplete`. `distribution` spreads
    breadth-first explorations over processes or a cluster, with checkpoints (see
    `checker.parallel.Distribution`). Raises `LTLSyntaxError`,
    `UnknownAtom` or `PropertyError` (a ValueError) for bad properties.
    """
    if ltl is not None and invariant is not None:
        raise ValueError("give either ltl or invariant, not both")
    if search not in ("bfs", "dfs"):
        raise ValueError(f"search must be 'bfs' or 'dfs', not {search!r}")
    if store not in ("full", "fingerprint"):
        raise ValueError(f"store must be 'full' or 'fingerprint', not {store!r}")
    fair = list(fairness)
    for f in fair:
        if not isinstance(f, Fairness):
            raise TypeError(f"fairness constraints must be Fairness objects, not {f!r}")
    limits = Limits(max_states, max_depth, time_limit, memory_limit_mb)
    callback: ProgressCallback | None
    if progress is True:
        callback = StderrProgress()
    elif progress is False or progress is None:
        callback = None
    else:
        callback = progress

    def run_explore(
        pred: Callable[[Any], bool] | None, dead: bool, formula: Formula | None = None
    ) -> Exploration:
        if distribution is not None:
            return explore_partitioned(
                ts,
                _plan(ts, distribution, formula, dead, str(ltl or invariant or "")),
                invariant=formula,
                deadlock=dead,
                limits=limits,
                progress=callback,
                progress_interval=progress_interval,
            )
        return explore(
            ts,
            invariant=pred,
            deadlock=dead,
            search=search,
            store=store,
            limits=limits,
            progress=callback,
            progress_interval=progress_interval,
        )

    if invariant is not None:
        formula = as_formula(invariant)
        evs = evaluators(ts, atoms_of(formula))
        pred = compile_predicate(formula, evs)
        text = invariant if isinstance(invariant, str) else render(formula)
        return _from_exploration(
            ts, f"invariant {text}", run_explore(pred, deadlock, formula), formula, evs
        )

    if ltl is None:
        name = "deadlock freedom" if deadlock else "exploration"
        return _from_exploration(ts, name, run_explore(None, deadlock), None, {})

    formula = as_formula(ltl)
    text = ltl if isinstance(ltl, str) else render(formula)
    evs = evaluators(ts, atoms_of(formula))
    started = time.monotonic()
    if deadlock:
        first = run_explore(None, True)
        if first.status != "complete":
            return _from_exploration(ts, text, first, formula, evs)
    inv = invariant_of(formula)
    if inv is not None:
        res = _from_exploration(
            ts, text, run_explore(compile_predicate(inv, evs), False, inv), formula, evs
        )
        if res.violation == "invariant violated":
            res = _replace(res, violation="safety violation (G p)")
        return _replace(res, seconds=time.monotonic() - started)

    automaton = translate(Not(formula))
    product = Product(ts, automaton, [evs[a] for a in automaton.atoms], fair)
    monitor = Monitor(limits, callback, progress_interval, phase="ltl (product dfs)")
    out = find_fair_accepting_run(product, store=store, limits=limits, monitor=monitor)
    verdict = {
        "empty": Verdict.HOLDS,
        "limit": Verdict.INCOMPLETE,
        "lasso": Verdict.VIOLATED,
        "prefix": Verdict.VIOLATED,
    }[out.status]
    trace = None
    violation = None
    if out.status in ("lasso", "prefix"):
        steps = [(lb, node[0]) for lb, node in out.path]
        trace = _trace(ts, steps, formula, evs, out.loop_start, out.loop_label)
        violation = "acceptance cycle" if out.status == "lasso" else "bad prefix"
    return Result(
        verdict=verdict,
        property=text,
        reason=out.reason,
        violation=violation,
        states=out.states,
        transitions=out.transitions,
        product_states=out.product_states,
        max_depth=out.max_depth,
        seconds=time.monotonic() - started,
        peak_memory_mb=out.peak_memory_mb,
        fingerprint_collision_probability=out.collision_probability,
        trace=trace,
        automaton_states=automaton.num_states,
    )


def _from_exploration(
    ts: TransitionSystem[Any],
    text: str,
    ex: Exploration,
    formula: Formula | None,
    evs: dict[str, Callable[[Any], bool]],
) -> Result:
    verdict = {
        "complete": Verdict.HOLDS,
        "violation": Verdict.VIOLATED,
        "limit": Verdict.INCOMPLETE,
    }[ex.status]
    trace = None
    if ex.path is not None:
        trace = _trace(ts, list(ex.path), formula, evs, None, None)
    return Result(
        verdict=verdict,
        property=text,
        reason=ex.reason,
        violation=ex.violation,
        states=ex.states,
        transitions=ex.transitions,
        max_depth=ex.max_depth,
        seconds=ex.seconds,
        peak_memory_mb=ex.peak_memory_mb,
        fingerprint_collision_probability=ex.collision_probability,
        trace=trace,
    )


def _trace(
    ts: TransitionSystem[Any],
    path: Sequence[PathStep],
    formula: Formula | None,
    evs: dict[str, Callable[[Any], bool]],
    loop_start: int | None,
    loop_label: str | None,
) -> Trace:
    names = atoms_of(formula) if formula is not None else ()
    steps = tuple(
        Step(
            label=lb,
            state=s,
            text=describe_state(ts, s),
            atoms=tuple(a for a in names if evs[a](s)),
        )
        for lb, s in path
    )
    return Trace(steps, loop_start, loop_label)


def _replace(res: Result, **changes: Any) -> Result:
    return replace(res, **changes)


def _plan(
    ts: TransitionSystem[Any],
    dist: Distribution,
    invariant: Formula | None,
    deadlock: bool,
    name: str,
) -> Plan:
    """The backend and checkpoints a distributed search runs with."""
    factory = dist.factory or (lambda: ts)
    key = dist.key or name
    resume = Resumed(dist.resume, key, dist.workers) if dist.resume is not None else None
    directory = dist.checkpoint or dist.resume
    ckpt = Checkpointer(directory, key, dist.checkpoint_every) if directory is not None else None
    backend: Backend
    if dist.cluster is not None:
        backend = RayPool(dist.cluster, dist.workers, factory, invariant, deadlock)
    elif dist.workers > 1:
        backend = ForkPool(dist.workers, factory, invariant, deadlock)
    else:
        backend = InProcess(factory, invariant, deadlock)
    return Plan(backend, ckpt, resume)
