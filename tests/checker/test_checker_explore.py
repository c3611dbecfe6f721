"""Exploration and invariants on random graphs, against brute-force reachability."""

from __future__ import annotations

from collections import deque

import pytest
from checker_testlib import graphs
from hypothesis import given, settings
from hypothesis import strategies as st

from checker import STUTTER, ExplicitGraph, check
from checker.explore import explore
from checker.fingerprint import FingerprintTable, collision_probability, fingerprint
from checker.store import FingerprintStore

INVARIANTS = ["a", "!a", "a | b", "!(a & b)", "a -> b", "b <-> a", "true", "false"]


def distances(g: ExplicitGraph) -> dict[str, int]:
    """BFS distance of every reachable state from the initial ones."""
    dist = {s: 0 for s in g.initial}
    queue = deque(g.initial)
    while queue:
        s = queue.popleft()
        for _, t in g.succ[s]:
            if t not in dist:
                dist[t] = dist[s] + 1
                queue.append(t)
    return dist


def holds_in(g: ExplicitGraph, text: str, s: str) -> bool:
    p = g.props[s]
    a, b = "a" in p, "b" in p
    return {
        "a": a,
        "!a": not a,
        "a | b": a or b,
        "!(a & b)": not (a and b),
        "a -> b": (not a) or b,
        "b <-> a": a == b,
        "true": True,
        "false": False,
    }[text]


def assert_is_path(g: ExplicitGraph, states: list[str], labels: list[str | None]) -> None:
    assert states[0] in g.initial
    assert labels[0] is None
    for prev, cur, lb in zip(states, states[1:], labels[1:], strict=False):
        assert (lb, cur) in g.succ[prev] or (lb == STUTTER and cur == prev and not g.succ[prev])


@settings(max_examples=250, deadline=None)
@given(
    graphs(max_states=8),
    st.sampled_from(INVARIANTS),
    st.sampled_from(["full", "fingerprint"]),
    st.sampled_from(["bfs", "dfs"]),
)
def test_invariant_matches_brute_force(g: ExplicitGraph, inv: str, store: str, search: str) -> None:
    dist = distances(g)
    bad = [s for s in dist if not holds_in(g, inv, s)]
    res = check(g, invariant=inv, store=store, search=search, progress=False)  # type: ignore[arg-type]
    assert res.holds == (not bad)
    if res.holds:
        assert res.states == len(dist)
        assert res.trace is None
        return
    assert res.trace is not None and res.trace.loop_start is None
    states = [s.state for s in res.trace.steps]
    assert_is_path(g, states, [s.label for s in res.trace.steps])
    assert not holds_in(g, inv, states[-1])
    assert all(holds_in(g, inv, s) for s in states[:-1])
    if search == "bfs":  # shortest counterexample
        assert len(states) - 1 == min(dist[s] for s in bad)


@settings(max_examples=150, deadline=None)
@given(graphs(max_states=8), st.sampled_from(["bfs", "dfs"]))
def test_fingerprint_and_full_stores_agree(g: ExplicitGraph, search: str) -> None:
    results = [
        check(g, deadlock=True, store=store, search=search, progress=False)  # type: ignore[arg-type]
        for store in ("full", "fingerprint")
    ]
    full, fp = results
    assert full.verdict == fp.verdict
    assert full.states == fp.states
    if full.trace is not None and fp.trace is not None:
        assert [s.state for s in full.trace.steps][-1] in {s for s in g.succ if not g.succ[s]}
        assert not g.succ[fp.trace.steps[-1].state]
        if search == "bfs":
            assert len(full.trace) == len(fp.trace)
    assert fp.fingerprint_collision_probability is not None
    assert full.fingerprint_collision_probability is None


@settings(max_examples=150, deadline=None)
@given(graphs(max_states=8), st.sampled_from(["full", "fingerprint"]))
def test_deadlock_detection(g: ExplicitGraph, store: str) -> None:
    dist = distances(g)
    dead = [s for s in dist if not g.succ[s]]
    res = check(g, deadlock=True, store=store, progress=False)  # type: ignore[arg-type]
    assert res.holds == (not dead)
    if dead:
        assert res.violation == "deadlock"
        assert res.trace is not None
        states = [s.state for s in res.trace.steps]
        assert_is_path(g, states, [s.label for s in res.trace.steps])
        assert states[-1] in dead
        assert len(states) - 1 == min(dist[s] for s in dead)


def chain(n: int) -> ExplicitGraph:
    ids = [f"s{i}" for i in range(n)]
    return ExplicitGraph(
        ["s0"],
        {s: (["a"] if s != ids[-1] else []) for s in ids},
        [(ids[i], ids[i + 1], "next") for i in range(n - 1)] + [(ids[-1], ids[-1], "loop")],
        atoms=["a"],
    )


@pytest.mark.parametrize("store", ["full", "fingerprint"])
@pytest.mark.parametrize("search", ["bfs", "dfs"])
def test_limits_make_results_incomplete(store: str, search: str) -> None:
    g = chain(50)
    kw = {"store": store, "search": search, "progress": False}
    r = check(g, invariant="true", max_states=10, **kw)  # type: ignore[arg-type]
    assert r.incomplete and r.states == 10 and "state limit" in (r.reason or "")
    r = check(g, invariant="true", max_depth=5, **kw)  # type: ignore[arg-type]
    assert r.incomplete and "depth limit" in (r.reason or "")
    assert r.max_depth == 5
    big = chain(5000)  # limits on time and memory are polled every few hundred states
    r = check(big, invariant="true", time_limit=0.0, **kw)  # type: ignore[arg-type]
    assert r.incomplete and "time limit" in (r.reason or "")
    r = check(big, invariant="true", memory_limit_mb=1, **kw)  # type: ignore[arg-type]
    assert r.incomplete and "memory limit" in (r.reason or "")
    # a violation within the limits is still found and reported as such
    r = check(g, invariant="a", max_states=1000, max_depth=100, **kw)  # type: ignore[arg-type]
    assert r.violated
    # limits that are not reached do not make a result incomplete
    r = check(g, invariant="true", max_states=50, max_depth=49, **kw)  # type: ignore[arg-type]
    assert r.holds and r.states == 50


def test_limits_in_ltl_mode() -> None:
    g = chain(50)
    r = check(g, ltl="G F a", max_states=10, progress=False)
    assert r.incomplete
    r = check(g, ltl="F G a", max_depth=3, progress=False)
    assert r.incomplete
    r = check(g, ltl="F !a", progress=False)
    assert r.holds


def test_fingerprint_table_roundtrip() -> None:
    t = FingerprintTable(16)
    keys = [fingerprint(("s", i)) for i in range(5000)]
    for i, k in enumerate(keys):
        assert t.insert(k, i)
        assert not t.insert(k, i + 1)
    assert len(t) == 5000
    assert all(t.get(k) == i for i, k in enumerate(keys))
    t.set(keys[0], 77)
    assert t.get(keys[0]) == 77 and t.get(12345) is None
    assert sorted(v for _, v in t.items())[-1] == 4999


def test_fingerprint_store_is_compact() -> None:
    store = FingerprintStore()
    for i in range(100_000):
        store.add(("state", i, i * 7), 0)
    assert len(store) == 100_000
    assert store.nbytes / len(store) <= 28.5


def test_collision_estimate() -> None:
    assert collision_probability(0) == 0
    assert collision_probability(2**32) == pytest.approx(0.5)
    assert collision_probability(10**6) == pytest.approx(1e12 / 2**65)


def test_progress_callback_and_exploration_counts() -> None:
    seen = []
    g = chain(3000)
    e = explore(g, store="fingerprint")
    assert e.status == "complete" and e.states == 3000 and e.store_bytes > 0
    r = check(g, progress=seen.append, progress_interval=0.0)
    assert r.holds and r.states == 3000 and r.transitions == 3000
    assert seen and seen[-1].states <= 3000 and "states" in seen[-1].line()


class Colliding:
    """Two distinct states with one fingerprint (equal hashes): the second is never explored,
    which is the documented risk of fingerprint mode."""

    class S:
        def __init__(self, name: str) -> None:
            self.name = name

        def __hash__(self) -> int:
            return 42 if self.name in ("x", "y") else hash(self.name)

        def __eq__(self, other: object) -> bool:
            return isinstance(other, Colliding.S) and other.name == self.name

        def __repr__(self) -> str:
            return self.name

    def initial_states(self) -> list[object]:
        return [self.S("x"), self.S("y")]

    def successors(self, s: object) -> list[tuple[str, object]]:
        return [("go", self.S("bad"))] if s == self.S("y") else []

    def evaluator(self, atom: str):  # type: ignore[no-untyped-def]
        return lambda s: s.name == "bad"


def test_fingerprint_collision_hides_a_state() -> None:
    assert check(Colliding(), invariant="!bad", progress=False).violated
    r = check(Colliding(), invariant="!bad", store="fingerprint", progress=False)
    assert r.holds and r.states == 1  # y collided with x and was skipped
    assert r.fingerprint_collision_probability is not None
