"""State-space exploration with on-the-fly invariant and deadlock checking.

Breadth-first search visits states level by level, so the first violation found lies at the
smallest depth and its path is a shortest counterexample. Depth-first search keeps a stack of
states instead of levels. Both stop at the first violation, or when a limit is reached, which
makes the outcome incomplete. States deeper than `max_depth` are not visited; if any exists the
outcome is incomplete too.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

from checker.fingerprint import MASK64, PHI, SALT, collision_probability
from checker.monitor import LimitReached, Limits, Monitor, ProgressCallback, after_states
from checker.store import (
    FingerprintStore,
    FullStore,
    PathStep,
    StoreKind,
    TraceRebuildError,
    make_store,
)
from checker.system import TransitionSystem

Search = Literal["bfs", "dfs"]
Status = Literal["complete", "violation", "limit"]


@dataclass(frozen=True)
class Exploration:
    """The outcome of `explore`: complete, stopped at a violation, or stopped by a limit."""

    status: Status
    states: int
    transitions: int
    max_depth: int
    seconds: float
    peak_memory_mb: float
    store_bytes: int
    reason: str | None = None
    violation: str | None = None
    path: tuple[PathStep, ...] | None = None
    collision_probability: float | None = None


class _Stop(Exception):
    """Internal: ends the search loop with an outcome."""

    def __init__(
        self,
        status: Status,
        *,
        reason: str | None = None,
        violation: str | None = None,
        state: Any = None,
    ) -> None:
        super().__init__(reason or violation)
        self.status = status
        self.reason = reason
        self.violation = violation
        self.state = state


def explore(
    ts: TransitionSystem[Any],
    *,
    invariant: Callable[[Any], bool] | None = None,
    deadlock: bool = False,
    search: Search = "bfs",
    store: StoreKind = "full",
    limits: Limits | None = None,
    progress: ProgressCallback | None = None,
    progress_interval: float = 2.0,
) -> Exploration:
    """Explore the reachable states of `ts`, checking `invariant` and/or deadlock freedom."""
    limits = limits or Limits()
    visited = make_store(store)
    monitor = Monitor(limits, progress, progress_interval, phase=f"explore ({search})")
    run = _bfs if search == "bfs" else _dfs if search == "dfs" else None
    if run is None:
        raise ValueError(f"search must be 'bfs' or 'dfs', not {search!r}")
    stats = _Stats()
    try:
        with monitor.watch():
            run(ts, visited, invariant, deadlock, limits, monitor, stats)
        stop = None
    except _Stop as s:
        stop = s
    except LimitReached as e:  # a state's expansion outlasted a limit
        n = min(len(visited), _state_cap(limits))
        stop = _Stop("limit", reason=after_states(e.reason, n))
    seconds = monitor.elapsed()
    peak = monitor.finish()
    path = None
    lost: str | None = None
    if stop is not None and stop.status == "violation":
        try:
            path = tuple(visited.path(stop.state, ts.initial_states, ts.successors))
        except TraceRebuildError as e:  # the violation is real, only its path is lost
            lost = f"no counterexample path: {e} (a fingerprint collision)"
    truncated = stats.truncated and stop is None
    status: Status = (
        "complete"
        if stop is None and not truncated
        else (stop.status if stop is not None else "limit")
    )
    reason = stop.reason if stop is not None else None
    if lost is not None:
        reason = lost
    if truncated:
        reason = f"depth limit of {limits.max_depth} reached"
    n = min(len(visited), _state_cap(limits))  # a store may hold the one state past the cap
    return Exploration(
        status=status,
        states=n,
        transitions=stats.transitions,
        max_depth=stats.max_depth,
        seconds=seconds,
        peak_memory_mb=peak,
        store_bytes=visited.nbytes,
        reason=reason,
        violation=stop.violation if stop is not None else None,
        path=path,
        collision_probability=collision_probability(n) if store == "fingerprint" else None,
    )


class _Stats:
    __slots__ = ("max_depth", "transitions", "truncated")

    def __init__(self) -> None:
        self.transitions = 0
        self.max_depth = 0
        self.truncated = False


def _state_cap(limits: Limits) -> int:
    return sys.maxsize if limits.max_states is None else limits.max_states


def _check_initial(
    ts: TransitionSystem[Any],
    visited: FullStore | FingerprintStore,
    invariant: Callable[[Any], bool] | None,
    cap: int,
) -> list[Any]:
    roots: list[Any] = []
    for s in ts.initial_states():
        if s in visited:
            continue
        if len(visited) >= cap:
            raise _Stop("limit", reason=f"state limit of {cap} reached")
        if isinstance(visited, FullStore):
            visited.add(s, None)
        else:
            visited.add(s, FingerprintStore.NO_PARENT)
        if invariant is not None and not invariant(s):
            raise _Stop("violation", violation="invariant violated", state=s)
        roots.append(s)
    return roots


def _bfs(
    ts: TransitionSystem[Any],
    visited: FullStore | FingerprintStore,
    invariant: Callable[[Any], bool] | None,
    deadlock: bool,
    limits: Limits,
    monitor: Monitor,
    stats: _Stats,
) -> None:
    cap = _state_cap(limits)
    frontier = _check_initial(ts, visited, invariant, cap)
    if isinstance(visited, FullStore):
        _bfs_full(ts, visited.parent, frontier, invariant, deadlock, limits, monitor, stats, cap)
    else:
        _bfs_fingerprint(ts, visited, frontier, invariant, deadlock, limits, monitor, stats, cap)


def _bfs_full(
    ts: TransitionSystem[Any],
    parent: dict[Any, Any],
    frontier: list[Any],
    invariant: Callable[[Any], bool] | None,
    deadlock: bool,
    limits: Limits,
    monitor: Monitor,
    stats: _Stats,
    cap: int,
) -> None:
    """BFS with the dict store inlined: the hot loop of the checker."""
    succ = ts.successors
    max_depth = limits.max_depth
    depth = 0
    transitions = 0
    expanded = 0
    poll_at = monitor.stride
    try:
        while frontier:
            last_level = max_depth is not None and depth >= max_depth
            nxt: list[Any] = []
            push = nxt.append
            for s in frontier:
                n = 0
                for _label, t in succ(s):
                    n += 1
                    if t in parent:
                        continue
                    if last_level:
                        stats.truncated = True
                        continue
                    if len(parent) >= cap:
                        raise _Stop("limit", reason=f"state limit of {cap} reached")
                    parent[t] = s
                    if invariant is not None and not invariant(t):
                        stats.max_depth = depth + 1
                        raise _Stop("violation", violation="invariant violated", state=t)
                    push(t)
                transitions += n
                if not n and deadlock:
                    raise _Stop("violation", violation="deadlock", state=s)
                expanded += 1
                if expanded >= poll_at or monitor.due:
                    queue = len(frontier) + len(nxt)
                    reason = monitor.poll(len(parent), transitions, queue, depth)
                    poll_at = expanded + monitor.stride
                    if reason is not None:
                        raise _Stop("limit", reason=after_states(reason, len(parent)))
            frontier = nxt
            if nxt:
                depth += 1
    finally:
        stats.transitions = transitions
        stats.max_depth = max(stats.max_depth, depth)


def _bfs_fingerprint(
    ts: TransitionSystem[Any],
    store: FingerprintStore,
    frontier: list[Any],
    invariant: Callable[[Any], bool] | None,
    deadlock: bool,
    limits: Limits,
    monitor: Monitor,
    stats: _Stats,
    cap: int,
) -> None:
    """BFS over the fingerprint store, its probing inlined.

    States are numbered in the order they are queued, so the k-th state of a level whose first
    state is number `base` is number `base + k`: no per-state number needs to be kept.
    """
    succ = ts.successors
    fps = store.fps
    parents = store.parents
    slots, mask, shift, limit = store.slots, store.mask, store.shift, store.limit
    max_depth = limits.max_depth
    depth = 0
    transitions = 0
    expanded = 0
    poll_at = monitor.stride
    base = 0
    try:
        while frontier:
            last_level = max_depth is not None and depth >= max_depth
            nxt: list[Any] = []
            push = nxt.append
            for k, s in enumerate(frontier):
                me = base + k
                n = 0
                for _label, t in succ(s):
                    n += 1
                    fp = (hash(t) & MASK64) ^ SALT or 1
                    i = ((fp * PHI) & MASK64) >> shift
                    v = slots[i]
                    while v:
                        if fps[v - 1] == fp:
                            break
                        i = (i + 1) & mask
                        v = slots[i]
                    else:
                        if last_level:
                            stats.truncated = True
                            continue
                        if len(fps) >= cap:
                            raise _Stop("limit", reason=f"state limit of {cap} reached")
                        fps.append(fp)
                        parents.append(me)
                        slots[i] = len(fps)
                        if len(fps) > limit:
                            store.grow()
                            slots, mask, shift, limit = (
                                store.slots,
                                store.mask,
                                store.shift,
                                store.limit,
                            )
                        if invariant is not None and not invariant(t):
                            stats.max_depth = depth + 1
                            raise _Stop("violation", violation="invariant violated", state=t)
                        push(t)
                transitions += n
                if not n and deadlock:
                    raise _Stop("violation", violation="deadlock", state=s)
                expanded += 1
                if expanded >= poll_at or monitor.due:
                    queue = len(frontier) - k + len(nxt)
                    reason = monitor.poll(len(fps), transitions, queue, depth)
                    poll_at = expanded + monitor.stride
                    if reason is not None:
                        raise _Stop("limit", reason=after_states(reason, len(fps)))
            base += len(frontier)
            frontier = nxt
            if nxt:
                depth += 1
    finally:
        stats.transitions = transitions
        stats.max_depth = max(stats.max_depth, depth)


def _dfs(
    ts: TransitionSystem[Any],
    visited: FullStore | FingerprintStore,
    invariant: Callable[[Any], bool] | None,
    deadlock: bool,
    limits: Limits,
    monitor: Monitor,
    stats: _Stats,
) -> None:
    """Depth-first order with an explicit stack; a state is marked visited when pushed."""
    cap = _state_cap(limits)
    roots = _check_initial(ts, visited, invariant, cap)
    succ = ts.successors
    key = visited.key
    add = visited.add
    max_depth = sys.maxsize if limits.max_depth is None else limits.max_depth
    stack = roots[::-1]
    depths = [0] * len(stack)
    deepest = 0
    transitions = 0
    expanded = 0
    poll_at = monitor.stride
    try:
        while stack:
            s = stack.pop()
            d = depths.pop()
            if d > deepest:
                deepest = d
            n = 0
            ks = key(s)
            for _label, t in succ(s):
                n += 1
                if d >= max_depth:
                    if t not in visited:
                        stats.truncated = True
                    continue
                if not add(t, ks):
                    continue
                if len(visited) > cap:
                    raise _Stop("limit", reason=f"state limit of {cap} reached")
                if invariant is not None and not invariant(t):
                    deepest = max(deepest, d + 1)
                    raise _Stop("violation", violation="invariant violated", state=t)
                stack.append(t)
                depths.append(d + 1)
            transitions += n
            if not n and deadlock:
                raise _Stop("violation", violation="deadlock", state=s)
            expanded += 1
            if expanded >= poll_at or monitor.due:
                reason = monitor.poll(len(visited), transitions, len(stack), deepest)
                poll_at = expanded + monitor.stride
                if reason is not None:
                    raise _Stop("limit", reason=after_states(reason, len(visited)))
    finally:
        stats.transitions = transitions
        stats.max_depth = deepest
