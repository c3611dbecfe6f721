"""Security (issue 16): nothing but the user's own Python files is ever executed.

- The grammar's tables ship in the package (``agentbox/lang/tables.py``): lark's ``cache=True``
  pickle at a predictable name in the shared temporary folder is never read, and the shipped
  file is read by an unpickler that refuses every class or function.
- The HTML viewer embeds the trace as JSON with ``<``, ``>``, ``&``, U+2028 and U+2029 written
  as ``\\u`` escapes, so no string of the data can end or comment out its script.
"""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import lark
import pytest

from agentbox.lang import tables
from agentbox.lang.builder import Builder
from agentbox.lang.parser import parse_program
from agentbox.verify.commands import check_command
from agentbox.verify.html import viewer, write_viewer

from ..verify.webdriver import Browser, chromium_binaries
from .helpers import cli_process, write

ROOT = Path(__file__).resolve().parents[2]


class _Plant:
    """A pickle that, when loaded, creates the file ``marker`` (standing for any command)."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[Any, tuple[str, str]]:
        return (open, (str(self.marker), "w"))


# lark's own cache, as agentbox used it before: where lark puts it and whether it unpickles it
_LARK_WITH_TEMP_CACHE = """
import sys
from lark import Lark
from agentbox.lang.builder import Builder
from agentbox.lang.lexer import LarkLexer
from agentbox.lang.tables import GRAMMAR, STARTS
Lark(GRAMMAR.read_text(encoding="utf-8"), parser="lalr", lexer=LarkLexer, start=list(STARTS),
     maybe_placeholders=True, transformer=Builder(), strict=True, cache=True)
"""


def test_a_file_planted_at_larks_temp_cache_name_is_never_loaded(tmp_path: Path) -> None:
    temp = tmp_path / "shared-tmp"
    temp.mkdir()
    env = {**os.environ, "TMPDIR": str(temp)}
    subprocess.run([sys.executable, "-c", _LARK_WITH_TEMP_CACHE], env=env, check=True)
    (cache,) = temp.glob(".lark_cache_*")
    header = cache.read_bytes().split(b"\n", 1)[0]
    marker = tmp_path / "ran"
    cache.write_bytes(header + b"\n" + pickle.dumps(_Plant(marker)))
    subprocess.run([sys.executable, "-c", _LARK_WITH_TEMP_CACHE], env=env, check=False)
    assert marker.exists(), "the planted file is not what lark would load: the test proves nothing"
    marker.unlink()

    program = write(tmp_path, "a.asl", "b(1).\n+!g <- .print(x).\n")
    done = cli_process("parse", str(program), cwd=tmp_path, env={"TMPDIR": str(temp)})
    assert done.code == 0, done.err
    assert not marker.exists(), "agentbox parse loaded the planted pickle"
    assert sorted(p.name for p in temp.iterdir()) == [cache.name], "agentbox wrote to TMPDIR"


def test_a_tables_file_naming_a_function_is_refused_not_run(tmp_path: Path) -> None:
    marker = tmp_path / "ran"
    bad = tmp_path / "grammar.tables.pickle"
    grammar = tables.GRAMMAR.read_text(encoding="utf-8")
    bad.write_bytes(
        pickle.dumps(
            {
                "grammar_sha256": tables.grammar_digest(grammar),
                "lark": lark.__version__,
                "data": _Plant(marker),
                "memo": {},
            }
        )
    )
    assert tables.read(bad) is None
    parser = tables.load_lark(Builder(), bad)  # built from grammar.lark instead
    assert not marker.exists()
    assert parser.parser.parser.parser.parse_table.states


@pytest.mark.parametrize(
    "content",
    [b"", b"not a pickle", pickle.dumps(["a", "list"]), pickle.dumps({"grammar_sha256": "0"})],
    ids=["empty", "garbage", "not-a-dict", "another-grammar"],
)
def test_a_damaged_or_stale_tables_file_is_ignored(tmp_path: Path, content: bytes) -> None:
    path = tmp_path / "grammar.tables.pickle"
    path.write_bytes(content)
    front = tables.load_lark(Builder(), path).parser.parser.parser
    assert front.parse_table.states and front.callbacks
    assert len(parse_program("b(1). +!g <- .print(x).", "<t>").items) == 2


def test_the_shipped_tables_hold_only_data() -> None:
    content = tables.read(tables.TABLES)
    assert content is not None, "the shipped tables name a class or function, or are missing"


# ---- the HTML viewer ----------------------------------------------------------------------

HOSTILE = [
    "<!--",
    "</script><script>document.body.dataset.pwned = 'yes'</script>",
    "<script>document.body.dataset.pwned = 'yes'</script>",
    "a\u2028b\u2029c & d > e",
]


def test_the_embedded_json_has_no_character_the_html_parser_reacts_to() -> None:
    page = viewer({"kind": "run", "target": "t", "says": " ".join(HOSTILE), "steps": []})
    start = page.index('<script type="application/json" id="trace">') + 43
    data = page[start : page.index("</script>", start)]
    for c in "<>&\u2028\u2029":
        assert c not in data
    assert json.loads(data)["says"] == " ".join(HOSTILE)


BINARIES = chromium_binaries()


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    if BINARIES is None:
        pytest.skip("needs the Debian packages chromium and chromium-driver")
    b = Browser(*BINARIES)
    try:
        yield b
    finally:
        b.close()


def test_hostile_strings_and_atoms_render_as_text_in_chromium(
    browser: Browser, tmp_path: Path
) -> None:
    trace = tmp_path / "collision.json"
    with open(os.devnull, "w") as null:
        status = check_command(
            str(ROOT / "models" / "grid"),
            scenario="paper",
            properties=["no-collision"],
            selection="jason",
            trace_file=str(trace),
            progress=False,
            out=null,
            err=null,
        )
    assert status == 1
    doc = json.loads(trace.read_text(encoding="utf-8"))
    doc["says"] = HOSTILE[0] + " " + HOSTILE[1]
    doc["formula"] = HOSTILE[2]
    doc["steps"][0]["mind"]["beliefs"].extend(HOSTILE)
    doc["property_atoms"] = [*doc.get("property_atoms", []), *HOSTILE]
    page = tmp_path / "hostile.html"
    write_viewer(page, doc)
    browser.open(page.as_uri())
    browser.keys(browser.find("body"), "\ue011")  # Home: the viewer opens at the violation
    assert browser.text(browser.find("#step-count")) == str(len(doc["steps"]) - 1)
    assert browser.text(browser.find("#says")) == doc["says"]
    assert browser.text(browser.find("#formula")) == HOSTILE[2]
    beliefs = [browser.text(e) for e in browser.find_all("#beliefs li")]
    assert HOSTILE[0] in beliefs and HOSTILE[1] in beliefs
    assert browser.attribute(browser.find("body"), "data-pwned") is None, "a data script ran"
