"""Breadth-first exploration in several processes over a hash-partitioned visited set.

Each worker builds its own copy of the transition system and owns the states whose 64-bit
fingerprint is ``i`` modulo the number of workers. The search runs level by level, in step:

1. every worker expands the states of its share of the level, and sends each successor's
   fingerprint, with its parent's, to the successor's owner (states never leave the worker
   that computed them: agent states hold compiled code and do not pickle);
2. every owner keeps the fingerprints it has not seen, the first proposer winning (workers in
   order), and tells each proposer which of its successors are new;
3. every worker keeps its new successors as its share of the next level and checks the
   invariant on them.

So the workers visit the same states as one process, level by level: a violation is found at
the smallest depth (a shortest counterexample for invariants and deadlocks), and a complete
search counts the same states and transitions. The visited set holds fingerprints, so the
collision probability of `checker.fingerprint` applies. A counterexample is rebuilt as TLC
does: its chain of parent fingerprints is collected from the owners, and one worker replays
it from the initial states, returning the index of the successor taken at each step, which
the caller replays on its own copy of the system (so its hash seed does not matter).

The coordinator (`explore_partitioned`) drives any `Backend`: `InProcess` (one worker, in
this process: the engine under `--checkpoint` without `--workers`), `ForkPool` (processes
forked from this one; the system is inherited, not pickled) and, in `checker.cluster`, Ray
actors. Checkpoints (`checker.checkpoint`) are written between levels.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import time
import traceback
from array import array
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any, Protocol

from checker.checkpoint import dump_states, load_states, load_worker, prepare, save_worker
from checker.explore import Exploration
from checker.fingerprint import collision_probability, fingerprint
from checker.ltl.syntax import Formula
from checker.monitor import Limits, ProgressCallback, ProgressInfo, current_rss_mb
from checker.props import atoms_of, compile_predicate, evaluators
from checker.store import PathStep
from checker.system import TransitionSystem

NO_PARENT = 0
"""The parent fingerprint of an initial state (fingerprints are never 0)."""

Factory = Callable[[], TransitionSystem[Any]]


@dataclass
class StepInfo:
    """What a worker reports after admitting and expanding its share of a level."""

    admitted: int = 0
    expanded: int = 0
    transitions: int = 0
    queue: int = 0
    violation: str | None = None
    violation_fp: int = 0
    limit: str | None = None
    memory_mb: float = 0.0


@dataclass
class ClaimInfo:
    """What an owner reports after deduplicating the proposals sent to it."""

    new: int = 0
    truncated: bool = False
    owned: int = 0


def owner_of(fp: int, count: int) -> int:
    """The worker that owns fingerprint `fp`."""
    return (fp >> 17) % count


class PartitionWorker:
    """One worker's share of the search: the fingerprints it owns (with their parents) and the
    states of the current level that it expands. Used in this process, in a forked process or
    as a Ray actor; every method's arguments and results pickle."""

    def __init__(
        self,
        index: int,
        count: int,
        factory: Factory,
        invariant: Formula | None,
        deadlock: bool,
    ) -> None:
        self.index = index
        self.count = count
        self.ts = factory()
        prepare(self.ts)  # for checkpoints: before the search fills caches
        self.invariant = invariant
        self.pred: Callable[[Any], bool] | None = None
        if invariant is not None:
            self.pred = compile_predicate(invariant, evaluators(self.ts, atoms_of(invariant)))
        self.deadlock = deadlock
        self.owned: dict[int, int] = {}  # fingerprint -> parent fingerprint
        self.pending: dict[int, Any] = {}  # fingerprint -> successor awaiting its owner's word
        self.frontier: list[tuple[int, Any]] = []  # (fingerprint, state) of the current level

    # ---- the search ---------------------------------------------------------------------

    def begin(self) -> list[bytes]:
        """Propose this worker's share of the initial states (every `count`-th)."""
        out = [array("Q") for _ in range(self.count)]
        for k, s in enumerate(self.ts.initial_states()):
            if k % self.count != self.index:
                continue
            fp = fingerprint(s)
            if fp not in self.pending:
                self.pending[fp] = s
                box = out[owner_of(fp, self.count)]
                box.append(fp)
                box.append(NO_PARENT)
        return [b.tobytes() for b in out]

    def claim(self, inboxes: Sequence[bytes], dry: bool) -> tuple[ClaimInfo, list[bytes]]:
        """Keep the proposed fingerprints not seen before, the first proposer winning; with
        `dry` (past the depth limit) keep nothing and only say whether any was new."""
        info = ClaimInfo()
        owned = self.owned
        grants = []
        for data in inboxes:
            box = array("Q")
            box.frombytes(data)
            granted = array("Q")
            for k in range(0, len(box), 2):
                fp = box[k]
                if fp in owned:
                    continue
                if dry:
                    info.truncated = True
                    continue
                owned[fp] = box[k + 1]
                granted.append(fp)
            info.new += len(granted)
            grants.append(granted.tobytes())
        info.owned = len(owned)
        return info, grants

    def admit(self, grants: Sequence[bytes]) -> StepInfo:
        """Make the granted successors this worker's share of the next level; check the
        invariant on them."""
        info = StepInfo()
        pending = self.pending
        frontier: list[tuple[int, Any]] = []
        pred = self.pred
        for data in grants:
            box = array("Q")
            box.frombytes(data)
            for fp in box:
                s = pending[fp]
                frontier.append((fp, s))
                if pred is not None and info.violation is None and not pred(s):
                    info.violation = "invariant violated"
                    info.violation_fp = fp
        self.pending = {}
        self.frontier = frontier
        info.admitted = len(frontier)
        info.queue = len(frontier)
        info.memory_mb = current_rss_mb()
        return info

    def expand(self, budget: float | None) -> tuple[StepInfo, list[bytes]]:
        """Expand this worker's share of the level, proposing successors to their owners;
        stop early past `budget` seconds (a time limit)."""
        info = StepInfo()
        count = self.count
        out = [array("Q") for _ in range(count)]
        pending = self.pending
        succ = self.ts.successors
        deadline = None if budget is None else time.monotonic() + budget
        transitions = 0
        expanded = 0
        for fp_s, s in self.frontier:
            n = 0
            for _label, t in succ(s):
                n += 1
                fp = fingerprint(t)
                if fp in pending:
                    continue
                pending[fp] = t
                box = out[(fp >> 17) % count]
                box.append(fp)
                box.append(fp_s)
            transitions += n
            expanded += 1
            if not n and self.deadlock:
                info.violation = "deadlock"
                info.violation_fp = fp_s
                break
            if deadline is not None and not expanded & 31 and time.monotonic() >= deadline:
                info.limit = "time"
                break
        self.frontier = []
        info.expanded = expanded
        info.transitions = transitions
        info.queue = len(pending)
        info.memory_mb = current_rss_mb()
        return info, [b.tobytes() for b in out]

    def give(self, counts: Sequence[int]) -> list[bytes]:
        """Hand `counts[j]` states of this worker's level to worker j (the last ones, pickled
        with `checker.checkpoint.dump_states`): the coordinator evens out the levels."""
        out = []
        for k in counts:
            if k <= 0:
                out.append(b"")
                continue
            moved, self.frontier = self.frontier[-k:], self.frontier[:-k]
            out.append(dump_states(self.ts, moved))
        return out

    def take(self, gifts: Sequence[bytes]) -> int:
        """Add the states other workers gave (see `give`) to this worker's level."""
        for data in gifts:
            if data:
                self.frontier.extend(load_states(self.ts, data))
        return len(self.frontier)

    # ---- counterexamples and results ------------------------------------------------------

    def parents(self, fps: Sequence[int]) -> list[int]:
        """The parent fingerprint of each of `fps` this worker owns (-1 for the others)."""
        return [self.owned.get(fp, -1) for fp in fps]

    def replay(self, chain: Sequence[int]) -> list[tuple[int, str | None]] | str:
        """Follow a chain of fingerprints from the initial states: the index of the initial
        state, then of the successor taken at each step with its label (or why it failed)."""
        initial = list(self.ts.initial_states())
        first = next((k for k, s in enumerate(initial) if fingerprint(s) == chain[0]), None)
        if first is None:
            return "no initial state has the first fingerprint of the path"
        steps: list[tuple[int, str | None]] = [(first, None)]
        cur = initial[first]
        for fp in chain[1:]:
            hit = next(
                (
                    (k, lb, t)
                    for k, (lb, t) in enumerate(self.ts.successors(cur))
                    if fingerprint(t) == fp
                ),
                None,
            )
            if hit is None:
                return "a fingerprint of the path matches no successor"
            steps.append((hit[0], hit[1]))
            cur = hit[2]
        return steps

    def summary(self) -> Any:
        """What the system noted during the search (`share()`), for the caller to merge."""
        share = getattr(self.ts, "share", None)
        return share() if callable(share) else None

    # ---- checkpoints ------------------------------------------------------------------------

    def save(self, path: str) -> int:
        """Write this worker's owned fingerprints and current level to `path` (atomically)."""
        return save_worker(path, self.ts, self.owned, self.frontier)

    def load(self, path: str) -> int:
        """Read back what `save` wrote; returns the size of the level."""
        self.owned, self.frontier = load_worker(path, self.ts)
        return len(self.frontier)


class Backend(Protocol):
    """Runs the same method on every worker, with one argument tuple per worker."""

    count: int

    def call(self, method: str, args: Sequence[tuple[Any, ...]]) -> list[Any]: ...

    def call_one(self, method: str, args: tuple[Any, ...]) -> Any:
        """Run a method on the first worker only."""
        ...

    def close(self) -> None: ...


class InProcess:
    """One worker in this process."""

    def __init__(self, factory: Factory, invariant: Formula | None, deadlock: bool) -> None:
        self.count = 1
        self.worker = PartitionWorker(0, 1, factory, invariant, deadlock)

    def call(self, method: str, args: Sequence[tuple[Any, ...]]) -> list[Any]:
        return [getattr(self.worker, method)(*args[0])]

    def call_one(self, method: str, args: tuple[Any, ...]) -> Any:
        return getattr(self.worker, method)(*args)

    def close(self) -> None:
        pass


class WorkerError(RuntimeError):
    """A worker process failed: its traceback is the message."""


def _serve(
    conn: Connection, index: int, count: int, factory: Factory, inv: Any, dead: bool
) -> None:
    """A forked worker's loop: run each (method, args) received, send back the result."""
    try:
        worker = PartitionWorker(index, count, factory, inv, dead)
    except BaseException:
        conn.send(("error", traceback.format_exc()))
        return
    conn.send(("ok", None))
    while True:
        try:
            message = conn.recv()
        except EOFError:
            return
        if message is None:
            return
        method, args = message
        try:
            conn.send(("ok", getattr(worker, method)(*args)))
        except BaseException:
            conn.send(("error", traceback.format_exc()))


class ForkPool:
    """Workers in processes forked from this one: the system (and the factory) is inherited,
    so nothing of it is pickled; only fingerprints travel, through pipes."""

    def __init__(
        self, count: int, factory: Factory, invariant: Formula | None, deadlock: bool
    ) -> None:
        if "fork" not in multiprocessing.get_all_start_methods():
            raise RuntimeError("--workers needs the fork start method (Linux, macOS)")
        ctx = multiprocessing.get_context("fork")
        self.count = count
        self.conns: list[Connection] = []
        self.procs: list[Any] = []
        for i in range(count):
            mine, theirs = ctx.Pipe()
            p = ctx.Process(
                target=_serve, args=(theirs, i, count, factory, invariant, deadlock), daemon=True
            )
            p.start()
            theirs.close()
            self.conns.append(mine)
            self.procs.append(p)
        self._gather()

    def _gather(self) -> list[Any]:
        results: list[Any] = [None] * self.count
        waiting = dict(enumerate(self.conns))
        while waiting:
            for ready in wait(list(waiting.values())):
                conn: Connection = ready  # type: ignore[assignment]
                i = self.conns.index(conn)
                try:
                    status, value = conn.recv()
                except EOFError:
                    raise WorkerError(f"worker {i} died") from None
                if status == "error":
                    raise WorkerError(f"worker {i} failed:\n{value}")
                results[i] = value
                del waiting[i]
        return results

    def call(self, method: str, args: Sequence[tuple[Any, ...]]) -> list[Any]:
        for conn, a in zip(self.conns, args, strict=True):
            conn.send((method, a))
        return self._gather()

    def call_one(self, method: str, args: tuple[Any, ...]) -> Any:
        self.conns[0].send((method, args))
        status, value = self.conns[0].recv()
        if status == "error":
            raise WorkerError(f"worker 0 failed:\n{value}")
        return value

    def rss_mb(self) -> float:
        return sum(_rss_of(p.pid) for p in self.procs)

    def close(self) -> None:
        for conn in self.conns:
            try:
                conn.send(None)
                conn.close()
            except OSError:
                pass
        for p in self.procs:
            p.join(timeout=2)
            if p.is_alive():
                p.kill()


def _rss_of(pid: int | None) -> float:
    try:
        with open(f"/proc/{pid}/statm", "rb") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / (1024 * 1024)
    except (OSError, ValueError, IndexError):
        return 0.0


@dataclass
class Plan:
    """How to run a partitioned search: the backend, and checkpoints (see checker.checkpoint)."""

    backend: Backend
    checkpoint: Any = None  # a checker.checkpoint.Checkpointer, or None
    resume: Any = None  # a checker.checkpoint.Resumed, or None
    notes: list[str] = field(default_factory=list)


def explore_partitioned(
    ts: TransitionSystem[Any],
    plan: Plan,
    *,
    invariant: Formula | None,
    deadlock: bool,
    limits: Limits,
    progress: ProgressCallback | None,
    progress_interval: float = 2.0,
    phase: str = "explore (bfs)",
) -> Exploration:
    """Breadth-first search on `plan.backend`'s workers (which build their own systems; `ts`,
    this process's copy, replays the counterexample). Same outcome as `checker.explore` with
    the fingerprint store, except that a search stopped at a violation may have counted a
    different number of states (a whole level is expanded at once)."""
    backend = plan.backend
    n = backend.count
    start = time.monotonic()
    cap = sys.maxsize if limits.max_states is None else limits.max_states
    states = transitions = depth = 0
    memory = peak = current_rss_mb()
    next_report = start + progress_interval
    status, reason, violation, path = "complete", None, None, None
    truncated = False

    def report(queue: int) -> None:
        nonlocal next_report
        now = time.monotonic()
        if progress is None or now < next_report:
            return
        next_report = now + progress_interval
        elapsed = now - start
        progress(
            ProgressInfo(
                phase=phase,
                seconds=elapsed,
                states=states,
                transitions=transitions,
                queue=queue,
                depth=depth,
                states_per_second=states / elapsed if elapsed > 0 else 0.0,
                memory_mb=memory,
            )
        )

    def over_limit() -> str | None:
        elapsed = time.monotonic() - start
        if limits.time_limit is not None and elapsed >= limits.time_limit:
            return f"time limit of {limits.time_limit:g} s reached"
        if limits.memory_limit_mb is not None and memory >= limits.memory_limit_mb:
            return f"memory limit of {limits.memory_limit_mb:,.0f} MB reached"
        return None

    def budget() -> float | None:
        if limits.time_limit is None:
            return None
        return max(0.0, limits.time_limit - (time.monotonic() - start))

    resumed = plan.resume
    if resumed is not None:
        sizes = backend.call("load", [(resumed.worker_file(i),) for i in range(n)])
        states, transitions, depth = resumed.states, resumed.transitions, resumed.depth
        start -= resumed.seconds
        queue = sum(sizes)
        fresh = False
    else:
        proposals = backend.call("begin", [() for _ in range(n)])
        fresh = True
    try:
        while True:
            if fresh:
                dry = (
                    limits.max_depth is not None and (depth + 1 if states else 0) > limits.max_depth
                )
                inboxes = [tuple(proposals[i][j] for i in range(n)) for j in range(n)]
                claims = backend.call("claim", [(inboxes[j], dry) for j in range(n)])
                new = sum(c.new for c, _ in claims)
                if dry:
                    truncated = any(c.truncated for c, _ in claims)
                    break
                states += new
                if states > cap:
                    status, reason = "limit", f"state limit of {cap} reached"
                    break
                if states > new and new:
                    depth += 1
                if not new:
                    break
                grants = [tuple(claims[j][1][i] for j in range(n)) for i in range(n)]
                admitted = backend.call("admit", [(grants[i],) for i in range(n)])
                queue = sum(a.queue for a in admitted)
                memory = _memory(backend, admitted)
                peak = max(peak, memory)
                bad = [a for a in admitted if a.violation is not None]
                if bad:
                    status, violation = "violation", bad[0].violation
                    path = _counterexample(ts, backend, bad[0].violation_fp)
                    break
                moves = rebalance([a.admitted for a in admitted])
                if moves is not None:
                    gifts = backend.call("give", [(moves[i],) for i in range(n)])
                    backend.call(
                        "take", [(tuple(gifts[i][j] for i in range(n)),) for j in range(n)]
                    )
            fresh = True
            if plan.checkpoint is not None and plan.checkpoint.due():
                plan.checkpoint.write(backend, states, transitions, depth, time.monotonic() - start)
            report(queue)
            stop = over_limit()
            if stop is not None:
                status, reason = "limit", stop
                break
            expanded = backend.call("expand", [(budget(),) for _ in range(n)])
            transitions += sum(info.transitions for info, _ in expanded)
            memory = _memory(backend, [info for info, _ in expanded])
            peak = max(peak, memory)
            bad = [info for info, _ in expanded if info.violation is not None]
            if bad:
                status, violation = "violation", bad[0].violation
                path = _counterexample(ts, backend, bad[0].violation_fp)
                break
            if any(info.limit for info, _ in expanded):
                status, reason = "limit", over_limit() or "time limit reached"
                break
            proposals = [boxes for _, boxes in expanded]
            report(sum(info.queue for info, _ in expanded))
        summaries = backend.call("summary", [() for _ in range(n)])
    finally:
        backend.close()
    absorb = getattr(ts, "absorb", None)
    if callable(absorb):
        absorb([s for s in summaries if s is not None])
    if truncated and status == "complete":
        status, reason = "limit", f"depth limit of {limits.max_depth} reached"
    if isinstance(path, str):
        reason, path = f"no counterexample path: {path} (a fingerprint collision)", None
    if status == "limit" and reason is not None and "after" not in reason:
        reason = f"{reason} after {min(states, cap):,} states"
    if plan.checkpoint is not None:
        plan.checkpoint.finish(status)
    return Exploration(
        status=status,  # type: ignore[arg-type]
        states=min(states, cap),
        transitions=transitions,
        max_depth=depth,
        seconds=time.monotonic() - start,
        peak_memory_mb=peak,
        store_bytes=0,
        reason=reason,
        violation=violation,
        path=path,
        collision_probability=collision_probability(states),
    )


BALANCE_SLACK = 0.1  # a level is evened out when a worker holds this much over the mean
BALANCE_MIN = 8  # ... and over it by at least this many states (moving one costs a pickling)


def rebalance(sizes: Sequence[int]) -> list[list[int]] | None:
    """How many states each worker should hand each other (``moves[i][j]``: from i to j) so
    that every worker's level is about the mean, or None when they are even enough. Workers
    keep the successors they compute, so without this the worker that holds the initial
    states would do all the work."""
    n = len(sizes)
    total = sum(sizes)
    mean = total / n if n else 0.0
    if n < 2 or max(sizes) - mean <= max(BALANCE_SLACK * mean, BALANCE_MIN):
        return None
    target = [total // n + (1 if i < total % n else 0) for i in range(n)]
    surplus = [(i, sizes[i] - target[i]) for i in range(n) if sizes[i] > target[i]]
    deficit = [(j, target[j] - sizes[j]) for j in range(n) if sizes[j] < target[j]]
    moves = [[0] * n for _ in range(n)]
    si = di = 0
    while si < len(surplus) and di < len(deficit):
        (i, extra), (j, short) = surplus[si], deficit[di]
        k = min(extra, short)
        moves[i][j] += k
        surplus[si], deficit[di] = (i, extra - k), (j, short - k)
        si += surplus[si][1] == 0
        di += deficit[di][1] == 0
    return moves


def _memory(backend: Backend, infos: Sequence[StepInfo]) -> float:
    """The resident memory of the whole search: the workers' and this process's."""
    own = current_rss_mb()
    if isinstance(backend, InProcess):
        return own
    return own + sum(i.memory_mb for i in infos)


def _counterexample(
    ts: TransitionSystem[Any], backend: Backend, fp: int
) -> tuple[PathStep, ...] | str:
    """The path to the state with fingerprint `fp`: its parents from the owners, replayed by
    a worker into successor indices, replayed here."""
    n = backend.count
    chain = [fp]
    while True:
        answers = backend.call("parents", [([chain[-1]],) for _ in range(n)])
        parent = max(a[0] for a in answers)
        if parent == NO_PARENT:
            break
        if parent < 0 or len(chain) > 10_000_000:
            return "a parent fingerprint is missing"
        chain.append(parent)
    chain.reverse()
    steps = backend.call_one("replay", (chain,))
    if isinstance(steps, str):
        return steps
    initial = list(ts.initial_states())
    cur = initial[steps[0][0]]
    out: list[PathStep] = [(None, cur)]
    for k, label in steps[1:]:
        succ = list(ts.successors(cur))
        if k >= len(succ) or succ[k][0] != label:
            return "the successors differ between the workers and this process"
        cur = succ[k][1]
        out.append((label, cur))
    return tuple(out)


@dataclass(frozen=True)
class Distribution:
    """How `checker.check` spreads a breadth-first search: `workers` processes (forked, or Ray
    actors with `cluster`: an address or "auto"), checkpoints into `checkpoint` every
    `checkpoint_every` seconds, or a search resumed from `resume`. With `cluster` (or when a
    worker should not inherit this process's copy of the system), `factory` builds the system
    in each worker; it must pickle. `key` names the check in checkpoints (the property's text
    when empty). Liveness properties other than `G p` are checked in one process."""

    workers: int = 1
    cluster: str | None = None
    factory: Factory | None = None
    checkpoint: str | None = None
    resume: str | None = None
    checkpoint_every: float = 60.0
    key: str = ""

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise ValueError("workers must be at least 1")
        if self.cluster is not None and self.factory is None:
            raise ValueError("a cluster needs a factory that builds the system in each worker")
