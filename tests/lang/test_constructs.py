"""One test per construct of the Jason dialect, asserting the AST the parser builds."""

from __future__ import annotations

import pytest

from agentbox.lang.ast import (
    NIL,
    And,
    ArithOp,
    BinOp,
    CodeTerm,
    Deed,
    DeedKind,
    Directive,
    For,
    Fork,
    Goal,
    If,
    ListTerm,
    Not,
    Number,
    Or,
    Plan,
    RelExpr,
    RelOp,
    Rule,
    String,
    Struct,
    Trigger,
    TriggerOp,
    TriggerType,
    UnaryMinus,
    Var,
    While,
    atom,
)
from agentbox.lang.parser import parse_body, parse_plan, parse_program, parse_term

a, b, c = atom("a"), atom("b"), atom("c")
X, Y, T = Var("X"), Var("Y"), Var("T")


def items(text: str) -> tuple:
    return parse_program(text, resolve_includes=False).items


def body1(text: str) -> Deed:
    (f,) = parse_body(text)
    assert isinstance(f, Deed)
    return f


# ---- lexical ---------------------------------------------------------------------------------


def test_comments_are_ignored() -> None:
    assert items("// line\np. /* block\n spanning */ q. // end") == (atom("p"), atom("q"))


def test_plain_quoted_and_dotted_atoms() -> None:
    """A quoted atom keeps its quotes, as Jason 3.3's parser does (AS2JavaParser.jj: the
    ATOM token's image is the functor), so 'abc' is not abc (probe p06_quoted_eq). This
    test used to say the quotes only delimit; Jason contradicts it."""
    assert parse_term("hello") == atom("hello")
    assert parse_term("'Hello world'") == Struct("'Hello world'")
    assert parse_term("'abc'") == atom("'abc'") != atom("abc")
    assert parse_term("'a.b'(1)") == Struct("'a.b'", (Number(1),))  # no internal action
    assert parse_term(".print") == Struct(".print")
    assert parse_term("math.sqrt(4)") == Struct("math.sqrt", (Number(4),))
    assert parse_term("pkg.ia(X)").is_internal  # type: ignore[attr-defined]


def test_variables_named_and_anonymous() -> None:
    assert parse_term("X") == X
    assert parse_term("Xs_1") == Var("Xs_1")
    assert parse_term("_") == Var("_")
    assert parse_term("_X") == Var("_X")
    assert Var("_").anonymous and Var("_X").anonymous and not X.anonymous


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("0", 0),
        ("42", 42),
        ("3.14", 3.14),
        (".5", 0.5),
        ("1e3", 1000.0),
        ("1.5E-2", 0.015),
        ("2e+2", 200.0),
    ],
)
def test_numbers(text: str, value: float) -> None:
    n = parse_term(text)
    assert n == Number(value)
    assert type(n.value) is type(value)  # type: ignore[attr-defined]


def test_integers_stay_integers_and_negatives_fold() -> None:
    assert type(parse_term("7").value) is int  # type: ignore[attr-defined]
    assert parse_term("-3") == Number(-3)
    assert parse_term("-X") == UnaryMinus(X)


def test_strings_with_escapes() -> None:
    """Jason's parser (AS2JavaParser.jj, ``string()``) replaces only ``\\n`` and ``\\"``;
    every other backslash stays (probe p05_printing: "a \\\\ b" prints a \\\\ b). This test
    used to expect Java-style escapes (``\\t``, ``\\\\``, octal); Jason contradicts it."""
    assert parse_term('"plain"') == String("plain")
    assert parse_term(r'"a\nb\t\"q\"\\"') == String('a\nb\\t"q"\\\\')
    assert parse_term(r'"\101"') == String("\\101")
    assert parse_term(r'"x\\ny"') == String("x\\\ny")  # the \n of \\n is a newline


# ---- terms -----------------------------------------------------------------------------------


def test_lists_with_tails() -> None:
    assert parse_term("[]") == NIL
    assert parse_term("[a,b]") == ListTerm((a, b))
    assert parse_term("[a,b|T]") == ListTerm((a, b), T)
    assert parse_term("[a|[b,c]]") == ListTerm((a, b, c))
    assert parse_term("[[a],[]]") == ListTerm((ListTerm((a,)), NIL))


def test_structures_with_annotations_sorted() -> None:
    t = parse_term("p(X)[source(self),a]")
    assert t == Struct("p", (X,), (a, Struct("source", (atom("self"),))))
    assert parse_term("p[b,a,a]") == Struct("p", (), (a, b))


def test_strong_negation() -> None:
    assert parse_term("~p(a)") == Struct("p", (a,), negated=True)
    assert parse_term("~X") == Var("X", negated=True)


def test_namespaces() -> None:
    assert parse_term("ns::p") == Struct("p", ns=atom("ns"))
    assert parse_term("NS::p") == Struct("p", ns=Var("NS"))
    assert parse_term("default::p") == atom("p")
    assert parse_term("::p") == Struct("p", ns=atom("this_ns"))
    assert parse_term("ns::~p") == Struct("p", negated=True, ns=atom("ns"))


# ---- program items -----------------------------------------------------------------------------


def test_beliefs_and_rules() -> None:
    assert items("p(a). ~q.") == (Struct("p", (a,)), Struct("q", negated=True))
    (r,) = items("h(X) :- p(X) & not q(X).")
    assert r == Rule(Struct("h", (X,)), And(Struct("p", (X,)), Not(Struct("q", (X,)))))


def test_initial_goals() -> None:
    assert items("!start. !go(a).") == (Goal(atom("start")), Goal(Struct("go", (a,))))


def test_directives() -> None:
    (inc,) = items('{ include("lib.asl") }')
    assert inc == Directive("include", (String("lib.asl"),))
    (reg,) = items('{ register_function("search.h",2,"h") }')
    assert reg == Directive("register_function", (String("search.h"), Number(2), String("h")))
    (blk,) = items("{ begin namespace(n, local) } k. +!g. { end }")
    assert blk.name == "namespace" and blk.args == (atom("n"), atom("local"))
    assert blk.items == (atom("k"), Plan(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, atom("g"))))


# ---- plans -----------------------------------------------------------------------------------


def test_plan_label_annotations_context_and_body() -> None:
    p = parse_plan("@l1[atomic,priority(2)] +!g(X) : c(X) & X > 1 <- a; b.")
    assert p.label == "l1"
    assert p.annots == (atom("atomic"), Struct("priority", (Number(2),)))
    assert p.trigger == Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, Struct("g", (X,)))
    assert p.context == And(Struct("c", (X,)), RelExpr(RelOp.GT, X, Number(1)))
    assert p.body == (Deed(DeedKind.ACTION, a), Deed(DeedKind.ACTION, b))


def test_annotation_only_label() -> None:
    p = parse_plan("@[atomic] +b <- a.")
    assert p.label is None and p.annots == (atom("atomic"),)


@pytest.mark.parametrize(
    ("text", "op", "kind"),
    [
        ("+b", TriggerOp.ADD, TriggerType.BELIEF),
        ("-b", TriggerOp.DEL, TriggerType.BELIEF),
        ("+!b", TriggerOp.ADD, TriggerType.ACHIEVE),
        ("-!b", TriggerOp.DEL, TriggerType.ACHIEVE),
        ("+?b", TriggerOp.ADD, TriggerType.TEST),
        ("-?b", TriggerOp.DEL, TriggerType.TEST),
        ("^!b", TriggerOp.GOAL_STATE, TriggerType.ACHIEVE),
    ],
)
def test_triggers(text: str, op: TriggerOp, kind: TriggerType) -> None:
    assert parse_plan(text + ".").trigger == Trigger(op, kind, b)


def test_plan_without_context_or_body_and_leading_true() -> None:
    p = parse_plan("+!g.")
    assert p.context is None and p.body == ()
    assert parse_plan("+!g : true <- true.").context == atom("true")
    assert parse_plan("+!g <- true; a.").body == (Deed(DeedKind.ACTION, a),)


def test_goal_condition_and_subplans() -> None:
    (p,) = items("+!g <: done <- a. { +!h <- b. }")
    assert p.goal_condition == atom("done")
    assert p.subplans == (
        Plan(
            Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, atom("h")),
            None,
            (Deed(DeedKind.ACTION, b),),
        ),
    )


# ---- body formulas -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("move(up)", DeedKind.ACTION),
        ("!g", DeedKind.ACHIEVE),
        ("!!g", DeedKind.ACHIEVE_NEW_FOCUS),
        ("?g", DeedKind.TEST),
        ("+g", DeedKind.ADD_BEL),
        ("++g", DeedKind.ADD_BEL_NEW_FOCUS),
        ("+<g", DeedKind.ADD_BEL_BEGIN),
        ("+>g", DeedKind.ADD_BEL_END),
        ("-g", DeedKind.DEL_BEL),
        ("--g", DeedKind.DEL_BEL_NEW_FOCUS),
        ("-+g", DeedKind.DEL_ADD_BEL),
    ],
)
def test_simple_body_formulas(text: str, kind: DeedKind) -> None:
    d = body1(text)
    assert d.kind is kind
    assert d.term == (Struct("move", (atom("up"),)) if kind is DeedKind.ACTION else atom("g"))


def test_internal_actions_and_constraints() -> None:
    assert body1('.print("x", X)') == Deed(
        DeedKind.INTERNAL_ACTION, Struct(".print", (String("x"), X))
    )
    assert body1("X = Y + 1") == Deed(
        DeedKind.CONSTRAINT, RelExpr(RelOp.UNIFY, X, BinOp(ArithOp.ADD, Y, Number(1)))
    )
    assert body1("(X > 3)") == Deed(DeedKind.CONSTRAINT, RelExpr(RelOp.GT, X, Number(3)))
    assert body1("(X + 1) > 3").term == RelExpr(
        RelOp.GT, BinOp(ArithOp.ADD, X, Number(1)), Number(3)
    )


@pytest.mark.parametrize(
    ("text", "expr"),
    [
        ("(-1) > 5", RelExpr(RelOp.GT, Number(-1), Number(5))),
        ("(-1 > 5)", RelExpr(RelOp.GT, Number(-1), Number(5))),
        (
            "(-2) div 5 > 9",
            RelExpr(RelOp.GT, BinOp(ArithOp.INTDIV, Number(-2), Number(5)), Number(9)),
        ),
        (
            "(X + 1) * 2 > 3",
            RelExpr(
                RelOp.GT,
                BinOp(ArithOp.MUL, BinOp(ArithOp.ADD, X, Number(1)), Number(2)),
                Number(3),
            ),
        ),
        ("((X + 1)) > 3", RelExpr(RelOp.GT, BinOp(ArithOp.ADD, X, Number(1)), Number(3))),
        ("(-X) > 3", RelExpr(RelOp.GT, UnaryMinus(X), Number(3))),
        ("(+X) > 3", RelExpr(RelOp.GT, X, Number(3))),
        (
            "(-math.abs(X)) < 2",
            RelExpr(RelOp.LT, UnaryMinus(Struct("math.abs", (X,))), Number(2)),
        ),
        ("-(X) < 2", RelExpr(RelOp.LT, UnaryMinus(X), Number(2))),
        (
            "-X + 1 > 0",
            RelExpr(RelOp.GT, BinOp(ArithOp.ADD, UnaryMinus(X), Number(1)), Number(0)),
        ),
    ],
)
def test_a_body_formula_may_be_an_expression_starting_with_a_parenthesis_or_sign(
    text: str, expr: RelExpr
) -> None:
    """As Jason's ``body_formula`` (AS2JavaParser.jj): whatever after '(' reads as a logical
    expression is one, so ``(-1) > 5`` is a constraint, not a group holding ``-1``."""
    assert body1(text) == Deed(DeedKind.CONSTRAINT, expr)


def test_signs_before_literals_stay_belief_changes() -> None:
    assert body1("-b") == Deed(DeedKind.DEL_BEL, b)
    assert body1("(+b)") == Deed(DeedKind.ADD_BEL, b)
    assert parse_body("(-b; +c)") == (Deed(DeedKind.DEL_BEL, b), Deed(DeedKind.ADD_BEL, c))
    assert body1("-b[x]") == Deed(DeedKind.DEL_BEL, Struct("b", (), (atom("x"),)))


def test_test_goal_with_formula() -> None:
    assert body1("?(a & b)") == Deed(DeedKind.TEST, And(a, b))


def test_if_elif_else() -> None:
    (f,) = parse_body("if (X > 1) { a } elif (X == 1) { b; c } else { }")
    assert f == If(
        (
            (RelExpr(RelOp.GT, X, Number(1)), (Deed(DeedKind.ACTION, a),)),
            (RelExpr(RelOp.EQ, X, Number(1)), (Deed(DeedKind.ACTION, b), Deed(DeedKind.ACTION, c))),
        ),
        (),
    )
    (g,) = parse_body("if (p) { a }")
    assert g == If(((atom("p"), (Deed(DeedKind.ACTION, a),)),), None)


def test_while_and_for() -> None:
    assert parse_body("while (p(X)) { -p(X) }") == (
        While(Struct("p", (X,)), (Deed(DeedKind.DEL_BEL, Struct("p", (X,))),)),
    )
    (f,) = parse_body("for (.member(X, [a,b])) { .print(X) }")
    assert isinstance(f, For) and f.condition == Struct(".member", (X, ListTerm((a, b))))


def test_statements_need_no_separator() -> None:
    body = parse_body("if (p) { a } b")
    assert len(body) == 2 and body[1] == Deed(DeedKind.ACTION, b)


def test_fork_operators_and_precedence() -> None:
    (f,) = parse_body("!a ||| !b |&| !c")
    ga, gb, gc = (Deed(DeedKind.ACHIEVE, t) for t in (a, b, c))
    assert f == Fork("or", ((ga,), (Fork("and", ((gb,), (gc,))),)))
    (g,) = parse_body("(!a; !b) |&| !c")
    assert g == Fork("and", ((ga, gb), (gc,)))


def test_groups_flatten_into_the_body() -> None:
    assert parse_body("a; (b; c); a") == tuple(Deed(DeedKind.ACTION, t) for t in (a, b, c, a))


# ---- expressions ------------------------------------------------------------------------------


def test_arithmetic_operators_and_precedence() -> None:
    assert parse_term("1 + 2 * 3") == BinOp(
        ArithOp.ADD, Number(1), BinOp(ArithOp.MUL, Number(2), Number(3))
    )
    assert parse_term("8 - 2 - 1") == BinOp(
        ArithOp.SUB, BinOp(ArithOp.SUB, Number(8), Number(2)), Number(1)
    )
    assert parse_term("2 ** 3 ** 2") == BinOp(
        ArithOp.POW, Number(2), BinOp(ArithOp.POW, Number(3), Number(2))
    )
    assert parse_term("-X ** 2") == BinOp(ArithOp.POW, UnaryMinus(X), Number(2))
    assert parse_term("X div 2 mod 3") == BinOp(
        ArithOp.MOD, BinOp(ArithOp.INTDIV, X, Number(2)), Number(3)
    )
    assert parse_term("X / (Y + 1)") == BinOp(ArithOp.DIV, X, BinOp(ArithOp.ADD, Y, Number(1)))


@pytest.mark.parametrize("op", list(RelOp))
def test_relational_operators(op: RelOp) -> None:
    assert parse_term(f"X {op.value} Y") == RelExpr(op, X, Y)


def test_logical_operators_and_precedence() -> None:
    # | < & < not < relational < arithmetic
    assert parse_term("a | b & c") == Or(a, And(b, c))
    assert parse_term("not a & b") == And(Not(a), b)
    assert parse_term("not X > 1 + 1") == Not(
        RelExpr(RelOp.GT, X, BinOp(ArithOp.ADD, Number(1), Number(1)))
    )
    assert parse_term("a & b & c") == And(a, And(b, c))
    assert parse_term("(not a) + 1") == BinOp(ArithOp.ADD, Not(a), Number(1))


def test_plan_terms() -> None:
    t = parse_term("{ @l +!g(X) : c <- a; !h }")
    assert isinstance(t, CodeTerm) and isinstance(t.code, Plan) and t.code.label == "l"
    assert parse_term("{ +!g }") == CodeTerm(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, atom("g")))
    assert parse_term("{ +b }") == CodeTerm((Deed(DeedKind.ADD_BEL, b),))
    assert parse_term("{ +b <- a }") == CodeTerm(
        Plan(Trigger(TriggerOp.ADD, TriggerType.BELIEF, b), None, (Deed(DeedKind.ACTION, a),))
    )
    assert parse_term("{ p(X) :- q(X) }") == CodeTerm(Rule(Struct("p", (X,)), Struct("q", (X,))))
    assert parse_term("{}") == CodeTerm(())


def test_locations_are_kept_but_ignored_by_equality() -> None:
    p1 = parse_program("p(a).\n+!g <- b.", "one.asl")
    p2 = parse_program("p(a).   +!g   <-   b.", "two.asl")
    assert p1 == p2
    plan = p1.items[1]
    assert plan.loc.file == "one.asl" and (plan.loc.line, plan.loc.column) == (2, 1)
    assert plan.body[0].loc.column == 8
