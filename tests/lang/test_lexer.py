"""The fast tokenizer produces exactly the terminals grammar.lark declares."""

from __future__ import annotations

import re
from pathlib import Path

from agentbox.lang.lexer import KEYWORDS, Tok, tokenize

GRAMMAR = (Path(__file__).parents[2] / "agentbox" / "lang" / "grammar.lark").read_text()


def declared_terminals() -> set[str]:
    names = set(re.findall(r"^([A-Z_]+)(?:\.\d+)?\s*:", GRAMMAR, re.M))
    # anonymous punctuation lark names itself
    return names | {"DOT", "RBRACE", "RPAR", "COLON", "SEMICOLON", "COMMA", "LSQB", "RSQB"}


def test_every_produced_terminal_is_declared() -> None:
    sample = (
        '{ include("x") } @l[a] +!g(X,_Y) : ns::~p & not q | 1.5e3 >= .5 <- '
        "!a; !!b; ?c; +d; -e; --f; ++g; -+h; +<i; +>j; X = Y ** 2 div 3 mod 4 * 5 / 6 - 7; "
        "Z \\== W; A == B; C =.. D; E <= F; G < H; I > J; (!k |&| !l ||| !m); "
        "if (t) { u } elif (v) { w } else { x }; while (false) { }; for (true) { }. "
        "{ +!s <- t. } { begin b } { end } p :- q. r <: s. 'quoted atom'. ^!z."
    )
    produced = {t.type for t in tokenize(sample)}
    assert produced <= declared_terminals() | set(KEYWORDS.values())
    assert {"SUBPLANS_OPEN", "POR", "PAND", "NEQ", "UNIV", "GOAL_COND", "NS_SEP"} <= produced


def test_positions_and_keywords() -> None:
    toks = tokenize("p(X).\n  if iffy")
    assert [(t.type, t.line, t.column) for t in toks] == [
        ("ATOM", 1, 1),
        ("LPAR", 1, 2),
        ("VAR", 1, 3),
        ("RPAR", 1, 4),
        ("DOT", 1, 5),
        ("IF", 2, 3),
        ("ATOM", 2, 6),
    ]


def test_comments_advance_lines() -> None:
    toks = tokenize("/* a\nb\n*/ x // c\ny")
    assert [(t.value, t.line, t.column) for t in toks] == [("x", 3, 4), ("y", 4, 1)]


def test_subplan_brace_only_before_a_trigger() -> None:
    assert [t.type for t in tokenize("{ +a }{ a }{}")] == [
        "SUBPLANS_OPEN",
        "PLUS",
        "ATOM",
        "RBRACE",
        "LBRACE",
        "ATOM",
        "RBRACE",
        "SUBPLANS_OPEN",
        "RBRACE",
    ]


def test_tok_repr() -> None:
    assert repr(Tok("ATOM", "a", 1, 2)) == "Tok(ATOM, 'a', 1:2)"
