"""List (and list-or-string) internal actions, against Jason's documented results."""

from __future__ import annotations

from tests.semantics.stdlib.helpers import ask, error, failure, holds, prints


class TestMember:
    def test_backtracks_in_list_order(self) -> None:
        assert ask(".member(X,[c,a,b])", "X") == ["c", "a", "b"]

    def test_findall_keeps_the_order(self) -> None:
        assert prints(".findall(X, .member(X,[c,a,b]), L); .print(L)") == ["[c,a,b]"]

    def test_checks_membership(self) -> None:
        assert holds(".member(c,[a,b,c])")
        assert not holds(".member(3,[a,b,c])")

    def test_unifies_structures(self) -> None:
        assert ask(".member(p(X),[q(1),p(2),p(3)])", "X") == ["2", "3"]

    def test_in_a_plan_context(self) -> None:
        program = "v([1,5,9]).\n+!h : v(L) & .member(X, L) & X > 3 <- .print(X).\n"
        assert prints("!h", program) == ["5"]

    def test_needs_a_list(self) -> None:
        e = error(".member(X, foo)")
        assert e.kind == "wrong_arguments"
        assert (
            e.message
            == "Wrong argument for internal action '.member': second argument must be a list or a set"
        )

    def test_wrong_number_of_arguments(self) -> None:
        e = error(".member(X)")
        assert e.kind == "wrong_arguments"
        assert e.message == (
            "The internal action '.member' has not received the required number of argument(s). "
            "2 arguments are expected."
        )


class TestLength:
    def test_lists_and_strings(self) -> None:
        assert ask(".length([a,b],X)", "X") == ["2"]
        assert ask('.length("abc",X)', "X") == ["3"]
        assert ask(".length([],X)", "X") == ["0"]

    def test_checks_a_given_length(self) -> None:
        assert not holds('.length("a",2)')
        # an open list counts its members
        assert ask(".length([a,b|T],N)", "N") == ["2"]

    def test_other_terms_are_false(self) -> None:
        assert not holds(".length(foo, N)")
        assert not holds(".length(X, N)")


class TestEmpty:
    def test_empty(self) -> None:
        assert holds(".empty([])")
        assert holds('.empty("")')
        assert not holds(".empty([a,b])")
        assert not holds('.empty("a")')
        assert not holds(".empty(a)")


class TestConcat:
    def test_lists(self) -> None:
        assert ask(".concat([a,b,c],[d,e],[f,g],X)", "X") == ["[a,b,c,d,e,f,g]"]

    def test_strings(self) -> None:
        assert ask('.concat("a","b",X)', "X") == ['"ab"']
        assert ask('.concat("a", "b", "c", "d", X)', "X") == ['"abcd"']
        assert not holds('.concat("a","b","a")')

    def test_terms_use_their_text(self) -> None:
        assert ask('.concat("a b",1,a,X)', "X") == ['"a b1a"']
        assert ask('.concat("x", f(1,"s"), X)', "X") == ['"xf(1,\\"s\\")"']

    def test_bound_non_string_result_is_compared_by_text(self) -> None:
        assert holds('.concat("a","b",ab)')

    def test_list_arguments_must_be_lists(self) -> None:
        e = error(".concat([a],b,X)")
        assert e.kind == "wrong_arguments"
        assert e.message == "Wrong argument for internal action '.concat': arg[1] is not a list"
        e = error(".concat([a],[b],c)")
        assert e.message == "Last argument of concat 'c' is not a list nor a variable."

    def test_in_a_body(self) -> None:
        assert prints('.concat("n=", 3, S); .print(S)') == ["n=3"]


class TestDelete:
    def test_all_occurrences_of_a_term(self) -> None:
        assert ask(".delete(a,[a,b,c,a],L)", "L") == ["[b,c]"]
        assert not holds(".delete(a,[a,b,c,a],[c])")

    def test_by_unification(self) -> None:
        assert ask(".delete(p(_),[p(1),q,p(2)],L)", "L") == ["[q]"]

    def test_by_position(self) -> None:
        assert ask(".delete(0,[a,b,c,a],L)", "L") == ["[b,c,a]"]
        assert ask(".delete(1,3,[a,b,c,a],L)", "L") == ["[a,a]"]

    def test_strings(self) -> None:
        assert ask('.delete("a","banana",S)', "S") == ['"bnn"']
        assert ask('.delete(0,"banana",S)', "S") == ['"anana"']
        assert ask('.delete(1,3,"banana",S)', "S") == ['"bana"']

    def test_bad_use(self) -> None:
        e = error(".delete(a, b, L)")
        assert e.message == "Incorrect use of the internal action '.delete' (see documentation)."


class TestReverse:
    def test_lists(self) -> None:
        assert ask(".reverse([a,b,c],X)", "X") == ["[c,b,a]"]
        assert ask(".reverse([a,b,c|T],X)", "X") == ["[c,b,a|T]"]

    def test_strings(self) -> None:
        assert ask('.reverse("abc",X)', "X") == ['"cba"']

    def test_result_kind(self) -> None:
        e = error(".reverse([a],b)")
        assert (
            e.message
            == "Wrong argument for internal action '.reverse': last argument 'b' must be a list or a variable."
        )


class TestNth:
    def test_index_to_member(self) -> None:
        assert ask(".nth(0,[a,b,c],X)", "X") == ["a"]
        assert ask(".nth(2,[a,b,c],X)", "X") == ["c"]
        assert not holds(".nth(0,[a,b,c],d)")
        assert holds(".nth(0,[a,b,c],a)")

    def test_backtracks_over_positions(self) -> None:
        assert ask(".nth(X,[a,b,c,a,e],a)", "X") == ["0", "3"]

    def test_strings(self) -> None:
        assert ask('.nth(1,"abc",X)', "X") == ['"b"']

    def test_out_of_bounds(self) -> None:
        # nth.java throws a JasonException: error(internal_action) (probe p01)
        e = error(".nth(5,[a,b,c],X)")
        assert e.kind == "internal_action"
        assert e.message == "nth: index 5 is out of bounds (3)"

    def test_out_of_bounds_fails_the_plan(self) -> None:
        kind, message = failure(".nth(5,[a,b,c],X)")
        assert (kind, message) == ("internal_action", "nth: index 5 is out of bounds (3)")

    def test_argument_types(self) -> None:
        e = error(".nth(a,[a],X)")
        assert e.message == (
            "Wrong argument for internal action '.nth': the first argument should be numeric "
            "or a variable -- not 'a'."
        )
        e = error(".nth(0,foo,X)")
        assert e.message == (
            "Wrong argument for internal action '.nth': the second argument should be a list "
            "or string and not 'foo'."
        )


class TestMaxMinSort:
    def test_max(self) -> None:
        """Jason 3.3 orders atoms and structures by functor first (``Atom.compareTo``; probe
        p03_standard_order: ``.max([3,a,"s",[1],f(x)])`` is ``f(x)``). This test used to follow
        the older order of Jason's ``.max`` documentation, where f(10) was greatest."""
        assert ask(".max([c,a,b],X)", "X") == ["c"]
        assert ask(".max([b,c,10,g,f(10),5,f(4)],X)", "X") == ["g"]
        assert ask('.max([3,a,"s",[1],f(x)],X)', "X") == ["f(x)"]
        assert not holds(".max([3,2,5],2)")
        assert holds(".max([3,2,5],5)")
        assert not holds(".max([],X)")

    def test_min(self) -> None:
        assert ask(".min([c,a,b],X)", "X") == ["a"]
        assert ask(".min([b,c,10,g,f(10),5,f(4)],X)", "X") == ["5"]
        assert not holds(".min([],X)")

    def test_max_needs_a_list(self) -> None:
        assert (
            error(".max(a,X)").message
            == "Wrong argument for internal action '.max': first argument must be a list"
        )

    def test_sort(self) -> None:
        """The standard order of Jason 3.3 (``Atom.compareTo``, ``ListTermImpl``; probe
        p03_standard_order): numbers, strings, lists, then atoms and structures by functor,
        arguments, arity. This test used to expect the older order of Jason's ``.sort``
        documentation (structures by arity, lists last)."""
        assert ask(".sort([c,a,b],X)", "X") == ["[a,b,c]"]
        assert ask(".sort([b,c,10,g,casa,f(10),[3,4],5,[3,10],f(4)],X)", "X") == [
            "[5,10,[3,4],[3,10],b,c,casa,f(4),f(10),g]"
        ]
        assert holds(".sort([3,2,5],[2,3,5])")
        assert not holds(".sort([3,2,5],[a,b,c])")

    def test_sort_keeps_duplicates(self) -> None:
        assert ask(".sort([b,a,b],X)", "X") == ["[a,b,b]"]

    def test_sort_needs_a_list(self) -> None:
        assert error(".sort(a,X)").kind == "wrong_arguments"


class TestSetOperations:
    def test_union(self) -> None:
        assert ask(".union([a,b],[b,c],X)", "X") == ["[a,b,c]"]
        assert ask(".union([c,a,c],[],X)", "X") == ["[a,c]"]

    def test_intersection(self) -> None:
        assert ask(".intersection([a,b,c],[b,e,c],X)", "X") == ["[b,c]"]
        assert ask(".intersection([a],[b],X)", "X") == ["[]"]

    def test_difference(self) -> None:
        assert ask(".difference([a,b,c],[b,e],X)", "X") == ["[a,c]"]
        assert ask(".difference([a,b,a,c],[f,e,a,c],X)", "X") == ["[b]"]

    def test_arguments_must_be_lists(self) -> None:
        e = error(".union(a,[b],X)")
        assert (
            e.message
            == "Wrong argument for internal action '.union': first argument 'a' is not a list."
        )
        e = error(".difference([a],[b],c)")
        assert e.message == (
            "Wrong argument for internal action '.difference': last argument 'c' is not a list nor a variable."
        )


class TestAffixes:
    def test_prefix(self) -> None:
        assert holds(".prefix([a],[a,b,c])")
        assert holds(".prefix([a,b],[a,b,c])")
        assert not holds(".prefix([b,c],[a,b,c])")
        assert ask(".prefix(X,[a,b,c])", "X") == ["[a,b,c]", "[a,b]", "[a]", "[]"]

    def test_prefix_of_a_string(self) -> None:
        assert ask('.prefix(X,"ab")', "X") == ['"ab"', '"a"', '""']

    def test_suffix(self) -> None:
        assert holds(".suffix([c],[a,b,c])")
        assert not holds(".suffix([a,b],[a,b,c])")
        assert ask(".suffix(X,[a,b,c])", "X") == ["[a,b,c]", "[b,c]", "[c]", "[]"]

    def test_suffix_of_an_open_list(self) -> None:
        assert ask(".suffix(X,[a,b|T])", "X") == ["[a,b|T]", "[b|T]"]

    def test_sublist(self) -> None:
        assert holds(".sublist([b],[a,b,c])")
        assert holds(".sublist([b,c],[a,b,c])")
        assert not holds(".sublist([a,c],[a,b,c])")
        assert ask(".sublist(X,[a,b,c])", "X") == [
            "[a,b,c]",
            "[a,b]",
            "[a]",
            "[b,c]",
            "[b]",
            "[c]",
            "[]",
        ]

    def test_argument_checks(self) -> None:
        assert error(".prefix(a,[a])").message == (
            "Wrong argument for internal action '.prefix': first argument must be a list, string, or a variable"
        )
        assert error(".sublist(X,a)").message == (
            "Wrong argument for internal action '.sublist': second argument must be a list"
        )


class TestRange:
    def test_counts_up(self) -> None:
        assert ask(".range(X,1,5)", "X") == ["1", "2", "3", "4", "5"]

    def test_with_a_step(self) -> None:
        assert ask(".range(X,1,11,2)", "X") == ["1", "3", "5", "7", "9", "11"]
        assert ask(".range(X,5,1,-1)", "X") == ["5", "4", "3", "2", "1"]

    def test_checks_a_value(self) -> None:
        assert holds(".range(3,1,5)")
        assert not holds(".range(6,1,5)")

    def test_empty_range(self) -> None:
        assert ask(".range(X,3,1)", "X") == []

    def test_in_a_for_loop(self) -> None:
        assert prints("for (.range(I,1,3)) { .print(I) }") == ["1", "2", "3"]

    def test_bounds_must_be_numbers(self) -> None:
        e = error(".range(X,a,3)")
        assert (
            e.message
            == "Wrong argument for internal action '.range': second parameter ('a') must be a number!"
        )


class TestShuffle:
    def test_is_a_permutation(self) -> None:
        out = prints(".shuffle([a,b,c,d,e],L); .sort(L,S); .print(S)")
        assert out == ["[a,b,c,d,e]"]

    def test_is_reproducible(self) -> None:
        program = ".set_random_seed(7); .shuffle([1,2,3,4,5,6,7,8],L); .print(L)"
        first = prints(program)
        assert first == prints(program)
        assert first != ["[1,2,3,4,5,6,7,8]"]

    def test_depends_on_the_seed(self) -> None:
        a = prints(".set_random_seed(1); .shuffle([1,2,3,4,5,6,7,8],L); .print(L)")
        b = prints(".set_random_seed(2); .shuffle([1,2,3,4,5,6,7,8],L); .print(L)")
        assert a != b

    def test_in_a_query(self) -> None:
        assert sorted(ask(".shuffle([x,y],L) & .member(E,L)", "E")) == ["x", "y"]

    def test_needs_a_list(self) -> None:
        assert error(".shuffle(a,L)").kind == "wrong_arguments"
