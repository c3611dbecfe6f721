"""Communication: ``.send`` with each performative, ``.broadcast``, ``.my_name``, against what
Jason's receiver does (``jason/stdlib/send.java``, ``TransitionSystem.applyProcMsg`` and the
default KQML plans, ``kqmlPlans.asl``)."""

from __future__ import annotations

import io

from agentbox.lang.ast import CodeTerm
from agentbox.lang.printer import format_term
from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.semantics.state import Message
from agentbox.semantics.stdlib.plans import sources
from tests.semantics.harness import Run
from tests.semantics.stdlib.helpers import body, failure


class System:
    """A run of several agents with the synchronous runner."""

    def __init__(self, *agents: tuple[str, str], max_cycles: int = 200) -> None:
        self.agents = {name: Agent.from_source(src, name) for name, src in agents}
        out, err = io.StringIO(), io.StringIO()
        runner = Runner(
            list(self.agents.values()), None, RunOptions(max_cycles=max_cycles), out, err
        )
        self.result = runner.run()
        self.out = out.getvalue().splitlines()
        self.err = err.getvalue().splitlines()

    def beliefs(self, name: str) -> list[str]:
        return sorted(format_term(b) for b in self.agents[name].beliefs)

    def plans(self, name: str) -> list[str]:
        return [format_term(CodeTerm(p)) for p in self.agents[name].plans]

    def labels(self, name: str) -> list[tuple[str | None, list[str]]]:
        """Each plan's label and sources."""
        return [
            (p.label if isinstance(p.label, str) else None, [format_term(t) for t in sources(p)])
            for p in self.agents[name].plans
        ]


def sent(r: Run) -> list[Message]:
    return [m for t in r.transitions for m in t.sent]


# ---- the messages .send makes --------------------------------------------------------------


def test_send_puts_one_message_in_the_transition() -> None:
    r = body(".send(bob, tell, v(1))")
    (m,) = sent(r)
    assert (m.sender, m.receiver, m.ilf, format_term(m.content)) == ("ag", "bob", "tell", "v(1)")
    assert (m.msg_id, m.in_reply_to) == ("mid1", None)
    assert r.final.running == ()  # the intention went on and finished


def test_send_to_a_list_sends_to_each_receiver_and_self_is_the_agent() -> None:
    r = body('.send([bob, "al", self], achieve, go)')
    assert [(m.receiver, m.ilf, m.msg_id) for m in sent(r)] == [
        ("bob", "achieve", "mid1"),
        ("al", "achieve", "mid2"),
        ("ag", "achieve", "mid3"),
    ]


def test_a_question_with_an_answer_variable_suspends_the_intention() -> None:
    r = body(".send(bob, askOne, v(X), A); .print(A)")
    (m,) = sent(r)
    assert m.msg_id.startswith("samid")  # Jason's identifier of a question whose asker waits
    assert r.outputs == []
    assert r.final.running == () and len(r.final.waiting) == 1


def test_tell_with_a_fourth_argument_is_a_reply_to_that_message() -> None:
    # send.java: "(un)tell ... with 4 args is a reply to" the message identifier given
    (m,) = sent(body(".send(bob, tell, v(1), mid42)"))
    assert (m.ilf, m.in_reply_to) == ("tell", "mid42")
    # an error the action throws is Jason's JasonException: error(internal_action)
    assert failure(".send(bob, tell, v(1), f(x))") == (
        "internal_action",
        "The Message ID ('f(x)') parameter of .send is not an atom!",
    )


def test_wrong_arguments_of_send() -> None:
    assert failure(".send(3, tell, v)") == (
        "wrong_arguments",
        "Wrong argument for internal action '.send': TO parameter ('3') must be an atom, a "
        "string or a list of receivers!",
    )
    assert failure(".send(bob, f(x), v)") == (
        "wrong_arguments",
        "Wrong argument for internal action '.send': illocutionary force parameter ('f(x)') "
        "must be an atom!",
    )
    kind, message = failure(".send(bob, tell)")
    assert kind == "wrong_arguments" and "From 3 to 5 arguments are expected" in message
    kind, message = failure(".send(bob, propose, v)")
    assert kind == "internal_action" and message.startswith(".send: unknown performative propose")
    assert failure(".send(bob, askOne, v(X), A, soon)") == (
        "internal_action",
        "The 5th parameter of .send must be a number (timeout) and not 'soon'!",
    )


def test_send_cannot_be_used_in_a_context() -> None:
    s = System(("a", "!g. +!g : .send(b, tell, x) <- .print(yes). +!g <- .print(no)."), ("b", ""))
    assert s.out == ["[a] no"]
    assert s.beliefs("b") == []  # nothing was sent
    assert "cannot be used in a plan context" in s.err[0]


def test_unknown_receiver_fails_the_goal() -> None:
    # Jason's sendMsg throws ReceiverNotFoundException: error(receiver_not_found)
    s = System(
        (
            "a",
            "!g. +!g <- .send(zed, askOne, v(X), A, 100); .print(A).\n-!g[error(E)] <- .print(E).",
        ),
        ("b", "v(1)."),
    )
    assert s.out == ["[a] receiver_not_found"]
    assert s.agents["a"].intentions == []


# ---- tell, untell ----------------------------------------------------------------------------


def test_tell_adds_the_belief_with_the_sender_as_source() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, tell, v(1))."),
        ("b", "+v(X)[source(S)] <- .print(X, from, S)."),
    )
    assert s.beliefs("b") == ["v(1)[source(a)]"]
    assert s.out == ["[b] 1froma"]  # the event +v(1)[source(a)]


def test_tells_from_two_agents_keep_both_sources() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, tell, v(1))."),
        ("c", "!g. +!g <- .send(b, tell, v(1))."),
        ("b", ""),
    )
    assert s.beliefs("b") == ["v(1)[source(a),source(c)]"]


def test_a_message_to_self_has_source_self() -> None:
    s = System(
        (
            "a",
            "!g. +!g <- .send(self, tell, v(1)); .send(self, achieve, h).\n"
            "+!h[source(S)] <- .print(h, S).",
        )
    )
    assert s.beliefs("a") == ["v(1)[source(self)]"]
    assert s.out == ["[a] hself"]


def test_untell_removes_only_the_senders_source() -> None:
    # kqmlPlans.asl: --Content[source(Sender)]
    s = System(
        ("a", "!g. +!g <- .send(b, tell, v(1)); .wait(5); .send(b, untell, v(1))."),
        ("b", "v(1)[source(c)].\n-v(X)[source(S)] <- .print(lost, X, S)."),
    )
    assert s.beliefs("b") == ["v(1)[source(c)]"]
    assert s.out == ["[b] lost1a"]


def test_untell_of_a_belief_from_another_source_changes_nothing() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, untell, v(1)); .send(b, untell, w)."),
        ("b", "v(1)[source(c)]. w.\n-v(_) <- .print(lost). -w <- .print(lost)."),
    )
    assert s.beliefs("b") == ["v(1)[source(c)]", "w[source(self)]"]
    assert s.out == []  # no event


# ---- achieve, unachieve ------------------------------------------------------------------


def test_achieve_adopts_the_goal_with_the_sender_as_source() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, achieve, go(1))."),
        ("b", "+!go(X)[source(S)] <- .print(go, X, S)."),
    )
    assert s.out == ["[b] go1a"]


def test_unachieve_drops_the_goal_and_its_intention() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, achieve, go); .wait(5); .send(b, unachieve, go)."),
        ("b", "+!go <- .print(started); .wait(50); .print(never)."),
    )
    assert s.out == ["[b] started"]
    assert s.agents["b"].intentions == [] and s.agents["b"].state.waiting == ()


# ---- askOne, askAll --------------------------------------------------------------------------


def test_ask_one_binds_the_answer_with_the_answerers_source() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, v(X), A); .print(A)."),
        ("b", "v(1). v(2)."),
    )
    assert s.out == ["[a] v(1)[source(b)]"]
    assert s.beliefs("a") == []  # a synchronous answer is not believed


def test_ask_one_without_an_answer_is_false() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, w(X), A); .print(A)."),
        ("b", "v(1)."),
    )
    assert s.out == ["[a] false"]  # applyProcMsg: an untell answers askOne with false


def test_ask_one_answers_anonymous_variables() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, price(pear, _), A); .print(A)."),
        ("b", "price(apple, 3). price(pear, 5)."),
    )
    assert s.out == ["[a] price(pear,5)[source(b)]"]


def test_ask_one_answers_from_rules() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, double(4, Y), A); .print(A)."),
        ("b", "double(X, Y) :- Y = X * 2."),
    )
    assert s.out == ["[a] double(4,8)[source(b)]"]


def test_ask_one_without_an_answer_variable_tells_the_answer() -> None:
    # send.java: the intention is not suspended; the answer is a tell, so a belief
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, v(X)); .send(b, askOne, w(X)); .print(asked)."),
        ("b", "v(1)."),
    )
    assert s.out == ["[a] asked"]
    assert s.beliefs("a") == ["v(1)[source(b)]"]  # the untell w(X) removed nothing


def test_ask_one_times_out() -> None:
    # the answer takes two rounds (2 ms): after 1 ms the answer is timeout, and the late reply
    # is ignored (applyProcMsg: "received after the timeout")
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, v(X), A, 1); .print(A); .wait(10); .print(after)."),
        ("b", "v(1)."),
    )
    assert s.out == ["[a] timeout", "[a] after"]
    assert s.beliefs("a") == []


def test_ask_one_answered_before_the_timeout() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, v(X), A, 100); .print(A)."),
        ("b", "v(1)."),
    )
    assert s.out == ["[a] v(1)[source(b)]"]
    assert s.result.rounds < 10  # not held until the deadline


def test_an_answer_that_does_not_unify_fails_with_ask_failed() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askOne, v(X), v(2)); .print(no).\n-!g[error(E)] <- .print(E)."),
        ("b", "v(1)."),
    )
    assert s.out == ["[a] ask_failed"]


def test_ask_all_binds_the_list_of_answers() -> None:
    s = System(
        (
            "a",
            "!g. +!g <- .send(b, askAll, v(X), L); .print(L); .send(b, askAll, w(X), E); .print(E).",
        ),
        ("b", "v(1). v(2)."),
    )
    assert s.out == ["[a] [v(1)[source(b)],v(2)[source(b)]]", "[a] []"]


def test_ask_all_without_an_answer_variable_believes_each_answer() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, askAll, v(X))."),
        ("b", "v(1). v(2)."),
    )
    # Jason's kqmlPlans.asl (kqmlReceivedTellList): a told list is believed member by member
    assert s.beliefs("a") == ["v(1)[source(b)]", "v(2)[source(b)]"]


def test_an_achieved_list_adopts_each_goal() -> None:
    # Jason's kqmlPlans.asl (kqmlReceivedAchieveList)
    s = System(
        ("a", "!g. +!g <- .send(b, achieve, [hi(1), hi(2)])."),
        ("b", "+!hi(N) <- .print(N)."),
    )
    assert sorted(s.out) == ["[b] 1", "[b] 2"]


# Jason's TransitionSystem.applyProcMsg collects the answers of a question sent to a list of
# receivers, and resumes the asker when every one has answered (send.java: at the timeout, with
# those received so far).
def test_a_question_to_several_receivers_gets_the_list_of_their_answers() -> None:
    s = System(
        ("a", "!g. +!g <- .send([b, c], askOne, v(X), A); .print(A)."),
        ("b", "v(1)."),
        ("c", "v(2)."),
    )
    assert s.out == ["[a] [v(1)[source(b)],v(2)[source(c)]]"]


def test_an_unanswerable_question_among_several_gives_false_in_the_list() -> None:
    s = System(
        ("a", "!g. +!g <- .send([b, c], askOne, v(X), A); .print(A)."),
        ("b", "v(1)."),
        ("c", "w(2)."),
    )
    assert s.out == ["[a] [v(1)[source(b)],false]"]


def test_a_timeout_gives_the_answers_received_so_far() -> None:
    from agentbox.lang.parser import parse_program, parse_term
    from agentbox.semantics.cycle import run_cycle
    from agentbox.semantics.loader import load_agent

    src = "!g.\n+!g <- .send([b, c], askOne, v(X), A, 100); .print(A).\n"
    state = load_agent(parse_program(src, "a.asl"), "a")
    out: list[str] = []
    tr, state = run_cycle(state)  # adopt !g and ask b and c
    ids = [m.msg_id for m in tr.sent]
    assert [m.receiver for m in tr.sent] == ["b", "c"]
    reply = Message("b", "a", "tell", parse_term("v(1)"), "mid9", ids[0])
    tr, state = run_cycle(state, messages=[reply])  # b answers; c never does
    for _ in range(5):
        tr, state = run_cycle(state)  # the clock jumps to the timeout
        out.extend(tr.outputs)
    assert out == ["[v(1)[source(b)]]"]


# ---- tellHow, untellHow, askHow ------------------------------------------------------------


def test_tell_how_adds_plans_given_as_text_or_plan_terms() -> None:
    s = System(
        (
            "a",
            '!g. +!g <- .send(b, tellHow, "@hp +!h <- .print(hi).");\n'
            "  .send(b, tellHow, {@hq +!h2 <- .print(h2)}); .send(b, achieve, h).",
        ),
        ("b", ""),
    )
    # Jason's kqmlPlans add them with .add_plan(P, Sender): the sender is their source
    assert s.labels("b") == [("hp", ["a"]), ("hq", ["a"])]
    assert s.out == ["[b] hi"]


def test_tell_how_of_text_that_is_no_plan_adds_nothing_and_the_receiver_goes_on() -> None:
    """Jason's kqmlPlans: the .add_plan fails, and the kqmlError plan prints why."""
    s = System(
        ("a", '!g. +!g <- .send(b, tellHow, "+!h <- .print(("); .send(b, achieve, k).'),
        ("b", "+!k <- .print(still_here)."),
    )
    assert s.labels("b") == [(None, ["self"])]
    assert s.out[0] == "[b] still_here"
    assert s.out[1].startswith("[b] Communication error -- ") and len(s.out) == 2


def test_untell_how_removes_the_plan_with_that_label() -> None:
    """Jason's kqmlPlans: ``.remove_plan(Label, Sender)`` takes only the sender's source away,
    so a plan the receiver has of its own stays."""
    s = System(
        ("a", '!g. +!g <- .send(b, tellHow, "@hr +!h <- .print(told)."); .send(b, untellHow, hr).'),
        ("b", "@hp +!h <- .print(hi). @hq +!h <- .print(other)."),
    )
    assert s.labels("b") == [("hp", ["self"]), ("hq", ["self"])]
    s = System(
        ("a", "!g. +!g <- .send(b, untellHow, hp)."),
        ("b", "@hp +!h <- .print(hi). @hq +!h <- .print(other)."),
    )
    assert s.labels("b") == [("hp", ["self"]), ("hq", ["self"])]


def test_ask_how_binds_the_relevant_plans() -> None:
    """The plans come with their variables anonymous (relevant_plans.java: makeVarsAnnon; Jason
    shows them as ``_33X``; updated from ``X`` for issue 21)."""
    s = System(
        ("a", "!g. +!g <- .send(b, askHow, {+!h(_)}, P); .print(P)."),
        ("b", "@k +!h(X) <- .print(X). +!z <- true."),
    )
    assert s.out == ["[a] [{ @k +!h(_0X) <- .print(_0X) }]"]
    assert len(s.agents["a"].plans) == 1  # a synchronous answer adds no plan


def test_ask_how_without_an_answer_variable_adds_the_plans() -> None:
    s = System(
        ("a", '!g. +!g <- .send(b, askHow, "+!h(_)"); .wait(5); !h(7).'),
        ("b", "@k +!h(X) <- .print(X). +!z <- true."),
    )
    assert s.labels("a")[-1] == ("k", ["b"])  # told by b (Jason's .add_plan(P, Sender))
    assert s.out == ["[a] 7"]


# ---- broadcast, my_name ----------------------------------------------------------------------


def test_broadcast_reaches_every_other_agent() -> None:
    s = System(
        ("a", "!g. +!g <- .broadcast(tell, hi).\n+hi <- .print(me_too)."),
        ("b", "+hi[source(S)] <- .print(S)."),
        ("c", "+hi[source(S)] <- .print(S)."),
    )
    assert sorted(s.out) == ["[b] a", "[c] a"]
    assert s.beliefs("a") == []
    assert s.beliefs("b") == s.beliefs("c") == ["hi[source(a)]"]


def test_broadcast_records_one_message_to_everyone() -> None:
    (m,) = sent(body(".broadcast(achieve, go(1))"))
    assert (m.receiver, m.ilf, format_term(m.content)) == ("*", "achieve", "go(1)")


def test_wrong_arguments_of_broadcast() -> None:
    kind, message = failure(".broadcast(tell)")
    assert kind == "wrong_arguments" and "2 arguments are expected" in message
    assert failure(".broadcast(f(x), hi)") == (
        "wrong_arguments",
        "Wrong argument for internal action '.broadcast': illocutionary force argument must be "
        "an atom",
    )


def test_my_name_in_a_body_and_in_a_context() -> None:
    s = System(
        ("bob", "!g. +!g <- .my_name(N); .print(N); !h.\n+!h : .my_name(bob) <- .print(yes)."),
    )
    assert s.out == ["[bob] bob", "[bob] yes"]
    r = body(".my_name(N); .print(N); .my_name(other)")
    assert r.outputs == ["ag"]
    assert r.failures == ["ia_failed"]  # a different name does not unify


def test_an_answer_can_reply_to_the_sender() -> None:
    s = System(
        ("a", "!g. +!g <- .send(b, tell, v(1))."),
        ("b", "+v(X)[source(S)] <- .send(S, tell, thanks(X))."),
    )
    assert s.beliefs("a") == ["thanks(1)[source(b)]"]
