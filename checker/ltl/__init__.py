"""LTL: syntax, parsing, simplification, translation to Büchi automata, reference semantics."""

from checker.ltl.automaton import Automaton, Transition
from checker.ltl.parser import LTLSyntaxError, parse
from checker.ltl.semantics import holds_on_lasso
from checker.ltl.simplify import nnf, simplify
from checker.ltl.syntax import Formula, atoms, is_propositional, render
from checker.ltl.translate import translate

__all__ = [
    "Automaton",
    "Formula",
    "LTLSyntaxError",
    "Transition",
    "atoms",
    "holds_on_lasso",
    "is_propositional",
    "nnf",
    "parse",
    "render",
    "simplify",
    "translate",
]
