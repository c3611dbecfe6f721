"""Printing then parsing gives back the same AST, for terms, bodies, plans and programs."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings

from agentbox.lang.ast import (
    CodeTerm,
    Deed,
    DeedKind,
    Number,
    Plan,
    Program,
    RelExpr,
    RelOp,
    String,
    Struct,
    Term,
)
from agentbox.lang.order import sorted_annots
from agentbox.lang.parser import parse_body, parse_plan, parse_program, parse_term
from agentbox.lang.printer import format_term, print_body, print_plan, print_program

from . import strategies as S

SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@SETTINGS
@given(S.small_repr(S.terms)())
def test_terms_read_back(t: Term) -> None:
    text = format_term(t)
    assert parse_term(text) == t, text


@SETTINGS
@given(S.small_repr(S.bodies)(S.terms(4)))
def test_bodies_read_back(body: tuple) -> None:
    text = print_body(body)
    assert parse_body(text) == body, text


@SETTINGS
@given(S.small_repr(S.plans)())
def test_plans_read_back(p: Plan) -> None:
    text = print_plan(p)
    assert parse_plan(text) == p, text


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(S.small_repr(S.programs)())
def test_programs_read_back(program: Program) -> None:
    text = print_program(program)
    again = parse_program(text, resolve_includes=False)
    assert again == program, text
    assert print_program(again) == text


def test_plan_terms_in_annotations_keep_their_order_when_a_number_reads_back_as_int() -> None:
    """``0.0`` prints as ``0`` and reads back as the int: annotations that are plan terms are
    ordered by their terms' values, so the read-back program is the printed one."""
    as_float = Struct(
        "begin",
        annots=sorted_annots(
            [
                CodeTerm((Deed(DeedKind.DEL_ADD_BEL, Struct("n")), _unify(Number(0.0), Number(0)))),
                CodeTerm((Deed(DeedKind.DEL_ADD_BEL, Struct("n")), _unify(Number(0), String("")))),
            ]
        ),
    )
    text = format_term(as_float)
    assert parse_term(text) == as_float, text


def _unify(left: Term, right: Term) -> Deed:
    return Deed(DeedKind.CONSTRAINT, RelExpr(RelOp.UNIFY, left, right))
