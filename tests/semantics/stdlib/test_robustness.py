"""Every internal action and function, called with arbitrary arguments, either does its job or
fails the plan with one of Jason's errors: never any other exception (a user's mistake must
not crash the interpreter)."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agentbox.lang.printer import format_term
from agentbox.semantics import registry
from tests.semantics.harness import run

NAMES = sorted(set(registry.QUERY_ACTIONS) | set(registry.BODY_ACTIONS))
FUNCTIONS = sorted({name for name, _ in registry.FUNCTIONS})

# The texts of small terms of every kind the actions meet: atoms, numbers, strings (some of
# them AgentSpeak text, some not), variables, lists, structures, plan and trigger terms.
LEAF_TEXTS = [
    "a",
    "true",
    "begin",
    "0",
    "-3",
    "2.5",
    "100000",
    '"x"',
    '"+!g"',
    '"@l"',
    '"+!("',
    '"%d %s"',
    '"a(1)"',
    "X",
    "_",
    "[]",
    "{ +!g }",
    "{ +b }",
    "{ +!h <- .print(h) }",
    "{ .print(x) }",
]
LEAVES = st.sampled_from(LEAF_TEXTS)
TERMS = st.recursive(
    LEAVES,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3).map(lambda xs: "[" + ",".join(xs) + "]"),
        st.lists(inner, min_size=1, max_size=2).map(lambda xs: "f(" + ",".join(xs) + ")"),
    ),
    max_leaves=4,
)


def _run(call: str) -> None:
    program = "b(1). b(2).\n!g.\n@l +!g <- " + call + ".\n+!h <- .print(h).\n"
    run(program, max_cycles=60)  # raises if anything but a plan failure escapes


@settings(
    max_examples=400, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow]
)
@given(name=st.sampled_from(NAMES), args=st.lists(TERMS, max_size=4))
def test_internal_actions_never_crash(name: str, args: list[str]) -> None:
    if name in (".stopMAS",):
        return
    _run(f"{name}({','.join(args)})" if args else name)


@settings(max_examples=200, deadline=None, database=None)
@given(name=st.sampled_from(FUNCTIONS), args=st.lists(TERMS, max_size=3))
def test_functions_never_crash(name: str, args: list[str]) -> None:
    _run(f"X = {name}({','.join(args)}); .print(X)" if args else f"X = {name}; .print(X)")


def test_the_generated_calls_parse() -> None:
    # the strategy's texts are valid AgentSpeak terms, so the tests above exercise the actions
    from agentbox.lang.parser import parse_term

    for leaf in LEAF_TEXTS:
        assert format_term(parse_term(leaf))
