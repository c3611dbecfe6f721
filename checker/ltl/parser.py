"""Recursive-descent parser for LTL text, accepting both this package's and SPIN's spellings.

Precedence, loosest first: `<->`, `->` (both right-associative), `|`, `&`, the binary temporal
operators `U R W V` (right-associative), then the prefix operators `! G F X [] <>`.
"""

from __future__ import annotations

from dataclasses import dataclass

from checker.ltl.syntax import (
    FALSE,
    TRUE,
    Atom,
    Finally,
    Formula,
    Globally,
    Iff,
    Implies,
    Next,
    Not,
    Release,
    Until,
    WeakUntil,
    conj,
    disj,
)


class LTLSyntaxError(ValueError):
    """A formula that cannot be parsed; `column` is 1-based and `str()` shows a caret under it."""

    def __init__(self, message: str, text: str, column: int) -> None:
        self.message = message
        self.text = text
        self.column = column
        super().__init__(f"LTL syntax error at column {column}: {message}")

    def caret(self) -> str:
        """The formula on one line and a caret under the offending column on the next."""
        line = self.text.replace("\n", " ").replace("\t", " ")
        return f"  {line}\n  {' ' * (self.column - 1)}^"

    def __str__(self) -> str:
        return f"{self.args[0]}\n{self.caret()}"


@dataclass(frozen=True, slots=True)
class Token:
    kind: str  # an operator symbol, "(", ")", "atom", "const" or "end"
    text: str  # the operator's canonical symbol, the atom's name, or "true"/"false"
    column: int  # 1-based column of the token's first character


# Source spellings mapped to canonical operator symbols; longest spellings are tried first.
_SYMBOLS: tuple[tuple[str, str], ...] = (
    ("<->", "<->"),
    ("->", "->"),
    ("&&", "&"),
    ("||", "|"),
    ("/\\", "&"),
    ("\\/", "|"),
    ("[]", "G"),
    ("<>", "F"),
    ("&", "&"),
    ("|", "|"),
    ("!", "!"),
    ("~", "!"),
    ("(", "("),
    (")", ")"),
)
_LETTER_OPERATORS = {"G": "G", "F": "F", "X": "X", "U": "U", "R": "R", "W": "W", "V": "R"}
_IDENT_START = "abcdefghijklmnopqrstuvwxyz_"
_IDENT_CHARS = _IDENT_START + "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789."


def tokenize(text: str) -> list[Token]:
    """Split `text` into tokens; raises LTLSyntaxError on a character no token starts with."""
    tokens: list[Token] = []
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
            continue
        col = i + 1
        if c in _LETTER_OPERATORS:
            tokens.append(Token(_LETTER_OPERATORS[c], c, col))
            i += 1
            continue
        if c in _IDENT_START:
            j = i + 1
            while j < n and text[j] in _IDENT_CHARS:
                j += 1
            word = text[i:j]
            if j < n and text[j] == "(":
                end, inner = _balanced(text, j)
                tokens.append(Token("atom", word + inner, col))
                i = end
                continue
            if word in ("true", "false"):
                tokens.append(Token("const", word, col))
            else:
                tokens.append(Token("atom", word, col))
            i = j
            continue
        if c == '"':
            end, name = _quoted(text, i)
            tokens.append(Token("atom", name, col))
            i = end
            continue
        for spelling, symbol in _SYMBOLS:
            if text.startswith(spelling, i):
                tokens.append(Token(symbol, spelling, col))
                i += len(spelling)
                break
        else:
            hint = ""
            if c.isupper():
                hint = " (atoms start with a lower-case letter or '_'; quote others)"
            raise LTLSyntaxError(f"unexpected character {c!r}{hint}", text, col)
    tokens.append(Token("end", "", n + 1))
    return tokens


def _balanced(text: str, start: int) -> tuple[int, str]:
    """Scan the parenthesised text opening at `start`; return the end index and its name form."""
    depth = 0
    out: list[str] = []
    i = start
    n = len(text)
    while i < n:
        c = text[i]
        if c == '"':
            end, _ = _quoted(text, i)
            out.append(text[i:end])
            i = end
            continue
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        if not c.isspace():
            out.append(c)
        i += 1
        if depth == 0:
            return i, "".join(out)
    raise LTLSyntaxError("unbalanced '(' in atom", text, start + 1)


def _quoted(text: str, start: int) -> tuple[int, str]:
    """Scan a double-quoted string at `start` (backslash escapes); return end index and content."""
    out: list[str] = []
    i = start + 1
    n = len(text)
    while i < n:
        c = text[i]
        if c == "\\" and i + 1 < n:
            out.append(text[i + 1])
            i += 2
            continue
        if c == '"':
            return i + 1, "".join(out)
        out.append(c)
        i += 1
    raise LTLSyntaxError("unterminated string", text, start + 1)


def parse(text: str) -> Formula:
    """Parse LTL `text` into a formula tree."""
    parser = _Parser(text, tokenize(text))
    try:
        f = parser.iff()
    except RecursionError:
        raise LTLSyntaxError("formula is nested too deeply", text, 1) from None
    tok = parser.peek()
    if tok.kind != "end":
        if tok.kind in ("atom", "const", "(") or tok.kind in "!GFX":
            msg = f"expected an operator before {_describe(tok)}"
        else:
            msg = f"unexpected {_describe(tok)}"
        raise LTLSyntaxError(msg, text, tok.column)
    return f


def _describe(tok: Token) -> str:
    if tok.kind == "end":
        return "end of formula"
    if tok.kind == "atom":
        return f"atom {tok.text!r}"
    return repr(tok.text)


class _Parser:
    def __init__(self, text: str, tokens: list[Token]) -> None:
        self.text = text
        self.tokens = tokens
        self.pos = 0

    def peek(self) -> Token:
        return self.tokens[self.pos]

    def take(self) -> Token:
        tok = self.tokens[self.pos]
        self.pos += 1
        return tok

    def iff(self) -> Formula:
        left = self.implies()
        if self.peek().kind == "<->":
            self.take()
            return Iff(left, self.iff())
        return left

    def implies(self) -> Formula:
        left = self.disjunction()
        if self.peek().kind == "->":
            self.take()
            return Implies(left, self.implies())
        return left

    def disjunction(self) -> Formula:
        parts = [self.conjunction()]
        while self.peek().kind == "|":
            self.take()
            parts.append(self.conjunction())
        return parts[0] if len(parts) == 1 else disj(*parts)

    def conjunction(self) -> Formula:
        parts = [self.temporal()]
        while self.peek().kind == "&":
            self.take()
            parts.append(self.temporal())
        return parts[0] if len(parts) == 1 else conj(*parts)

    def temporal(self) -> Formula:
        left = self.unary()
        kind = self.peek().kind
        if kind in ("U", "R", "W"):
            self.take()
            right = self.temporal()
            if kind == "U":
                return Until(left, right)
            if kind == "R":
                return Release(left, right)
            return WeakUntil(left, right)
        return left

    def unary(self) -> Formula:
        tok = self.peek()
        if tok.kind == "!":
            self.take()
            return Not(self.unary())
        if tok.kind == "G":
            self.take()
            return Globally(self.unary())
        if tok.kind == "F":
            self.take()
            return Finally(self.unary())
        if tok.kind == "X":
            self.take()
            return Next(self.unary())
        return self.primary()

    def primary(self) -> Formula:
        tok = self.take()
        if tok.kind == "atom":
            return Atom(tok.text)
        if tok.kind == "const":
            return TRUE if tok.text == "true" else FALSE
        if tok.kind == "(":
            inner = self.iff()
            close = self.peek()
            if close.kind != ")":
                raise LTLSyntaxError(
                    f"expected ')' to close the '(' at column {tok.column}, found {_describe(close)}",
                    self.text,
                    close.column,
                )
            self.take()
            return inner
        if tok.kind == "end":
            raise LTLSyntaxError("expected a formula, found end of formula", self.text, tok.column)
        raise LTLSyntaxError(f"expected a formula, found {_describe(tok)}", self.text, tok.column)
