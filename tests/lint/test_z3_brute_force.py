"""The z3 context checks agree with brute force: random contexts over one event argument,
decided by evaluating them at every point of a small domain (-3..3 in halves: with integer
constants in -2..2, every region of the real line the comparisons cut holds such a point),
plus an atom, which the standard order of terms puts after every number."""

from __future__ import annotations

import math
import operator
from collections.abc import Callable

from hypothesis import given, settings
from hypothesis import strategies as st

from agentbox.lang.parser import parse_program
from agentbox.lint.index import Source
from agentbox.lint.registry import CHECKS
from agentbox.lint.run import lint_sources

# an atom compares above every number and equals none (the standard order): like +inf
DOMAIN = [x / 2 for x in range(-6, 7)] + [math.inf]
OPS: dict[str, Callable[[float, float], bool]] = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
    "==": operator.eq,
    "\\==": operator.ne,
}

Ctx = tuple[str, Callable[[float], bool]]


def _cmp(op: str, c: int) -> Ctx:
    return f"X {op} {c}", lambda x: OPS[op](x, c)


def _and(a: Ctx, b: Ctx) -> Ctx:
    return f"({a[0]} & {b[0]})", lambda x: a[1](x) and b[1](x)


def _or(a: Ctx, b: Ctx) -> Ctx:
    return f"({a[0]} | {b[0]})", lambda x: a[1](x) or b[1](x)


def _not(a: Ctx) -> Ctx:
    return f"not ({a[0]})", lambda x: not a[1](x)


atoms = st.builds(_cmp, st.sampled_from(sorted(OPS)), st.integers(-2, 2))
contexts = st.recursive(
    atoms,
    lambda inner: st.one_of(
        st.builds(_and, inner, inner), st.builds(_or, inner, inner), st.builds(_not, inner)
    ),
    max_leaves=4,
)


def lint(text: str) -> list[tuple[str, int]]:
    program = parse_program(text, "t.asl", resolve_includes=False)
    found = lint_sources([Source("t", program, "t.asl")], set(CHECKS))
    return [(f.code, f.line) for f in found]


@settings(max_examples=80, deadline=None)
@given(contexts, contexts)
def test_dead_shadowed_and_gaps_agree_with_brute_force(a: Ctx, b: Ctx) -> None:
    text = f"+!t(X) : {a[0]} <- .print(a).\n+!t(X) : {b[0]} <- .print(b).\n"
    found = lint(text)
    sa = {x for x in DOMAIN if a[1](x)}
    sb = {x for x in DOMAIN if b[1](x)}
    assert (("AB201", 1) in found) == (not sa)
    assert (("AB201", 2) in found) == (not sb)
    assert (("AB202", 2) in found) == (bool(sa) and bool(sb) and sb <= sa)
    assert any(c == "AB204" for c, _ in found) == (sa | sb != set(DOMAIN))


@settings(max_examples=40, deadline=None)
@given(contexts)
def test_a_fact_and_a_rule_are_unfolded(a: Ctx) -> None:
    """The same context behind a rule gives the same dead-plan answer."""
    text = f"ok(X) :- {a[0]}.\n+!t(X) : ok(X) <- .print(a).\n+!t(_).\n"
    dead = ("AB201", 2) in lint(text)
    assert dead == (not any(a[1](x) for x in DOMAIN))


@settings(max_examples=60, deadline=None)
@given(contexts, st.sets(st.integers(-2, 2)))
def test_initial_beliefs_that_stay_agree_with_brute_force(a: Ctx, facts: set[int]) -> None:
    """``f(k)`` for each k of ``facts``, never removed: ``not f(X) & ctx`` can never hold
    exactly when every value the context admits is one of the facts."""
    lines = [f"f({k})." for k in sorted(facts)]
    text = "\n".join([*lines, f"+!t(X) : not f(X) & ({a[0]}) <- .print(a).", "+!t(_)."]) + "\n"
    dead = ("AB201", len(lines) + 1) in lint(text)
    assert dead == all(x in facts for x in DOMAIN if a[1](x))
