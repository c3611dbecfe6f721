"""LTL checking through the product: verdicts against an independent reference (networkx
product + Streett emptiness), and counterexamples that really are fair violating runs."""

from __future__ import annotations

import json

import pytest
from checker_testlib import fairness_lists, formulas, graphs, reference_holds
from hypothesis import given, settings
from hypothesis import strategies as st

from checker import (
    STUTTER,
    ExplicitGraph,
    Fairness,
    PropertyError,
    Trace,
    UnknownAtom,
    check,
    holds_on_lasso,
    parse,
)
from checker.ltl.syntax import Formula, Not, atoms


def step_ok(g: ExplicitGraph, prev: str, label: str | None, cur: str) -> bool:
    return (label, cur) in g.succ[prev] or (label == STUTTER and cur == prev and not g.succ[prev])


def check_trace_is_fair_violation(
    g: ExplicitGraph, f: Formula, fairness: list[Fairness], trace: Trace
) -> None:
    states = [s.state for s in trace.steps]
    labels = [s.label for s in trace.steps]
    assert states[0] in g.initial and labels[0] is None
    for i in range(1, len(states)):
        assert step_ok(g, states[i - 1], labels[i], states[i])
    word = [frozenset(s.atoms) for s in trace.steps]
    names = atoms(f)
    assert all(set(s.atoms) == set(g.props[s.state]) & names for s in trace.steps)
    if trace.loop_start is not None:
        k = trace.loop_start
        assert trace.loop_label is not None
        assert step_ok(g, states[-1], trace.loop_label, states[k])
        assert not holds_on_lasso(f, word[:k], word[k:])
        cycle_states = states[k:]
        cycle_labels = [*labels[k + 1 :], trace.loop_label]
        for c in fairness:
            taken = any(c.matches(lb) for lb in cycle_labels if lb is not None)
            enabled = [any(c.matches(lb) for lb, _ in g.succ[s]) for s in cycle_states]
            if c.kind == "weak":
                assert taken or not all(enabled), c
            else:
                assert taken or not any(enabled), c
    else:
        # a bad prefix: every continuation violates; try the one following first successors
        ext = list(states)
        seen: dict[str, int] = {}
        while ext[-1] not in seen:
            seen[ext[-1]] = len(ext) - 1
            out = g.succ[ext[-1]]
            ext.append(out[0][1] if out else ext[-1])
        loop = seen[ext[-1]]
        full = [frozenset(g.props[s]) for s in ext[:-1]]
        assert not holds_on_lasso(f, full[:loop], full[loop:])


@settings(max_examples=400, deadline=None)
@given(
    graphs(max_states=6),
    formulas(max_leaves=8),
    fairness_lists(),
    st.sampled_from(["full", "fingerprint"]),
)
def test_verdicts_match_reference_and_traces_are_real(
    g: ExplicitGraph, f: Formula, fairness: list[Fairness], store: str
) -> None:
    res = check(g, ltl=f, fairness=fairness, store=store, progress=False)  # type: ignore[arg-type]
    assert res.holds == reference_holds(g, f, fairness)
    if res.violated:
        assert res.trace is not None
        check_trace_is_fair_violation(g, f, fairness, res.trace)


REQ_ACK = ExplicitGraph(
    ["idle"],
    {"idle": [], "req": ["req"], "wait": ["req"], "ack": ["ack"]},
    [
        ("idle", "req", "env:request"),
        ("req", "ack", "sys:ack"),
        ("ack", "idle", "env:reset"),
        ("req", "wait", "env:stall"),
        ("wait", "req", "env:stall"),
    ],
)


def test_response_needs_strong_fairness_here() -> None:
    prop = "G(req -> F ack)"
    r = check(REQ_ACK, ltl=prop, progress=False)
    assert r.violated and r.trace is not None and r.trace.is_lasso
    # weak fairness is not enough: sys:ack is disabled in "wait" infinitely often
    r = check(REQ_ACK, ltl=prop, fairness=[Fairness("weak", "sys:*")], progress=False)
    assert r.violated
    r = check(REQ_ACK, ltl=prop, fairness=[Fairness("strong", "sys:ack")], progress=False)
    assert r.holds
    # unrelated fairness does not help
    r = check(REQ_ACK, ltl=prop, fairness=[Fairness("strong", "env:*")], progress=False)
    assert r.violated


DEAD_END = ExplicitGraph(["s0"], {"s0": [], "s1": ["a"]}, [("s0", "s1", "go")], atoms=["a"])


def test_deadlocks_stutter() -> None:
    # the run s0 s1 s1 s1 ... : F G a holds, G F !a does not
    assert check(DEAD_END, ltl="F G a", progress=False).holds
    r = check(DEAD_END, ltl="G F !a", progress=False)
    assert r.violated and r.trace is not None
    assert r.trace.loop_label == STUTTER and r.trace.steps[-1].state == "s1"
    # fairness patterns never match the stutter step unless they name it
    r = check(DEAD_END, ltl="G F !a", fairness=[Fairness("weak", "*")], progress=False)
    assert r.violated
    r = check(DEAD_END, ltl="G F !a", fairness=[Fairness("strong", STUTTER)], progress=False)
    assert r.violated  # stuttering forever is fair for a constraint on the stutter step itself
    # and with deadlock=True the dead end is reported first
    r = check(DEAD_END, ltl="F G a", deadlock=True, progress=False)
    assert r.violated and r.violation == "deadlock"


def test_invariant_shaped_formulas_use_breadth_first_search() -> None:
    g = ExplicitGraph(
        ["s0"],
        {"s0": [], "s1": [], "s2": [], "bad": ["bad"]},
        [("s0", "s1", "x"), ("s1", "s2", "x"), ("s2", "bad", "x"), ("s0", "bad", "y")],
    )
    for prop in ("G !bad", "[] !bad", "!F bad", "G(!bad & true)"):
        r = check(g, ltl=prop, progress=False, search="dfs")
        assert r.violated and r.violation == "safety violation (G p)"
    r = check(g, ltl="G !bad", progress=False)
    assert r.trace is not None and [s.state for s in r.trace.steps] == ["s0", "bad"]
    assert r.product_states is None


def test_safety_formula_gives_finite_bad_prefix() -> None:
    r = check(REQ_ACK, ltl="G(req -> X ack)", progress=False)
    assert r.violated and r.violation == "bad prefix"
    assert r.trace is not None and r.trace.loop_start is None
    check_trace_is_fair_violation(REQ_ACK, parse("G(req -> X ack)"), [], r.trace)
    assert r.trace.steps[-1].state in ("wait", "req")  # !ack right after a req state


def test_trace_json_and_text() -> None:
    r = check(REQ_ACK, ltl="G(req -> F ack)", progress=False)
    assert r.trace is not None
    data = r.trace.to_json()
    assert set(data) == {"steps", "loop_start", "loop_label"}
    assert data["steps"][0] == {"label": None, "state": "idle {}", "atoms": []}
    assert all(set(s) == {"label", "state", "atoms"} for s in data["steps"])
    json.dumps(r.to_json())
    text = r.trace.format()
    assert "1: initial state" in text and "back to step" in text
    assert r.to_json()["verdict"] == "violated"


def test_bad_properties() -> None:
    with pytest.raises(UnknownAtom):
        check(REQ_ACK, ltl="G nope", progress=False)
    with pytest.raises(PropertyError):
        check(REQ_ACK, invariant="F req", progress=False)
    with pytest.raises(ValueError):
        check(REQ_ACK, ltl="G req", invariant="req", progress=False)
    with pytest.raises(ValueError):
        check(REQ_ACK, ltl="G req", search="random", progress=False)  # type: ignore[arg-type]
    with pytest.raises(ValueError):
        Fairness("sometimes", "x")  # type: ignore[arg-type]


def test_valid_and_unsatisfiable_formulas() -> None:
    assert check(REQ_ACK, ltl="G F req | F G !req", progress=False).holds
    assert check(REQ_ACK, ltl="false", progress=False).violated
    assert check(REQ_ACK, ltl=parse("true"), progress=False).holds


def test_negated_formula_text_in_result() -> None:
    r = check(REQ_ACK, ltl=Not(parse("F ack")), progress=False)
    assert r.violated and r.property == "!F ack"


class Counter:
    """An infinite-looking but finite system whose states are ints, with a describe()."""

    def initial_states(self) -> list[int]:
        return [0]

    def successors(self, s: int) -> list[tuple[str, int]]:
        return [("inc", (s + 1) % 1000), ("reset", 0)]

    def evaluator(self, atom: str):  # type: ignore[no-untyped-def]
        if atom == "zero":
            return lambda s: s == 0
        if atom == "big":
            return lambda s: s > 990
        raise UnknownAtom(atom)

    def describe(self, s: int) -> str:
        return f"count={s}"


@pytest.mark.parametrize("store", ["full", "fingerprint"])
def test_custom_system_and_describe(store: str) -> None:
    kw = {"store": store, "progress": False}
    r = check(Counter(), ltl="G F big", **kw)  # type: ignore[arg-type]
    assert r.violated and r.trace is not None and r.trace.is_lasso
    assert r.trace.steps[0].text == "count=0"
    # taking "inc" infinitely often does not force reaching 991: reset can come first
    r = check(Counter(), ltl="G F big", fairness=[Fairness("weak", "inc")], **kw)  # type: ignore[arg-type]
    assert r.violated and r.trace is not None
    assert "inc" in [s.label for s in r.trace.steps[r.trace.loop_start or 0 :]] + [
        r.trace.loop_label
    ]
    r = check(Counter(), ltl="G F zero", **kw)  # type: ignore[arg-type]
    assert r.holds and r.states == 1000
    r = check(Counter(), invariant="!big", **kw)  # type: ignore[arg-type]
    assert r.violated and r.trace is not None and len(r.trace) == 992
