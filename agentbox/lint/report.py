"""The structure report (``agentbox lint --report``): per trigger, its plans, context size,
subgoal fan-out and cyclomatic complexity, and the plan graph (trigger → subgoals) as text,
JSON and DOT — the metrics of the authors' AgentSpeakProperties tool.

Cyclomatic complexity of a trigger: one, plus one per extra plan (the choice between plans),
plus one per ``if``/``elif`` branch, loop and ``|`` in a context.
"""

from __future__ import annotations

from pathlib import Path

import networkx as nx

from agentbox.lang.ast import Body, For, Fork, If, Or, Plan, Term, While
from agentbox.lang.printer import print_trigger
from agentbox.lint.contexts import plan_groups
from agentbox.lint.index import Index, Source, context_literals, subgoals

__all__ = ["format_report", "plan_graph", "report_json", "trigger_metrics", "write_dot"]


def _ors(t: Term | None) -> int:
    if t is None:
        return 0
    if isinstance(t, Or):
        return 1 + _ors(t.left) + _ors(t.right)
    left, right = getattr(t, "left", None), getattr(t, "right", None)
    return sum(_ors(x) for x in (left, right, getattr(t, "operand", None)) if isinstance(x, Term))


def _decisions(body: Body) -> int:
    n = 0
    for f in body:
        if isinstance(f, If):
            n += len(f.branches)
            for _, b in f.branches:
                n += _decisions(b)
            if f.else_body:
                n += _decisions(f.else_body)
        elif isinstance(f, While | For):
            n += 1 + _decisions(f.body)
        elif isinstance(f, Fork):
            n += len(f.branches) - 1 + sum(_decisions(b) for b in f.branches)
    return n


def _trigger_name(p: Plan) -> str:
    return print_trigger(p.trigger)


def _group_name(plans: list[Plan]) -> str:
    t = plans[0].trigger
    lit = t.literal
    arity = len(getattr(lit, "args", ()))
    return f"{t.op.value}{t.type.value}{getattr(lit, 'functor', '?')}/{arity}"


def trigger_metrics(ix: Index) -> list[dict[str, object]]:
    """One row per trigger: plans, context size, fan-out, complexity, subgoals."""
    rows = []
    for plans in plan_groups(ix).values():
        goals = sorted({f"+!{g.functor}/{len(g.args)}" for p in plans for g, _ in subgoals(p)})
        ctx = sum(len(list(context_literals(p.context))) for p in plans)
        cc = len(plans) + sum(_decisions(p.body) + _ors(p.context) for p in plans)
        rows.append(
            {
                "trigger": _group_name(plans),
                "plans": len(plans),
                "context_size": ctx,
                "fan_out": len(goals),
                "complexity": cc,
                "subgoals": goals,
            }
        )
    return rows


def plan_graph(ix: Index) -> nx.DiGraph:
    """Triggers as nodes, an edge from a trigger to each goal its plans adopt."""
    g = nx.DiGraph()
    for row in trigger_metrics(ix):
        g.add_node(row["trigger"], plans=row["plans"])
        for sub in row["subgoals"]:  # type: ignore[attr-defined]
            g.add_edge(row["trigger"], sub)
    return g


def _dot(name: str, g: nx.DiGraph) -> str:
    lines = [f'digraph "{name}" {{', "  rankdir=LR;"]
    for n, data in sorted(g.nodes(data=True)):
        label = f"{n}\\n{data.get('plans', 0)} plan(s)"
        lines.append(f'  "{n}" [label="{label}"];')
    for a, b in sorted(g.edges()):
        lines.append(f'  "{a}" -> "{b}";')
    lines.append("}")
    return "\n".join(lines) + "\n"


def write_dot(sources: list[Source], file: str) -> None:
    """The plan graph of every agent, as DOT (one digraph per agent)."""
    Path(file).write_text("".join(_dot(s.name, plan_graph(Index(s))) for s in sources))


def report_json(sources: list[Source]) -> list[dict[str, object]]:
    out: list[dict[str, object]] = []
    for s in sources:
        ix = Index(s)
        g = plan_graph(ix)
        out.append(
            {
                "agent": s.name,
                "triggers": trigger_metrics(ix),
                "graph": {"nodes": sorted(g.nodes()), "edges": sorted(g.edges())},
                "cycles": [list(c) for c in nx.simple_cycles(g)][:20],
            }
        )
    return out


def format_report(sources: list[Source]) -> str:
    """The report as text: a table per agent, then the plan graph as indented lines."""
    out = []
    for s in sources:
        ix = Index(s)
        rows = trigger_metrics(ix)
        out.append(f"agent {s.name}: {len(ix.plans)} plans, {len(rows)} triggers")
        width = max([len(str(r["trigger"])) for r in rows] + [7])
        out.append(f"  {'trigger':<{width}}  plans  context  fan-out  complexity")
        for r in rows:
            out.append(
                f"  {r['trigger']!s:<{width}}  {r['plans']:>5}  {r['context_size']:>7}  "
                f"{r['fan_out']:>7}  {r['complexity']:>10}"
            )
        out.append("  plan graph:")
        for r in rows:
            if r["subgoals"]:
                out.append(f"    {r['trigger']} -> {', '.join(r['subgoals'])}")  # type: ignore[arg-type]
    return "\n".join(out) + "\n"
