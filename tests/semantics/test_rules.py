"""One or more tests per rule of the reasoning cycle (``agentbox.semantics.rules``), each
looking at the state the rule leaves: beliefs, events, intentions, pending actions.

Most tests run whole cycles (``run_cycle``) and look at the state after one of them; a cycle
fires several rules (SelEv → ... → ExecInt → ClrInt), so each test names the rule it is about
and checks ``Transition.rules`` as well as the state.
"""

from __future__ import annotations

from collections.abc import Iterable

import pytest

from agentbox.lang.ast import Struct, Term, Trigger
from agentbox.lang.parser import parse_program, parse_term
from agentbox.lang.printer import format_term, print_body, print_trigger
from agentbox.semantics.control import ForEach, Loop
from agentbox.semantics.cycle import run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.rules import appl_pl, rel_pl
from agentbox.semantics.state import IM, AgentState, Event, Intention, Message
from agentbox.semantics.step import Step, Transition
from agentbox.semantics.terms import resolve

from .harness import run

# ---- helpers -------------------------------------------------------------------------------


def load(src: str) -> AgentState:
    return load_agent(parse_program(src, "test.asl"), "ag")


def lit(text: str) -> Struct:
    t = parse_term(text)
    assert isinstance(t, Struct)
    return t


def cycles(state: AgentState, n: int, **kw: object) -> tuple[list[Transition], AgentState]:
    """``n`` cycles with the same inputs each time; the transitions and the last state."""
    out = []
    for _ in range(n):
        t, state = run_cycle(state, **kw)  # type: ignore[arg-type]
        out.append(t)
    return out, state


def texts(terms: Iterable[Term]) -> list[str]:
    return [format_term(t) for t in terms]


def trig(x: Event | Trigger | None) -> str | None:
    if x is None:
        return None
    return print_trigger(x.trigger if isinstance(x, Event) else x)


def events(state: AgentState) -> list[tuple[str, int | None]]:
    """The event queue: each trigger and the intention waiting on it (None: external)."""
    return [
        (print_trigger(e.trigger), e.intention.iid if e.intention is not None else None)
        for e in state.events
    ]


def annots(e: Event) -> set[str]:
    lit_ = e.trigger.literal
    assert isinstance(lit_, Struct)
    return set(texts(lit_.annots))


def formula_text(f: object) -> str:
    if isinstance(f, Loop):
        return "<while>"
    if isinstance(f, ForEach):
        return "<for>"
    return print_body((f,))  # type: ignore[arg-type]


def rest(im: IM) -> list[str]:
    """The formulas the intended means still has to run."""
    return [formula_text(f) for f in im.body] if im.body is not None else []


def frames(i: Intention) -> list[tuple[str, list[str]]]:
    """An intention's stack, bottom first: each IM's trigger and remaining body."""
    return [(print_trigger(im.trigger), rest(im)) for im in i.ims]


def value(im: IM, var: str) -> str | None:
    """The value the intended means gives a variable (None: unbound)."""
    if var not in im.subst:
        return None
    return format_term(resolve(im.subst[var], im.subst))


def believes(state: AgentState, text: str) -> bool:
    return lit(text) in state.beliefs


def beliefs_of(state: AgentState, functor: str, arity: int) -> list[str]:
    return [
        format_term(b) for b in state.beliefs.predicate(functor, arity) if isinstance(b, Struct)
    ]


def only_running(state: AgentState) -> Intention:
    (i,) = state.running
    return i


# ---- Perceive (BUF) --------------------------------------------------------------------------


def test_perceive_adds_new_percepts_as_beliefs_with_source_percept() -> None:
    s = load("+p(X) <- .print(X).")
    t, s1 = run_cycle(s, percepts=[lit("p(1)"), lit("q")])
    assert "Perceive" in t.rules
    assert texts(t.added) == ["p(1)[source(percept)]", "q[source(percept)]"]
    assert believes(s1, "p(1)[source(percept)]") and believes(s1, "q[source(percept)]")
    assert not believes(s1, "p(1)[source(self)]")


def test_perceive_makes_an_event_of_each_percept_a_plan_can_handle() -> None:
    s = load("+p(X) <- .print(X); .print(done).")
    t, s1 = run_cycle(s, percepts=[lit("p(1)"), lit("q")])
    # +p(1) was the only event (no plan for +q) and was handled in this cycle
    assert trig(t.event) == "+p(1)[source(percept)]"
    assert s1.events == ()
    assert frames(only_running(s1)) == [("+p(1)[source(percept)]", [".print(done)"])]


def test_perceive_removes_percepts_no_longer_perceived_with_an_event() -> None:
    s = load("-p(X) <- .print(gone, X); .print(done).")
    _, s1 = run_cycle(s, percepts=[lit("p(1)"), lit("p(2)")])
    assert s1.events == ()  # no plan for +p
    t, s2 = run_cycle(s1, percepts=[lit("p(2)")])
    assert "Perceive" in t.rules
    assert texts(t.removed) == ["p(1)[source(percept)]"]
    assert beliefs_of(s2, "p", 1) == ["p(2)[source(percept)]"]
    assert trig(t.event) == "-p(1)[source(percept)]"
    assert t.outputs == ("gone1",)


def test_perceive_removals_come_before_additions_in_the_event_queue() -> None:
    s = load("+p(X) <- .print(p). -q <- .print(q).")
    _, s1 = run_cycle(s, percepts=[lit("q")])
    t, s2 = run_cycle(s1, percepts=[lit("p(1)")])
    assert trig(t.event) == "-q[source(percept)]"
    assert events(s2) == [("+p(1)[source(percept)]", None)]


def test_perceive_keeps_a_belief_that_still_has_another_source() -> None:
    s = load("p(1).")
    _, s1 = run_cycle(s, percepts=[lit("p(1)")])
    assert beliefs_of(s1, "p", 1) == ["p(1)[source(percept),source(self)]"]
    t, s2 = run_cycle(s1, percepts=[])
    assert texts(t.removed) == ["p(1)[source(percept)]"]
    assert beliefs_of(s2, "p", 1) == ["p(1)[source(self)]"]


def test_perceiving_the_same_percepts_again_changes_nothing() -> None:
    s = load("+p(X) <- .print(X).")
    _, s1 = run_cycle(s, percepts=[lit("p(1)")])
    t, s2 = run_cycle(s1, percepts=[lit("p(1)")])
    assert "Perceive" not in t.rules
    assert t.added == () and t.removed == ()
    assert s2.beliefs == s1.beliefs and s2.events == ()


def test_no_percepts_this_cycle_leaves_percept_beliefs_alone() -> None:
    s = load("")
    _, s1 = run_cycle(s, percepts=[lit("p(1)")])
    t, s2 = run_cycle(s1, percepts=None)
    assert "Perceive" not in t.rules
    assert believes(s2, "p(1)[source(percept)]")


# ---- ProcMsg ---------------------------------------------------------------------------------


def tell(content: str, ilf: str = "tell", sender: str = "bob", n: int = 1) -> Message:
    return Message(sender, "ag", ilf, parse_term(content), f"mid{n}")


def test_a_told_message_becomes_a_belief_from_the_sender_and_an_event() -> None:
    s = load("+hello(X)[source(A)] <- .print(A, X); .print(done).")
    t, s1 = run_cycle(s, messages=[tell("hello(1)")])
    assert "ProcMsg" in t.rules
    assert s1.mailbox == ()
    assert believes(s1, "hello(1)[source(bob)]")
    assert texts(t.added) == ["hello(1)[source(bob)]"]
    assert trig(t.event) == "+hello(1)[source(bob)]"
    assert t.outputs == ("bob1",)


def test_one_message_is_handled_per_cycle() -> None:
    s = load("")
    t, s1 = run_cycle(s, messages=[tell("a", n=1), tell("b", n=2)])
    assert "ProcMsg" in t.rules
    assert believes(s1, "a[source(bob)]") and not believes(s1, "b[source(bob)]")
    assert [format_term(m.content) for m in s1.mailbox] == ["b"]
    _, s2 = run_cycle(s1)
    assert believes(s2, "b[source(bob)]") and s2.mailbox == ()


def test_an_untold_message_removes_the_senders_belief() -> None:
    """Jason's kqmlPlans: an untell is the goal ``!kqml_received(bob, untell, C, Id)``,
    whose (atomic) plan removes the belief with a new focus; that ``-hello`` event comes next."""
    s = load("-hello(X)[source(A)] <- .print(A).")
    _, s1 = run_cycle(s, messages=[tell("hello(1)")])
    t, s2 = run_cycle(s1, messages=[tell("hello(1)", "untell", n=2)])
    assert trig(t.event) == "+!kqml_received(bob,untell,hello(1),mid2)"
    assert texts(t.removed) == ["hello(1)[source(bob)]"]
    assert not believes(s2, "hello(1)")
    t, _ = run_cycle(s2)
    assert trig(t.event) == "-hello(1)[source(bob)]"


def test_an_achieve_message_posts_an_external_goal_from_the_sender() -> None:
    s = load("+!g[source(A)] <- .print(A); .print(done).")
    t, s1 = run_cycle(s, messages=[tell("g", "achieve")])
    assert "ProcMsg" in t.rules and "AddIM" in t.rules
    assert trig(t.event) == "+!g[source(bob)]"
    assert t.event is not None and t.event.intention is None
    assert frames(only_running(s1)) == [("+!g[source(bob)]", [".print(done)"])]


# ---- SelEv -----------------------------------------------------------------------------------


def test_sel_ev_takes_the_first_event_of_the_queue() -> None:
    s = load("!a. !b. +!a <- .print(a). +!b <- .print(b).")
    t, s1 = run_cycle(s)
    assert "SelEv" in t.rules
    assert trig(t.event) == "+!a[source(self)]"
    assert events(s1) == [("+!b[source(self)]", None)]


def test_sel_ev_takes_the_event_of_an_atomic_intention_before_older_events() -> None:
    s = load("!a. !b. @pa[atomic] +!a <- !c. +!c <- .print(c). +!b <- .print(b).")
    _, s1 = run_cycle(s)
    assert events(s1) == [("+!b[source(self)]", None), ("+!c[source(self)]", 0)]
    t, s2 = run_cycle(s1)
    assert trig(t.event) == "+!c[source(self)]"
    assert events(s2) == [("+!b[source(self)]", None)]
    assert t.outputs == ("c",)


def test_sel_ev_selects_nothing_while_an_atomic_intention_runs() -> None:
    s = load("!a. !b. @pa[atomic] +!a <- .print(a1); .print(a2). +!b <- .print(b).")
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1)
    assert "SelEv" not in t.rules
    assert t.outputs == ("a2",)
    assert events(s2) == [("+!b[source(self)]", None)]


# ---- Rel2 / Appl2 / Discard / Rel2Int ---------------------------------------------------------


def test_a_goal_without_relevant_plan_fails_with_no_relevant() -> None:
    s = load("!g. -!g[error(E)] <- .print(E).")
    t, s1 = run_cycle(s)
    assert "Rel2" in t.rules and "AddIM" not in t.rules
    assert [(f.kind, f.dropped) for f in t.failures] == [("no_relevant", False)]
    ((fail, where),) = events(s1)
    assert fail.startswith("-!g[") and where is None
    assert {"error(no_relevant)", "code(g[source(self)])", "source(self)"} <= annots(s1.events[0])


def test_a_goal_without_applicable_plan_fails_with_no_applicable() -> None:
    s = load("!g. +!g : false <- .print(never). -!g[error(E)] <- .print(E).")
    t, s1 = run_cycle(s)
    assert "Appl2" in t.rules and "Rel2" not in t.rules
    assert [f.kind for f in t.failures] == ["no_applicable"]
    assert "error(no_applicable)" in annots(s1.events[0])
    _, s2 = run_cycle(s1)
    assert s2.running == () and s2.events == ()


def test_a_goal_without_plan_nor_failure_plan_is_dropped() -> None:
    s = load("!g.")
    t, s1 = run_cycle(s)
    assert "Rel2" in t.rules
    assert [(f.kind, f.dropped) for f in t.failures] == [("no_relevant", True)]
    assert s1.idle()


# Jason's Intention.findEventForFailure starts from the event's trigger and then looks at
# every intended means from the top of the stack down, so the goal that posted the event is
# the first one tried after the event's own.
@pytest.mark.parametrize(
    ("src", "handled_by"),
    [
        ("!g. +!g <- !h. -!g <- .print(g).", ["g"]),
        ("!g. +!g <- !k. +!k <- !h. -!k <- .print(k). -!g <- .print(g).", ["k"]),
    ],
)
def test_a_subgoal_without_plan_fails_the_goal_that_posted_it(
    src: str, handled_by: list[str]
) -> None:
    r = run(src, max_cycles=50)
    assert r.outputs == handled_by


def test_an_external_belief_event_without_plan_is_discarded_and_another_selected() -> None:
    s = load("b. !g. +!g <- .print(g); .print(done).")
    assert events(s)[0] == ("+b[source(self)]", None)
    t, s1 = run_cycle(s)
    assert "Discard" in t.rules and "AddIM" in t.rules
    assert trig(t.event) == "+!g[source(self)]"
    assert s1.events == ()
    assert frames(only_running(s1)) == [("+!g[source(self)]", [".print(done)"])]


def test_a_belief_event_of_an_intention_without_plan_lets_it_go_on() -> None:
    s = load("!g. +!g <- +b; .print(after).")
    _, s1 = run_cycle(s)
    assert events(s1) == [("+b[source(self)]", 0)] and s1.running == ()
    t, s2 = run_cycle(s1)
    assert "Rel2Int" in t.rules
    assert t.failures == ()
    assert t.outputs == ("after",)
    assert s2.idle()


# ---- RelPl / ApplPl ------------------------------------------------------------------------


def applicable(state: AgentState, event: int = 0, wanted: str = "all") -> list[str]:
    """The names of the applicable plans for one of the state's events, in order."""
    step = Step.start(state)
    step.event = state.events[event]
    return [o.plan.name for o in appl_pl(step, rel_pl(step), wanted)]


def test_relevant_plans_are_those_whose_trigger_unifies_with_the_event() -> None:
    s = load("!g(1). +!g(2) <- .print(two). +!g(X) <- .print(X); .print(done). +!h <- .print(h).")
    step = Step.start(s)
    step.event = s.events[0]
    assert [p.name for p in rel_pl(step)] == ["p0", "p1"]  # same functor and arity
    assert applicable(s) == ["p1"]  # g(2) does not unify with g(1)
    t, s1 = run_cycle(s)
    assert t.plan is not None and t.plan.name == "p1"
    assert value(only_running(s1).top, "X") == "1"


def test_applicable_plans_are_filtered_by_their_context_in_program_order() -> None:
    s = load(
        """
        v(2).
        !g(2).
        +!g(X) : X > 5 <- .print(big).
        +!g(X) : v(X) <- .print(v).
        +!g(X) : X < 3 <- .print(small).
        +!g(X) : v(3) <- .print(v3).
        +!g(X) <- .print(any).
        """
    )
    assert applicable(s, event=1) == ["p1", "p2", "p4"]
    assert applicable(s, event=1, wanted="first") == ["p1"]


def test_all_unifs_plans_are_applicable_once_per_answer_of_their_context() -> None:
    s = load("v(1). v(2). !g. @all[all_unifs] +!g : v(X) <- .print(X). +!g <- .print(none).")
    assert applicable(s, event=2) == ["all", "all", "p1"]


def test_the_contexts_bindings_go_into_the_intended_means() -> None:
    s = load("v(7). !g. +!g : v(X) & Y = X + 1 <- .print(X); .print(Y).")
    t, s1 = run_cycle(s)
    assert t.outputs == ("7",)
    top = only_running(s1).top
    assert value(top, "X") == "7" and value(top, "Y") == "8"
    assert rest(top) == [".print(Y)"]


# ---- SelAppl -------------------------------------------------------------------------------


def test_sel_appl_takes_the_first_applicable_plan_in_program_order() -> None:
    s = load("!g. +!g : false <- .print(no). @first +!g <- .print(first). +!g <- .print(second).")
    t, _ = run_cycle(s)
    assert "SelAppl" in t.rules
    assert t.plan is not None and t.plan.name == "first"
    assert t.outputs == ("first",)


# ---- AddIM ---------------------------------------------------------------------------------


def test_an_external_event_starts_a_new_intention() -> None:
    s = load("!g. +!g <- .print(a); .print(b).")
    t, s1 = run_cycle(s)
    assert "AddIM" in t.rules
    i = only_running(s1)
    assert i.iid == 0 and t.intention == 0
    assert frames(i) == [("+!g[source(self)]", [".print(b)"])]
    assert i.top.plan.name == "p0"


def test_a_new_intention_gets_the_smallest_free_number() -> None:
    s = load("!a. !b. !c. +!a <- .print(a1); .print(a2). +!b <- .print(b1). +!c <- .print(c1).")
    _, s1 = run_cycle(s)  # a: intention 0
    _, s2 = run_cycle(s1)  # b: intention 1, a runs a2 and finishes
    assert [i.iid for i in s2.running] == [1]
    t, s3 = run_cycle(s2)  # c: 0 is free again
    assert t.event is not None and trig(t.event) == "+!c[source(self)]"
    assert [i.iid for i in s3.running] == [0]


def test_an_internal_event_pushes_the_plan_on_the_intention_that_posted_it() -> None:
    s = load("!g. +!g <- !h; .print(after). +!h <- .print(h1); .print(h2).")
    _, s1 = run_cycle(s)
    assert events(s1) == [("+!h[source(self)]", 0)] and s1.running == ()
    t, s2 = run_cycle(s1)
    assert "AddIM" in t.rules and t.intention == 0
    i = only_running(s2)
    assert i.iid == 0
    assert frames(i) == [
        ("+!g[source(self)]", ["!h", ".print(after)"]),
        ("+!h[source(self)]", [".print(h2)"]),
    ]


def test_a_tail_call_replaces_the_finished_caller() -> None:
    s = load("!c(0). +!c(N) : N < 2 <- !c(N + 1). +!c(N) <- .print(N); .print(end).")
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1)
    assert "AddIM(TRO)" in t.rules and "AddIM" not in t.rules
    ((_, iid),) = events(s2)
    assert iid == 0
    waiting = s2.events[0].intention
    assert waiting is not None
    assert frames(waiting) == [("+!c(1)[source(self)]", ["!c(N + 1)"])]


def test_no_tail_call_optimisation_when_the_goal_is_not_the_last_formula() -> None:
    s = load("!c(0). +!c(N) : N < 1 <- !c(N + 1); .print(N). +!c(N) <- .print(end); .print(end2).")
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1)
    assert "AddIM" in t.rules and "AddIM(TRO)" not in t.rules
    assert [t for t, _ in frames(only_running(s2))] == [
        "+!c(0)[source(self)]",
        "+!c(1)[source(self)]",
    ]


def test_no_tail_call_optimisation_for_another_goal() -> None:
    s = load("!g. +!g <- !h. +!h <- .print(h1); .print(h2).")
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1)
    assert "AddIM" in t.rules and "AddIM(TRO)" not in t.rules
    assert [trig_ for trig_, _ in frames(only_running(s2))] == [
        "+!g[source(self)]",
        "+!h[source(self)]",
    ]


def test_tail_calls_still_return_bindings_to_the_caller() -> None:
    r = run(
        "!g. +!g <- !c(0, R); .print(R). +!c(N, R) : N < 3 <- !c(N + 1, R). +!c(N, R) <- R = N."
    )
    assert r.outputs == ["3"]
    assert sum("AddIM(TRO)" in t.rules for t in r.transitions) == 3
    assert max(len(i.ims) for s in r.states for i in s.intentions()) == 2


# ---- ProcAct -------------------------------------------------------------------------------


ACT = "!g. +!g <- move(up); .print(moved).\n-!g[error(E), error_msg(M)] <- .print(E, M).\n"


def test_an_action_waits_for_its_feedback() -> None:
    s = load(ACT)
    _, s1 = run_cycle(s)
    (pa,) = s1.pending
    assert pa.aid == 0 and format_term(pa.action) == "move(up)"
    assert s1.running == ()
    assert rest(pa.intention.top) == ["move(up)", ".print(moved)"]
    t, s2 = run_cycle(s1)  # no feedback yet: nothing to do
    assert t.rules == ()
    assert s2.pending == s1.pending


def test_action_success_resumes_the_intention_past_the_action() -> None:
    s = load(ACT)
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1, feedback=[(0, True, "")])
    assert "ProcAct" in t.rules and "Fail" not in t.rules
    assert s2.pending == () and s2.feedback == ()
    assert t.outputs == ("moved",)  # resumed and run in the same cycle
    assert s2.idle()


def test_action_failure_fails_the_goal_with_action_failed() -> None:
    s = load(ACT)
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1, feedback=[(0, False, "blocked")])
    assert "ProcAct" in t.rules and "Fail" in t.rules
    assert s2.pending == () and s2.running == ()
    ((fail, iid),) = events(s2)
    assert fail.startswith("-!g[") and iid == 0
    assert {"error(action_failed)", 'error_msg("blocked")'} <= annots(s2.events[0])
    t, _ = run_cycle(s2)
    assert t.outputs == ("action_failedblocked",)


# Jason's TransitionSystem.generateGoalDeletion calls setDefaultFailureAnnots with the current
# step of the intention (the action, still there after a failure), which always adds code(...),
# code_src(...) and code_line(...) to the -!g event.
def test_action_failure_event_names_the_action_and_its_line() -> None:
    r = run(
        '!g.\n+!g <- move(up).\n-!g[code(C), code_line(L)] <- .print(C, " ", L).\n',
        act=lambda a: False,
    )
    assert r.outputs == ["move(up) 2"]


def test_feedback_for_an_unknown_action_is_ignored() -> None:
    s = load(ACT)
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1, feedback=[(7, True, "")])
    assert "ProcAct" not in t.rules
    assert s2.pending == s1.pending and s2.feedback == ()


# ---- SelInt --------------------------------------------------------------------------------


def test_sel_int_runs_the_intentions_round_robin() -> None:
    s = load("!a. !b. +!a <- .print(a1); .print(a2); .print(a3). +!b <- .print(b1); .print(b2).")
    ts, _ = cycles(s, 5)
    assert [t.intention for t in ts] == [0, 0, 1, 0, 1]
    _, s2 = cycles(s, 2)
    assert [i.iid for i in s2.running] == [1, 0]  # the one that ran went to the back


def test_sel_int_takes_an_atomic_intention_first() -> None:
    s = load(
        "!a. !b. +!a <- .print(a1); .print(a2); .print(a3). "
        "@pb[atomic] +!b <- .print(b1); .print(b2); .print(b3)."
    )
    ts, s3 = cycles(s, 3)
    assert [t.intention for t in ts] == [0, 1, 1]
    assert [t.outputs for t in ts] == [("a1",), ("b1",), ("b2",)]
    assert [i.iid for i in s3.running] == [0, 1]


def test_sel_int_runs_nothing_while_an_atomic_intention_waits_for_an_action() -> None:
    s = load("!a. !b. +!a <- .print(a1); .print(a2). @pb[atomic] +!b <- act; .print(b2).")
    _, s2 = cycles(s, 2)
    assert [format_term(p.action) for p in s2.pending] == ["act"]
    t, s3 = run_cycle(s2)
    assert "SelInt" not in t.rules and t.outputs == ()
    assert [i.iid for i in s3.running] == [0]
    t, _ = run_cycle(s3, feedback=[(0, True, "")])
    assert t.intention == 1 and t.outputs == ("b2",)


# ---- ExecInt, one test per kind of body formula --------------------------------------------


def first_formula(body: str, extra: str = "") -> tuple[Transition, AgentState]:
    """One cycle of ``+!g <- <body>; .print(next).``: the goal's plan is adopted and the first
    formula of its body runs."""
    return run_cycle(load(f"!g.\n+!g <- {body}; .print(next).\n{extra}"))


def test_exec_action_sends_it_to_the_environment() -> None:
    t, s = first_formula("move(X)", "")
    # an unbound argument is sent as it is
    assert "ExecInt" in t.rules
    assert texts(t.actions) == ["move(X)"]
    (pa,) = s.pending
    assert pa.intention.iid == 0 and s.running == ()


def test_exec_action_instantiates_its_arguments() -> None:
    t, s = run_cycle(load("!g(3). +!g(N) <- move(N + 1, up)."))
    assert texts(t.actions) == ["move(4,up)"]
    assert texts(p.action for p in s.pending) == ["move(4,up)"]


def test_exec_internal_action_binds_and_goes_on() -> None:
    t, s = first_formula(".my_name(N)")
    top = only_running(s).top
    assert value(top, "N") == "ag"
    assert rest(top) == [".print(next)"]
    assert t.actions == ()


def test_exec_achieve_posts_an_internal_goal_and_suspends_the_intention() -> None:
    _, s = first_formula("!h(X)")
    assert events(s) == [("+!h(_1)[source(self)]", 0)]
    assert s.running == ()
    e = s.events[0]
    assert e.intention is not None
    assert rest(e.intention.top) == ["!h(X)", ".print(next)"]  # past it only when h is done
    assert isinstance(e.trigger.literal, Struct)
    assert texts(e.trigger.literal.args) == ["_1"]


def test_exec_achieve_new_focus_posts_an_external_goal_and_goes_on() -> None:
    _, s = first_formula("!!h(1)")
    assert events(s) == [("+!h(1)[source(self)]", None)]
    assert rest(only_running(s).top) == [".print(next)"]


def test_exec_test_goal_binds_from_the_beliefs() -> None:
    _, s = first_formula("?b(X)", "b(5).")
    top = only_running(s).top
    assert value(top, "X") == "5"
    assert rest(top) == [".print(next)"]


def test_exec_test_goal_without_answer_fails_with_test_goal_failed() -> None:
    t, s = first_formula("?b(X)", "-!g[error(E)] <- .print(E).")
    assert "Fail" in t.rules
    assert [f.kind for f in t.failures] == ["test_goal_failed"]
    ((fail, iid),) = events(s)
    assert fail.startswith("-!g[") and iid == 0
    assert {"error(test_goal_failed)", "code(b(X))"} <= annots(s.events[0])


def test_exec_test_goal_without_answer_posts_a_test_event_when_a_plan_handles_it() -> None:
    t, s = first_formula("?b(X)", "+?b(7).")
    assert "Fail" not in t.rules
    assert events(s) == [("+?b(_1)[source(self)]", 0)]
    t, s = run_cycle(s)
    top = only_running(s).top
    assert value(top, "X") == "7"
    assert rest(top) == [".print(next)"]


def test_exec_add_belief_adds_it_and_waits_on_its_event() -> None:
    t, s = first_formula("+b(1)", "b(0).")
    assert texts(t.added) == ["b(1)[source(self)]"]
    assert beliefs_of(s, "b", 1) == ["b(1)[source(self)]", "b(0)[source(self)]"]  # in front
    assert events(s) == [("+b(1)[source(self)]", 0)]  # +b(0) was discarded before
    assert s.running == ()


def test_exec_add_belief_already_believed_goes_on_without_event() -> None:
    t, s = run_cycle(load("b. !g. +!g <- +b; .print(next)."))
    assert t.added == ()
    assert s.events == ()
    assert rest(only_running(s).top) == [".print(next)"]


def test_exec_add_belief_at_the_end_and_at_the_beginning() -> None:
    s = load("p(1). p(2). !g. +!g <- +>p(3); +<p(0); .print(done).")
    _, s1 = run_cycle(s)
    assert beliefs_of(s1, "p", 1) == [
        "p(1)[source(self)]",
        "p(2)[source(self)]",
        "p(3)[source(self)]",
    ]
    _, s2 = run_cycle(s1)
    assert beliefs_of(s2, "p", 1) == [
        "p(0)[source(self)]",
        "p(1)[source(self)]",
        "p(2)[source(self)]",
        "p(3)[source(self)]",
    ]


def test_exec_delete_belief_removes_it_and_waits_on_its_event() -> None:
    t, s = first_formula("-b(1)", "b(1). b(2).")
    assert texts(t.removed) == ["b(1)[source(self)]"]
    assert beliefs_of(s, "b", 1) == ["b(2)[source(self)]"]
    assert ("-b(1)[source(self)]", 0) in events(s)
    assert s.running == ()


def test_exec_delete_belief_with_a_free_variable_removes_the_first_match() -> None:
    t, s = first_formula("-b(X)", "b(1). b(2).")
    assert texts(t.removed) == ["b(1)[source(self)]"]
    assert beliefs_of(s, "b", 1) == ["b(2)[source(self)]"]


def test_exec_delete_belief_not_believed_goes_on() -> None:
    t, s = first_formula("-b(1)")
    assert t.removed == () and s.events == ()
    assert rest(only_running(s).top) == [".print(next)"]


def test_exec_replace_belief_removes_the_old_and_adds_the_new() -> None:
    t, s = first_formula("-+n(5)", "n(0).\n-n(X) <- .print(X).")
    assert texts(t.removed) == ["n(0)[source(self)]"]
    assert texts(t.added) == ["n(5)[source(self)]"]
    assert beliefs_of(s, "n", 1) == ["n(5)[source(self)]"]
    # the deletion is an external event, the addition the intention's own
    assert events(s)[-2:] == [("-n(0)[source(self)]", None), ("+n(5)[source(self)]", 0)]


def test_exec_delete_belief_new_focus_posts_an_external_event_and_goes_on() -> None:
    t, s = first_formula("--b", "b.\n-b <- .print(gone).")
    assert texts(t.removed) == ["b[source(self)]"]
    assert not believes(s, "b")
    assert ("-b[source(self)]", None) in events(s)
    assert rest(only_running(s).top) == [".print(next)"]


def test_exec_add_belief_new_focus_posts_an_external_event_and_goes_on() -> None:
    t, s = first_formula("++b", "+b <- .print(added).")
    assert texts(t.added) == ["b[source(self)]"]
    assert events(s) == [("+b[source(self)]", None)]
    assert rest(only_running(s).top) == [".print(next)"]


def test_exec_unification_evaluates_arithmetic() -> None:
    _, s = first_formula("X = 1 + 2 * 3")
    top = only_running(s).top
    assert value(top, "X") == "7"
    assert rest(top) == [".print(next)"]


def test_exec_constraint_that_holds_goes_on() -> None:
    _, s = first_formula("X = 4; X > 3")
    _, s = run_cycle(s)
    assert rest(only_running(s).top) == [".print(next)"]


def test_exec_constraint_that_fails_fails_the_goal() -> None:
    _, s = first_formula("X = 1; X > 3", "-!g[error(E)] <- .print(E).")
    t, s = run_cycle(s)
    assert "Fail" in t.rules
    assert [f.kind for f in t.failures] == ["constraint_failed"]
    assert {"error(constraint_failed)", "code(1 > 3)"} <= annots(s.events[0])
    assert s.running == ()


@pytest.mark.parametrize(
    ("n", "branch"), [(7, ".print(big)"), (3, ".print(mid)"), (1, ".print(small)")]
)
def test_exec_if_elif_else_runs_the_first_branch_whose_condition_holds(n: int, branch: str) -> None:
    """Each ``elif`` is a step of its own: Jason parses it as an ``if`` in the else branch
    (AS2JavaParser.jj stmtIFCommon, stdlib/if_then_else.java)."""
    s = load(
        f"!g({n}). +!g(N) <- if (N > 5) {{ .print(big) }} elif (N > 2) {{ .print(mid) }} "
        "else { .print(small) }; .print(next)."
    )
    t, s1 = run_cycle(s)
    assert t.outputs == ()
    if n <= 5:  # the first condition failed: the elif is next
        assert rest(only_running(s1).top)[1:] == [".print(next)"]
        assert rest(only_running(s1).top)[0].startswith("if (N > 2)")
        t, s1 = run_cycle(s1)
        assert t.outputs == ()
    assert rest(only_running(s1).top) == [branch, ".print(next)"]


def test_exec_if_keeps_the_conditions_bindings_and_without_else_goes_on() -> None:
    _, s = first_formula("if (v(Y)) { .print(Y) }", "v(4).")
    top = only_running(s).top
    assert rest(top) == [".print(Y)", ".print(next)"] and value(top, "Y") == "4"
    _, s = first_formula("if (w(Y)) { .print(Y) }", "v(4).")
    top = only_running(s).top
    assert rest(top) == [".print(next)"] and value(top, "Y") is None


def test_exec_while_runs_its_body_while_the_condition_holds() -> None:
    s = load("n(0). !g. +!g <- while (n(N) & N < 2) { -+n(N + 1) }; .print(next).")
    _, s1 = run_cycle(s)
    top = only_running(s1).top
    assert rest(top) == ["-+n(N + 1)", "<while>", ".print(next)"]
    assert value(top, "N") == "0"
    for _ in range(20):
        _, s1 = run_cycle(s1)
        if s1.running and rest(s1.running[0].top) == [".print(next)"]:
            break
    top = only_running(s1).top
    assert rest(top) == [".print(next)"]
    assert value(top, "N") is None  # the condition's bindings are undone
    assert beliefs_of(s1, "n", 1) == ["n(2)[source(self)]"]


def test_exec_for_runs_its_body_once_per_answer() -> None:
    s = load("!g. +!g <- for (.member(Y, [a, b])) { .print(Y) }; .print(next).")
    _, s1 = run_cycle(s)
    top = only_running(s1).top
    assert rest(top) == [".print(Y)", "<for>", ".print(next)"] and value(top, "Y") == "a"
    ts, s2 = cycles(s1, 4)
    assert [o for t in ts for o in t.outputs] == ["a", "b"]
    top = only_running(s2).top
    assert rest(top) == [".print(next)"] and value(top, "Y") is None


def test_exec_while_tests_each_time_from_the_bindings_before_the_loop() -> None:
    """Jason's ``stdlib/loop.java`` keeps the unifier from before the loop and restores it
    before each test: what one iteration binds (``Y``) is free in the next, and after the
    loop. (A body binding a variable used to make the second iteration fail.)"""
    r = run(
        "n(0). !g.\n+!g <- X = 7; while (n(K) & K < 2) { Y = K * 10; .print(Y); -+n(K + 1) };"
        " if (.ground(Y)) { .print(bound) } else { .print(X, free) }."
    )
    assert r.outputs == ["0", "10", "7free"]
    assert r.failures == []


def test_exec_for_runs_each_iteration_from_the_bindings_before_the_loop() -> None:
    """Jason's ``stdlib/foreach.java``: each iteration's unifier is the one from before the
    loop plus that answer; the backup is restored at the end, so the loop's variables and what
    its body bound are free afterwards."""
    r = run(
        "!g.\n+!g <- X = 1; for (.member(Y, [a, b])) { Z = f(Y); .print(Z) };"
        " if (.ground(Y) | .ground(Z)) { .print(bound) } else { .print(X, free) }."
    )
    assert r.outputs == ["f(a)", "f(b)", "1free"]
    assert r.failures == []


def test_exec_if_keeps_what_its_branch_binds() -> None:
    """Jason's ``stdlib/if_then_else.java`` inserts the branch into the plan: no unifier is
    restored, so bindings made in the branch are seen after the ``if``."""
    r = run("!g.\n+!g <- if (true) { Z = 1 } else { Z = 2 }; .print(Z).")
    assert r.outputs == ["1"]


def test_if_while_and_for_each_take_one_step() -> None:
    """Jason runs ``.if_then_else``, ``.loop`` and ``.foreach`` as one internal action each
    (one ExecInt), then the body's formulas: one line printed per cycle shows the steps."""
    s = load(
        "!g.\n+!g <- while (false) { .print(never) }; if (true) { .print(i) };"
        " for (.member(Y, [a, b])) { .print(Y) }; .print(end)."
    )
    ts, _ = cycles(s, 9)
    # while; if; .print(i); for; .print(a); for; .print(b); for (no answer left); .print(end)
    assert [t.outputs for t in ts] == [(), (), ("i",), (), ("a",), (), ("b",), (), ("end",)]


# ---- Fail ----------------------------------------------------------------------------------


FAILING = "!g.\n+!g <- X = 2; X > 3.\n-!g[error(E)] <- .print(E).\n"


def test_a_failure_event_carries_error_error_msg_code_code_src_and_code_line() -> None:
    _, s = cycles(load(FAILING), 2)
    (e,) = s.events
    assert trig(e) is not None and trig(e).startswith("-!g[")  # type: ignore[union-attr]
    assert annots(e) == {
        "error(constraint_failed)",
        'error_msg("constraint X > 3 was not satisfied")',
        "code(2 > 3)",
        'code_src("test.asl")',
        "code_line(2)",
        "source(self)",
    }


def test_a_failure_event_carries_the_failed_intention() -> None:
    ts, s = cycles(load(FAILING), 2)
    assert "Fail" in ts[1].rules and s.running == ()
    (e,) = s.events
    assert e.intention is not None and e.intention.iid == 0
    assert frames(e.intention) == [("+!g[source(self)]", ["X > 3"])]


def test_the_failure_plan_runs_on_top_of_the_failed_intention() -> None:
    s = load("!g.\n+!g <- X = 2; X > 3.\n-!g[error(E)] <- .print(E); .print(done).\n")
    ts, s3 = cycles(s, 3)
    assert "AddIM" in ts[2].rules and ts[2].outputs == ("constraint_failed",)
    i = only_running(s3)
    assert frames(i)[0][0] == "+!g[source(self)]"
    assert len(i.ims) == 2 and rest(i.top) == [".print(done)"]
    assert value(i.top, "E") == "constraint_failed"


def test_a_failing_internal_action_makes_a_failure_event_with_its_code() -> None:
    _, s = first_formula(".fail", "-!g[error(E)] <- .print(E).")
    assert {"error(ia_failed)", "code(.fail)", 'code_src("test.asl")', "code_line(2)"} <= annots(
        s.events[0]
    )


# Jason's stdlib/fail.java: "add all arguments as annotations in the exception" (an
# error_msg(M) argument becomes the message); JasonException.getErrorTerms appends them.
def test_the_arguments_of_fail_are_annotations_of_the_failure_event() -> None:
    _, s = first_formula(".fail(reason(r))", "-!g[reason(R)] <- .print(R).")
    assert "reason(r)" in annots(s.events[0])


# Jason's generateGoalDeletionFromEvent calls setDefaultFailureAnnots, which always adds
# code_src and code_line (the atom no_code when the source is unknown).
def test_a_no_relevant_failure_event_has_code_src_and_code_line() -> None:
    r = run("!g.\n-!g[error(no_relevant), code_src(S), code_line(L)] <- .print(handled).\n")
    assert r.outputs == ["handled"]


# ---- ClrInt --------------------------------------------------------------------------------


def test_a_finished_subgoal_is_popped_and_its_bindings_returned_to_the_caller() -> None:
    s = load("!g. +!g <- !h(X); .print(X). +!h(Y) <- Y = 5.")
    _, s1 = run_cycle(s)
    t, s2 = run_cycle(s1)
    assert "ClrInt" in t.rules
    i = only_running(s2)
    assert frames(i) == [("+!g[source(self)]", [".print(X)"])]
    assert value(i.top, "X") == "5"


def test_bindings_come_back_through_several_levels() -> None:
    r = run("!g. +!g <- !a(X); .print(X). +!a(X) <- !b(X); .print(in_a, X). +!b(5).")
    assert r.outputs == ["in_a5", "5"]


def test_a_finished_intention_is_removed() -> None:
    t, s = run_cycle(load("!g. +!g <- .print(a)."))
    assert "ClrInt" in t.rules
    assert s.running == () and s.intentions() == () and s.idle()


def test_an_empty_plan_is_cleared_at_once() -> None:
    t, s = run_cycle(load("!g. +!g."))
    assert {"AddIM", "ExecInt", "ClrInt"} <= set(t.rules)
    assert s.idle()


def test_after_a_failure_plan_the_failed_goal_is_gone_and_the_caller_goes_on() -> None:
    s = load("!g. +!g <- !h; .print(after). +!h <- !k. +!k <- .fail. -!h <- .print(handled).")
    for _ in range(20):
        t, s = run_cycle(s)
        if "handled" in t.outputs:
            break
    assert "ClrInt" in t.rules
    assert frames(only_running(s)) == [("+!g[source(self)]", [".print(after)"])]
    t, s = run_cycle(s)
    assert t.outputs == ("after",) and s.idle()


def test_clr_int_leaves_an_unfinished_plan_alone() -> None:
    t, s = run_cycle(load("!g. +!g <- .print(a); .print(b)."))
    assert "ClrInt" not in t.rules
    assert rest(only_running(s).top) == [".print(b)"]
