"""Export of explored state graphs to networkx, DOT and GraphML, for small systems only.

Above `MAX_EXPORT_STATES` states (10,000) the export is refused: such drawings are unreadable
and the graph would be held in memory a second time.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Any

import networkx as nx

from checker.system import TransitionSystem, describe_state

MAX_EXPORT_STATES = 10_000


class ExportTooLarge(ValueError):
    """The reachable state space exceeds the export limit."""


def explored_graph(
    ts: TransitionSystem[Any], max_states: int = MAX_EXPORT_STATES
) -> nx.MultiDiGraph:
    """The reachable graph as a networkx MultiDiGraph; nodes are numbered in BFS order and carry
    `label` (the state's text) and `initial`; edges carry `label` (the transition label)."""
    ids: dict[Any, int] = {}
    graph = nx.MultiDiGraph()
    queue: deque[Any] = deque()
    for s in ts.initial_states():
        if s not in ids:
            ids[s] = len(ids)
            graph.add_node(ids[s], label=describe_state(ts, s), initial=True)
            queue.append(s)
    while queue:
        s = queue.popleft()
        for label, t in ts.successors(s):
            if t not in ids:
                if len(ids) >= max_states:
                    raise ExportTooLarge(
                        f"more than {max_states} reachable states: too large to export"
                    )
                ids[t] = len(ids)
                graph.add_node(ids[t], label=describe_state(ts, t), initial=False)
                queue.append(t)
            graph.add_edge(ids[s], ids[t], label=label)
    return graph


def to_dot(graph: nx.MultiDiGraph) -> str:
    """Graphviz DOT text of an `explored_graph` (no pydot needed)."""

    def q(text: object) -> str:
        return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'

    lines = ["digraph states {", "  node [shape=box, fontsize=10];"]
    for n, data in graph.nodes(data=True):
        extra = ", penwidth=2" if data.get("initial") else ""
        lines.append(f"  {n} [label={q(data.get('label', n))}{extra}];")
    for a, b, data in graph.edges(data=True):
        label = data.get("label", "")
        lines.append(f"  {a} -> {b}" + (f" [label={q(label)}]" if label else "") + ";")
    lines.append("}")
    return "\n".join(lines) + "\n"


def write_dot(graph: nx.MultiDiGraph, path: str | Path) -> None:
    Path(path).write_text(to_dot(graph), encoding="utf-8")


def write_graphml(graph: nx.MultiDiGraph, path: str | Path) -> None:
    nx.write_graphml(graph, str(path))
