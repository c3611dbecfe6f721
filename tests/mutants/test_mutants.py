"""Every faulty variant of the grid robot is refuted by a library property, and its
counterexample replays on the runtime."""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.runtime.models import load_model
from agentbox.semantics.selection import selection_named
from agentbox.verify.checking import check_property
from agentbox.verify.explain import explain
from agentbox.verify.properties import load_properties
from agentbox.verify.replay import replay_on_runtime

from .mutants import MUTANTS, ROOT, Mutant, build

LIBRARY = {p.name: p for p in load_properties(ROOT / "models" / "grid" / "grid.props")}


def test_there_are_at_least_six_mutants_each_refuted_by_a_library_property() -> None:
    assert len(MUTANTS) >= 6
    assert all(m.refuted_by in LIBRARY for m in MUTANTS)


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_the_mutant_is_refuted_and_its_counterexample_replays(
    mutant: Mutant, tmp_path: Path
) -> None:
    folder = build(mutant, tmp_path)
    model = load_model(folder)
    scenario = model.scenario(mutant.scenario)
    prop = LIBRARY[mutant.refuted_by]
    v = check_property(model, scenario, prop, selection=selection_named(mutant.selection))
    assert v.result.violated, f"{mutant.name} ({mutant.fault}) survives {prop.name}"
    assert v.result.trace is not None
    doc = explain(
        v.system,
        v.result.trace,
        target=str(folder),
        scenario=mutant.scenario,
        property_name=prop.name,
    )
    doc["selection"] = v.system.base_selection.name
    replay = replay_on_runtime(doc)
    assert replay.ok, replay.mismatch
    assert replay.steps == len(doc["steps"]) - 1


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_the_same_property_holds_without_the_fault(mutant: Mutant) -> None:
    model = load_model(ROOT / "models" / "grid")
    scenario = model.scenario(mutant.scenario)
    v = check_property(model, scenario, LIBRARY[mutant.refuted_by])
    assert v.result.holds
