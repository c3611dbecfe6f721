"""Explicit transition systems read from JSON, for tests, examples and the command line.

The format is `{"initial": [ids], "states": {"id": ["prop", ...]}, "edges": [[from, to] or
[from, to, "label"]]}` with an optional `"atoms": [names]` declaring propositions that hold
nowhere. State ids are strings, or integers (read as the strings of their digits: `"initial":
[0]` names the state `"0"`); an edge without a label has the label "".
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

from checker.system import UnknownAtom

_KEYS = {"initial", "states", "edges", "atoms"}


class GraphError(ValueError):
    """A graph file or document that does not follow the format; the message is one line."""


def _id(x: Any) -> Any:
    """A state id as the graph keeps it: an integer (not a boolean) as its digits."""
    return str(x) if type(x) is int else x


class ExplicitGraph:
    """A TransitionSystem over string state ids, with the propositions listed per state."""

    def __init__(
        self,
        initial: Iterable[str],
        labels: Mapping[str, Iterable[str]],
        edges: Iterable[tuple[str, str, str]],
        atoms: Iterable[str] = (),
    ) -> None:
        self.initial = tuple(dict.fromkeys(initial))
        self.props: dict[str, frozenset[str]] = {s: frozenset(p) for s, p in labels.items()}
        succ: dict[str, list[tuple[str, str]]] = {s: [] for s in self.props}
        for src, dst, label in edges:
            succ[src].append((label, dst))
        self.succ: dict[str, tuple[tuple[str, str], ...]] = {
            s: tuple(dict.fromkeys(v)) for s, v in succ.items()
        }
        self.atoms = (
            frozenset(atoms).union(*self.props.values()) if self.props else frozenset(atoms)
        )

    def initial_states(self) -> tuple[str, ...]:
        return self.initial

    def successors(self, state: str) -> tuple[tuple[str, str], ...]:
        return self.succ[state]

    def evaluator(self, atom: str) -> Callable[[str], bool]:
        if atom not in self.atoms:
            raise UnknownAtom(
                atom,
                "no state of the graph lists it; an atom true in no state is declared in the "
                f'graph\'s "atoms" list: "atoms": [{json.dumps(atom)}]',
            )
        props = self.props
        return lambda s: atom in props[s]

    def describe(self, state: str) -> str:
        props = sorted(self.props[state])
        return f"{state} {{{', '.join(props)}}}"

    def edges(self) -> list[tuple[str, str, str]]:
        return [(s, t, lb) for s, out in self.succ.items() for lb, t in out]

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "initial": list(self.initial),
            "states": {s: sorted(p) for s, p in self.props.items()},
            "edges": [[s, t, lb] if lb else [s, t] for s, t, lb in self.edges()],
        }
        extra = self.atoms.difference(*self.props.values()) if self.props else self.atoms
        if extra:
            data["atoms"] = sorted(extra)
        return data


def graph_from_json(data: Any) -> ExplicitGraph:
    """Validate a decoded JSON document and build the graph; raises GraphError."""
    if not isinstance(data, dict):
        raise GraphError("the graph must be a JSON object with keys initial, states, edges")
    unknown = set(data) - _KEYS
    if unknown:
        raise GraphError(
            f"unknown key {sorted(unknown)[0]!r} (allowed: atoms, edges, initial, states)"
        )
    for key in ("initial", "states", "edges"):
        if key not in data:
            raise GraphError(f"missing key {key!r}")
    states = data["states"]
    if not isinstance(states, dict) or not states:
        raise GraphError('"states" must be a non-empty object mapping state ids to lists of props')
    labels: dict[str, list[str]] = {}
    for sid, props in states.items():
        if not isinstance(props, list) or not all(isinstance(p, str) for p in props):
            raise GraphError(f"state {sid!r}: the props must be a list of strings")
        labels[_id(sid)] = props
    initial = data["initial"]
    if not isinstance(initial, list) or not initial:
        raise GraphError('"initial" must be a non-empty list of state ids')
    initial = [_id(sid) for sid in initial]
    for i, sid in enumerate(initial):
        if not isinstance(sid, str):
            raise GraphError(
                f"initial[{i}]: state ids are strings or integers, got {json.dumps(sid)}"
            )
        if sid not in labels:
            raise GraphError(f"initial[{i}]: unknown state id {sid!r}")
    edges_in = data["edges"]
    if not isinstance(edges_in, list):
        raise GraphError('"edges" must be a list of [from, to] or [from, to, "label"]')
    edges: list[tuple[str, str, str]] = []
    for i, e in enumerate(edges_in):
        if isinstance(e, list) and len(e) in (2, 3):
            e = [_id(x) for x in e[:2]] + e[2:]
        if (
            not isinstance(e, list)
            or len(e) not in (2, 3)
            or not all(isinstance(x, str) for x in e)
        ):
            raise GraphError(
                f'edge {i}: expected [from, to] or [from, to, "label"]: ids (strings or '
                "integers) and a string"
            )
        for end in e[:2]:
            if end not in labels:
                raise GraphError(f"edge {i}: unknown state id {end!r}")
        edges.append((e[0], e[1], e[2] if len(e) == 3 else ""))
    atoms = data.get("atoms", [])
    if not isinstance(atoms, list) or not all(isinstance(a, str) for a in atoms):
        raise GraphError('"atoms" must be a list of strings')
    return ExplicitGraph(initial, labels, edges, atoms)


def load_graph(path: str | Path) -> ExplicitGraph:
    """Read and validate a graph file; raises GraphError with a one-line message."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise GraphError(f"{p}: no such file") from None
    except OSError as e:
        raise GraphError(f"{p}: cannot read: {e.strerror or e}") from None
    except UnicodeDecodeError:
        raise GraphError(f"{p}: not UTF-8 text") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise GraphError(
            f"{p}: invalid JSON at line {e.lineno} column {e.colno}: {e.msg}"
        ) from None
    try:
        return graph_from_json(data)
    except GraphError as e:
        raise GraphError(f"{p}: {e}") from None
