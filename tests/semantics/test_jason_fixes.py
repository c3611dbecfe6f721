"""Regression tests for places where agentbox once differed from Jason 3.3 (failures inside
failure plans, questions between agents, .wait timeouts, internal actions and errors in plan
contexts, functions of free variables, error texts, Jason's text of expressions)."""

from __future__ import annotations

from agentbox.lang.parser import parse_program, parse_term
from agentbox.lang.printer import format_term, jason_text
from agentbox.semantics.cycle import reason, run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import JasonSelection
from agentbox.semantics.state import AgentState, Message
from agentbox.semantics.step import Step

from .harness import run
from .stdlib.helpers import holds, prints


def agent(src: str, name: str, peers: tuple[str, ...] | None = None) -> AgentState:
    state = load_agent(parse_program(src, f"{name}.asl"), name)
    if peers is not None:
        state = state.replace(config=state.config.with_agents(peers))
    return state


def system(
    *agents: AgentState, cycles: int = 200
) -> tuple[dict[str, list[str]], dict[str, AgentState]]:
    """Run agents in rounds; messages sent in a round reach their receivers in the next. No
    clock jumps (each agent's clock would jump on its own, past the others' messages)."""
    states = {a.name: a for a in agents}
    outputs: dict[str, list[str]] = {a.name: [] for a in agents}
    inbox: dict[str, list[Message]] = {a.name: [] for a in agents}
    for _ in range(cycles):
        if all(s.idle() for s in states.values()) and not any(inbox.values()):
            break
        sent: list[Message] = []
        for name, state in states.items():
            messages, inbox[name] = inbox[name], []
            t, states[name] = run_cycle(state, messages=messages, jump_clock=False)
            outputs[name].extend(t.outputs)
            sent.extend(t.sent)
        for m in sent:
            inbox[m.receiver].append(m)
    return outputs, states


# ---- failure inside a failure plan ----------------------------------------------------------


def test_failure_in_a_failure_plan_skips_the_sub_goals_above_the_failed_goal() -> None:
    # stack when -!h fails: -!h, +!k, +!h, +!g: the search for a failure plan starts below +!h
    r = run(
        """
        !g.
        +!g <- !h.
        +!h <- !k.
        +!k <- .fail.
        -!h <- .print(handling); .fail.
        """,
        max_cycles=100,
    )
    assert r.outputs == ["handling"]
    assert r.final.idle()
    dropped = [f for t in r.transitions for f in t.failures if f.dropped]
    assert len(dropped) == 1


def test_failure_in_a_failure_plan_goes_to_the_goal_below() -> None:
    r = run(
        """
        !g.
        +!g <- !h.
        +!h <- !k.
        +!k <- .fail.
        -!h <- .print(handling_h); .fail.
        -!g <- .print(handling_g).
        """,
        max_cycles=100,
    )
    assert r.outputs == ["handling_h", "handling_g"]
    assert r.final.idle()


# ---- questions ------------------------------------------------------------------------------


def test_ask_with_a_timeout_gets_an_answer_that_arrives_in_time() -> None:
    a = agent("!w.\n+!w <- .send(b, askOne, v(X), A, 5000); .print(A).\n", "a")
    b = agent("v(1).\n", "b")
    outputs, _ = system(a, b)
    assert outputs["a"] == ["v(1)[source(b)]"]


def test_a_delivered_answer_is_read_before_the_clock_jumps() -> None:
    # the only thing left is the question's deadline, but the answer comes with this cycle
    state = agent("!w.\n+!w <- .send(b, askOne, v(X), A, 5000); .print(A).\n", "a")
    t, state = run_cycle(state)
    (question,) = t.sent
    answer = Message("b", "a", "tell", parse_term("v(1)"), "mid1", question.msg_id)
    outputs: list[str] = []
    for messages in ([answer], [], []):
        t, state = run_cycle(state, messages=messages)
        outputs.extend(t.outputs)
    assert outputs == ["v(1)[source(b)]"]
    assert state.clock < 5000


def test_the_clock_jumps_only_when_allowed() -> None:
    state = agent("!w.\n+!w <- .wait(1000); .print(done).\n", "a")
    step = Step.start(state)
    reason(step, JasonSelection())  # selects +!w and runs .wait
    step.next_cycle()
    reason(step, JasonSelection(), jump_clock=False)
    assert step.clock == 2 and step.waiting
    step.next_cycle()
    reason(step, JasonSelection())
    assert step.clock == 1001 and step.outputs == ("done",)


def test_a_late_answer_to_a_question_is_ignored() -> None:
    state = agent("!w.\n+!w <- .send(b, askOne, v(X), A, 10); .print(A).\n", "a")
    t, state = run_cycle(state)
    (question,) = t.sent
    assert question.msg_id.startswith("samid")  # Jason's id of a question waiting for its answer
    outputs: list[str] = []
    for _ in range(3):
        t, state = run_cycle(state)
        outputs.extend(t.outputs)
    assert outputs == ["timeout"]
    late = Message("b", "a", "tell", parse_term("v(1)"), "mid1", question.msg_id)
    t, state = run_cycle(state, messages=[late])
    assert t.added == () and parse_term("v(1)[source(b)]") not in state.beliefs


def test_anonymous_variables_of_a_question_are_answered() -> None:
    bob = agent("!s.\n+!s <- .send(alice, askOne, price(pear, _), A); .print(A).\n", "bob")
    alice = agent("price(apple, 3). price(pear, 5).\n", "alice")
    outputs, _ = system(bob, alice)
    assert outputs["bob"] == ["price(pear,5)[source(alice)]"]
    bob = agent("!s.\n+!s <- .send(alice, askAll, price(_, _), A); .print(A).\n", "bob")
    outputs, _ = system(bob, alice)
    assert outputs["bob"] == ["[price(apple,3)[source(alice)],price(pear,5)[source(alice)]]"]


def test_a_question_whose_query_fails_with_an_error_is_not_answered() -> None:
    # Jason's kqmlError plan prints the error; the asker gets no answer (here: its timeout)
    bob = agent("!s.\n+!s <- .send(alice, askOne, X > 1, A, 50); .print(A).\n", "bob")
    alice = agent("", "alice")
    outputs, _ = system(bob, alice)
    assert outputs["alice"] and outputs["alice"][0].startswith(
        "Communication error -- arithmetic_error"
    )
    assert outputs["bob"] == ["timeout"]


def test_the_answer_to_an_asynchronous_question_is_a_tell() -> None:
    bob = agent(
        "!s.\n+!s <- .send(alice, askOne, v(X)).\n"
        '+v(X)[source(A)] <- .print("got ", X, " from ", A).\n',
        "bob",
    )
    alice = agent("v(1).\n", "alice")
    outputs, states = system(bob, alice)
    assert outputs["bob"] == ["got 1 from alice"]
    assert parse_term("v(1)[source(alice)]") in states["bob"].beliefs


# ---- .send to an unknown agent ----------------------------------------------------------------


def test_send_to_an_unknown_agent_fails_when_the_agents_are_known() -> None:
    src = "!g.\n+!g <- .send(zed, tell, hi); .print(after).\n-!g[error(E)] <- .print(E).\n"
    outputs, _ = system(agent(src, "a", peers=("a",)))
    assert outputs["a"] == ["receiver_not_found"]
    # not knowing the system, the agent sends it (whoever runs it delivers)
    state = agent(src, "a")
    t, state = run_cycle(state)
    assert [m.receiver for m in t.sent] == ["zed"] and t.outputs == ()


def test_send_to_self_is_to_the_agent_itself() -> None:
    outputs, _ = system(
        agent(
            "!g.\n+!g <- .send(self, tell, hi).\n+hi[source(S)] <- .print(S).\n", "a", peers=("a",)
        )
    )
    assert outputs["a"] == ["self"]


# ---- .wait with a timeout ---------------------------------------------------------------------


def test_wait_for_a_condition_fails_at_the_timeout() -> None:
    r = run(
        '!g.\n+!g <- .wait(never_true, 100); .print(not_here).\n-!g[error(E), error_msg(M)] <- .print(E, " ", M).\n'
    )
    assert r.outputs == ["wait_timeout timeout in .wait"]


def test_wait_for_an_event_fails_at_the_timeout() -> None:
    r = run("!g.\n+!g <- .wait({+never}, 50); .print(not_here).\n-!g[error(E)] <- .print(E).\n")
    assert r.outputs == ["wait_timeout"]


def test_wait_with_a_third_argument_binds_the_time_waited_and_does_not_fail() -> None:
    r = run("!g.\n+!g <- .wait(never_true, 100, T); .print(T).\n")
    assert r.outputs == ["100"] and r.failures == []
    r = run("!g. !h.\n+!g <- .wait({+go}, 1000, T); .print(T).\n+!h <- .wait(20); +go.\n")
    (waited,) = r.outputs
    assert 20 <= int(waited) < 1000


def test_wait_for_a_condition_that_holds_binds_its_variables() -> None:
    r = run("b(3).\n!g.\n+!g <- .wait(b(X)); .print(X).\n")
    assert r.outputs == ["3"]


# ---- internal actions and errors in plan contexts ----------------------------------------------


def test_internal_actions_with_effects_run_in_a_context() -> None:
    r = run("!hi.\n+!hi : .my_name(Me) <- .print(Me).\n", name="me")
    assert r.outputs == ["me"]
    r = run("!hi.\n+!hi : .print(checking) <- .print(done).\n")
    assert r.outputs == ["checking", "done"]


def test_an_error_in_a_context_makes_the_plan_not_applicable() -> None:
    r = run(
        """
        !g.
        +!g : X = math.floor(a) <- .print(X).
        +!g : .wait(10) <- .print(never).
        +!g <- .print(fallback).
        """
    )
    assert r.outputs == ["fallback"]
    reported = [f for t in r.transitions for f in t.failures]
    assert [(f.kind, f.context, f.dropped) for f in reported] == [
        ("arithmetic_error", "p0", False),
        ("internal_action", "p1", False),  # thrown: Jason's JasonException
    ]
    assert all(f.trigger == "+!g[source(self)]" for f in reported)


def test_an_error_in_every_context_fails_the_goal_with_no_applicable_plan() -> None:
    r = run("!g.\n+!g : X = math.floor(a) <- .print(X).\n-!g[error(E)] <- .print(E).\n")
    assert r.outputs == ["no_applicable"]


def test_a_formula_whose_error_is_in_its_code_fails_cleanly() -> None:
    # generate_goal_deletion instantiates the formula for code(...) without evaluating it again
    r = run("!g.\n+!g <- X = math.floor(a).\n-!g[error(E)] <- .print(E).\n")
    assert r.outputs == ["arithmetic_error"]
    (event,) = [
        t.event for t in r.transitions if t.event is not None and not t.event.trigger.is_addition
    ]
    assert parse_term("code(X = math.floor(a))") in event.trigger.literal.annots  # type: ignore[attr-defined]


# ---- functions of free variables ------------------------------------------------------------------


def test_count_accepts_free_variables() -> None:
    assert prints("N = .count(b(_)); .print(N)", "b(1). b(2). c(3).") == ["2"]
    assert prints("N = .count(b(X)) + 1; .print(N)", "b(1). b(2).") == ["3"]
    # as Jason's RuleToFunction, a function defined by a rule too (but not .length)
    rule_fn = '{ register_function("my.first", 1, "first") } first([X|_], X).'
    assert prints("Y = my.first([a, B]); .print(Y)", rule_fn) == ["a"]
    # .length waits for ground arguments, as Jason's (which leaves the term unevaluated)
    assert prints("N = .length([A, b]); .print(N)") == [".length([A,b])"]


# ---- texts -------------------------------------------------------------------------------------


def test_a_plain_fail_has_an_empty_error_message() -> None:
    r = run('!g.\n+!g <- .fail.\n-!g[error(E), error_msg(M)] <- .print(E, "[", M, "]").\n')
    assert r.outputs == ["ia_failed[]"]
    r = run("!g.\n+!g <- .fail.\n")
    ((f,),) = [t.failures for t in r.transitions if t.failures]
    assert f.message == ".fail failed" and f.dropped  # the text for people names the action


def test_jason_text_puts_expressions_in_parentheses() -> None:
    cases = {
        "5 > 10": "(5 > 10)",
        "a & b | not c": "((a & b) | not (c))",
        "X + 1 * 2": "(X+(1*2))",
        "X div 2 mod 3": "((X div 2) mod 3)",
        "-X": "(-X)",
        "p(X > 1, [Y - 1])[a]": "p((X > 1),[(Y-1)])[a]",
    }
    for text, shown in cases.items():
        t = parse_term(text)
        assert jason_text(t) == shown
        assert parse_term(jason_text(t)) == t
    assert format_term(parse_term("5 > 10")) == "5 > 10"  # program text keeps its layout
    r = run("!g(5).\n+!g(N) <- N > 10.\n-!g(N)[code(C)] <- .print(C).\n")
    assert r.outputs == ["(5 > 10)"]


def test_lists_of_different_lengths_do_not_unify() -> None:
    assert not holds("[a] = [a, b]")
    assert not holds(".member([a], [[a, b]])")
    assert holds(".member([a, b], [[a], [a, b]])")
    assert not holds("f([a]) = f([a, b])")


# ---- =.. and plan terms (Jason 3: Literal.getAsListOfTerms, newFromListOfTerms) -------------


def test_univ_gives_namespace_functor_arguments_and_annotations() -> None:
    assert prints("p(a)[x] =.. L; .print(L); ns1::q =.. M; .print(M)") == [
        "[default,p,[a],[x]]",
        "[ns1,q,[],[]]",
    ]


def test_univ_keeps_strong_negation_on_the_functor() -> None:
    assert prints("~q(1) =.. [_, F | _]; X =.. [default, F, [2], []]; .print(F, X)") == ["~q~q(2)"]


def test_univ_builds_from_jason_2s_three_element_list_too() -> None:
    assert prints("X =.. [s, [1], [a]]; Y =.. [ns1, t, [], []]; .print(X, Y)") == ["s(1)[a]ns1::t"]


def test_trigger_terms_unify_by_their_literals() -> None:
    assert prints("{ +!g(1)[source(self)] } = { +!G }; .print(G)") == ["g(1)[source(self)]"]
    # the kind of trigger must match: an addition is not a deletion, a goal not a belief
    assert not holds("{ +!g(1) } = { -!G }")
    assert not holds("{ +!g(1) } = { +?G }")


def test_body_terms_unify_formula_by_formula() -> None:
    assert prints("{ .print(a); !g(X) } = { .print(A); !g(2) }; .print(A, X)") == ["a2"]
    assert not holds("{ .print(a); !g(1) } = { .print(a) }")
    assert not holds("{ .print(a) } = { !print(a) }")


# ---- meta-programming: plan terms as lists, bodies by head and tail (Jason's Plan and
# ---- PlanBodyImpl getAsListOfTerms / unification; demos/meta-programming) ----------------


def test_a_plan_term_is_label_trigger_context_and_body() -> None:
    assert prints(
        "{ @lb +!h(X) : b(X) <- .print(X) } =.. [L, T, C, B]; .print(L, ' ', T, ' ', C, ' ', B)".replace(
            "'", '"'
        )
    ) == ["lb { +!h(X) } b(X) { .print(X) }"]


def test_a_plan_is_built_from_its_four_parts() -> None:
    out = prints("P =.. [lb, {+!h(X)}, (X > 1), {.print(X)}]; .add_plan(P); !h(2); .print(P)")
    assert out == ["2", "{ @lb +!h(X) : X > 1 <- .print(X) }"]


def test_a_body_unifies_by_head_and_tail() -> None:
    # Jason's Unifier: the head is one formula, shown without braces (getHead); the tail the
    # rest of the body, shown as that body is; a tail after a formula needs one more formula
    assert prints('{ H; R } = { a; b; c }; .print(H, " ", R)') == ["a { b; c }"]
    assert prints('{ H; T } = { .print(1) }; .print(H, " ", T)') == [".print(1) {}"]
    assert not holds("{ .print(A); T } = { .print(1) }")
    assert not holds("{ H; R } = {}")


def test_a_plan_runs_formula_by_formula_from_its_body_term() -> None:
    program = (
        "b(10).\n"
        "@test +!g1 : b(10) <- ?b(X); .print(X).\n"
        "+!show({}) <- .print(done).\n"
        "+!show({H; R}) <- H; !show(R).\n"
    )
    out = prints(".relevant_plans({+!g1}, [P|_]); P =.. [L, T, C, B]; if (C) { !show(B) }", program)
    assert out == ["10", "done"]
