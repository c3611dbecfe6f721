"""The property files and the patterns."""

from __future__ import annotations

import pytest

from agentbox.verify.properties import PATTERNS, PropertyFileError, expand, parse_properties
from checker import Fairness, parse


def test_patterns_expand_into_ltl() -> None:
    assert expand("never(collision)") == "(G !(collision))"
    assert expand("always(a -> eventually(b))") == "(G (a -> (F (b))))"
    assert expand("responds(p, q)") == "(G ((p) -> F (q)))"
    assert expand("precedes(p, q)") == "((!(q) W (p)))"
    assert expand("preempts(safety, movement)") == "(G !(began(safety) & acted(movement)))"
    assert "intends(mission(_, _))" in expand("resumes(health, mission(_, _))")


def test_atoms_keep_their_arguments_even_when_they_look_like_patterns() -> None:
    assert expand("believes(never(x))") == "believes(never(x))"
    assert expand('did(say("never(x)"))') == 'did(say("never(x)"))'
    assert expand("never(did(move(_)) & at(d))") == "(G !(did(move(_)) & at(d)))"


def test_every_pattern_expands_to_a_formula_the_checker_reads() -> None:
    for name, (arity, _, _) in PATTERNS.items():
        args = ", ".join(["a", "b"][:arity])
        parse(expand(f"{name}({args})"))


def test_a_pattern_with_the_wrong_number_of_arguments_is_an_error() -> None:
    with pytest.raises(ValueError, match="it takes 2 arguments"):
        expand("responds(p)")


TEXT = """
# a comment
property first
  says  A first property,
        over two lines.
  holds never(bad)   # trailing comment

property second
  says  Liveness under fairness.
  holds eventually(
          good)
  fair  weak env:*
  fair  strong run:1
"""


def test_a_props_file_gives_names_sentences_formulas_and_fairness() -> None:
    first, second = parse_properties(TEXT, "t.props")
    assert (first.name, first.says, first.formula) == (
        "first",
        "A first property, over two lines.",
        "never(bad)",
    )
    assert first.location == "t.props:3" and first.fairness == ()
    assert second.formula == "eventually( good)"
    assert second.fairness == (Fairness("weak", "env:*"), Fairness("strong", "run:1"))
    assert second.expanded() == "(F (good))"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("holds never(x)\n", "t.props:1: expected 'property NAME'"),
        ("property a\n  says x\n", "t.props:1: the property a has no 'holds' formula"),
        ("property a\n  holds never(\n", "t.props:2: in the formula of a"),
        ("property a\n  holds G (x &)\n", "t.props:2: in the formula of a"),
        ("property a\n  holds x\n  fair sometimes env:*\n", "t.props:3: fairness is"),
        (
            "property a\n  holds x\nproperty a\n  holds y\n",
            "t.props:3: the property a is defined twice",
        ),
        ("property a b\n  holds x\n", "t.props:1: expected 'property NAME'"),
        ("property a\n  color red\n", "t.props:2: expected says, holds or fair"),
    ],
)
def test_errors_in_a_props_file_are_located(text: str, message: str) -> None:
    with pytest.raises(PropertyFileError) as e:
        parse_properties(text, "t.props")
    assert str(e.value).startswith(message)
