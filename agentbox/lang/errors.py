"""Located errors for AgentSpeak source text."""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["AgentSpeakSyntaxError", "display_path"]

_LIBRARY_ROOT = Path(__file__).resolve().parent.parent.parent


def display_path(file: str) -> str:
    """A source file's name as a user reads it: relative to the working directory when the
    file is below it, ``agentbox/box/...`` for the framework's own files, else as given."""
    if file.startswith("<"):
        return file
    path = Path(file)
    if not path.is_absolute():
        return file
    for root in (Path(os.getcwd()), _LIBRARY_ROOT):
        try:
            return str(path.relative_to(root))
        except ValueError:
            continue
    return file


class AgentSpeakSyntaxError(Exception):
    """A problem in program text, located at ``file:line:column``.

    ``str(error)`` is the message a user sees: the location, what is wrong in words, then the
    source line with a caret under the column.
    """

    def __init__(
        self, message: str, file: str, line: int, column: int, source_line: str | None = None
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.source_line = source_line

    @property
    def location(self) -> str:
        """``file:line:column``, or just ``file`` for a problem with the file as a whole."""
        file = display_path(self.file)
        if self.line <= 0:
            return file
        return f"{file}:{self.line}:{self.column}"

    def __str__(self) -> str:
        head = f"{self.location}: {self.message}"
        if self.source_line is None:
            return head
        line = self.source_line.expandtabs(1).rstrip("\r\n")
        caret = " " * max(self.column - 1, 0) + "^"
        return f"{head}\n    {line}\n    {caret}"
