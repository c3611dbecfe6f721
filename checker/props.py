"""Turning property text into what the searches need: predicates and automata inputs.

Propositional formulas compile to one Python lambda over the system's atom evaluators, so an
invariant costs a single call per state. `invariant_of` recognises LTL formulas of the form
`G p` (and conjunctions of them) with `p` propositional, which the breadth-first invariant
search decides with shortest counterexamples.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from checker.ltl.parser import parse
from checker.ltl.simplify import nnf, simplify
from checker.ltl.syntax import (
    And,
    Atom,
    Const,
    Formula,
    Globally,
    Iff,
    Implies,
    Not,
    Or,
    atoms,
    conj,
    is_propositional,
)
from checker.system import TransitionSystem, UnknownAtom


class PropertyError(ValueError):
    """A property that is well-formed LTL but not acceptable where it is used."""


def as_formula(prop: str | Formula) -> Formula:
    """Parse `prop` when it is text; raises `LTLSyntaxError` on bad text."""
    return parse(prop) if isinstance(prop, str) else prop


def evaluators(ts: TransitionSystem[Any], names: Iterable[str]) -> dict[str, Callable[[Any], bool]]:
    """The system's evaluator for each atom; `UnknownAtom` propagates for unknown ones."""
    out: dict[str, Callable[[Any], bool]] = {}
    for name in sorted(set(names)):
        ev = ts.evaluator(name)
        if not callable(ev):
            raise UnknownAtom(name, "the system's evaluator is not callable")
        out[name] = ev
    return out


def compile_predicate(f: Formula, evs: dict[str, Callable[[Any], bool]]) -> Callable[[Any], bool]:
    """A function `state -> bool` for the propositional formula `f`."""
    if not is_propositional(f):
        raise PropertyError(f"not a propositional formula: {f}")
    env: dict[str, Any] = {"__builtins__": {}, "bool": bool}
    slot: dict[str, str] = {}

    def emit(g: Formula) -> str:
        if isinstance(g, Const):
            return "True" if g.value else "False"
        if isinstance(g, Atom):
            if g.name not in slot:
                slot[g.name] = f"_e{len(slot)}"
                env[slot[g.name]] = evs[g.name]
            return f"bool({slot[g.name]}(s))"
        if isinstance(g, Not):
            return f"(not {emit(g.arg)})"
        if isinstance(g, And):
            return "(" + " and ".join(emit(a) for a in g.args) + ")"
        if isinstance(g, Or):
            return "(" + " or ".join(emit(a) for a in g.args) + ")"
        if isinstance(g, Implies):
            return f"((not {emit(g.left)}) or {emit(g.right)})"
        if isinstance(g, Iff):
            return f"({emit(g.left)} == {emit(g.right)})"
        raise PropertyError(f"not a propositional formula: {g}")

    code = f"lambda s: {emit(f)}"
    fn: Callable[[Any], bool] = eval(code, env)
    return fn


def invariant_of(f: Formula) -> Formula | None:
    """`p` when `f` is equivalent to `G p` with `p` propositional (found syntactically)."""
    g = simplify(nnf(f))
    if isinstance(g, Const) and g.value:
        return g
    parts = g.args if isinstance(g, And) else (g,)
    props = []
    for part in parts:
        if isinstance(part, Globally) and is_propositional(part.arg):
            props.append(part.arg)
        else:
            return None
    return conj(*props)


def atoms_of(f: Formula) -> tuple[str, ...]:
    return tuple(sorted(atoms(f)))
