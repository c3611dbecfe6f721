"""Reading the user's text files (programs, ``.mas2j``, ``.props``, traces) with a size bound.

A path such as ``/dev/zero`` or a huge file would otherwise be read until memory runs out; past
:data:`MAX_FILE_BYTES` the reading stops with an ``OSError`` whose ``strerror`` says why, which
every caller already reports as "cannot read the file" (exit 2).
"""

from __future__ import annotations

import errno
from pathlib import Path

__all__ = ["MAX_FILE_BYTES", "read_text"]

MAX_FILE_BYTES = 64 * 1024 * 1024


def read_text(path: str | Path, limit: int = MAX_FILE_BYTES) -> str:
    """The UTF-8 text of ``path``; ``OSError`` if it cannot be read or is over ``limit`` bytes,
    ``UnicodeDecodeError`` if it is not UTF-8 text."""
    with open(path, "rb") as f:
        data = f.read(limit + 1)
    if len(data) > limit:
        raise OSError(errno.EFBIG, f"it is larger than {limit // (1024 * 1024)} MB", str(path))
    return data.decode("utf-8")
