"""SAVI ROS BDI's text formats, read and written (github NMAI-lab/savi_ros_bdi).

- ``perceptions``: one ``std_msgs/String`` is the whole current snapshot, the literals written
  one after another (``position(1,2)battery(50)``; SAVI drops spaces, so ``a(1) b(2)`` and
  ``a(1),b(2)`` read the same). We write them separated by a space.
- ``actions``: one action per message, the action term as text (``move(up)``).
- ``inbox``/``outbox``: a message as Jason's ``Message.toString`` writes it and
  ``Message.parseMsg`` reads it: ``<id,sender,performative,receiver,content>``, the id
  optionally followed by ``->`` and the id it replies to.

Reading never raises: what does not parse is reported to a :class:`Problems` (counted, and
logged once per kind) and skipped.
"""

from __future__ import annotations

import threading
from collections import Counter
from collections.abc import Callable, Iterable

from agentbox.lang.ast import Struct, Term
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_literal, parse_term
from agentbox.lang.printer import format_term
from agentbox.semantics.messages import PERFORMATIVES
from agentbox.semantics.state import Message

__all__ = [
    "BROADCAST",
    "Problems",
    "format_action",
    "format_message",
    "format_perceptions",
    "parse_action",
    "parse_message",
    "parse_perceptions",
    "split_literals",
]

#: the receiver SAVI uses for a message to every agent (as does ``*`` here)
BROADCAST = "BROADCAST"


class Problems:
    """Malformed input, counted per kind; the first of each kind is logged (thread-safe)."""

    def __init__(self, log: Callable[[str], None] | None = None) -> None:
        self.counts: Counter[str] = Counter()
        self.log = log
        self._lock = threading.Lock()

    def report(self, kind: str, detail: str, *, every: bool = False) -> None:
        """Count one malformed message of ``kind``; log it when it is the first of its kind,
        or with ``every`` (the caller reports each case once already, as a topic's type)."""
        with self._lock:
            self.counts[kind] += 1
            first = self.counts[kind] == 1
        if (first or every) and self.log is not None:
            more = "" if every else " (further ones are counted)"
            self.log(f"skipped a malformed message ({kind}): {detail}{more}")

    @property
    def total(self) -> int:
        return sum(self.counts.values())


def split_literals(text: str) -> list[str]:
    """The literals of a SAVI snapshot, as text: each ends where its brackets close; spaces,
    commas and semicolons between literals separate them (and bare atoms)."""
    pieces: list[str] = []
    current: list[str] = []
    depth = 0
    quote: str | None = None
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if quote is not None:
            current.append(c)
            if c == "\\" and i + 1 < n:
                current.append(text[i + 1])
                i += 1
            elif c == quote:
                quote = None
        elif c in "\"'":
            quote = c
            current.append(c)
        elif c in "([{":
            depth += 1
            current.append(c)
        elif c in ")]}":
            depth -= 1
            current.append(c)
            if depth == 0 and c in ")]" and not _continues(text, i + 1):
                pieces.append("".join(current).strip())
                current = []
        elif depth == 0 and (c.isspace() or c in ",;"):
            if "".join(current).strip():
                pieces.append("".join(current).strip())
            current = []
        else:
            current.append(c)
        i += 1
    rest = "".join(current).strip()
    if rest:
        pieces.append(rest)
    return [p for p in pieces if p]


def _continues(text: str, i: int) -> bool:
    """Whether the literal closed before ``i`` goes on with annotations (``a(1)[x]``)."""
    while i < len(text) and text[i] == " ":
        i += 1
    return i < len(text) and text[i] == "["


def parse_perceptions(text: str, problems: Problems | None = None) -> list[Struct]:
    """The ground literals of a snapshot; the others are reported and skipped."""
    out: list[Struct] = []
    for piece in split_literals(text):
        try:
            lit = parse_literal(piece, "<perceptions>")
        except AgentSpeakSyntaxError:
            lit = None
        if not isinstance(lit, Struct) or not lit.ground:
            if problems is not None:
                problems.report("percept", repr(piece))
            continue
        out.append(lit)
    return out


def format_perceptions(percepts: Iterable[Struct]) -> str:
    """A snapshot as SAVI reads it."""
    return " ".join(format_term(p) for p in percepts)


def format_action(action: Struct) -> str:
    return format_term(action)


def parse_action(text: str, problems: Problems | None = None) -> Struct | None:
    """An action message's term (None, reported, when it is not a ground literal)."""
    try:
        lit = parse_literal(text.strip(), "<action>")
    except AgentSpeakSyntaxError:
        lit = None
    if not isinstance(lit, Struct) or not lit.ground:
        if problems is not None:
            problems.report("action", repr(text))
        return None
    return lit


def format_message(m: Message) -> str:
    """``<id[->reply],sender,performative,receiver,content>`` (Jason's Message.toString)."""
    mid = m.msg_id + (f"->{m.in_reply_to}" if m.in_reply_to else "")
    return f"<{mid},{m.sender},{m.ilf},{m.receiver},{format_term(m.content)}>"


def parse_message(text: str, problems: Problems | None = None) -> Message | None:
    """A SAVI message (None, reported, when it is malformed or its performative unknown)."""
    s = text.strip()
    parts = s[1:-1].split(",", 4) if s.startswith("<") and s.endswith(">") else []
    if len(parts) != 5 or not all(p.strip() for p in parts):
        if problems is not None:
            problems.report("message", repr(text))
        return None
    mid, sender, ilf, receiver, content_text = (p.strip() for p in parts)
    if ilf not in PERFORMATIVES:
        if problems is not None:
            problems.report("performative", repr(ilf))
        return None
    reply: str | None = None
    if "->" in mid:
        mid, _, reply = mid.partition("->")
    content: Term
    try:
        content = parse_term(content_text, "<message>")
    except AgentSpeakSyntaxError:
        if problems is not None:
            problems.report("message content", repr(content_text))
        return None
    return Message(sender, receiver, ilf, content, mid, reply or None)
