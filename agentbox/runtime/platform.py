"""Agents created and killed while a system runs (``.create_agent``, ``.kill_agent``), as
Jason's ``LocalRuntimeServices`` does: the source is found as the project's agents are
(``SourcePath.fixPath``: as written, relative to the working directory, then in each
``aslSourcePath`` folder), the name made unique among the agents alive, and the new agent
starts at once. The runner offers it to the agents through its directory."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.parser import parse_file
from agentbox.runtime.agent import Agent
from agentbox.runtime.mas2j import source_urls, unique_name
from agentbox.runtime.runner import Runner
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import Selection

__all__ = ["RunnerPlatform", "attach_platform"]


class RunnerPlatform:
    """The runner's side of ``.create_agent`` and ``.kill_agent``."""

    def __init__(
        self,
        runner: Runner,
        folders: Sequence[str] = (),
        selection: Selection | None = None,
        err: TextIO | None = None,
    ) -> None:
        self.runner = runner
        self.folders = [str(f) for f in folders]
        self.selection = selection
        self.err = err if err is not None else runner.err

    def find(self, source: str) -> str | None:
        """Where the program ``source`` is (None: nowhere): as written (``./a.asl`` stays so),
        or in a source folder."""
        name = source if source.endswith(".asl") else source + ".asl"
        for candidate in (name, *(f"{f}/{name}" for f in self.folders)):
            if Path(candidate).is_file():
                return candidate
        return None

    def create_agent(self, name: str, source: str | None, creator: str) -> str:
        given = source if source is not None else f"{name}.asl"
        path = self.find(given)
        if path is None:
            raise ReasoningError(
                INTERNAL_ACTION, f".create_agent: the source {given} of agent {name} was not found"
            )
        new_name = unique_name(name, set(self.runner.by_name))
        try:
            program = parse_file(path, self.folders)
        except AgentSpeakSyntaxError as e:
            # as in Jason, the agent's code could not be read: it is not started (reported)
            self.err.write(f"[{creator}] .create_agent {new_name}: {e}\n")
            return new_name
        agent = Agent(
            load_agent(program, new_name, urls=source_urls(program, path)), self.selection
        )
        self.runner.add_agent(agent)
        return new_name

    def kill_agent(self, name: str, killer: str) -> bool:
        return self.runner.remove_agent(name)


def attach_platform(
    runner: Runner, folders: Sequence[str] = (), selection: Selection | None = None
) -> RunnerPlatform:
    """Let the runner's agents create and kill agents."""
    platform = RunnerPlatform(runner, folders, selection)
    runner.directory.platform = platform
    return platform
