"""Type tests and conversions of terms."""

from __future__ import annotations

import pytest

from tests.semantics.stdlib.helpers import ask, error, holds, prints, query


@pytest.mark.parametrize(
    ("action", "yes", "no"),
    [
        (".atom", ["a", "ns::a", "'Hello World'"], ["a(1)", "~a", "a[x]", "1", '"a"', "[a]", "X"]),
        (".number", ["1", "2.5", "-3"], ["a", '"1"', "X", "[1]"]),
        (".string", ['"home page"', '""'], ["a", "1", "X", "[]"]),
        (".structure", ["b(10)", "~b", "b[x]", "a(X)", "[a,b,c]", "[]"], ["b", "10", '"s"', "X"]),
        (".literal", ["b", "b(10)", "~b(1)", "b(1)[x]"], ["[a]", "1", '"b"', "X"]),
        (".list", ["[]", "[a,b]", "[a|T]"], ["a", "1", '"[]"', "X"]),
        (".ground", ["a", "f(1,[b])", "1", '"s"'], ["X", "f(X)", "[a|T]"]),
    ],
)
def test_type_tests(action: str, yes: list[str], no: list[str]) -> None:
    for t in yes:
        assert holds(f"{action}({t})"), f"{action}({t}) should hold"
    for t in no:
        assert not holds(f"{action}({t})"), f"{action}({t}) should not hold"


def test_bound_variables_are_tested_by_value() -> None:
    assert holds("X = f(1) & .structure(X) & .ground(X)")
    assert not holds("X = f(Y) & .ground(X)")


def test_type_tests_check_the_number_of_arguments() -> None:
    e = error(".atom(a, b)")
    assert e.kind == "wrong_arguments"
    assert e.message == (
        "The internal action '.atom' has not received the required number of argument(s). "
        "One argument is expected."
    )


class TestType:
    def test_backtracks_over_the_types(self) -> None:
        assert ask(".type(b,T)", "T") == ["atom", "literal", "ground"]
        assert ask(".type(b(1),T)", "T") == ["literal", "structure", "ground"]
        assert ask(".type(3,T)", "T") == ["number", "ground"]
        assert ask('.type("x",T)', "T") == ["string", "ground"]
        assert ask(".type([a],T)", "T") == ["list", "structure", "ground"]
        assert ask(".type(X,T)", "T") == ["free"]

    def test_checks_a_type(self) -> None:
        assert holds('.type("home page",string)')
        assert not holds(".type(b(10),string)")

    def test_objects(self) -> None:
        q = query()
        assert ask(".set.create(S) & .type(S,T)", "T", q) == ["set", "ground"]
        assert ask(".queue.create(Q) & .type(Q,T)", "T", q) == ["queue", "ground"]
        assert ask(".map.create(M) & .type(M,T)", "T", q) == ["map", "ground"]


class TestTerm2String:
    def test_term_to_string(self) -> None:
        assert ask(".term2string(b,X)", "X") == ['"b"']
        assert ask('.term2string(f(1,[a,"s"]),X)', "X") == ['"f(1,[a,\\"s\\"])"']

    def test_string_to_term(self) -> None:
        assert ask('.term2string(X,"b")', "X") == ["b"]
        assert ask('.term2string(X,"10")', "X") == ["10"]
        assert ask('.term2string(X,"p(Y, [1,2])")', "X") == ["p(Y,[1,2])"]

    def test_both_bound(self) -> None:
        assert holds('.term2string(b,"b")')
        assert not holds('.term2string(b,"c")')

    def test_in_a_body(self) -> None:
        assert prints('.term2string(T, "g(3)"); T = g(N); .print(N + 1)') == ["4"]

    def test_errors(self) -> None:
        e = error(".term2string(X,Y)")
        # term2string.java throws a JasonException: error(internal_action)
        assert (e.kind, e.message) == ("internal_action", "invalid case of term2string")
        e = error('.term2string(X,"p(")')
        assert e.kind == "internal_action"
        assert e.message.startswith('.term2string: "p(" is not a term: ')


class TestNamespace:
    program = "a(10).\nfamily::brother(bob).\nb(f,1).\n"

    def test_known_namespaces(self) -> None:
        src = self.program + "+!h : .namespace(family) & not .namespace(any_other) <- .print(ok).\n"
        assert prints("!h", src) == ["ok"]

    def test_backtracks_over_namespaces(self) -> None:
        assert prints(".findall(N, .namespace(N), L); .print(L)", self.program) == [
            "[default,family]"
        ]

    def test_needs_an_atom(self) -> None:
        e = error(".namespace(f(1))")
        assert (
            e.message
            == "Wrong argument for internal action '.namespace': first argument must be an atom or variable."
        )
