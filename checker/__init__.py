"""A generic explicit-state LTL model checker.

Give `check` any object with `initial_states()`, `successors(state)` (pairs of label and
state) and `evaluator(atom)`, and an LTL formula or an invariant; it returns a `Result` whose
verdict is `holds`, `violated` (with a `Trace`) or `incomplete` (a limit stopped the search).
"""

from checker.api import check
from checker.export import MAX_EXPORT_STATES, explored_graph, to_dot, write_dot, write_graphml
from checker.fingerprint import collision_probability, fingerprint
from checker.graph import ExplicitGraph, GraphError, graph_from_json, load_graph
from checker.ltl import Automaton, LTLSyntaxError, holds_on_lasso, parse, translate
from checker.monitor import ProgressInfo
from checker.props import PropertyError
from checker.result import Result, Verdict
from checker.system import STUTTER, Fairness, TransitionSystem, UnknownAtom
from checker.trace import Step, Trace

__all__ = [
    "MAX_EXPORT_STATES",
    "STUTTER",
    "Automaton",
    "ExplicitGraph",
    "Fairness",
    "GraphError",
    "LTLSyntaxError",
    "ProgressInfo",
    "PropertyError",
    "Result",
    "Step",
    "Trace",
    "TransitionSystem",
    "UnknownAtom",
    "Verdict",
    "check",
    "collision_probability",
    "explored_graph",
    "fingerprint",
    "graph_from_json",
    "holds_on_lasso",
    "load_graph",
    "parse",
    "to_dot",
    "translate",
    "write_dot",
    "write_graphml",
]
