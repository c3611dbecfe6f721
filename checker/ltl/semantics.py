"""Reference semantics of LTL on lasso words, straight from the definitions.

A lasso `prefix (cycle)^ω` has finitely many distinct suffixes, so each subformula's truth can
be tabulated per position with fixpoints (least for `U`, greatest for `R`). Used to test the
translation and to validate counterexamples; it is not on any hot path.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from checker.ltl.syntax import (
    And,
    Atom,
    Const,
    Finally,
    Formula,
    Globally,
    Iff,
    Implies,
    Next,
    Not,
    Or,
    Release,
    Until,
    WeakUntil,
)


def holds_on_lasso(
    formula: Formula, prefix: Sequence[Iterable[str]], cycle: Sequence[Iterable[str]]
) -> bool:
    """Whether the lasso word `prefix (cycle)^ω` satisfies `formula` at its first position."""
    if not cycle:
        raise ValueError("the cycle of a lasso word must not be empty")
    word = [frozenset(x) for x in list(prefix) + list(cycle)]
    return _Evaluator(word, len(prefix)).truth(formula)[0]


class _Evaluator:
    def __init__(self, word: list[frozenset[str]], loop: int) -> None:
        self.word = word
        self.n = len(word)
        self.nxt = [i + 1 if i + 1 < self.n else loop for i in range(self.n)]
        self.memo: dict[Formula, list[bool]] = {}

    def truth(self, f: Formula) -> list[bool]:
        got = self.memo.get(f)
        if got is None:
            got = self._compute(f)
            self.memo[f] = got
        return got

    def _compute(self, f: Formula) -> list[bool]:
        n, nxt = self.n, self.nxt
        if isinstance(f, Const):
            return [f.value] * n
        if isinstance(f, Atom):
            return [f.name in v for v in self.word]
        if isinstance(f, Not):
            return [not x for x in self.truth(f.arg)]
        if isinstance(f, And):
            cols = [self.truth(a) for a in f.args]
            return [all(c[i] for c in cols) for i in range(n)]
        if isinstance(f, Or):
            cols = [self.truth(a) for a in f.args]
            return [any(c[i] for c in cols) for i in range(n)]
        if isinstance(f, Implies):
            a, b = self.truth(f.left), self.truth(f.right)
            return [(not a[i]) or b[i] for i in range(n)]
        if isinstance(f, Iff):
            a, b = self.truth(f.left), self.truth(f.right)
            return [a[i] == b[i] for i in range(n)]
        if isinstance(f, Next):
            a = self.truth(f.arg)
            return [a[nxt[i]] for i in range(n)]
        if isinstance(f, Finally):
            return self._until([True] * n, self.truth(f.arg))
        if isinstance(f, Globally):
            return self._release([False] * n, self.truth(f.arg))
        if isinstance(f, Until):
            return self._until(self.truth(f.left), self.truth(f.right))
        if isinstance(f, Release):
            return self._release(self.truth(f.left), self.truth(f.right))
        if isinstance(f, WeakUntil):
            a, b = self.truth(f.left), self.truth(f.right)
            return self._release(b, [a[i] or b[i] for i in range(n)])
        raise TypeError(f"not a formula: {f!r}")

    def _until(self, a: list[bool], b: list[bool]) -> list[bool]:
        val = list(b)
        changed = True
        while changed:
            changed = False
            for i in range(self.n):
                if not val[i] and a[i] and val[self.nxt[i]]:
                    val[i] = True
                    changed = True
        return val

    def _release(self, a: list[bool], b: list[bool]) -> list[bool]:
        val = list(b)
        changed = True
        while changed:
            changed = False
            for i in range(self.n):
                if val[i] and not a[i] and not val[self.nxt[i]]:
                    val[i] = False
                    changed = True
        return val
