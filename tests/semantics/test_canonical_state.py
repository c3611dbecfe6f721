"""Agent states are canonical: two agents holding the same mind are equal, with equal hashes,
however they got there (fresh variables named by position, intention and action numbers the
smallest free, beliefs compared by their order, not by how they were added) — and states that
differ in one belief, one event or one step of an intention are not equal.

The clock is part of the state (``.wait`` deadlines depend on it), so the histories compared
here take the same number of cycles; a shorter one is padded with idle cycles.
"""

from __future__ import annotations

import pytest

from agentbox.lang.ast import String, Struct, Trigger, TriggerOp, TriggerType, atom
from agentbox.lang.parser import parse_program, parse_term
from agentbox.semantics.cycle import run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.state import AgentState, Event, Intention, Message


def load(src: str) -> AgentState:
    return load_agent(parse_program(src, "canon.asl"), "ag")


def lit(text: str) -> Struct:
    t = parse_term(text)
    assert isinstance(t, Struct)
    return t


def goal(text: str) -> Event:
    return Event(Trigger(TriggerOp.ADD, TriggerType.ACHIEVE, lit(f"{text}[source(self)]")))


def belief_event(text: str) -> Event:
    return Event(Trigger(TriggerOp.ADD, TriggerType.BELIEF, lit(f"{text}[source(self)]")))


def with_events(state: AgentState, *events: Event) -> AgentState:
    return state.replace(events=events)


def run(state: AgentState, n: int, **kw: object) -> AgentState:
    for _ in range(n):
        _, state = run_cycle(state, **kw)  # type: ignore[arg-type]
    return state


def same(a: AgentState, b: AgentState) -> None:
    assert a == b
    assert hash(a) == hash(b)
    assert len({a, b}) == 1


def different(a: AgentState, b: AgentState) -> None:
    assert a != b
    assert len({a, b}) == 2


# ---- the same mind by different histories ---------------------------------------------------


def test_goals_posted_with_differently_named_variables_are_equal() -> None:
    s = load(
        "+!a <- !!h(X, Y). +!b <- !!h(Left, Right). +!c <- !!h(_A, B). +!h(P, Q) <- .print(P)."
    )
    via_a = run(with_events(s, goal("a")), 1)
    via_b = run(with_events(s, goal("b")), 1)
    assert [str(e) for e in via_a.events] == ["Event(+!h(_1,_2)[source(self)])"]
    same(via_a, via_b)
    # _A is anonymous: it is no variable of the event, B is then the first
    via_c = run(with_events(s, goal("c")), 1)
    different(via_a, via_c)


def test_variables_left_free_by_a_query_are_named_canonically() -> None:
    # In the first history the context of +t renames the rule r apart before the test goal
    # does (+t is then discarded: its context fails); the test goal's free answer is still #1.
    s = load("r(X, W) :- X > 0.\n+t : r(0, Z) & false <- true.\n+!g <- ?r(1, Y); .print(Y).\n")
    after_t = run(with_events(s, belief_event("t"), goal("g")), 1)
    direct = run(with_events(s, goal("g")), 1)
    (i,) = after_t.running
    assert i.top.subst["Y"].name == "#1"  # type: ignore[attr-defined]
    same(after_t, direct)


def test_a_percept_gained_then_lost_leaves_the_state_as_if_never_perceived() -> None:
    s = load("+p <- .print(seen). q.")
    perceived = run(s, 1, percepts=[lit("p")])
    perceived = run(perceived, 1, percepts=[])
    never = run(s, 2, percepts=[])
    same(perceived, never)


def test_a_belief_told_then_untold_leaves_the_state_as_if_never_told() -> None:
    s = load("q.")
    tell = Message("bob", "ag", "tell", lit("x(1)"), "mid1")
    untell = Message("bob", "ag", "untell", lit("x(1)"), "mid2")
    # the untell is a plan (Jason's kqmlPlans): its -x(1) event is discarded a cycle later
    told = run(run(run(s, 1, messages=[tell]), 1, messages=[untell]), 1)
    never = run(s, 3)
    same(told, never)


def test_a_belief_added_then_removed_by_a_plan_leaves_no_trace() -> None:
    s = load("+!flip(N) <- if (N == 1) { +tmp; -tmp }; +done.")
    flipped = run(with_events(s, goal("flip(1)")), 10)
    straight = run(with_events(s, goal("flip(0)")), 10)
    assert flipped.idle() and straight.idle()
    same(flipped, straight)


def test_beliefs_of_different_predicates_added_in_a_different_order_are_equal() -> None:
    s = load("+!add([]). +!add([H|T]) <- +H; !add(T).")
    ab = run(with_events(s, goal("add([a, b, c(1)])")), 12)
    ba = run(with_events(s, goal("add([c(1), b, a])")), 12)
    assert ab.idle() and ba.idle()
    same(ab, ba)


def test_goals_adopted_in_a_different_order_end_in_the_same_state() -> None:
    s = load("+!a <- +x; .print(a). +!b <- +y; .print(b).")
    ab = run(with_events(s, goal("a"), goal("b")), 8)
    ba = run(with_events(s, goal("b"), goal("a")), 8)
    assert ab.idle() and ba.idle()
    same(ab, ba)


def test_an_intention_number_is_reused_after_the_intention_finished() -> None:
    s = load("+!short <- .print(s). +!long <- .print(l1); .print(l2).")
    # short runs as intention 0 and finishes; long then gets 0 again
    after_short = run(with_events(s, goal("short"), goal("long")), 2)
    # an idle cycle (for the clock), then long arrives, as a goal the agent sends itself
    achieve = Message("ag", "ag", "achieve", atom("long"), "mid1")
    alone = run(run(with_events(s), 1), 1, messages=[achieve])
    (i,) = after_short.running
    assert i.iid == 0
    same(after_short, alone)


def test_an_action_number_is_reused_after_its_feedback() -> None:
    s = load("+!g <- act(1); act(2).")
    first = run(with_events(s, goal("g")), 1)
    (pa,) = first.pending
    second = run(first, 1, feedback=[(pa.aid, True, "")])
    (pb,) = second.pending
    assert pa.aid == pb.aid == 0


# Two loads of a program, or a plan added and removed again, compile the plans anew: the plan
# libraries are equal, and so are the intentions adopted from them.
@pytest.mark.parametrize("history", ["loaded twice", "plan told then untold"])
def test_intentions_of_equal_plan_libraries_are_equal(history: str) -> None:
    src = "+!g <- .print(a); .print(b)."
    s = load(src)
    if history == "loaded twice":
        other = load(src)
    else:
        tell_how = Message("bob", "ag", "tellHow", String("@x +!x <- .print(x)."), "mid1")
        untell_how = Message("bob", "ag", "untellHow", atom("x"), "mid2")
        # each is a plan of two steps, then one (Jason's kqmlPlans)
        other = run(run(run(s, 1, messages=[tell_how]), 1, messages=[untell_how]), 1)
        s = run(s, 3)
    same(s, other)  # no intentions yet: equal
    same(run(with_events(s, goal("g")), 1), run(with_events(other, goal("g")), 1))


def test_a_loop_does_not_remember_its_previous_iterations() -> None:
    """Each test of a ``while`` starts from the bindings before the loop (Jason's
    ``stdlib/loop.java``): in its second iteration a loop equals the first iteration of the
    same loop started with the beliefs the first left."""
    src = "+!g <- while (c(N) & N < 3) {{ Y = N; -+c(N + 1) }}; .print(done).\nc({}).\n"
    second = run(with_events(load(src.format(0)), goal("g")), 4)  # test, Y = N, -+c, test
    first = run(with_events(run(load(src.format(1)), 3), goal("g")), 1)
    same(second, first)


# ---- different minds are different states ---------------------------------------------------


SRC = "b(1).\n!g.\n+!g <- X = 1; .print(X); .print(done).\n"


def running_state() -> AgentState:
    s = run(load(SRC), 1)
    assert len(s.running) == 1 and s.events == ()
    return s


def test_states_that_differ_in_one_belief_are_different() -> None:
    s = running_state()
    more, _ = s.beliefs.add(lit("b(2)[source(self)]"))
    different(s, s.replace(beliefs=more))
    fewer, _ = s.beliefs.remove(lit("b(1)[source(self)]"))
    different(s, s.replace(beliefs=fewer))


def test_states_that_differ_in_a_beliefs_source_are_different() -> None:
    s = running_state()
    told, _ = s.beliefs.add(lit("b(1)[source(bob)]"))
    different(s, s.replace(beliefs=told))


def test_beliefs_of_one_predicate_in_a_different_order_are_different() -> None:
    # queries answer in the base's order, so the order is part of the mind
    s = load("+!add([]). +!add([H|T]) <- +H; !add(T).")
    one_two = run(with_events(s, goal("add([p(1), p(2)])")), 12)
    two_one = run(with_events(s, goal("add([p(2), p(1)])")), 12)
    assert one_two.idle() and two_one.idle()
    different(one_two, two_one)


def test_states_that_differ_in_one_pending_event_are_different() -> None:
    s = running_state()
    different(s, s.replace(events=(goal("h"),)))
    different(s.replace(events=(goal("h"),)), s.replace(events=(goal("k"),)))
    (i,) = s.running
    external = s.replace(events=(belief_event("c"),))
    internal = s.replace(events=(Event(belief_event("c").trigger, i),))
    different(external, internal)


def test_states_that_differ_in_an_intentions_remaining_body_are_different() -> None:
    s = running_state()
    (i,) = s.running
    im = i.top
    assert im.body is not None
    ahead = s.replace(running=(i.replace_top(im.with_body(im.body.next)),))
    different(s, ahead)
    # the same step one cycle later is the state after .print(X)
    later = run(s, 1)
    different(s, later)


def test_states_that_differ_in_an_intentions_bindings_are_different() -> None:
    s = running_state()
    (i,) = s.running
    im = i.top
    rebound = s.replace(running=(i.replace_top(im.with_body(im.body, {"X": lit("two")})),))
    different(s, rebound)


def test_states_that_differ_in_an_intentions_number_are_different() -> None:
    s = running_state()
    (i,) = s.running
    different(s, s.replace(running=(Intention(i.iid + 1, i.ims),)))


def test_states_that_differ_in_the_clock_are_different() -> None:
    s = running_state()
    different(s, s.replace(clock=s.clock + 1))
