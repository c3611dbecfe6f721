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
directives are accepted and ignored; an agent class or architecture written in Java cannot be
used and is reported.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["AgentDecl", "MasDecl", "Mas2jError", "parse_mas2j"]


class Mas2jError(Exception):
    """A ``.mas2j`` file that cannot be read, located ``file:line``."""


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

    def source_file(self, agent: AgentDecl) -> Path:
        """Where the agent's program is: its file (``name.asl`` by default), looked up in the
        project's folder and its ``aslSourcePath`` folders."""
        name = agent.source or f"{agent.name}.asl"
        if not name.endswith(".asl"):
            name += ".asl"
        base = self.path.parent
        for folder in (*self.source_paths, "."):
            candidate = base / folder / name
            if candidate.is_file():
                return candidate
        return base / name


_TOKEN = re.compile(
    r"""\s+|//[^\n]*|/\*.*?\*/|(?P<str>"(?:[^"\\]|\\.)*")|(?P<num>\d+)|(?P<id>[A-Za-z_$][\w.$-]*)|(?P<sym>[{}\[\]();:#=,.<>/])""",
    re.S,
)


def _tokens(text: str, path: str) -> list[tuple[str, str, int]]:
    out: list[tuple[str, str, int]] = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            line = text.count("\n", 0, pos) + 1
            raise Mas2jError(f"{path}:{line}: unexpected character {text[pos]!r}")
        kind = m.lastgroup
        if kind is not None:
            out.append((kind, m.group(kind), text.count("\n", 0, m.start()) + 1))
        pos = m.end()
    return out


_SECTIONS = ("infrastructure", "environment", "executionControl", "agents", "aslSourcePath", "classpath", "directives")
_JAVA = ("agentClass", "agentArchClass", "beliefBaseClass", "controllerClass")


def parse_mas2j(path: str | Path) -> MasDecl:
    """Read a ``.mas2j`` file."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise Mas2jError(f"{p}: cannot read the file: {e}") from None
    toks = _tokens(text, str(p))
    i = 0

    def fail(message: str) -> Mas2jError:
        line = toks[i][2] if i < len(toks) else (toks[-1][2] if toks else 1)
        return Mas2jError(f"{p}:{line}: {message}")

    def expect(value: str) -> None:
        nonlocal i
        if i >= len(toks) or toks[i][1] != value:
            raise fail(f"expected '{value}'")
        i += 1

    if not toks or toks[0][1] != "MAS":
        raise fail("a .mas2j file starts with 'MAS name {'")
    i = 1
    if i >= len(toks) or toks[i][0] != "id":
        raise fail("expected the name of the MAS after 'MAS'")
    mas_name = toks[i][1]
    i += 1
    expect("{")
    agents: list[AgentDecl] = []
    env: str | None = None
    env_args: list[str] = []
    paths: list[str] = []
    while i < len(toks) and toks[i][1] != "}":
        kind, word, _ = toks[i]
        if kind != "id" or word not in _SECTIONS or i + 1 >= len(toks) or toks[i + 1][1] != ":":
            raise fail(f"expected a section (one of {', '.join(_SECTIONS)}), found '{word}'")
        i += 2
        if word == "agents":
            while i < len(toks) and not (toks[i][0] == "id" and toks[i][1] in _SECTIONS and i + 1 < len(toks) and toks[i + 1][1] == ":") and toks[i][1] != "}":
                decl, i = _agent(toks, i, fail)
                agents.append(decl)
        elif word == "environment":
            if i >= len(toks) or toks[i][0] != "id":
                raise fail("expected the environment's class")
            env = toks[i][1]
            i += 1
            if i < len(toks) and toks[i][1] == "(":
                i += 1
                while i < len(toks) and toks[i][1] != ")":
                    if toks[i][1] != ",":
                        env_args.append(toks[i][1].strip('"'))
                    i += 1
                expect(")")
            i = _skip_location(toks, i)
        elif word == "aslSourcePath":
            while i < len(toks) and toks[i][0] == "str":
                paths.append(toks[i][1][1:-1])
                i += 1
                if i < len(toks) and toks[i][1] == ";":
                    i += 1
        else:  # infrastructure, executionControl, classpath, directives: skip to the next section
            while i < len(toks) and toks[i][1] != "}" and not (
                toks[i][0] == "id" and toks[i][1] in _SECTIONS and i + 1 < len(toks) and toks[i + 1][1] == ":"
            ):
                if toks[i][1] == "(":
                    depth = 0
                    while i < len(toks):
                        depth += toks[i][1] == "("
                        depth -= toks[i][1] == ")"
                        i += 1
                        if depth == 0:
                            break
                    continue
                i += 1
    expect("}")
    if not agents:
        raise Mas2jError(f"{p}: the MAS declares no agents")
    return MasDecl(mas_name, p, tuple(agents), env, tuple(env_args), tuple(paths))


def _skip_location(toks: list[tuple[str, str, int]], i: int) -> int:
    if i < len(toks) and toks[i][1] == "at":
        i += 1
        if i < len(toks) and toks[i][0] == "str":
            i += 1
    return i


def _agent(toks: list[tuple[str, str, int]], i: int, fail: object) -> tuple[AgentDecl, int]:
    kind, name, _ = toks[i]
    if kind != "id":
        raise fail(f"expected an agent name, found '{name}'")  # type: ignore[operator]
    i += 1
    source: str | None = None
    count = 1
    options: list[tuple[str, str]] = []
    java: list[tuple[str, str]] = []
    while i < len(toks) and toks[i][1] != ";":
        kind, word, _ = toks[i]
        if kind == "id" and word in _JAVA:
            java.append((word, toks[i + 1][1] if i + 1 < len(toks) else ""))
            i += 2
            if i < len(toks) and toks[i][1] == "(":
                while i < len(toks) and toks[i][1] != ")":
                    i += 1
                i += 1
        elif word == "[":
            i += 1
            while i < len(toks) and toks[i][1] != "]":
                key = toks[i][1]
                if i + 2 < len(toks) and toks[i + 1][1] == "=":
                    value = toks[i + 2][1]
                    options.append((key, value[1:-1] if value.startswith('"') else value))
                    i += 3
                else:
                    i += 1
                if i < len(toks) and toks[i][1] == ",":
                    i += 1
            i += 1
        elif word == "#":
            if i + 1 >= len(toks) or toks[i + 1][0] != "num":
                raise fail("expected a number after '#'")  # type: ignore[operator]
            count = int(toks[i + 1][1])
            i += 2
        elif word == "at":
            i = _skip_location(toks, i)
        elif kind == "id" and source is None:
            source = word
            i += 1
        elif kind == "str" and source is None:
            source = word[1:-1]
            i += 1
        else:
            i += 1
    if i < len(toks) and toks[i][1] == ";":
        i += 1
    return AgentDecl(name, source, count, tuple(options), tuple(java)), i
