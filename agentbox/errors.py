"""The error every front end reports as a user's mistake (the CLI: one line, exit status 2)."""

from __future__ import annotations

__all__ = ["BadInput", "UserCodeFailed"]


class BadInput(Exception):
    """A user's mistake: a missing file, a bad option, a target that cannot be used."""


class UserCodeFailed(Exception):
    """The user's own Python code (a model's checking face) raised: reported in one line naming
    the function and the exception, as ``agentbox run`` reports a failing environment (exit 1)."""

    def __init__(self, where: str, error: BaseException) -> None:
        super().__init__(f"the model failed in {where}: {type(error).__name__}: {error}")
