"""String internal actions."""

from __future__ import annotations

from tests.semantics.stdlib.helpers import ask, error, holds, prints


class TestSubstring:
    def test_occurs(self) -> None:
        assert not holds('.substring("b","aaa")')
        assert holds('.substring("a","bbacc")')

    def test_positions_backtrack(self) -> None:
        assert ask('.substring("a","abbacca",X)', "X") == ["0", "3", "6"]
        assert ask('.substring("b","aaa",X)', "X") == []
        assert not holds('.substring("a","bbacc",0)')
        assert holds('.substring("a","bbacc",2)')

    def test_terms_use_their_text(self) -> None:
        assert ask(".substring(a(10),b(t1,a(10)),X)", "X") == ["5"]
        assert ask('.substring(a(10),b("t1,a(10)"),X)', "X") == ["6"]

    def test_argument_count(self) -> None:
        assert error('.substring("a")').message == (
            "The internal action '.substring' has not received the required number of argument(s). "
            "From 2 to 3 arguments are expected."
        )


class TestCase:
    def test_upper_and_lower(self) -> None:
        assert ask('.upper_case("CArtAgO",X)', "X") == ['"CARTAGO"']
        assert ask('.lower_case("CArtAgO",X)', "X") == ['"cartago"']

    def test_non_strings_use_their_text(self) -> None:
        assert ask(".upper_case(abc,X)", "X") == ['"ABC"']
        assert ask(".lower_case(f(X1),X)", "X") == ['"f(x1)"']

    def test_checks_a_result(self) -> None:
        assert holds('.upper_case("a","A")')
        assert not holds('.upper_case("a","a")')


class TestReplace:
    def test_replaces_every_match(self) -> None:
        assert ask('.replace("banana","a","o",X)', "X") == ['"bonono"']

    def test_regular_expressions_and_groups(self) -> None:
        assert ask('.replace("a1b22","[0-9]+","#",X)', "X") == ['"a#b#"']
        assert ask('.replace("john smith","(\\\\w+) (\\\\w+)","$2 $1",X)', "X") == ['"smith john"']

    def test_in_a_body(self) -> None:
        assert prints('.replace(hello_world, "_", " ", S); .print(S)') == ["hello world"]

    def test_old_and_new_must_be_strings(self) -> None:
        e = error('.replace("a",b,"c",X)')
        assert e.kind == "wrong_arguments"
        assert (
            e.message
            == "Wrong argument for internal action '.replace': the second argument must be a string (not 'b')"
        )

    def test_bad_pattern(self) -> None:
        e = error('.replace("a","(","c",X)')
        assert e.kind == "ia_failed"
        assert e.message.startswith(".replace: '(' is not a valid regular expression")
