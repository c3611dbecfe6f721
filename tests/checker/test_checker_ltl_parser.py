"""The LTL parser: every operator, precedence, SPIN spellings, atom forms, error columns."""

from __future__ import annotations

import pytest
from checker_testlib import formulas
from hypothesis import given, settings

from checker.ltl import LTLSyntaxError, parse
from checker.ltl.syntax import (
    FALSE,
    TRUE,
    Atom,
    Finally,
    Globally,
    Iff,
    Implies,
    Next,
    Not,
    Release,
    Until,
    WeakUntil,
    atoms,
    conj,
    disj,
    render,
)

a, b, c = Atom("a"), Atom("b"), Atom("c")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("a", a),
        ("true", TRUE),
        ("false", FALSE),
        ("!a", Not(a)),
        ("~a", Not(a)),
        ("G a", Globally(a)),
        ("F a", Finally(a)),
        ("X a", Next(a)),
        ("[] a", Globally(a)),
        ("<> a", Finally(a)),
        ("a & b", conj(a, b)),
        ("a && b", conj(a, b)),
        ("a /\\ b", conj(a, b)),
        ("a | b", disj(a, b)),
        ("a || b", disj(a, b)),
        ("a \\/ b", disj(a, b)),
        ("a -> b", Implies(a, b)),
        ("a <-> b", Iff(a, b)),
        ("a U b", Until(a, b)),
        ("a R b", Release(a, b)),
        ("a V b", Release(a, b)),
        ("a W b", WeakUntil(a, b)),
        ("(a)", a),
        ("GFa", Globally(Finally(a))),
        ("[]<>a", Globally(Finally(a))),
        ("!!a", Not(Not(a))),
    ],
)
def test_operators(text: str, expected: object) -> None:
    assert parse(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # unary binds tighter than binary temporal operators
        ("G a U b", Until(Globally(a), b)),
        ("!a U b", Until(Not(a), b)),
        ("X a R b", Release(Next(a), b)),
        # temporal binary binds tighter than & and |
        ("a & b U c", conj(a, Until(b, c))),
        ("a U b | c", disj(Until(a, b), c)),
        # & tighter than |, | tighter than ->, -> tighter than <->
        ("a | b & c", disj(a, conj(b, c))),
        ("a & b | c", disj(conj(a, b), c)),
        ("a | b -> c", Implies(disj(a, b), c)),
        ("a -> b <-> c", Iff(Implies(a, b), c)),
        # right associativity
        ("a -> b -> c", Implies(a, Implies(b, c))),
        ("a <-> b <-> c", Iff(a, Iff(b, c))),
        ("a U b U c", Until(a, Until(b, c))),
        ("a R b W c", Release(a, WeakUntil(b, c))),
        ("(a U b) U c", Until(Until(a, b), c)),
        # n-ary conjunction and disjunction flatten
        ("a & b & c", conj(a, b, c)),
        ("a | (b | c)", disj(a, b, c)),
    ],
)
def test_precedence(text: str, expected: object) -> None:
    assert parse(text) == expected


def test_spin_formula_pastes() -> None:
    assert parse("[] (charging -> <> !charging)") == parse("G(charging -> F !charging)")
    assert parse("[]<>p && <>[]q") == conj(
        Globally(Finally(Atom("p"))), Finally(Globally(Atom("q")))
    )
    assert parse("!(p V q) || r") == disj(Not(Release(Atom("p"), Atom("q"))), Atom("r"))


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("believes(at(d))", "believes(at(d))"),
        ("did(move(up))", "did(move(up))"),
        ("at( x , y )", "at(x,y)"),
        ('said("hello world", x)', 'said("hello world",x)'),
        ('said("a ) b")', 'said("a ) b")'),
        ("pos.x_1", "pos.x_1"),
        ("_hidden", "_hidden"),
        ("aUb", "aUb"),
        ("trueish", "trueish"),
        ('"any text at all"', "any text at all"),
        ('"with \\"quotes\\""', 'with "quotes"'),
        ('"G F X"', "G F X"),
    ],
)
def test_atom_forms(text: str, name: str) -> None:
    assert parse(text) == Atom(name)


def test_atoms_inside_formulas() -> None:
    f = parse("G(believes(at(d)) -> F did(move(up)))")
    assert atoms(f) == {"believes(at(d))", "did(move(up))"}


def test_capital_operator_letters_are_never_atoms() -> None:
    assert parse("Foo") == Finally(Atom("oo"))
    assert parse("GXa") == Globally(Next(a))
    for text in ("G", "U", "a U", "V b"):
        with pytest.raises(LTLSyntaxError):
            parse(text)


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("G(a -> )", 8, "expected a formula"),
        ("a &", 4, "end of formula"),
        ("(a | b", 7, "expected ')'"),
        ("a b", 3, "expected an operator"),
        ("a (b)", 3, "expected an operator"),
        ("a # b", 3, "unexpected character '#'"),
        ("Abc", 1, "unexpected character 'A'"),
        ("p(q", 2, "unbalanced"),
        ('"open', 1, "unterminated string"),
        ("", 1, "expected a formula"),
        ("a)", 2, "unexpected ')'"),
    ],
)
def test_errors_have_column_and_caret(text: str, column: int, fragment: str) -> None:
    with pytest.raises(LTLSyntaxError) as info:
        parse(text)
    err = info.value
    assert err.column == column
    assert fragment in err.args[0]
    assert f"column {column}" in err.args[0]
    assert "\n" not in err.args[0]  # the message itself is one line
    caret_line = err.caret().splitlines()[1]
    assert caret_line.index("^") == column - 1 + 2


def test_deep_nesting_is_an_error_not_a_crash() -> None:
    with pytest.raises(LTLSyntaxError):
        parse("(" * 5000 + "a" + ")" * 5000)


@settings(max_examples=300, deadline=None)
@given(formulas(atoms=("a", "b", "did(x, y)", "two words")))
def test_render_parses_back(f: object) -> None:
    assert parse(render(f)) == f  # type: ignore[arg-type]
