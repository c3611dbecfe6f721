"""Plans and beliefs at run time: ``.add_plan``, ``.remove_plan``, ``.relevant_plans``,
``.plan_label``, ``.abolish``, ``.asserta``, ``.assertz``.

A plan's sources are ``source(S)`` annotations of its label, as in Jason's plan library
(jason/asSyntax/PlanLibrary.java); a plan without one is the agent's own (``source(self)``).
``.add_plan(P, S)`` of a plan equal to one already there (same trigger, context and body) adds
the source ``S`` to it instead of a second copy; ``.remove_plan(L, S)`` takes the source ``S``
away and removes the plan when it has no source left.
"""

from __future__ import annotations

from collections.abc import Iterator

from agentbox.lang.ast import (
    CodeTerm,
    Goal,
    ListTerm,
    Plan,
    Rule,
    String,
    Struct,
    Term,
    Trigger,
    TriggerOp,
    TriggerType,
    Var,
    atom,
)
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.order import sorted_annots
from agentbox.lang.parser import parse_plan, parse_program, parse_term
from agentbox.lang.printer import format_term, jason_text
from agentbox.semantics.beliefs import SOURCE_SELF, has_source
from agentbox.semantics.calls import Call
from agentbox.semantics.code import code_terms
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.messages import trigger_in
from agentbox.semantics.program import PlanLibrary, add_clauses, labelled_plan
from agentbox.semantics.registry import body_action
from agentbox.semantics.state import Event
from agentbox.semantics.stdlib.terms import check_arity, wrong_argument
from agentbox.semantics.terms import FRESH, Subst, free_vars, substitute, substitute_code, unify

__all__ = ["sources"]

_SELF = atom("self")
_TRUE = atom("true")


def _plans_of(t: Term) -> list[Plan]:
    if type(t) is ListTerm:
        return [p for item in t.items for p in _plans_of(item)]
    if type(t) is CodeTerm and isinstance(t.code, Plan):
        return [t.code]
    if type(t) is String:
        try:
            return [parse_plan(t.value, "<.add_plan>")]
        except AgentSpeakSyntaxError as e:
            raise ReasoningError(INTERNAL_ACTION, f".add_plan: {e.message}") from None
    raise wrong_argument(
        ".add_plan", f"The term '{jason_text(t)}' can not be used as a plan for .add_plan."
    )


def _is_source(a: Term) -> bool:
    return type(a) is Struct and a.functor == "source" and len(a.args) == 1


def sources(p: Plan) -> list[Term]:
    """The sources of a plan (``[self]`` when its label names none)."""
    found = [a.args[0] for a in p.annots if _is_source(a)]  # type: ignore[attr-defined]
    return found or [_SELF]


def _with_sources(p: Plan, srcs: list[Term]) -> Plan:
    """``p`` with these sources, each a ``source(S)`` annotation of its label (Jason's
    ``Plan.addSource``: ``source(self)`` too; a plan without a label shows no ``self``)."""
    kept = [a for a in p.annots if not _is_source(a)]
    if p.label is not None or srcs != [_SELF]:
        kept.extend(Struct("source", (s,)) for s in srcs)
    annots = sorted_annots(kept)
    if annots == p.annots:
        return p
    return Plan(p.trigger, p.context, p.body, p.label, annots, p.goal_condition, p.subplans, p.loc)


def _same_plan(a: Plan, b: Plan) -> bool:
    # Jason's Plan.equals: the same trigger, context (none is `true`) and body; not the label
    return (
        a.trigger == b.trigger
        and (None if a.context == _TRUE else a.context)
        == (None if b.context == _TRUE else b.context)
        and a.body == b.body
        and a.goal_condition == b.goal_condition
        and a.subplans == b.subplans
    )


def _replace(lib: PlanLibrary, old: Plan, new: Plan) -> PlanLibrary:
    if new is old:
        return lib
    return PlanLibrary.of([new if p.plan is old else p.plan for p in lib.plans])


@body_action(".add_plan")
def add_plan(call: Call) -> bool:
    """``.add_plan(P)``, ``.add_plan(P, Source)``, ``.add_plan(P, Source, Position)``: add a
    plan (a plan term, its text, or a list of them) at the end of the plan library, or at the
    beginning with ``begin``, with that source (``self`` by default)."""
    args = call.args
    check_arity(".add_plan", args, 1, 3)
    source = args[1] if len(args) > 1 else _SELF
    at_end = not (len(args) > 2 and args[2] == atom("begin"))
    step = call.step
    lib = step.plans
    # jason/stdlib/add_plan.java adds the plans of a list one by one, each at the end (or
    # each at the beginning, so that the last one comes first)
    for p in _plans_of(args[0]):
        same = next((c.plan for c in lib.plans if _same_plan(c.plan, p)), None)
        if same is not None:
            srcs = sources(same)
            if source not in srcs:
                lib = _replace(lib, same, _with_sources(same, [*srcs, source]))
            continue
        if isinstance(p.label, str) and lib.by_label(p.label) is not None:
            raise ReasoningError(INTERNAL_ACTION, f"There already is a plan with label {p.label}")
        lib = lib.add(_with_sources(p, [source]), at_end)
    step.plans = lib
    return True


def _label_name(t: Term, action: str) -> str:
    if type(t) is Struct:
        return t.functor
    if type(t) is String and t.value.startswith("@"):
        # jason/stdlib/remove_plan.java: "@label", as in the Jason book

        try:
            parsed = parse_term(t.value[1:])
        except AgentSpeakSyntaxError:
            parsed = None
        if type(parsed) is Struct:
            return parsed.functor
    if type(t) is CodeTerm and isinstance(t.code, Plan) and isinstance(t.code.label, str):
        return t.code.label
    raise ReasoningError(INTERNAL_ACTION, f"{action}: {jason_text(t)} is not a plan label")


@body_action(".remove_plan")
def remove_plan(call: Call) -> bool:
    """``.remove_plan(L)``, ``.remove_plan(L, Source)``: take the source (``self`` by
    default) away from the plan labelled ``L`` (or from each plan of a list of labels), and
    remove the plan when it has no source left; labels of no plan are ignored."""
    args = call.args
    check_arity(".remove_plan", args, 1, 2)
    source = args[1] if len(args) > 1 else _SELF
    target = args[0]
    step = call.step
    lib = step.plans
    for t in target.items if type(target) is ListTerm else (target,):
        found = lib.by_label(_label_name(t, ".remove_plan"))
        if found is None:
            continue
        srcs = sources(found.plan)
        if source not in srcs:
            continue  # Jason's PlanLibrary.remove: only that source goes
        left = [s for s in srcs if s != source]
        if left:
            lib = _replace(lib, found.plan, _with_sources(found.plan, left))
        else:
            lib = lib.remove(found.name)
    step.plans = lib
    return True


def plan_term_apart(plan: Plan, k: int, label: str) -> CodeTerm:
    """The plan as a plan term, labelled ``label`` (the name the library gives it), its
    variables anonymous as Jason's ``relevant_plans`` and ``plan_label`` make them
    (``makeVarsAnnon``: ``X`` shows as ``_0X``, ``k`` the plan's number), so that ``P`` given
    the plan ``+!g(P) <- ...`` is not bound to a term containing ``P`` itself. They stay
    variables that occur in several places (a plan added back with ``.add_plan`` works)."""
    if plan.label is None:
        plan = Plan(
            plan.trigger,
            plan.context,
            plan.body,
            label,
            plan.annots,
            plan.goal_condition,
            plan.subplans,
            plan.loc,
        )
    code = CodeTerm(plan)
    names: list[str] = []
    for t in code_terms(code):
        free_vars(t, None, names)
    if not names:
        return code
    return substitute_code(code, {n: Var(f"{FRESH}{k}{n.lstrip('_#')}") for n in names})


@body_action(".relevant_plans")
def relevant_plans(call: Call) -> bool:
    """``.relevant_plans({+!g}, L)`` (or ``.relevant_plans("+!g", L)``): ``L`` is the list of
    plans (as plan terms) whose trigger unifies with ``+!g`` (given a ``source(_)`` when it has
    no source, as Jason does); an optional third argument gets their labels, annotations
    included (Jason 3.3 no longer removes the sources: its askHow plan does)."""

    args = call.args
    check_arity(".relevant_plans", args, 2, 3)
    trig = trigger_in(args[0])
    if trig is None:
        raise wrong_argument(
            ".relevant_plans",
            f"first argument '{jason_text(args[0])}' must follow the syntax of a trigger.",
        )
    lit = trig.literal
    if type(lit) is Struct and not any(_is_source(a) for a in lit.annots):
        lit = lit.with_annots(sorted_annots((*lit.annots, Struct("source", (Var("_"),)))))
    found = [
        p
        for p in call.step.plans.candidates(trig.op, trig.type, lit)
        if unify(p.literal, lit, {}, call.query) is not None
    ]
    ok = call.bind(
        1, ListTerm(tuple(plan_term_apart(p.plan, k, p.name) for k, p in enumerate(found)))
    )
    if ok and len(args) > 2:
        labels = tuple(Struct(c.name, (), c.plan.annots) for c in found)
        ok = call.bind(2, ListTerm(labels))
    return ok


@body_action(".plan_label")
def plan_label(call: Call) -> bool | Iterator[Subst]:
    """``.plan_label(P, L)``: ``P`` is the plan (as a plan term, its sources included, its
    variables anonymous) labelled ``L``; false when there is none. With ``P`` a plan term and
    ``L`` free, ``L`` is its label (with its annotations); with both free or both given, each
    plan whose label and plan term unify with them (jason/stdlib/plan_label.java)."""
    check_arity(".plan_label", call.args, 2)
    plan_t, label = call.args
    if type(plan_t) is Var and type(label) is not Var:
        if type(label) is not Struct:
            return False  # jason/stdlib/plan_label.java looks the term's text up: no plan
        p = call.step.plans.by_label(label.functor)
        if p is None:
            return False
        return call.bind(0, plan_term_apart(p.plan, 0, p.name))
    if type(label) is Var and type(plan_t) is CodeTerm:
        code = plan_t.code
        if not isinstance(code, Plan) or code.label is None:
            return False
        name = code.label
        given: Term = name if isinstance(name, Var) else Struct(name, (), code.annots)
        return call.bind(1, given)
    return _plans_labelled(call)


def _plans_labelled(call: Call) -> Iterator[Subst]:
    q = call.query
    for k, c in enumerate(call.step.plans.plans):
        s1 = unify(call.raw[1], Struct(c.name, (), c.plan.annots), call.subst, q)
        if s1 is not None:
            s1 = unify(call.raw[0], plan_term_apart(c.plan, k, c.name), s1, q)
            if s1 is not None:
                yield s1


@body_action(".abolish")
def abolish(call: Call) -> bool:
    """``.abolish(b(_))``: remove every belief that unifies with the argument (each removal an
    event ``-b``, as Jason's ``delBel``)."""
    check_arity(".abolish", call.args, 1)
    pattern = call.args[0]
    if type(pattern) is not Struct and type(pattern) is not Var:
        raise wrong_argument(".abolish", "first argument must be a literal or variable.")
    step = call.step
    bb = step.beliefs
    # a variable (``.abolish(_[source(ag1)])``) stands for any belief (getCandidateBeliefs)
    items = (
        bb.predicate(pattern.functor, len(pattern.args), pattern.negated, pattern.ns)
        if isinstance(pattern, Struct)
        else tuple(bb)
    )
    for item in items:
        if type(item) is Struct and unify(pattern, item, call.subst, call.query) is not None:
            bb, removed = bb.remove(item)
            if removed is not None:
                step.removed += (removed,)
                step.events += (Event(Trigger(TriggerOp.DEL, TriggerType.BELIEF, removed)),)
    step.set_beliefs(bb)
    return True


def _assert(call: Call, name: str, at_end: bool) -> bool:
    """``.asserta``/``.assertz``: add a belief (at the beginning / the end of its predicate),
    announced as an external event ``+b``, as Jason's ``brf`` and ``updateEvents(result,
    null)``. Only ``.asserta`` adds ``source(self)`` to a literal without a source: Jason's
    ``assertz.java`` adds the literal as it is."""
    check_arity(name, call.args, 1)
    arg = call.args[0]
    if not isinstance(arg, Struct):
        raise wrong_argument(name, "first argument must be a ground literal (or rule).")
    lit: Struct = arg
    if not at_end and not has_source(lit):
        lit = lit.with_annots(sorted_annots((*lit.annots, SOURCE_SELF)))
    if not lit.ground:
        renamed = substitute(lit, {n: Var(f"{FRESH}a{k}") for k, n in enumerate(free_vars(lit))})
        assert isinstance(renamed, Struct)
        lit = renamed
    step = call.step
    bb, added = step.beliefs.add(lit, at_end=at_end)
    step.set_beliefs(bb)
    if added is not None:
        step.added += (added,)
        step.events += (Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, added)),)
    return True


@body_action(".asserta")
def asserta(call: Call) -> bool:
    """``.asserta(b)``: add ``b`` at the beginning of the belief base, as ``+b``."""
    return _assert(call, ".asserta", at_end=False)


@body_action(".assertz")
def assertz(call: Call) -> bool:
    """``.assertz(b)``: add ``b`` at the end of the belief base, as ``+>b``."""
    return _assert(call, ".assertz", at_end=True)


@body_action(".list_plans")
def list_plans(call: Call) -> bool:
    """``.list_plans`` prints every plan of the library, ``.list_plans({+!g(_)})`` those whose
    trigger unifies with the one given (Jason's ``list_plans.java``), a plan per line."""

    args = call.args
    check_arity(".list_plans", args, 0, 1)
    trig = trigger_in(args[0]) if args else None
    if args and trig is None:
        raise wrong_argument(
            ".list_plans", f"the argument '{jason_text(args[0])}' must be a trigger term."
        )
    for p in call.step.plans.plans:
        if trig is not None and (
            p.op is not trig.op
            or p.ttype is not trig.type
            or unify(p.literal, trig.literal, {}, call.query) is None
        ):
            continue
        call.step.outputs += (format_term(CodeTerm(p.plan))[2:-2] + ".",)
    return True


@body_action(".list_rules")
def list_rules(call: Call) -> bool:
    """``.list_rules`` prints every rule of the belief base, a rule per line, as Jason's
    ``list_rules.java`` logs them (``Rule.toString``): the head with its annotations —
    ``source(self)`` for the agent's own — then ``:-`` and the body as Jason writes formulas
    (``p(X,Y)[source(self)] :- (Y = (X+1))``)."""
    check_arity(".list_rules", call.args, 0, 0)
    for item in call.step.beliefs:
        if isinstance(item, Rule):
            head = item.head
            if not has_source(head):
                head = head.with_annots(sorted_annots((*head.annots, SOURCE_SELF)))
            call.step.outputs += (f"{jason_text(head)} :- {jason_text(item.body)}",)
    return True


@body_action(".include")
def include(call: Call) -> bool:
    """``.include(File)``, ``.include(File, NS)``: load the file's beliefs, rules, plans and
    goals into the running agent (into the namespace NS, as the ``include`` directive does);
    the file is looked up beside the plan's own file, then on the include path (Jason's
    ``include.java``)."""

    args = call.args
    check_arity(".include", args, 1, 2)
    if type(args[0]) is not String:
        raise wrong_argument(".include", "the first argument must be a file name, a string")
    if len(args) > 1 and not (type(args[1]) is Struct and not args[1].args):
        raise wrong_argument(".include", "the second argument must be a namespace, an atom")
    text = "{ include(" + ",".join(format_term(a) for a in args) + ") }"
    here = call.im.plan.source if call.im is not None and call.im.plan.source else "<agent>"
    try:
        program = parse_program(text, here)
    except AgentSpeakSyntaxError as e:
        raise ReasoningError(INTERNAL_ACTION, f".include: {e.message}") from None
    step = call.step
    clauses: list[Struct | Rule] = []
    goals: list[Struct] = []
    lib = step.plans
    for item in program.components():
        if isinstance(item, Struct | Rule):
            clauses.append(item)
        elif isinstance(item, Goal):
            goals.append(item.literal)
        elif isinstance(item, Plan):
            lib = lib.add(labelled_plan(item))
    step.plans = lib
    bb, events = add_clauses(step.beliefs, clauses, goals, step.query)
    step.set_beliefs(bb)
    step.events += tuple(events)
    return True
