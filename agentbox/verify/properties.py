"""Properties: named LTL formulas over the atoms of :mod:`agentbox.verify.atoms` (whose
arities the parser checks), with patterns that say common shapes in words, read from ``.props``
files.

A ``.props`` file lists properties; each has a name, a sentence saying what it means, a
formula, and optionally fairness assumptions::

    # comments start with #
    property no-collision
      says  The robot never runs into an obstacle, a pedestrian or the edge of the grid.
      holds never(collision)

    property mission-completes
      says  The robot completes its mission.
      holds eventually(at_destination & !believes(mission(_, _)))
      fair  weak env:*

A formula may continue on further indented lines. Patterns (``PATTERNS``) are written like
atoms and expand into LTL before the formula is checked; their arguments are formulas (or, for
``preempts`` and ``resumes``, names and goals).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from agentbox.errors import BadInput
from agentbox.lang.files import read_text
from agentbox.verify.atoms import ATOMS, arity_error
from agentbox.verify.syntax import matching, split_args, string_end
from checker import Fairness, LTLSyntaxError, parse

__all__ = [
    "PATTERNS",
    "Property",
    "PropertyFileError",
    "expand",
    "load_properties",
    "parse_properties",
]

# name -> (arity, LTL template with {0}, {1}, meaning)
PATTERNS: dict[str, tuple[int, str, str]] = {
    "never": (1, "G !({0})", "never(p): p holds in no state"),
    "always": (1, "G ({0})", "always(p): p holds in every state"),
    "eventually": (1, "F ({0})", "eventually(p): p holds in some state"),
    "responds": (
        2,
        "G (({0}) -> F ({1}))",
        "responds(p, q): every p is followed, sooner or later, by q",
    ),
    "precedes": (2, "(!({1}) W ({0}))", "precedes(p, q): q does not happen before p has"),
    "preempts": (
        2,
        "G !(began({0}) & acted({1}))",
        "preempts(C1, C2): no step that begins with an event or intention of category C1 "
        "lets a plan of category C2 act",
    ),
    "resumes": (
        2,
        "G ((category({0}) & intends({1})) -> F (intends({1}) & !active({0})))",
        "resumes(C, G): when behaviour of category C interrupts an intention for G, G is "
        "intended again once nothing of category C is left",
    ),
}


class PropertyFileError(BadInput):
    """A ``.props`` file that cannot be read: ``file:line: message``."""


@dataclass(frozen=True)
class Property:
    """A named property."""

    name: str
    says: str
    formula: str  # as written
    fairness: tuple[Fairness, ...] = ()
    location: str = ""
    ltl: str = field(default="", compare=False)  # the formula with its patterns expanded

    def expanded(self) -> str:
        return self.ltl or expand(self.formula)


def expand(formula: str) -> str:
    """The formula with every pattern replaced by its LTL (atoms' arguments are left alone)."""
    out: list[str] = []
    i = 0
    n = len(formula)
    while i < n:
        ch = formula[i]
        if ch == '"':
            j = string_end(formula, i)
            out.append(formula[i:j])
            i = j
            continue
        m = _IDENT.match(formula, i)
        if m is None:
            out.append(ch)
            i += 1
            continue
        name = m.group(0)
        j = m.end()
        if j < n and formula[j] == "(":
            close = matching(formula, j)
            if name in PATTERNS:
                arity, template, meaning = PATTERNS[name]
                args = split_args(formula[j + 1 : close])
                if len(args) != arity:
                    raise ValueError(
                        f"{meaning} (it takes {arity} argument{'s' if arity > 1 else ''})"
                    )
                out.append("(" + template.format(*[expand(a) for a in args]) + ")")
            else:
                atom = ATOMS.get(name)
                if atom is not None and len(split_args(formula[j + 1 : close])) != atom.arity:
                    raise ValueError(arity_error(atom))
                out.append(formula[i : close + 1])  # an atom: its arguments are terms, not formulas
            i = close + 1
            continue
        out.append(name)
        i = j
    return "".join(out)


_IDENT = re.compile(r"[a-z_][A-Za-z0-9_.]*")


_KEYWORDS = ("says", "holds", "fair")


def parse_properties(text: str, source: str = "<properties>") -> list[Property]:
    """The properties of a ``.props`` text (``source`` names it in errors)."""
    props: list[Property] = []
    current: dict[str, object] | None = None
    last_key = ""

    def error(line: int, message: str) -> PropertyFileError:
        return PropertyFileError(f"{source}:{line}: {message}")

    def finish(line: int) -> None:
        if current is None:
            return
        name = str(current["name"])
        if not current.get("holds"):
            raise error(int(str(current["line"])), f"the property {name} has no 'holds' formula")
        formula = " ".join(str(current["holds"]).split())
        try:
            ltl = expand(formula)
            parse(ltl)
        except (ValueError, LTLSyntaxError) as e:
            raise error(int(str(current["holds_line"])), f"in the formula of {name}: {e}") from None
        if any(p.name == name for p in props):
            raise error(int(str(current["line"])), f"the property {name} is defined twice")
        fairness = current.get("fair", [])
        assert isinstance(fairness, list)
        props.append(
            Property(
                name,
                str(current.get("says", "")),
                formula,
                tuple(fairness),
                f"{source}:{current['line']}",
                ltl,
            )
        )

    for number, raw in enumerate(text.splitlines(), start=1):
        line = _strip_comment(raw)
        if not line.strip():
            continue
        indented = line[0].isspace()
        words = line.split(None, 1)
        head = words[0]
        rest = words[1].strip() if len(words) > 1 else ""
        if not indented:
            if head != "property" or not rest or len(rest.split()) != 1:
                raise error(number, "expected 'property NAME' to start a property")
            finish(number)
            if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]*", rest):
                raise error(number, f"a property name is letters, digits, - and _, not {rest!r}")
            current = {"name": rest, "line": number}
            last_key = ""
            continue
        if current is None:
            raise error(number, "expected 'property NAME' before this line")
        if head in _KEYWORDS:
            last_key = head
            if head == "says":
                current["says"] = rest
            elif head == "holds":
                current["holds"] = rest
                current["holds_line"] = number
            else:
                kind, _, pattern = rest.partition(" ")
                if kind not in ("weak", "strong") or not pattern.strip():
                    raise error(
                        number,
                        "fairness is 'fair weak LABEL' or 'fair strong LABEL' (labels may use * and ?)",
                    )
                fair = current.setdefault("fair", [])
                assert isinstance(fair, list)
                fair.append(Fairness(kind, pattern.strip()))  # type: ignore[arg-type]
            continue
        if last_key in ("says", "holds"):
            current[last_key] = f"{current.get(last_key, '')} {line.strip()}"
            continue
        raise error(number, f"expected says, holds or fair, not {head!r}")
    finish(0)
    return props


def _strip_comment(line: str) -> str:
    """The line without its comment (a # outside double quotes) and trailing space."""
    quoted = False
    for i, ch in enumerate(line):
        if ch == '"':
            quoted = not quoted
        elif ch == "#" and not quoted:
            return line[:i].rstrip()
    return line.rstrip()


def load_properties(path: str | Path) -> list[Property]:
    """The properties of a ``.props`` file."""
    p = Path(path)
    try:
        text = read_text(p)
    except FileNotFoundError:
        raise PropertyFileError(f"{p}: no such file") from None
    except OSError as e:
        raise PropertyFileError(f"{p}: cannot read it ({e.strerror})") from None
    except UnicodeDecodeError as e:
        raise PropertyFileError(f"{p}: not a text file (byte {e.start} is not UTF-8)") from None
    return parse_properties(text, str(p))
