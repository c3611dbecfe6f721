"""Shared helpers for the standard-library tests: run a plan body, or ask a query directly."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import pytest

from agentbox.lang.ast import Var
from agentbox.lang.parser import parse_formula
from agentbox.lang.printer import format_term
from agentbox.semantics import registry
from agentbox.semantics.beliefs import BeliefBase
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import Query, solve
from agentbox.semantics.pmap import PMap
from agentbox.semantics.terms import resolve
from tests.semantics.harness import Run, run


@dataclass
class FakeStep:
    """What query actions read from a reasoning step: the heap, the generator, the clock."""

    heap: PMap[int, Any] = field(default_factory=PMap)
    rng: int = 1
    clock: int = 0


def query(step: FakeStep | None = None) -> Query:
    """A query over an empty belief base with the whole standard library."""
    q = Query(BeliefBase(), registry.QUERY_ACTIONS, registry.FUNCTIONS)
    q.step = step if step is not None else FakeStep()
    return q


def ask(formula: str, var: str, q: Query | None = None) -> list[str]:
    """The text of ``var`` in each answer to ``formula``, in order."""
    q = q if q is not None else query()
    return [format_term(resolve(Var(var), a, q)) for a in solve(parse_formula(formula), {}, q)]


def holds(formula: str, q: Query | None = None) -> bool:
    """Whether ``formula`` has an answer."""
    q = q if q is not None else query()
    return next(iter(solve(parse_formula(formula), {}, q)), None) is not None


def error(formula: str, q: Query | None = None) -> ReasoningError:
    """The error asking ``formula`` raises."""
    q = q if q is not None else query()
    with pytest.raises(ReasoningError) as info:
        list(solve(parse_formula(formula), {}, q))
    return info.value


def body(text: str, program: str = "") -> Run:
    """Run ``+!g <- text.`` (after ``program``) to the end."""
    return run(f"{program}\n!g.\n+!g <- {text}.\n")


def prints(text: str, program: str = "") -> list[str]:
    """The lines printed by the plan body ``text``; the run must not fail."""
    r = body(text, program)
    assert r.failures == [], [f for t in r.transitions for f in t.failures]
    return r.outputs


def failure(text: str, program: str = "") -> tuple[str, str]:
    """The (kind, message) of the first failure of running the plan body ``text``."""
    r = body(text, program)
    for t in r.transitions:
        for f in t.failures:
            return f.kind, f.message
    raise AssertionError(f"no failure; printed {r.outputs}")
