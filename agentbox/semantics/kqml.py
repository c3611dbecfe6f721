"""The default plans for messages: what Jason's ``kqmlPlans.asl`` does, in agentbox's words.

ProcMsg (:func:`agentbox.semantics.messages.handle_message`) turns every message that it does
not handle at once into the goal ``+!kqml_received(Sender, Performative, Content, MsgId)``.
These plans, which every agent has after its own (they are relevant to events but not listed
among the agent's plans), handle it step by step as Jason's do, so that answers and beliefs
arrive in the same reasoning cycles as in Jason: ``askOne`` answers from a belief in one step
(or asks ``?c[source(Sender)]`` and answers ``untell`` when that fails), ``askAll`` takes two,
a told list is believed member by member (each with a new focus), and so on.
"""

from __future__ import annotations

from agentbox.lang.parser import parse_program
from agentbox.semantics.program import DEFAULT_PLANS, DEFAULT_PLANS_FROM, CompiledPlan, Key

__all__ = ["KQML_PLANS", "SOURCE"]

SOURCE = "kqmlPlans.asl"

KQML_PLANS = """
@kqml_tell_one[atomic]
+!kqml_received(S, tell, C, _)
   : .literal(C) & .ground(C) & not .list(C) & .add_nested_source(C, S, B)
  <- ++B.
@kqml_tell_list
+!kqml_received(S, tell, C, _) : .list(C) <- !kqml_tell_each(S, C).
@kqml_tell_done
+!kqml_tell_each(_, []).
@kqml_tell_next
+!kqml_tell_each(S, [H|T]) : .literal(H) & .ground(H)
  <- .add_nested_source(H, S, B); ++B; !kqml_tell_each(S, T).
@kqml_tell_skip
+!kqml_tell_each(S, [_|T]) <- !kqml_tell_each(S, T).

@kqml_untell[atomic]
+!kqml_received(S, untell, C, _) : .add_nested_source(C, S, B) <- --B.

@kqml_achieve_one
+!kqml_received(S, achieve, C, _) : not .list(C) & .add_nested_source(C, S, G) <- !!G.
@kqml_achieve_list
+!kqml_received(S, achieve, C, _) : .list(C) <- !kqml_achieve_each(S, C).
@kqml_achieve_done
+!kqml_achieve_each(_, []).
@kqml_achieve_next
+!kqml_achieve_each(S, [H|T]) <- .add_nested_source(H, S, G); !!G; !kqml_achieve_each(S, T).

@kqml_unachieve[atomic]
+!kqml_received(_, unachieve, C, _) <- .drop_desire(C).

@kqml_ask_one_believed
+!kqml_received(S, askOne, C, M) : .kqml_bel_no_source_self(C, A) <- .send(S, tell, A, M).
@kqml_ask_one_test
+!kqml_received(S, askOne, C, M)
  <- .add_nested_source(C, S, Q); ?Q; .remove_source_annot(Q, A); .send(S, tell, A, M).
@kqml_ask_one_unknown
-!kqml_received(S, askOne, C, M)[error(test_goal_failed)] <- .send(S, untell, C, M).

@kqml_ask_all
+!kqml_received(S, askAll, C, M)
  <- .findall(A, .kqml_bel_no_source_self(C, A), L); .send(S, tell, L, M).

@kqml_tell_how
+!kqml_received(S, tellHow, C, _) <- .remove_source_annot(C, P); .add_plan(P, S).
@kqml_untell_how
+!kqml_received(S, untellHow, C, _) <- .remove_plan(C, S).
@kqml_ask_how
+!kqml_received(S, askHow, C, M)
  <- .relevant_plans(C, L); .remove_source_annot(L, P); .send(S, tellHow, P, M).

@kqml_error
-!kqml_received(_, _, _, _)[error(E), error_msg(Why)]
  <- .print("Communication error -- ", E, ": ", Why).
"""


def _load() -> None:
    program = parse_program(KQML_PLANS, SOURCE)
    by_key: dict[Key, list[CompiledPlan]] = {}
    for n, plan in enumerate(program.plans):
        p = CompiledPlan(plan, DEFAULT_PLANS_FROM + n, SOURCE)
        assert p.functor is not None and p.arity is not None
        by_key.setdefault((p.op, p.ttype, p.functor, p.arity), []).append(p)
    DEFAULT_PLANS.update({k: tuple(v) for k, v in by_key.items()})


_load()
