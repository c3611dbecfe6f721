"""Rules added and removed by a plan body: ``+{ h :- b }`` and ``-{ h :- b }`` (Jason's
parser reads a rule in ``+``/``-`` as a belief change whose belief is the rule: the rule,
annotated ``source(self)``, goes into or out of the belief base)."""

from __future__ import annotations

from agentbox.lang.ast import DeedKind, Rule
from agentbox.lang.order import sorted_annots
from agentbox.semantics.beliefs import SOURCE_SELF, has_source
from agentbox.semantics.step import Step

__all__ = ["change_rule"]

_ADD = frozenset(
    {DeedKind.ADD_BEL, DeedKind.ADD_BEL_BEGIN, DeedKind.ADD_BEL_END, DeedKind.ADD_BEL_NEW_FOCUS}
)


def change_rule(step: Step, rule: Rule, kind: DeedKind) -> None:
    """Add (``+``, ``+<``: in front; ``+>``: at the end) or remove the rule."""
    head = rule.head
    if not has_source(head):
        head = head.with_annots(sorted_annots((*head.annots, SOURCE_SELF)))
    rule = Rule(head, rule.body, rule.loc)
    bb = step.beliefs
    if kind in _ADD:
        step.set_beliefs(bb.add_rule(rule, at_end=kind is DeedKind.ADD_BEL_END))
    else:
        step.set_beliefs(bb.remove_rule(rule))
