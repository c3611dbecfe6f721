"""Checking a property of a model's agent in one of its scenarios."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from agentbox.errors import BadInput
from agentbox.runtime.models import Model
from agentbox.semantics.selection import Selection
from agentbox.verify.atoms import features
from agentbox.verify.properties import Property
from agentbox.verify.system import AgentSystem
from agentbox.verify.world import CheckingModel
from checker import Fairness, Result, check, parse
from checker.ltl.syntax import atoms as formula_atoms

__all__ = ["Verification", "build_system", "check_property", "checking_model"]

# With every schedule explored, liveness needs the scheduler to be fair: each intention that
# can run all along eventually runs. Intention numbers are the smallest free ones, so a few
# constraints cover every intention an agent holds at once.
SCHEDULER_FAIRNESS = tuple(Fairness("weak", f"* run:{n}") for n in range(12))


@dataclass
class Verification:
    """A property, the system it was checked on and the checker's result."""

    property: Property
    system: AgentSystem
    result: Result
    fairness: tuple[Fairness, ...]


def checking_model(model: Model, scenario: Any) -> CheckingModel:
    """The model's checking face for a scenario."""
    make = getattr(model.module, "checking_model", None)
    if make is None:
        raise BadInput(
            f"{model.folder}: the model has no checking face (checking_model in model.py)"
        )
    face: CheckingModel = make(scenario)
    return face


def build_system(
    model: Model,
    scenario: Any,
    *,
    selection: Selection | None = None,
    intentions_any: bool = False,
    record: set[str] | None = None,
) -> AgentSystem:
    """The agent of ``model`` told what ``scenario`` says, in the model's checking face."""
    agent = model.agent(scenario, selection)
    return AgentSystem(
        agent.state,
        checking_model(model, scenario),
        agent.selection,
        intentions_any=intentions_any,
        record=record or set(),
    )


def check_property(
    model: Model,
    scenario: Any,
    prop: Property,
    *,
    selection: Selection | None = None,
    intentions_any: bool = False,
    max_states: int | None = None,
    time_limit: float | None = None,
    memory_limit_mb: float | None = None,
    progress: bool | Callable[..., None] = False,
) -> Verification:
    """Check ``prop`` on every behaviour the scenario's checking face allows."""
    ltl = prop.expanded()
    formula = parse(ltl)
    system = build_system(
        model,
        scenario,
        selection=selection,
        intentions_any=intentions_any,
        record=features(sorted(formula_atoms(formula))),
    )
    fairness = prop.fairness + (SCHEDULER_FAIRNESS if intentions_any else ())
    result = check(
        system,
        ltl=formula,
        fairness=fairness,
        max_states=max_states,
        time_limit=time_limit,
        memory_limit_mb=memory_limit_mb,
        progress=progress,
    )
    return Verification(prop, system, result, fairness)
