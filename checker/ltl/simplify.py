"""Negation normal form and language-preserving rewriting of LTL formulas.

`nnf` pushes negations down to atoms and removes `->`, `<->` and `W`. `simplify` then applies
local rules bottom-up (constants, idempotence, `F F a = F a`, `X a U X b = X(a U b)`, ...) and a
syntactic implication test (after Somenzi and Bloem, CAV 2000) that drops conjuncts implied by
other conjuncts and disjuncts implying other disjuncts. Every rule is an equivalence, so the
simplified formula has exactly the models of the original one.
"""

from __future__ import annotations

from functools import lru_cache

from checker.ltl.syntax import (
    FALSE,
    TRUE,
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
    conj,
    disj,
)


def nnf(f: Formula, negate: bool = False) -> Formula:
    """`f` (or `!f` when `negate`) in negation normal form over `U R F G X & |` and literals."""
    if isinstance(f, Const):
        return Const(f.value != negate)
    if isinstance(f, Atom):
        return Not(f) if negate else f
    if isinstance(f, Not):
        return nnf(f.arg, not negate)
    if isinstance(f, And):
        parts = [nnf(a, negate) for a in f.args]
        return disj(*parts) if negate else conj(*parts)
    if isinstance(f, Or):
        parts = [nnf(a, negate) for a in f.args]
        return conj(*parts) if negate else disj(*parts)
    if isinstance(f, Implies):
        if negate:
            return conj(nnf(f.left), nnf(f.right, True))
        return disj(nnf(f.left, True), nnf(f.right))
    if isinstance(f, Iff):
        a, na = nnf(f.left), nnf(f.left, True)
        b, nb = nnf(f.right), nnf(f.right, True)
        if negate:
            return disj(conj(a, nb), conj(na, b))
        return disj(conj(a, b), conj(na, nb))
    if isinstance(f, Next):
        return Next(nnf(f.arg, negate))
    if isinstance(f, Finally):
        return Globally(nnf(f.arg, True)) if negate else Finally(nnf(f.arg))
    if isinstance(f, Globally):
        return Finally(nnf(f.arg, True)) if negate else Globally(nnf(f.arg))
    if isinstance(f, Until):
        if negate:
            return Release(nnf(f.left, True), nnf(f.right, True))
        return Until(nnf(f.left), nnf(f.right))
    if isinstance(f, Release):
        if negate:
            return Until(nnf(f.left, True), nnf(f.right, True))
        return Release(nnf(f.left), nnf(f.right))
    if isinstance(f, WeakUntil):
        # a W b = b R (a | b);  !(a W b) = !b U (!a & !b)
        if negate:
            nb = nnf(f.right, True)
            return Until(nb, conj(nnf(f.left, True), nb))
        b = nnf(f.right)
        return Release(b, disj(nnf(f.left), b))
    raise TypeError(f"not a formula: {f!r}")


def negate(f: Formula) -> Formula:
    """Negation normal form of `!f` for an `f` already in negation normal form."""
    return nnf(f, True)


@lru_cache(maxsize=65536)
def simplify(f: Formula) -> Formula:
    """An equivalent, usually smaller formula; the argument must be in negation normal form."""
    if isinstance(f, (Const, Atom, Not)):
        return f
    if isinstance(f, And):
        return make_and([simplify(a) for a in f.args])
    if isinstance(f, Or):
        return make_or([simplify(a) for a in f.args])
    if isinstance(f, Next):
        return make_next(simplify(f.arg))
    if isinstance(f, Finally):
        return make_finally(simplify(f.arg))
    if isinstance(f, Globally):
        return make_globally(simplify(f.arg))
    if isinstance(f, Until):
        return make_until(simplify(f.left), simplify(f.right))
    if isinstance(f, Release):
        return make_release(simplify(f.left), simplify(f.right))
    raise TypeError(f"simplify expects negation normal form, got {f!r}")


# Classes of formulas closed under shifting (Etessami and Holzmann 2000) -------------------------


@lru_cache(maxsize=65536)
def is_eventual(f: Formula) -> bool:
    """True when `f` is equivalent to `F f` (a "pure eventuality", e.g. `F a`, `G F a`)."""
    if isinstance(f, Finally):
        return True
    if isinstance(f, Const):
        return True
    if isinstance(f, (And, Or)):
        return all(is_eventual(a) for a in f.args)
    if isinstance(f, (Next, Globally)):
        return is_eventual(f.arg)
    if isinstance(f, Until):
        return is_eventual(f.right)
    if isinstance(f, Release):
        return is_eventual(f.left) and is_eventual(f.right)
    return False


@lru_cache(maxsize=65536)
def is_universal(f: Formula) -> bool:
    """True when `f` is equivalent to `G f` (a "pure universality", e.g. `G a`, `F G a`)."""
    if isinstance(f, Globally):
        return True
    if isinstance(f, Const):
        return True
    if isinstance(f, (And, Or)):
        return all(is_universal(a) for a in f.args)
    if isinstance(f, (Next, Finally)):
        return is_universal(f.arg)
    if isinstance(f, Release):
        return is_universal(f.right)
    if isinstance(f, Until):
        return is_universal(f.left) and is_universal(f.right)
    return False


# Smart constructors: each returns an equivalent formula with the local rules applied ------------


def make_next(a: Formula) -> Formula:
    if isinstance(a, Const):
        return a
    if is_eventual(a) and is_universal(a):
        return a
    return Next(a)


def make_finally(a: Formula) -> Formula:
    if is_eventual(a):  # includes constants, F F b and F G F b
        return a
    if isinstance(a, Until):  # F(b U c) = F c
        return make_finally(a.right)
    if isinstance(a, Next):  # F X b = X F b
        return make_next(make_finally(a.arg))
    if isinstance(a, Or) and any(isinstance(x, Finally) for x in a.args):
        # F(b | F c) = F(b | c)
        return make_finally(make_or([x.arg if isinstance(x, Finally) else x for x in a.args]))
    return Finally(a)


def make_globally(a: Formula) -> Formula:
    if is_universal(a):  # includes constants, G G b and G F G b
        return a
    if isinstance(a, Release):  # G(b R c) = G c
        return make_globally(a.right)
    if isinstance(a, Next):  # G X b = X G b
        return make_next(make_globally(a.arg))
    if isinstance(a, And) and any(isinstance(x, Globally) for x in a.args):
        # G(b & G c) = G(b & c)
        return make_globally(make_and([x.arg if isinstance(x, Globally) else x for x in a.args]))
    return Globally(a)


def make_until(a: Formula, b: Formula) -> Formula:
    if isinstance(b, Const):  # a U true = true, a U false = false
        return b
    if a == TRUE:
        return make_finally(b)
    if a == FALSE or implies(a, b) or is_eventual(b):  # then a U b = b
        return b
    if isinstance(a, Next) and isinstance(b, Next):
        return make_next(make_until(a.arg, b.arg))
    if isinstance(b, Until) and b.left == a:  # a U (a U c) = a U c
        return b
    if isinstance(a, Until) and a.right == b:  # (c U b) U b = c U b
        return a
    return Until(a, b)


def make_release(a: Formula, b: Formula) -> Formula:
    if isinstance(b, Const):  # a R true = true, a R false = false
        return b
    if a == FALSE:
        return make_globally(b)
    if a == TRUE or implies(b, a) or is_universal(b):  # then a R b = b
        return b
    if isinstance(a, Next) and isinstance(b, Next):
        return make_next(make_release(a.arg, b.arg))
    if isinstance(b, Release) and b.left == a:  # a R (a R c) = a R c
        return b
    if isinstance(a, Release) and a.right == b:  # (c R b) R b = c R b
        return a
    return Release(a, b)


def make_and(parts: list[Formula]) -> Formula:
    flat = _flatten(And, parts)
    if FALSE in flat:
        return FALSE
    flat.discard(TRUE)
    nexts = [p for p in flat if isinstance(p, Next)]
    if len(nexts) > 1:  # X a & X b = X(a & b)
        flat.difference_update(nexts)
        flat.add(make_next(make_and([p.arg for p in nexts])))
    items = sorted(flat, key=_order)
    kept: list[Formula] = []
    for i, p in enumerate(items):
        np = negate(p)
        for j, q in enumerate(items):
            if i == j:
                continue
            if implies(q, np):
                return FALSE
            # drop p when another conjunct implies it (ties broken by position)
            if implies(q, p) and (j < i or not implies(p, q)):
                break
        else:
            kept.append(p)
    return conj(*kept)


def make_or(parts: list[Formula]) -> Formula:
    flat = _flatten(Or, parts)
    if TRUE in flat:
        return TRUE
    flat.discard(FALSE)
    nexts = [p for p in flat if isinstance(p, Next)]
    if len(nexts) > 1:  # X a | X b = X(a | b)
        flat.difference_update(nexts)
        flat.add(make_next(make_or([p.arg for p in nexts])))
    items = sorted(flat, key=_order)
    kept: list[Formula] = []
    for i, p in enumerate(items):
        np = negate(p)
        for j, q in enumerate(items):
            if i == j:
                continue
            if implies(np, q):
                return TRUE
            # drop p when it implies another disjunct (ties broken by position)
            if implies(p, q) and (j < i or not implies(q, p)):
                break
        else:
            kept.append(p)
    return disj(*kept)


def _flatten(kind: type[And] | type[Or], parts: list[Formula]) -> set[Formula]:
    flat: set[Formula] = set()
    for p in parts:
        if isinstance(p, kind):
            flat.update(p.args)
        else:
            flat.add(p)
    return flat


def _order(f: Formula) -> str:
    return str(f)


# Syntactic implication ----------------------------------------------------------------------


@lru_cache(maxsize=262144)
def implies(f: Formula, g: Formula) -> bool:
    """Sound (incomplete) test that every model of `f` is a model of `g`; both in NNF."""
    if f in (g, FALSE) or g == TRUE:
        return True
    if isinstance(g, And):
        return all(implies(f, x) for x in g.args)
    if isinstance(f, Or):
        return all(implies(x, g) for x in f.args)
    if isinstance(g, Or) and any(implies(f, x) for x in g.args):
        return True
    if isinstance(f, And) and any(implies(x, g) for x in f.args):
        return True
    # what f's temporal operator guarantees now
    if isinstance(f, (Globally, Release)) and implies(
        f.right if isinstance(f, Release) else f.arg, g
    ):
        return True  # a R b implies b; G b implies b
    if isinstance(f, Until) and implies(f.left, g) and implies(f.right, g):
        return True
    # what g's temporal operator needs
    if isinstance(g, Finally):
        if implies(f, g.arg):
            return True
        if isinstance(f, Finally) and implies(f.arg, g.arg):
            return True
        if isinstance(f, Until) and implies(f.right, g.arg):
            return True
    if isinstance(g, Until):
        if implies(f, g.right):
            return True
        if isinstance(f, Until) and implies(f.left, g.left) and implies(f.right, g.right):
            return True
    if isinstance(g, Globally):
        if isinstance(f, Globally) and implies(f.arg, g.arg):
            return True
        if is_universal(f) and implies(f, g.arg):
            return True
    if isinstance(g, Release):
        if implies(f, g.left) and implies(f, g.right):
            return True
        if isinstance(f, Release) and implies(f.left, g.left) and implies(f.right, g.right):
            return True
        if isinstance(f, Globally) and implies(f.arg, g.right):
            return True
    if isinstance(g, Next):
        if isinstance(f, Next) and implies(f.arg, g.arg):
            return True
        if isinstance(f, Globally) and implies(f, g.arg):
            return True
    if isinstance(f, Next) and is_eventual(g) and implies(f.arg, g):
        return True  # X a implies X g implies F g = g
    return isinstance(f, Finally) and is_eventual(g) and implies(f.arg, g)
