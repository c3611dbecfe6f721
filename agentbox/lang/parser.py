"""Parse AgentSpeak text into the AST, resolving includes, with located errors.

Every failure — bad syntax, a missing or cyclic include, a nesting too deep to process — is an
:class:`AgentSpeakSyntaxError` naming ``file:line:column``, showing the line with a caret and
saying in words what was expected. No other exception escapes for any input text.
"""

from __future__ import annotations

import gc
import os
import threading
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path, PurePosixPath
from typing import Any

from lark.parse_tree_builder import ExpandSingleChild
from lark.parsers.lalr_analysis import Shift

from agentbox.lang.ast import Body, Directive, Item, Plan, Program, String, Struct, Term
from agentbox.lang.builder import Builder
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.files import read_text
from agentbox.lang.lexer import KEYWORDS, MAX_NESTING, LexError, Tok, tokenize
from agentbox.lang.namespaces import in_namespace
from agentbox.lang.tables import load_lark

__all__ = [
    "JASON_JAR_ENV",
    "MAX_NESTING",
    "default_include_path",
    "parse_body",
    "parse_file",
    "parse_formula",
    "parse_literal",
    "parse_plan",
    "parse_program",
    "parse_term",
]

PACKAGE_DIR = Path(__file__).resolve().parent.parent

# The environment variable naming the folder that stands for Jason's jar in includes:
# ``{ include("$jasonJar/test/jason/inc/a.asl") }`` reads ``$AGENTBOX_JASON_JAR/test/jason/inc/a.asl``.
JASON_JAR_ENV = "AGENTBOX_JASON_JAR"


class _Tables:
    """lark's LALR tables and tree-shaping callbacks for the grammar, ready for :func:`_drive`.

    lark analyses ``grammar.lark`` (tables shipped in the package: :mod:`agentbox.lang.tables`)
    and provides, per rule, the callback that filters anonymous tokens, inserts placeholders for
    absent optional parts and inlines ``?rule``s before calling :class:`Builder`. The driver below runs those tables over the
    tokens of :mod:`agentbox.lang.lexer`, which is what makes large programs parse quickly.
    """

    def __init__(self, builder: Builder) -> None:
        lark = load_lark(builder)
        inner = lark.parser.parser.parser  # ParsingFrontend -> LALR_Parser -> _Parser
        table = inner.parse_table
        callbacks = inner.callbacks
        # Each action becomes a next state (an int) for a shift, or (number of symbols, name of
        # the rule, callback) for a reduction, so the driver does no lookups by rule. A
        # one-symbol rule that lark would inline (``?rule``) passes its child up unchanged:
        # its callback is None and the driver skips the call.
        reductions: dict[Any, tuple[int, str, Any]] = {}
        self.states: dict[Any, dict[str, Any]] = {}
        for state, row in table.states.items():
            new_row: dict[str, Any] = {}
            for symbol, (action, arg) in row.items():
                if action is Shift:
                    new_row[symbol] = arg
                else:
                    r = reductions.get(arg)
                    if r is None:
                        size = len(arg.expansion)
                        callback = callbacks[arg]
                        if size == 1 and isinstance(callback, ExpandSingleChild):
                            callback = None
                        r = reductions[arg] = (size, arg.origin.name, callback)
                    new_row[symbol] = r
            self.states[state] = new_row
        self.start_states: dict[str, Any] = table.start_states
        self.end_states: dict[str, Any] = table.end_states


class _Unexpected(Exception):
    """The driver met ``tok`` in the parser configuration ``stack``."""

    def __init__(self, tok: Tok, stack: list[Any]) -> None:
        super().__init__(tok.type)
        self.tok = tok
        self.stack = stack


def _viable(t: _Tables, stack: list[Any]) -> set[str]:
    """The terminals that could really come next after ``stack``.

    An LALR state may list terminals that only lead to an error after some reductions (states
    are shared between contexts); trying each one on a copy of the stack leaves the ones that
    a correct text could continue with, so the error message names only those.
    """
    states = t.states
    out = set()
    for terminal in states[stack[-1]]:
        if not (terminal.isupper() or terminal == "$END"):
            continue
        sim = list(stack)
        while True:
            act = states[sim[-1]].get(terminal)
            if act is None:
                break
            if type(act) is int:
                out.add(terminal)
                break
            size, origin, _ = act
            if size:
                del sim[-size:]
            sim.append(states[sim[-1]][origin])
            if terminal == "$END" and sim[-1] in t.end_states.values():
                out.add(terminal)
                break
    return out


# Where a state does not accept a token, the token may stand for another terminal: a keyword
# for an atom ("end" as a predicate name), the sub-plan brace for a plain brace.
_FALLBACK = {kw: "ATOM" for kw in KEYWORDS.values()}
_FALLBACK["SUBPLANS_OPEN"] = "LBRACE"


def _drive(t: _Tables, tokens: list[Tok], start: str, end: Tok) -> Any:
    """Run the LALR automaton over ``tokens`` then ``end``; the value of the start rule."""
    states = t.states
    state_stack = [t.start_states[start]]
    value_stack: list[Any] = []
    for tok in tokens:
        ttype = tok.type
        while True:
            row = states[state_stack[-1]]
            act = row.get(ttype)
            if act is None:
                alt = _FALLBACK.get(ttype)
                act = row.get(alt) if alt is not None else None
                if act is None:
                    raise _Unexpected(tok, state_stack)
            if type(act) is int:
                state_stack.append(act)
                value_stack.append(tok)
                break
            size, origin, callback = act
            if callback is None:  # a one-symbol rule that passes its value up
                state_stack.pop()
                state_stack.append(states[state_stack[-1]][origin])
                continue
            if size:
                children = value_stack[-size:]
                del state_stack[-size:]
                del value_stack[-size:]
            else:
                children = []
            value_stack.append(callback(children))
            state_stack.append(states[state_stack[-1]][origin])
    end_state = t.end_states[start]
    while True:
        act = states[state_stack[-1]].get("$END")
        if act is None:
            raise _Unexpected(end, state_stack)
        size, origin, callback = act
        if callback is None:
            state_stack.pop()
        else:
            if size:
                children = value_stack[-size:]
                del state_stack[-size:]
                del value_stack[-size:]
            else:
                children = []
            value_stack.append(callback(children))
        state_stack.append(states[state_stack[-1]][origin])
        if state_stack[-1] == end_state:
            return value_stack[-1]


_builder = Builder()
_lock = threading.Lock()
_tables: _Tables | None = None


def _get_tables() -> _Tables:
    global _tables
    if _tables is None:
        _tables = _Tables(_builder)
    return _tables


def default_include_path() -> list[Path]:
    """Directories searched for includes after the including file's own: the ``agentbox``
    package (so ``include("box/navigation.asl")`` works) and the ``box`` library itself."""
    return [PACKAGE_DIR, PACKAGE_DIR / "box"]


# ---- errors -----------------------------------------------------------------------------------

_WORDS = {
    "ATOM": "an atom",
    "VAR": "a variable",
    "UNNAMEDVAR": "a variable",
    "NUMBER": "a number",
    "STRING": "a string",
    "DOT": "'.'",
    "SEMICOLON": "';'",
    "COMMA": "','",
    "COLON": "':'",
    "LPAR": "'('",
    "RPAR": "')'",
    "LSQB": "'['",
    "RSQB": "']'",
    "LBRACE": "'{'",
    "SUBPLANS_OPEN": "'{'",
    "RBRACE": "'}'",
    "ARROW": "'<-'",
    "GOAL_COND": "'<:'",
    "RULE_SEP": "':-'",
    "NS_SEP": "'::'",
    "BANG": "'!'",
    "DBANG": "'!!'",
    "QMARK": "'?'",
    "PLUS": "'+'",
    "MINUS": "'-'",
    "CARET": "'^'",
    "NEG": "'~'",
    "AT": "'@'",
    "VBAR": "'|'",
    "AMP": "'&'",
    "POR": "'|||'",
    "PAND": "'|&|'",
    "POW": "'**'",
    "STAR": "'*'",
    "SLASH": "'/'",
    "LT": "'<'",
    "GT": "'>'",
    "EQ": "'='",
    "EQEQ": "'=='",
    "NEQ": "'\\=='",
    "UNIV": "'=..'",
    "LE": "'<='",
    "GE": "'>='",
    "$END": "the end of the text",
}
_OPERATORS = frozenset(
    {"AMP", "VBAR", "EQ", "EQEQ", "NEQ", "GE", "GT", "LE", "LT", "UNIV"}
    | {"PLUS", "MINUS", "STAR", "SLASH", "DIV", "MOD", "POW"}
)
_TERM_STARTS = frozenset(
    {"ATOM", "VAR", "UNNAMEDVAR", "NUMBER", "STRING", "TRUE", "FALSE", "BEGIN", "END"}
    | {"LSQB", "LPAR", "LBRACE", "SUBPLANS_OPEN", "NEG", "NS_SEP", "NOT", "PLUS", "MINUS"}
)
_LITERAL_STARTS = frozenset(
    {"ATOM", "VAR", "UNNAMEDVAR", "TRUE", "FALSE", "BEGIN", "END", "NEG", "NS_SEP"}
)
# Shown first when several things are expected, most informative first.
_RANK = ["DOT", "SEMICOLON", "ARROW", "COLON", "RPAR", "RSQB", "RBRACE", "COMMA"]


def _describe_expected(names: Iterable[str]) -> str:
    """What could come next, in words, grouping operators and the starts of terms."""
    pending = set(names)
    words: list[str] = []
    for n in sorted(pending, key=lambda n: (_RANK.index(n) if n in _RANK else len(_RANK), n)):
        if n in _RANK:
            words.append(_WORDS[n])
            pending.discard(n)
    if len(pending & _OPERATORS) >= 3:
        words.append("an operator")
        pending -= _OPERATORS
    if {"ATOM", "VAR", "NUMBER"} <= pending:
        words.append("a term")
        pending -= _TERM_STARTS
    elif {"ATOM", "VAR"} <= pending:
        words.append("a literal")
        pending -= _LITERAL_STARTS
    for n in sorted(pending):
        if n.startswith("__"):
            continue
        word = _WORDS.get(n) or _keyword(n)
        if word not in words:
            words.append(word)
    if not words:
        return ""
    if len(words) > 8:
        return "expected " + ", ".join(words[:8]) + ", ..."
    if len(words) == 1:
        return f"expected {words[0]}"
    return "expected " + ", ".join(words[:-1]) + " or " + words[-1]


def _keyword(name: str) -> str:
    if name.isupper() and name.isalpha():
        return f"'{name.lower()}'"
    return name.lower().replace("_", " ")


def _found(tok: Tok) -> str:
    if tok.type == "$END":
        return "the end of the text"
    text = tok.value
    if len(text) > 30:
        text = text[:27] + "..."
    return f"'{text}'"


def _parse(text: str, start: str, file: str, module: bool = False) -> Any:
    lines = text.splitlines()

    def error(message: str, line: int, column: int) -> AgentSpeakSyntaxError:
        src = lines[line - 1] if 0 < line <= len(lines) else None
        return AgentSpeakSyntaxError(message, file, line, column, src)

    # Tokens and AST are acyclic: pausing the cycle collector while they are built saves the
    # repeated full collections a large program would otherwise trigger.
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _parse_tokens(text, lines, start, file, error, module)
    finally:
        if gc_was_enabled:
            gc.enable()


def _parse_tokens(
    text: str,
    lines: list[str],
    start: str,
    file: str,
    error: Callable[[str, int, int], Exception],
    module: bool,
) -> Any:
    try:
        tokens = tokenize(text)
    except LexError as e:
        raise error(e.message, e.line, e.column) from None
    end_line = len(lines) if lines else 1
    end_col = len(lines[-1]) + 1 if lines else 1
    end = Tok("$END", "", end_line, end_col)
    with _lock:
        tables = _get_tables()
        _builder.file = file
        _builder.lines = lines
        _builder.prefix_nots.clear()
        _builder.keep_default_ns = module
        try:
            return _drive(tables, tokens, start, end)
        except _Unexpected as e:
            tok = e.tok
            viable = _viable(tables, e.stack)
            expected = _describe_expected(viable)
            if tok.type == "$END":
                msg = "unexpected end of the text"
            else:
                msg = f"unexpected {_found(tok)}"
            if expected:
                msg += f"; {expected}"
            hint = _missing_dot(tokens, tok)
            if hint:
                msg += hint
            raise error(msg, tok.line, tok.column) from None
        except RecursionError:
            raise error("the text is nested too deeply to process", 1, 1) from None


_CLAUSE_STARTS = frozenset({"PLUS", "MINUS", "CARET", "AT"})


def _missing_dot(tokens: list[Tok], tok: Tok) -> str:
    """A hint when the error's line starts like a new plan but the line before has no '.'."""
    if tok.type == "$END":
        return ""
    i = next((k for k, t in enumerate(tokens) if t is tok), None)
    if i is None:
        return ""
    first = i
    while first > 0 and tokens[first - 1].line == tok.line:
        first -= 1
    if first == 0 or tokens[first].type not in _CLAUSE_STARTS:
        return ""
    before = tokens[first - 1]
    if before.type in ("DOT", "RBRACE", "LBRACE", "SUBPLANS_OPEN"):
        return ""
    return f" (is a '.' missing at the end of line {before.line}?)"


# ---- includes ---------------------------------------------------------------------------------


def _resolve_includes(
    items: tuple[Item, ...],
    source: str,
    lines: list[str],
    include_path: Sequence[Path],
    stack: tuple[Path, ...],
) -> tuple[Item, ...]:
    out: list[Item] = []
    changed = False
    for item in items:
        if isinstance(item, Directive):
            if item.name == "include":
                out.append(_include(item, source, lines, include_path, stack))
                changed = True
                continue
            if item.items is not None:
                inner = _resolve_includes(item.items, source, lines, include_path, stack)
                if inner is not item.items:
                    item = Directive(item.name, item.args, item.annots, inner, None, item.loc)
                    changed = True
        out.append(item)
    return tuple(out) if changed else items


def _include(
    d: Directive,
    source: str,
    lines: list[str],
    include_path: Sequence[Path],
    stack: tuple[Path, ...],
) -> Directive:
    def fail(message: str) -> AgentSpeakSyntaxError:
        line = d.loc.line if d.loc else 1
        col = d.loc.column if d.loc else 1
        src = lines[line - 1] if 0 < line <= len(lines) else None
        return AgentSpeakSyntaxError(message, source, line, col, src)

    if not d.args or not isinstance(d.args[0], String):
        raise fail('include needs a file name as a string, e.g. { include("lib.asl") }')
    name = d.args[0].value
    here = Path(source).parent if source and not source.startswith("<") else Path.cwd()
    if name.startswith("$jasonJar/"):
        # Jason's name for files inside its own jar: in the folder that stands for the jar
        # (JASON_JAR_ENV), else looked for on the include path.
        rest = name[len("$jasonJar/") :]
        jar = os.environ.get(JASON_JAR_ENV)
        candidates = [Path(jar) / rest] if jar else []
        candidates += [Path(p) / n for p in include_path for n in (rest, Path(rest).name)]
    else:
        candidates = [here / name, *(Path(p) / name for p in include_path)]
    target = next((c for c in candidates if c.is_file()), None)
    if target is None and not name.startswith("$jasonJar/"):
        elsewhere = _elsewhere(name, include_path)
        candidates += elsewhere
        target = next((c for c in elsewhere if c.is_file()), None)
    if target is None:
        searched = ", ".join(dict.fromkeys(str(c.parent) for c in candidates))
        hint = (
            "; a path of another machine is found with -I DIR, as DIR/<path> or DIR/<file name>"
            if Path(name).is_absolute()
            else ""
        )
        raise fail(f"cannot find the included file '{name}' (searched {searched}){hint}")
    resolved = target.resolve()
    if resolved in stack:
        chain = " -> ".join(p.name for p in (*stack[stack.index(resolved) :], resolved))
        raise fail(f"include cycle: {chain}")
    try:
        text = read_text(resolved)
    except (OSError, UnicodeDecodeError) as e:
        raise fail(f"cannot read the included file '{name}': {e}") from None
    module = len(d.args) > 1  # { include("m.asl", ns) }: a module, in the namespace ns
    program = _program(text, str(target), include_path, (*stack, resolved), module)
    if module:
        ns = d.args[1]
        if not (isinstance(ns, Struct) and not ns.args and not ns.annots):
            raise fail('the namespace of an include must be an atom, e.g. { include("m.asl", m) }')
        program = in_namespace(program, ns)
    return Directive(d.name, d.args, d.annots, d.items, program, d.loc)


def _elsewhere(name: str, include_path: Sequence[Path]) -> list[Path]:
    """Where an include not found as written is looked for next, in the include folders given
    (``-I``, a project's ``aslSourcePath``; not agentbox's own library folders): an absolute
    path — typically one of another machine, ``/home/pi/robot/x.asl`` — relative to each folder
    (``DIR/home/pi/robot/x.asl``, as Jason's aslSourcePath lookup joins folder and path), then
    the file name alone (``DIR/x.asl``) in each folder."""
    library = set(default_include_path())
    folders = [Path(p) for p in include_path if Path(p) not in library]
    wanted = PurePosixPath(name.replace("\\", "/"))
    out: list[Path] = []
    if wanted.is_absolute():
        rest = wanted.relative_to(wanted.anchor)
        out += [f / rest for f in folders]
    if len(wanted.parts) > 1:
        out += [f / wanted.name for f in folders]
    return out


def _program(
    text: str,
    filename: str,
    include_path: Sequence[Path],
    stack: tuple[Path, ...],
    module: bool = False,
) -> Program:
    items: tuple[Item, ...] = _parse(text, "start", filename, module)
    items = _resolve_includes(items, filename, text.splitlines(), include_path, stack)
    return Program(items, filename)


# ---- public entry points ----------------------------------------------------------------------


def parse_program(
    text: str,
    filename: str = "<string>",
    include_path: Sequence[str | Path] | None = None,
    *,
    resolve_includes: bool = True,
) -> Program:
    """Parse an agent program. Includes are looked up next to ``filename``, then in
    ``include_path``, then in :func:`default_include_path`."""
    if not resolve_includes:
        return Program(_parse(text, "start", filename), filename)
    path = [Path(p) for p in (include_path or ())] + default_include_path()
    stack = (Path(filename).resolve(),) if not filename.startswith("<") else ()
    return _program(text, filename, path, stack)


def parse_file(path: str | Path, include_path: Sequence[str | Path] | None = None) -> Program:
    """Read and parse the agent program in ``path``; a missing or unreadable file is reported as
    an :class:`AgentSpeakSyntaxError` naming the file."""
    p = Path(path)
    try:
        text = read_text(p)
    except (OSError, UnicodeDecodeError) as e:
        reason = e.strerror if isinstance(e, OSError) and e.strerror else str(e)
        raise AgentSpeakSyntaxError(f"cannot read the file: {reason}", str(p), 0, 0) from None
    return parse_program(text, str(p), include_path)


def parse_term(text: str, filename: str = "<string>") -> Term:
    """Parse one term (e.g. ``p(X, [1,2])[a]`` or ``X + 1``)."""
    return _parse(text, "term_start", filename)  # type: ignore[no-any-return]


def parse_literal(text: str, filename: str = "<string>") -> Term:
    """Parse one literal (a structure, possibly negated or namespaced, or a variable)."""
    return _parse(text, "literal_start", filename)  # type: ignore[no-any-return]


def parse_formula(text: str, filename: str = "<string>") -> Term:
    """Parse a logical formula, as written in a plan context or rule body."""
    return _parse(text, "formula_start", filename)  # type: ignore[no-any-return]


def parse_body(text: str, filename: str = "<string>") -> Body:
    """Parse a plan body (``a; !g; +b``)."""
    return _parse(text, "body_start", filename)  # type: ignore[no-any-return]


def parse_plan(text: str, filename: str = "<string>") -> Plan:
    """Parse one plan, ending with ``.``."""
    return _parse(text, "plan_start", filename)  # type: ignore[no-any-return]
