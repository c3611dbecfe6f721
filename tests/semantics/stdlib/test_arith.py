"""Arithmetic functions, random numbers and the logical clock."""

from __future__ import annotations

import math

import pytest

from agentbox.lang.ast import ListTerm, Number, String, atom
from agentbox.semantics import registry
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.stdlib.arith import java_next, java_seed, next_double, next_int
from tests.semantics.stdlib.helpers import FakeStep, ask, error, failure, prints, query


def value(expr: str) -> str:
    """What ``.print`` shows for the value of ``expr``."""
    [out] = prints(f"X = {expr}; .print(X)")
    return out


def call(name: str, *args: object) -> int | float:
    terms = tuple(a if not isinstance(a, int | float) else Number(a) for a in args)
    result = registry.FUNCTIONS[(name, len(terms))](terms, query())  # type: ignore[arg-type]
    assert isinstance(result, Number)
    return result.value


class TestMath:
    @pytest.mark.parametrize(
        ("expr", "shown"),
        [
            ("math.abs(-3)", "3"),
            ("math.abs(-2.5)", "2.5"),
            ("math.sqrt(4)", "2"),
            ("math.sqrt(2)", "1.4142135623730951"),
            ("math.floor(3.9)", "3"),
            ("math.floor(-3.1)", "-4"),
            ("math.ceil(3.1)", "4"),
            ("math.round(1.1)", "1"),
            ("math.round(1.9)", "2"),
            ("math.round(2.5)", "3"),
            ("math.round(-2.5)", "-2"),
            ("math.max(1,3)", "3"),
            ("math.min(1,3)", "1"),
            ('math.max([3,a,"s",5])', "5"),
            ("math.min([4,2,8])", "2"),
            ("math.max([-4,-2])", "-2"),
            ("math.sum([1,3])", "4"),
            ('math.sum([3,a,"s",5])', "8"),
            ("math.sum([])", "0"),
            ("math.average([1,2,3,4])", "2.5"),
            ("math.mean([1,3])", "2"),
            ("math.median([1,3])", "2"),
            ("math.median([1,1,3])", "1"),
            ("math.std_dev([1,2,3])", "1"),
            ("math.log(1)", "0"),
            ("math.e", "2.718281828459045"),
            ("math.pi", "3.141592653589793"),
            ("math.sin(0)", "0"),
            ("math.cos(0)", "1"),
            ("math.tan(0)", "0"),
            ("math.asin(1) * 2", "3.141592653589793"),
            ("math.acos(1)", "0"),
            ("math.atan(1) * 4", "3.141592653589793"),
            ("math.sqrt(-1)", "NaN"),
            ("math.log(0)", "-Infinity"),
            ("math.average([])", "NaN"),
        ],
    )
    def test_values(self, expr: str, shown: str) -> None:
        assert value(expr) == shown

    def test_integral_results_stay_integers(self) -> None:
        assert call("math.floor", 2.5) == 2 and isinstance(call("math.floor", 2.5), int)
        assert isinstance(call("math.ceil", 2.1), int)
        assert isinstance(call("math.round", 2.4), int)
        assert isinstance(call("math.abs", -7), int)
        assert isinstance(call("math.max", 2, 7), int)
        assert call("math.sqrt", 4) == 2.0

    def test_lists_without_numbers(self) -> None:
        assert call("math.max", ListTerm((atom("a"),))) == 5e-324
        assert call("math.min", ListTerm(())) == 1.7976931348623157e308

    def test_non_numbers_are_errors(self) -> None:
        with pytest.raises(ReasoningError) as info:
            call("math.sqrt", atom("a"))
        assert info.value.kind == "arithmetic_error"
        assert info.value.message == "math.sqrt: the argument 'a' is not numeric!"
        with pytest.raises(ReasoningError) as info:
            call("math.sum", atom("a"))
        assert info.value.message == "math.sum is not implemented for type 'a'."
        with pytest.raises(ReasoningError) as info:
            call("math.median", ListTerm((Number(1), atom("a"))))
        assert info.value.message == "math.median needs '[1,a]' made of numeric elements."

    def test_in_a_context(self) -> None:
        program = "v(16).\n+!h : v(X) & math.sqrt(X) == 4 <- .print(ok).\n"
        assert prints("!h", program) == ["ok"]


class TestLengthFunction:
    def test_lists_strings_objects(self) -> None:
        assert value(".length([a,b,c])") == "3"
        assert value('.length("aa")') == "2"
        assert prints(".set.create(S); .set.add_all(S,[a,b]); .print(.length(S))") == ["2"]

    def test_other_terms(self) -> None:
        with pytest.raises(ReasoningError) as info:
            call(".length", atom("a"))
        assert info.value.message == "The argument 'a' is not a list or a string!"


class TestRandom:
    def test_generator_is_java_util_random(self) -> None:
        # new java.util.Random(0).nextInt(), twice
        state, out = java_next(java_seed(0), 32)
        assert out == -1155484576
        assert java_next(state, 32)[1] == -723955400

    def test_draws_advance_the_state(self) -> None:
        step = FakeStep(rng=42)
        a, b = next_double(step), next_double(step)
        assert a != b and 0 <= a < 1 and 0 <= b < 1
        assert step.rng != 42
        assert all(0 <= next_int(step, 6) < 6 for _ in range(100))

    def test_random_in_a_body(self) -> None:
        [out] = prints(".random(X); .print(X)")
        assert 0 <= float(out) < 1

    def test_same_seed_same_numbers(self) -> None:
        program = (
            ".set_random_seed(20); .random(X); .random(Y); Z = math.random(10); .print(X, Y, Z)"
        )
        assert prints(program) == prints(program)
        a = prints(".set_random_seed(1); .random(X); .print(X)")
        b = prints(".set_random_seed(2); .random(X); .print(X)")
        assert a != b

    def test_backtracks_n_times(self) -> None:
        [out] = prints(".findall(X, .random(X,5), L); .length(L,N); .print(N)")
        assert out == "5"
        values = ask(".random(X,5)", "X")
        assert len(values) == 5 and len(set(values)) == 5

    def test_random_member_of_a_list(self) -> None:
        values = ask(".random([a,b,c],X,20)", "X")
        assert len(values) == 20 and set(values) <= {"a", "b", "c"}
        assert ask(".random([],X)", "X") == []

    def test_math_random(self) -> None:
        for _ in range(20):
            x = call("math.random", 10)
            assert 0 <= x < 10
        assert 0 <= call("math.random") < 1

    def test_outside_a_cycle_a_fixed_number(self) -> None:
        q = query()
        q.step = None
        fn = registry.FUNCTIONS[("math.random", 0)]
        assert fn((), q) == fn((), q)

    def test_argument_errors(self) -> None:
        e = error(".random(a)")
        assert e.kind == "wrong_arguments"
        assert (
            e.message
            == "Wrong argument for internal action '.random': first argument must be a variable."
        )
        e = error(".random(X, a)")
        assert (
            e.message
            == "Wrong argument for internal action '.random': second argument must be a number."
        )
        e = error(".random([a], b)")
        assert (
            e.message
            == "Wrong argument for internal action '.random': second argument must be a variable."
        )
        kind, message = failure(".set_random_seed(a)")
        assert (kind, message) == (
            "wrong_arguments",
            "Wrong argument for internal action '.set_random_seed': the seed must be a number (not 'a')",
        )


class TestClock:
    def test_epoch(self) -> None:
        assert ask(".date(Y,M,D)", "Y") == ["2000"]
        q = query(FakeStep(clock=0))
        assert ask(".time(H,M,S,MS) & X = [H,M,S,MS]", "X", q) == ["[0,0,0,0]"]

    def test_reads_the_logical_clock(self) -> None:
        ms = ((((31 + 28) * 24 + 13) * 60 + 45) * 60 + 30) * 1000 + 250  # 2000-03-01 13:45:30.250
        q = query(FakeStep(clock=ms))
        assert ask(".date(Y,M,D) & X = [Y,M,D]", "X", q) == ["[2000,2,29]"]
        q = query(FakeStep(clock=ms + 24 * 3600 * 1000))
        assert ask(".date(Y,M,D) & X = [Y,M,D]", "X", q) == ["[2000,3,1]"]
        assert ask(".time(H,M,S) & X = [H,M,S]", "X", q) == ["[13,45,30]"]
        assert ask(".time(_,_,_,MS)", "MS", q) == ["250"]

    def test_checks_given_values(self) -> None:
        q = query(FakeStep(clock=15 * 3600 * 1000 + 1))
        assert ask(".time(15,_,_) & X = yes", "X", q) == ["yes"]
        assert ask(".time(16,_,_) & X = yes", "X", q) == []

    def test_in_a_body(self) -> None:
        [out] = prints('.date(Y,M,D); .time(H,Mi,S); .print(Y,"-",M,"-",D," ",H)')
        assert out == "2000-1-1 0"

    def test_system_time(self) -> None:
        [out] = prints("T = system.time; .print(T)")
        assert int(out) >= 0
        assert registry.FUNCTIONS[("system.time", 0)]((), query(FakeStep(clock=1234))) == Number(
            1234
        )
        q = query()
        q.step = None
        assert registry.FUNCTIONS[("system.time", 0)]((), q) == Number(0)


def test_nan_is_a_number() -> None:
    assert math.isnan(call("math.acos", 2))
    assert isinstance(String("x"), String)
