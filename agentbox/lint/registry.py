"""The table of lint checks: one :class:`Check` per code, and the :class:`Finding` they report.

A new check is one entry in :data:`CHECKS` plus the function of its family module that reports
findings under its code. Codes by family: ``AB0xx`` input, ``AB1xx`` names, ``AB2xx`` contexts
(z3), ``AB3xx`` priorities (Agent in a Box).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

__all__ = ["CHECKS", "Check", "Finding", "Severity", "check_named"]


class Severity(StrEnum):
    """How much a finding matters: errors and warnings make ``agentbox lint`` exit 1 (2 for a
    file that cannot be read); information never changes the exit status."""

    ERROR = "error"
    WARNING = "warning"
    INFO = "info"


@dataclass(frozen=True)
class Check:
    """One kind of finding: its code, a short name, severity and a one-line summary."""

    code: str
    name: str
    severity: Severity
    summary: str


@dataclass(frozen=True)
class Finding:
    """One thing a check found, at ``file:line:col``."""

    code: str
    file: str
    line: int
    column: int
    message: str
    hint: str = ""
    extra: dict[str, object] = field(default_factory=dict, compare=False)

    @property
    def check(self) -> Check:
        return check_named(self.code)

    @property
    def severity(self) -> Severity:
        return self.check.severity


_ALL = [
    Check("AB001", "syntax-error", Severity.ERROR, "the file cannot be parsed"),
    Check(
        "AB101",
        "unknown-predicate",
        Severity.WARNING,
        "a predicate tested in a context or rule is never believed, added, perceived or derived",
    ),
    Check("AB102", "unhandled-goal", Severity.WARNING, "a goal is adopted that no plan handles"),
    Check(
        "AB103",
        "category-without-plan",
        Severity.WARNING,
        "a behaviour-category belief names a trigger no plan has",
    ),
    Check(
        "AB104",
        "quoted-atom",
        Severity.WARNING,
        "a quoted atom is compared with or unified against its plain form (never equal)",
    ),
    Check(
        "AB105",
        "belief-never-added",
        Severity.WARNING,
        "a +b plan for a belief that is only ever removed, never added",
    ),
    Check(
        "AB106",
        "unknown-plan-reference",
        Severity.WARNING,
        "a plan label or goal named in .drop_*/.succeed_goal/.fail_goal/.remove_plan that no plan has",
    ),
    Check(
        "AB107",
        "inert-box-behaviour",
        Severity.INFO,
        "a box behaviour tests a percept the model never gives, so it never runs",
    ),
    Check("AB201", "dead-plan", Severity.WARNING, "a plan whose context can never hold"),
    Check(
        "AB202",
        "shadowed-plan",
        Severity.WARNING,
        "an earlier plan for the same trigger applies whenever this one does (Jason's selection)",
    ),
    Check(
        "AB203",
        "shadowed-plan-priority",
        Severity.WARNING,
        "this plan is never chosen under the prioritised selection (specific before default)",
    ),
    Check(
        "AB204",
        "goal-gap",
        Severity.WARNING,
        "some input leaves no plan applicable for an achievement goal (and no -!g handles it)",
    ),
    Check(
        "AB205",
        "overlap",
        Severity.INFO,
        "two non-default plans for one trigger can both apply: the choice depends on their order",
    ),
    Check(
        "AB301",
        "atomic-adopts-lower",
        Severity.WARNING,
        "an atomic plan of a higher category adopts a goal of a lower category",
    ),
    Check("AB302", "safety-not-atomic", Severity.WARNING, "a safety plan is not atomic"),
    Check(
        "AB303",
        "movement-tests-safety",
        Severity.WARNING,
        "a movement plan tests a safety percept (the framework's job)",
    ),
    Check(
        "AB304",
        "category-twice",
        Severity.WARNING,
        "a trigger is ranked in two behaviour categories, or a category listed twice",
    ),
]

#: every check, by code
CHECKS: dict[str, Check] = {c.code: c for c in _ALL}


def check_named(code: str) -> Check:
    """The check with ``code`` (KeyError for an unknown code)."""
    return CHECKS[code]
