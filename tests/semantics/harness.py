"""Run small agent programs to the end, for tests: the printed lines and the final state."""

from __future__ import annotations

import sys
from collections.abc import Callable

from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_program, parse_term
from agentbox.semantics.cycle import run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import JasonSelection, Selection
from agentbox.semantics.state import AgentState
from agentbox.semantics.step import Transition

sys.setrecursionlimit(max(sys.getrecursionlimit(), 10000))


class Run:
    """The outcome of running an agent: its printed lines, failures, actions and states."""

    def __init__(self) -> None:
        self.outputs: list[str] = []
        self.transitions: list[Transition] = []
        self.states: list[AgentState] = []

    @property
    def final(self) -> AgentState:
        return self.states[-1]

    @property
    def actions(self) -> list[str]:
        from agentbox.lang.printer import format_term

        return [format_term(a) for t in self.transitions for a in t.actions]

    @property
    def failures(self) -> list[str]:
        return [f.kind for t in self.transitions for f in t.failures]

    def believes(self, text: str) -> bool:
        lit = parse_term(text)
        assert isinstance(lit, Struct)
        return lit in self.final.beliefs


def run(
    src: str,
    max_cycles: int = 10_000,
    selection: Selection | None = None,
    act: Callable[[Struct], bool] | None = None,
    percepts: Callable[[int], list[Struct] | None] | None = None,
    name: str = "ag",
    filename: str = "test.asl",
) -> Run:
    """Run ``src`` until the agent is idle (or ``max_cycles``). Actions get the result of
    ``act`` (default: success) at the next cycle; ``percepts(n)`` gives cycle n's percepts."""
    state = load_agent(parse_program(src, filename), name)
    sel = selection or JasonSelection()
    r = Run()
    r.states.append(state)
    feedback: list[tuple[int, bool, str]] = []
    for n in range(max_cycles):
        if state.idle() and not feedback:
            break
        p = percepts(n) if percepts is not None else None
        tr, state = run_cycle(state, sel, percepts=p, feedback=feedback)
        feedback = []
        for a in tr.actions:
            pa = next(p for p in state.pending if p.action is a)
            ok = act(a) if act is not None else True
            feedback.append((pa.aid, ok, "" if ok else "failed"))
        r.outputs.extend(tr.outputs)
        r.transitions.append(tr)
        r.states.append(state)
    return r
