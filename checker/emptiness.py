"""Emptiness check of the product under fairness: is there a fair accepting run?

One iterative depth-first search computes the product's strongly connected components as in
Couvreur's algorithm (FM'99): a stack of component roots, each with the bits accumulated from
the edges inside its component and the union and intersection of the fairness constraints
enabled in its states. Whenever edges close a cycle the top component is tested (see
`Product.accepting`); a partial component is strongly connected, so a positive test there
already gives a counterexample. When a complete component fails only because a strong
constraint is enabled in some states but never taken, those states cannot lie on a fair cycle:
they are removed and what remains is decomposed again (Emerson and Lei's Streett emptiness).

Reaching a universal automaton state (the `true` sink) is a violation at once: every extension
of the path is accepted, and every finite path of a finite system extends to a fair run (go to
a bottom component and cycle through all its edges), so the path alone is the counterexample.
"""

from __future__ import annotations

import sys
from array import array
from collections.abc import Callable, MutableSequence
from dataclasses import dataclass
from typing import Any, Literal

from checker.fingerprint import FingerprintTable, collision_probability, fingerprint
from checker.lasso import CycleFinder, lasso
from checker.monitor import LimitReached, Limits, Monitor, after_states
from checker.product import Edge, Node, Product
from checker.scc import strongly_connected_components
from checker.store import StoreKind

PathStep = tuple[str | None, Node]


@dataclass(frozen=True)
class ProductOutcome:
    """`empty` (no fair accepting run), `lasso`, `prefix` (a bad prefix) or `limit`."""

    status: Literal["empty", "lasso", "prefix", "limit"]
    product_states: int
    states: int
    transitions: int
    max_depth: int
    seconds: float
    peak_memory_mb: float
    reason: str | None = None
    path: tuple[PathStep, ...] = ()
    loop_start: int | None = None
    loop_label: str | None = None
    collision_probability: float | None = None


class _Found(Exception):
    def __init__(self, status: Literal["lasso", "prefix", "limit"], **data: Any) -> None:
        super().__init__(status)
        self.status = status
        self.data = data


class _FullIndex:
    """DFS numbers of product nodes in a dict; 0 marks a node whose component is finished."""

    def __init__(self) -> None:
        self.index: dict[Node, int] = {}
        self.live: MutableSequence[Any] = []
        self.get = self.index.get
        self.states: set[Any] = set()

    def key(self, node: Node) -> Any:
        return node

    def set(self, node: Node, value: int) -> None:
        self.index[node] = value

    def kill(self, start: int) -> None:
        index = self.index
        live = self.live
        for i in range(start, len(live)):
            index[live[i]] = 0
        del live[start:]

    def new_state(self, state: Any) -> bool:
        if state in self.states:
            return False
        self.states.add(state)
        return True

    def __len__(self) -> int:
        return len(self.index)


class _FingerprintIndex:
    """DFS numbers keyed by 64-bit fingerprints of product nodes."""

    def __init__(self) -> None:
        self.table = FingerprintTable()
        self.live: MutableSequence[Any] = array("Q")
        self.states = FingerprintTable()

    def key(self, node: Node) -> Any:
        return fingerprint(node)

    def get(self, node: Node) -> int | None:
        return self.table.get(fingerprint(node))

    def set(self, node: Node, value: int) -> None:
        self.table.set(fingerprint(node), value)

    def kill(self, start: int) -> None:
        table = self.table
        live = self.live
        for i in range(start, len(live)):
            table.set(live[i], 0)
        del live[start:]

    def new_state(self, state: Any) -> bool:
        return self.states.insert(fingerprint(state), 1)

    def __len__(self) -> int:
        return len(self.table)


def find_fair_accepting_run(
    product: Product,
    *,
    store: StoreKind = "full",
    limits: Limits | None = None,
    monitor: Monitor | None = None,
) -> ProductOutcome:
    """Search the product for a fair accepting lasso, or a path into a universal state."""
    limits = limits or Limits()
    monitor = monitor or Monitor(limits, None)
    idx: _FullIndex | _FingerprintIndex = _FullIndex() if store == "full" else _FingerprintIndex()
    search = _Search(product, idx, limits, monitor)
    found: _Found | None = None
    try:
        with monitor.watch():
            search.run()
    except _Found as f:
        found = f
    except LimitReached as e:  # a state's expansion outlasted a limit
        found = _Found("limit", reason=after_states(e.reason, search.system_states))
    seconds = monitor.elapsed()
    peak = monitor.finish()
    common: dict[str, Any] = {
        "product_states": len(idx),
        "states": search.system_states,
        "transitions": search.transitions,
        "max_depth": search.deepest,
        "seconds": seconds,
        "peak_memory_mb": peak,
        "collision_probability": collision_probability(len(idx))
        if store == "fingerprint"
        else None,
    }
    if found is None:
        if search.truncated:
            reason = f"depth limit of {limits.max_depth} reached"
            return ProductOutcome("limit", reason=reason, **common)
        return ProductOutcome("empty", **common)
    return ProductOutcome(found.status, **found.data, **common)


class _Search:
    def __init__(
        self,
        product: Product,
        idx: _FullIndex | _FingerprintIndex,
        limits: Limits,
        monitor: Monitor,
    ) -> None:
        self.product = product
        self.idx = idx
        self.limits = limits
        self.monitor = monitor
        self.system_states = 0
        self.transitions = 0
        self.deepest = 0
        self.truncated = False
        self.finder = CycleFinder(product)

    def run(self) -> None:
        product = self.product
        idx = self.idx
        get = idx.get
        set_index = idx.set
        key = idx.key
        live = idx.live
        new_state = idx.new_state
        expand = product.expand
        universal = product.universal
        need = product.need
        weak = product.weak_mask
        strong = product.strong_mask
        full_bits = product.all_bits
        limits = self.limits
        cap = sys.maxsize if limits.max_states is None else limits.max_states
        max_depth = sys.maxsize if limits.max_depth is None else limits.max_depth
        monitor = self.monitor
        poll_at = monitor.stride

        # DFS frames (parallel lists); frame 0 is a virtual node whose edges are the initial nodes
        f_node: list[Node | None] = [None]
        f_edges: list[list[Edge]] = [[("", n, 0) for n in product.initial_nodes()]]
        f_pos = [0]
        f_index = [0]
        f_label: list[str | None] = [None]
        # component roots (parallel lists)
        r_idx = [0]
        r_pos = [0]
        r_marks = [0]
        r_in = [0]
        r_any = [0]
        r_all = [full_bits]
        count = 0
        system_states = 0
        transitions = 0

        try:
            while f_node:
                top = len(f_node) - 1
                edges = f_edges[top]
                p = f_pos[top]
                if p < len(edges):
                    f_pos[top] = p + 1
                    label, w, m = edges[p]
                    iw = get(w)
                    if iw is None:
                        depth = top  # the new node's depth: frame 1 holds depth 0
                        if depth > max_depth:
                            self.truncated = True
                            continue
                        count += 1
                        set_index(w, count)
                        live.append(key(w))
                        if depth > self.deepest:
                            self.deepest = depth
                        f_node.append(w)
                        f_label.append(label if top else None)
                        if universal[w[1]]:
                            raise _Found("prefix", **self._prefix_path(f_node, f_label))
                        w_edges, enabled, n_succ = expand(w)
                        if n_succ >= 0 and new_state(w[0]):
                            system_states += 1
                            transitions += n_succ
                            if system_states > cap:
                                system_states = cap
                                raise _Found("limit", reason=f"state limit of {cap} reached")
                        f_edges.append(w_edges)
                        f_pos.append(0)
                        f_index.append(count)
                        r_idx.append(count)
                        r_pos.append(len(live) - 1)
                        r_marks.append(0)
                        r_in.append(m)
                        r_any.append(enabled)
                        r_all.append(enabled)
                        if count >= poll_at or monitor.due:
                            reason = monitor.poll(count, transitions, len(f_node) - 1, self.deepest)
                            poll_at = count + monitor.stride
                            if reason is not None:
                                reason = after_states(reason, system_states)
                                raise _Found("limit", reason=reason)
                        continue
                    if not iw:
                        continue  # its component is finished
                    # an edge back into the current path's components: merge them
                    m |= 1
                    a_any = 0
                    a_all = full_bits
                    while r_idx[-1] > iw:
                        r_idx.pop()
                        r_pos.pop()
                        m |= r_marks.pop() | r_in.pop()
                        a_any |= r_any.pop()
                        a_all &= r_all.pop()
                    m |= r_marks[-1]
                    r_marks[-1] = m
                    a_any |= r_any[-1]
                    r_any[-1] = a_any
                    a_all &= r_all[-1]
                    r_all[-1] = a_all
                    if m & need == need and not a_all & weak & ~m and not a_any & strong & ~m:
                        root = r_idx[-1]
                        raise _Found(
                            "lasso",
                            **self._lasso_in_open_component(
                                f_node, f_label, f_index, root, m, a_any, a_all
                            ),
                        )
                    continue
                # all edges done: leave the node
                v = f_node.pop()
                f_edges.pop()
                f_pos.pop()
                iv = f_index.pop()
                v_label = f_label.pop()
                if r_idx[-1] != iv:
                    continue
                r_idx.pop()
                pos = r_pos.pop()
                m = r_marks.pop()
                r_in.pop()
                a_any = r_any.pop()
                a_all = r_all.pop()
                if v is None:
                    break
                if strong and m & need == need and not a_all & weak & ~m and a_any & strong & ~m:
                    found = self._strong_analysis(v, iv)
                    if found is not None:
                        raise _Found(
                            "lasso",
                            **self._lasso_from_closed(f_node, f_label, v, v_label, iv, found),
                        )
                idx.kill(pos)
        finally:
            self.system_states = system_states
            self.transitions = transitions

    # counterexample construction ---------------------------------------------------------

    def _prefix_path(self, f_node: list[Node | None], f_label: list[str | None]) -> dict[str, Any]:
        """A path ending in a universal node: the states before it witness the violation."""
        path = [(lb, n) for lb, n in zip(f_label[1:], f_node[1:], strict=True) if n is not None]
        keep = max(1, len(path) - 1)
        return {"path": tuple(path[:keep])}

    def _lasso_in_open_component(
        self,
        f_node: list[Node | None],
        f_label: list[str | None],
        f_index: list[int],
        root: int,
        marks: int,
        a_any: int,
        a_all: int,
    ) -> dict[str, Any]:
        k = max(i for i in range(len(f_index)) if f_index[i] == root)
        prefix = [(lb, n) for lb, n in zip(f_label[1 : k + 1], f_node[1 : k + 1], strict=True)]
        start = prefix[-1][1]
        assert start is not None
        get = self.idx.get

        def inside(node: Node) -> bool:
            i = get(node)
            return i is not None and i >= root

        cycle = self.finder.cycle(start, inside, marks, a_any, a_all)
        return lasso(prefix, cycle)  # type: ignore[arg-type]

    def _strong_analysis(
        self, root_node: Node, root: int
    ) -> tuple[set[Node], list[Node], int, int, int] | None:
        """Streett emptiness inside the finished component of `root_node` (index `root`)."""
        product = self.product
        get = self.idx.get
        need, weak, strong = product.need, product.weak_mask, product.strong_mask
        order: list[Node] = [root_node]
        adj: dict[Node, list[Edge]] = {}
        enabled: dict[Node, int] = {}
        seen = {root_node}
        i = 0
        while i < len(order):
            u = order[i]
            i += 1
            edges, en, _ = product.expand(u)
            inner = []
            for e in edges:
                w = e[1]
                iw = get(w)
                if iw is not None and iw >= root:
                    inner.append(e)
                    if w not in seen:
                        seen.add(w)
                        order.append(w)
            adj[u] = inner
            enabled[u] = en
        work: list[set[Node]] = [seen]
        while work:
            part = work.pop()
            roots = [u for u in order if u in part]
            comps = strongly_connected_components(roots, _restricted(adj, part))
            for comp in comps:
                members = set(comp)
                m = 0
                a_any = 0
                a_all = product.all_bits
                for u in comp:
                    a_any |= enabled[u]
                    a_all &= enabled[u]
                    for _, w, bits in adj[u]:
                        if w in members:
                            m |= bits | 1
                if m & need != need or a_all & weak & ~m:
                    continue
                bad = a_any & strong & ~m
                if not bad:
                    return members, [u for u in order if u in members], m, a_any, a_all
                rest = {u for u in comp if not enabled[u] & bad}
                if rest:
                    work.append(rest)
        return None

    def _lasso_from_closed(
        self,
        f_node: list[Node | None],
        f_label: list[str | None],
        v: Node,
        v_label: str | None,
        root: int,
        found: tuple[set[Node], list[Node], int, int, int],
    ) -> dict[str, Any]:
        members, _ordered, marks, a_any, a_all = found
        prefix: list[tuple[str | None, Node]] = [
            (lb, n) for lb, n in zip(f_label[1:], f_node[1:], strict=True) if n is not None
        ]
        prefix.append((v_label, v))
        get = self.idx.get

        def in_component(node: Node) -> bool:
            i = get(node)
            return i is not None and i >= root

        if v not in members:
            hop = self.finder.bfs(v, in_component, lambda u, e: e is not None and e[1] in members)
            prefix.extend(hop)
        start = prefix[-1][1]
        cycle = self.finder.cycle(start, members.__contains__, marks, a_any, a_all)
        return lasso(prefix, cycle)


def _restricted(adj: dict[Node, list[Edge]], part: set[Node]) -> Callable[[Node], list[Node]]:
    def succ(u: Node) -> list[Node]:
        return [e[1] for e in adj[u] if e[1] in part]

    return succ
