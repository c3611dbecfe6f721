"""Printing: ``.print``/``.println`` (Jason's ``println.argsToString``) and ``.printf``
(``jason/stdlib/printf.java``: Java's ``String.format`` of the arguments as
``ASSyntax.termToObject`` converts them)."""

from __future__ import annotations

import pytest

from agentbox.lang.parser import parse_term
from agentbox.semantics.stdlib.formatting import FormatError, java_format
from tests.semantics.stdlib.helpers import failure, prints


def fmt(format_text: str, *args: str) -> str:
    return java_format(format_text, [parse_term(a) for a in args])


def fmt_error(format_text: str, *args: str) -> str:
    with pytest.raises(FormatError) as info:
        fmt(format_text, *args)
    return str(info.value)


class TestPrint:
    def test_strings_without_quotes_and_terms_run_together(self) -> None:
        assert prints('.print("a b", c, 1, "!")') == ["a bc1!"]

    def test_numbers_lists_and_structures(self) -> None:
        out = prints('.print(2.5, " ", 4/2, " ", [1,"b",c], " ", f("s", 2), " ", p(1)[a,b])')
        assert out == ['2.5 2 [1,"b",c] f("s",2) p(1)[a,b]']  # strings inside terms keep quotes

    def test_expressions_as_jason_writes_them(self) -> None:
        assert prints('.print(1+2, " ", 5 > 10, " ", not a, " ", (a & b))') == [
            "3 (5 > 10) not (a) (a & b)"
        ]

    def test_a_free_variable_shows_no_value(self) -> None:
        # println.argsToString: a variable argument is its name then "<no-value>"
        assert prints('.print(X, " ", f(Y))') == ["X<no-value> f(Y)"]

    def test_a_plan_term(self) -> None:
        assert prints(".print({+!g : b <- .print(a)})") == ["{ +!g : b <- .print(a) }"]

    def test_println_prints_the_same_line_and_no_argument_an_empty_one(self) -> None:
        assert prints(".println(a, 1); .print(a, 1); .print") == ["a1", "a1", ""]

    def test_bound_variables_show_their_values(self) -> None:
        assert prints('X = g(1); L = [X, "s"]; .print(X, " ", L)') == ['g(1) [g(1),"s"]']


class TestJavaFormat:
    def test_strings_and_widths(self) -> None:
        assert fmt("%s and %s", "a", '"b c"') == "a and b c"
        assert fmt("|%5s|%-5s|%.2s|%S|", "ab", "cd", '"xyz"', "up") == "|   ab|cd   |xy|UP|"

    def test_other_terms_as_strings(self) -> None:
        # lists are Java lists ([a, b]); other terms their Jason text
        assert (
            fmt("%s %s %s", '[1, a, "s", [b]]', 'f(X, "s")', "p[a]")
            == '[1, a, s, [b]] f(X,"s") p[a]'
        )
        assert fmt("%s %b %b %b", "true", "false", "true", "x") == "true false true true"

    def test_integers(self) -> None:
        assert fmt("Value %08d", "461012") == "Value 00461012"  # Jason's documented example
        assert fmt("[%5d|%-5d|%+d|% d|%(d]", "42", "42", "42", "42", "-42") == (
            "[   42|42   |+42| 42|(42)]"
        )
        assert fmt("%,d %d", "1234567", "-3") == "1,234,567 -3"

    def test_hexadecimal_of_negative_numbers_by_their_java_class(self) -> None:
        assert fmt("%x %X %#x %04x", "255", "255", "255", "10") == "ff FF 0xff 000a"
        # -1 is a Byte (8 bits), -200 an Integer (32 bits)
        assert fmt("%x %x", "-1", "-200") == "ff ffffff38"

    def test_fractions(self) -> None:
        assert fmt("Value %10.3f", "3.14159") == "Value      3.142"  # Jason's documented example
        assert fmt("%f %.1f %.0f %#.0f", "2.5", "0.25", "2.5", "2.5") == "2.500000 0.3 3 3."
        assert fmt("%010.2f|%-8.2f|%+.1f|%,.2f", "-3.14159", "1.5", "1.5", "1234567.891") == (
            "-000003.14|1.50    |+1.5|1,234,567.89"
        )

    def test_fractions_round_half_up_as_java(self) -> None:
        assert fmt("%.2f %.2f %.1f", "0.125", "1.005", "0.05") == "0.13 1.01 0.1"

    def test_scientific(self) -> None:
        assert fmt("%e|%.3E|%.2e", "12345.678", "0.000123456", "-0.5") == (
            "1.234568e+04|1.235E-04|-5.00e-01"
        )

    def test_newline_percent_and_argument_indices(self) -> None:
        assert fmt("a%nb %d%% %5%|", "50") == "a\nb 50%     %|"
        assert fmt("%2$s %1$s %2$s", "a", "b") == "b a b"
        assert fmt("no specifiers", "1", "2") == "no specifiers"  # extra arguments are ignored

    def test_numbers_have_the_java_class_jason_gives_them(self) -> None:
        # termToObject: Byte, Integer, Float, Long or Double, the first that holds the value
        assert fmt_error("%.2f", "5") == (
            "'%.2f' needs a number with a fractional part: Jason gives Java 5 as an integer "
            "(java.lang.Byte)"
        )
        assert fmt_error("%f", "2.0").endswith("Jason gives Java 2 as an integer (java.lang.Byte)")
        assert fmt_error("%d", "2.5") == (
            "'%d' needs an integer: Jason gives Java 2.5 as a java.lang.Float"
        )
        assert fmt("%s %s", "0.5", "3000000001") == "0.5 3000000001"  # a Float, a Long

    def test_wrong_formats(self) -> None:
        assert fmt_error("%q", "1") == "unknown conversion '%q' in '%q'"
        assert fmt_error("%o", "8").startswith("'%o': %o is not supported")
        assert fmt_error("100%") == "the format ends with a lone '%' (write %% for a percent sign)"
        assert fmt_error("%s %s", "a") == "no argument for '%s' (format specifier 2)"
        assert fmt_error("%d", "abc") == "'%d' needs an integer: abc is not a number"
        assert fmt_error("%-08d", "1") == "'%-08d': the flags '-' and '0' cannot go together"
        assert fmt_error("%+s", "a") == "'%+s': the flag '+' does not go with %s"
        assert fmt_error("%.2d", "1") == "'%.2d': %d takes no precision"
        assert fmt_error("%-d", "1") == "'%-d': the flag '-' needs a width"


class TestPrintf:
    def test_prints_the_formatted_text(self) -> None:
        assert prints('.printf("%s has %d items at %.2f", bob, 3, 2.5)') == [
            "bob has 3 items at 2.50"
        ]

    def test_a_final_newline_is_kept_as_jason_prints_it(self) -> None:
        assert prints('N = 7; .printf("n=%d%n", N); .printf("done")') == ["n=7\n", "done"]

    def test_errors(self) -> None:
        assert failure(".printf(hello)") == (
            "wrong_arguments",
            "Wrong argument for internal action '.printf': first argument must be a string (the "
            "format)",
        )
        # thrown, as Jason's JasonException: error(internal_action)
        assert failure('.printf("%d", 2.5)') == (
            "internal_action",
            ".printf: '%d' needs an integer: Jason gives Java 2.5 as a java.lang.Float",
        )
        kind, message = failure(".printf")
        assert kind == "wrong_arguments" and "At least one argument is expected" in message
