"""Located errors for AgentSpeak source text."""

from __future__ import annotations

__all__ = ["AgentSpeakSyntaxError"]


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
        if self.line <= 0:
            return self.file
        return f"{self.file}:{self.line}:{self.column}"

    def __str__(self) -> str:
        head = f"{self.location}: {self.message}"
        if self.source_line is None:
            return head
        line = self.source_line.expandtabs(1).rstrip("\r\n")
        caret = " " * max(self.column - 1, 0) + "^"
        return f"{head}\n    {line}\n    {caret}"
