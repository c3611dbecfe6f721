"""Static analysis of AgentSpeak agents (``agentbox lint``): names, contexts (with z3),
Agent in a Box priorities, and a structure report. The checks and their codes are the table
:data:`agentbox.lint.registry.CHECKS`; docs/lint.md describes each."""

from __future__ import annotations

from agentbox.lint.registry import CHECKS, Check, Finding, Severity
from agentbox.lint.run import lint_command, lint_sources, load_sources, selected_codes

__all__ = [
    "CHECKS",
    "Check",
    "Finding",
    "Severity",
    "lint_command",
    "lint_sources",
    "load_sources",
    "selected_codes",
]
