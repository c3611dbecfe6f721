"""Java's ``String.format`` for the terms Jason passes it, for ``.printf``.

Jason's printf (``jason/stdlib/printf.java``) gives ``String.format`` each argument converted by
``ASSyntax.termToObject``: true/false -> Boolean, other atoms and strings -> String, lists ->
List, numbers -> the first of Byte, Integer, Float, Long, Double that holds the value exactly
(so 5 and 2.0 are integers, which ``%f`` rejects, and 0.5 is a Float), other terms -> their
text.
"""

from __future__ import annotations

import math
import re
import struct
from collections.abc import Sequence
from decimal import ROUND_HALF_UP, Context, Decimal
from typing import Any

from agentbox.lang.ast import ListTerm, Number, String, Struct, Term
from agentbox.lang.printer import format_number
from agentbox.semantics.stdlib.text import text_of

__all__ = ["FormatError", "java_format"]


class FormatError(ValueError):
    """A format, or an argument, that Java's ``String.format`` rejects."""


class _Arg:
    """An argument as Java sees it: its class and value."""

    __slots__ = ("jclass", "term", "value")

    def __init__(self, jclass: str, value: Any, term: Term) -> None:
        self.jclass = jclass  # "Boolean", "Byte", "Integer", "Float", "Long", "Double", ...
        self.value = value
        self.term = term


_INTEGRAL_BITS = {"Byte": 8, "Integer": 32, "Long": 64}
_FLOATING = frozenset({"Float", "Double"})


def _is_float32(d: float) -> bool:
    try:
        back: float = struct.unpack("f", struct.pack("f", d))[0]
    except OverflowError:
        return False
    return back == d


def _java_number(d: float) -> tuple[str, Any]:
    if d == d and not math.isinf(d) and d == math.floor(d):
        if -(2**7) <= d < 2**7:
            return "Byte", int(d)
        if -(2**31) <= d < 2**31:
            return "Integer", int(d)
    if _is_float32(d):
        return "Float", d
    if d == d and not math.isinf(d) and d == math.floor(d) and -(2**63) <= d <= 2**63:
        return "Long", max(-(2**63), min(int(d), 2**63 - 1))
    return "Double", d


def _java_arg(t: Term) -> _Arg:
    if type(t) is Struct and not t.args and not t.annots and not t.negated and t.ns is None:
        if t.functor in ("true", "false"):
            return _Arg("Boolean", t.functor == "true", t)
        return _Arg("String", t.functor, t)
    if type(t) is Number:
        jclass, value = _java_number(float(t.value))
        return _Arg(jclass, value, t)
    if type(t) is String:
        return _Arg("String", t.value, t)
    if type(t) is ListTerm and t.tail is None:
        return _Arg("ArrayList", [_java_arg(i) for i in t.items], t)
    return _Arg("String", None, t)  # its toString text


def _float_text(d: float) -> str:
    """Java's ``Float.toString``: the shortest digits that identify the float."""
    if math.isnan(d):
        return "NaN"
    if math.isinf(d):
        return "Infinity" if d > 0 else "-Infinity"
    for digits in range(1, 10):
        shown = f"{d:.{digits}g}"
        if struct.unpack("f", struct.pack("f", float(shown)))[0] == d:
            break
    sign, ds_tuple, exp = Decimal(shown).as_tuple()
    assert isinstance(exp, int)
    ds = "".join(map(str, ds_tuple)).rstrip("0") or "0"
    point = len(ds_tuple) + exp
    s = "-" if sign else ""
    if d == 0 or 1e-3 <= abs(d) < 1e7:
        if point <= 0:
            return f"{s}0.{'0' * -point}{ds}"
        if point >= len(ds):
            return f"{s}{ds}{'0' * (point - len(ds))}.0"
        return f"{s}{ds[:point]}.{ds[point:]}"
    return f"{s}{ds[0]}.{ds[1:] or '0'}E{point - 1}"


def _string(a: _Arg, heap: Any) -> str:
    """The argument's ``toString``."""
    if a.jclass == "Boolean":
        return "true" if a.value else "false"
    if a.jclass in _INTEGRAL_BITS:
        return str(a.value)
    if a.jclass == "Float":
        return _float_text(a.value)
    if a.jclass == "Double":
        if math.isnan(a.value):
            return "NaN"
        return format_number(a.value)
    if a.jclass == "ArrayList":
        return "[" + ", ".join(_string(i, heap) for i in a.value) + "]"
    if a.value is not None:
        return str(a.value)
    return text_of(a.term, heap)


_SPEC = re.compile(r"%(?:(\d+)\$)?([-#+ 0,(]*)(\d+)?(?:\.(\d+))?([a-zA-Z%])")
_KNOWN = frozenset("bBhHsScCdoxXeEfgGaAtTn%")
_SUPPORTED = "%s %S %b %B %d %x %X %f %e %E %n %%"


def java_format(fmt: str, args: Sequence[Term], heap: Any = None) -> str:
    """``String.format(fmt, args)`` as Jason's ``.printf`` calls it, for the conversions
    ``%s %S %b %B %d %x %X %f %e %E %n %%`` with their flags (``-#+ 0,(``), widths,
    precisions and argument indices (``%2$s``). Raises :class:`FormatError` where Java throws
    (an unknown conversion, a missing argument, a number of the wrong kind...). Arguments
    beyond those the format uses are ignored, as in Java."""
    out: list[str] = []
    pos = 0
    next_arg = 0
    while True:
        i = fmt.find("%", pos)
        if i < 0:
            out.append(fmt[pos:])
            return "".join(out)
        out.append(fmt[pos:i])
        m = _SPEC.match(fmt, i)
        if m is None:
            if i + 1 == len(fmt):
                raise FormatError("the format ends with a lone '%' (write %% for a percent sign)")
            raise FormatError(f"bad format specifier {fmt[i : i + 6]!r} at position {i}")
        pos = m.end()
        index, flags, width_s, prec_s, conv = m.groups()
        spec = m.group(0)
        width = int(width_s) if width_s else None
        prec = int(prec_s) if prec_s is not None else None
        if conv not in _KNOWN:
            raise FormatError(f"unknown conversion '%{conv}' in {spec!r}")
        lower = conv.lower()
        if lower not in "bsdxefn%":
            raise FormatError(f"{spec!r}: %{conv} is not supported (use one of {_SUPPORTED})")
        _check_flags(spec, conv, flags, width, prec)
        if conv == "n":
            out.append("\n")
            continue
        if conv == "%":
            out.append(_pad("%", width, "-" in flags))
            continue
        if index is not None:
            k = int(index) - 1
            if k < 0:
                raise FormatError(f"{spec!r}: argument indices start at 1")
        else:
            k = next_arg
            next_arg += 1
        if k >= len(args):
            raise FormatError(f"no argument for {spec!r} (format specifier {k + 1})")
        out.append(_convert(spec, conv, flags, width, prec, _java_arg(args[k]), heap))


def _check_flags(spec: str, conv: str, flags: str, width: int | None, prec: int | None) -> None:
    if len(set(flags)) != len(flags):
        raise FormatError(f"{spec!r}: a flag is repeated")
    lower = conv.lower()
    if lower == "n":
        if flags or width is not None or prec is not None:
            raise FormatError(f"{spec!r}: %n takes no flags, width or precision")
        return
    allowed = {
        "%": "-",
        "s": "-",
        "b": "-",
        "d": "-+ 0,(",
        "x": "-#0",
        "f": "-#+ 0,(",
        "e": "-#+ 0(",
    }[lower]
    for f in flags:
        if f not in allowed:
            raise FormatError(f"{spec!r}: the flag '{f}' does not go with %{conv}")
    if prec is not None and lower in "%dx":
        raise FormatError(f"{spec!r}: %{conv} takes no precision")
    if ("-" in flags or "0" in flags) and width is None:
        raise FormatError(f"{spec!r}: the flag '{'-' if '-' in flags else '0'}' needs a width")
    if "-" in flags and "0" in flags:
        raise FormatError(f"{spec!r}: the flags '-' and '0' cannot go together")
    if "+" in flags and " " in flags:
        raise FormatError(f"{spec!r}: the flags '+' and ' ' cannot go together")


def _pad(text: str, width: int | None, left: bool) -> str:
    if width is None or len(text) >= width:
        return text
    return text.ljust(width) if left else text.rjust(width)


def _kind_error(spec: str, a: _Arg, wanted: str, heap: Any) -> FormatError:
    shown = _string(a, heap)
    if a.jclass in _INTEGRAL_BITS:
        why = f"Jason gives Java {shown} as an integer (java.lang.{a.jclass})"
    elif a.jclass in _FLOATING:
        why = f"Jason gives Java {shown} as a java.lang.{a.jclass}"
    elif a.jclass == "ArrayList":
        why = f"{shown} is a list"
    elif a.jclass == "Boolean":
        why = f"{shown} is a boolean"
    else:
        why = f"{shown} is not a number"
    return FormatError(f"{spec!r} needs {wanted}: {why}")


def _convert(
    spec: str, conv: str, flags: str, width: int | None, prec: int | None, a: _Arg, heap: Any
) -> str:
    lower = conv.lower()
    left = "-" in flags
    if lower in "sb":
        if lower == "b":
            text = "false" if a.jclass == "Boolean" and not a.value else "true"
        else:
            text = _string(a, heap)
        if prec is not None:
            text = text[:prec]
        if conv.isupper():
            text = text.upper()
        return _pad(text, width, left)
    if lower in "dx":
        if a.jclass not in _INTEGRAL_BITS:
            raise _kind_error(spec, a, "an integer", heap)
        v: int = a.value
        if lower == "x":
            if v < 0:
                v += 1 << _INTEGRAL_BITS[a.jclass]
            digits = format(v, "x")
            prefix = "0x" if "#" in flags else ""
            if conv == "X":
                digits, prefix = digits.upper(), prefix.upper()
            if "0" in flags and width is not None:
                digits = digits.rjust(width - len(prefix), "0")
            return _pad(prefix + digits, width, left)
        digits = f"{abs(v):,}" if "," in flags else str(abs(v))
        return _signed(digits, v < 0, flags, width)
    # f, e, E
    if a.jclass not in _FLOATING:
        raise _kind_error(spec, a, "a number with a fractional part", heap)
    d: float = a.value
    p = 6 if prec is None else prec
    if math.isnan(d) or math.isinf(d):
        text = "NaN" if math.isnan(d) else "Infinity"
        neg = d < 0
        return _signed(text, neg, flags.replace("0", "").replace(",", ""), width)
    magnitude = Decimal(repr(abs(d)))
    if lower == "f":
        digits = _fixed(magnitude, p, "," in flags)
    else:
        digits = _scientific(magnitude, p)
        if conv == "E":
            digits = digits.upper()
    if "#" in flags and p == 0:
        digits = digits.replace("e", ".e", 1) if lower == "e" else digits + "."
    return _signed(digits, math.copysign(1.0, d) < 0, flags, width)


_CONTEXT = Context(prec=1200, rounding=ROUND_HALF_UP)


def _fixed(x: Decimal, p: int, grouped: bool) -> str:
    # Java rounds the shortest decimal text of the double half-up (%.2f of 0.125 is 0.13)
    q = x.quantize(Decimal(1).scaleb(-p), context=_CONTEXT)
    text = f"{q:f}"
    if grouped:
        whole, _, frac = text.partition(".")
        text = f"{int(whole):,}" + ("." + frac if frac else "")
    return text


def _scientific(x: Decimal, p: int) -> str:
    if x == 0:
        return "0" + ("." + "0" * p if p else "") + "e+00"
    exp = x.adjusted()
    m = x.scaleb(-exp).quantize(Decimal(1).scaleb(-p), context=_CONTEXT)
    if m >= 10:
        exp += 1
        m = x.scaleb(-exp).quantize(Decimal(1).scaleb(-p), context=_CONTEXT)
    return f"{m:f}e{'-' if exp < 0 else '+'}{abs(exp):02d}"


def _signed(digits: str, negative: bool, flags: str, width: int | None) -> str:
    if negative:
        before, after = ("(", ")") if "(" in flags else ("-", "")
    else:
        before = "+" if "+" in flags else " " if " " in flags else ""
        after = ""
    if "0" in flags and width is not None:
        digits = digits.rjust(width - len(before) - len(after), "0")
    return _pad(before + digits + after, width, "-" in flags)
