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
            "From 2 to 4 arguments are expected."
        )

    def test_the_part_from_a_start_to_an_end(self) -> None:
        """jason/stdlib/substring.java: ``.substring(R,a(10,20),5,7)`` gives ``"20"``; with the
        first argument bound and the second free, the part of the first."""
        assert ask(".substring(R,a(10,20),5)", "R") == ['"20)"']
        assert ask(".substring(R,a(10,20),5,7)", "R") == ['"20"']
        assert ask('.substring("abcdef",S,2,4)', "S") == ['"cd"']
        assert ask('.substring("abcdef",S,3)', "S") == ['"def"']

    def test_a_fourth_argument_is_the_position_of_the_last_character(self) -> None:
        # substring.java binds it to (pos - 1) + length of the substring
        assert ask('.substring("cd","abcdcd",P,E) & X = p(P,E)', "X") == ["p(2,3)", "p(4,5)"]

    def test_a_start_out_of_the_text_is_an_error(self) -> None:
        assert error('.substring(R,"abc",5)').kind == "unknown"  # Java's index exception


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
        """A string keeps its backslashes (Jason's parser replaces only ``\\n`` and ``\\"``),
        so ``"\\\\w"`` is a regular expression for a backslash and a ``w``. This test used to
        expect ``"(\\\\w+)"`` to match words; under Jason's strings it does not."""
        assert ask('.replace("a1b22","[0-9]+","#",X)', "X") == ['"a#b#"']
        assert ask('.replace("john smith","([a-z]+) ([a-z]+)","$2 $1",X)', "X") == ['"smith john"']
        assert ask('.replace("john smith","(\\\\w+) (\\\\w+)","$2 $1",X)', "X") == ['"john smith"']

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
        assert e.kind == "internal_action"  # thrown: Jason's JasonException
        assert e.message.startswith(".replace: '(' is not a valid regular expression")
