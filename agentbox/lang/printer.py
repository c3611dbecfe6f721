"""Canonical AgentSpeak text for the AST: ``parse(print(p)) == p`` for every program.

Terms print in Jason's compact style (``p(a,b)[source(self)]``, ``[1,2|T]``, numbers as Jason
prints them), operators with spaces and only the parentheses precedence needs; plans print one
body formula per line, as Jason programs are usually laid out.

:func:`jason_text` is the text Jason itself gives a term at run time (its ``toString``: what
``.print`` shows, what ``.term2string`` makes): the same, except that every relational, logical
and arithmetic expression is in parentheses as Jason's ``BinaryStructure`` and ``ArithExpr``
write them — ``(5 > 10)``, ``(a & b)``, ``not (a)``, ``(X+1)``, ``(-X)``. It reads back as the
same term too.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from decimal import Decimal

from agentbox.lang.ast import (
    And,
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
    Item,
    ListTerm,
    Not,
    Number,
    Or,
    Plan,
    Program,
    RelExpr,
    Rule,
    String,
    Struct,
    Term,
    Trigger,
    UnaryMinus,
    Var,
    While,
)
from agentbox.lang.tails import split_tail

__all__ = [
    "format_number",
    "format_term",
    "jason_text",
    "print_body",
    "print_item",
    "print_plan",
    "print_program",
    "print_trigger",
]

_PLAIN_ATOM = re.compile(r"(?:[a-z]|\.[A-Za-z0-9_])(?:[A-Za-z0-9_]|\.[A-Za-z0-9_])*\Z")
# Names the lexer reads as keywords; as atoms they need quotes (true and false are atoms anyway).
_KEYWORDS = frozenset({"if", "elif", "else", "for", "while", "not", "div", "mod"})

# Binding strength of each expression form; higher binds tighter.
_OR, _AND, _NOT, _REL, _ADD, _MUL, _POW, _UNARY, _ATOMIC = range(9)
_ARITH_PREC = {"+": _ADD, "-": _ADD, "*": _MUL, "/": _MUL, "div": _MUL, "mod": _MUL, "**": _POW}


_LONG = 1 << 63  # Java's long: -2**63 .. 2**63 - 1


def format_number(value: int | float) -> str:
    """A number as Jason prints it (``NumberTermImpl.toString``): a value equal to the Java
    ``long`` ``Math.round`` gives (saturating: ``2**63`` prints ``9223372036854775807``) is
    that long, others are Java's ``Double.toString`` (``0.5``, ``1.0E-5``, ``3.2768E19``)."""
    if type(value) is int and -_LONG <= value < _LONG:
        return str(value)
    v = float(value)
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "Infinity" if v > 0 else "-Infinity"
    if v == math.floor(v) and -_LONG <= v <= _LONG:
        return str(min(int(v), _LONG - 1))
    sign, digits, exp = Decimal(repr(v)).as_tuple()
    ds = "".join(map(str, digits)).rstrip("0") or "0"
    if len(ds) == 1:  # Java takes the closest 2-digit decimal when 1 digit would do
        closer = f"{v:.1e}"
        if float(closer) == v:
            sign, digits, exp = Decimal(closer).as_tuple()
            ds = "".join(map(str, digits)).rstrip("0") or "0"
    point = len(digits) + int(exp)  # position of the decimal point in `digits`
    s = "-" if sign else ""
    if 1e-3 <= abs(v) < 1e7:
        if point <= 0:
            return f"{s}0.{'0' * -point}{ds}"
        if point >= len(ds):
            return f"{s}{ds}{'0' * (point - len(ds))}.0"
        return f"{s}{ds[:point]}.{ds[point:]}"
    mantissa = ds[0] + "." + (ds[1:] or "0")
    return f"{s}{mantissa}E{point - 1}"


def _quote_atom(name: str) -> str:
    # a quoted atom's quotes are part of its name, as in Jason ('abc' is not abc)
    if name.startswith("'") or (_PLAIN_ATOM.match(name) and name not in _KEYWORDS):
        return name
    return "'" + name + "'"


def _quote_string(value: str) -> str:
    """A string as source text that reads back as ``value``: Jason's parser replaces only
    ``\\n`` and ``\\"`` (``agentbox.lang.builder.unescape``), so only those are escaped."""
    if '"' in value or "\n" in value:
        value = value.replace('"', '\\"').replace("\n", "\\n")
    return '"' + value + '"'


def format_term(t: Term) -> str:
    """The text of a term, as it would be written in a program."""
    return _term(t, _OR)


def _prec(t: Term) -> int:
    tt = type(t)
    if tt is Or:
        return _OR
    if tt is And:
        return _AND
    if tt is Not:
        return _NOT
    if tt is RelExpr:
        return _REL
    if tt is BinOp:
        return _ARITH_PREC[t.op.value]  # type: ignore[attr-defined]
    if tt is UnaryMinus:
        return _UNARY
    if tt is Number and t.value < 0:  # type: ignore[attr-defined]
        return _UNARY
    return _ATOMIC


def _term(t: Term, ctx: int) -> str:
    """``t`` printed where an expression binding at least as tightly as ``ctx`` is needed."""
    p = _prec(t)
    s = _bare(t)
    return s if p >= ctx else f"({s})"


def _bare(t: Term) -> str:
    tt = type(t)
    if tt is Struct:
        return _struct(t)  # type: ignore[arg-type]
    if tt is Var:
        return _var(t)  # type: ignore[arg-type]
    if tt is Number:
        return format_number(t.value)  # type: ignore[attr-defined]
    if tt is String:
        return _quote_string(t.value)  # type: ignore[attr-defined]
    if tt is ListTerm:
        return _list(t)  # type: ignore[arg-type]
    if tt is Or:
        return f"{_term(t.left, _AND)} | {_term(t.right, _OR)}"  # type: ignore[attr-defined]
    if tt is And:
        return f"{_term(t.left, _NOT)} & {_term(t.right, _AND)}"  # type: ignore[attr-defined]
    if tt is Not:
        return f"not {_term(t.operand, _NOT)}"  # type: ignore[attr-defined]
    if tt is RelExpr:
        r: RelExpr = t  # type: ignore[assignment]
        return f"{_term(r.left, _ADD)} {r.op.value} {_term(r.right, _ADD)}"
    if tt is BinOp:
        b: BinOp = t  # type: ignore[assignment]
        p = _ARITH_PREC[b.op.value]
        if b.op.value == "**":
            return f"{_term(b.left, _UNARY)} ** {_term(b.right, _POW)}"
        return f"{_term(b.left, p)} {b.op.value} {_term(b.right, p + 1)}"
    if tt is UnaryMinus:
        return f"-{_term(t.operand, _ATOMIC)}"  # type: ignore[attr-defined]
    if tt is CodeTerm:
        if t.bare and isinstance(t.code, tuple):  # type: ignore[attr-defined]
            return "; ".join(_formula(f, 0) for f in t.code)  # type: ignore[attr-defined]
        return _code(t.code)  # type: ignore[attr-defined]
    raise TypeError(f"not a term: {t!r}")


# ---- Jason's toString ------------------------------------------------------------------------

# ArithExpr's operators: no spaces, except around the word operators
_JASON_ARITH = {"+": "+", "-": "-", "*": "*", "/": "/", "**": "**", "div": " div ", "mod": " mod "}


def jason_text(t: Term) -> str:
    """The text Jason's ``toString`` gives ``t``: as :func:`format_term`, but each relational,
    logical and arithmetic expression in parentheses (``(5 > 10)``, ``(X+1)``, ``not (a)``)."""
    if type(t) is Struct:
        return _struct(t, jason=True)
    if type(t) is ListTerm:
        items = ",".join(jason_text(i) for i in t.items)
        return f"[{items}]" if t.tail is None else f"[{items}|{jason_text(t.tail)}]"
    if type(t) is Var:
        if not t.annots:
            return _var(t)
        return (
            _var(Var(t.name, (), t.negated, t.ns)) + "[" + _annot_items(t.annots, jason_text) + "]"
        )
    if type(t) is RelExpr:
        return f"({jason_text(t.left)} {t.op.value} {jason_text(t.right)})"
    if type(t) is And:
        return f"({jason_text(t.left)} & {jason_text(t.right)})"
    if type(t) is Or:
        return f"({jason_text(t.left)} | {jason_text(t.right)})"
    if type(t) is Not:
        return f"not ({jason_text(t.operand)})"
    if type(t) is BinOp:
        return f"({jason_text(t.left)}{_JASON_ARITH[t.op.value]}{jason_text(t.right)})"
    if type(t) is UnaryMinus:
        return f"(-{jason_text(t.operand)})"
    if type(t) is String:  # StringTermImpl.toString: the characters as they are, in quotes
        return '"' + t.value + '"'
    return _bare(t)


def _annots(annots: tuple[Term, ...]) -> str:
    if not annots:
        return ""
    return "[" + _annot_items(annots, lambda a: _term(a, _ADD)) + "]"


def _annot_items(annots: tuple[Term, ...], text: Callable[[Term], str]) -> str:
    """The annotations joined by commas, a tail (``|R``) last."""
    items, tail = split_tail(annots)
    out = ",".join(text(a) for a in items)
    return out if tail is None else f"{out}|{text(tail)}"


def _prefix(negated: bool, ns: Term | None) -> str:
    s = ""
    if ns is not None:
        if isinstance(ns, Struct) and ns.functor == "this_ns" and not ns.args:
            s = "::"
        else:
            s = _bare(ns) + "::"
    return s + ("~" if negated else "")


def _struct(s: Struct, jason: bool = False) -> str:
    name = _quote_atom(s.functor)
    if name[0] != "'":
        plain = not s.args and not s.annots and not s.negated and s.ns is None
        # `true(1)` would read as the literal true, `.a[x]` as an annotated internal action.
        if (s.functor in ("true", "false") and not plain) or (
            "." in s.functor and (s.annots or s.negated)
        ):
            name = "'" + s.functor + "'"
    head = _prefix(s.negated, s.ns) + name
    if jason:
        if s.args:
            head += "(" + ",".join(jason_text(a) for a in s.args) + ")"
        if s.annots:
            head += "[" + _annot_items(s.annots, jason_text) + "]"
        return head
    if s.args:
        head += "(" + ",".join(_term(a, _OR) for a in s.args) + ")"
    return head + _annots(s.annots)


def _var(v: Var) -> str:
    # variables the engine renamed ("#1") print as Jason prints renamed ones ("_1")
    name = v.name if v.name[0] != "#" else "_" + v.name[1:]
    return _prefix(v.negated, v.ns) + name + _annots(v.annots)


def _list(lt: ListTerm) -> str:
    items = ",".join(_term(i, _ADD) for i in lt.items)
    if lt.tail is None:
        return f"[{items}]"
    return f"[{items}|{_bare(lt.tail)}]"


def _code(code: Plan | Trigger | Body | Rule) -> str:
    if isinstance(code, Plan):
        return "{ " + _plan_inline(code) + " }"
    if isinstance(code, Trigger):
        return "{ " + print_trigger(code) + " }"
    if isinstance(code, Rule):
        return "{ " + f"{_struct(code.head)} :- {format_term(code.body)}" + " }"
    if not code:
        return "{}"
    return "{ " + "; ".join(_formula(f, 0) for f in code) + " }"


def _plan_inline(p: Plan) -> str:
    parts = []
    label = _label(p)
    if label:
        parts.append(label)
    parts.append(print_trigger(p.trigger))
    # Jason's Plan.setContext: a context `true` is none, and a plan term shows none
    if p.context is not None and p.context != Struct("true"):
        parts.append(": " + format_term(p.context))
    if p.body:
        parts.append("<- " + "; ".join(_formula(f, 0) for f in p.body))
    return " ".join(parts)


# ---- plans and bodies -----------------------------------------------------------------------


def print_trigger(t: Trigger) -> str:
    """``+!g(X)``, ``-b``, ``^!g``..."""
    return f"{t.op.value}{t.type.value}{_term(t.literal, _ATOMIC)}"


def _label(p: Plan) -> str:
    if p.label is None and not p.annots:
        return ""
    if p.label is None:
        name = ""
    elif isinstance(p.label, Var):
        name = p.label.name
    else:
        name = _quote_atom(p.label)
    return "@" + name + _annots(p.annots)


_DEED_PREFIX = {
    DeedKind.ACTION: "",
    DeedKind.INTERNAL_ACTION: "",
    DeedKind.CONSTRAINT: "",
}


def _formula(f: Formula, indent: int) -> str:
    """One body formula; ``indent`` is the column nested blocks are laid out from."""
    if isinstance(f, Deed):
        prefix = _DEED_PREFIX.get(f.kind, f.kind.value)
        if f.kind is DeedKind.TEST:
            return "?" + format_term(f.term)
        if prefix:
            text = _term(f.term, _ATOMIC)
            # `+<` before `::p` would read as `+` `<:` ...
            return prefix + (" " if text[0] == ":" else "") + text
        return format_term(f.term)
    if isinstance(f, If):
        pad = " " * indent
        out = []
        for i, (cond, body) in enumerate(f.branches):
            kw = "if" if i == 0 else "} elif"
            out.append(f"{kw} ({format_term(cond)}) {{" + _block(body, indent))
        if f.else_body is not None:
            out.append("} else {" + _block(f.else_body, indent))
        return f"\n{pad}".join(out) + f"\n{pad}}}"
    if isinstance(f, While | For):
        kw = "while" if isinstance(f, While) else "for"
        pad = " " * indent
        return f"{kw} ({format_term(f.condition)}) {{" + _block(f.body, indent) + f"\n{pad}}}"
    if isinstance(f, Fork):
        op = " ||| " if f.join == "or" else " |&| "
        return op.join(_branch(b, f.join, indent) for b in f.branches)
    raise TypeError(f"not a body formula: {f!r}")


def _branch(body: Body, join: str, indent: int) -> str:
    if len(body) == 1:
        f = body[0]
        if isinstance(f, Deed) or (isinstance(f, Fork) and join == "or" and f.join == "and"):
            return _formula(f, indent)
    return "(" + "; ".join(_formula(g, indent) for g in body) + ")"


def _block(body: Body, indent: int) -> str:
    if not body:
        return ""
    inner = indent + 3
    pad = " " * inner
    return "\n" + ";\n".join(pad + _formula(f, inner) for f in body)


def print_body(body: Body, indent: int = 0) -> str:
    """A plan body, one formula per line, each line after the first indented by ``indent``."""
    pad = " " * indent
    return f";\n{pad}".join(_formula(f, indent) for f in body)


def print_plan(p: Plan) -> str:
    """A plan laid out on several lines::

    @label[atomic]
    +!g(X) : c(X)
       <- a;
          b.
    """
    lines = []
    label = _label(p)
    if label:
        lines.append(label)
    head = print_trigger(p.trigger)
    if p.context is not None:
        head += " : " + format_term(p.context)
    if p.goal_condition is not None:
        head += " <: " + format_term(p.goal_condition)
    if p.body:
        lines.append(head)
        lines.append("   <- " + print_body(p.body, 6) + ".")
    else:
        lines.append(head + ".")
    text = "\n".join(lines)
    if p.subplans:
        inner = "\n\n".join(_indent(print_plan(sp), 4) for sp in p.subplans)
        text += "\n{\n" + inner + "\n}"
    return text


def _indent(text: str, n: int) -> str:
    pad = " " * n
    return "\n".join(pad + line if line else line for line in text.split("\n"))


def print_item(item: Item) -> str:
    """One top-level item of a program."""
    if isinstance(item, Struct):
        return _struct(item) + "."
    if isinstance(item, Rule):
        return f"{_struct(item.head)} :- {format_term(item.body)}."
    if isinstance(item, Goal):
        return "!" + _struct(item.literal) + "."
    if isinstance(item, Plan):
        return print_plan(item)
    if isinstance(item, Directive):
        call = _quote_atom(item.name)
        if item.args:
            call += "(" + ",".join(_term(a, _OR) for a in item.args) + ")"
        call += _annots(item.annots)
        if item.items is None:
            return "{ " + call + " }"
        inner = "\n".join(_indent(print_item(i), 4) for i in item.items)
        return "{ begin " + call + " }\n" + (inner + "\n" if inner else "") + "{ end }"
    raise TypeError(f"not a program item: {item!r}")


def print_program(program: Program) -> str:
    """The whole program: beliefs and rules, goals, then plans, in source order; a blank
    line before each plan and directive."""
    out: list[str] = []
    previous: Item | None = None
    for item in program.items:
        text = print_item(item)
        spaced = isinstance(item, Plan | Directive) or isinstance(previous, Plan | Directive)
        if out and spaced:
            out.append("")
        out.append(text)
        previous = item
    return "\n".join(out) + ("\n" if out else "")
