"""The lark internals the parser reads (``agentbox/lang/parser.py``, ``_Tables``): it takes
lark's LALR tables and tree-shaping callbacks and drives them itself. These are not lark's
public API, so the version is pinned below 2 (``pyproject.toml``) and this test says, in words,
which piece changed when an upgrade moves one."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import lark
import pytest
from lark import Lark
from lark.parse_tree_builder import ExpandSingleChild
from lark.parsers.lalr_analysis import Reduce, Shift

from agentbox.lang import tables
from agentbox.lang.builder import Builder
from agentbox.lang.lexer import LarkLexer
from agentbox.lang.parser import parse_program
from agentbox.lang.tables import GRAMMAR

ROOT = Path(__file__).resolve().parents[2]
STARTS = ("start", "term_start", "literal_start", "body_start", "plan_start", "formula_start")


def _lark() -> Lark:
    """The parser built as ``_Tables`` builds it."""
    return Lark(
        GRAMMAR.read_text(encoding="utf-8"),
        parser="lalr",
        lexer=LarkLexer,
        start=list(STARTS),
        maybe_placeholders=True,
        transformer=Builder(),
        strict=True,
    )


def test_lark_is_pinned_below_its_next_major_version() -> None:
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    pin = next(d for d in deps["dependencies"] if d.startswith("lark"))
    assert re.fullmatch(r"lark>=1\.[\d.]+,<2", pin), pin
    assert lark.__version__.split(".")[0] == "1", f"lark {lark.__version__} is not 1.x"


def test_the_lalr_tables_have_the_shape_the_parser_reads() -> None:
    front = _lark().parser
    assert hasattr(front, "parser"), "Lark.parser (ParsingFrontend) has no .parser any more"
    lalr = front.parser
    assert hasattr(lalr, "parser"), "ParsingFrontend.parser (LALR_Parser) has no .parser any more"
    inner = lalr.parser
    for name in ("parse_table", "callbacks"):
        assert hasattr(inner, name), f"lark's _Parser has no .{name} any more"
    table = inner.parse_table
    for name in ("states", "start_states", "end_states"):
        assert isinstance(getattr(table, name, None), dict), f"parse_table.{name} is not a dict"
    assert set(table.start_states) == set(STARTS) == set(table.end_states), (
        "parse_table.start_states / end_states are not keyed by the start symbols"
    )
    shifts = reductions = 0
    for state, row in table.states.items():
        assert isinstance(row, dict), f"parse_table.states[{state!r}] is not a dict"
        for symbol, entry in row.items():
            assert isinstance(symbol, str), f"a table symbol is {type(symbol).__name__}, not str"
            assert isinstance(entry, tuple) and len(entry) == 2, (
                f"a table action is {entry!r}, not a pair (Shift | Reduce, argument)"
            )
            action, arg = entry
            if action is Shift:
                assert arg in table.states, f"a Shift leads to {arg!r}, which is not a state"
                shifts += 1
            else:
                assert action is Reduce, f"a table action is {action!r}, not Shift or Reduce"
                assert isinstance(arg.expansion, list | tuple), "a rule has no .expansion"
                assert isinstance(arg.origin.name, str), "a rule has no .origin.name"
                callback = inner.callbacks[arg]
                assert callable(callback), f"the callback of {arg} is not callable"
                reductions += 1
    assert shifts and reductions
    inlined = [c for c in inner.callbacks.values() if isinstance(c, ExpandSingleChild)]
    assert inlined, "no ExpandSingleChild callbacks: lark no longer marks inlined ?rules so"


def test_the_driver_parses_with_those_tables() -> None:
    program = parse_program("b(1). +!g : b(X) & X > 0 <- .print(X); !g.", "<t>")
    assert len(program.items) == 2


def test_lark_still_loads_serialised_parsers_from_plain_data() -> None:
    """``agentbox/lang/tables.py`` ships ``Lark.memo_serialize`` data and reads it back with
    ``Lark._load_from_dict`` (what ``Lark.load`` does after unpickling)."""
    assert callable(getattr(Lark, "memo_serialize", None)), "Lark.memo_serialize is gone"
    assert callable(getattr(Lark, "_load_from_dict", None)), "Lark._load_from_dict is gone"


def test_the_shipped_tables_are_up_to_date_with_the_grammar() -> None:
    content = tables.read(tables.TABLES)
    assert content is not None, f"{tables.TABLES} is missing or not plain data: run `make tables`"
    digest = tables.grammar_digest(GRAMMAR.read_text(encoding="utf-8"))
    assert content["grammar_sha256"] == digest, "grammar.lark changed: run `make tables`"
    assert content["lark"] == lark.__version__, "lark was upgraded: run `make tables`"


def test_the_parser_comes_from_the_shipped_tables_not_from_analysis(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def refuse(*_: object) -> Lark:
        raise AssertionError("the grammar was analysed: the shipped tables were not used")

    monkeypatch.setattr(tables, "build_lark", refuse)
    front = tables.load_lark(Builder()).parser.parser.parser
    assert front.parse_table.states and front.callbacks
