"""From a parsed program to an agent's initial state, with the standard library loaded.

The loader sits above everything an agent uses: it registers Jason's standard library
(:mod:`agentbox.semantics.stdlib`), reads the program's directives (``register_function``...),
builds the configuration and plan library (:mod:`agentbox.semantics.program`) and adds the
initial beliefs and goals.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import agentbox.semantics.stdlib  # noqa: F401  (registers the standard library)
from agentbox.lang.ast import (
    Directive,
    Goal,
    Number,
    Plan,
    Program,
    Rule,
    String,
    Struct,
    Term,
    Var,
)
from agentbox.semantics import registry
from agentbox.semantics.beliefs import BeliefBase
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import DEFAULT_MAX_DEPTH, Query, solve_first
from agentbox.semantics.program import (
    AgentConfig,
    LoadError,
    PlanLibrary,
    add_clauses,
    labelled_plan,
)
from agentbox.semantics.registry import mark_unground
from agentbox.semantics.state import AgentState
from agentbox.semantics.stdlib.arith import java_seed
from agentbox.semantics.terms import resolve

__all__ = ["load_agent"]


def _rule_function(name: str, arity: int, rule_functor: str) -> Callable[..., Term]:
    """A function defined by a rule: ``f(A1..An)`` is the last argument of ``rule(A1..An,R)``;
    its arguments may have free variables (Jason's ``RuleToFunction``)."""

    def call(args: tuple[Term, ...], q: Any) -> Term:
        result = Var("#fn_result")
        goal = Struct(rule_functor, (*args, result))
        answer = solve_first(goal, {}, q)
        if answer is None:
            raise ReasoningError(
                "function_failed", f"the function {name}/{arity} ({rule_functor}) has no value"
            )
        return resolve(result, answer, q)

    return mark_unground(call)


def load_agent(
    program: Program,
    name: str | None = None,
    *,
    extra_beliefs: Iterable[Struct] = (),
    extra_goals: Iterable[Struct] = (),
    tick: int = 1,
    max_depth: int = DEFAULT_MAX_DEPTH,
    urls: dict[str, str] | None = None,
) -> AgentState:
    """The initial state of an agent running ``program`` (``max_depth``: how many rule calls
    one query may nest; ``urls``: Jason's names of its source files; see
    :class:`~agentbox.semantics.program.AgentConfig`)."""
    agent_name = name or (
        Path(program.source).stem if not program.source.startswith("<") else "agent"
    )
    functions = dict(registry.FUNCTIONS)
    warnings: list[str] = []
    beliefs: list[Struct] = []
    rules: list[Rule] = []
    goals: list[Struct] = []
    plans: list[Plan] = []
    for item in program.components():
        if isinstance(item, Struct):
            beliefs.append(item)
        elif isinstance(item, Rule):
            rules.append(item)
        elif isinstance(item, Goal):
            goals.append(item.literal)
        elif isinstance(item, Plan):
            plans.append(labelled_plan(item))
        elif isinstance(item, Directive):
            _directive(item, functions, warnings)
    beliefs.extend(extra_beliefs)
    goals.extend(extra_goals)

    config = AgentConfig(
        agent_name,
        dict(registry.BODY_ACTIONS),
        dict(registry.QUERY_ACTIONS),
        functions,
        program.source,
        max_depth=max_depth,
        tick=tick,
        warnings=tuple(warnings),
        urls=urls,
    )
    library = PlanLibrary.of(plans)
    q = Query(BeliefBase(), config.query_actions, functions)
    bb = BeliefBase()
    clauses: list[Struct | Rule] = []
    for item in program.components():
        if isinstance(item, Struct | Rule):
            clauses.append(item)
    clauses.extend(extra_beliefs)
    bb, events = add_clauses(bb, clauses, goals, q)
    return AgentState(config, library, bb, tuple(events), rng=java_seed(_seed(agent_name)))


def _seed(name: str) -> int:
    """A reproducible seed for an agent's random numbers (reset with .set_random_seed; Jason's
    ``new Random()`` seeds from the time)."""
    h = 0
    for ch in name:
        h = (h * 31 + ord(ch)) & 0xFFFFFFFF
    return h or 1


def _directive(
    d: Directive, functions: dict[tuple[str, int], Callable[..., Term]], warnings: list[str]
) -> None:
    where = f"{d.loc.file}:{d.loc.line}" if d.loc else "?"
    if d.name == "register_function":
        args = d.args
        if len(args) == 3 and isinstance(args[0], String) and isinstance(args[2], String):
            arity_term = args[1]
            if isinstance(arity_term, Number) and isinstance(arity_term.value, int):
                functions[(args[0].value, arity_term.value)] = _rule_function(
                    args[0].value, arity_term.value, args[2].value
                )
                return
        if len(args) == 1 and isinstance(args[0], String):
            warnings.append(
                f'{where}: register_function("{args[0].value}") names a Java class; ignored'
            )
            return
        raise LoadError(
            f'{where}: register_function needs ("name", arity, "rule"), e.g. register_function("search.h",2,"h")'
        )
    if d.items is not None:
        if d.name != "namespace":
            warnings.append(
                f"{where}: the '{d.name}' block is read as plain plans (goal patterns are not expanded)"
            )
        return
    if d.name in ("include",):
        return
    warnings.append(f"{where}: directive '{d.name}' is not known to agentbox; ignored")
