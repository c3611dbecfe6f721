"""Syntax errors name file:line:column, show the line with a caret and say what was expected."""

from __future__ import annotations

import pytest

from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_program


def error(text: str) -> AgentSpeakSyntaxError:
    with pytest.raises(AgentSpeakSyntaxError) as info:
        parse_program(text, "agent.asl", resolve_includes=False)
    return info.value


def test_message_layout() -> None:
    e = error("+!g <- a b.")
    assert (e.line, e.column) == (1, 10)
    assert str(e) == (
        "agent.asl:1:10: unexpected 'b'; expected '.', ';', an operator, '(', '[', '::', "
        "'|&|' or '|||'\n    +!g <- a b.\n             ^"
    )


@pytest.mark.parametrize(
    ("text", "line", "column", "words"),
    [
        ("p(a", 1, 4, "unexpected end of the text; expected ')' or ','"),
        ("+!g : <- a.", 1, 7, "expected a term"),
        ('+!g <- .print("x);', 1, 15, "unterminated string"),
        ("/* never closed", 1, 1, "unterminated comment"),
        ("p # q.", 1, 3, "unexpected character '#'"),
        ("X.", 1, 1, "a variable cannot be a belief"),
        ("!X.", 1, 2, "a variable cannot be an initial goal"),
        ("+!g <- !.print(a).", 1, 9, "'!' cannot be applied to the internal action '.print'"),
        ("+!g <- .print(a)[x].", 1, 8, "internal action '.print' cannot have annotations"),
        ("+!g <- a & b.", 1, 8, "a conjunction is not a body formula"),
        ("+!g <- (X + 1).", 1, 9, "an arithmetic expression is not a body formula"),
        ("+!g <- (a; b) > 3.", 1, 8, "only an expression can be compared, not a plan body"),
        ("+!g <- -math.abs(X).", 1, 9, "'-' cannot be applied to the internal action"),
        ("p :- a < b < c.", 1, 12, "relational operators do not chain"),
        ("+!g <- a.\n+!h <- b\n+!i <- c.", 3, 2, "is a '.' missing at the end of line 2?"),
        ("+!g <- if (x) { a } else b.", 1, 26, "expected '{'"),
        ("p(" * 300 + "a", 1, 402, "brackets nested more than 200 deep"),
    ],
)
def test_located_messages(text: str, line: int, column: int, words: str) -> None:
    e = error(text)
    assert (e.line, e.column) == (line, column)
    assert words in e.message
    assert str(e).splitlines()[2].index("^") == 4 + column - 1


def test_missing_file_is_reported_by_name(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from agentbox.lang.parser import parse_file

    with pytest.raises(AgentSpeakSyntaxError) as info:
        parse_file(tmp_path / "nope.asl")
    assert str(info.value).endswith("nope.asl: cannot read the file: No such file or directory")
