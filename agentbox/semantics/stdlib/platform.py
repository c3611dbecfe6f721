"""The agent's platform: ``.log``, ``.at``, ``.nano_time``, ``.list_files``, ``.create_agent``
and ``.kill_agent`` (Jason's ``jason/stdlib/{log,at,nano_time,list_files,create_agent,
kill_agent}.java``).

Time is the agent's clock (logical by default), so runs stay reproducible: ``.at`` sets a timer
on it (:mod:`agentbox.semantics.timers`) and ``.nano_time`` reads it in nanoseconds. Creating
and killing agents is the runner's: it offers an :class:`AgentPlatform` through the directory
(``Step.services.platform``); without one (a lone agent, the checker) those actions fail.
"""

from __future__ import annotations

import os
import re
from typing import Any, Protocol

from agentbox.lang.ast import CodeTerm, ListTerm, Number, String, Struct, Term, Var
from agentbox.lang.printer import jason_text
from agentbox.semantics.calls import Call
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.registry import body_action
from agentbox.semantics.stdlib.terms import check_arity, wrong_argument
from agentbox.semantics.timers import schedule

__all__ = ["LOG_LEVELS", "AgentPlatform", "at_delay"]

# Jason's levels (java.util.logging), and the least one shown: INFO, the console's default
LOG_LEVELS = {"severe": 1000, "warning": 900, "info": 800, "fine": 500, "finer": 400, "finest": 300}
SHOWN_LEVEL = 800


class AgentPlatform(Protocol):
    """What a runner offers for ``.create_agent`` and ``.kill_agent``."""

    def create_agent(self, name: str, source: str | None, creator: str) -> str:
        """Create and start an agent; its name (made unique, as Jason's getNewAgentName)."""
        ...

    def kill_agent(self, name: str, killer: str) -> bool:
        """Stop and remove the agent ``name``; False when there is none."""
        ...


def _text(t: Term) -> str:
    # Jason's log/println: a string without its quotes, a free variable as name<no-value>
    if type(t) is String:
        return t.value
    if type(t) is Var:
        return jason_text(t) + "<no-value>"
    return jason_text(t)


@body_action(".log")
def log(call: Call) -> bool:
    """``.log(Level, T1, ..., Tn)``: the terms' text as a message of the agent's logger at
    ``Level`` (severe, warning, info, fine, finer, finest; another atom is info). Jason's
    console shows the levels from info up, as ``[agent] text``; finer ones are not shown."""
    args = call.args
    check_arity(".log", args, 1, 10_000)
    level = args[0]
    if not (type(level) is Struct and level.is_atom):
        raise wrong_argument(
            ".log", "first argument must be an atom: severe, warning, info, fine, finer or finest"
        )
    if LOG_LEVELS.get(jason_text(level), 800) >= SHOWN_LEVEL:
        call.output("".join(_text(a) for a in args[1:]))
    return True


_NOW = re.compile(r"now\s*(?:\+\s*(\d+)\s*(.*))?$")
_UNITS = {"ms": 1, "s": 1000, "m": 60_000, "h": 3_600_000, "d": 86_400_000}
_WORDS = (("second", 1000), ("minute", 60_000), ("hour", 3_600_000), ("day", 86_400_000))


def at_delay(text: str) -> int:
    """The delay, in milliseconds, of ``.at``'s time: ``"now +N"`` (ms), ``"now +N ms"``,
    ``"now +N s"``, ``m``, ``h``, ``d`` (or ``seconds``, ``minutes``... as Jason reads them);
    ValueError for any other."""
    m = _NOW.match(text.strip())
    if m is None or m.group(1) is None:
        raise ValueError(text)
    n = int(m.group(1))
    unit = m.group(2).strip()
    if unit in _UNITS:
        return n * _UNITS[unit]
    for word, factor in _WORDS:
        if unit.startswith(word):
            return n * factor
    return n  # Jason: an unknown unit is milliseconds


@body_action(".at")
def at(call: Call) -> bool:
    """``.at("now +N unit", {+!g})``: the event ``+!g`` is added (as an external event) when
    the agent's clock is N units later."""
    args = call.args
    check_arity(".at", args, 2)
    when = args[0]
    if type(when) is not String:
        raise wrong_argument(".at", "first argument must be a string")
    text = when.value
    if not text.strip().startswith("now"):
        raise ReasoningError(
            INTERNAL_ACTION,
            f"The time parameter ('{text}') of the internal action 'at' is not implemented!",
        )
    try:
        delay = at_delay(text)
    except ValueError:
        raise ReasoningError(
            INTERNAL_ACTION,
            f"The time parameter ('\"{text}\"') of the internal action 'at' did not parse correctly!",
        ) from None
    trigger = args[1].as_trigger() if type(args[1]) is CodeTerm else None
    if trigger is None:
        raise wrong_argument(".at", "second argument must be a trigger, e.g. {+!g}")
    call.step.waiting += (schedule(trigger, call.clock + delay),)
    return True


@body_action(".nano_time")
def nano_time(call: Call) -> bool:
    """``.nano_time(T)``: the agent's clock in nanoseconds (Jason's ``System.nanoTime``; here
    the clock of the run, logical by default)."""
    check_arity(".nano_time", call.args, 1)
    return call.bind(0, Number(call.clock * 1_000_000))


def _list_files(folder: str, pattern: re.Pattern[str], out: list[Term]) -> None:
    """The files under ``folder`` whose name matches, as Java's ``File.getPath`` writes them
    (the folder as given, ``./src`` staying ``./src``, joined with ``/``); entries in name
    order, for runs that do not depend on the file system's."""
    try:
        names = sorted(os.listdir(folder))
    except OSError:
        return
    for name in names:
        path = f"{folder}/{name}"
        if os.path.isfile(path) and pattern.fullmatch(name):
            out.append(String(path))
        if os.path.isdir(path):
            _list_files(path, pattern, out)


@body_action(".list_files")
def list_files(call: Call) -> bool:
    """``.list_files(Folder, Pattern, Files)``: the files under ``Folder`` (recursively) whose
    name matches the regular expression ``Pattern`` (all, with two arguments), as the strings
    of their paths (``Folder`` joined with each name, as Java's ``File.getPath``)."""
    args = call.args
    check_arity(".list_files", args, 2, 3)
    if type(args[0]) is not String:
        raise wrong_argument(".list_files", "first argument must be a string")
    if len(args) > 2 and type(args[1]) is not String:
        raise wrong_argument(".list_files", "second argument must be a string")
    pattern = args[1].value if len(args) == 3 and type(args[1]) is String else ".*"
    try:
        regex = re.compile(pattern)
    except re.error as e:
        raise wrong_argument(".list_files", f"bad pattern {pattern!r}: {e}") from None
    found: list[Term] = []
    _list_files(args[0].value.rstrip("/") or "/", regex, found)
    return call.bind(len(args) - 1, ListTerm(tuple(found)))


def _platform(call: Call, name: str) -> Any:
    services = call.step.services
    platform = getattr(services, "platform", None) if services is not None else None
    if platform is None:
        raise ReasoningError(
            INTERNAL_ACTION, f"{name}: agents can be created and killed only in a multi-agent run"
        )
    return platform


def _name_of(t: Term) -> str:
    return t.value if type(t) is String else jason_text(t)


@body_action(".create_agent")
def create_agent(call: Call) -> bool:
    """``.create_agent(Name, Source)``: a new agent, programmed by the file ``Source`` (looked
    up as the project's agents are), started at once; ``Name`` made unique (``ag_1``...) and,
    when a variable, bound to the name as a string. The third argument (Java classes) is
    accepted and ignored."""
    args = call.args
    check_arity(".create_agent", args, 1, 3)
    if len(args) > 1 and type(args[1]) is not String:
        raise wrong_argument(".create_agent", "second argument must be a string")
    if len(args) == 3 and type(args[2]) is not ListTerm:
        raise wrong_argument(".create_agent", "third argument must be a list")
    first = args[0]
    # a variable: its name, first letter lower case (create_agent.getName)
    wanted = first.name[0].lower() + first.name[1:] if type(first) is Var else _name_of(first)
    source = args[1].value if len(args) > 1 and type(args[1]) is String else None
    created = _platform(call, ".create_agent").create_agent(wanted, source, call.name)
    if type(first) is Var:
        return call.bind(0, String(created))
    return True


@body_action(".kill_agent")
def kill_agent(call: Call) -> bool:
    """``.kill_agent(Name)``: the agent ``Name`` stops and leaves the system (the action fails
    when there is no such agent). A second argument (a delay for ``+jag_shutting_down``) is
    accepted; the agent is killed at once."""
    args = call.args
    check_arity(".kill_agent", args, 1, 2)
    killed: bool = _platform(call, ".kill_agent").kill_agent(_name_of(args[0]), call.name)
    if killed and _name_of(args[0]) == call.name:
        call.done = True
    return killed
