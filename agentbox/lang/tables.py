"""The grammar's LALR tables, built once at development time and shipped inside the package.

lark's own ``cache=True`` keeps a pickle at a predictable name in the shared temporary folder
and unpickles it on every start, so whoever writes that file first runs code as the next user.
Instead, ``make tables`` (``python -m agentbox.lang.tables``) serialises lark's analysed parser
(``Lark.memo_serialize``: plain dicts, lists, tuples, strings and numbers) to ``TABLES``, a
file beside ``grammar.lark`` — as trusted as the package's own ``.py`` files, never in a folder
others can write. It is read with an unpickler that refuses every global (class or function),
so even a tampered file cannot run code; a file that is not for this grammar (its SHA-256) and
this lark version is ignored and the tables are built from ``grammar.lark`` in memory. Nothing
is ever written at run time. ``tests/lang/test_lark_tables.py`` checks the file is up to date.
"""

from __future__ import annotations

import hashlib
import io
import pickle
import sys
from pathlib import Path
from typing import Any

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import TerminalDef

from agentbox.lang.lexer import LarkLexer

__all__ = ["GRAMMAR", "STARTS", "TABLES", "build_lark", "grammar_digest", "load_lark", "save"]

GRAMMAR = Path(__file__).with_name("grammar.lark")
TABLES = Path(__file__).with_name("grammar.tables.pickle")
STARTS = ("start", "term_start", "literal_start", "body_start", "plan_start", "formula_start")

# Options that are objects of ours, not data: left out of the file and given back on loading.
_OBJECT_OPTIONS = ("lexer", "transformer")


def grammar_digest(text: str) -> str:
    """The SHA-256 of the grammar text the tables were built from."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def build_lark(transformer: Any, grammar: str | None = None) -> Lark:
    """Analyse ``grammar.lark`` with lark (about 0.4 s): the slow path, no cache of any kind."""
    return Lark(
        GRAMMAR.read_text(encoding="utf-8") if grammar is None else grammar,
        parser="lalr",
        lexer=LarkLexer,
        start=list(STARTS),
        maybe_placeholders=True,
        transformer=transformer,
        strict=True,  # a shift/reduce conflict in the grammar is an error, not a guess
    )


def serialise(parser: Lark, grammar: str) -> dict[str, Any]:
    """The data of ``parser``: plain values only, keyed by the grammar's digest and lark's version."""
    data, memo = parser.memo_serialize([TerminalDef, Rule])
    data["options"] = {k: v for k, v in data["options"].items() if k not in _OBJECT_OPTIONS}
    data["parser"]["lexer_conf"]["lexer_type"] = None
    return {
        "grammar_sha256": grammar_digest(grammar),
        "lark": lark.__version__,
        "data": data,
        "memo": memo,
    }


class _DataOnly(pickle.Unpickler):
    """An unpickler of plain data: any class or function named in the file is refused."""

    def find_class(self, module: str, name: str) -> Any:
        raise pickle.UnpicklingError(f"the tables file names {module}.{name}; only data is allowed")


def read(path: Path) -> dict[str, Any] | None:
    """The serialised tables in ``path``, or None if it is missing, damaged or not plain data."""
    try:
        blob = path.read_bytes()
        content = _DataOnly(io.BytesIO(blob)).load()
    except (OSError, pickle.UnpicklingError, EOFError, ValueError, TypeError, KeyError):
        return None
    return content if isinstance(content, dict) else None


def load_lark(transformer: Any, path: Path = TABLES) -> Lark:
    """lark's parser for the grammar, from ``path`` when it matches the grammar, else built."""
    grammar = GRAMMAR.read_text(encoding="utf-8")
    content = read(path)
    if (
        content is not None
        and content.get("grammar_sha256") == grammar_digest(grammar)
        and content.get("lark") == lark.__version__
    ):
        try:
            data, memo = content["data"], content["memo"]
            data["options"]["lexer"] = LarkLexer
            data["parser"]["lexer_conf"]["lexer_type"] = LarkLexer
            loaded: Lark = Lark._load_from_dict(  # type: ignore[no-untyped-call]
                data, memo, transformer=transformer
            )
            return loaded
        except Exception:  # a file lark cannot read: build the tables instead
            pass
    return build_lark(transformer, grammar)


def save(path: Path = TABLES) -> None:
    """Write the tables for the current ``grammar.lark`` to ``path`` (``make tables``)."""
    grammar = GRAMMAR.read_text(encoding="utf-8")
    content = serialise(build_lark(None, grammar), grammar)
    path.write_bytes(pickle.dumps(content, protocol=4))


if __name__ == "__main__":
    save(Path(sys.argv[1]) if len(sys.argv) > 1 else TABLES)
    print(f"wrote {TABLES if len(sys.argv) < 2 else sys.argv[1]}")
