"""The error every front end reports as a user's mistake (the CLI: one line, exit status 2)."""

from __future__ import annotations

__all__ = ["BadInput"]


class BadInput(Exception):
    """A user's mistake: a missing file, a bad option, a target that cannot be used."""
