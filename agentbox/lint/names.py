"""Names checks (AB1xx): predicates, goals, categories, quoted atoms, labels that do not meet.

Each function takes an :class:`Index` and yields :class:`Finding`s; they only read names, so
they are fast and exact.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator
from pathlib import Path

from agentbox import box
from agentbox.lang.ast import CodeTerm, Loc, Struct, Term, TriggerOp, TriggerType
from agentbox.lang.printer import format_term
from agentbox.lint.index import Index, Key, atoms_in, key_of, loc_of, walk_body
from agentbox.lint.registry import Finding

__all__ = ["NAME_CHECKS"]


def _finding(code: str, loc: Loc, message: str, hint: str = "") -> Finding:
    return Finding(code, loc.file, loc.line, loc.column, message, hint)


def _sig(k: Key) -> str:
    return f"{'~' if k[2] else ''}{k[0]}/{k[1]}"


def _distance(a: str, b: str) -> int:
    """Edit distance: insertions, deletions, substitutions and swaps of neighbours."""
    rows = [list(range(len(b) + 1))]
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            d = min(rows[-1][j] + 1, cur[j - 1] + 1, rows[-1][j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                d = min(d, rows[-2][j - 2] + 1)
            cur.append(d)
        rows.append(cur)
    return rows[-1][-1]


def _did_you_mean(name: str, candidates: set[str]) -> str | None:
    """The closest known name a typo of ``name`` could be: at most two edits away (one for
    short names), and among difflib's close matches."""
    limit = 1 if len(name) <= 5 else 2
    close = difflib.get_close_matches(name, sorted(candidates - {name}), n=5, cutoff=0.75)
    near = [c for c in close if _distance(name, c) <= limit]
    return near[0] if near else None


#: the folder of the Agent in a Box library: its behaviours test percepts a model may not give
BOX_FOLDER = Path(box.__file__).resolve().parent


def _in_box(file: str) -> bool:
    return Path(file).resolve().parent == BOX_FOLDER


def _untold(ix: Index) -> Iterator[tuple[Key, Loc, str | None]]:
    """Each predicate tested but never believed, added, perceived or derived, once per line,
    with the known name it is likely a typo of. Unless the environment declares all its
    percepts any predicate may come from it, so then only the near misses."""
    known = ix.believable()
    names = {k[0] for k in known}
    seen: set[tuple[Key, str, int]] = set()
    for lit, loc in ix.tested:
        k = key_of(lit)
        if k in known or lit.functor.startswith("'"):
            continue
        if (k, loc.file, loc.line) in seen:
            continue
        seen.add((k, loc.file, loc.line))
        guess = _did_you_mean(lit.functor, names)
        if guess is None and not ix.source.percepts_complete:
            continue
        yield k, loc, guess


def unknown_predicates(ix: Index) -> Iterator[Finding]:
    """AB101: a predicate nothing gives the agent (outside the box: see AB107)."""
    for k, loc, guess in _untold(ix):
        if guess is None and _in_box(loc.file):
            continue
        hint = f"did you mean {guess}?" if guess else "no belief, rule or percept has this name"
        yield _finding(
            "AB101",
            loc,
            f"{_sig(k)} is tested but never believed, added, perceived or derived",
            hint,
        )


def inert_box_behaviours(ix: Index) -> Iterator[Finding]:
    """AB107: a box behaviour tests a percept this model never gives (the car has no battery,
    so the resource behaviour never runs): information, since the box serves every model."""
    for k, loc, guess in _untold(ix):
        if guess is None and _in_box(loc.file):
            yield _finding(
                "AB107",
                loc,
                f"{_sig(k)} is never given to this agent: this box behaviour stays inert",
                "fine when the model has no use for it; else declare or perceive it",
            )


def unhandled_goals(ix: Index) -> Iterator[Finding]:
    """AB102: ``!g`` (or an initial goal) with no ``+!g`` plan of that name and arity."""
    handled = {g[0] for g in ix.goal_handlers}
    for goal, loc in ix.adopted:
        if ix.handles(goal):
            continue
        guess = _did_you_mean(goal.functor, handled)
        hint = f"did you mean !{guess}?" if guess else f"add a plan +!{goal.functor}"
        yield _finding(
            "AB102",
            loc,
            f"goal {goal.functor}/{len(goal.args)} is adopted but no plan handles it",
            hint,
        )


def categories_without_plans(ix: Index) -> Iterator[Finding]:
    """AB103: ``safety(pedestrian)`` with no plan whose trigger is on ``pedestrian``."""
    functors = {
        p.trigger.literal.functor for p in ix.plans if isinstance(p.trigger.literal, Struct)
    }
    for cat, arg, belief in ix.category_beliefs():
        name: str | None = None
        if isinstance(arg, Struct) and not arg.args:
            name = arg.functor
        elif isinstance(arg, CodeTerm):
            t = arg.as_trigger()
            if t is not None and isinstance(t.literal, Struct):
                name = t.literal.functor
        if name is None or name in functors:
            continue
        guess = _did_you_mean(name, functors)
        hint = f"did you mean {guess}?" if guess else "a plan's trigger may be missing or misspelt"
        yield _finding(
            "AB103",
            loc_of(belief, ix.top),
            f"{cat}({format_term(arg)}) names a trigger no plan has",
            hint,
        )


def _quoted_plain(t: Struct) -> str | None:
    f = t.functor
    if len(f) >= 2 and f[0] == "'" and f[-1] == "'" and not t.args:
        return f[1:-1]
    return None


def quoted_atoms(ix: Index) -> Iterator[Finding]:
    """AB104: ``'abc'`` where the program also uses the plain ``abc`` — in Jason 3.3 they are
    different atoms, so a comparison or unification of the two never succeeds."""
    plain: set[str] = set()
    quoted: list[tuple[Struct, Loc]] = []
    for term, loc in _all_terms(ix):
        for a in atoms_in(term):
            q = _quoted_plain(a)
            if q is None:
                plain.add(a.functor)
            else:
                quoted.append((a, loc_of(a, loc)))
    for goal, _ in ix.adopted:
        plain.add(goal.functor)
    seen = set()
    for a, loc in quoted:
        q = _quoted_plain(a)
        if q in plain and (loc.file, loc.line, loc.column) not in seen:
            seen.add((loc.file, loc.line, loc.column))
            yield _finding(
                "AB104",
                loc,
                f"{a.functor} is a different atom from {q} (Jason 3.3 keeps the quotes)",
                f"write {q} without quotes",
            )


def _all_terms(ix: Index) -> Iterator[tuple[Term, Loc]]:
    for b in ix.facts:
        yield b, loc_of(b, ix.top)
    for r in ix.rules:
        loc = loc_of(r, ix.top)
        yield r.head, loc
        yield r.body, loc
    for p in ix.plans:
        loc = loc_of(p, ix.top)
        yield p.trigger.literal, loc
        if p.context is not None:
            yield p.context, loc
        for deed, cond in walk_body(p.body):
            if deed is not None:
                yield deed.term, loc_of(deed, loc)
            elif cond is not None:
                yield cond, loc


def added_never(ix: Index) -> Iterator[Finding]:
    """AB105: a ``+b`` plan for a belief the program removes but never adds or starts with."""
    percepts = ix.source.percepts if ix.source.percepts_complete else None
    for k, plans in ix.belief_triggers.items():
        if k not in ix.removed or k in ix.added or k in ix.initial or k in ix.source.told:
            continue
        if percepts is not None and k in percepts:
            continue
        for p in plans:
            t = p.trigger
            if t.op is TriggerOp.ADD and t.type is TriggerType.BELIEF:
                hint = "the belief is only removed (-b)" + (
                    "; unless the environment perceives it" if percepts is None else ""
                )
                yield _finding(
                    "AB105", loc_of(p, ix.top), f"+{_sig(k)} plan: the belief is never added", hint
                )


_GOAL_CALLS = {".drop_desire", ".drop_intention", ".succeed_goal", ".fail_goal", ".drop_event"}
_LABEL_CALLS = {".remove_plan": 0, ".plan_label": 1}


def plan_references(ix: Index) -> Iterator[Finding]:
    """AB106: ``.succeed_goal(g)`` (and the other goal calls) for a goal no plan handles and
    nothing adopts, and ``.remove_plan(l)`` for a label no plan has."""
    adopted = {(g.functor, len(g.args)) for g, _ in ix.adopted}
    for call, loc in ix.calls:
        if call.functor in _GOAL_CALLS and call.args:
            g = call.args[0]
            if (
                isinstance(g, Struct)
                and not ix.handles(g)
                and (g.functor, len(g.args)) not in adopted
            ):
                yield _finding(
                    "AB106",
                    loc,
                    f"{call.functor}({format_term(g)}): no plan handles {g.functor}/{len(g.args)}",
                    "the call never finds this goal",
                )
        idx = _LABEL_CALLS.get(call.functor)
        if idx is not None and len(call.args) > idx:
            label = call.args[idx]
            if isinstance(label, Struct) and not label.args and label.functor not in ix.labels:
                guess = _did_you_mean(label.functor, ix.labels)
                yield _finding(
                    "AB106",
                    loc,
                    f"{call.functor}: no plan is labelled {label.functor}",
                    f"did you mean {guess}?" if guess else "",
                )


#: the names checks, by code
NAME_CHECKS = {
    "AB101": unknown_predicates,
    "AB102": unhandled_goals,
    "AB103": categories_without_plans,
    "AB104": quoted_atoms,
    "AB105": added_never,
    "AB106": plan_references,
    "AB107": inert_box_behaviours,
}
