"""Jason's ``.mas2j`` project files: the agents of a multi-agent system and its environment.

    MAS auction {
        infrastructure: Centralised
        environment: AuctionEnv
        agents: ag1; ag2 bidder.asl #3; auctioneer [beliefs="rounds(3)"];
        aslSourcePath: "src/asl";
    }

Read here: the agents (name, source file — ``name.asl`` by default —, options ``beliefs`` and
``goals``, and a count ``#N`` that makes agents ``name1``...``nameN``), the environment (its class
name and arguments) and ``aslSourcePath``. Infrastructure, execution control, class paths and
directives are checked and ignored; an agent class or architecture written in Java cannot be
used and is reported. Anything else — an unknown section, a stray word — is an error, as in
Jason's grammar.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

from agentbox.lang.ast import Directive, ListTerm, Program, Struct
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.files import read_text
from agentbox.lang.parser import parse_term

__all__ = ["AgentDecl", "Mas2jError", "MasDecl", "option_literals", "parse_mas2j", "source_urls"]


# ``ag #N`` makes N agents: a bound well above any real system, so a typo cannot make a run
# allocate millions of agents (Jason reads N as a Java int).
MAX_COUNT = 10_000


class Mas2jError(Exception):
    """A ``.mas2j`` file that cannot be read, located ``file:line:column``."""


@dataclass(frozen=True)
class AgentDecl:
    """One line of the ``agents:`` section."""

    name: str
    source: str | None
    count: int = 1
    options: tuple[tuple[str, str], ...] = ()
    java_classes: tuple[tuple[str, str], ...] = ()  # (agentClass|agentArchClass|..., class)

    def option(self, key: str) -> str | None:
        for k, v in self.options:
            if k == key:
                return v
        return None

    def names(self) -> list[str]:
        """The agents this line declares (``ag #3``: ag1, ag2, ag3)."""
        if self.count == 1:
            return [self.name]
        return [f"{self.name}{i}" for i in range(1, self.count + 1)]


@dataclass(frozen=True)
class MasDecl:
    """A parsed ``.mas2j`` file."""

    name: str
    path: Path
    agents: tuple[AgentDecl, ...]
    environment: str | None = None
    environment_args: tuple[str, ...] = ()
    source_paths: tuple[str, ...] = field(default_factory=tuple)

    def source_folders(self) -> list[Path]:
        """The folders searched for agent sources and includes: each ``aslSourcePath`` folder
        relative to the project's folder, then — as Jason's ``SourcePath`` reads them, relative
        to the working directory (Jason runs ``src/test/jason/unit_tests.mas2j`` from
        ``jason-interpreter/``, its paths ``"src/test/jason/inc"``) — relative to the working
        directory. ``$jasonJar/...`` folders are left to the include lookup."""
        base = self.path.parent
        out: list[Path] = []
        for root in (base, Path(".")):
            for folder in self.source_paths:
                if folder.startswith("$"):
                    continue
                p = root / folder
                if p not in out:
                    out.append(p)
        return out

    def source_file(self, agent: AgentDecl) -> Path:
        """Where the agent's program is: its file (``name.asl`` by default), looked up in the
        project's folder and its ``aslSourcePath`` folders, then as Jason's
        ``SourcePath.fixPath`` does: as written, then in each ``aslSourcePath`` folder, relative
        to the working directory."""
        name = agent.source or f"{agent.name}.asl"
        if not name.endswith(".asl"):
            name += ".asl"
        base = self.path.parent
        cwd = [Path(name), *(Path(folder) / name for folder in self.source_paths)]
        for candidate in (*(base / folder / name for folder in (*self.source_paths, ".")), *cwd):
            if candidate.is_file():
                return candidate
        return base / name


def unique_name(base: str, taken: set[str]) -> str:
    """The name an agent declared as ``base`` gets when ``taken`` are in use: ``base``, else
    ``base_1``, ``base_2``... (Jason's ``BaseRuntimeServices.getNewAgentName``, so ``ag; ag;``
    are two agents, ``ag`` and ``ag_1``)."""
    name, n = base, 1
    while name in taken:
        name = f"{base}_{n}"
        n += 1
    return name


_TOKEN = re.compile(
    r"""\s+|//[^\n]*|/\*.*?\*/|(?P<str>"(?:[^"\\]|\\.)*")|(?P<num>\d+)|(?P<id>[A-Za-z_$][\w.$-]*)|(?P<sym>[{}\[\]();:#=,.<>/])""",
    re.S,
)


class _Tok(NamedTuple):
    kind: str  # str, num, id or sym
    text: str
    line: int
    col: int
    start: int
    end: int


def _tokens(text: str, path: str) -> list[_Tok]:
    out: list[_Tok] = []
    pos = 0
    line, line_start = 1, 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise Mas2jError(
                f"{path}:{line}:{pos - line_start + 1}: unexpected character {text[pos]!r}"
            )
        kind = m.lastgroup
        if kind is not None:
            out.append(
                _Tok(kind, m.group(kind), line, m.start() - line_start + 1, m.start(), m.end())
            )
        chunk = m.group(0)
        newlines = chunk.count("\n")
        if newlines:
            line += newlines
            line_start = m.start() + chunk.rindex("\n") + 1
        pos = m.end()
    return out


_SECTIONS = (
    "infrastructure",
    "environment",
    "executionControl",
    "agents",
    "aslSourcePath",
    "classpath",
    "directives",
)
_JAVA = ("agentClass", "agentArchClass", "beliefBaseClass", "controllerClass")


class _Parser:
    """Jason's mas2j grammar (``MAS2JavaParser.jj``), reading the sections in any order."""

    def __init__(self, path: Path, text: str) -> None:
        self.path = path
        self.toks = _tokens(text, str(path))
        self.i = 0
        self.text = text

    # ---- tokens ----------------------------------------------------------------------------

    def peek(self, k: int = 0) -> _Tok | None:
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else None

    def fail(self, message: str) -> Mas2jError:
        tok = self.peek()
        if tok is not None:
            return Mas2jError(f"{self.path}:{tok.line}:{tok.col}: {message}")
        if self.toks:  # at the end of the file: just after the last token
            last = self.toks[-1]
            return Mas2jError(f"{self.path}:{last.line}:{last.col + len(last.text)}: {message}")
        return Mas2jError(f"{self.path}:1:1: {message}")

    def found(self) -> str:
        tok = self.peek()
        return "the end of the file" if tok is None else f"'{tok.text}'"

    def at(self, *texts: str) -> bool:
        tok = self.peek()
        return tok is not None and tok.text in texts and tok.kind != "str"

    def expect(self, value: str) -> None:
        if not self.at(value):
            raise self.fail(f"expected '{value}', found {self.found()}")
        self.i += 1

    def take(self, kind: str, what: str) -> str:
        tok = self.peek()
        if tok is None or tok.kind != kind:
            raise self.fail(f"expected {what}, found {self.found()}")
        self.i += 1
        return tok.text

    def at_section(self) -> bool:
        tok, after = self.peek(), self.peek(1)
        return tok is not None and tok.kind == "id" and after is not None and after.text == ":"

    # ---- the grammar -----------------------------------------------------------------------

    def mas(self) -> MasDecl:
        if not self.toks or self.toks[0].text != "MAS":
            raise self.fail("a .mas2j file starts with 'MAS name {'")
        self.i = 1
        mas_name = self.take("id", "the name of the MAS after 'MAS'")
        self.expect("{")
        agents: list[AgentDecl] = []
        env: str | None = None
        env_args: list[str] = []
        paths: list[str] = []
        while not self.at("}"):
            tok = self.peek()
            if tok is None:
                raise self.fail("expected '}'")
            if tok.kind != "id" or tok.text not in _SECTIONS or not self.at_section():
                raise self.fail(
                    f"expected a section (one of {', '.join(_SECTIONS)}) or '}}', found {self.found()}"
                )
            word = tok.text
            self.i += 2
            if word == "agents":
                agents.extend(self.agents())
            elif word == "environment":
                env, args = self.class_def("the environment's class")
                env_args.extend(args)
                self.location()
            elif word == "executionControl":
                self.class_def("the execution control's class")
                self.location()
            elif word == "infrastructure":
                self.class_def("the infrastructure")
            elif word == "directives":
                self.directives()
            else:  # aslSourcePath, classpath: strings, each followed by ';'
                values = self.strings(word)
                if word == "aslSourcePath":
                    paths.extend(values)
        self.expect("}")
        if self.peek() is not None:
            raise self.fail(f"unexpected {self.found()} after the end of the MAS")
        if not agents:
            raise Mas2jError(f"{self.path}: the MAS declares no agents")
        return MasDecl(mas_name, self.path, tuple(agents), env, tuple(env_args), tuple(paths))

    def location(self) -> None:
        if self.at("at"):
            self.i += 1
            self.take("str", "a host name (a string) after 'at'")

    def class_def(self, what: str, top: bool = True) -> tuple[str, list[str]]:
        """``name.of.Class(param, ...)``: the name and the parameters' text (at the top level,
        strings without their quotes)."""
        name = self.take("id", what)
        args: list[str] = []
        if self.at("("):
            self.i += 1
            if not self.at(")"):
                args.append(self.parameter(top))
                while self.at(","):
                    self.i += 1
                    args.append(self.parameter(top))
            self.expect(")")
        return name, args

    def parameter(self, top: bool) -> str:
        """A class's parameter: a class (with its own parameters), a number, a string or a
        list of parameters, as text."""
        tok = self.peek()
        if tok is not None and tok.kind == "str":
            self.i += 1
            return tok.text[1:-1] if top else tok.text
        if tok is not None and tok.kind == "num":
            self.i += 1
            return tok.text
        if tok is not None and tok.text == "[":
            self.i += 1
            items = [self.parameter(False)]
            while self.at(","):
                self.i += 1
                items.append(self.parameter(False))
            self.expect("]")
            return "[" + ", ".join(items) + "]"
        name, args = self.class_def("a parameter (a name, number, string or list)", top=False)
        return f"{name}({','.join(args)})" if args else name

    def strings(self, section: str) -> list[str]:
        values: list[str] = []
        while True:
            tok = self.peek()
            if tok is None or tok.kind != "str":
                break
            values.append(tok.text[1:-1])
            self.i += 1
            if self.at(";"):
                self.i += 1
        if not values:
            raise self.fail(f"expected a string (a path) in {section}, found {self.found()}")
        return values

    def directives(self) -> None:
        """``name = a.Class; ...``."""
        while True:
            self.take("id", "a directive's name")
            self.expect("=")
            self.class_def("the directive's class")
            self.expect(";")
            if self.peek() is None or self.at("}") or self.at_section():
                return

    def agents(self) -> list[AgentDecl]:
        out: list[AgentDecl] = []
        while True:
            tok = self.peek()
            if tok is None or tok.text == "}":
                break
            if self.at_section():
                if tok.text in _SECTIONS:
                    break
                raise self.fail(
                    f"expected an agent or a section (one of {', '.join(_SECTIONS)}), found '{tok.text}:'"
                )
            out.append(self.agent())
        if not out:
            raise self.fail(f"expected an agent after 'agents:', found {self.found()}")
        return out

    def agent(self) -> AgentDecl:
        name = self.take("id", "an agent name")
        source: str | None = None
        count = 1
        options: list[tuple[str, str]] = []
        java: list[tuple[str, str]] = []
        first = True
        while not self.at(";"):
            tok = self.peek()
            if tok is None:
                raise self.fail(f"expected ';' after the declaration of agent '{name}'")
            word = tok.text
            if tok.kind == "id" and word in _JAVA:
                self.i += 1
                java.append((word, self.class_def(f"the class of {word}")[0]))
            elif tok.kind == "sym" and word == "[":
                self.i += 1
                options.extend(self.options(name))
            elif tok.kind == "sym" and word == "#":
                self.i += 1
                count = int(self.take("num", "a number after '#'"))
                if count > MAX_COUNT:
                    self.i -= 1
                    raise self.fail(f"#{count}: at most {MAX_COUNT} agents of one declaration")
            elif tok.kind == "id" and word == "at":
                self.location()
            elif first and tok.kind == "str":
                source = word[1:-1]
                self.i += 1
            elif first and (tok.kind == "id" or word in ("/", ".")):
                source = self.file_name()
            else:
                raise self.fail(f"unexpected '{word}' in the declaration of agent '{name}'")
            first = False
        self.i += 1  # the ';'
        return AgentDecl(name, source, count, tuple(options), tuple(java))

    def file_name(self) -> str:
        """A source file: a name, or a path (``src/a.asl``, ``./b``) written without spaces."""
        tok = self.peek()
        assert tok is not None
        parts = [tok.text]
        end = tok.end
        self.i += 1
        while True:
            nxt = self.peek()
            if nxt is None or nxt.start != end or not (nxt.kind == "id" or nxt.text in ("/", ".")):
                break
            parts.append(nxt.text)
            end = nxt.end
            self.i += 1
        return "".join(parts)

    def options(self, agent: str) -> list[tuple[str, str]]:
        """``key=value, ...]`` (after the ``[``)."""
        out: list[tuple[str, str]] = []
        while True:
            key = self.take("id", f"an option of agent '{agent}' (key=value)")
            self.expect("=")
            tok = self.peek()
            if tok is None or tok.kind == "sym":
                raise self.fail(f"expected the value of option '{key}', found {self.found()}")
            self.i += 1
            # a string's quotes go and its escaped quotes are unescaped (Jason's
            # Settings.getUserParameter): goals="g(\\"a\\")" is the goal g("a")
            out.append((key, tok.text[1:-1].replace('\\"', '"') if tok.kind == "str" else tok.text))
            if self.at("]"):
                self.i += 1
                return out
            self.expect(",")


def parse_mas2j(path: str | Path) -> MasDecl:
    """Read a ``.mas2j`` file; a :class:`Mas2jError` located ``file:line:column`` if it does not
    follow Jason's grammar."""
    p = Path(path)
    try:
        text = read_text(p)
    except (OSError, UnicodeDecodeError) as e:
        raise Mas2jError(f"{p}: cannot read the file: {e}") from None
    return _Parser(p, text).mas()


def source_urls(program: Program, given: str) -> dict[str, str]:
    """The names Jason gives the source files of an agent read from a project (for its
    ``code_src`` annotations), by the name agentbox read each under: ``SourcePath.fixPath``
    makes a URL of the file — ``file:`` and the name as written when that is a file
    (``./src/a.asl`` stays ``file:./src/a.asl``), else ``file:`` and where it was found in
    the source folders (without ``./``); so are included files named."""
    urls: dict[str, str] = {}
    todo = [program]
    while todo:
        p = todo.pop()
        if p.source not in urls and not p.source.startswith("<"):
            urls[p.source] = "file:" + p.source.replace("./", "")
        todo.extend(_included(p.items))
    if Path(given).is_file():
        urls[program.source] = "file:" + given
    return urls


def _included(items: tuple[object, ...]) -> list[Program]:
    out: list[Program] = []
    for item in items:
        if isinstance(item, Directive):
            if item.included is not None:
                out.append(item.included)
            if item.items is not None:
                out.extend(_included(item.items))
    return out


def option_literals(text: str | None, where: Path, agent: str, option: str) -> list[Struct]:
    """The literals of an agent's ``beliefs=`` or ``goals=`` option (none when absent); one
    that is not a list of literals is a :class:`Mas2jError` against the ``.mas2j`` file."""
    if not text:
        return []
    bad = f"{where}: agent {agent}: the {option} option {text!r}"
    try:
        t = parse_term(f"[{text}]", str(where))
    except AgentSpeakSyntaxError as e:
        raise Mas2jError(f"{bad}: {e.message}") from None
    items = t.items if isinstance(t, ListTerm) else ()
    out = [i for i in items if isinstance(i, Struct)]
    if len(out) != len(items):
        raise Mas2jError(f"{bad} is not a list of literals")
    return out
