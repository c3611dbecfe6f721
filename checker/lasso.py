"""Counterexample cycles inside a strongly connected part of the product.

Given a start node and a membership test for the component, `CycleFinder.cycle` chains
breadth-first searches through edges of every acceptance set and every fairness constraint that
the component's bits require (and through a state disabling each weak constraint that is not
taken), then back to the start, so the resulting lasso is accepting and fair.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Any

from checker.product import Edge, Node, Product


class CycleFinder:
    """Builds cycles and paths in the product, caching the expansions it computes."""

    def __init__(self, product: Product) -> None:
        self.product = product
        self._cache: dict[Node, tuple[list[Edge], int]] = {}

    def cycle(
        self,
        start: Node,
        inside: Callable[[Node], bool],
        marks: int,
        a_any: int,
        a_all: int,
    ) -> list[tuple[str, Node]]:
        """A cycle through `start` inside a component whose bits are `marks`, `a_any`, `a_all`,
        visiting what makes it accepting and fair."""
        product = self.product
        edge_goals = [1 << (1 + a) for a in range(product.automaton.acceptance_sets)]
        node_goals: list[int] = []
        for bit, f in zip(product.fair_bit, product.fairness, strict=True):
            if f.kind == "strong":
                if a_any & bit:
                    edge_goals.append(bit)
            elif marks & bit:
                edge_goals.append(bit)
            elif not a_all & bit:
                node_goals.append(bit)
        cycle: list[tuple[str, Node]] = []
        got = 0
        cur = start
        visited_nodes = [start]
        for bit in edge_goals:
            if got & bit:
                continue
            hop = self.bfs(cur, inside, edge_has(bit))
            for lb, n in hop:
                cycle.append((lb, n))
                visited_nodes.append(n)
            got |= self._path_bits(cur, hop)
            cur = cycle[-1][1]
        for bit in node_goals:
            if any(not self._enabled(n) & bit for n in visited_nodes):
                continue
            hop = self.bfs(cur, inside, self._node_disables(bit))
            for lb, n in hop:
                cycle.append((lb, n))
                visited_nodes.append(n)
            if hop:
                cur = cycle[-1][1]
        if not cycle or cur != start:
            cycle.extend(self.bfs(cur, inside, lambda u, e: e is not None and e[1] == start))
        return cycle

    def _node_disables(self, bit: int) -> Callable[[Node, Edge | None], bool]:
        def goal(u: Node, e: Edge | None) -> bool:
            return e is None and not self._enabled(u) & bit

        return goal

    def _enabled(self, node: Node) -> int:
        return self._expansion(node)[1]

    def _expansion(self, node: Node) -> tuple[list[Edge], int]:
        got = self._cache.get(node)
        if got is None:
            edges, en, _ = self.product.expand(node)
            got = (edges, en)
            self._cache[node] = got
        return got

    def _path_bits(self, start: Node, hop: list[tuple[str, Node]]) -> int:
        bits = 0
        cur = start
        for lb, n in hop:
            for elb, w, b in self._expansion(cur)[0]:
                if w == n and elb == lb:
                    bits |= b
                    break
            cur = n
        return bits

    def bfs(
        self,
        start: Node,
        inside: Callable[[Node], bool],
        goal: Callable[[Node, Edge | None], bool],
    ) -> list[tuple[str, Node]]:
        """Shortest path from `start` inside a component to a goal node (goal(u, None)) or
        through a goal edge (goal(u, edge)); edge goals need at least one step."""
        if goal(start, None):
            return []
        parent: dict[Node, tuple[Node, str] | None] = {start: None}
        queue = deque([start])
        while queue:
            u = queue.popleft()
            for e in self._expansion(u)[0]:
                lb, w, _ = e
                if not inside(w):
                    continue
                if goal(u, e):
                    return [*unwind(parent, u), (lb, w)]
                if w not in parent:
                    parent[w] = (u, lb)
                    if goal(w, None):
                        return unwind(parent, w)
                    queue.append(w)
        raise AssertionError("no path inside a strongly connected component")


def edge_has(bit: int) -> Callable[[Node, Edge | None], bool]:
    def goal(u: Node, e: Edge | None) -> bool:
        return e is not None and bool(e[2] & bit)

    return goal


def unwind(parent: dict[Node, tuple[Node, str] | None], node: Node) -> list[tuple[str, Node]]:
    out: list[tuple[str, Node]] = []
    cur = node
    link = parent[cur]
    while link is not None:
        prev, lb = link
        out.append((lb, cur))
        cur = prev
        link = parent[cur]
    out.reverse()
    return out


def lasso(prefix: list[tuple[str | None, Node]], cycle: list[tuple[str, Node]]) -> dict[str, Any]:
    """Steps = prefix then the cycle without its last node, which is the prefix's last one."""
    assert cycle and cycle[-1][1] == prefix[-1][1]
    steps = list(prefix) + list(cycle[:-1])
    return {
        "path": tuple(steps),
        "loop_start": len(prefix) - 1,
        "loop_label": cycle[-1][0],
    }
