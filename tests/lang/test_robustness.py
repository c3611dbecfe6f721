"""Any text gives a program or a located syntax error: never another exception, never a hang."""

from __future__ import annotations

import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.lexer import tokenize
from agentbox.lang.parser import parse_program

LISTINGS = sorted(Path(__file__).with_name("listings").glob("*.asl"))
SOURCES = [p.read_text() for p in LISTINGS]


def parse_or_error(text: str) -> None:
    try:
        parse_program(text, "fuzz.asl", resolve_includes=False)
    except AgentSpeakSyntaxError as e:
        assert e.file == "fuzz.asl"
        lines = text.splitlines() or [""]
        assert 1 <= e.line <= max(len(lines), 1)
        assert e.column >= 1
        assert str(e).startswith(f"fuzz.asl:{e.line}:{e.column}: ")


@settings(max_examples=1500, deadline=None)
@given(st.text(max_size=200))
def test_arbitrary_text(text: str) -> None:
    parse_or_error(text)


_alphabet = st.sampled_from(list("abcXY_019 .,;:!?+-*/()[]{}|&<>=~^@'\"\n\\#"))


@settings(max_examples=1500, deadline=None)
@given(st.text(_alphabet, max_size=120))
def test_text_of_agentspeak_symbols(text: str) -> None:
    parse_or_error(text)


@st.composite
def mutations(draw: st.DrawFn) -> str:
    """A listing with tokens deleted, duplicated or swapped."""
    source = draw(st.sampled_from(SOURCES))
    spans = [(0, 0)]
    pos = 0
    for tok in tokenize(source):
        # find each token's text in order to mutate the source text itself
        start = source.index(tok.value, pos)
        spans.append((start, start + len(tok.value)))
        pos = start + len(tok.value)
    n = draw(st.integers(1, 4))
    text = source
    for _ in range(n):
        toks = [(s, e) for s, e in _spans(text) if e > s]
        if not toks:
            break
        i = draw(st.integers(0, len(toks) - 1))
        s, e = toks[i]
        op = draw(st.sampled_from(["delete", "duplicate", "swap"]))
        if op == "delete":
            text = text[:s] + text[e:]
        elif op == "duplicate":
            text = text[:e] + " " + text[s:e] + text[e:]
        elif i + 1 < len(toks):
            s2, e2 = toks[i + 1]
            text = text[:s] + text[s2:e2] + text[e:s2] + text[s:e] + text[e2:]
    return text


def _spans(text: str) -> list[tuple[int, int]]:
    try:
        toks = tokenize(text)
    except Exception:
        return []
    out = []
    pos = 0
    for tok in toks:
        start = text.index(tok.value, pos)
        out.append((start, start + len(tok.value)))
        pos = start + len(tok.value)
    return out


@settings(max_examples=1000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutations())
def test_mutated_programs(text: str) -> None:
    parse_or_error(text)


def test_deep_nesting_is_an_error_not_a_crash() -> None:
    for text in [
        "p(" * 5000 + "a" + ")" * 5000 + ".",
        "[" * 5000,
        "{" * 5000,
        "x :- " + "(" * 5000 + "a",
    ]:
        parse_or_error(text)


def test_bounded_time_for_bounded_input() -> None:
    # 100 kB of pathological text parses (or fails) in well under a second per 10 kB
    blobs = ["(((((" * 2000, '"' * 10000, "/*" * 5000, "p." * 5000, "+!g <- " * 1500]
    for text in blobs:
        start = time.perf_counter()
        parse_or_error(text)
        assert time.perf_counter() - start < 2.0, text[:20]
