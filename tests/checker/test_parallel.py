"""The partitioned search (`--workers`), its checkpoints (`--checkpoint`, `--resume`) and the
Ray cluster backend (`--cluster`): same states, transitions and verdicts as one process, and
counterexamples of the same (shortest) length. TLC's distributed mode and checkpoints are the
model (fingerprint sets partitioned by hash, traces rebuilt from parent fingerprints)."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from checker import ExplicitGraph, check, graph_from_json
from checker.cluster import available
from checker.parallel import BALANCE_MIN, BALANCE_SLACK, Distribution, rebalance

ROOT = Path(__file__).resolve().parents[2]


def graph_doc(n: int, seed: int, bad: int | None = None, dead: bool = False) -> dict[str, object]:
    """A random graph of `n` states, three edges each (none from the last one if `dead`)."""
    rng = random.Random(seed)
    states = {f"s{i}": (["bad"] if i == bad else []) for i in range(n)}
    edges = []
    for i in range(n - 1 if dead else n):
        for k in range(3):
            edges.append([f"s{i}", f"s{(i * 7 + rng.randrange(40)) % n}", f"e{k}"])
    return {"initial": ["s0", "s1"], "states": states, "edges": edges, "atoms": ["bad"]}


def graph(n: int, seed: int, bad: int | None = None, dead: bool = False) -> ExplicitGraph:
    return graph_from_json(graph_doc(n, seed, bad, dead))


def load(doc: dict[str, object]) -> ExplicitGraph:
    return graph_from_json(doc)


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_same_states_and_transitions_as_one_process(workers: int) -> None:
    ts = graph(3000, 1)
    one = check(ts, invariant="!bad", progress=False)
    many = check(ts, invariant="!bad", progress=False, distribution=Distribution(workers))
    assert (many.verdict, many.states, many.transitions, many.max_depth) == (
        one.verdict,
        one.states,
        one.transitions,
        one.max_depth,
    )


@pytest.mark.parametrize("seed", [2, 3, 4])
def test_counterexample_still_shortest(seed: int) -> None:
    ts = graph(2000, seed, bad=1777)
    one = check(ts, invariant="!bad", progress=False)
    many = check(ts, invariant="!bad", progress=False, distribution=Distribution(2))
    assert one.verdict == many.verdict == "violated"
    assert many.trace is not None and one.trace is not None
    assert len(many.trace.steps) == len(one.trace.steps)
    assert "bad" in many.trace.steps[-1].atoms
    labels = [s.label for s in many.trace.steps[1:]]
    states = [s.state for s in many.trace.steps]
    for a, lb, b in zip(states, labels, states[1:], strict=False):
        assert (lb, b) in list(ts.successors(a))


def test_deadlock_and_limits() -> None:
    ts = graph(500, 5, dead=True)
    for kwargs in ({"deadlock": True}, {"max_depth": 3}, {"max_states": 100}):
        one = check(ts, progress=False, **kwargs)  # type: ignore[arg-type]
        many = check(ts, progress=False, distribution=Distribution(2), **kwargs)  # type: ignore[arg-type]
        assert many.verdict == one.verdict, kwargs
        assert many.max_depth == one.max_depth, kwargs
        if one.trace is not None:
            assert many.trace is not None and len(many.trace) == len(one.trace)


class WhoExpands:
    """A graph that writes, for each state it expands, the expanding process's id to a file."""

    def __init__(self, inner: ExplicitGraph, log: Path) -> None:
        self.inner = inner
        self.log = log
        self.initial_states = inner.initial_states
        self.evaluator = inner.evaluator

    def successors(self, state: str) -> list[tuple[str, str]]:
        with open(self.log, "a") as fh:
            fh.write(f"{os.getpid()}\n")
        return list(self.inner.successors(state))


def test_two_workers_share_the_work_from_a_single_initial_state(tmp_path: Path) -> None:
    """Workers keep the successors they compute: without evening out the levels, the worker
    holding the one initial state expanded every state and the other none."""
    doc = graph_doc(3000, 6)
    doc["initial"] = ["s0"]
    log = tmp_path / "pids"
    ts = WhoExpands(load(doc), log)
    one = check(load(doc), invariant="!bad", progress=False)
    two = check(ts, invariant="!bad", progress=False, distribution=Distribution(2))  # type: ignore[arg-type]
    assert (two.states, two.transitions) == (one.states, one.transitions)
    counts: dict[str, int] = {}
    for pid in log.read_text().split():
        counts[pid] = counts.get(pid, 0) + 1
    assert len(counts) == 2 and sum(counts.values()) == one.states
    assert min(counts.values()) >= one.states // 3, counts


@pytest.mark.parametrize(
    "sizes", [[100, 0], [0, 100], [10, 10], [7, 0, 30], [1000, 1, 1, 1], [5, 3]]
)
def test_rebalance_evens_the_levels_out(sizes: list[int]) -> None:
    moves = rebalance(sizes)
    total, n = sum(sizes), len(sizes)
    if max(sizes) - total / n <= max(BALANCE_SLACK * total / n, BALANCE_MIN):
        assert moves is None
        return
    assert moves is not None
    after = [sizes[i] - sum(moves[i]) + sum(moves[j][i] for j in range(n)) for i in range(n)]
    assert sum(after) == total
    assert max(after) - min(after) <= 1
    assert all(moves[i][i] == 0 for i in range(n))


def test_agent_system_same_figures_with_two_workers() -> None:
    """The grid robot's safety properties: same states and transitions with two workers."""
    from agentbox.runtime.models import load_model
    from agentbox.verify.checking import check_property
    from agentbox.verify.properties import load_properties

    model = load_model(ROOT / "models" / "grid")
    scenario = model.scenario("paper")
    props = load_properties(ROOT / "models" / "grid" / "grid.props")
    for prop in props[:2]:
        one = check_property(model, scenario, prop).result
        two = check_property(model, scenario, prop, distribution=Distribution(2)).result
        assert (two.verdict, two.states, two.transitions) == (
            one.verdict,
            one.states,
            one.transitions,
        )


def _checker(*args: str, seed: str | None = None) -> subprocess.Popen[str]:
    env = dict(os.environ)
    env.pop("PYTHONHASHSEED", None)
    return subprocess.Popen(
        [sys.executable, "-m", "checker", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        cwd=ROOT,
    )


def test_killed_check_resumes_with_the_same_result(tmp_path: Path) -> None:
    """SIGKILL a check that writes checkpoints, resume it: the same final line as a run that
    was never interrupted."""
    doc = graph_doc(150_000, 6)
    path = tmp_path / "g.json"
    path.write_text(json.dumps(doc))
    whole = _checker(str(path), "--invariant", "!bad", "-q", "--json")
    out, _ = whole.communicate(timeout=300)
    expected = json.loads(out)
    ck = tmp_path / "ck"
    run = _checker(
        str(path), "--invariant", "!bad", "-q", "--json", "--checkpoint", str(ck),
        "--checkpoint-every", "0.05",
    )  # fmt: skip
    deadline = time.monotonic() + 120
    while (
        not (ck / "meta.json").exists() or json.loads((ck / "meta.json").read_text())["depth"] < 3
    ):
        assert run.poll() is None, "the check ended before a checkpoint was written"
        assert time.monotonic() < deadline
        time.sleep(0.02)
    run.send_signal(signal.SIGKILL)
    run.wait()
    meta = json.loads((ck / "meta.json").read_text())
    assert meta["states"] < expected["states"]
    again = _checker(str(path), "--invariant", "!bad", "-q", "--json", "--resume", str(ck))
    out, err = again.communicate(timeout=300)
    got = json.loads(out)
    for key in ("verdict", "states", "transitions", "max_depth"):
        assert got[key] == expected[key], (key, err)


@pytest.fixture(scope="session")
def ray_cluster():  # type: ignore[no-untyped-def]
    """One local Ray cluster on 127.0.0.1 with two CPUs for the whole session."""
    if not available():
        pytest.skip("ray is not installed (pip install 'agentbox[cluster]')")
    import ray

    ray.init(
        address="local",
        num_cpus=2,
        include_dashboard=False,
        _node_ip_address="127.0.0.1",
        log_to_driver=False,
    )
    yield ray
    ray.shutdown()


def test_cluster_same_states_and_verdicts(ray_cluster: object) -> None:
    import functools

    for bad in (None, 1234):
        doc = graph_doc(2500, 7, bad=bad)
        ts = load(doc)
        one = check(ts, invariant="!bad", progress=False)
        dist = Distribution(2, cluster="auto", factory=functools.partial(graph_from_json, doc))
        many = check(ts, invariant="!bad", progress=False, distribution=dist)
        assert (many.verdict, many.max_depth) == (one.verdict, one.max_depth)
        if bad is None:
            assert (many.states, many.transitions) == (one.states, one.transitions)
        else:
            assert many.trace is not None and one.trace is not None
            assert len(many.trace) == len(one.trace)
