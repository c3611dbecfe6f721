"""Tree-to-AST callbacks for the grammar: one method per rule, run while lark parses.

Lark calls these bottom-up as it reduces (no parse tree is built), so each method receives its
children already turned into AST values or tokens. Checks that the grammar cannot express —
what Jason's parser rejects although it is well-formed — raise located errors here.
"""

from __future__ import annotations

from typing import Any, NoReturn

from lark import Transformer

from agentbox.lang.ast import (
    TRUE,
    And,
    ArithOp,
    BinOp,
    Body,
    CodeTerm,
    Deed,
    DeedKind,
    Directive,
    For,
    Fork,
    Formula,
    Goal,
    If,
    ListTerm,
    LiteralLoc,
    Loc,
    Not,
    Number,
    Or,
    Plan,
    RelExpr,
    RelOp,
    Rule,
    String,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    UnaryMinus,
    Var,
    While,
    atom,
)
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.lexer import Tok
from agentbox.lang.order import sorted_annots
from agentbox.lang.tails import join_annots

__all__ = ["Builder", "unescape"]

_THIS_NS = atom("this_ns")


def unescape(raw: str) -> str:
    """The value of a string literal's text between the quotes, as Jason's parser makes it:
    only ``\\n`` (a newline) and ``\\"`` (a quote) are replaced; any other backslash stays
    (``"a \\\\ b"`` is ``a \\\\ b``, ``"tab\\there"`` is ``tab\\there``)."""
    if "\\" not in raw:
        return raw
    return raw.replace("\\n", "\n").replace('\\"', '"')


def _number(text: str) -> int | float:
    if "." in text or "e" in text or "E" in text:
        return float(text)
    return int(text)


def _functor(text: str) -> str:
    """A functor as Jason's parser keeps it: a quoted atom's quotes are part of its name, so
    ``'abc'`` is another atom than ``abc`` and prints as ``'abc'``."""
    return text


_FORK_TOKENS = frozenset({"POR", "PAND"})


class Builder(Transformer[Tok, Any]):
    """Builds AST nodes; ``file`` and ``lines`` name and hold the text being parsed."""

    def __init__(self) -> None:
        super().__init__(visit_tokens=False)
        self.file = "<string>"
        self.lines: list[str] = []
        # ``not`` read as a prefix (not parenthesised): its scope is settled by ``_Climber``.
        self.prefix_nots: set[int] = set()
        # in a module (``include(F, ns)``), ``default::p`` is kept apart from ``p``
        self.keep_default_ns = False

    # ---- helpers ---------------------------------------------------------------------------

    def loc(self, tok: Tok) -> Loc:
        return Loc(self.file, tok.line or 0, tok.column or 0)

    def fail(self, message: str, loc: Loc | None) -> NoReturn:
        line = loc.line if loc else 0
        col = loc.column if loc else 0
        src = self.lines[line - 1] if 0 < line <= len(self.lines) else None
        raise AgentSpeakSyntaxError(message, self.file, line, col, src)

    # ---- programs --------------------------------------------------------------------------

    def start(self, c: list[Any]) -> tuple[Any, ...]:
        return tuple(c)

    def term_start(self, c: list[Any]) -> Term:
        return c[0]  # type: ignore[no-any-return]

    literal_start = term_start
    plan_start = term_start
    formula_start = term_start

    def body_start(self, c: list[Any]) -> Body:
        return self._body(c[0])

    def belief(self, c: list[Any]) -> Struct:
        lit = c[0]
        if isinstance(lit, Var):
            self.fail("a variable cannot be a belief", lit.loc)
        if lit.is_internal:
            self.fail(f"an internal action ('{lit.functor}') cannot be a belief", lit.loc)
        return lit  # type: ignore[no-any-return]

    def rule(self, c: list[Any]) -> Rule:
        head = self.belief([c[0]])
        return Rule(head, c[1], head.loc)

    def initial_goal(self, c: list[Any]) -> Goal:
        lit = c[1]
        if isinstance(lit, Var):
            self.fail("a variable cannot be an initial goal", lit.loc)
        return Goal(lit, self.loc(c[0]))

    def directive(self, c: list[Any]) -> Directive:
        name, args, annots = c[1]
        return Directive(name, args, annots, loc=self.loc(c[0]))

    def block_directive(self, c: list[Any]) -> Directive:
        name, args, annots = c[2]
        return Directive(name, args, annots, items=tuple(c[3:-2]), loc=self.loc(c[0]))

    def directive_call(self, c: list[Any]) -> tuple[str, tuple[Term, ...], tuple[Term, ...]]:
        args = c[1] if c[1] is not None else ()
        annots = sorted_annots(c[2].items) if c[2] is not None else ()
        return _functor(c[0].value), args, annots

    # ---- plans -----------------------------------------------------------------------------

    def plan(self, c: list[Any]) -> Plan:
        label_part, trigger, context, goal_cond, body, subplans = c
        label, annots, loc = label_part if label_part is not None else (None, (), trigger.loc)
        return Plan(
            trigger,
            context,
            _drop_leading_true(self._body(body)),
            label,
            annots,
            goal_cond,
            subplans if subplans is not None else (),
            loc,
        )

    def plan_label(self, c: list[Any]) -> tuple[str, tuple[Term, ...], Loc]:
        annots = sorted_annots(c[2].items) if c[2] is not None else ()
        return _functor(c[1].value), annots, self.loc(c[0])

    def plan_label_annots(self, c: list[Any]) -> tuple[None, tuple[Term, ...], Loc]:
        return None, sorted_annots(c[1].items), self.loc(c[0])

    def term_label(self, c: list[Any]) -> tuple[str, tuple[Term, ...], Loc]:
        return self.plan_label(c)

    def term_label_var(self, c: list[Any]) -> tuple[Var, tuple[Term, ...], Loc]:
        annots = sorted_annots(c[2].items) if c[2] is not None else ()
        return Var(c[1].value, loc=self.loc(c[1])), annots, self.loc(c[0])

    def trigger(self, c: list[Any]) -> Trigger:
        op_tok, type_tok, lit = c
        op = TriggerOp(op_tok.value)
        ttype = TriggerType(type_tok.value) if type_tok is not None else TriggerType.BELIEF
        if isinstance(lit, Struct) and lit.is_internal:
            self.fail(f"an internal action ('{lit.functor}') cannot be a trigger", lit.loc)
        return Trigger(op, ttype, lit, self.loc(op_tok))

    def trigger_op(self, c: list[Any]) -> Tok:
        return c[0]  # type: ignore[no-any-return]

    def trigger_type(self, c: list[Any]) -> Tok:
        return c[0]  # type: ignore[no-any-return]

    def subplans(self, c: list[Any]) -> tuple[Plan, ...]:
        return tuple(c[1:])

    # ---- bodies ----------------------------------------------------------------------------

    def plan_body(self, c: list[Any]) -> Any:
        # A body is kept raw (a list) until its use is known; see ``group``.
        return _RawBody(c)

    def _body(self, raw: Any) -> Body:
        if raw is None:
            return ()
        if type(raw) is not _RawBody:
            return raw  # type: ignore[no-any-return]
        out: list[Formula] = []
        for f in raw.items:
            if type(f) is tuple:
                out.extend(f)
            else:
                out.append(self._as_formula(f))
        return tuple(out)

    def _fork(self, join: str, c: list[Any]) -> Fork:
        branches = tuple(
            x if type(x) is tuple else (self._as_formula(x),)
            for x in c
            if not (isinstance(x, Tok) and x.type in _FORK_TOKENS)
        )
        first = branches[0][0] if branches[0] else None
        return Fork(join, branches, first.loc if first is not None else None)

    def body_term(self, c: list[Any]) -> Fork:
        return self._fork("or", c)

    def body_factor(self, c: list[Any]) -> Fork:
        return self._fork("and", c)

    def _deed(self, kind: DeedKind, tok: Tok, target: Term) -> Deed:
        if isinstance(target, Struct) and target.is_internal:
            self.fail(
                f"'{kind.value}' cannot be applied to the internal action '{target.functor}'",
                target.loc,
            )
        return Deed(kind, target, self.loc(tok))

    def achieve(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.ACHIEVE, c[0], c[1])

    def achieve_new_focus(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.ACHIEVE_NEW_FOCUS, c[0], c[1])

    def test_goal(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.TEST, c[0], c[1])

    def add_bel(self, c: list[Any]) -> Deed | _SignedLiteral:
        return self._signed(DeedKind.ADD_BEL, c[0], c[1])

    def add_bel_new_focus(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.ADD_BEL_NEW_FOCUS, c[0], c[2])

    def add_bel_begin(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.ADD_BEL_BEGIN, c[0], c[2])

    def add_bel_end(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.ADD_BEL_END, c[0], c[2])

    def del_bel(self, c: list[Any]) -> Deed | _SignedLiteral:
        return self._signed(DeedKind.DEL_BEL, c[0], c[1])

    def _signed(self, kind: DeedKind, tok: Tok, target: Term) -> Deed | _SignedLiteral:
        # '-f(X)' with f an arithmetic function ('-math.abs(X)') may yet be a signed operand
        # of a parenthesised expression, '(-math.abs(X)) < 2': decided where it is used
        if isinstance(target, Struct) and target.is_internal:
            return _SignedLiteral(kind, tok, target)
        return self._deed(kind, tok, target)

    def del_bel_new_focus(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.DEL_BEL_NEW_FOCUS, c[0], c[2])

    def del_add_bel(self, c: list[Any]) -> Deed:
        return self._deed(DeedKind.DEL_ADD_BEL, c[0], c[2])

    def expr_formula(self, c: list[Any]) -> _Expr:
        # Checked once its place is known: in a group followed by a relational operator an
        # arithmetic expression is fine, anywhere else it is not a body formula.
        return _Expr(c[0])

    def _as_formula(self, x: Any) -> Formula:
        if type(x) is not _Expr:
            if type(x) is _SignedLiteral:
                return self._deed(x.kind, x.tok, x.target)  # the error it is, in a body
            return x  # type: ignore[no-any-return]
        t = x.term
        tt = type(t)
        if tt is Struct:
            kind = DeedKind.INTERNAL_ACTION if "." in t.functor else DeedKind.ACTION  # type: ignore[attr-defined]
            return Deed(kind, t, t.loc)
        if tt is Var or tt is CodeTerm:
            return Deed(DeedKind.ACTION, t, t.loc)
        if tt is RelExpr:
            return Deed(DeedKind.CONSTRAINT, t, t.loc)
        what = {
            And: "a conjunction",
            Or: "a disjunction",
            Not: "a negation",
            BinOp: "an arithmetic expression",
            UnaryMinus: "an arithmetic expression",
            Number: "a number",
            String: "a string",
            ListTerm: "a list",
        }.get(tt, "this term")
        self.fail(
            f"{what} is not a body formula (expected an action, a goal, a query, a belief "
            "change or a relational expression)",
            t.loc,
        )

    def group(self, c: list[Any]) -> Body | _Expr:
        # '(' plan_body ')' then any operators: as Jason, what reads as an expression is one
        # ('(X + 1) > 3', '(-1) > 5', '((X)) < 2'); anything else is a parenthesised body.
        lpar, raw = c[0], c[1]
        if len(c) == 2:
            if len(raw.items) == 1 and type(raw.items[0]) is _Expr:
                return raw.items[0]  # its place decides, as for an expression without '('
            return self._body(raw)
        first = self._group_operand(raw)
        if first is None:
            self.fail("only an expression can be compared, not a plan body", self.loc(lpar))
        self.prefix_nots.discard(id(first))  # the parentheses close a prefix `not`
        return _Expr(_Climber([first, *c[2:]], self).parse())

    def _group_operand(self, raw: _RawBody) -> Term | None:
        """The expression a parenthesised body followed by an operator stands for: its only
        formula, read as an expression (``-X``/``+X`` there is a sign, not a belief change)."""
        if len(raw.items) != 1:
            return None
        x = raw.items[0]
        kind: DeedKind
        target: Term
        loc: Loc | None
        if type(x) is _Expr:
            return x.term
        if type(x) is _SignedLiteral:
            kind, target, loc = x.kind, x.target, self.loc(x.tok)
        elif type(x) is Deed and x.kind in (DeedKind.ADD_BEL, DeedKind.DEL_BEL):
            kind, target, loc = x.kind, x.term, x.loc
        else:
            return None
        return target if kind is DeedKind.ADD_BEL else UnaryMinus(target, loc)

    def signed_expr(self, c: list[Any]) -> _Expr:
        # a sign then what cannot be a belief ('-1 > X', '-(X) * 2'), or then a literal and an
        # operator ('-X + 1 > 0'): an expression
        return _Expr(_Climber([self.prefix(c[:2]), *c[2:]], self).parse())

    def if_stmt(self, c: list[Any]) -> If:
        # IF cond block elif_part* [ELSE block]: the optional part gives two placeholders
        branches = [(c[1], c[2])]
        branches.extend((e.condition, e.body) for e in c[3:-2])
        else_body = c[-1] if c[-2] is not None else None
        return If(tuple(branches), else_body, self.loc(c[0]))

    def elif_part(self, c: list[Any]) -> _Elif:
        return _Elif(c[1], c[2])

    def block(self, c: list[Any]) -> Body:
        return self._body(c[0])

    def while_stmt(self, c: list[Any]) -> While:
        return While(c[1], c[2], self.loc(c[0]))

    def for_stmt(self, c: list[Any]) -> For:
        return For(c[1], c[2], self.loc(c[0]))

    # ---- literals and terms ----------------------------------------------------------------

    def pred(self, c: list[Any]) -> Struct:
        ns, neg, tok, args, annots = c
        functor = _functor(tok.value)
        loc = self.loc(tok)
        internal = tok.type == "ATOM" and tok.value[0] != "'" and "." in functor
        if internal and annots is not None:
            self.fail(f"the internal action '{functor}' cannot have annotations", loc)
        if internal and neg is not None:
            self.fail(f"the internal action '{functor}' cannot be negated", loc)
        if ns is _DEFAULT_NS and not self.keep_default_ns:
            ns = None
        return Struct(
            functor,
            args if args is not None else (),
            join_annots(annots.items, annots.tail) if annots is not None else (),
            neg is not None,
            ns,
            loc,
        )

    def var_term(self, c: list[Any]) -> Var:
        ns, neg, tok, annots = c
        if ns is _DEFAULT_NS and not self.keep_default_ns:
            ns = None
        return Var(
            tok.value,
            join_annots(annots.items, annots.tail) if annots is not None else (),
            neg is not None,
            ns,
            self.loc(tok),
        )

    def true_literal(self, c: list[Any]) -> Struct:
        return Struct("true", loc=self.loc(c[0]))

    def false_literal(self, c: list[Any]) -> Struct:
        return Struct("false", loc=self.loc(c[0]))

    def namespace(self, c: list[Any]) -> Term:
        name = c[0].value
        if name == "default":
            return _DEFAULT_NS
        if name == "this_ns":
            return _THIS_NS
        return Struct(_functor(name), loc=self.loc(c[0]))

    def var_namespace(self, c: list[Any]) -> Var:
        return Var(c[0].value, loc=self.loc(c[0]))

    def this_namespace(self, c: list[Any]) -> Struct:
        return _THIS_NS

    def terms(self, c: list[Any]) -> tuple[Term, ...]:
        return tuple(c)

    def list_term(self, c: list[Any]) -> ListTerm:
        tail = c[-1]
        if isinstance(tail, Tok):
            tail = Var(tail.value, loc=self.loc(tail))
        items = tuple(x for x in c[:-1] if x is not None)
        return ListTerm(items, tail, items[0].loc if items else None)

    # ---- expressions -----------------------------------------------------------------------

    def prefix(self, c: list[Any]) -> Term:
        tok, t = c
        op = tok.type
        if op == "PLUS":
            return t  # type: ignore[no-any-return]
        if op == "MINUS":
            if type(t) is Number:
                return Number(-t.value, self.loc(tok))
            return UnaryMinus(t, self.loc(tok))
        n = Not(t, self.loc(tok))
        self.prefix_nots.add(id(n))
        return n

    def paren(self, c: list[Any]) -> Term:
        # Parentheses close the scope of a prefix `not` inside them.
        t = c[0]
        self.prefix_nots.discard(id(t))
        return t  # type: ignore[no-any-return]

    def log_expr(self, c: list[Any]) -> Term:
        return _Climber(c, self).parse()

    b_log_expr = log_expr
    list_item = log_expr

    def number(self, c: list[Any]) -> Number:
        tok = c[0]
        return Number(_number(tok.value), self.loc(tok))

    def string(self, c: list[Any]) -> String:
        tok = c[0]
        return String(unescape(tok.value[1:-1]), self.loc(tok))

    # ---- code as terms ---------------------------------------------------------------------

    def plan_term(self, c: list[Any]) -> CodeTerm:
        code = c[1] if c[1] is not None else ()
        return CodeTerm(code, self.loc(c[0]))

    def plan_term_content(self, c: list[Any]) -> Any:  # pragma: no cover - aliased away
        return c[0]

    def pt_plan(self, c: list[Any]) -> Plan | Trigger:
        if isinstance(c[0], tuple):  # label, trigger, context, body
            (label, annots, loc), trigger, context, body = c
        else:
            label, annots, loc = None, (), c[0].loc
            trigger, context, body = c
        if label is None and not annots and context is None and body is None:
            return trigger  # type: ignore[no-any-return]
        return Plan(trigger, context, self._body(body), label, annots, loc=loc)

    def pt_bel_plan(self, c: list[Any]) -> Plan:
        # op literal [context] [body]: the '<-' form has no context placeholder
        if len(c) == 3:
            op, lit, body = c
            context = None
        else:
            op, lit, context, body = c
        trigger = self.trigger([op, None, lit])
        return Plan(trigger, context, self._body(body), loc=self.loc(op))

    def pt_body(self, c: list[Any]) -> Body | Rule:
        raw, rule_body = c
        if rule_body is None:
            return self._body(raw)
        body = self._body(raw)
        if len(body) != 1 or not isinstance(body[0], Deed) or body[0].kind is not DeedKind.ACTION:
            self.fail("the head of a rule must be a literal", body[0].loc if body else None)
        head = body[0].term
        if not isinstance(head, Struct):
            self.fail("the head of a rule must be a literal", head.loc)
        return Rule(head, rule_body, head.loc)


def _drop_leading_true(body: Body | None) -> Body:
    """Jason reads ``<- true; b`` as ``<- b``: a leading ``true`` is no formula."""
    if not body:
        return ()
    first = body[0]
    if isinstance(first, Deed) and first.kind is DeedKind.ACTION and first.term == TRUE:
        return body[1:]
    return body


# Binding strength of binary operators by token type (higher binds tighter) and whether
# they group to the right. Relational operators (_REL) do not chain.
_OR, _AND, _NOT, _REL, _ADD, _MUL, _POW = range(1, 8)
_BINARY: dict[str, tuple[int, bool]] = {
    "VBAR": (_OR, True),
    "AMP": (_AND, True),
    **{t: (_REL, False) for t in ("LT", "LE", "GT", "GE", "EQEQ", "NEQ", "EQ", "UNIV")},
    "PLUS": (_ADD, False),
    "MINUS": (_ADD, False),
    "STAR": (_MUL, False),
    "SLASH": (_MUL, False),
    "DIV": (_MUL, False),
    "MOD": (_MUL, False),
    "POW": (_POW, True),
}


class _Climber:
    """Builds one expression from its flat ``operand op operand ...`` sequence by precedence
    climbing, giving a prefix ``not`` the scope Jason gives it (a relational expression)."""

    __slots__ = ("b", "items", "pos")

    def __init__(self, items: list[Any], builder: Builder) -> None:
        self.items = items
        self.pos = 0
        self.b = builder

    def parse(self) -> Term:
        return self.climb(self.operand(), 0)

    def operand(self) -> Term:
        t = self.items[self.pos]
        self.pos += 1
        return self.scoped(t)

    def scoped(self, t: Term) -> Term:
        if type(t) is Not and id(t) in self.b.prefix_nots:
            return Not(self.climb(self.scoped(t.operand), _REL), t.loc)
        return t

    def climb(self, left: Term, min_prec: int) -> Term:
        items = self.items
        while self.pos < len(items):
            tok = items[self.pos]
            prec, right_assoc = _BINARY[tok.type]
            if prec < min_prec:
                break
            self.pos += 1
            right = self.climb(self.operand(), prec if right_assoc else prec + 1)
            left = self.combine(tok, left, right)
            if prec == _REL and self.pos < len(items) and _BINARY[items[self.pos].type][0] == _REL:
                self.b.fail(
                    "relational operators do not chain (write a < b & b < c)",
                    self.b.loc(items[self.pos]),
                )
        return left

    def combine(self, tok: Tok, left: Term, right: Term) -> Term:
        kind = tok.type
        if kind == "VBAR":
            return Or(left, right, left.loc)
        if kind == "AMP":
            return And(left, right, left.loc)
        if kind in _REL_OPS:
            return RelExpr(_REL_OPS[kind], _literal(left), _literal(right), left.loc)
        return BinOp(_ARITH_OPS[kind], left, right, left.loc)


def _literal(t: Term) -> Term:
    """An atom operand of a relational expression, marked as one Jason keeps a literal (its
    ``rel_expr`` does not turn operands into ``Atom``s: see :class:`LiteralLoc`)."""
    if type(t) is Struct and t.is_atom:
        loc = t.loc
        where = LiteralLoc(loc.file, loc.line, loc.column) if loc else LiteralLoc("", 0, 0)
        return Struct(t.functor, (), (), False, None, where)
    return t


_REL_OPS = {
    "LT": RelOp.LT,
    "LE": RelOp.LE,
    "GT": RelOp.GT,
    "GE": RelOp.GE,
    "EQEQ": RelOp.EQ,
    "NEQ": RelOp.NE,
    "EQ": RelOp.UNIFY,
    "UNIV": RelOp.UNIV,
}
_ARITH_OPS = {
    "PLUS": ArithOp.ADD,
    "MINUS": ArithOp.SUB,
    "STAR": ArithOp.MUL,
    "SLASH": ArithOp.DIV,
    "DIV": ArithOp.INTDIV,
    "MOD": ArithOp.MOD,
    "POW": ArithOp.POW,
}

_EXPR_KINDS = frozenset({DeedKind.ACTION, DeedKind.INTERNAL_ACTION, DeedKind.CONSTRAINT})

# The default namespace, written ``default::p``; stored as ``ns=None`` (in a module being read,
# kept until agentbox.lang.namespaces has put the module's literals in its namespace).
_DEFAULT_NS = Struct("default")


class _Expr:
    """A body formula that is an expression, kept until its place in the body is known."""

    __slots__ = ("term",)

    def __init__(self, term: Term) -> None:
        self.term = term


class _SignedLiteral:
    """``+f(..)``/``-f(..)`` with ``f`` an internal function, at the start of a body formula:
    a sign in a parenthesised expression, else an error (no belief change of an action)."""

    __slots__ = ("kind", "target", "tok")

    def __init__(self, kind: DeedKind, tok: Tok, target: Struct) -> None:
        self.kind = kind
        self.tok = tok
        self.target = target


class _RawBody:
    """A plan body's items before they are checked and flattened into a :data:`Body`."""

    __slots__ = ("items",)

    def __init__(self, items: list[Any]) -> None:
        self.items = items


class _Elif:
    """An ``elif`` branch on its way into the enclosing :class:`If`."""

    __slots__ = ("body", "condition")

    def __init__(self, condition: Term, body: Body) -> None:
        self.condition = condition
        self.body = body
