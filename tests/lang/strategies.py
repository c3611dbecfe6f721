"""Hypothesis strategies for ASTs in the canonical form the parser produces.

The parser normalises some things (annotations sorted, ``-3`` folded into a number, a leading
``true`` dropped from a body); these strategies only generate ASTs already in that form, so that
``parse(print(p)) == p`` is the property to test.
"""

from __future__ import annotations

import string
from typing import TypeVar

from hypothesis import strategies as st

from agentbox.lang.ast import (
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
    Program,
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
)
from agentbox.lang.order import sorted_annots
from agentbox.lang.printer import format_term

_lower = st.sampled_from(string.ascii_lowercase)
_ident_tail = st.text(string.ascii_letters + string.digits + "_", max_size=6)
# keywords are no atom names (an atom written 'if' is the atom with the quotes in its name)
_KEYWORDS = {"if", "elif", "else", "for", "while", "not", "div", "mod", "true", "false"}
plain_names = st.builds(lambda a, b: a + b, _lower, _ident_tail).filter(
    lambda n: n not in _KEYWORDS
)
# as in Jason, a quoted atom's quotes are part of its name ('abc' is not abc)
quoted_names = st.text(
    st.characters(blacklist_characters="'\n\r.", blacklist_categories=("Cs",)), max_size=8
).map(lambda text: "'" + text + "'")
atom_names = st.one_of(
    plain_names,
    plain_names,
    quoted_names,
    st.sampled_from(["begin", "end"]),
)
ia_names = st.builds(lambda a, b: "." + a + b, _lower, _ident_tail) | st.builds(
    lambda a, b: a + "." + b, plain_names, plain_names
)
var_names = st.one_of(
    st.builds(lambda a, b: a + b, st.sampled_from(string.ascii_uppercase), _ident_tail),
    st.builds(lambda b: "_" + b, _ident_tail),
)

numbers = st.one_of(
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=False, allow_infinity=False, width=64),
).map(Number)


T = TypeVar("T")


def _writable(value: str) -> bool:
    """Whether a string literal can have ``value``: Jason's parser turns ``\\n`` and ``\\"``
    into a newline and a quote, and a string cannot end in a lone backslash or hold a CR."""
    return (
        "\\n" not in value
        and '\\"' not in value
        and "\r" not in value
        and not (len(value) - len(value.rstrip("\\"))) % 2
    )


strings = (
    st.text(st.characters(blacklist_categories=("Cs",)), max_size=10).filter(_writable).map(String)
)


def _atoms() -> st.SearchStrategy[Term]:
    return st.one_of(atom_names, st.sampled_from(["true", "false"])).map(Struct)


def _vars() -> st.SearchStrategy[Var]:
    return var_names.map(Var)


namespaces = st.one_of(
    st.none(),
    plain_names.filter(lambda n: n not in ("default", "this_ns")).map(Struct),
    _vars(),
    st.just(Struct("this_ns")),
)


def opaque(strategy: st.SearchStrategy[T]) -> st.SearchStrategy[T]:
    """``strategy`` under a short, fixed repr (``opaque_draw()``). When a filter rejects a draw,
    hypothesis writes the filtered strategy's repr into its statistics, and the repr of a
    recursive strategy holds every level of it: gigabytes, enough to run the test process out
    of memory (``st.deferred`` does not help: its repr is its definition's, once drawn)."""

    @st.composite
    def opaque_draw(draw: st.DrawFn) -> T:
        return draw(strategy)

    return opaque_draw()


def terms(max_leaves: int = 12) -> st.SearchStrategy[Term]:
    """Any term, expressions and plan terms included."""
    leaves: st.SearchStrategy[Term] = st.one_of(numbers, strings, _atoms(), _vars())

    def extend(children: st.SearchStrategy[Term]) -> st.SearchStrategy[Term]:
        children = opaque(children)
        args = st.lists(children, max_size=3).map(tuple)
        annots = st.lists(children, max_size=2).map(sorted_annots)
        structs = st.builds(
            lambda f, a, n, neg, ns: Struct(f, a, n, neg, ns),
            atom_names,
            args,
            annots,
            st.booleans(),
            namespaces,
        )
        variables = st.builds(
            lambda name, n, neg, ns: Var(name, n, neg, ns),
            var_names,
            annots,
            st.booleans(),
            namespaces,
        )
        lists = st.builds(ListTerm, args, st.one_of(st.none(), _vars()))
        functions = st.builds(lambda f, a: Struct(f, a), ia_names, args)
        not_number = children.filter(lambda t: type(t) is not Number)
        return st.one_of(
            structs,
            variables,
            lists,
            functions,
            st.builds(BinOp, st.sampled_from(list(ArithOp)), children, children),
            st.builds(UnaryMinus, not_number),
            st.builds(RelExpr, st.sampled_from(list(RelOp)), children, children),
            st.builds(And, children, children),
            st.builds(Or, children, children),
            st.builds(Not, children),
            code_terms(children),
        )

    return opaque(st.recursive(leaves, extend, max_leaves=max_leaves))


def literals(children: st.SearchStrategy[Term] | None = None) -> st.SearchStrategy[Term]:
    """Structures (not internal actions) or variables: what a trigger or ``!g`` takes."""
    args_of = children if children is not None else terms(4)
    structs = st.builds(
        lambda f, a, n, neg, ns: Struct(f, a, n, neg, ns),
        atom_names,
        st.lists(args_of, max_size=3).map(tuple),
        st.lists(args_of, max_size=2).map(sorted_annots),
        st.booleans(),
        namespaces,
    )
    return st.one_of(structs, _vars())


def structs() -> st.SearchStrategy[Struct]:
    return literals().filter(lambda t: isinstance(t, Struct))  # type: ignore[return-value]


def _starts_plain(t: Term) -> bool:
    """Whether ``t`` can stand at the start of a body formula (no sign, no parenthesis)."""
    text = format_term(t)
    return not text.startswith(("-", "+", "("))


def deeds(children: st.SearchStrategy[Term], code: bool = True) -> st.SearchStrategy[Deed]:
    """Simple body formulas; with ``code``, plan terms as actions and ``+{...}`` too."""
    lits = literals(children)
    codes = code_terms(children) if code else st.nothing()
    belief_targets = st.one_of(lits, codes.filter(lambda c: isinstance(c.code, Plan)))
    rel = st.builds(RelExpr, st.sampled_from(list(RelOp)), children, children).filter(_starts_plain)
    internal = st.builds(
        lambda f, a: Struct(f, a), ia_names, st.lists(children, max_size=3).map(tuple)
    )
    simple = st.one_of(
        st.builds(Deed, st.just(DeedKind.ACTION), st.one_of(lits, codes).filter(_starts_plain)),
        st.builds(Deed, st.just(DeedKind.INTERNAL_ACTION), internal),
        st.builds(Deed, st.just(DeedKind.CONSTRAINT), rel),
        st.builds(Deed, st.sampled_from([DeedKind.ACHIEVE, DeedKind.ACHIEVE_NEW_FOCUS]), lits),
        st.builds(
            Deed,
            st.just(DeedKind.TEST),
            children.filter(lambda t: not (isinstance(t, Struct) and t.is_internal)),
        ),
        st.builds(
            Deed,
            st.sampled_from(
                [
                    DeedKind.ADD_BEL,
                    DeedKind.ADD_BEL_NEW_FOCUS,
                    DeedKind.ADD_BEL_BEGIN,
                    DeedKind.ADD_BEL_END,
                    DeedKind.DEL_BEL,
                    DeedKind.DEL_BEL_NEW_FOCUS,
                    DeedKind.DEL_ADD_BEL,
                ]
            ),
            belief_targets,
        ),
    )
    return simple


def bodies(children: st.SearchStrategy[Term], depth: int = 2) -> st.SearchStrategy[tuple]:
    formula = _formulas(children, depth)
    return st.lists(formula, max_size=4).map(tuple).filter(_no_leading_true)


def _no_leading_true(body: tuple) -> bool:
    return not (
        body
        and isinstance(body[0], Deed)
        and body[0].kind is DeedKind.ACTION
        and body[0].term == Struct("true")
    )


def _formulas(children: st.SearchStrategy[Term], depth: int) -> st.SearchStrategy:
    simple = deeds(children)
    if depth <= 0:
        return simple
    inner = bodies(children, depth - 1)
    branch = st.one_of(
        simple.map(lambda d: (d,)),
        st.lists(_formulas(children, depth - 1), min_size=2, max_size=3).map(tuple),
    )
    return st.one_of(
        simple,
        simple,
        st.builds(
            If,
            st.lists(st.tuples(children, inner), min_size=1, max_size=3).map(tuple),
            st.one_of(st.none(), inner),
        ),
        st.builds(While, children, inner),
        st.builds(For, children, inner),
        st.builds(
            Fork,
            st.sampled_from(["and", "or"]),
            st.lists(branch, min_size=2, max_size=3).map(tuple),
        ).filter(_canonical_fork),
    )


def _canonical_fork(f: Fork) -> bool:
    """A fork whose branch is a lone fork of the same join reads back as one flat fork."""
    return all(
        not (len(b) == 1 and isinstance(b[0], Fork) and b[0].join == f.join) for b in f.branches
    )


def triggers(children: st.SearchStrategy[Term] | None = None) -> st.SearchStrategy[Trigger]:
    lits = literals(children)
    return st.builds(
        Trigger, st.sampled_from(list(TriggerOp)), st.sampled_from(list(TriggerType)), lits
    )


def plans(
    children: st.SearchStrategy[Term] | None = None, with_subplans: bool = True
) -> st.SearchStrategy[Plan]:
    ch = children if children is not None else terms(5)
    return st.builds(
        Plan,
        triggers(ch),
        st.one_of(st.none(), ch),
        bodies(ch),
        st.one_of(st.none(), atom_names),
        st.lists(ch, max_size=2).map(sorted_annots),
        st.one_of(st.none(), ch),
        st.lists(plans(ch, False), max_size=2).map(tuple) if with_subplans else st.just(()),
    )


def code_terms(children: st.SearchStrategy[Term]) -> st.SearchStrategy[CodeTerm]:
    """``{ ... }`` terms in the forms that read back as themselves."""
    small = children
    goal_triggers = st.builds(
        Trigger,
        st.sampled_from(list(TriggerOp)),
        st.sampled_from([TriggerType.ACHIEVE, TriggerType.TEST]),
        literals(small),
    )
    label = st.one_of(st.none(), atom_names, _vars())
    plan = st.builds(
        lambda t, c, b, lab, ann: Plan(t, c, b, lab, ann),
        triggers(small),
        # a context `true` is none in a plan term, as Jason's Plan.setContext makes it
        st.one_of(st.none(), small.filter(lambda c: c != Struct("true"))),
        st.lists(deeds(small, code=False), max_size=2).map(tuple).filter(_no_leading_true),
        label,
        st.lists(small, max_size=2).map(sorted_annots),
    ).filter(_plan_term_reads_back)
    rule = st.builds(Rule, structs_of(small), small)
    body = st.lists(deeds(small, code=False), max_size=3).map(tuple)
    return st.one_of(
        plan.map(CodeTerm),
        goal_triggers.map(CodeTerm),
        rule.map(CodeTerm),
        body.filter(_body_term_reads_back).map(CodeTerm),
    )


def structs_of(children: st.SearchStrategy[Term]) -> st.SearchStrategy[Struct]:
    return st.builds(
        lambda f, a: Struct(f, a), plain_names, st.lists(children, max_size=2).map(tuple)
    )


def _plan_term_reads_back(p: Plan) -> bool:
    if p.label is None and not p.annots and p.context is None:
        if not p.body:
            return False  # reads back as a trigger
        if p.trigger.type is TriggerType.BELIEF and p.trigger.op is not TriggerOp.GOAL_STATE:
            return True  # '{ +b <- a }' is a plan
    return True


def _body_term_reads_back(body: tuple) -> bool:
    if not body:
        return True
    first = body[0]
    if len(body) == 1 and first.kind is DeedKind.ACTION and isinstance(first.term, Struct):
        return True
    return _no_leading_true(body)


# `{ end }` closes a block, so no directive may be called end (or begin).
directive_names = plain_names.filter(lambda n: n not in ("begin", "end"))


def programs() -> st.SearchStrategy[Program]:
    ch = terms(6)
    item = st.one_of(
        structs().filter(lambda s: not s.is_internal),
        st.builds(Rule, structs().filter(lambda s: not s.is_internal), ch),
        st.builds(Goal, structs().filter(lambda s: not s.is_internal)),
        plans(ch),
        st.builds(Directive, directive_names, st.lists(ch, max_size=2).map(tuple)),
    )
    block = st.builds(
        lambda name, args, items: Directive(name, args, (), items),
        directive_names,
        st.lists(ch, max_size=1).map(tuple),
        st.lists(item, max_size=3).map(tuple),
    )
    return st.lists(st.one_of(item, item, block), max_size=6).map(
        lambda items: Program(tuple(items))
    )


def small_repr(strategy_fn):  # type: ignore[no-untyped-def]
    """Wrap a strategy factory so hypothesis sees a short repr (nested strategies otherwise
    make reprs of hundreds of megabytes, which hypothesis computes for its database keys)."""

    def wrapped(*args, **kwargs):  # type: ignore[no-untyped-def]
        return opaque(strategy_fn(*args, **kwargs))

    wrapped.__name__ = strategy_fn.__name__
    wrapped.__doc__ = strategy_fn.__doc__
    return wrapped
