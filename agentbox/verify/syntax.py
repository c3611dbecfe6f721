"""Reading the text of property formulas: strings, matching parentheses and the top-level
arguments of an atom or a pattern (``name(a, f(b, c))``). One scanner serves the property
parser (patterns) and the atoms (their arguments)."""

from __future__ import annotations

__all__ = ["matching", "split_args", "split_call", "string_end"]


def string_end(text: str, i: int) -> int:
    """The index just after the double-quoted string that starts at ``text[i]`` (``\\`` escapes
    the next character)."""
    j = i + 1
    while j < len(text):
        if text[j] == "\\":
            j += 2
            continue
        if text[j] == '"':
            return j + 1
        j += 1
    raise ValueError("a string is not closed")


def matching(text: str, open_at: int) -> int:
    """The index of the parenthesis that closes the one at ``text[open_at]``."""
    depth = 0
    j = open_at
    while j < len(text):
        ch = text[j]
        if ch == '"':
            j = string_end(text, j)
            continue
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return j
        j += 1
    raise ValueError(f"the parenthesis at column {open_at + 1} is not closed")


def split_args(text: str) -> list[str]:
    """The comma-separated arguments of ``text`` at the top level (outside brackets and
    strings), stripped; none for a blank text."""
    if not text.strip():
        return []
    args: list[str] = []
    depth = 0
    current = ""
    j = 0
    while j < len(text):
        ch = text[j]
        if ch == '"':
            k = string_end(text, j)
            current += text[j:k]
            j = k
            continue
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            args.append(current.strip())
            current = ""
        else:
            current += ch
        j += 1
    args.append(current.strip())
    return args


def split_call(text: str) -> tuple[str, list[str]]:
    """``name(a, f(b, c))`` into ``name`` and its top-level argument texts (``name``: none).
    Raises ValueError when the text is not a name with arguments in parentheses."""
    text = text.strip()
    if "(" not in text:
        return text, []
    name, _, rest = text.partition("(")
    if not text.endswith(")") or matching(text, len(name)) != len(text) - 1:
        raise ValueError("an atom is a name, optionally with arguments in parentheses")
    return name.strip(), split_args(rest[:-1])
