"""The AgentSpeak language front end: grammar, AST, parser and printer."""

from agentbox.lang.ast import Loc, Plan, Program, Struct, Term
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import (
    parse_body,
    parse_file,
    parse_formula,
    parse_literal,
    parse_plan,
    parse_program,
    parse_term,
)

__all__ = [
    "AgentSpeakSyntaxError",
    "Loc",
    "Plan",
    "Program",
    "Struct",
    "Term",
    "parse_body",
    "parse_file",
    "parse_formula",
    "parse_literal",
    "parse_plan",
    "parse_program",
    "parse_term",
]
