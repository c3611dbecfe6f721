"""The stutter reduction (AgentSystem.reduce) changes no verdict: every shipped property of the
grid, the car and the mail robot, and every mutant of the grid robot, gets the same verdict
with and without it, the reduced search stores no more states, and the unreduced state counts
are the documented ones. Soundness for LTL without X is the stutter-invariance argument of
Lamport ("What good is temporal logic?", 1983) as TLC and SPIN's partial-order reduction use it.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.runtime.models import load_model
from agentbox.semantics.selection import selection_named
from agentbox.verify.checking import check_property, reducible
from agentbox.verify.explain import explain
from agentbox.verify.properties import Property, load_properties
from agentbox.verify.replay import replay_on_runtime
from checker import Fairness, parse

from ..mutants.mutants import MUTANTS, Mutant, build

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = [
    (name, scenario, prop)
    for name, scenario in (("grid", "paper"), ("car", "paper"), ("mail", "paper"))
    for prop in load_properties(ROOT / "models" / name / f"{name}.props")
]
GRID_LIBRARY = {p.name: p for p in load_properties(ROOT / "models" / "grid" / "grid.props")}
# the grid library's states on paper without the reduction (benchmarks/bench_check_grid.py)
GRID_UNREDUCED = {
    "no-collision": 792,
    "safety-preempts-movement": 868,
    "resumes-after-recharge": 792,
    "battery-never-empty": 792,
    "map-update-before-replan": 829,
    "specific-plans-first": 792,
    "mission-completes": 778,
}


def test_x_and_fairness_turn_the_reduction_off() -> None:
    assert reducible(parse("G(a -> F b)"), ())
    assert not reducible(parse("G(a -> X b)"), ())
    assert not reducible(parse("F a"), (Fairness("weak", "env:*"),))


@pytest.mark.parametrize(
    ("model_name", "scenario", "prop"),
    SHIPPED,
    ids=[f"{m}:{p.name}" for m, _, p in SHIPPED],
)
def test_a_shipped_property_has_the_same_verdict_reduced(
    model_name: str, scenario: str, prop: Property
) -> None:
    model = load_model(ROOT / "models" / model_name)
    chosen = model.scenario(scenario)
    plain = check_property(model, chosen, prop, reduction=False)
    reduced = check_property(model, chosen, prop, reduction=True)
    assert not plain.reduced
    assert reduced.result.verdict == plain.result.verdict
    assert reduced.vacuous == plain.vacuous
    assert reduced.result.states <= plain.result.states
    if model_name == "grid":
        assert plain.result.states == GRID_UNREDUCED[prop.name]
    if reduced.result.trace is not None:  # put back, each step is one round again
        explain(reduced.system, reduced.result.trace, target=model_name, scenario=scenario)


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_a_mutant_has_the_same_verdict_reduced_and_its_trace_replays(
    mutant: Mutant, tmp_path: Path
) -> None:
    folder = build(mutant, tmp_path)
    model = load_model(folder)
    scenario = model.scenario(mutant.scenario)
    prop = GRID_LIBRARY[mutant.refuted_by]
    selection = selection_named(mutant.selection)
    plain = check_property(model, scenario, prop, selection=selection, reduction=False)
    reduced = check_property(model, scenario, prop, selection=selection, reduction=True)
    assert reduced.result.verdict == plain.result.verdict
    assert reduced.result.trace is not None
    doc = explain(
        reduced.system, reduced.result.trace, target=str(folder), scenario=mutant.scenario
    )
    doc["selection"] = reduced.system.base_selection.name
    replay = replay_on_runtime(doc)
    assert replay.ok, replay.mismatch


def test_the_reduction_stores_fewer_states_on_a_safety_property() -> None:
    model = load_model(ROOT / "models" / "grid")
    prop = GRID_LIBRARY["specific-plans-first"]
    reduced = check_property(model, model.scenario("paper"), prop, reduction=True)
    assert reduced.reduced
    assert reduced.result.holds
    assert reduced.result.states < GRID_UNREDUCED[prop.name] / 2


def test_random_walks_are_reproducible_and_incomplete_when_nothing_is_found() -> None:
    model = load_model(ROOT / "models" / "grid")
    prop = GRID_LIBRARY["specific-plans-first"]
    runs = [
        check_property(model, model.scenario("paper"), prop, random_walks=20, walk_depth=60)
        for _ in range(2)
    ]
    assert all(r.result.incomplete for r in runs)
    assert runs[0].result.states == runs[1].result.states > 1
    assert "random walks" in (runs[0].result.reason or "")


@pytest.mark.parametrize("mutant", MUTANTS[:3], ids=[m.name for m in MUTANTS[:3]])
def test_random_walks_find_a_mutant_violation_that_replays(mutant: Mutant, tmp_path: Path) -> None:
    folder = build(mutant, tmp_path)
    model = load_model(folder)
    scenario = model.scenario(mutant.scenario)
    v = check_property(
        model,
        scenario,
        GRID_LIBRARY[mutant.refuted_by],
        selection=selection_named(mutant.selection),
        random_walks=200,
        walk_depth=200,
        seed=1,
    )
    assert v.result.violated, v.result.reason
    assert v.result.trace is not None
    doc = explain(v.system, v.result.trace, target=str(folder), scenario=mutant.scenario)
    doc["selection"] = v.system.base_selection.name
    replay = replay_on_runtime(doc)
    assert replay.ok, replay.mismatch
