"""The Python API in one place, re-exported by :mod:`agentbox`::

    from agentbox import body_action, check, internal_action, load_agent, parse, run

    program = parse("!hi. +!hi <- .print(hello).")
    result = run(load_agent(program, "bob"))          # prints [bob] hello
    verification = check("models/grid", "never(collision)")
    print(verification.result.verdict)                # holds

A ``str`` source is AgentSpeak text and a :class:`~pathlib.Path` a file. ``internal_action``
and ``body_action`` register a project's own internal actions (see ``docs/stdlib.md``); agents
loaded afterwards can call them.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import TextIO

from agentbox.errors import BadInput
from agentbox.lang.ast import Program
from agentbox.lang.parser import parse_file, parse_program
from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import Environment
from agentbox.runtime.models import ModelError, load_model
from agentbox.runtime.runner import Runner, RunOptions, RunResult
from agentbox.semantics.loader import load_agent as initial_state
from agentbox.semantics.registry import body_action, function, internal_action
from agentbox.semantics.selection import Selection, selection_named
from agentbox.verify.checking import Verification, check_property
from agentbox.verify.commands import find_properties
from agentbox.verify.properties import Property, expand, load_properties

__all__ = [
    "Agent",
    "body_action",
    "check",
    "function",
    "internal_action",
    "load_agent",
    "parse",
    "run",
]


def parse(source: str | Path, name: str | None = None) -> Program:
    """The AgentSpeak program of ``source``: program text (``name`` labels it in errors) or a
    file. Raises :class:`~agentbox.lang.errors.AgentSpeakSyntaxError`, located."""
    if isinstance(source, Path):
        return parse_file(source)
    return parse_program(source, name or "<source>")


def _selection(selection: Selection | str | None) -> Selection | None:
    return selection_named(selection) if isinstance(selection, str) else selection


def load_agent(
    source: Program | str | Path,
    name: str | None = None,
    *,
    selection: Selection | str | None = None,
    max_depth: int | None = None,
) -> Agent:
    """An agent ready to run, programmed by ``source`` (a parsed program, program text or a
    file), named ``name`` (default: after the file, else ``agent``); ``selection``: a
    :class:`Selection` or a registered name (``jason``, ``priority``...), default the
    program's; ``max_depth``: how many rule calls one query may nest (default 1,000,000)."""
    program = source if isinstance(source, Program) else parse(source)
    if name is None:
        name = source.stem if isinstance(source, Path) else None
    if max_depth is None:
        state = initial_state(program, name)
    else:
        state = initial_state(program, name, max_depth=max_depth)
    return Agent(state, _selection(selection))


def run(
    agents: Agent | Iterable[Agent],
    env: Environment | None = None,
    *,
    max_cycles: int | None = None,
    seed: int | None = None,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> RunResult:
    """Run the agents in ``env`` to the end, synchronously, as ``agentbox run`` does (no
    ``env``: as Jason with none, no percepts and every action fails); their output goes to
    ``out`` (default stdout), problems to ``err``."""
    group = [agents] if isinstance(agents, Agent) else list(agents)
    return Runner(group, env, RunOptions(max_cycles=max_cycles, seed=seed), out, err).run()


def check(
    model: str | Path,
    formula: str,
    *,
    scenario: str | None = None,
    selection: Selection | str | None = None,
    intentions_any: bool = False,
    max_states: int | None = None,
    time_limit: float | None = None,
) -> Verification:
    """Check a property of a model folder's agent in one of its scenarios (default: the
    model's default one), as ``agentbox check`` does. ``formula`` is the name of a property of
    the model's ``.props`` file or a formula (patterns allowed: ``never(collision)``). Bad
    input raises :class:`~agentbox.errors.BadInput`; the verdict is ``.result.verdict``."""
    try:
        loaded = load_model(model)
        chosen = loaded.scenario(scenario)
    except ModelError as e:
        raise BadInput(str(e)) from None
    props = find_properties(loaded)
    named = {p.name: p for p in load_properties(props)} if props is not None else {}
    prop = named.get(formula)
    if prop is None:
        try:
            ltl = expand(formula)
        except ValueError as e:
            raise BadInput(f"{formula}: {e}") from None
        prop = Property("formula", "the formula given", formula, (), "<api>", ltl)
    return check_property(
        loaded,
        chosen,
        prop,
        selection=_selection(selection),
        intentions_any=intentions_any,
        max_states=max_states,
        time_limit=time_limit,
    )
