"""Negation normal form, simplification and LTL -> Büchi translation.

Acceptance is asserted on concrete lasso words for each operator, and random formulas are
compared with the reference lasso semantics (`holds_on_lasso`).
"""

from __future__ import annotations

import pytest
from checker_testlib import formulas, lassos
from hypothesis import given, settings

from checker.ltl import holds_on_lasso, nnf, parse, simplify, translate
from checker.ltl.simplify import implies, is_eventual, is_universal
from checker.ltl.syntax import Formula, Not, size

E: frozenset[str] = frozenset()
A = frozenset({"a"})
B = frozenset({"b"})
AB = frozenset({"a", "b"})


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("F F a", "F a"),
        ("G G a", "G a"),
        ("X true", "true"),
        ("X false", "false"),
        ("a U false", "false"),
        ("a U true", "true"),
        ("true U a", "F a"),
        ("false U a", "a"),
        ("a R true", "true"),
        ("false R a", "G a"),
        ("true R a", "a"),
        ("a U a", "a"),
        ("a & a", "a"),
        ("a & !a", "false"),
        ("a | !a", "true"),
        ("a & (a | b)", "a"),
        ("a | (a & b)", "a"),
        ("!X a", "X !a"),
        ("!G a", "F !a"),
        ("!F a", "G !a"),
        ("!(a U b)", "!a R !b"),
        ("!(a R b)", "!a U !b"),
        ("F G F a", "G F a"),
        ("G F G a", "F G a"),
        ("X G F a", "G F a"),
        ("F(a U b)", "F b"),
        ("G(a R b)", "G b"),
        ("X a U X b", "X (a U b)"),
        ("X a & X b", "X (a & b)"),
        ("F a & G F a", "G F a"),
        ("F a | G F a", "F a"),
        ("G a & a", "G a"),
        ("a U (a U b)", "a U b"),
        ("a -> a", "true"),
        ("(b U a) & a", "a"),
    ],
)
def test_simplification_rules(text: str, expected: str) -> None:
    assert simplify(nnf(parse(text))) == simplify(nnf(parse(expected)))


def test_eventual_and_universal_classes() -> None:
    assert is_eventual(parse("F a")) and is_eventual(parse("G F a"))
    assert is_universal(parse("G a")) and is_universal(parse("F G a"))
    assert not is_eventual(parse("a")) and not is_universal(parse("X a"))


def test_implication() -> None:
    assert implies(parse("G a"), parse("F a"))
    assert implies(parse("a & b"), parse("a | c"))
    assert implies(parse("a U b"), parse("F b"))
    assert not implies(parse("F a"), parse("G a"))


@settings(max_examples=400, deadline=None)
@given(formulas(), lassos())
def test_nnf_and_simplify_preserve_meaning(f: Formula, word: tuple[list, list]) -> None:
    prefix, cycle = word
    expected = holds_on_lasso(f, prefix, cycle)
    assert holds_on_lasso(nnf(f), prefix, cycle) == expected
    assert holds_on_lasso(nnf(f, True), prefix, cycle) != expected
    assert holds_on_lasso(simplify(nnf(f)), prefix, cycle) == expected


# (formula, prefix, cycle, accepted)
WORDS = [
    ("a", [A], [E], True),
    ("a", [E], [A], False),
    ("!a", [E], [A], True),
    ("X a", [E, A], [E], True),
    ("X a", [A, E], [A], False),
    ("X X a", [], [E, E, A], True),
    ("F a", [E, E, A], [E], True),
    ("F a", [], [E], False),
    ("G a", [], [A], True),
    ("G a", [A, A], [A, E], False),
    ("G F a", [], [E, A], True),
    ("G F a", [A, A], [E], False),
    ("F G a", [E, E], [A], True),
    ("F G a", [], [A, E], False),
    ("a U b", [A, A, B], [E], True),
    ("a U b", [A, A], [A], False),
    ("a U b", [A, E, B], [E], False),
    ("a R b", [], [B], True),
    ("a R b", [B, AB], [E], True),
    ("a R b", [B, E], [B], False),
    ("a W b", [], [A], True),
    ("a W b", [A, B], [E], True),
    ("a W b", [A, E], [B], False),
    ("a & b", [AB], [E], True),
    ("a & b", [A], [AB], False),
    ("a | b", [B], [E], True),
    ("a | b", [E], [AB], False),
    ("a -> X b", [A, B], [E], True),
    ("a -> X b", [A, E], [B], False),
    ("a -> X b", [E], [E], True),
    ("a <-> F b", [A, E, B], [E], True),
    ("a <-> F b", [E], [B], False),
    ("G(a -> F b)", [], [A, B], True),
    ("G(a -> F b)", [B], [A, E], False),
    ("true", [], [E], True),
    ("false", [], [AB], False),
]


@pytest.mark.parametrize(("text", "prefix", "cycle", "accepted"), WORDS)
def test_automaton_acceptance_per_operator(
    text: str, prefix: list[frozenset[str]], cycle: list[frozenset[str]], accepted: bool
) -> None:
    f = parse(text)
    assert holds_on_lasso(f, prefix, cycle) is accepted
    assert translate(f).accepts(prefix, cycle) is accepted
    assert translate(Not(f)).accepts(prefix, cycle) is not accepted
    assert translate(f, reduce=False).accepts(prefix, cycle) is accepted


@pytest.mark.parametrize(
    ("text", "states"),
    [("G F a", 1), ("F G a", 2), ("G(a -> F b)", 2), ("a U b", 2), ("G a", 1), ("true", 1)],
)
def test_automaton_sizes(text: str, states: int) -> None:
    assert translate(parse(text)).num_states == states


def test_unsatisfiable_formula_gives_empty_automaton() -> None:
    assert translate(parse("a & !a")).is_empty()
    assert translate(parse("G a & F !a")).is_empty()


@settings(max_examples=400, deadline=None)
@given(formulas(max_leaves=10), lassos())
def test_translation_matches_semantics(f: Formula, word: tuple[list, list]) -> None:
    prefix, cycle = word
    aut = translate(f)
    assert aut.accepts(prefix, cycle) == holds_on_lasso(f, prefix, cycle)
    assert aut.num_states <= 2 ** size(f) + 1


def test_automaton_dot() -> None:
    dot = translate(parse("G(a -> F b)")).to_dot()
    assert dot.startswith("digraph automaton {") and "->" in dot
