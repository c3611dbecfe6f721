"""Shared helpers for the checker tests: random formulas and graphs, SPIN's never claims and pan.

Everything SPIN-related runs in a caller-provided temporary directory; nothing is cached
elsewhere.
"""

from __future__ import annotations

import random
import re
import shutil
import subprocess
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

from checker.graph import ExplicitGraph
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
    conj,
    disj,
)

SPIN = shutil.which("spin")
GCC = shutil.which("gcc") or shutil.which("cc")
NO_SPIN_REASON = "SPIN (`spin`) or a C compiler is not on PATH; install Debian's spin package"

# Random formulas ---------------------------------------------------------------------------

UNARY = ("!", "G", "F", "X")
BINARY = ("&", "|", "->", "<->", "U", "R", "W")


def random_formula(
    rng: random.Random,
    depth: int,
    atoms: Sequence[str] = ("a", "b"),
    *,
    allow_next: bool = True,
) -> Formula:
    """A random formula of at most `depth` nested operators."""
    if depth == 0 or rng.random() < 0.2:
        if rng.random() < 0.08:
            return Const(rng.random() < 0.5)
        return Atom(rng.choice(atoms))
    unary = UNARY if allow_next else ("!", "G", "F")
    op = rng.choice(unary + BINARY)
    if op in unary:
        arg = random_formula(rng, depth - 1, atoms, allow_next=allow_next)
        return {"!": Not, "G": Globally, "F": Finally, "X": Next}[op](arg)
    left = random_formula(rng, depth - 1, atoms, allow_next=allow_next)
    right = random_formula(rng, depth - 1, atoms, allow_next=allow_next)
    if op == "&":
        return conj(left, right)
    if op == "|":
        return disj(left, right)
    return {"->": Implies, "<->": Iff, "U": Until, "R": Release, "W": WeakUntil}[op](left, right)


def to_spin(f: Formula, rename: Callable[[str], str] = str) -> str:
    """Fully parenthesised SPIN syntax (`W` rewritten as `b V (a || b)`; no `X`); atoms are
    written as `rename(name)`."""
    if isinstance(f, Const):
        return "true" if f.value else "false"
    if isinstance(f, Atom):
        return rename(f.name)
    if isinstance(f, Not):
        return f"!({to_spin(f.arg, rename)})"
    if isinstance(f, Globally):
        return f"[]({to_spin(f.arg, rename)})"
    if isinstance(f, Finally):
        return f"<>({to_spin(f.arg, rename)})"
    if isinstance(f, Next):
        raise ValueError("SPIN's translator (without -DNXT) has no X")
    if isinstance(f, And):
        return "(" + " && ".join(f"({to_spin(a, rename)})" for a in f.args) + ")"
    if isinstance(f, Or):
        return "(" + " || ".join(f"({to_spin(a, rename)})" for a in f.args) + ")"
    if isinstance(f, Implies):
        return f"(({to_spin(f.left, rename)}) -> ({to_spin(f.right, rename)}))"
    if isinstance(f, Iff):
        return f"(({to_spin(f.left, rename)}) <-> ({to_spin(f.right, rename)}))"
    if isinstance(f, Until):
        return f"(({to_spin(f.left, rename)}) U ({to_spin(f.right, rename)}))"
    if isinstance(f, Release):
        return f"(({to_spin(f.left, rename)}) V ({to_spin(f.right, rename)}))"
    if isinstance(f, WeakUntil):
        a, b = to_spin(f.left, rename), to_spin(f.right, rename)
        return f"(({b}) V (({a}) || ({b})))"
    raise TypeError(f)


def random_lasso(
    rng: random.Random, atoms: Sequence[str], max_prefix: int = 3, max_cycle: int = 3
) -> tuple[list[frozenset[str]], list[frozenset[str]]]:
    def letter() -> frozenset[str]:
        return frozenset(a for a in atoms if rng.random() < 0.5)

    prefix = [letter() for _ in range(rng.randint(0, max_prefix))]
    cycle = [letter() for _ in range(rng.randint(1, max_cycle))]
    return prefix, cycle


# Random graphs -------------------------------------------------------------------------------


def random_graph(
    rng: random.Random,
    *,
    max_states: int = 6,
    props: Sequence[str] = ("a", "b"),
    labels: Sequence[str] = ("l0", "l1", "l2"),
    max_initial: int = 2,
    deadlock_chance: float = 0.15,
) -> ExplicitGraph:
    n = rng.randint(1, max_states)
    ids = [f"s{i}" for i in range(n)]
    state_props = {s: [p for p in props if rng.random() < 0.5] for s in ids}
    edges: list[tuple[str, str, str]] = []
    for s in ids:
        if rng.random() < deadlock_chance:
            continue
        for _ in range(rng.randint(1, 3)):
            edges.append((s, rng.choice(ids), rng.choice(labels)))
    initial = rng.sample(ids, rng.randint(1, min(max_initial, n)))
    return ExplicitGraph(initial, state_props, edges, atoms=props)


# SPIN never claims ---------------------------------------------------------------------------


@dataclass(frozen=True)
class NeverClaim:
    """A state-based Büchi automaton parsed from `spin -f` output."""

    initial: str
    accepting: frozenset[str]
    edges: dict[str, list[tuple[str, str]]]  # state -> [(guard expression, target)]

    def accepts(self, prefix: Sequence[Iterable[str]], cycle: Sequence[Iterable[str]]) -> bool:
        word = [frozenset(x) for x in list(prefix) + list(cycle)]
        n = len(word)
        loop = len(prefix)
        graph = nx.DiGraph()
        start = (self.initial, 0)
        graph.add_node(start)
        todo = [start]
        while todo:
            q, i = todo.pop()
            j = i + 1 if i + 1 < n else loop
            for guard, target in self.edges[q]:
                if eval_guard(guard, word[i]):
                    m = (target, j)
                    if m not in graph:
                        graph.add_node(m)
                        todo.append(m)
                    graph.add_edge((q, i), m)
        for comp in nx.strongly_connected_components(graph):
            if len(comp) == 1:
                (node,) = comp
                if not graph.has_edge(node, node):
                    continue
            if any(q in self.accepting for q, _ in comp):
                return True
        return False


_GUARD_TOKENS = re.compile(r"\s*(\(|\)|&&|\|\||!|true|false|[01]\b|[a-z_][A-Za-z0-9_]*)")


def eval_guard(expr: str, valuation: frozenset[str]) -> bool:
    out = []
    pos = 0
    expr = expr.strip()
    while pos < len(expr):
        m = _GUARD_TOKENS.match(expr, pos)
        if m is None:
            raise ValueError(f"cannot read never-claim guard {expr!r} at {pos}")
        tok = m.group(1)
        pos = m.end()
        if tok == "&&":
            out.append(" and ")
        elif tok == "||":
            out.append(" or ")
        elif tok == "!":
            out.append(" not ")
        elif tok in ("true", "1"):
            out.append(" True ")
        elif tok in ("false", "0"):
            out.append(" False ")
        elif tok in "()":
            out.append(tok)
        else:
            out.append(" True " if tok in valuation else " False ")
    return bool(eval("".join(out), {"__builtins__": {}}))


def spin_never_claim(formula_text: str) -> NeverClaim:
    """Run `spin -f` on a formula (SPIN syntax) and parse the never claim it prints."""
    assert SPIN is not None
    out = subprocess.run(
        [SPIN, "-f", formula_text], capture_output=True, text=True, timeout=60, check=True
    ).stdout
    return parse_never_claim(out)


def parse_never_claim(text: str) -> NeverClaim:
    body = text[text.index("{") + 1 : text.rindex("}")]
    # strip the /* formula */ comment
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.DOTALL)
    lines = [ln.strip() for ln in body.splitlines() if ln.strip()]
    edges: dict[str, list[tuple[str, str]]] = {}
    aliases: dict[str, str] = {}
    accepting: set[str] = set()
    order: list[str] = []
    current: str | None = None
    pending_labels: list[str] = []
    for ln in lines:
        m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*):", ln)
        if m:
            pending_labels.append(m.group(1))
            continue
        if pending_labels:
            current = pending_labels[0]
            for lb in pending_labels:
                aliases[lb] = current
                if lb.startswith("accept"):
                    accepting.add(current)
            order.append(current)
            edges.setdefault(current, [])
            pending_labels = []
        assert current is not None
        if ln in ("do", "od;", "if", "fi;", "od", "fi"):
            continue
        if ln in ("skip", "skip;"):
            # the claim terminates: every continuation is accepted
            edges[current].append(("true", "accept_all"))
            accepting.add(current)
            continue
        if ln in ("false;", "false"):
            continue
        m = re.fullmatch(r"::\s*atomic\s*\{\s*(.*?)\s*->\s*assert\(.*\)\s*\}", ln)
        if m:
            edges[current].append((m.group(1), "accept_all"))
            continue
        m = re.fullmatch(r"::\s*(.*?)\s*->\s*goto\s+([A-Za-z_][A-Za-z0-9_]*)", ln)
        if m:
            edges[current].append((m.group(1), m.group(2)))
            continue
        raise ValueError(f"unexpected never-claim line: {ln!r}")
    edges.setdefault("accept_all", [])
    edges["accept_all"] = [("true", "accept_all")]
    accepting.add("accept_all")
    aliases.setdefault("accept_all", "accept_all")
    resolved = {q: [(g, aliases.get(t, t)) for g, t in es] for q, es in edges.items()}
    return NeverClaim(order[0] if order else "accept_all", frozenset(accepting), resolved)


# Promela models of graphs, checked by pan ----------------------------------------------------


@dataclass(frozen=True)
class Case:
    """A graph restricted to initial states that agree on every atom a claim can mention."""

    graph: ExplicitGraph
    initial: tuple[str, ...]


def initial_cases(graph: ExplicitGraph) -> list[Case]:
    """Split the initial states by (props, enabled labels): see `promela_for_cases`."""
    classes: dict[tuple[frozenset[str], frozenset[str]], list[str]] = {}
    for s in graph.initial:
        key = (graph.props[s], frozenset(lb for lb, _ in graph.succ[s]))
        classes.setdefault(key, []).append(s)
    return [Case(graph, tuple(v)) for v in classes.values()]


def spin_never(formula_text: str, timeout: float = 2.0) -> str | None:
    """SPIN's never claim for `formula_text` (the claim accepts the formula's models), or None
    when the translator gives up or takes longer than `timeout` seconds (it can take
    exponential time on some formulas, notably with `<->` or fairness antecedents)."""
    assert SPIN is not None
    try:
        res = subprocess.run(
            [SPIN, "-f", formula_text], capture_output=True, text=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        return None
    if res.returncode != 0 or "never" not in res.stdout:
        return None
    return res.stdout


def promela_for_cases(
    cases: Sequence[Case],
    props: Sequence[str],
    labels: Sequence[str],
    claims: Sequence[tuple[str, str]],
) -> str:
    """One Promela model holding all `cases`; its first step picks a case and an initial state.

    Variable `g` is the case (1-based, 0 before the first step), `st` the state (255 before),
    `last` the id of the label of the last transition (0 = none). Each label is one process
    whose options are that label's edges, so SPIN's weak (process) fairness is weak fairness
    per label. Every transition is one `d_step`, so the never claim sees no intermediate state
    (it does inside `atomic`). A state without edges gets an explicit self-loop in a separate `stutter`
    process, matching the checker's stuttering semantics (and keeping `last` meaningful).

    Atoms are macros per case k: `p_<prop>_k`, `en_<label>_k` (the label is enabled),
    `tk_<label>` (the label was just taken) and `other_k` (another case was picked). Before the
    first step each `_k` macro has the value it has in case k's initial states (they agree by
    construction), so by stutter invariance of X-free LTL the claim's verdict on the dummy first
    state followed by the real run is its verdict on the real run. `claims` are (name, never
    claim text from `spin -f`), see `case_claim_formula`.
    """
    out = ["byte g = 0;", "byte st = 255;", "byte last = 0;"]
    label_id = {lb: i + 1 for i, lb in enumerate(labels)}
    maps = [_state_sets(c.graph) for c in cases]

    def macro(name: str, k: int, holds: set[str], at_start: bool) -> str:
        ids = sorted(maps[k][s] for s in holds)
        terms = ["(st == 255)"] if at_start else []
        if ids:
            terms.append(f"(g == {k + 1} && ({' || '.join(f'st == {i}' for i in ids)}))")
        return f"#define {name} ({' || '.join(terms) if terms else '0'})"

    for k, case in enumerate(cases):
        gr = case.graph
        first = case.initial[0]
        for p in props:
            holds = {s for s in gr.props if p in gr.props[s]}
            out.append(macro(f"p_{p}_{k}", k, holds, p in gr.props[first]))
        for lb in labels:
            holds = {s for s, es in gr.succ.items() if any(l2 == lb for l2, _ in es)}
            out.append(macro(f"en_{lb}_{k}", k, holds, first in holds))
        out.append(f"#define other_{k} (g != 0 && g != {k + 1})")
    for lb in labels:
        out.append(f"#define tk_{lb} (last == {label_id[lb]})")
    opts = [
        f"  :: d_step {{ st == 255 -> g = {k + 1}; st = {maps[k][s]} }}"
        for k, case in enumerate(cases)
        for s in case.initial
    ]
    out.append("active proctype start() {\n  if\n" + "\n".join(opts) + "\n  fi\n}")
    for lb in labels:
        options = []
        for k, case in enumerate(cases):
            for s, out_edges in case.graph.succ.items():
                for l2, t in out_edges:
                    if l2 == lb:
                        options.append(
                            f"  :: d_step {{ g == {k + 1} && st == {maps[k][s]} -> "
                            f"st = {maps[k][t]}; last = {label_id[lb]} }}"
                        )
        if options:
            out.append(f"active proctype P_{lb}() {{\n  do\n" + "\n".join(options) + "\n  od\n}")
    stutter = []
    for k, case in enumerate(cases):
        for s, out_edges in case.graph.succ.items():
            if not out_edges:
                stutter.append(f"  :: d_step {{ g == {k + 1} && st == {maps[k][s]} -> last = 0 }}")
    if stutter:
        out.append("active proctype stutter() {\n  do\n" + "\n".join(stutter) + "\n  od\n}")
    for name, never in claims:
        out.append(re.sub(r"never\s*\{", f"never {name} {{", never, count=1))
    return "\n".join(out) + "\n"


def case_claim_formula(k: int, formula_text: str) -> str:
    """The negated property for case k, in SPIN syntax, ready for `spin -f`: the run violates
    `formula_text` and stays in case k."""
    return f"!((<> other_{k}) || ({formula_text}))"


def _state_sets(g: ExplicitGraph) -> dict[str, int]:
    return {s: i for i, s in enumerate(sorted(g.props))}


def compile_pan(workdir: Path, model: str) -> Path:
    """Write the model, run `spin -a` and compile pan (no reduction, so the search is exact)."""
    assert SPIN is not None and GCC is not None
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "model.pml").write_text(model)
    subprocess.run(
        [SPIN, "-a", "model.pml"],
        cwd=workdir,
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
    )
    subprocess.run(
        [GCC, "-O0", "-w", "-DNOREDUCE", "-o", "pan", "pan.c"],
        cwd=workdir,
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
    )
    return workdir / "pan"


def run_pan(pan: Path, claim: str, weak_fairness: bool) -> bool:
    """True when pan finds no acceptance cycle for `claim` (the property holds)."""
    args = [str(pan), "-a", "-m100000", "-w12", "-n", "-N", claim]
    if weak_fairness:
        args.insert(2, "-f")
    res = subprocess.run(args, cwd=pan.parent, capture_output=True, text=True, timeout=300)
    out = res.stdout
    m = re.search(r"errors: (\d+)", out)
    if m is None:
        raise RuntimeError(f"unexpected pan output for {claim}:\n{out}\n{res.stderr}")
    if m.group(1) == "0" and "max search depth too small" in out:
        raise RuntimeError(f"pan search depth too small for {claim}: no verdict")
    for trail in pan.parent.glob("*.trail"):
        trail.unlink()
    return m.group(1) == "0"


# Hypothesis strategies -------------------------------------------------------------------------

from hypothesis import strategies as st  # noqa: E402

from checker.ltl.translate import translate  # noqa: E402
from checker.system import STUTTER, Fairness  # noqa: E402


@st.composite
def graphs(
    draw: st.DrawFn,
    max_states: int = 6,
    labels: Sequence[str] = ("l0", "l1", "l2"),
    props: Sequence[str] = ("a", "b"),
) -> ExplicitGraph:
    n = draw(st.integers(1, max_states))
    ids = [f"s{i}" for i in range(n)]
    state_props = {s: draw(st.lists(st.sampled_from(props), unique=True)) for s in ids}
    edges = draw(
        st.lists(
            st.tuples(st.sampled_from(ids), st.sampled_from(ids), st.sampled_from(labels)),
            max_size=3 * n,
        )
    )
    initial = draw(st.lists(st.sampled_from(ids), min_size=1, max_size=2, unique=True))
    return ExplicitGraph(initial, state_props, edges, atoms=props)


def formulas(atoms: Sequence[str] = ("a", "b"), max_leaves: int = 12) -> st.SearchStrategy[Formula]:
    leaves = st.one_of(
        st.sampled_from([Atom(a) for a in atoms]), st.sampled_from([Const(True), Const(False)])
    )

    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        unary = st.tuples(st.sampled_from([Not, Next, Finally, Globally]), children).map(
            lambda t: t[0](t[1])
        )
        binary = st.tuples(
            st.sampled_from(["&", "|", "->", "<->", "U", "R", "W"]), children, children
        ).map(_binary)
        return st.one_of(unary, binary)

    return st.recursive(leaves, extend, max_leaves=max_leaves)


def _binary(t: tuple[str, Formula, Formula]) -> Formula:
    op, a, b = t
    if op == "&":
        return conj(a, b)
    if op == "|":
        return disj(a, b)
    return {"->": Implies, "<->": Iff, "U": Until, "R": Release, "W": WeakUntil}[op](a, b)


def lassos(
    atoms: Sequence[str] = ("a", "b"),
) -> st.SearchStrategy[tuple[list[frozenset[str]], list[frozenset[str]]]]:
    letter = st.frozensets(st.sampled_from(list(atoms)))
    return st.tuples(st.lists(letter, max_size=4), st.lists(letter, min_size=1, max_size=4))


def fairness_lists(labels: Sequence[str] = ("l0", "l1", "l2")) -> st.SearchStrategy[list[Fairness]]:
    one = st.builds(
        Fairness, st.sampled_from(["weak", "strong"]), st.sampled_from([*labels, "l*", "*"])
    )
    return st.lists(one, max_size=3)


# An independent reference for LTL under fairness on small graphs -------------------------------


def reference_holds(graph: ExplicitGraph, formula: Formula, fairness: Sequence[Fairness]) -> bool:
    """Explicit product (networkx) of the graph with the automaton of !formula, then Streett
    emptiness by recursive SCC decomposition. Shares only the (separately tested) automaton
    with the checker."""
    aut = translate(Not(formula))
    full = frozenset(range(aut.acceptance_sets))
    prod = nx.MultiDiGraph()

    def succ(s: str) -> list[tuple[str, str]]:
        return list(graph.succ[s]) or [(STUTTER, s)]

    todo = [(s, q) for s in graph.initial for q in aut.initial]
    prod.add_nodes_from(todo)
    while todo:
        s, q = todo.pop()
        val = graph.props[s]
        for t in aut.transitions[q]:
            if not t.enabled(val):
                continue
            for label, s2 in succ(s):
                node = (s2, t.target)
                if node not in prod:
                    prod.add_node(node)
                    todo.append(node)
                prod.add_edge((s, q), node, label=label, acc=t.acc)

    def enabled(s: str, f: Fairness) -> bool:
        return any(f.matches(lb) for lb, _ in succ(s))

    work = [set(prod.nodes)]
    while work:
        part = work.pop()
        sub = prod.subgraph(part)
        for comp in nx.strongly_connected_components(sub):
            inner = [(u, v, d) for u, v, d in sub.edges(data=True) if u in comp and v in comp]
            if not inner:
                continue
            acc = frozenset().union(*(d["acc"] for _, _, d in inner))
            if acc < full:
                continue
            taken = {d["label"] for _, _, d in inner}
            ok = True
            remove: set[tuple[str, int]] = set()
            for f in fairness:
                is_taken = any(f.matches(lb) for lb in taken)
                if is_taken:
                    continue
                en = [n for n in comp if enabled(n[0], f)]
                if f.kind == "weak" and len(en) == len(comp):
                    ok = False
                if f.kind == "strong" and en:
                    remove |= set(en)
            if not ok:
                continue
            if not remove:
                return False  # a fair accepting cycle exists: the formula is violated
            rest = set(comp) - remove
            if rest:
                work.append(rest)
    return True
