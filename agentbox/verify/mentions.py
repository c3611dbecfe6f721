"""What an agent's program and its world name: every predicate, goal and action signature that
occurs in the plans, beliefs, rules and pending events of the agent's initial state, or among
the percepts and messages its model gives.

A property that tests a belief or goal named nowhere there (``never(believes(colision))``) is
most likely misspelt, and then holds for no reason: ``agentbox check`` warns before the search.
It is a warning, not an error, because a belief may also come from a message of another agent
or a plan added while running, which the program text does not show.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

from agentbox.lang.ast import Rule, Struct, Term
from agentbox.lint.index import atoms_in, walk_body
from agentbox.semantics.state import AgentState

__all__ = ["Signature", "mentioned", "signature", "signatures_of"]

Signature = tuple[str, int]  # functor, arity


def signature(t: Struct) -> Signature:
    return (t.functor, len(t.args))


def signatures_of(terms: Iterable[Term | None]) -> set[Signature]:
    """The signatures of every structure inside ``terms`` (arguments and annotations too)."""
    return {signature(s) for t in terms if t is not None for s in atoms_in(t)}


def _program_terms(agent: AgentState) -> Iterator[Term | None]:
    for compiled in agent.plans.plans:
        plan = compiled.plan
        yield plan.trigger.literal
        yield plan.context
        for deed, condition in walk_body(plan.body):
            yield deed.term if deed is not None else condition
    for item in agent.beliefs:
        if isinstance(item, Rule):
            yield item.head
            yield item.body
        else:
            yield item
    for event in agent.events:
        yield event.trigger.literal


def mentioned(
    agent: AgentState, world: Iterable[Struct], declared: Iterable[str] = ()
) -> set[Signature]:
    """The signatures ``agent``'s program names, with those of the percepts and message
    contents ``world`` gives and the ``"name/arity"`` percept signatures a model declares."""
    names = signatures_of(_program_terms(agent))
    names |= signatures_of(world)
    for text in declared:
        functor, _, arity = text.rpartition("/")
        if functor and arity.isdigit():
            names.add((functor, int(arity)))
    return names


def literal_of(value: Any) -> Struct | None:
    """The literal an atom's argument tests (a term, or a trigger's literal), if a structure."""
    literal = getattr(value, "literal", value)
    return literal if isinstance(literal, Struct) and not literal.is_internal else None
