"""The AST as plain JSON data (``agentbox parse --json``): every node a dict with a ``type``.

Locations appear as ``"loc": [line, column]`` on nodes that came from text.
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import (
    And,
    BinOp,
    CodeTerm,
    Deed,
    Directive,
    For,
    Fork,
    Goal,
    If,
    ListTerm,
    Loc,
    Not,
    Number,
    Or,
    Plan,
    Program,
    RelExpr,
    Rule,
    String,
    Struct,
    Trigger,
    UnaryMinus,
    Var,
    While,
)

__all__ = ["to_json"]

JSON = dict[str, Any]


def _loc(node: Any, out: JSON) -> JSON:
    loc: Loc | None = getattr(node, "loc", None)
    if loc is not None:
        out["loc"] = [loc.line, loc.column]
    return out


def to_json(node: Any) -> Any:
    """A JSON-compatible rendering of any AST node, program, body or term."""
    if isinstance(node, tuple):
        return [to_json(x) for x in node]
    if isinstance(node, Program):
        return {"type": "program", "source": node.source, "items": to_json(node.items)}
    if isinstance(node, Struct):
        out: JSON = {"type": "struct", "functor": node.functor}
        if node.args:
            out["args"] = to_json(node.args)
        if node.annots:
            out["annots"] = to_json(node.annots)
        if node.negated:
            out["negated"] = True
        if node.ns is not None:
            out["ns"] = to_json(node.ns)
        return _loc(node, out)
    if isinstance(node, Var):
        out = {"type": "var", "name": node.name}
        if node.annots:
            out["annots"] = to_json(node.annots)
        if node.negated:
            out["negated"] = True
        if node.ns is not None:
            out["ns"] = to_json(node.ns)
        return _loc(node, out)
    if isinstance(node, Number):
        return _loc(node, {"type": "number", "value": node.value})
    if isinstance(node, String):
        return _loc(node, {"type": "string", "value": node.value})
    if isinstance(node, ListTerm):
        out = {"type": "list", "items": to_json(node.items)}
        if node.tail is not None:
            out["tail"] = to_json(node.tail)
        return _loc(node, out)
    if isinstance(node, BinOp | RelExpr):
        kind = "arith" if isinstance(node, BinOp) else "rel"
        return _loc(
            node,
            {
                "type": kind,
                "op": node.op.value,
                "left": to_json(node.left),
                "right": to_json(node.right),
            },
        )
    if isinstance(node, And | Or):
        kind = "and" if isinstance(node, And) else "or"
        return _loc(node, {"type": kind, "left": to_json(node.left), "right": to_json(node.right)})
    if isinstance(node, Not | UnaryMinus):
        kind = "not" if isinstance(node, Not) else "neg"
        return _loc(node, {"type": kind, "operand": to_json(node.operand)})
    if isinstance(node, CodeTerm):
        return _loc(node, {"type": "code", "code": to_json(node.code)})
    if isinstance(node, Trigger):
        return _loc(
            node,
            {
                "type": "trigger",
                "op": node.op.value,
                "kind": node.type.name.lower(),
                "literal": to_json(node.literal),
            },
        )
    if isinstance(node, Deed):
        return _loc(
            node, {"type": "deed", "kind": node.kind.name.lower(), "term": to_json(node.term)}
        )
    if isinstance(node, If):
        out = {
            "type": "if",
            "branches": [{"condition": to_json(c), "body": to_json(b)} for c, b in node.branches],
        }
        if node.else_body is not None:
            out["else"] = to_json(node.else_body)
        return _loc(node, out)
    if isinstance(node, While | For):
        kind = "while" if isinstance(node, While) else "for"
        return _loc(
            node, {"type": kind, "condition": to_json(node.condition), "body": to_json(node.body)}
        )
    if isinstance(node, Fork):
        return _loc(
            node,
            {"type": "fork", "join": node.join, "branches": [to_json(b) for b in node.branches]},
        )
    if isinstance(node, Plan):
        out = {"type": "plan"}
        if node.label is not None:
            out["label"] = node.label if isinstance(node.label, str) else to_json(node.label)
        if node.annots:
            out["annots"] = to_json(node.annots)
        out["trigger"] = to_json(node.trigger)
        if node.context is not None:
            out["context"] = to_json(node.context)
        if node.goal_condition is not None:
            out["goal_condition"] = to_json(node.goal_condition)
        out["body"] = to_json(node.body)
        if node.subplans:
            out["subplans"] = to_json(node.subplans)
        return _loc(node, out)
    if isinstance(node, Rule):
        return _loc(node, {"type": "rule", "head": to_json(node.head), "body": to_json(node.body)})
    if isinstance(node, Goal):
        return _loc(node, {"type": "goal", "literal": to_json(node.literal)})
    if isinstance(node, Directive):
        out = {"type": "directive", "name": node.name, "args": to_json(node.args)}
        if node.annots:
            out["annots"] = to_json(node.annots)
        if node.items is not None:
            out["items"] = to_json(node.items)
        if node.included is not None:
            out["included"] = to_json(node.included)
        return _loc(node, out)
    raise TypeError(f"not an AST node: {node!r}")
