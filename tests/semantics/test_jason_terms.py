"""Terms as Jason 3.3 has them: the standard order, numbers as Java doubles, strings and quoted
atoms (probes p02-p06 of the conformance corpus pin the same facts down)."""

from __future__ import annotations

import math

import pytest

from agentbox.lang.ast import ListTerm, Number, String, Struct, Var, atom
from agentbox.lang.order import order_key, sorted_annots
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_number, format_term, jason_text
from agentbox.semantics.terms import resolve, unify
from tests.semantics.harness import run


def _sorted(text: str) -> str:
    t = parse_term(text)
    assert isinstance(t, ListTerm)
    return jason_text(ListTerm(tuple(sorted(t.items, key=order_key))))


# ---- the standard order (Atom.compareTo, NumberTermImpl, StringTermImpl, ListTermImpl,
# VarTerm.compareTo) ----------------------------------------------------------------------------


def test_kinds_rank_numbers_strings_lists_literals_variables() -> None:
    assert (
        _sorted('[z, 3, "b", [2], f(a), 1.5, g(a,b), f(b), "a", [], Q, aa, -4, f(a,a)]')
        == '[-4,1.5,3,"a","b",[],[2],aa,f(a),f(a,a),f(b),g(a,b),z,Q]'
    )


def test_literals_by_functor_then_arguments_then_arity_then_annotations() -> None:
    assert _sorted("[p(2,b), p(1,z), p(2,a), p(10,a)]") == "[p(1,z),p(2,a),p(2,b),p(10,a)]"
    assert _sorted("[f(a,b), f(a), f]") == "[f,f(a),f(a,b)]"
    assert _sorted("[~a(1), b, a(1)[y], a(1)[x], a(1)]") == "[a(1),a(1)[x],a(1)[y],~a(1),b]"


def test_lists_element_by_element_a_prefix_first_a_variable_tail_last() -> None:
    assert _sorted("[[b], [a,b], [a], [], [a|T]]") == "[[],[a],[a,b],[a|T],[b]]"


def test_strings_compare_as_printed_quotes_included() -> None:
    # DefaultTerm.compareTo compares toString: '"a b"' < '"a"' since ' ' < '"'
    assert _sorted('["a", "a b", "ab"]') == '["a b","a","ab"]'


def test_named_variables_before_unnamed_ones() -> None:
    assert order_key(Var("Z")) < order_key(Var("_A")) < order_key(Var("#3"))
    assert order_key(Var("#3")) < order_key(Var("#12"))


def test_annotations_are_kept_sorted() -> None:
    annots = sorted_annots(parse_term(t) for t in ["zeta", "source(self)", "mid(3)", "alpha"])
    assert [format_term(a) for a in annots] == ["alpha", "mid(3)", "source(self)", "zeta"]


def test_belief_annotations_merge_into_a_sorted_set() -> None:
    r = run(
        """
        !g.
        +!g <- +c(1)[zeta]; +c(1)[alpha]; +c(1)[mid(3)]; +c(1)[mid(1)];
               .findall(A, c(1)[A], As); .print(As); X = e(1)[k,a,source(z)]; .print(X).
        """
    )
    assert r.outputs == ["[alpha,mid(1),mid(3),source(self),zeta]", "e(1)[a,k,source(z)]"]


def test_sets_queues_max_and_min_use_the_standard_order() -> None:
    r = run(
        """
        !g.
        +!g <- .max([3, a, "s", [1], f(x)], Mx); .min([3, a, "s", [1], f(x)], Mn);
               .set.create(S); .set.add_all(S, [k, 2, b(1), "t", a, 1]);
               .queue.create(Q, priority); .queue.add_all(Q, [c, 9, "x", b(2), 1]);
               .queue.remove(Q, H1); .queue.remove(Q, H2); .print(Mx, " ", Mn, " ", S, " ", H1, H2).
        """
    )
    assert r.outputs == ['f(x) 3 {1,2,"t",a,b(1),k} 19']


# ---- numbers: Java doubles (ArithExpr, NumberTermImpl.toString) -------------------------------


@pytest.mark.parametrize(
    ("expr", "printed"),
    [
        ("7.5 mod 2", "1.5"),
        ("-7 mod 3", "-1"),
        ("7 mod 0", "NaN"),
        ("-7 div 2", "-3"),
        ("7.9 div 2", "3"),
        ("10000000000 div 3", "715827882"),  # (int) casts clamp to 32 bits
        ("10/4", "2.5"),
        ("2**63", "9223372036854775807"),
        ("-(2**63)", "-9223372036854775808"),
        ("2**70", "1.1805916207174113E21"),
        ("2**53 + 1", "9007199254740992"),  # a double cannot hold 2**53 + 1
        ("20*20*20*20*20*20*20*20*20*20*20*20*20*20*20", "3.2768E19"),
        ("1000000*1000000", "1000000000000"),
        ("1.0e10", "10000000000"),
        ("-0.0", "0"),
        ("1/0", "Infinity"),
        ("-1/0", "-Infinity"),
        ("(-8) ** 0.5", "NaN"),
        ("0 ** -1", "Infinity"),
        ("2 ** 5000", "Infinity"),
        ("0.1+0.2", "0.30000000000000004"),
        ("1/3", "0.3333333333333333"),
        ("12345678901234567890", "1.2345678901234567E19"),
    ],
)
def test_arithmetic_is_java_doubles(expr: str, printed: str) -> None:
    value = resolve(parse_term(expr), {})
    assert isinstance(value, Number)
    assert format_number(value.value) == printed


def test_large_integers_become_the_double_they_round_to() -> None:
    assert Number(2**70).value == 2.0**70 and type(Number(2**70).value) is float
    assert type(Number(2**53).value) is int
    assert Number(10**400).value == math.inf
    assert Number(2**63) == Number(2**63 - 1)  # the same double


def test_double_to_string_picks_the_closest_two_digit_decimal() -> None:
    # Java's Double.toString: 4.9E-324 for Double.MIN_VALUE, 1.0E23 (not 9.999999999999999E22)
    assert format_number(5e-324) == "4.9E-324"
    assert format_number(1e23) == "1.0E23"
    assert format_number(1e7 + 0.5) == "1.00000005E7"
    assert format_number(1e-4) == "1.0E-4"


# ---- strings and quoted atoms (AS2JavaParser.jj: STRING, ATOM; StringTermImpl.toString) -------


def test_strings_keep_backslashes_and_print_as_they_are() -> None:
    r = run(
        r"""
        !g.
        +!g <- .print("a \\ b"); .print("tab\there"); .print("say \"hi\"");
               .print(f("x\\y")); .print(["s", 'q', a]).
        """
    )
    assert r.outputs == [r"a \\ b", r"tab\there", 'say "hi"', r'f("x\\y")', "[\"s\",'q',a]"]


def test_strings_read_back_from_their_source_text() -> None:
    for value in ['say "hi"', "two\nlines", r"a \\ b", r"back\\"]:
        assert parse_term(format_term(String(value))) == String(value)


def test_quoted_atoms_are_other_atoms_and_keep_their_quotes() -> None:
    quoted = parse_term("'abc'")
    assert quoted == Struct("'abc'") != atom("abc")
    assert unify(quoted, atom("abc"), {}) is None
    assert jason_text(parse_term("f('Big', b)")) == "f('Big',b)"
    r = run(
        """
        !g.
        +!g <- +'fact'(1); .term2string(g('A', "b"), S); .print(S); .print('a b', ' ', x);
               if (fact(1)) { .print(found) } else { .print(not_found) }.
        """
    )
    assert r.outputs == ["g('A',\"b\")", "'a b'' 'x", "not_found"]


def test_math_round_is_javas_long_rounding() -> None:
    # Math.round: halves up, exact near 0.5, saturating at the bounds of a long
    r = run(
        "!g. +!g <- .print([math.round(2.5), math.round(-2.5), math.round(0.49999999999999994),"
        " math.round(1e300), math.round(-1/0)])."
    )
    assert r.outputs == ["[3,-2,0,9223372036854775807,-9223372036854775808]"]
