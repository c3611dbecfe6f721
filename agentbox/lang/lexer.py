"""The AgentSpeak tokenizer: one master regular expression, tokens named as in grammar.lark.

lark computes the parse tables from ``grammar.lark``; this module turns text into the
grammar's terminals several times faster than lark's generic lexer, which matters for large
programs (see ``benchmarks/bench_parse.py``). ``tests/lang/test_lexer.py`` checks that every
terminal the grammar declares is produced here and nothing else.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any, Final

from lark.lexer import Lexer

__all__ = ["KEYWORDS", "MAX_NESTING", "LarkLexer", "LexError", "Tok", "tokenize"]

# Brackets may nest this deep; deeper text is rejected before it can exhaust Python's stack.
MAX_NESTING = 200


class Tok:
    """A token: its terminal name, text and 1-based position."""

    __slots__ = ("column", "line", "type", "value")

    def __init__(self, type: str, value: str, line: int, column: int) -> None:
        self.type: Final = type
        self.value: Final = value
        self.line: Final = line
        self.column: Final = column

    def __repr__(self) -> str:
        return f"Tok({self.type}, {self.value!r}, {self.line}:{self.column})"


class LexError(Exception):
    """Text that is no token: ``message`` at ``line``:``column``."""

    def __init__(self, message: str, line: int, column: int) -> None:
        super().__init__(message)
        self.message = message
        self.line = line
        self.column = column


KEYWORDS: Final = {
    "if": "IF",
    "elif": "ELIF",
    "else": "ELSE",
    "while": "WHILE",
    "for": "FOR",
    "not": "NOT",
    "div": "DIV",
    "mod": "MOD",
    "true": "TRUE",
    "false": "FALSE",
    "begin": "BEGIN",
    "end": "END",
}

# Operators and punctuation, longest first so that e.g. '|||' wins over '|'.
_SYMBOLS: Final = {
    "|||": "POR",
    "|&|": "PAND",
    "\\==": "NEQ",
    "=..": "UNIV",
    ":-": "RULE_SEP",
    "::": "NS_SEP",
    "<-": "ARROW",
    "<:": "GOAL_COND",
    "!!": "DBANG",
    "**": "POW",
    "<=": "LE",
    ">=": "GE",
    "==": "EQEQ",
    "!": "BANG",
    "?": "QMARK",
    "+": "PLUS",
    "-": "MINUS",
    "^": "CARET",
    "~": "NEG",
    "@": "AT",
    "*": "STAR",
    "/": "SLASH",
    "|": "VBAR",
    "&": "AMP",
    "<": "LT",
    ">": "GT",
    "=": "EQ",
    "{": "LBRACE",
    "(": "LPAR",
    ".": "DOT",
    "}": "RBRACE",
    ")": "RPAR",
    ":": "COLON",
    ";": "SEMICOLON",
    ",": "COMMA",
    "[": "LSQB",
    "]": "RSQB",
}

# Leading whitespace is consumed with each token, so it costs no iteration of its own.
_DEPTH: Final = {"(": 1, "[": 1, "{": 1, ")": -1, "]": -1, "}": -1}

_MASTER = re.compile(
    r"[ \t\f\r\n]*(?:"
    + "|".join(
        [
            r"(?P<COMMENT>//[^\n\r]*|/\*(?:.|\n|\r)*?\*/)",
            r"(?P<NUMBER>[0-9]+(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?|\.[0-9]+(?:[eE][+-]?[0-9]+)?)",
            r"(?P<ATOM>(?:[a-z]|\.[A-Za-z0-9_])(?:[A-Za-z0-9_]|\.[A-Za-z0-9_])*)",
            r"(?P<QATOM>'[^'\n\r]*')",
            r"(?P<VAR>[A-Z][A-Za-z0-9_]*)",
            r"(?P<UNNAMEDVAR>_[A-Za-z0-9_]*)",
            r'(?P<STRING>"(?:[^"\\\n\r]|\\.)*")',
            r"(?P<SUBPLANS_OPEN>\{(?=(?:\s|//[^\n\r]*|/\*(?:.|\n|\r)*?\*/)*[-+^@}]))",
            "(?P<SYM>" + "|".join(re.escape(s) for s in _SYMBOLS) + ")",
            r"(?P<EOF>\Z)",
        ]
    )
    + ")"
)


def tokenize(text: str) -> list[Tok]:
    """The tokens of ``text`` (whitespace and comments dropped), or a :class:`LexError`."""
    out: list[Tok] = []
    append = out.append
    match = _MASTER.match
    keywords = KEYWORDS
    symbols = _SYMBOLS
    depth_change = _DEPTH
    depth = 0
    pos = 0
    line = 1
    line_start = 0
    n = len(text)
    while pos < n:
        m = match(text, pos)
        if m is None:
            start = pos + len(text[pos:]) - len(text[pos:].lstrip(" \t\f\r\n"))
            breaks = text.count("\n", pos, start)
            if breaks:
                line += breaks
                line_start = text.rindex("\n", pos, start) + 1
            raise _error(text, start, line, start - line_start + 1)
        kind = m.lastgroup
        start = m.start(kind)  # type: ignore[arg-type]
        if start != pos:
            breaks = text.count("\n", pos, start)
            if breaks:
                line += breaks
                line_start = text.rindex("\n", pos, start) + 1
        end = m.end()
        if kind == "COMMENT":
            breaks = text.count("\n", start, end)
            if breaks:
                line += breaks
                line_start = text.rindex("\n", start, end) + 1
            pos = end
            continue
        if kind == "EOF":
            break
        value = m.group(kind)  # type: ignore[arg-type]
        if kind == "SYM":
            kind = symbols[value]
            change = depth_change.get(value)
            if change is not None:
                depth += change
                if depth > MAX_NESTING:
                    raise LexError(
                        f"brackets nested more than {MAX_NESTING} deep",
                        line,
                        start - line_start + 1,
                    )
            elif kind == "SLASH" and text.startswith("/*", start):
                raise LexError(
                    "unterminated comment ('/*' without '*/')", line, start - line_start + 1
                )
        elif kind == "ATOM":
            kind = keywords.get(value, "ATOM")
        elif kind == "QATOM":
            kind = "ATOM"
        elif kind == "SUBPLANS_OPEN":
            depth += 1
        append(Tok(kind, value, line, start - line_start + 1))  # type: ignore[arg-type]
        pos = end
    return out


def _error(text: str, pos: int, line: int, column: int) -> LexError:
    ch = text[pos]
    if ch == '"':
        return LexError(
            "unterminated string (strings end with '\"' on the same line)", line, column
        )
    if ch == "'":
        return LexError("unterminated quoted atom (it ends with ' on the same line)", line, column)
    if text.startswith("/*", pos):
        return LexError("unterminated comment ('/*' without '*/')", line, column)
    return LexError(f"unexpected character {ch!r}", line, column)


class LarkLexer(Lexer):
    """Stands in for lark's lexer when lark builds the tables: it never lexes (the parser
    drives the tables over :func:`tokenize` itself), and with it lark checks the grammar's
    LALR tables strictly without checking its own regular-expression lexer."""

    def __init__(self, lexer_conf: Any) -> None:
        self.lexer_conf = lexer_conf

    def lex(self, lexer_state: Any, parser_state: Any) -> Iterator[Any]:
        raise RuntimeError("agentbox tokenizes with agentbox.lang.lexer.tokenize")
