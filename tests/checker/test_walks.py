"""Random walks (checker.walks): a violation found is a real counterexample, none found is
incomplete, and a seed gives the same walks (TLC's -simulate mode works the same way)."""

from __future__ import annotations

from checker import ExplicitGraph, Fairness, Verdict
from checker.walks import random_walks

# s0 -> s1 -> s2 -> s0 (a ring), and s1 -> s3 (bad) -> s3
RING = ExplicitGraph(
    ["s0"],
    {"s0": [], "s1": ["req"], "s2": [], "s3": ["bad"]},
    [("s0", "s1", "a"), ("s1", "s2", "a"), ("s2", "s0", "a"), ("s1", "s3", "b"), ("s3", "s3", "b")],
)


def test_a_safety_violation_is_found_with_its_path() -> None:
    r = random_walks(RING, "G !bad", walks=20, depth=10, seed=3)
    assert r.verdict is Verdict.VIOLATED
    assert r.trace is not None
    assert r.trace.steps[-1].state == "s3"
    assert [s.state for s in r.trace.steps[:2]] == ["s0", "s1"]


def test_a_lasso_violating_a_liveness_property_is_found() -> None:
    r = random_walks(RING, "G(req -> F bad)", walks=20, depth=10, seed=0)
    assert r.verdict is Verdict.VIOLATED
    assert r.trace is not None and r.trace.loop_start is not None


def test_an_unfair_lasso_is_no_counterexample() -> None:
    # every lasso avoiding s3 leaves b enabled at s1 infinitely often without taking it
    r = random_walks(
        RING, "G(req -> F bad)", walks=50, depth=12, seed=0, fairness=[Fairness("strong", "b")]
    )
    assert r.verdict is Verdict.INCOMPLETE


def test_no_violation_is_incomplete_and_reproducible() -> None:
    runs = [random_walks(RING, "G !(req & bad)", walks=5, depth=4, seed=7) for _ in range(2)]
    assert all(r.verdict is Verdict.INCOMPLETE for r in runs)
    assert runs[0].states == runs[1].states
    assert runs[0].transitions == runs[1].transitions == 20
    assert "5 random walks" in (runs[0].reason or "")
