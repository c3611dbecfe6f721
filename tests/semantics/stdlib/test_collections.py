"""Sets, queues and maps, kept in the agent's heap and shared by reference, as Jason's objects."""

from __future__ import annotations

from agentbox.lang.ast import Number, atom
from agentbox.lang.parser import parse_term
from agentbox.semantics.stdlib.collections import format_with_heap, make_ref, show_object
from tests.semantics.stdlib.helpers import ask, body, error, holds, prints, query


class TestSets:
    def test_jason_example(self) -> None:
        out = prints(
            ".set.create(S); .set.add(S,a); .set.add_all(S,[5,b,p(2),a]); .set.to_list(S,L1); .print(L1);"
            ".set.remove(S,b); .set.union(S,[a,1]); .set.to_list(S,L2); .print(L2);"
            ".length(S,X); .print(X);"
            ".set.difference(S,[1,a]); .findall(K, .member(K,S), LL); .print(LL);"
            ".set.add(S,5); .set.intersection(S,[5,z]); .set.to_list(S,L3); .print(L3);"
            ".set.clear(S); .length(S,Z); .print(Z)"
        )
        assert out == ["[5,a,b,p(2)]", "[1,5,a,p(2)]", "4", "[5,p(2)]", "[5]", "0"]

    def test_add_to_a_free_variable_creates_the_set(self) -> None:
        assert prints(".set.add(S,b); .set.add(S,a); .set.to_list(S,L); .print(L)") == ["[a,b]"]

    def test_member_checks_and_iterates(self) -> None:
        q = query()
        assert holds(".set.add_all(S,[c,a]) & .member(a,S) & not .member(b,S)", q)
        assert ask(".set.add_all(S,[c,a,b]) & .member(X,S)", "X", q) == ["a", "b", "c"]

    def test_for_loop(self) -> None:
        assert prints(".set.add_all(S,[2,1]); for (.member(V,S)) { .print(V) }") == ["1", "2"]

    def test_shared_by_every_holder(self) -> None:
        assert prints("S = T; .set.add(S,a); .set.to_list(T,L); .print(L)") == ["[a]"]

    def test_copy_is_independent(self) -> None:
        out = prints(
            ".set.add(S,a); .set.copy(S,C); .set.add(C,b); .set.to_list(S,L1); .set.to_list(C,L2); .print(L1,L2)"
        )
        assert out == ["[a][a,b]"]

    def test_empty(self) -> None:
        assert prints(".set.create(S); if (.empty(S)) { .print(empty) }") == ["empty"]

    def test_needs_a_set(self) -> None:
        e = error(".set.add(foo, a)")
        assert e.kind == "wrong_arguments"
        assert (
            e.message
            == "Wrong argument for internal action '.set.add': first argument must be a set (not 'foo')"
        )


class TestQueues:
    def test_jason_example(self) -> None:
        out = prints(
            ".queue.create(Q); .queue.add(Q,a); .queue.add(Q,b); .queue.add_all(Q,[c,d,e]);"
            ".queue.head(Q,H); .print(H); .queue.remove(Q,R); .print(R);"
            ".length(Q,X); .print(X); .queue.to_list(Q,L); .print(L);"
            "for (.member(V,Q)) { .print(V) }; .queue.clear(Q); .length(Q,Z); .print(Z)"
        )
        assert out == ["a", "a", "4", "[b,c,d,e]", "b", "c", "d", "e", "0"]

    def test_priority_queue_is_kept_sorted(self) -> None:
        out = prints(
            ".queue.create(Q,priority); .queue.add(Q,d); .queue.add(Q,c); .queue.add_all(Q,[b,d,a]);"
            ".queue.head(Q,H); .print(H); .queue.to_list(Q,L); .print(L)"
        )
        assert out == ["a", "[a,b,c,d,d]"]

    def test_priority_by_first_argument(self) -> None:
        out = prints(
            ".queue.create(Q,priority); .queue.add_all(Q,[s(3,x),s(1,y),s(2,z)]);"
            ".queue.remove(Q,A); .queue.remove(Q,B); .print(A,B)"
        )
        assert out == ["s(1,y)s(2,z)"]

    def test_head_and_remove_fail_on_an_empty_queue(self) -> None:
        q = query()
        assert not holds(".queue.create(Q) & .queue.head(Q,H)", q)
        assert not holds(".queue.create(Q) & .queue.remove(Q,H)", q)
        r = body(".queue.create(Q); .queue.head(Q,H)")
        assert r.failures == ["ia_failed"]

    def test_remove_takes_the_head_even_if_it_does_not_unify(self) -> None:
        out = prints(
            ".queue.create(Q); .queue.add_all(Q,[a,b]); if (.queue.remove(Q,z)) { .print(no) }; .queue.to_list(Q,L); .print(L)"
        )
        assert out == ["[b]"]

    def test_copy(self) -> None:
        out = prints(
            ".queue.create(Q,priority); .queue.add_all(Q,[3,1]); .queue.copy(Q,C); .queue.add(C,2);"
            ".queue.to_list(Q,L1); .queue.to_list(C,L2); .print(L1,L2)"
        )
        assert out == ["[1,3][1,2,3]"]

    def test_create_needs_a_free_variable(self) -> None:
        assert not holds(".queue.create(a)")

    def test_needs_a_queue(self) -> None:
        e = error(".queue.add(foo, a)")
        assert (
            e.message
            == "Wrong argument for internal action '.queue.add': first argument must be a queue (not 'foo')"
        )


class TestMaps:
    def test_jason_example(self) -> None:
        out = prints(
            ".map.create(M); .map.put(M,a,10); .map.put(M,b,ok); .map.put(M,a,20);"
            ".length(M,X); .print(X);"
            "if (.map.key(M,a) & .map.value(M,ok) & not .map.key(M,c)) { .print(yes) };"
            ".findall(K, .map.key(M,K), LK); .print(LK);"
            ".findall(V, .map.value(M,V), LV); .print(LV);"
            ".findall([K2,V2], .map.key(M,K2) & .map.get(M,K2,V2), LL); .print(LL);"
            ".map.get(M,a,G); .print(G); .map.get(M,c,D,0); .print(D);"
            ".map.remove(M,a,R); .print(R); .findall(K3, .map.key(M,K3), L3); .print(L3);"
            ".map.clear(M); .length(M,Z); .print(Z)"
        )
        assert out == [
            "2",
            "yes",
            "[a,b]",
            "[20,ok]",
            "[[a,20],[b,ok]]",
            "20",
            "0",
            "20",
            "[b]",
            "0",
        ]

    def test_get_and_remove_fail_for_missing_keys(self) -> None:
        q = query()
        assert not holds(".map.create(M) & .map.get(M,c,V)", q)
        assert not holds(".map.create(M) & .map.remove(M,c,V)", q)

    def test_keys_are_sorted(self) -> None:
        assert ask(".map.put(M,c,1) & .map.put(M,a,2) & .map.put(M,b,3) & .map.key(M,K)", "K") == [
            "a",
            "b",
            "c",
        ]

    def test_copy(self) -> None:
        out = prints(
            ".map.put(M,a,1); .map.copy(M,C); .map.put(C,a,2); .map.get(M,a,X); .map.get(C,a,Y); .print(X,Y)"
        )
        assert out == ["12"]


class TestReferences:
    def test_objects_get_the_smallest_free_number(self) -> None:
        r = body(".set.create(A); .queue.create(B); .map.create(C); +refs(A,B,C)")
        assert r.believes("refs('$set'(0),'$queue'(1),'$map'(2))")
        assert r.final.heap[0] == ("set", ())
        assert r.final.heap[1] == ("queue", ())
        assert r.final.heap[2] == ("map", ())

    def test_earlier_states_are_unchanged(self) -> None:
        r = body(".set.create(S); .set.add(S,a); .set.add(S,b)")
        heaps = [st.heap.get(0) for st in r.states]
        assert heaps[0] is None
        assert heaps[-1] == ("set", (atom("a"), atom("b")))
        assert ("set", (atom("a"),)) in heaps

    def test_print_shows_the_contents(self) -> None:
        # Jason's .print writes the object's toString: {a,b} (set), [x, y] (queue), {k->v} (map)
        assert prints(".set.create(S); .print(S)") == ["{}"]
        assert prints(
            ".set.add_all(S,[b,a]); .queue.create(Q); .queue.add_all(Q,[x,S]); .map.put(M,k,Q); "
            '.print(S, " ", Q, " ", M, " ", f(S))'
        ) == ["{a,b} [x, {a,b}] {k->[x, {a,b}]} f({a,b})"]

    def test_jason_text_of_contents(self) -> None:
        r = body(
            ".set.add_all(S,[b,a]); .queue.create(Q); .queue.add_all(Q,[x,S]); .map.put(M,k,Q); +m(M)"
        )
        heap = r.final.heap
        assert show_object(make_ref("set", 0), heap) == "{a,b}"
        assert show_object(make_ref("queue", 1), heap) == "[x, {a,b}]"
        assert show_object(make_ref("map", 2), heap) == "{k->[x, {a,b}]}"
        assert format_with_heap(parse_term("f('$set'(0), [1])"), heap) == "f({a,b},[1])"
        assert show_object(atom("a"), heap) is None
        assert format_with_heap(Number(3), heap) == "3"

    def test_no_heap_outside_a_cycle(self) -> None:
        q = query()
        q.step = None
        e = error(".set.create(S)", q)
        assert (
            e.message == ".set.create needs a running agent: its objects live in the agent's state"
        )


ASTAR = """
{ register_function("nav.h", 2, "h") }

edge(a, b, 1). edge(b, d, 1). edge(a, c, 1). edge(c, d, 3). edge(d, e, 2).
h(N, _, 0).

step(S, N, C, go(N)) :- edge(S, N, C).

route(Start, Goal, Route, Cost) :-
    .set.add_all(Done, [Start]) &
    .queue.create(Todo, priority) &
    .queue.add(Todo, n(0, 0, [Start])) &
    expand(Todo, Goal, n(_, Cost, Back), Done) &
    .reverse(Back, Route).

expand(Todo, Goal, n(F, G, [Goal|P]), _) :- .queue.head(Todo, n(F, G, [Goal|P])).
expand(Todo, Goal, Found, Done) :-
    .queue.remove(Todo, n(_, G, [S|P])) &
    S \\== Goal &
    .findall(n(NF, NG, [N, S|P]),
             (step(S, N, C, _) & not .member(N, Done) & .set.add(Done, N) &
              NG = G + C & NF = nav.h(N, Goal) + NG),
             More) &
    .queue.add_all(Todo, More) &
    expand(Todo, Goal, Found, Done).
"""


class TestAStarStyle:
    """Jason's ``demos/search/a_star.asl`` style: a priority queue of paths and a set of
    visited states, changed inside rules."""

    def test_in_a_plan_context(self) -> None:
        program = ASTAR + '+!h : route(a, e, R, C) <- .print(R, " ", C).\n'
        assert prints("!h", program) == ["[a,b,d,e] 4"]

    def test_in_a_body(self) -> None:
        assert prints('?route(a, d, R, C); .print(R, " ", C)', ASTAR) == ["[a,b,d] 2"]

    def test_unreachable_goal_fails(self) -> None:
        program = ASTAR + "+!h : route(e, a, R, C) <- .print(R).\n+!h <- .print(none).\n"
        assert prints("!h", program) == ["none"]

    def test_objects_stay_in_the_heap(self) -> None:
        r = body("?route(a, d, R, C)", ASTAR)
        kinds = sorted(v[0] for v in r.final.heap.values())
        assert kinds == ["pqueue", "set"]
