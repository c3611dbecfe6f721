"""What ``agentbox run`` runs: agent files, a Jason ``.mas2j`` project, or a model folder.

- ``a.asl b.asl``: one agent per file, named after the file; ``name=file.asl`` names it.
- ``project.mas2j``: the project's agents (with their counts and options) and environment; an
  ``actions.py`` beside it is imported first (the project's own internal actions).
- a folder with ``model.py``: an environment model (see ``docs/models.md``), its agent and
  a scenario.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from agentbox.lang.ast import Program, Struct
from agentbox.lang.parser import parse_file
from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import Environment, EnvironmentError, load_environment
from agentbox.runtime.mas2j import (
    Mas2jError,
    option_literals,
    parse_mas2j,
    source_urls,
    unique_name,
)
from agentbox.runtime.pyfile import ACTIONS_FILE, PythonFileError, load_actions
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import Selection

__all__ = ["Project", "ProjectError", "load_project"]


class ProjectError(Exception):
    """A target that cannot be run: a one-line message for the user."""


@dataclass
class Project:
    """Agents ready to run, and their environment."""

    agents: list[Agent]
    env: Environment
    description: str
    # the folders searched for the sources of agents created while it runs (.create_agent)
    source_paths: tuple[str, ...] = ()


def _agent(
    path: Path,
    name: str,
    selection: Selection | None,
    include: list[str],
    beliefs: list[Struct] | None = None,
    goals: list[Struct] | None = None,
    parsed: dict[tuple[Path, tuple[str, ...]], Program] | None = None,
    project: bool = False,
) -> Agent:
    """One agent of the file ``path``; ``parsed`` keeps the programs already parsed (a
    ``.mas2j`` line ``node n.asl #500`` parses the file once, not 500 times: a program is
    immutable, and each agent is loaded from it under its own name). ``project``: read from a
    project, so its files are named in ``code_src`` as Jason's project runs name them
    (``file:...``: :func:`~agentbox.runtime.mas2j.source_urls`)."""
    key = (path, tuple(include))
    program = parsed.get(key) if parsed is not None else None
    if program is None:
        program = parse_file(path, include)
        if parsed is not None:
            parsed[key] = program
    urls = source_urls(program, str(path)) if project else None
    return Agent(
        load_agent(program, name, extra_beliefs=beliefs or [], extra_goals=goals or [], urls=urls),
        selection,
    )


def load_project(
    targets: list[str],
    env_spec: str | None = None,
    selection: Selection | None = None,
    include: list[str] | None = None,
) -> Project:
    """The agents and environment named by the command line's targets."""
    include = include or []
    if not targets:
        raise ProjectError("nothing to run: give .asl files, a .mas2j project or a model folder")
    if len(targets) == 1 and targets[0].endswith(".mas2j"):
        return _from_mas2j(Path(targets[0]), env_spec, selection, include)
    agents: list[Agent] = []
    seen: set[str] = set()
    for t in targets:
        name, _, file = t.rpartition("=") if "=" in t else ("", "", t)
        path = Path(file)
        if path.is_dir():
            raise ProjectError(
                f"{path} is a folder but not a model (no model.py): give .asl files instead"
            )
        if path.suffix == ".mas2j":
            raise ProjectError("a .mas2j project is run on its own, without other targets")
        if not path.is_file():
            raise ProjectError(f"{path}: {_not_a_file(path)}")
        agent_name = name or path.stem
        if agent_name in seen:
            raise ProjectError(f"two agents are called {agent_name}: name them with name=file.asl")
        seen.add(agent_name)
        agents.append(_agent(path, agent_name, selection, include))
    env = _environment(env_spec)
    return Project(agents, env, " ".join(targets), tuple(include))


def _not_a_file(path: Path) -> str:
    """Why ``path`` (not a regular file) cannot be a program: it is missing, or a device or
    pipe such as ``/dev/zero``."""
    return "not a regular file" if path.exists() else "no such file"


def _environment(spec: str | None, args: tuple[str, ...] = ()) -> Environment:
    try:
        return load_environment(spec, args)
    except EnvironmentError as e:
        raise ProjectError(str(e)) from None


def _from_mas2j(
    path: Path, env_spec: str | None, selection: Selection | None, include: list[str]
) -> Project:
    if not path.is_file():
        raise ProjectError(f"{path}: {_not_a_file(path)}")
    try:
        mas = parse_mas2j(path)
    except Mas2jError as e:
        raise ProjectError(str(e)) from None
    try:
        load_actions(path.parent)
    except PythonFileError as e:
        raise ProjectError(f"{path.parent / ACTIONS_FILE}: {e}") from None
    agents: list[Agent] = []
    parsed: dict[tuple[Path, tuple[str, ...]], Program] = {}
    taken: set[str] = set()
    for decl in mas.agents:
        if decl.java_classes:
            kinds = ", ".join(f"{k} {v}" for k, v in decl.java_classes)
            raise ProjectError(
                f"{path}: agent {decl.name} uses Java classes ({kinds}), which agentbox cannot run"
            )
        source = mas.source_file(decl)
        if not source.is_file():
            raise ProjectError(f"{path}: the source of agent {decl.name} was not found ({source})")
        search = [*include, *(str(folder) for folder in mas.source_folders())]
        try:
            beliefs = option_literals(decl.option("beliefs"), path, decl.name, "beliefs")
            goals = option_literals(decl.option("goals"), path, decl.name, "goals")
        except Mas2jError as e:
            raise ProjectError(str(e)) from None
        for declared in decl.names():
            name = unique_name(declared, taken)
            taken.add(name)
            agents.append(
                _agent(
                    source,
                    name,
                    selection,
                    search,
                    beliefs,
                    goals,
                    parsed,
                    project=True,
                )
            )
    if env_spec is None and mas.environment is not None:
        raise ProjectError(
            f"{path}: the environment {mas.environment} is a Java class; give an environment with "
            "--env (none, accept, module:Class or file.py:Class)"
        )
    folders = (*include, *(str(folder) for folder in mas.source_folders()))
    return Project(agents, _environment(env_spec), f"MAS {mas.name}", folders)
