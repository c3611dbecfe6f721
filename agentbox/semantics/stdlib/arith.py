"""Arithmetic functions (``math.*``, ``system.time``, ``.length``), random numbers and the clock.

Functions take ground arguments and return a number; Jason computes them with Java doubles,
and here a result that Jason's double holds as an integral value of an integral operation
(``math.floor(2.5)``, ``math.abs(-3)``, ``math.sum([1,2])``) is a Python ``int``, the same value
(:class:`~agentbox.lang.ast.Number` turns one beyond 2**53 into the double it rounds to).
Errors raise ``arithmetic_error``.

Random numbers come from the generator of Java's ``java.util.Random`` (a 48-bit linear
congruential one), whose whole state is the agent's integer ``rng`` (``step.rng``): every run
with the same seed draws the same numbers, and ``.set_random_seed(N)`` then ``.random``,
``math.random`` give the numbers Jason gives after the same seed. Without
``.set_random_seed`` the seed comes from the agent's name (Jason's is the time: a different
sequence each run). Outside a reasoning cycle (a query with no step) a fixed seed is used and
nothing is remembered, so every draw is the same number.

The clock is the logical clock ``step.clock`` in milliseconds; ``.date`` and ``.time`` read it
as milliseconds since :data:`EPOCH`, 2000-01-01 00:00:00 UTC (time 0 is that instant).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from datetime import UTC, datetime, timedelta
from typing import Any

from agentbox.lang.ast import ListTerm, Number, String, Term, Var
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import ReasoningError
from agentbox.semantics.logic import Query
from agentbox.semantics.registry import body_action, function, internal_action
from agentbox.semantics.stdlib.collections import object_size
from agentbox.semantics.stdlib.terms import (
    check_arity,
    number_value,
    show,
    wrong_argument,
)
from agentbox.semantics.terms import Subst, resolve, unify

__all__ = ["EPOCH", "FALLBACK_SEED", "java_next", "java_seed", "next_double", "next_int"]

FALLBACK_SEED = 0x5EED
EPOCH = datetime(2000, 1, 1, tzinfo=UTC)

# Java's Double.MIN_VALUE / MAX_VALUE: what math.max / math.min give for a list without numbers
_DOUBLE_MIN = 5e-324
_DOUBLE_MAX = 1.7976931348623157e308


# ---- random numbers ---------------------------------------------------------------------------

# java.util.Random: a 48-bit linear congruential generator (its documented algorithm, Knuth's
# TAOCP 3.2.1), so that a seed gives the numbers Jason's .random and math.random give
_MULTIPLIER = 0x5DEECE66D
_ADDEND = 0xB
MASK48 = (1 << 48) - 1


def java_seed(seed: int) -> int:
    """The state of ``java.util.Random(seed)`` (``setSeed``: the seed scrambled, 48 bits)."""
    return (seed ^ _MULTIPLIER) & MASK48


def java_next(state: int, bits: int) -> tuple[int, int]:
    """``Random.next(bits)``: the next state and the top ``bits`` bits of it, as Java's
    (signed) int."""
    state = (state * _MULTIPLIER + _ADDEND) & MASK48
    out = state >> (48 - bits)
    if bits == 32 and out >= 1 << 31:
        out -= 1 << 32
    return state, out


def _next(step: Any, bits: int) -> int:
    if step is None:  # outside a cycle: always the first number of the fallback seed
        return java_next(java_seed(FALLBACK_SEED), bits)[1]
    step.rng, out = java_next(step.rng & MASK48, bits)
    return out


def next_double(step: Any) -> float:
    """A number in [0, 1) from ``step``'s generator (advancing it): ``Random.nextDouble``."""
    high = _next(step, 26)
    return ((high << 27) + _next(step, 27)) * (1.0 / (1 << 53))


def next_int(step: Any, n: int) -> int:
    """An integer in [0, n) from ``step``'s generator (advancing it): ``Random.nextInt(n)``."""
    r = _next(step, 31)
    m = n - 1
    if n & m == 0:  # a power of two
        return (n * r) >> 31
    u = r
    while True:
        r = u % n
        if u - r + m < 1 << 31:  # Java's int: u - r + m does not overflow
            return r
        u = _next(step, 31)


def _random_answers(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    check_arity(".random", args, 1, 3)
    a = tuple(resolve(x, s, q) for x in args)
    choices: tuple[Term, ...] | None = None
    if type(a[0]) is ListTerm:
        if len(a) < 2 or type(a[1]) is not Var:
            raise wrong_argument(".random", "second argument must be a variable.")
        if len(a) == 3 and type(a[2]) is not Number:
            raise wrong_argument(".random", "third argument must be a number.")
        choices = a[0].items
        target = args[1]
        count = int(number_value(a[2])) if len(a) == 3 else 1
        if not choices:
            return iter(())
    else:
        if type(a[0]) is not Var:
            raise wrong_argument(".random", "first argument must be a variable.")
        if len(a) == 2 and type(a[1]) is not Number:
            raise wrong_argument(".random", "second argument must be a number.")
        if len(a) == 3:
            raise wrong_argument(
                ".random", "the first argument must be a list when there are three."
            )
        target = args[0]
        count = int(number_value(a[1])) if len(a) == 2 else 1
    return _random_gen(target, choices, count, s, q)


def _random_gen(
    target: Term, choices: tuple[Term, ...] | None, count: int, s: Subst, q: Query
) -> Iterator[Subst]:
    n = 0
    while n < count or count == 0:
        n += 1
        value = (
            Number(next_double(q.step))
            if choices is None
            else choices[next_int(q.step, len(choices))]
        )
        s1 = unify(target, value, s, q)
        if s1 is not None:
            yield s1


@internal_action(".random")
def random_(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.random(-X)``: X is a random number in [0, 1). ``.random(-X, +N)``: backtracks N
    times, each time with a new number (N = 0: without end). ``.random(+L, -X)`` /
    ``.random(+L, -X, +N)``: X is a random member of list L (fails for ``[]``).
    Each number drawn advances the agent's generator, also when used in a query."""
    return _random_answers(args, s, q)


@body_action(".random")
def random_body(call: Call) -> Iterator[Subst]:
    """``.random`` in a plan body: the first answer of :func:`random_`."""
    return _random_answers(call.raw, call.subst, call.query)


@body_action(".set_random_seed")
def set_random_seed(call: Call) -> bool:
    """``.set_random_seed(+N)``: the agent's generator restarts from seed N (Java's
    ``Random.setSeed``), so the numbers that follow are the same in every run and the same as
    Jason's."""
    check_arity(".set_random_seed", call.args, 1)
    seed = call.args[0]
    if type(seed) is not Number:
        raise wrong_argument(".set_random_seed", f"the seed must be a number (not '{show(seed)}')")
    step: Any = call.step
    step.rng = java_seed(int(number_value(seed)))  # Java's (long) cast: the value truncated
    return True


# ---- the clock --------------------------------------------------------------------------------


def _now(q: Query) -> datetime:
    clock = q.step.clock if q.step is not None else 0
    return EPOCH + timedelta(milliseconds=clock)


def _unify_all(pairs: list[tuple[Term, int]], s: Subst, q: Query) -> Iterator[Subst]:
    for arg, value in pairs:
        s1 = unify(arg, Number(value), s, q)
        if s1 is None:
            return iter(())
        s = s1
    return iter((s,))


@internal_action(".date")
def date(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.date(?Y, ?M, ?D)``: the year, month (1-12) and day (1-31) of the logical clock
    (milliseconds since 2000-01-01 00:00 UTC)."""
    check_arity(".date", args, 3)
    now = _now(q)
    return _unify_all([(args[0], now.year), (args[1], now.month), (args[2], now.day)], s, q)


@internal_action(".time")
def time(args: tuple[Term, ...], s: Subst, q: Query) -> Iterator[Subst]:
    """``.time(?H, ?M, ?S)`` / ``.time(?H, ?M, ?S, ?MS)``: the hour (0-23), minutes, seconds
    (and milliseconds) of the logical clock (milliseconds since 2000-01-01 00:00 UTC)."""
    check_arity(".time", args, 3, 4)
    now = _now(q)
    pairs = [(args[0], now.hour), (args[1], now.minute), (args[2], now.second)]
    if len(args) == 4:
        pairs.append((args[3], now.microsecond // 1000))
    return _unify_all(pairs, s, q)


@body_action(".date")
def date_body(call: Call) -> Iterator[Subst]:
    """``.date`` in a plan body (see :func:`date`)."""
    return date(call.raw, call.subst, call.query)


@body_action(".time")
def time_body(call: Call) -> Iterator[Subst]:
    """``.time`` in a plan body (see :func:`time`)."""
    return time(call.raw, call.subst, call.query)


@function("system.time", 0)
def system_time(args: tuple[Term, ...], q: Query) -> Term:
    """``system.time``: the logical clock in milliseconds (0 outside a reasoning cycle)."""
    return Number(q.step.clock if q.step is not None else 0)


# ---- math functions ---------------------------------------------------------------------------


def _num(name: str, t: Term) -> int | float:
    if type(t) is not Number:
        raise ReasoningError(
            "arithmetic_error", f"{name}: the argument '{show(t)}' is not numeric!"
        )
    return t.value


def _numbers(name: str, t: Term) -> list[int | float]:
    """The numbers in list ``t`` (other members are skipped, as Jason skips them)."""
    if type(t) is not ListTerm:
        raise ReasoningError("arithmetic_error", f"{name} is not implemented for type '{show(t)}'.")
    return [x.value for x in t.items if type(x) is Number]


def _real(f: Callable[[float], float]) -> Callable[[float], float]:
    """``f`` with Java's results where Python raises: NaN for a domain error."""

    def g(x: float) -> float:
        try:
            return f(x)
        except (ValueError, OverflowError):
            return math.nan

    return g


def _unary(name: str, f: Callable[[float], float]) -> None:
    def fn(args: tuple[Term, ...], q: Query) -> Term:
        return Number(f(float(_num(name, args[0]))))

    fn.__doc__ = f"``{name}(X)``"
    function(name, 1)(fn)


def _log(x: float) -> float:
    if x == 0:
        return -math.inf
    if x < 0 or math.isnan(x):
        return math.nan
    return math.inf if math.isinf(x) else math.log(x)


def _sqrt(x: float) -> float:
    if x < 0 or math.isnan(x):
        return math.nan
    return math.sqrt(x)


for _name, _f in (
    ("math.sqrt", _sqrt),
    ("math.log", _log),
    ("math.sin", _real(math.sin)),
    ("math.cos", _real(math.cos)),
    ("math.tan", _real(math.tan)),
    ("math.asin", _real(math.asin)),
    ("math.acos", _real(math.acos)),
    ("math.atan", _real(math.atan)),
):
    _unary(_name, _f)


def _integral(name: str, x: int | float, f: Callable[[float], float]) -> int | float:
    if type(x) is int:
        return x
    if math.isnan(x) or math.isinf(x):
        return x
    return int(f(x))


@function("math.floor", 1)
def floor(args: tuple[Term, ...], q: Query) -> Term:
    """``math.floor(X)``: the largest integer not greater than X (``math.floor(3.9)`` is 3)."""
    return Number(_integral("math.floor", _num("math.floor", args[0]), math.floor))


@function("math.ceil", 1)
def ceil(args: tuple[Term, ...], q: Query) -> Term:
    """``math.ceil(X)``: the smallest integer not less than X (``math.ceil(3.1)`` is 4)."""
    return Number(_integral("math.ceil", _num("math.ceil", args[0]), math.ceil))


@function("math.round", 1)
def round_(args: tuple[Term, ...], q: Query) -> Term:
    """``math.round(X)``: the closest integer to X, halves rounded up as Java's
    ``Math.round`` (``math.round(2.5)`` is 3, ``math.round(-2.5)`` is -2)."""
    x = _num("math.round", args[0])
    if type(x) is int:
        return Number(x)
    if math.isnan(x):
        return Number(0)
    if math.isinf(x):
        return Number((1 << 63) - 1 if x > 0 else -(1 << 63))
    r = math.floor(x)
    if x - r >= 0.5:  # exact, unlike floor(x + 0.5) for 0.49999999999999994
        r += 1
    return Number(max(-(1 << 63), min(r, (1 << 63) - 1)))  # a Java long


@function("math.abs", 1)
def abs_(args: tuple[Term, ...], q: Query) -> Term:
    """``math.abs(X)``: the absolute value of X."""
    return Number(abs(_num("math.abs", args[0])))


@function("math.e", 0)
def e(args: tuple[Term, ...], q: Query) -> Term:
    """``math.e``: Euler's number."""
    return Number(math.e)


@function("math.pi", 0)
def pi(args: tuple[Term, ...], q: Query) -> Term:
    """``math.pi``: π."""
    return Number(math.pi)


def _extreme(name: str, args: tuple[Term, ...], pick: Callable[..., Any], empty: float) -> Term:
    if len(args) == 2 and type(args[0]) is Number and type(args[1]) is Number:
        return Number(pick(args[0].value, args[1].value))
    if type(args[0]) is ListTerm:
        values = _numbers(name, args[0])
        return Number(pick(values) if values else empty)
    raise ReasoningError(
        "arithmetic_error", f"{name} is not implemented for type '{show(args[0])}'."
    )


@function("math.max", 1, 2)
def max_(args: tuple[Term, ...], q: Query) -> Term:
    """``math.max(X, Y)``: the greater of two numbers; ``math.max(L)``: the greatest number in
    list L (other members are skipped; a list without numbers gives 4.9E-324, Java's
    ``Double.MIN_VALUE``)."""
    return _extreme("math.max", args, max, _DOUBLE_MIN)


@function("math.min", 1, 2)
def min_(args: tuple[Term, ...], q: Query) -> Term:
    """``math.min(X, Y)``: the smaller of two numbers; ``math.min(L)``: the least number in
    list L (other members are skipped; a list without numbers gives 1.7976931348623157E308)."""
    return _extreme("math.min", args, min, _DOUBLE_MAX)


@function("math.sum", 1)
def sum_(args: tuple[Term, ...], q: Query) -> Term:
    """``math.sum(L)``: the sum of the numbers in list L (``math.sum([3,a,"s",5])`` is 8)."""
    return Number(sum(_numbers("math.sum", args[0])))


def _mean(name: str, t: Term) -> float:
    values = _numbers(name, t)
    if not values:
        return math.nan  # Java: 0.0 / 0
    return sum(values) / len(values)


@function("math.average", 1)
def average(args: tuple[Term, ...], q: Query) -> Term:
    """``math.average(L)``: the mean of the numbers in list L (NaN when there are none)."""
    return Number(_mean("math.average", args[0]))


@function("math.mean", 1)
def mean(args: tuple[Term, ...], q: Query) -> Term:
    """``math.mean(L)``: the mean of the numbers in list L (NaN when there are none)."""
    return Number(_mean("math.mean", args[0]))


@function("math.median", 1)
def median(args: tuple[Term, ...], q: Query) -> Term:
    """``math.median(L)``: the median of list L, whose members must all be numbers."""
    t = args[0]
    if type(t) is not ListTerm:
        raise ReasoningError(
            "arithmetic_error", f"math.median is not implemented for type '{show(t)}'."
        )
    items = t.items
    if any(type(x) is not Number for x in items):
        raise ReasoningError(
            "arithmetic_error", f"math.median needs '{show(t)}' made of numeric elements."
        )
    if not items:
        raise ReasoningError(
            "arithmetic_error",
            f"math.median could not define a median for the empty set '{show(t)}'.",
        )
    values = sorted(number_value(x) for x in items)
    n = len(values)
    if n % 2 == 0:
        return Number((values[n // 2 - 1] + values[n // 2]) / 2)
    return Number(values[n // 2])


@function("math.std_dev", 1)
def std_dev(args: tuple[Term, ...], q: Query) -> Term:
    """``math.std_dev(L)``: the sample standard deviation of the numbers in list L
    (``math.std_dev([1,2,3])`` is 1; NaN for fewer than two numbers, as Jason computes it)."""
    values = _numbers("math.std_dev", args[0])
    n = len(values)
    if n < 2:
        return Number(math.nan)
    m = sum(values) / n
    return Number(math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)))


@function("math.random", 0, 1)
def random_fn(args: tuple[Term, ...], q: Query) -> Term:
    """``math.random``: a random number in [0, 1); ``math.random(N)``: in [0, N) (a
    non-numeric N is ignored, as in Jason). Advances the agent's generator."""
    x = next_double(q.step)
    if args and type(args[0]) is Number:
        return Number(x * args[0].value)
    return Number(x)


@function(".length", 1)
def length_fn(args: tuple[Term, ...], q: Query) -> Term:
    """``.length(X)``: the number of members of list X, of characters of string X, or of
    elements of the set, queue or map X refers to."""
    t = args[0]
    if type(t) is ListTerm:
        return Number(len(t.items))
    if type(t) is String:
        return Number(len(t.value))
    size = object_size(q, t)
    if size is not None:
        return Number(size)
    raise ReasoningError("arithmetic_error", f"The argument '{show(t)}' is not a list or a string!")
